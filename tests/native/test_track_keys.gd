extends "res://tests/runner/test_case.gd"
## DragimationTrackKeys: an Animation track's key times read, compared and
## rewritten natively, on every track kind, exact to the double, through
## typed and dynamic calls; refused with nothing written when the call
## does not fit the animation.

const Fixtures := preload("res://tests/support/fixtures.gd")


func test_times_are_the_tracks_doubles() -> void:
	var a: Animation = Fixtures.every_track_kind()
	a.track_insert_key(0, 1.0 / 3.0, Color.WHITE)
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	for t: int in a.get_track_count():
		assert_eq(keys.get_times(a, t), Fixtures.times(a, t), "track %d" % t)
	assert_eq(keys.get_times(a, 0)[1], 1.0 / 3.0, "not rounded to a 32-bit float")
	assert_eq(keys.get_error_message(), "")


func test_close_keys_are_found_as_godot_merges_them() -> void:
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	assert_eq(keys.first_close_key(PackedFloat64Array()), -1)
	assert_eq(keys.first_close_key(PackedFloat64Array([0.0, 1.0, 2.0])), -1)
	assert_eq(keys.first_close_key(PackedFloat64Array([0.0, 1.0, 1.0 + 5e-6, 3.0])), 2)
	# Above 1 s the tolerance is relative, as is_equal_approx's.
	assert_eq(keys.first_close_key(PackedFloat64Array([1000.0, 1000.005])), 1)
	assert_eq(keys.first_close_key(PackedFloat64Array([1000.0, 1000.02])), -1)
	for pair: Array in [[0.0, 9e-6], [0.0, 2e-5], [100.0, 100.0009], [100.0, 100.002]]:
		assert_eq(
			keys.first_close_key(PackedFloat64Array(pair)) == 1,
			is_equal_approx(pair[0], pair[1]),
			"%s as is_equal_approx" % [pair]
		)


func test_moved_keys_are_found() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var times: PackedFloat64Array = Fixtures.times(a, 1)
	assert_eq(keys.first_moved_key(a, 1, times), -1, "the same keys")
	var moved: PackedFloat64Array = times.duplicate()
	moved[3] += 1e-12
	assert_eq(keys.first_moved_key(a, 1, moved), 3, "a picosecond is a move")
	assert_eq(keys.first_moved_key(a, 1, times.slice(0, 5)), 5, "fewer times than keys")
	times.append(9.0)
	assert_eq(keys.first_moved_key(a, 1, times), 7, "more times than keys")
	assert_eq(
		keys.first_moved_key(a, a.get_track_count() - 1, PackedFloat64Array()), -1, "an empty track"
	)


func test_rebuild_moves_every_kind_and_keeps_the_rest() -> void:
	var a: Animation = Fixtures.every_track_kind()
	# Transitions other than the default on the 3D kinds (read whole, with
	# their own insert) as on the value track.
	for track_key: Vector2i in [Vector2i(1, 2), Vector2i(2, 1), Vector2i(3, 0), Vector2i(4, 0)]:
		a.track_set_key_transition(track_key.x, track_key.y, 0.25 * (track_key.x + 1))
	var b: Animation = a.duplicate()
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	for t: int in a.get_track_count():
		if a.track_get_type(t) == Animation.TYPE_BEZIER:
			continue
		var times: PackedFloat64Array = Fixtures.times(a, t)
		for k: int in times.size():
			times[k] = times[k] * 1.25 + 0.1 / 3.0
		assert_eq(keys.rebuild(a, t, times, []), OK, keys.get_error_message())
		# The key-by-key way: each key moved with its value and transition.
		for k: int in range(times.size() - 1, -1, -1):
			b.track_set_key_time(t, k, times[k])
		assert_eq(Fixtures.times(a, t), times, "track %d: the times, exactly" % t)
	assert_eq(Fixtures.dump(a), Fixtures.dump(b))


