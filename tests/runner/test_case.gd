@tool
extends Node
## Base class of every headless GDScript test.
##
## The assertion names follow GUT's (assert_eq, assert_almost_eq, ...), so a
## test file moves to GUT by changing its `extends` line. A test method that
## makes no assertion counts as failed.

## Assertions made in the current test.
var assertion_count: int = 0
## Failure messages of the current test, each with its location.
var failures: PackedStringArray = PackedStringArray()
## Nodes freed after the current test.
var _autofree: Array[Node] = []


## Called before each test method. Override to set up.
func before_each() -> void:
	pass


## Called after each test method. Override to tear down.
func after_each() -> void:
	pass


## Clears the per-test state; the runner calls it before each test.
func reset_test_state() -> void:
	assertion_count = 0
	failures = PackedStringArray()


## Frees the nodes added with add_child_autofree; the runner calls it after each test.
func free_autofree() -> void:
	for node: Node in _autofree:
		if is_instance_valid(node):
			node.free()
	_autofree.clear()


## Adds node as a child for the current test and frees it afterwards.
func add_child_autofree(node: Node) -> Node:
	add_child(node)
	_autofree.append(node)
	return node


## Lets the next count engine errors through: for tests that provoke one on purpose.
func expect_engine_errors(count: int) -> void:
	var logger: Object = Engine.get_meta(&"dragimation_test_logger", null)
	if logger != null:
		logger.call(&"expect_errors", count)


## Stops (on) or restarts (off) counting engine errors against the test:
## for loading files that are known to log errors of their own.
func ignore_engine_errors(on: bool) -> void:
	var logger: Object = Engine.get_meta(&"dragimation_test_logger", null)
	if logger != null:
		logger.call(&"ignore_errors", on)


## Passes when got == expected.
func assert_eq(got: Variant, expected: Variant, text: String = "") -> void:
	_record(_same(got, expected), "expected %s, got %s" % [_show(expected), _show(got)], text)


## Passes when got != expected.
func assert_ne(got: Variant, not_expected: Variant, text: String = "") -> void:
	_record(not _same(got, not_expected), "expected anything but %s" % _show(not_expected), text)


## Passes when |got - expected| <= tolerance (numbers and vectors).
func assert_almost_eq(
	got: Variant, expected: Variant, tolerance: Variant, text: String = ""
) -> void:
	var ok: bool = false
	if typeof(got) in [TYPE_INT, TYPE_FLOAT] and typeof(expected) in [TYPE_INT, TYPE_FLOAT]:
		ok = absf(float(got) - float(expected)) <= float(tolerance)
	elif typeof(got) == typeof(expected) and typeof(got) in [TYPE_VECTOR2, TYPE_VECTOR3]:
		ok = _vector_within(got - expected, float(tolerance))
	elif got is Quaternion and expected is Quaternion:
		var d: Quaternion = got - expected
		ok = _vector_within(Vector3(d.x, d.y, d.z), float(tolerance))
		ok = ok and absf(d.w) <= float(tolerance)
	_record(
		ok, "expected %s +/- %s, got %s" % [_show(expected), _show(tolerance), _show(got)], text
	)


## Passes when value is true.
func assert_true(value: Variant, text: String = "") -> void:
	_record(value is bool and value, "expected true, got %s" % _show(value), text)


## Passes when value is false.
func assert_false(value: Variant, text: String = "") -> void:
	_record(value is bool and not value, "expected false, got %s" % _show(value), text)


## Passes when value is null.
func assert_null(value: Variant, text: String = "") -> void:
	_record(value == null, "expected null, got %s" % _show(value), text)


## Passes when value is not null.
func assert_not_null(value: Variant, text: String = "") -> void:
	_record(value != null, "expected a value, got null", text)


## Passes when container (Array, Dictionary keys, String, packed array) holds item.
func assert_has(container: Variant, item: Variant, text: String = "") -> void:
	var found: bool = false
	match typeof(container):
		TYPE_DICTIONARY:
			found = (container as Dictionary).has(item)
		TYPE_STRING, TYPE_STRING_NAME:
			found = str(container).contains(str(item))
		_:
			found = item in container
	_record(found, "expected %s to contain %s" % [_show(container), _show(item)], text)


## Passes when got < limit.
func assert_lt(got: Variant, limit: Variant, text: String = "") -> void:
	_record(got < limit, "expected %s < %s" % [_show(got), _show(limit)], text)


## Passes when got > limit.
func assert_gt(got: Variant, limit: Variant, text: String = "") -> void:
	_record(got > limit, "expected %s > %s" % [_show(got), _show(limit)], text)


## Fails the current test with text.
func fail_test(text: String) -> void:
	_record(false, "failed", text)


func _record(ok: bool, detail: String, text: String) -> void:
	assertion_count += 1
	if ok:
		return
	var where: String = ""
	for frame: Dictionary in get_stack():
		if not str(frame.source).ends_with("test_case.gd"):
			where = "%s:%d" % [frame.source, frame.line]
			break
	var message: String = detail if text.is_empty() else "%s: %s" % [text, detail]
	failures.append("%s (at %s)" % [message, where])


func _same(a: Variant, b: Variant) -> bool:
	var numbers: Array[int] = [TYPE_INT, TYPE_FLOAT]
	if typeof(a) in numbers and typeof(b) in numbers:
		return a == b
	return typeof(a) == typeof(b) and a == b


func _vector_within(delta: Variant, tolerance: float) -> bool:
	var d: Vector3 = Vector3(delta.x, delta.y, delta.z if delta is Vector3 else 0.0)
	return absf(d.x) <= tolerance and absf(d.y) <= tolerance and absf(d.z) <= tolerance


func _show(value: Variant) -> String:
	var text: String = var_to_str(value) if typeof(value) == TYPE_STRING else str(value)
	return text if text.length() <= 200 else text.substr(0, 200) + "..."
