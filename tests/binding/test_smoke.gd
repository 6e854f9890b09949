extends "res://tests/runner/test_case.gd"
## The binding works: every type it converts survives the trip, through typed
## calls (ptrcall) and dynamic calls (Variant call). DragimationSmoke lives in
## a test library of its own (scons smoke, tests/binding/smoke) that only this
## project loads (tools/dev lists it in .godot/extension_list.cfg), so the
## product library and the installed addon carry none of it.

const CHECKS: String = "res://tests/binding/smoke/smoke_checks.gd"


# The product library must not carry the class: its name is not in the binary.
func test_product_library_carries_no_smoke_class() -> void:
	var library: String = "res://addons/dragimation/bin/libdragimation.linux.template_debug.x86_64.so"
	var bytes: PackedByteArray = FileAccess.get_file_as_bytes(library)
	assert_gt(bytes.size(), 100000, "the product library is built")
	assert_false(_contains(bytes, "DragimationSmoke".to_utf8_buffer()), "no DragimationSmoke in it")
	assert_true(_contains(bytes, "DragimationTimeMap".to_utf8_buffer()), "the search finds a name")


func test_class_is_registered() -> void:
	_run(&"class_is_registered")


func test_scalars_typed() -> void:
	_run(&"scalars_typed")


func test_scalars_dynamic() -> void:
	_run(&"scalars_dynamic")


func test_packed_arrays() -> void:
	_run(&"packed_arrays")


func test_packed_array_dynamic_conversion() -> void:
	_run(&"packed_array_dynamic_conversion")


func test_dictionary_round_trip() -> void:
	_run(&"dictionary_round_trip")


func test_wrong_argument_type_is_an_error() -> void:
	_run(&"wrong_argument_type_is_an_error")


func test_objects() -> void:
	_run(&"objects")


func test_instances_are_independent() -> void:
	_run(&"instances_are_independent")


# The checks are compiled only now: on a checkout whose test library is not
# built, the class does not exist and only these tests fail.
func _run(check: StringName) -> void:
	if not ClassDB.class_exists(&"DragimationSmoke"):
		fail_test(
			(
				"DragimationSmoke is not registered: the binding's test library is not built "
				+ "or not listed in .godot/extension_list.cfg (tools/dev build does both)"
			)
		)
		return
	var checks: GDScript = load(CHECKS)
	checks.call(check, self)


func _contains(haystack: PackedByteArray, needle: PackedByteArray) -> bool:
	var at: int = haystack.find(needle[0])
	while at >= 0 and at + needle.size() <= haystack.size():
		if haystack.slice(at, at + needle.size()) == needle:
			return true
		at = haystack.find(needle[0], at + 1)
	return false
