extends "res://tests/runner/test_case.gd"
## The animation retimer on every track kind: exact, atomic, reversible.

const Fixtures := preload("res://tests/support/fixtures.gd")


func test_identity_map_changes_nothing() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 3.0], [0.0, 3.0])
	)
	assert_true(result.is_ok(), result.message)
	assert_eq(Fixtures.dump(a), before)


func test_every_key_moves_by_the_inverse_map() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m)
	assert_true(result.is_ok(), result.message)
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
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m)
	assert_true(result.is_ok(), result.message)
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
	var result: DragimationRetimePlan = DragimationRetimer.plan(a, m)
	assert_true(result.is_ok(), result.message)
	assert_eq(Fixtures.dump(a), before, "planning changes nothing")
	DragimationRetimer.apply(a, result)
	assert_ne(Fixtures.dump(a), before)
	DragimationRetimer.revert(a, result)
	assert_eq(Fixtures.dump(a), before, "undo gives back every key exactly")
	DragimationRetimer.apply(a, result)
	var again: DragimationRetimePlan = DragimationRetimer.plan(a, m)
	assert_true(again.is_ok())


func test_keys_never_merge_or_reorder() -> void:
	var a: Animation = Animation.new()
	a.length = 10.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	for i: int in 50:
		a.track_insert_key(t, 0.2 * i, float(i))
	# The whole range squeezed into 10 ms: the keys stay 0.1 ms apart.
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 10.0], [5.0, 5.01])
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m)
	assert_true(result.is_ok(), result.message)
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
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0], [0.0, 1.13])
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m, a.step)
	assert_true(result.is_ok(), result.message)
	assert_eq(a.track_get_key_count(t), 4)
	var times: PackedFloat64Array = Fixtures.times(a, t)
	for k: int in 4:
		assert_almost_eq(fmod(times[k] + 1e-9, 0.1), 0.0, 1e-6, "key %d on a frame" % k)
	assert_almost_eq(a.length, 1.1, 1e-6, "the length snaps with its keys")


# A key the map leaves where it is keeps its time, on the grid or not: the
# keys before a re-acted part stay exactly, snapped or not.
func test_snap_leaves_the_keys_the_map_leaves() -> void:
	var a: Animation = Animation.new()
	a.length = 1.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	for time: float in [0.0, 0.23, 0.5, 0.77, 1.0]:
		a.track_insert_key(t, time, time)
	var part: DragimationTimeMap = Fixtures.time_map([0.0, 0.5, 1.0], [0.0, 0.5, 1.31])
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, part, 0.1)
	assert_true(result.is_ok(), result.message)
	var times: PackedFloat64Array = Fixtures.times(a, t)
	assert_eq(times[1], 0.23, "before the acted part: exactly, off the grid")
	assert_eq(times[2], 0.5)
	assert_almost_eq(times[3], 0.9, 1e-9, "0.932 snapped")
	assert_almost_eq(times[4], 1.3, 1e-9, "1.31 snapped")
	assert_almost_eq(a.length, 1.3, 1e-6)
	var identity: DragimationRetimePlan = DragimationRetimer.plan(
		a, Fixtures.time_map([0.0, 1.3], [0.0, 1.3]), 0.25
	)
	assert_false(identity.moves(), "an identity map moves nothing, snapped or not")


# Snapped with its keys, the length is never a reason to refuse (it was:
# 1.0 -> 1.26 snapped the key at the end up to 1.3, not the length).
func test_a_snapped_timing_is_never_refused_for_its_rounding() -> void:
	for case: Array in [[1.26, 0.1, 1.3], [1.24, 0.1, 1.2], [1.26, 1.0 / 30.0, 38.0 / 30.0]]:
		var a: Animation = Animation.new()
		a.length = 1.0
		var t: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(t, "N:x")
		for time: float in [0.0, 0.5, 1.0]:
			a.track_insert_key(t, time, time)
		var result: DragimationRetimePlan = DragimationRetimer.retime(
			a, Fixtures.time_map([0.0, 1.0], [0.0, case[0]]), case[1]
		)
		assert_true(result.is_ok(), "%s snapped to %s: %s" % [case[0], case[1], result.message])
		assert_almost_eq(a.length, case[2], 1e-6, "the length on the grid, with the last key")
		assert_almost_eq(a.track_get_key_time(t, 2), case[2], 1e-9)


