extends SceneTree
## Headless test runner: godot --headless -s res://tests/runner/run_tests.gd
## [-- [FILE_OR_DIR] [TEST_NAME]]
##
## Runs every test_*.gd under res://tests (or the file or folder given), every
## test_* method in each (or just the one named), prints a line per test and
## closes with "N passed, N failed". Exit code 1 on any failure. Tests under
## tests/editor and tests/soak need the editor and run through
## editor_entry.gd instead; tests/assets need the imported shared assets
## (tools/asset_project.py).

const SuiteRunner := preload("res://tests/runner/suite_runner.gd")


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	var args: PackedStringArray = OS.get_cmdline_user_args()
	var runner: SuiteRunner = SuiteRunner.new()
	runner.skip_dirs.append("editor")
	runner.skip_dirs.append("soak")
	runner.skip_dirs.append("assets")
	runner.open()
	await runner.run(
		root, args[0] if args.size() > 0 else "res://tests", args[1] if args.size() > 1 else ""
	)
	runner.close()
	quit(1 if runner.failed > 0 else 0)
