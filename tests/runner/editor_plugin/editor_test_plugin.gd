@tool
extends EditorPlugin
## Test-only plugin (never shipped: it lives under tests/). When
## DRAGIMATION_EDITOR_TESTS names a script, it waits for the Dragimation
## plugin to be up, then calls run(plugin) on a new instance of that script
## (the editor tests' runner, the windowed driver, the editor benchmark),
## which quits the editor with its result. Without it, it does nothing, so
## the product plugin carries no test hook.

const PLUGIN_SCRIPT: String = "res://addons/dragimation/plugin.gd"
## Frames to wait for the Dragimation plugin before giving up.
const PATIENCE: int = 300

var _driver: Object


func _enter_tree() -> void:
	var path: String = OS.get_environment("DRAGIMATION_EDITOR_TESTS")
	if path.is_empty() or Engine.has_meta(&"dragimation_editor_tests_started"):
		return
	Engine.set_meta(&"dragimation_editor_tests_started", true)
	_start.call_deferred(path)


func _start(path: String) -> void:
	var plugin: EditorPlugin = null
	for i: int in PATIENCE:
		plugin = _dragimation_plugin()
		if plugin != null:
			break
		await get_tree().process_frame
	if plugin == null:
		push_error("Dragimation tests: the Dragimation plugin did not load")
		get_tree().quit(2)
		return
	var driver: Script = load(path)
	if driver == null:
		push_error("Dragimation tests: cannot load %s" % path)
		get_tree().quit(2)
		return
	_driver = driver.new()
	_driver.call_deferred(&"run", plugin)


# The editor keeps the plugins it enabled as its children, beside this one.
func _dragimation_plugin() -> EditorPlugin:
	for node: Node in get_parent().get_children():
		var script: Script = node.get_script()
		if node is EditorPlugin and script != null and script.resource_path == PLUGIN_SCRIPT:
			return node
	return null
