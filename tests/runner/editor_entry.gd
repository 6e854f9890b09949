@tool
extends RefCounted
## Runs the editor tests (tests/editor) inside a running editor. The test-only
## plugin (editor_plugin/) starts it when DRAGIMATION_EDITOR_TESTS names this
## script; it quits the editor with exit code 1 on any failure. DRAGIMATION_EDITOR_TEST_ONLY may
## name one file (and, after a colon, one test).

const SuiteRunner := preload("res://tests/runner/suite_runner.gd")
const DefaultSettings := preload("res://tests/support/default_settings.gd")


## Runs the tests with the plugin under test reachable as Engine meta.
func run(plugin: EditorPlugin) -> void:
	var tree: SceneTree = plugin.get_tree()
	# Let the editor finish starting (scan, layout) first.
	for i: int in 10:
		await tree.process_frame
	Engine.set_meta(&"dragimation_plugin", plugin)
	var only: String = OS.get_environment("DRAGIMATION_EDITOR_TEST_ONLY")
	var target: String = "res://tests/editor"
	var test_name: String = ""
	if not only.is_empty():
		# FILE[:TEST]; FILE may itself start with res://.
		var cut: int = only.rfind(".gd:")
		target = only if cut < 0 else only.substr(0, cut + 3)
		test_name = "" if cut < 0 else only.substr(cut + 4)
	var settings: DefaultSettings = DefaultSettings.new()
	settings.apply()
	var runner: SuiteRunner = SuiteRunner.new()
	runner.open()
	await runner.run(EditorInterface.get_base_control(), target, test_name)
	runner.close()
	settings.restore()
	Engine.remove_meta(&"dragimation_plugin")
	tree.quit(1 if runner.failed > 0 else 0)
