extends "res://tests/runner/test_case.gd"
## Acted in-betweens: keys added where the acted timing departs from the
## interpolation between retimed keys, so every frame's pose follows the
## performance; recorded, reset and undone with the pass.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const STEP: float = 0.1


func test_every_frame_follows_the_performance() -> void:
	var a: Animation = _blocking()
	var m: DragimationTimeMap = _ease()
	var plain: Animation = _blocking()
	TimingPass.apply(plain, TimingPass.plan(plain, m).value)
	assert_gt(_worst_departure(plain, m), 1.0, "without in-betweens the ease is lost")
	var planned: DragimationOutcome = TimingPass.plan(
		a, m, Fixtures.options({"inbetweens": 0.01, "inbetween_step": STEP})
	)
	assert_eq(planned.error, OK, planned.message)
	assert_gt(planned.value.added.size(), 0)
	TimingPass.apply(a, planned.value)
	# Pose = 10 * source time, so 0.01 s of source is 0.1 in value.
	assert_lt(_worst_departure(a, m), 0.1 + 1e-9, "every frame within the tolerance")
	assert_eq(a.track_get_key_value(0, 0), 0.0, "the blocking keys keep their values")
	assert_eq(a.track_get_key_value(0, a.track_get_key_count(0) - 1), 20.0)


func test_zero_tolerance_keys_where_the_timing_bends() -> void:
	var a: Animation = _blocking()
	var m: DragimationTimeMap = _ease()
	var planned: DragimationOutcome = TimingPass.plan(
		a, m, Fixtures.options({"inbetweens": 0.0, "inbetween_step": STEP})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	# The acted map bends at 0.9, 1.5 and 1.8 s (frames): keys there make the
	# interpolation follow it exactly, so no other frame needs one.
	var times: PackedFloat64Array = Fixtures.times(a, 0)
	assert_eq(times.size(), 5, str(times))
	for i: int in 5:
		assert_almost_eq(times[i], [0.0, 0.9, 1.5, 1.8, 2.0][i], 1e-9)
	assert_lt(_worst_departure(a, m), 1e-6)


func test_reset_and_undo_remove_them() -> void:
	var a: Animation = _blocking()
	var before: Array = Fixtures.dump(a)
	var planned: DragimationOutcome = TimingPass.plan(
		a, _ease(), Fixtures.options({"inbetweens": 0.01, "inbetween_step": STEP})
	)
	TimingPass.apply(a, planned.value)
	var with_keys: Array = Fixtures.dump(a)
	TimingPass.revert(a, planned.value)
	assert_eq(Fixtures.dump(a), before, "undo removes the in-betweens and puts the keys back")
	TimingPass.apply(a, planned.value)
	assert_eq(Fixtures.dump(a), with_keys, "redo")
	var timing: DragimationTiming = DragimationTiming.read(a).value
	assert_true(timing.check(a).is_ok(), timing.check(a).message)
	assert_eq(timing.tracks[0].added.count(1), planned.value.added.size())
	# A later pass moves the in-betweens like any key; a reset still removes them.
	var later: DragimationOutcome = TimingPass.plan(a, Fixtures.time_map([0.0, 2.0], [0.0, 3.0]))
	assert_eq(later.error, OK, later.message)
	TimingPass.apply(a, later.value)
	assert_true(DragimationTiming.read(a).value.check(a).is_ok())
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), before, "reset: the authored keys exactly, nothing added")
	TimingPass.revert(a, reset.value)
	assert_eq(a.track_get_key_count(0), 2 + planned.value.added.size(), "undo of the reset")
	assert_true(DragimationTiming.read(a).value.check(a).is_ok())


func test_tracks_that_do_not_blend_get_none() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.5, 3.0], [0.0, 2.5, 3.0])
	var planned: DragimationOutcome = TimingPass.plan(a, m, Fixtures.options({"inbetweens": 0.0}))
	assert_eq(planned.error, OK, planned.message)
	var tracks: Dictionary = {}
	for key: RefCounted in planned.value.added:
		tracks[key.track] = true
	# 0 discrete value, 5 bezier, 6 method, 7 audio, 8 animation, 9 no keys.
	# The blend shape's keys (0.5, 1.5 s) lie in one straight stretch of the
	# map: interpolation already follows it there.
	assert_eq(tracks.keys(), [1, 2], "position (cubic) and rotation only")
	TimingPass.apply(a, planned.value)
	assert_true(DragimationTiming.read(a).value.check(a).is_ok())


func test_bad_options_are_refused() -> void:
	var a: Animation = _blocking()
	var before: Array = Fixtures.dump(a)
	for bad: Dictionary in [
		{"inbetweens": NAN},
		{"inbetweens": -0.1},
		{"inbetweens": INF},
		{"inbetweens": 0.1, "inbetween_step": -0.1},
		{"inbetweens": 0.1, "inbetween_step": INF},
		{"inbetweens": 0.1, "inbetween_step": NAN},
		{"snap_step": NAN},
		{"snap_step": -0.1},
		{"snap_step": INF},
	]:
		var refused: DragimationOutcome = TimingPass.plan(a, _ease(), Fixtures.options(bad))
		assert_eq(refused.error, ERR_INVALID_PARAMETER, str(bad))
		assert_false(refused.message.is_empty())
	assert_eq(Fixtures.dump(a), before)


# Largest difference, over the frames, between the pose shown and the pose
# of the acted source time (the original pose is 10 * source).
func _worst_departure(a: Animation, m: DragimationTimeMap) -> float:
	var worst: float = 0.0
	for frame: int in 21:
		var f: float = frame * STEP
		var shown: float = a.value_track_interpolate(0, f)
		worst = maxf(worst, absf(shown - 10.0 * clampf(m.source_at(f), 0.0, 2.0)))
	return worst


# Two blocking keys, 0 at 0 s and 20 at 2 s, linear.
func _blocking() -> Animation:
	var a: Animation = Animation.new()
	a.length = 2.0
	a.step = STEP
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Ball:x")
	a.track_insert_key(t, 0.0, 0.0)
	a.track_insert_key(t, 2.0, 20.0)
	return a


# Slow in, then fast: the first half of the motion takes 1.5 s of 2.
func _ease() -> DragimationTimeMap:
	return Fixtures.time_map([0.0, 0.5, 1.0, 1.5, 2.0], [0.0, 0.9, 1.5, 1.8, 2.0])