func test_rebuild_takes_bezier_keys_whole() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var t: int = 5
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var values: Array = []
	for k: int in a.track_get_key_count(t):
		var key: Array = a.track_get_key_value(t, k)
		key[1] = -0.05 * (k + 1)
		key[3] = 0.07 * (k + 1)
		values.append(key)
	var times: PackedFloat64Array = PackedFloat64Array([0.5, 1.25, 2.75])
	assert_eq(keys.rebuild(a, t, times, values), OK, keys.get_error_message())
	assert_eq(Fixtures.times(a, t), times)
	for k: int in times.size():
		assert_almost_eq(a.bezier_track_get_key_in_handle(t, k).x, -0.05 * (k + 1), 1e-6)
		assert_almost_eq(a.bezier_track_get_key_out_handle(t, k).x, 0.07 * (k + 1), 1e-6)
		assert_eq(a.bezier_track_get_key_value(t, k), [1.0, 5.0, 2.0][k])


func test_refusals_write_nothing() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var three: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 2.0])
	assert_eq(keys.rebuild(a, 0, PackedFloat64Array([0.0, 1.0]), []), ERR_INVALID_PARAMETER)
	assert_has(keys.get_error_message(), "3 keys and 2 times")
	assert_eq(keys.rebuild(a, 0, three, [1, 2]), ERR_INVALID_PARAMETER)
	assert_has(keys.get_error_message(), "3 keys and 2 values")
	assert_eq(keys.rebuild(a, 99, three, []), ERR_INVALID_PARAMETER)
	assert_has(keys.get_error_message(), "no track 99")
	assert_eq(keys.rebuild(a, -1, three, []), ERR_INVALID_PARAMETER)
	assert_eq(keys.rebuild(null, 0, three, []), ERR_INVALID_PARAMETER)
	assert_has(keys.get_error_message(), "no Animation")
	var node: Node = Node.new()
	assert_eq(keys.rebuild(node, 0, three, []), ERR_INVALID_PARAMETER, "not an Animation")
	node.free()
	assert_eq(keys.get_times(AnimationLibrary.new(), 0), PackedFloat64Array())
	assert_has(keys.get_error_message(), "no Animation")
	assert_eq(keys.first_moved_key(a, 99, three), 0)
	assert_has(keys.get_error_message(), "no track 99")
	assert_eq(Fixtures.dump(a), before, "nothing written")
	assert_eq(keys.get_times(a, 0).size(), 3)
	assert_eq(keys.get_error_message(), "", "the next call clears the message")


func test_times_godot_would_merge_are_refused_and_the_track_is_left_as_it_was() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: PackedFloat64Array = Fixtures.times(a, 0)
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 1.0 + 1e-7])
	assert_eq(keys.rebuild(a, 0, times, []), ERR_INVALID_PARAMETER)
	assert_has(keys.get_error_message(), "keys 1 and 2")
	assert_eq(Fixtures.times(a, 0), before, "no key removed, none merged")


func test_dynamic_calls_convert_and_check_their_arguments() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var keys: Variant = DragimationTrackKeys.new()
	assert_eq(keys.call("get_times", a, 1), Fixtures.times(a, 1))
	assert_eq(keys.call("first_moved_key", a, 1, Array(Fixtures.times(a, 1))), -1)
	assert_eq(keys.call("rebuild", a, 0, [0.5, 1.5, 2.5], []), OK)
	assert_eq(Fixtures.times(a, 0), PackedFloat64Array([0.5, 1.5, 2.5]))
	assert_eq(keys.call("get_times", null, 0), PackedFloat64Array())
	assert_has(keys.call("get_error_message"), "no Animation")
	expect_engine_errors(1)
	assert_null(keys.callv("get_times", [3, 0]), "an int is no object: the call is refused")


func test_a_freed_object_is_refused_as_no_animation() -> void:
	# A node or plain object freed while a script still holds it: typed and
	# dynamic calls alike see no Animation, and nothing reads the freed one.
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var dynamic: Variant = keys
	for freed: Object in [Node.new(), Object.new()]:
		freed.free()
		assert_eq(keys.get_times(freed, 0), PackedFloat64Array(), "typed: no times")
		assert_has(keys.get_error_message(), "no Animation")
		assert_eq(dynamic.call("get_times", freed, 0), PackedFloat64Array(), "dynamic: no times")
		assert_has(keys.get_error_message(), "no Animation")
		assert_eq(keys.first_moved_key(freed, 0, PackedFloat64Array([0.0])), 0, "typed")
		assert_has(keys.get_error_message(), "no Animation")
		assert_eq(keys.rebuild(freed, 0, PackedFloat64Array([0.0]), []), ERR_INVALID_PARAMETER)
		assert_has(keys.get_error_message(), "no Animation")
