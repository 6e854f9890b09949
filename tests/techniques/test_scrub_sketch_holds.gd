extends "res://tests/runner/test_case.gd"
## Rests and held poses for a scrub and a sketch, by the
## same rule as the drag (test_react_and_holds.gd): a rest where the motion
## stands still gives that stretch the time rested; a pause with Shift held
## mid-motion holds the pose there (a key pair), undone and reset exactly.
## Scripted pointers at 1000 Hz.

const Fixtures := preload("res://tests/support/fixtures.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const ReactAndHolds := preload("res://tests/techniques/test_react_and_holds.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const ScreenPath := preload("res://addons/dragimation/path/screen_path.gd")
const EVENT_RATE: float = 1000.0

var _path_times: PackedFloat64Array = PackedFloat64Array()


func test_a_scrub_rest_where_the_motion_stands_still_gives_that_stretch_the_rest() -> void:
	var scene: Node = add_child_autofree(ReactAndHolds._still_in_the_middle())
	var animation: Animation = (scene.get_node("Player") as AnimationPlayer).get_animation(&"pause")
	var scrub: DragimationScrubPerformance = _scrub_over(scene, true)
	# To the still pose (0.5 s) in 0.5 s, 0.8 s rest, across the stretch
	# (to 1 s) in 0.25 s and on to 1.5 s in 0.25 s.
	var map: DragimationTimeMap = _scrub_with_rest(scrub, 100.0, false)
	assert_almost_eq(map.playback_at(0.5), 0.5, 0.003, "reaches the still pose at 0.5 s")
	assert_almost_eq(map.playback_at(0.75), 1.025, 0.003, "plays evenly through the time there")
	assert_almost_eq(map.playback_at(1.0), 1.55, 0.003, "leaves it when the playhead does")
	assert_almost_eq(map.playback_at(1.5), 1.8, 0.003)
	assert_eq(scrub.get_held_poses().size(), 0, "no Shift: no held pose")
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var turn: PackedFloat64Array = Fixtures.times(animation, 1)
	assert_almost_eq(turn[1], 0.71, 0.003, "what moves while the ball stands still")
	assert_almost_eq(turn[2], 1.34, 0.003, "plays through the rest")


func test_a_scrub_rest_without_the_path_holds_where_it_rested() -> void:
	# The same scrub, not told where the feature stands still: the rest
	# holds 0.5 s, and the still stretch plays at the scrub's pace after it.
	var scene: Node = add_child_autofree(ReactAndHolds._still_in_the_middle())
	var map: DragimationTimeMap = _scrub_with_rest(_scrub_over(scene, false), 100.0, false)
	assert_almost_eq(map.source_at(1.0), 0.5, 0.003, "held through the rest")
	assert_almost_eq(map.playback_at(0.75), 1.425, 0.003)
	assert_almost_eq(map.playback_at(1.0), 1.55, 0.003)


func test_a_scrub_rest_near_the_still_stretch_is_given_to_it() -> void:
	# Resting 3 px (15 ms of source) before the still pose still gives it the rest.
	var scene: Node = add_child_autofree(ReactAndHolds._still_in_the_middle())
	var map: DragimationTimeMap = _scrub_with_rest(_scrub_over(scene, true), 97.0, false)
	assert_almost_eq(map.playback_at(0.5), 0.5, 0.003, "the stretch starts with the rest")
	var leaves: float = 1.3 + 0.25 * 103.0 / 100.0
	assert_almost_eq(map.playback_at(1.0), leaves, 0.003, "and ends when the playhead leaves it")
	assert_almost_eq(map.playback_at(0.75), 0.5 * (0.5 + leaves), 0.003, "evenly between")


func test_a_scrub_rest_away_from_the_still_stretch_is_a_hold() -> void:
	var scene: Node = add_child_autofree(ReactAndHolds._still_in_the_middle())
	var map: DragimationTimeMap = _scrub_with_rest(_scrub_over(scene, true), 50.0, false)
	assert_almost_eq(map.source_at(0.9), 0.25, 0.003, "held at 0.25 s through the rest")


func test_a_scrub_pause_with_shift_held_is_a_held_pose() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	var scrub: DragimationScrubPerformance = _scrub_over(scene, true)
	var map: DragimationTimeMap = _scrub_with_rest(scrub, 50.0, true)
	var held: PackedFloat64Array = scrub.get_held_poses()
	assert_eq(held.size(), 1, "one pause with Shift held")
	if held.size() != 1:
		return
	assert_almost_eq(held[0], 0.25, 0.005, "the pose where the playhead paused")
	var span: PackedFloat64Array = HeldPoses.hold_at(map, held[0])
	assert_eq(span.size(), 2, "the map holds it")
	if span.size() == 2:
		assert_almost_eq(span[0], 0.5, 0.003, "from the arrival")
		assert_almost_eq(span[1], 1.3, 0.003, "to the departure")


func test_a_scrub_pause_with_shift_held_at_a_still_stretch_stays_a_held_pose() -> void:
	var scene: Node = add_child_autofree(ReactAndHolds._still_in_the_middle())
	var scrub: DragimationScrubPerformance = _scrub_over(scene, true)
	var map: DragimationTimeMap = _scrub_with_rest(scrub, 100.0, true)
	assert_eq(scrub.get_held_poses().size(), 1)
	assert_almost_eq(map.source_at(1.0), 0.5, 0.003, "held, not spread")


func test_a_scrub_pause_without_shift_keys_no_pose() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	var scrub: DragimationScrubPerformance = _scrub_over(scene, true)
	_scrub_with_rest(scrub, 50.0, false)
	assert_eq(scrub.get_held_poses().size(), 0)


func test_a_scrub_still_path_that_does_not_fit_is_refused() -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(0.0, 100.0, 0.0, 1.0), scrub.failure().message)
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 1.0])
	assert_false(scrub.set_still_path(times, PackedVector3Array([Vector3.ZERO])))
	assert_has(scrub.failure().message, "different number")
	assert_false(
		scrub.set_still_path(times, PackedVector3Array([Vector3.ZERO, Vector3(NAN, 0, 0)]))
	)
	assert_has(scrub.failure().message, "finite")
	var nowhere: PackedVector3Array = PackedVector3Array([Vector3.ONE, Vector3.ONE])
	assert_true(scrub.set_still_path(times, nowhere), "a feature that never moves")
	assert_true(scrub.begin(0.0, 0.0), scrub.failure().message)
	for e: int in range(1, 101):
		scrub.motion(0.5 * e, e / EVENT_RATE)
	for e: int in range(1, 101):
		scrub.motion(50.0 + 0.5 * e, 0.6 + e / EVENT_RATE)
	var map: DragimationTimeMap = scrub.finish()
	assert_not_null(map, scrub.failure().message)
	assert_almost_eq(map.source_at(0.3), 0.5, 0.003, "a plain hold: nothing stands still")