# The tracks a scope leaves out keep every key and their playback, so the
# clip keeps the length they need, faster or slower, and they are never a
# reason to refuse (a scoped faster timing was refused for a key at the end).
func test_tracks_out_of_scope_keep_their_keys_and_the_length() -> void:
	for end: float in [0.6, 1.0, 1.7]:
		var a: Animation = Fixtures.every_track_kind()
		a.track_insert_key(9, 3.2, true)
		a.track_insert_key(9, 3.200001, false)
		var before: Array = Fixtures.dump(a)
		var scope: PackedInt32Array = PackedInt32Array([1, 5])
		var result: DragimationRetimePlan = DragimationRetimer.retime(
			a, Fixtures.time_map([0.0, 3.0], [0.0, 3.0 * end]), 0.0, scope
		)
		assert_true(result.is_ok(), "x%s: %s" % [end, result.message])
		assert_eq(result.tracks.size(), 2, "only the tracks in scope are planned")
		var after: Array = Fixtures.dump(a)
		for t: int in a.get_track_count():
			if not t in scope:
				assert_eq(after[3 + t], before[3 + t], "x%s: track %d kept key for key" % [end, t])
		assert_almost_eq(a.length, maxf(3.0, 3.0 * end), 1e-6, "x%s: the length they need" % end)
	var a: Animation = Fixtures.every_track_kind()
	var wrong: DragimationRetimePlan = DragimationRetimer.plan(
		a, Fixtures.time_map([0.0, 3.0], [0.0, 2.0]), 0.0, PackedInt32Array([42])
	)
	assert_eq(wrong.error, ERR_INVALID_PARAMETER)
	assert_has(wrong.message, "track 42")


func test_refuses_compressed_and_imported() -> void:
	var a: Animation = Fixtures.every_track_kind()
	a.take_over_path("res://characters/fox.glb::Animation_run")
	var before: Array = Fixtures.dump(a)
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 3.0], [0.0, 6.0])
	)
	assert_false(result.is_ok())
	assert_has(result.message, "fox.glb")
	assert_has(result.message, "read-only")
	assert_eq(Fixtures.dump(a), before)
	var b: Animation = Fixtures.every_track_kind()
	b.take_over_path("res://scenes/level.tscn::Animation_x")
	var editable: DragimationOutcome = DragimationRetimer.check_editable(b)
	assert_eq(editable.error, OK, "a scene's built-in animation is editable")
	assert_eq(editable.message, "")
	assert_eq(DragimationRetimer.check_editable(a).error, ERR_FILE_NO_PERMISSION)
	var c: Animation = Animation.new()
	c.length = 1.0
	var t: int = c.add_track(Animation.TYPE_POSITION_3D)
	c.track_set_path(t, "N")
	c.position_track_insert_key(t, 0.0, Vector3.ZERO)
	c.position_track_insert_key(t, 1.0, Vector3.ONE)
	c.compress()
	assert_true(c.track_is_compressed(t))
	var compressed: DragimationRetimePlan = DragimationRetimer.retime(
		c, Fixtures.time_map([0.0, 1.0], [0.0, 2.0])
	)
	assert_false(compressed.is_ok())
	assert_has(compressed.message, "compressed")
	assert_almost_eq(c.length, 1.0, 0.0)


func test_refuses_unfinished_map_and_null() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = DragimationTimeMap.new()
	m.add(0.0, 0.0)
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m)
	assert_false(result.is_ok())
	assert_has(result.message, "not finalized")
	assert_eq(Fixtures.dump(a), before)
	assert_false(DragimationRetimer.retime(null, m).is_ok())


