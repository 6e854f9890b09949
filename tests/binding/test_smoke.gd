extends "res://tests/runner/test_case.gd"
## The extension loads and every type the binding converts survives the trip,
## through typed calls (ptrcall) and dynamic calls (Variant call).


func test_class_is_registered() -> void:
	assert_true(ClassDB.class_exists(&"DragimationSmoke"))
	assert_true(ClassDB.is_parent_class(&"DragimationSmoke", &"RefCounted"))


func test_scalars_typed() -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	assert_almost_eq(smoke.add(1.25, 2.5), 3.75, 1e-12)
	assert_eq(smoke.twice(21), 42)
	assert_eq(smoke.twice(1 << 40), 1 << 41)
	assert_true(smoke.negate(false))
	assert_eq(smoke.greet("Ünïcode ✓"), "Hello, Ünïcode ✓!")
	assert_eq(smoke.name_text(&"bone_01"), "bone_01")
	assert_eq(smoke.get_calls(), 6)


func test_scalars_dynamic() -> void:
	var smoke: Variant = DragimationSmoke.new()
	assert_almost_eq(smoke.call("add", 1, 2), 3.0, 1e-12, "int converts to float")
	assert_eq(smoke.call("twice", 4), 8)
	assert_eq(smoke.call("greet", "you"), "Hello, you!")
	assert_eq(
		smoke.call("name_text", "plain string"), "plain string", "String converts to StringName"
	)


func test_packed_arrays() -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	var doubles: PackedFloat64Array = smoke.scaled(PackedFloat64Array([1.0, 2.5, -3.0]), 2.0)
	assert_eq(doubles, PackedFloat64Array([2.0, 5.0, -6.0]))
	assert_eq(smoke.scaled(PackedFloat64Array(), 3.0).size(), 0, "empty arrays pass")
	assert_eq(smoke.halves(PackedFloat32Array([4.0, 1.0])), PackedFloat32Array([2.0, 0.5]))
	assert_eq(smoke.reversed(PackedInt32Array([1, 2, 3])), PackedInt32Array([3, 2, 1]))
	assert_eq(
		smoke.swapped(PackedVector2Array([Vector2(1, 2)])), PackedVector2Array([Vector2(2, 1)])
	)
	var lifted: PackedVector3Array = smoke.lifted(PackedVector3Array([Vector3(1, 2, 3)]), 0.5)
	assert_eq(lifted, PackedVector3Array([Vector3(1, 2, 3.5)]))


func test_packed_array_dynamic_conversion() -> void:
	var smoke: Variant = DragimationSmoke.new()
	var out: Variant = smoke.call("scaled", [1, 2], 3)
	assert_eq(
		out, PackedFloat64Array([3.0, 6.0]), "an Array of ints converts to PackedFloat64Array"
	)


func test_dictionary_round_trip() -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	var out: Dictionary = smoke.describe({"values": PackedFloat64Array([1.0, 2.0, 3.5])})
	assert_eq(out.found, true)
	assert_eq(out.count, 3)
	assert_almost_eq(out.sum, 6.5, 1e-12)
	assert_eq(out.label, "smoke")
	var wrong: Dictionary = smoke.describe({"values": "not numbers"})
	assert_eq(wrong.found, false, "a value that cannot convert is reported, not a crash")
	var null_value: Dictionary = smoke.describe({"values": null})
	assert_eq(null_value.count, 0)
	var missing: Dictionary = smoke.describe({})
	assert_eq(missing.found, false)
	assert_eq(missing.count, 0)


func test_wrong_argument_type_is_an_error() -> void:
	var smoke: Variant = DragimationSmoke.new()
	expect_engine_errors(1)
	var out: Variant = smoke.callv("twice", ["not a number"])
	assert_null(out, "a call with an argument that cannot convert returns nothing")
	assert_eq(smoke.get_calls(), 0, "the method was not run")


func test_instances_are_independent() -> void:
	var a: DragimationSmoke = DragimationSmoke.new()
	var b: DragimationSmoke = DragimationSmoke.new()
	a.add(1, 1)
	a.add(1, 1)
	b.add(1, 1)
	assert_eq(a.get_calls(), 2)
	assert_eq(b.get_calls(), 1)
