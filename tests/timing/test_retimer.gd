extends "res://tests/runner/test_case.gd"
## The animation retimer on every track kind: exact, atomic, reversible.

const Fixtures := preload("res://tests/timing/fixtures.gd")


func test_identity_map_changes_nothing() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var result: Dictionary = DragimationRetimer.retime(a, Fixtures.time_map([0.0, 3.0], [0.0, 3.0]))
	assert_true(result.ok, result.error)
	assert_eq(Fixtures.dump(a), before)


func test_every_key_moves_by_the_inverse_map() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var result: Dictionary = DragimationRetimer.retime(a, m)
	assert_true(result.ok, result.error)
	assert_almost_eq(a.length, 2.9, 1e-6, "length follows the map (a 32-bit float)")
	for t: int in a.get_track_count():
		var old_keys: Array = before[3 + t][before[3 + t].size() - 1]
		assert_eq(a.track_get_key_count(t), old_keys.size(), "track %d keeps every key" % t)
		for k: int in old_keys.size():
			var expected: float = m.playback_at(old_keys[k][0])
			assert_almost_eq(a.track_get_key_time(t, k), expected, 1e-9, "track %d key %d" % [t, k])
			assert_eq(a.track_get_key_transition(t, k), old_keys[k][1], "transition kept")
			if a.track_get_type(t) != Animation.TYPE_BEZIER:
				assert_eq(Fixtures._key_value(a, t, k), old_keys[k][2], "value kept")


func test_bezier_handles_scale_with_spacing() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var t: int = 5
	assert_eq(a.track_get_type(t), Animation.TYPE_BEZIER)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 3.0])
	var result: Dictionary = DragimationRetimer.retime(a, m)
	assert_true(result.ok, result.error)
	# Key 1 was 1 s after key 0 and is now 2 s after it: its in-handle doubles in time.
	assert_almost_eq(a.bezier_track_get_key_in_handle(t, 1), Vector2(-0.4, -1.0), 1e-6)
	# Key 1 to key 2 went from 1.5 s to 0.75 s: the out-handle halves.
	assert_almost_eq(a.bezier_track_get_key_out_handle(t, 1), Vector2(0.1, 1.0), 1e-6)
	var before: Array = Fixtures.every_track_kind().track_get_key_value(t, 1)
	var after: Array = a.track_get_key_value(t, 1)
	assert_eq(after.size(), before.size(), "the key keeps its handle mode entry")
	assert_eq(after.slice(5), before.slice(5), "handle mode unchanged")
	assert_almost_eq(a.bezier_track_get_key_value(t, 1), 5.0, 1e-6, "values unchanged")


func test_revert_restores_exactly() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 0.5, 3.0], [0.0, 1.7, 2.0])
	var result: Dictionary = DragimationRetimer.plan(a, m)
	assert_true(result.ok, result.error)
	assert_eq(Fixtures.dump(a), before, "planning changes nothing")
	DragimationRetimer.apply(a, result.plan)
	assert_ne(Fixtures.dump(a), before)
	DragimationRetimer.revert(a, result.plan)
	assert_eq(Fixtures.dump(a), before, "undo gives back every key exactly")
	DragimationRetimer.apply(a, result.plan)
	var again: Dictionary = DragimationRetimer.plan(a, m)
	assert_true(again.ok)


func test_keys_never_merge_or_reorder() -> void:
	var a: Animation = Animation.new()
	a.length = 10.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	for i: int in 50:
		a.track_insert_key(t, 0.2 * i, float(i))
	# The whole range squeezed into a millisecond.
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 10.0], [5.0, 5.001])
	var result: Dictionary = DragimationRetimer.retime(a, m)
	assert_true(result.ok, result.error)
	assert_eq(a.track_get_key_count(t), 50)
	for k: int in 50:
		assert_eq(a.track_get_key_value(t, k), float(k), "key %d kept its value and place" % k)
		if k > 0:
			assert_gt(a.track_get_key_time(t, k), a.track_get_key_time(t, k - 1))


func test_snap_to_frames() -> void:
	var a: Animation = Animation.new()
	a.length = 1.0
	a.step = 0.1
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	for i: int in 4:
		a.track_insert_key(t, 0.25 * i, float(i))
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0], [0.0, 1.0])
	var result: Dictionary = DragimationRetimer.retime(a, m, a.step)
	assert_true(result.ok, result.error)
	assert_eq(a.track_get_key_count(t), 4)
	var times: PackedFloat64Array = Fixtures.times(a, t)
	for k: int in 4:
		assert_almost_eq(fmod(times[k] + 1e-9, 0.1), 0.0, 1e-6, "key %d on a frame" % k)


func test_refuses_compressed_and_imported() -> void:
	var a: Animation = Fixtures.every_track_kind()
	a.take_over_path("res://characters/fox.glb::Animation_run")
	var before: Array = Fixtures.dump(a)
	var result: Dictionary = DragimationRetimer.retime(a, Fixtures.time_map([0.0, 3.0], [0.0, 6.0]))
	assert_false(result.ok)
	assert_has(result.error, "fox.glb")
	assert_has(result.error, "read-only")
	assert_eq(Fixtures.dump(a), before)
	var b: Animation = Fixtures.every_track_kind()
	b.take_over_path("res://scenes/level.tscn::Animation_x")
	assert_eq(DragimationRetimer.check_editable(b), "", "a scene's built-in animation is editable")
	var c: Animation = Animation.new()
	c.length = 1.0
	var t: int = c.add_track(Animation.TYPE_POSITION_3D)
	c.track_set_path(t, "N")
	c.position_track_insert_key(t, 0.0, Vector3.ZERO)
	c.position_track_insert_key(t, 1.0, Vector3.ONE)
	c.compress()
	assert_true(c.track_is_compressed(t))
	var compressed: Dictionary = DragimationRetimer.retime(
		c, Fixtures.time_map([0.0, 1.0], [0.0, 2.0])
	)
	assert_false(compressed.ok)
	assert_has(compressed.error, "compressed")
	assert_almost_eq(c.length, 1.0, 0.0)


func test_refuses_unfinished_map_and_null() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = DragimationTimeMap.new()
	m.add(0.0, 0.0)
	var result: Dictionary = DragimationRetimer.retime(a, m)
	assert_false(result.ok)
	assert_has(result.error, "not finalized")
	assert_eq(Fixtures.dump(a), before)
	assert_false(DragimationRetimer.retime(null, m).ok)


func test_empty_and_single_key_tracks() -> void:
	var a: Animation = Animation.new()
	a.length = 2.0
	a.add_track(Animation.TYPE_VALUE)
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_insert_key(t, 1.0, 3)
	var result: Dictionary = DragimationRetimer.retime(a, Fixtures.time_map([0.0, 2.0], [0.0, 4.0]))
	assert_true(result.ok, result.error)
	assert_eq(a.track_get_key_count(0), 0)
	assert_almost_eq(a.track_get_key_time(t, 0), 2.0, 1e-9)
	assert_almost_eq(a.length, 4.0, 1e-9)