func test_a_sketch_rest_where_the_motion_stands_still_gives_that_stretch_the_rest() -> void:
	var scene: Node = add_child_autofree(ReactAndHolds._still_in_the_middle())
	var player: AnimationPlayer = scene.get_node("Player")
	var animation: Animation = player.get_animation(&"pause")
	var sketch: DragimationSketchPerformance = _sketch_over(scene, &"pause")
	# 0.5 s to 3 px before the still point, 0.8 s resting there, 0.5 s on.
	# (A rest right at the still point is the match's own: it spreads the
	# pen's time from the stretch's first sample to the one after it.)
	assert_true(sketch.begin(Vector2(100, 400), 10.0), sketch.failure().message)
	for e: int in range(1, 501):
		sketch.motion(Vector2(100.0 + 0.394 * e, 400), 10.0 + e / EVENT_RATE)
	for e: int in range(1, 501):
		sketch.motion(Vector2(297.0 + 0.406 * e, 400), 11.3 + e / EVENT_RATE)
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_true(sketch.is_matched(), "a straight path and stroke match")
	var map: DragimationTimeMap = sketch.finish(0.0, animation.length)
	assert_not_null(map, sketch.failure().message)
	if map == null:
		return
	# As for the drag: held from where the pen rested (0.4925 s, 3 px
	# before the still pose) at 0.5 s to the stretch's end (1 s) at 1.3 s.
	var spread: Callable = func(s: float) -> float: return 0.5 + 0.8 * (s - 0.4925) / 0.5075
	assert_almost_eq(map.playback_at(0.4925), 0.5, 0.003, "arrives when the rest starts")
	assert_almost_eq(map.playback_at(0.75), spread.call(0.75), 0.003, "spread over the rest")
	assert_almost_eq(map.playback_at(1.0), 1.3, 0.003, "leaves it when the rest ends")
	assert_almost_eq(map.playback_at(1.5), 1.8, 0.003)
	assert_eq(sketch.get_held_poses().size(), 0, "no Shift: no held pose")
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var turn: PackedFloat64Array = Fixtures.times(animation, 1)
	assert_almost_eq(turn[1], spread.call(0.6), 0.003, "what moves while the ball stands still")
	assert_almost_eq(turn[2], spread.call(0.9), 0.003, "plays through the rest")


