@tool
extends RefCounted
## Runs test files: every test_* method of every test_*.gd under a folder (or
## one file, or one test), printing a line per test. Used by the headless
## runner and by the editor runner. When DRAGIMATION_TEST_REPORT names a file,
## close() writes the machine-readable report there (JSON: every test with its
## status and details, "finished": true), which is what tools/dev test counts.

const TestLogger := preload("res://tests/runner/test_logger.gd")

## Tests that passed and failed so far.
var passed: int = 0
var failed: int = 0
## Folders (by name) not to enter.
var skip_dirs: PackedStringArray = PackedStringArray(["runner"])

var _logger: TestLogger = TestLogger.new()
var _results: Array[Dictionary] = []


## Starts catching engine errors; call before running.
func open() -> void:
	OS.add_logger(_logger)
	Engine.set_meta(&"dragimation_test_logger", _logger)


## Stops catching errors and prints the closing line.
func close() -> void:
	OS.remove_logger(_logger)
	# Engine outlives the script language: a script object left in its
	# metadata would be freed after GDScript is gone.
	Engine.remove_meta(&"dragimation_test_logger")
	_write_report(OS.get_environment("DRAGIMATION_TEST_REPORT"))
	print("%d passed, %d failed" % [passed, failed])


## Runs target (a folder or a .gd file under res://), or only the test named.
func run(root: Node, target: String, only: String = "") -> void:
	if not target.begins_with("res://"):
		target = "res://" + target
	var files: PackedStringArray = collect(target)
	if files.is_empty():
		_fail(target, "<collect>", PackedStringArray(["no test files found"]))
	for file: String in files:
		await _run_file(root, file, only)


## The test files under target.
func collect(target: String) -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	if target.ends_with(".gd"):
		out.append(target)
		return out
	var dir: DirAccess = DirAccess.open(target)
	if dir == null:
		return out
	for name: String in dir.get_files():
		if name.begins_with("test_") and name.ends_with(".gd"):
			out.append(target.path_join(name))
	out.sort()
	# A folder's own files first, then its subfolders', each in name order.
	var subs: PackedStringArray = dir.get_directories()
	subs.sort()
	for sub: String in subs:
		if not sub in skip_dirs:
			out.append_array(collect(target.path_join(sub)))
	return out


func _run_file(root: Node, file: String, only: String) -> void:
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
		passed += 1
		_results.append({"name": _test_id(file, name), "status": "passed", "details": []})
		print("PASS %s::%s (%d assertions)" % [file.get_file(), name, suite.assertion_count])
	else:
		_fail(file, name, problems)


func _fail(file: String, name: String, problems: PackedStringArray) -> void:
	failed += 1
	_results.append({"name": _test_id(file, name), "status": "failed", "details": Array(problems)})
	print("FAIL %s::%s" % [file.get_file(), name])
	for problem: String in problems:
		print("    " + problem)


func _test_id(file: String, name: String) -> String:
	return "%s::%s" % [file.get_file(), name]


# Written whole to a temporary name and renamed, so a reader never sees half
# a report; a run that dies before close() leaves none, which counts as a
# failure.
func _write_report(path: String) -> void:
	if path.is_empty():
		return
	var data: Dictionary = {"finished": true, "passed": passed, "failed": failed, "tests": _results}
	var temp: String = path + ".partial"
	var f: FileAccess = FileAccess.open(temp, FileAccess.WRITE)
	if f == null:
		push_error("could not write the test report %s" % temp)
		return
	f.store_string(JSON.stringify(data, "  "))
	f.close()
	if DirAccess.rename_absolute(temp, path) != OK:
		push_error("could not write the test report %s" % path)