func test_empty_and_single_key_tracks() -> void:
	var a: Animation = Animation.new()
	a.length = 2.0
	a.add_track(Animation.TYPE_VALUE)
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_insert_key(t, 1.0, 3)
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 2.0], [0.0, 4.0])
	)
	assert_true(result.is_ok(), result.message)
	assert_eq(a.track_get_key_count(0), 0)
	assert_almost_eq(a.track_get_key_time(t, 0), 2.0, 1e-9)
	assert_almost_eq(a.length, 4.0, 1e-9)


# A key is never lost or pushed out of the clip: squeezed past the map's end,
# the last key that was in the clip ends it.
func test_keys_squeezed_past_the_end_end_the_clip() -> void:
	var a: Animation = Animation.new()
	a.length = 10.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	for i: int in 50:
		a.track_insert_key(t, 0.2 * i, float(i))
	# 50 keys 0.1 ms apart need 4.9 ms; the map gives the clip 1 ms.
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 10.0], [5.0, 5.001])
	)
	assert_true(result.is_ok(), result.message)
	assert_eq(a.track_get_key_count(t), 50, "every key kept")
	assert_almost_eq(a.track_get_key_time(t, 49), 5.0049, 1e-9)
	assert_true(a.track_get_key_time(t, 49) <= a.length, "the clip plays its last key")
	assert_true(a.length < 5.0050, "and ends there")


func test_maps_godot_cannot_hold_are_refused() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	# Ends below Godot's shortest length (it would become 0.001 with keys past it).
	var tiny: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 3.0], [0.0, 0.0002])
	)
	assert_eq(tiny.error, ERR_INVALID_DATA)
	assert_has(tiny.message, "cannot hold")
	# Finite as a double, infinite as the 32-bit float Godot stores a length in.
	var huge: DragimationTimeMap = DragimationTimeMap.new()
	assert_eq(huge.add(0.0, 0.0), OK)
	assert_eq(huge.add(3.0, 3.5e38), OK)
	assert_eq(huge.finalize(0.0, 3.0, 1.0), OK)
	var overflow: DragimationRetimePlan = DragimationRetimer.retime(a, huge)
	assert_eq(overflow.error, ERR_INVALID_DATA)
	assert_has(overflow.message, "cannot hold")
	assert_eq(Fixtures.dump(a), before, "nothing written")


func test_a_key_already_past_the_end_moves_with_the_map() -> void:
	# As the platformer's coin: length 1.0, last key at 1.0005 (never played).
	var a: Animation = Animation.new()
	a.length = 1.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	a.track_insert_key(t, 0.0, 0.0)
	a.track_insert_key(t, 1.0005, 1.0)
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 1.0], [0.0, 0.5])
	)
	assert_true(result.is_ok(), result.message)
	assert_almost_eq(a.track_get_key_time(t, 1), 0.5005, 1e-9, "it stays past the end")


func test_length_holds_the_last_key() -> void:
	var a: Animation = Animation.new()
	a.length = 1.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	a.track_insert_key(t, 0.0, 0.0)
	a.track_insert_key(t, 1.0, 1.0)
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		a, Fixtures.time_map([0.0, 1.0], [0.0, 1.0000001])
	)
	assert_true(result.is_ok(), result.message)
	assert_true(a.track_get_key_time(t, 1) <= a.length, "the last key plays")