func test_a_sketch_pause_with_shift_held_is_a_held_pose_and_reverts_exactly() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	var animation: Animation = (scene.get_node("Player") as AnimationPlayer).get_animation(
		&"bounce"
	)
	var before: Array = Fixtures.dump(animation)
	var sketch: DragimationSketchPerformance = _sketch_over(scene, &"bounce")
	var map: DragimationTimeMap = _sketch_with_pause(sketch, true)
	if map == null:
		return
	var held: PackedFloat64Array = sketch.get_held_poses()
	assert_eq(held.size(), 1, "one pause with Shift held")
	if held.size() != 1:
		return
	assert_almost_eq(held[0], 0.25, 0.005, "the matched source time of the pause")
	var span: PackedFloat64Array = HeldPoses.hold_at(map, held[0])
	assert_eq(span.size(), 2, "the map holds it")
	if span.size() != 2:
		return
	assert_almost_eq(span[0], 0.25, 0.003, "from the arrival")
	assert_almost_eq(span[1], 0.75, 0.003, "to the departure")
	var pose: Vector2 = animation.value_track_interpolate(0, held[0])
	var planned: DragimationOutcome = TimingPass.plan(
		animation, map, Fixtures.options({"holds": held, "technique": "sketch"})
	)
	assert_eq(planned.error, OK, planned.message)
	assert_true(TimingPass.apply(animation, planned.value).is_ok())
	assert_eq(animation.track_get_key_count(0), 7, "the five keys and the pair")
	var mid: Vector2 = animation.value_track_interpolate(0, 0.5 * (span[0] + span[1]))
	assert_almost_eq(mid, pose, 1e-3, "held through the pause")
	assert_true(TimingPass.revert(animation, planned.value).is_ok())
	assert_eq(Fixtures.dump(animation), before, "undo: exactly as before")
	assert_true(TimingPass.apply(animation, planned.value).is_ok())
	var reset: DragimationOutcome = TimingPass.reset_all(animation)
	assert_eq(reset.error, OK, reset.message)
	assert_true(TimingPass.apply(animation, reset.value).is_ok())
	assert_eq(Fixtures.dump(animation), before, "Reset timing removes the pair")


func test_a_sketch_pause_without_shift_keys_no_pose() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	var sketch: DragimationSketchPerformance = _sketch_over(scene, &"bounce")
	var map: DragimationTimeMap = _sketch_with_pause(sketch, false)
	if map == null:
		return
	assert_eq(sketch.get_held_poses().size(), 0)
	assert_true(HeldPoses.hold_at(map, 0.25).is_empty(), "the match spreads the pause")


# The scene's "Player" clip over a 200 px/s bar (bar 0..length*200); with
# still_path, told the feature's path to find where it stands still.
func _scrub_over(scene: Node, still_path: bool) -> DragimationScrubPerformance:
	var player: AnimationPlayer = scene.get_node("Player")
	var name: StringName = player.get_animation_list()[0]
	var length: float = player.get_animation(name).length
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(0.0, 200.0 * length, 0.0, length), scrub.failure().message)
	if still_path:
		var sampled: DragimationSampledPath = DragimationPathSampler.sample(
			player, name, scene.get_node("Ball")
		)
		assert_true(sampled.is_ok(), sampled.message)
		assert_true(scrub.set_still_path(sampled.times, sampled.points), scrub.failure().message)
	return scrub


# Scrubs from 0 to x in 0.5 s (x / 200 s of source), rests 0.8 s (Shift held
# through it when shift), then 200 px more in 0.5 s. Returns the map.
func _scrub_with_rest(
	scrub: DragimationScrubPerformance, x: float, shift: bool
) -> DragimationTimeMap:
	assert_true(scrub.begin(0.0, 10.0), scrub.failure().message)
	for e: int in range(1, 501):
		scrub.motion(x * e / 500.0, 10.0 + e / EVENT_RATE)
	if shift:
		scrub.mark_shift(true, 10.6)
		scrub.mark_shift(false, 11.1)
	for e: int in range(1, 501):
		scrub.motion(x + 200.0 * e / 500.0, 11.3 + e / EVENT_RATE)
	var map: DragimationTimeMap = scrub.finish()
	assert_not_null(map, scrub.failure().message)
	return map


func _sketch_over(scene: Node, name: StringName) -> DragimationSketchPerformance:
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		scene.get_node("Player"), name, scene.get_node("Ball")
	)
	assert_true(sampled.is_ok(), sampled.message)
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in sampled.points:
		screen.append(Vector2(p.x, p.y))
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(sampled.times, screen), sketch.failure().message)
	_path_times = sampled.times
	return sketch


# Traces the bounce: to source 0.25 s in 0.25 s, a 0.5 s pause (Shift held
# through it when shift), on to the end (2 s) in 1.75 s. Returns the map.
func _sketch_with_pause(sketch: DragimationSketchPerformance, shift: bool) -> DragimationTimeMap:
	var points: PackedVector2Array = sketch.get_points(DragimationSketchPerformance.Which.PATH)
	var at: Callable = func(s: float) -> Vector2: return ScreenPath.point_at(points, _path_times, s)
	assert_true(sketch.begin(at.call(0.0), 10.0), sketch.failure().message)
	for e: int in range(1, 251):
		sketch.motion(at.call(e / EVENT_RATE), 10.0 + e / EVENT_RATE)
	if shift:
		sketch.mark_shift(true, 10.4)
		sketch.mark_shift(false, 10.7)
	for e: int in range(1, 1751):
		sketch.motion(at.call(0.25 + e / EVENT_RATE), 10.75 + e / EVENT_RATE)
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_true(sketch.is_matched(), "the traced path matches: %d" % sketch.mismatch())
	var map: DragimationTimeMap = sketch.finish(0.0, 2.0)
	assert_not_null(map, sketch.failure().message)
	return map
