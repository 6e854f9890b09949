extends SceneTree
## Headless test runner: godot --headless -s res://tests/runner/run_tests.gd
## [-- [FILE_OR_DIR] [TEST_NAME]]
##
## Runs every test_*.gd under res://tests (or the file or folder given), every
## test_* method in each (or just the one named), prints a line per test and
## closes with "N passed, N failed". Exit code 1 on any failure.

const TestLogger := preload("res://tests/runner/test_logger.gd")

var _passed: int = 0
var _failed: int = 0
var _logger: TestLogger = TestLogger.new()


func _initialize() -> void:
	OS.add_logger(_logger)
	Engine.set_meta(&"dragimation_test_logger", _logger)
	_run.call_deferred()


func _run() -> void:
	var args: PackedStringArray = OS.get_cmdline_user_args()
	var target: String = args[0] if args.size() > 0 else "res://tests"
	var only: String = args[1] if args.size() > 1 else ""
	if not target.begins_with("res://"):
		target = "res://" + target
	var files: PackedStringArray = _collect(target)
	if files.is_empty():
		print("no test files found under %s" % target)
		_failed += 1
	for file: String in files:
		await _run_file(file, only)
	print("%d passed, %d failed" % [_passed, _failed])
	OS.remove_logger(_logger)
	# Engine outlives the script language: a script object left in its
	# metadata would be freed after GDScript is gone.
	Engine.remove_meta(&"dragimation_test_logger")
	quit(1 if _failed > 0 else 0)


func _collect(target: String) -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	if target.ends_with(".gd"):
		out.append(target)
		return out
	var dir: DirAccess = DirAccess.open(target)
	if dir == null:
		return out
	var names: PackedStringArray = dir.get_files()
	for name: String in names:
		if name.begins_with("test_") and name.ends_with(".gd"):
			out.append(target.path_join(name))
	for sub: String in dir.get_directories():
		if sub != "runner":
			out.append_array(_collect(target.path_join(sub)))
	out.sort()
	return out


func _run_file(file: String, only: String) -> void:
	var errors_before: int = _logger.error_count
	var script: GDScript = load(file) as GDScript
	if script == null or not script.can_instantiate() or _logger.error_count > errors_before:
		_fail(file, "<load>", PackedStringArray(["the test script does not load (script error)"]))
		return
	var suite: Node = script.new() as Node
	if suite == null or not suite.has_method("reset_test_state"):
		_fail(file, "<load>", PackedStringArray(["the test script does not extend test_case.gd"]))
		return
	root.add_child(suite)
	var ran: int = 0
	for method: Dictionary in script.get_script_method_list():
		var name: String = method.name
		if not name.begins_with("test_") or (not only.is_empty() and name != only):
			continue
		ran += 1
		await _run_test(suite, file, name)
	if ran == 0 and not only.is_empty():
		_fail(file, only, PackedStringArray(["no such test"]))
	root.remove_child(suite)
	suite.free()


func _run_test(suite: Node, file: String, name: String) -> void:
	suite.reset_test_state()
	var errors_before: int = _logger.error_count
	_logger.start_capture()
	await suite.before_each()
	await suite.call(name)
	await suite.after_each()
	suite.free_autofree()
	var problems: PackedStringArray = suite.failures.duplicate()
	var errors: PackedStringArray = _logger.stop_capture()
	if _logger.error_count > errors_before:
		for line: String in errors:
			problems.append("engine or script error: " + line)
	if suite.assertion_count == 0 and problems.is_empty():
		problems.append("the test made no assertion")
	if problems.is_empty():
		_passed += 1
		print("PASS %s::%s (%d assertions)" % [file.get_file(), name, suite.assertion_count])
	else:
		_fail(file, name, problems)


func _fail(file: String, name: String, problems: PackedStringArray) -> void:
	_failed += 1
	print("FAIL %s::%s" % [file.get_file(), name])
	for problem: String in problems:
		print("    " + problem)
