extends RefCounted
## The checks of test_smoke.gd, compiled only once the test library is loaded
## (its class does not exist before): typed calls go through ptrcall, calls
## on a Variant through the Variant call path. t is the running test case.


## Class is registered
static func class_is_registered(t: Object) -> void:
	t.assert_true(ClassDB.class_exists(&"DragimationSmoke"))
	t.assert_true(ClassDB.is_parent_class(&"DragimationSmoke", &"RefCounted"))


## Scalars typed
static func scalars_typed(t: Object) -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	t.assert_almost_eq(smoke.add(1.25, 2.5), 3.75, 1e-12)
	t.assert_eq(smoke.twice(21), 42)
	t.assert_eq(smoke.twice(1 << 40), 1 << 41)
	t.assert_true(smoke.negate(false))
	t.assert_eq(smoke.greet("Ünïcode ✓"), "Hello, Ünïcode ✓!")
	t.assert_eq(smoke.name_text(&"bone_01"), "bone_01")
	t.assert_eq(smoke.get_calls(), 6)


## Scalars dynamic
static func scalars_dynamic(t: Object) -> void:
	var smoke: Variant = DragimationSmoke.new()
	t.assert_almost_eq(smoke.call("add", 1, 2), 3.0, 1e-12, "int converts to float")
	t.assert_eq(smoke.call("twice", 4), 8)
	t.assert_eq(smoke.call("greet", "you"), "Hello, you!")
	t.assert_eq(
		smoke.call("name_text", "plain string"), "plain string", "String converts to StringName"
	)


## Packed arrays
static func packed_arrays(t: Object) -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	var doubles: PackedFloat64Array = smoke.scaled(PackedFloat64Array([1.0, 2.5, -3.0]), 2.0)
	t.assert_eq(doubles, PackedFloat64Array([2.0, 5.0, -6.0]))
	t.assert_eq(smoke.scaled(PackedFloat64Array(), 3.0).size(), 0, "empty arrays pass")
	t.assert_eq(smoke.halves(PackedFloat32Array([4.0, 1.0])), PackedFloat32Array([2.0, 0.5]))
	t.assert_eq(smoke.reversed(PackedInt32Array([1, 2, 3])), PackedInt32Array([3, 2, 1]))
	t.assert_eq(
		smoke.swapped(PackedVector2Array([Vector2(1, 2)])), PackedVector2Array([Vector2(2, 1)])
	)
	var lifted: PackedVector3Array = smoke.lifted(PackedVector3Array([Vector3(1, 2, 3)]), 0.5)
	t.assert_eq(lifted, PackedVector3Array([Vector3(1, 2, 3.5)]))


## Packed array dynamic conversion
static func packed_array_dynamic_conversion(t: Object) -> void:
	var smoke: Variant = DragimationSmoke.new()
	var out: Variant = smoke.call("scaled", [1, 2], 3)
	t.assert_eq(
		out, PackedFloat64Array([3.0, 6.0]), "an Array of ints converts to PackedFloat64Array"
	)


## Dictionary round trip
static func dictionary_round_trip(t: Object) -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	var out: Dictionary = smoke.describe({"values": PackedFloat64Array([1.0, 2.0, 3.5])})
	t.assert_eq(out.found, true)
	t.assert_eq(out.count, 3)
	t.assert_almost_eq(out.sum, 6.5, 1e-12)
	t.assert_eq(out.label, "smoke")
	var wrong: Dictionary = smoke.describe({"values": "not numbers"})
	t.assert_eq(wrong.found, false, "a value that cannot convert is reported, not a crash")
	var null_value: Dictionary = smoke.describe({"values": null})
	t.assert_eq(null_value.count, 0)
	var missing: Dictionary = smoke.describe({})
	t.assert_eq(missing.found, false)
	t.assert_eq(missing.count, 0)


## Wrong argument type is an error
static func wrong_argument_type_is_an_error(t: Object) -> void:
	var smoke: Variant = DragimationSmoke.new()
	t.expect_engine_errors(1)
	var out: Variant = smoke.callv("twice", ["not a number"])
	t.assert_null(out, "a call with an argument that cannot convert returns nothing")
	t.assert_eq(smoke.get_calls(), 0, "the method was not run")


## Objects cross by their pointer, both ways, and their class is checked
static func objects(t: Object) -> void:
	var smoke: DragimationSmoke = DragimationSmoke.new()
	var animation: Animation = Animation.new()
	t.assert_true(smoke.is_a_class(animation, "Animation"))
	t.assert_true(smoke.is_a_class(animation, "Resource"), "a base class")
	t.assert_false(smoke.is_a_class(animation, "Node"))
	t.assert_false(smoke.is_a_class(null, "Object"), "null is no object")
	var dynamic: Variant = smoke
	t.assert_true(dynamic.call("is_a_class", animation, "RefCounted"))
	t.assert_false(dynamic.call("is_a_class", null, "Animation"))
	t.expect_engine_errors(1)
	t.assert_null(dynamic.callv("is_a_class", [7, "Animation"]), "an int is no object")
	t.assert_eq(smoke.get_calls(), 6)


## Instances are independent
static func instances_are_independent(t: Object) -> void:
	var a: DragimationSmoke = DragimationSmoke.new()
	var b: DragimationSmoke = DragimationSmoke.new()
	a.add(1, 1)
	a.add(1, 1)
	b.add(1, 1)
	t.assert_eq(a.get_calls(), 2)
	t.assert_eq(b.get_calls(), 1)