func test_a_plan_for_a_changed_animation_is_refused() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 3.0])
	var planned: DragimationRetimePlan = DragimationRetimer.plan(a, m)
	assert_true(planned.is_ok(), planned.message)
	a.track_set_key_time(0, 1, a.track_get_key_time(0, 1) + 0.01)
	var changed: Array = Fixtures.dump(a)
	var outcome: DragimationOutcome = DragimationRetimer.apply(a, planned)
	assert_eq(outcome.error, ERR_INVALID_DATA)
	assert_has(outcome.message, "changed since")
	assert_eq(Fixtures.dump(a), changed, "nothing moved")
	assert_eq(DragimationRetimer.revert(a, planned).error, ERR_INVALID_DATA, "not applied")
	var b: Animation = Fixtures.every_track_kind()
	var for_b: DragimationRetimePlan = DragimationRetimer.plan(b, m)
	b.remove_track(b.get_track_count() - 1)
	assert_eq(DragimationRetimer.apply(b, for_b).error, ERR_INVALID_DATA, "a track removed")
	var c: Animation = Fixtures.every_track_kind()
	var for_c: DragimationRetimePlan = DragimationRetimer.plan(c, m)
	c.bezier_track_set_key_value(5, 0, 42.0)
	assert_eq(DragimationRetimer.apply(c, for_c).error, ERR_INVALID_DATA, "a bezier value edited")
	var refused: DragimationRetimePlan = DragimationRetimer.plan(null, m)
	assert_eq(DragimationRetimer.apply(c, refused).error, ERR_UNCONFIGURED)


# Keys at i / rate over clips up to an hour: an identity map leaves every key
# time and the length bit for bit. Godot itself cannot hold an hour at 240 Hz
# (it merges keys within 1e-5 of their time: 36 ms there), so that is refused.
func test_identity_keeps_long_dense_clips_bit_for_bit() -> void:
	var clips: Array[Vector2] = [Vector2(600, 120), Vector2(3600, 24)]
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 14
	for i: int in 4:
		clips.append(Vector2(rng.randf_range(1.0, 900.0), [24, 30, 60, 120][i]))
	for clip: Vector2 in clips:
		var a: Animation = _clip(clip.x, clip.y)
		var keys: PackedFloat64Array = Fixtures.times(a, 0)
		var length: float = a.length
		var result: DragimationRetimePlan = DragimationRetimer.retime(
			a, Fixtures.time_map([0.0, a.length], [0.0, a.length])
		)
		assert_true(result.is_ok(), result.message)
		assert_eq(
			Fixtures.times(a, 0), keys, "%s s at %d Hz: key times bit for bit" % [clip.x, clip.y]
		)
		assert_eq(a.length, length, "and the length")
	var hour: Animation = _clip(3600.0, 240.0)
	var refused: DragimationRetimePlan = DragimationRetimer.retime(
		hour, Fixtures.time_map([0.0, 3600.0], [0.0, 3600.0])
	)
	assert_eq(refused.error, ERR_INVALID_DATA)
	assert_has(refused.message, "too close together")


func _clip(seconds: float, rate: float) -> Animation:
	var a: Animation = Animation.new()
	var n: int = roundi(seconds * rate) + 1
	a.length = (n - 1) / rate
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	# Through the track's keys property, as a scene file loads them: inserting
	# 864k keys one by one would merge the ones Godot finds too close.
	var times: PackedFloat32Array = PackedFloat32Array()
	var values: Array = []
	times.resize(n)
	values.resize(n)
	for i: int in n:
		times[i] = i / rate
		values[i] = float(i)
	var transitions: PackedFloat32Array = PackedFloat32Array()
	transitions.resize(n)
	transitions.fill(1.0)
	a.set(
		"tracks/0/keys", {"times": times, "transitions": transitions, "values": values, "update": 0}
	)
	return a


