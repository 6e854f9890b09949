extends "res://tests/runner/test_case.gd"
## Scrubbing: a scripted scrub that follows a known target timing reproduces
## it; backwards motion is ignored; positions land between frames.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
## A timeline 600 px wide from x = 100 showing the 2 s animation.
const X0: float = 100.0
const X1: float = 700.0


func test_perfect_scrub_reaches_the_target_timing() -> void:
	var animation: Animation = _animation()
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(X0, X1, 0.0, animation.length), scrub.failure().message)
	assert_true(scrub.begin(X0, 20.0))
	var events: int = ceili(TARGET_KEYS[-1] * 1000.0)
	for e: int in range(1, events + 1):
		var p: float = e / 1000.0
		scrub.motion(scrub.x_at(TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)), 20.0 + p)
	var map: DragimationTimeMap = scrub.finish()
	assert_not_null(map, scrub.failure().message)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	for i: int in SOURCE_KEYS.size():
		assert_almost_eq(animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.001, "key %d" % i)


func test_backwards_motion_is_ignored() -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(X0, X1, 0.0, 2.0))
	assert_true(scrub.begin(X0 + 150.0, 0.0))
	assert_almost_eq(scrub.get_source_time(), 0.5, 1e-9)
	assert_almost_eq(scrub.motion(X0 + 300.0, 0.1), 1.0, 1e-9)
	assert_almost_eq(scrub.motion(X0 + 60.0, 0.2), 1.0, 1e-9, "moving left does not go back")
	assert_almost_eq(scrub.motion(X0 + 450.0, 0.3), 1.5, 1e-9)
	var map: DragimationTimeMap = scrub.finish()
	var source: PackedFloat64Array = map.get_source()
	for i: int in range(1, source.size()):
		assert_true(source[i] >= source[i - 1])
	assert_almost_eq(map.playback_at(0.25), 0.25, 1e-9, "keys before the scrubbed range stay")


func test_sub_frame_positions() -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(X0, X1, 0.0, 2.0))
	# One pixel is 2 s / 600 px = 3.3 ms, a tenth of a 30 fps frame.
	var t: float = scrub.time_at(X0 + 101.0)
	var frame: float = t * 30.0
	assert_gt(frame - floorf(frame), 0.05, "between frames, not snapped")
	assert_lt(frame - floorf(frame), 0.95)
	assert_almost_eq(t, 101.0 * 2.0 / 600.0, 1e-12)


func test_bad_timelines_and_empty_scrubs() -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_false(scrub.setup(10.0, 10.0, 0.0, 2.0))
	assert_eq(scrub.failure().error, ERR_INVALID_PARAMETER)
	assert_has(scrub.failure().message, "no width")
	assert_false(scrub.setup(0.0, 100.0, 0.0, 0.0))
	assert_has(scrub.failure().message, "no length")
	assert_true(scrub.setup(0.0, 100.0, 0.0, 2.0))
	assert_true(scrub.failure().is_ok(), "a call that succeeds clears the failure")
	assert_eq(scrub.failure().message, "")
	assert_null(scrub.finish(), "nothing in progress")
	assert_eq(scrub.failure().error, ERR_UNCONFIGURED)
	assert_true(scrub.begin(50.0, 0.0))
	assert_null(scrub.finish())
	assert_eq(scrub.failure().error, ERR_INVALID_DATA)
	assert_has(scrub.failure().message, "did not move")


func test_half_speed_scrub() -> void:
	var animation: Animation = _animation()
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.acting_speed = 0.5
	assert_true(scrub.setup(X0, X1, 0.0, 2.0))
	assert_true(scrub.begin(X0, 0.0))
	for e: int in range(1, 4001):
		scrub.motion(scrub.x_at(e / 2000.0), e / 1000.0)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, scrub.finish())
	assert_true(result.is_ok(), result.message)
	assert_almost_eq(
		animation.track_get_key_time(0, 4), 2.0, 0.001, "4 s acted at 0.5x play in 2 s"
	)


func _animation() -> Animation:
	var a: Animation = Animation.new()
	a.length = 2.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Ball:position:x")
	for i: int in SOURCE_KEYS.size():
		a.track_insert_key(t, SOURCE_KEYS[i], float(i))
	return a