func test_length_and_start_come_from_the_keys_inside_the_clip() -> void:
	# Keys before the clip's start, inside it and past its end: the new length
	# holds the last key that was inside (as a scan of every key finds it),
	# whatever the keys outside do.
	var a: Animation = Animation.new()
	a.length = 2.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	for at: float in [-0.5, -0.1, 0.0, 0.7, 1.3, 2.0, 2.4, 3.0]:
		a.track_insert_key(t, at, at)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 0.4, 3.1])
	var result: DragimationRetimePlan = DragimationRetimer.plan(a, m)
	assert_true(result.is_ok(), result.message)
	var entry: RefCounted = result.tracks[0]
	var end: float = m.playback_at(a.length)
	for k: int in entry.old_times.size():
		if entry.old_times[k] >= 0.0 and entry.old_times[k] <= a.length:
			end = maxf(end, entry.new_times[k])
	assert_eq(result.new_length, DragimationRetimer._stored_length(end), "the scan's length")
	# The keys before 0 stay before it and are no reason to refuse.
	assert_true(entry.new_times[0] < 0.0 and entry.new_times[1] < 0.0)
	# No key inside the clip: the length is where the map puts the old one.
	var outside: Animation = Animation.new()
	outside.length = 1.0
	var u: int = outside.add_track(Animation.TYPE_VALUE)
	outside.track_set_path(u, "N:x")
	outside.track_insert_key(u, 1.5, 1.0)
	var plain: DragimationRetimePlan = DragimationRetimer.plan(
		outside, Fixtures.time_map([0.0, 1.0], [0.0, 0.5])
	)
	assert_true(plain.is_ok(), plain.message)
	assert_eq(plain.new_length, DragimationRetimer._stored_length(0.5))


func test_each_track_kind_saves_as_the_key_by_key_rebuild_does() -> void:
	# The retimer reads some kinds' keys whole; the saved resource must be the
	# one a rebuild reading every key by itself gives, byte for byte, for each
	# track kind alone, and applying then reverting must save the original.
	var source: Animation = Fixtures.every_track_kind()
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var original: PackedByteArray = _saved(source, "original")
	for t: int in source.get_track_count():
		var kind: String = "track %d (type %d)" % [t, source.track_get_type(t)]
		var fast: Animation = source.duplicate()
		var slow: Animation = source.duplicate()
		var scope: PackedInt32Array = PackedInt32Array([t])
		var plan: DragimationRetimePlan = DragimationRetimer.plan(fast, m, 0.0, scope)
		assert_true(plan.is_ok(), plan.message)
		assert_true(DragimationRetimer.apply(fast, plan).is_ok(), kind)
		_rebuild_key_by_key(slow, DragimationRetimer.plan(slow, m, 0.0, scope))
		assert_eq(_saved(fast, "fast"), _saved(slow, "slow"), kind + " saves the same bytes")
		assert_eq(Fixtures.dump(fast), Fixtures.dump(slow), kind + " holds the same keys")
		assert_true(DragimationRetimer.revert(fast, plan).is_ok(), kind)
		assert_eq(_saved(fast, "reverted"), original, kind + " reverts to the original bytes")
		if source.track_get_key_count(t) == 0:
			continue
		# A refused revert (the plan no longer matches) writes nothing.
		var before: PackedByteArray = _saved(fast, "before")
		assert_false(DragimationRetimer.revert(fast, plan).is_ok(), kind + " refused")
		assert_eq(_saved(fast, "after"), before, kind + ": a refusal changes nothing")


# The retime as one call per key would do it: every value and transition read
# by itself, the keys removed from the last and inserted again.
func _rebuild_key_by_key(a: Animation, plan: DragimationRetimePlan) -> void:
	for entry: RefCounted in plan.tracks:
		var values: Array = []
		var transitions: Array = []
		for k: int in entry.new_times.size():
			values.append(
				(
					entry.new_bezier[k]
					if not entry.new_bezier.is_empty()
					else a.track_get_key_value(entry.track, k)
				)
			)
			transitions.append(a.track_get_key_transition(entry.track, k))
		for k: int in range(entry.new_times.size() - 1, -1, -1):
			a.track_remove_key(entry.track, k)
		for k: int in entry.new_times.size():
			a.track_insert_key(entry.track, entry.new_times[k], values[k], transitions[k])
	a.length = plan.new_length


func _saved(a: Animation, name: String) -> PackedByteArray:
	var path: String = "user://test_retimer_%s.tres" % name
	assert_eq(ResourceSaver.save(a, path), OK, "saved")
	var bytes: PackedByteArray = FileAccess.get_file_as_bytes(path)
	DirAccess.remove_absolute(ProjectSettings.globalize_path(path))
	return bytes
