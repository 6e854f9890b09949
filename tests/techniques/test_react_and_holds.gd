extends "res://tests/runner/test_case.gd"
## Re-acting a part of a timing (a drag pressed anywhere on the path, a scrub
## pressed anywhere on the bar), rests where the motion stands still, and
## held poses (a pause with Shift held): scripted
## performers, the recorded map and the retimed keys.

const Fixtures := preload("res://tests/support/fixtures.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const EVENT_RATE: float = 1000.0

var _player: AnimationPlayer
var _ball: Node2D


func before_each() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = scene.get_node("Player")
	_ball = scene.get_node("Ball")


func test_a_press_on_the_path_starts_at_the_nearest_point() -> void:
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	# The bounce touches down at (400, 400) at 1 s; the feature shows 0 s.
	assert_almost_eq(drag.start_time_for(Vector2(400, 410), 0.0), 1.0, 1e-3)
	assert_true(drag.begin(Vector2(400, 410), 0.0, 5.0), drag.failure().message)
	assert_almost_eq(drag.get_source_time(), 1.0, 0.01, "the drag starts at 1 s, not at 0")
	assert_almost_eq(drag.get_active_point(), Vector2(400, 400), 2.0)


func test_a_press_on_the_feature_starts_at_the_feature() -> void:
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	# 20 px along the path from the feature at 0.5 s: still the feature's press.
	assert_eq(drag.start_time_for(Vector2(250, 170), 0.5), 0.5)


func test_a_press_away_from_the_path_starts_nothing() -> void:
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	assert_true(is_nan(drag.start_time_for(Vector2(400, 100), 0.0)))
	assert_false(drag.begin(Vector2(400, 100), 0.0, 0.0))
	assert_has(drag.failure().message, "not near")
	assert_true(is_nan(drag.start_time_for(Vector2(NAN, 400), 0.0)), "no NaN press")


func test_where_the_path_passes_twice_the_pass_nearest_the_shown_time() -> void:
	# A loop that crosses itself at (200/3, 0): at 2/3 s and at 2 2/3 s.
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 2.0, 3.0])
	var points: PackedVector2Array = PackedVector2Array(
		[Vector2(0, 0), Vector2(100, 0), Vector2(100, 100), Vector2(50, -50)]
	)
	assert_true(drag.setup(times, points), drag.failure().message)
	var cross: Vector2 = Vector2(200.0 / 3.0, 0.0)
	assert_almost_eq(drag.start_time_for(cross, 0.0), 2.0 / 3.0, 1e-6)
	assert_almost_eq(drag.start_time_for(cross, 1.5), 2.0 / 3.0, 1e-6)
	assert_almost_eq(drag.start_time_for(cross, 2.2), 2.0 + 2.0 / 3.0, 1e-6)
	assert_almost_eq(drag.start_time_for(cross, 3.0), 2.0 + 2.0 / 3.0, 1e-6)


func test_a_partial_drag_keeps_the_keys_before_and_shifts_those_after() -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	# From the touch-down (1 s) to the second apex (1.5 s), acted in 1 s.
	assert_true(drag.begin(Vector2(400, 400), 0.0, 10.0), drag.failure().message)
	var events: int = int(EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = float(e) / EVENT_RATE
		drag.motion(Vector2(400, 400).lerp(Vector2(500, 250), p), 10.0 + p)
	var map: DragimationTimeMap = drag.finish(0.0, animation.length)
	assert_not_null(map, drag.failure().message)
	assert_almost_eq(map.get_source()[map.get_source().size() - 2], 1.5, 0.01)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got[0], 0.0, "before the acted range: exactly")
	assert_eq(got[1], 0.5, "before the acted range: exactly")
	assert_eq(got[2], 1.0, "the start of the range: exactly")
	assert_almost_eq(got[3], 2.0, 0.005, "0.5 s acted in 1 s")
	# The acted range ends where the drag did (the tuple before the clip's end).
	var end: int = map.get_source().size() - 2
	var change: float = map.get_playback()[end] - map.get_source()[end]
	assert_almost_eq(got[4] - 2.0, change, 1e-9, "after the range: shifted by its change")
	assert_almost_eq(animation.length, 2.5, 0.005)


func test_a_partial_scrub_keeps_the_keys_before_and_shifts_those_after() -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(0.0, 200.0, 0.0, 2.0), scrub.failure().message)
	# Pressed at 1 s on the bar, dragged to 1.5 s in 1 s.
	assert_true(scrub.begin(100.0, 10.0), scrub.failure().message)
	for e: int in range(1, int(EVENT_RATE) + 1):
		var p: float = float(e) / EVENT_RATE
		scrub.motion(100.0 + 50.0 * p, 10.0 + p)
	var map: DragimationTimeMap = scrub.finish()
	assert_not_null(map, scrub.failure().message)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got[0], 0.0)
	assert_eq(got[1], 0.5)
	assert_eq(got[2], 1.0)
	assert_almost_eq(got[3], 2.0, 0.005)
	assert_almost_eq(got[4] - 2.0, got[3] - 1.5, 1e-9, "after the range: the same shift")


func test_a_rest_where_the_motion_stands_still_gives_that_stretch_the_rest() -> void:
	var scene: Node = add_child_autofree(_still_in_the_middle())
	var player: AnimationPlayer = scene.get_node("Player")
	var animation: Animation = player.get_animation(&"pause")
	var drag: DragimationDragPerformance = _drag_over(player, &"pause", scene.get_node("Ball"))
	assert_true(drag.begin(Vector2(100, 400), 0.0, 10.0), drag.failure().message)
	# 0.5 s to the still point, 0.8 s resting there (no events), 0.5 s on.
	for e: int in range(1, 501):
		drag.motion(Vector2(100.0 + 0.4 * e, 400), 10.0 + e / EVENT_RATE)
	for e: int in range(1, 501):
		drag.motion(Vector2(300.0 + 0.4 * e, 400), 11.3 + e / EVENT_RATE)
	var map: DragimationTimeMap = drag.finish(0.0, animation.length)
	assert_not_null(map, drag.failure().message)
	assert_almost_eq(map.playback_at(0.5), 0.5, 0.003, "arrives at the pose at 0.5 s")
	assert_almost_eq(map.playback_at(0.75), 0.9, 0.003, "spread over the rest")
	assert_almost_eq(map.playback_at(1.0), 1.3, 0.003, "leaves it when the rest ends")
	assert_almost_eq(map.playback_at(1.5), 1.8, 0.003)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_almost_eq(got[1], 0.5, 0.003)
	assert_almost_eq(got[2], 0.9, 0.003, "a key at the same pose: spread over the rest")
	assert_almost_eq(got[3], 1.3, 0.003, "the still stretch lasts the rest")
	assert_almost_eq(got[4], 1.8, 0.003)
	var turn: PackedFloat64Array = Fixtures.times(animation, 1)
	assert_almost_eq(turn[1], 0.66, 0.003, "what moves while the ball stands still")
	assert_almost_eq(turn[2], 1.14, 0.003, "plays through the rest")


func test_a_rest_mid_motion_is_still_a_hold_before_it_moves_on() -> void:
	var scene: Node = add_child_autofree(_still_in_the_middle())
	var player: AnimationPlayer = scene.get_node("Player")
	var drag: DragimationDragPerformance = _drag_over(player, &"pause", scene.get_node("Ball"))
	assert_true(drag.begin(Vector2(100, 400), 0.0, 10.0), drag.failure().message)
	# Rest 0.5 s at x = 200 (0.25 s), far from the still pose.
	for e: int in range(1, 251):
		drag.motion(Vector2(100.0 + 0.4 * e, 400), 10.0 + e / EVENT_RATE)
	for e: int in range(1, 1001):
		drag.motion(Vector2(200.0 + 0.3 * e, 400), 10.75 + e / EVENT_RATE)
	var map: DragimationTimeMap = drag.finish(0.0, 1.5)
	assert_not_null(map, drag.failure().message)
	var reached: float = 0.75 + 100.0 / 300.0
	assert_almost_eq(map.playback_at(0.5), reached, 0.003, "the still pose after the hold")
	assert_almost_eq(map.playback_at(1.0), reached, 0.005, "passed without resting: no time")
	assert_almost_eq(map.playback_at(0.25), 0.25, 0.003, "held from the arrival")
	assert_almost_eq(map.source_at(0.6), 0.25, 0.003, "the pose holds through the rest")


# A ball that moves 0-0.5 s, stands still 0.5-1 s (two keys at one pose) and
# moves on 1-1.5 s, along a line.
static func _still_in_the_middle() -> Node:
	var root: Node2D = Node2D.new()
	var ball: Node2D = Node2D.new()
	ball.name = "Ball"
	root.add_child(ball)
	var player: AnimationPlayer = AnimationPlayer.new()
	player.name = "Player"
	root.add_child(player)
	var animation: Animation = Animation.new()
	animation.length = 1.5
	var track: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(track, "Ball:position")
	animation.track_set_interpolation_type(track, Animation.INTERPOLATION_LINEAR)
	var at: Array[Vector2] = [Vector2(100, 400), Vector2(300, 400), Vector2(300, 400)]
	at.append_array([Vector2(300, 400), Vector2(500, 400)])
	for i: int in at.size():
		animation.track_insert_key(track, [0.0, 0.5, 0.75, 1.0, 1.5][i], at[i])
	# What moves while the ball stands still (a squash, a look): its keys.
	var turn: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(turn, "Ball:rotation")
	for i: int in 4:
		animation.track_insert_key(turn, [0.0, 0.6, 0.9, 1.5][i], 0.5 * i)
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"pause", animation)
	player.add_animation_library(&"", library)
	return root


func _drag_over(
	player: AnimationPlayer, name: StringName, node: Node
) -> DragimationDragPerformance:
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(player, name, node)
	assert_true(sampled.is_ok(), sampled.message)
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in sampled.points:
		screen.append(Vector2(p.x, p.y))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	assert_true(drag.setup(sampled.times, screen), drag.failure().message)
	return drag


func test_a_pause_with_shift_held_is_a_held_pose() -> void:
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	var timing: Dictionary = _shift_pause(drag, true)
	var map: DragimationTimeMap = timing.map
	var held: PackedFloat64Array = drag.get_held_poses()
	assert_eq(held.size(), 1, "one pause with Shift held")
	assert_almost_eq(held[0], 0.25, 0.005, "the pose where the pause was")
	var span: PackedFloat64Array = HeldPoses.hold_at(map, held[0])
	assert_eq(span.size(), 2)
	assert_almost_eq(span[0], 0.25, 0.003, "held from the arrival")
	assert_almost_eq(span[1], 0.75, 0.003, "to the departure")


func test_a_pause_without_shift_keys_no_pose() -> void:
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	_shift_pause(drag, false)
	assert_eq(drag.get_held_poses().size(), 0)


func test_a_held_pose_is_a_key_pair_and_reverts_exactly() -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	var before: Array = Fixtures.dump(animation)
	var drag: DragimationDragPerformance = _drag_over(_player, &"bounce", _ball)
	var map: DragimationTimeMap = _shift_pause(drag, true).map
	var s: float = drag.get_held_poses()[0]
	var pose: Vector2 = animation.value_track_interpolate(0, s)
	var span: PackedFloat64Array = HeldPoses.hold_at(map, s)
	var planned: DragimationOutcome = TimingPass.plan(
		animation, map, Fixtures.options({"holds": drag.get_held_poses(), "technique": "drag"})
	)
	assert_eq(planned.error, OK, planned.message)
	assert_eq(Fixtures.dump(animation), before, "planning changes nothing")
	assert_true(TimingPass.apply(animation, planned.value).is_ok())
	assert_eq(animation.track_get_key_count(0), 7, "the five keys and the pair")
	for at: float in span:
		var k: int = animation.track_find_key(0, at, Animation.FIND_MODE_EXACT)
		assert_true(k >= 0, "a key at %s" % at)
		if k >= 0:
			assert_eq(animation.track_get_key_value(0, k), pose, "the pose of the pause")
	var mid: Vector2 = animation.value_track_interpolate(0, 0.5 * (span[0] + span[1]))
	assert_almost_eq(mid, pose, 1e-3, "held through the pause")
	assert_true(DragimationTiming.read(animation).is_ok(), "the record reads back")
	assert_true(TimingPass.revert(animation, planned.value).is_ok())
	assert_eq(Fixtures.dump(animation), before, "undo: exactly as before")
	assert_true(TimingPass.apply(animation, planned.value).is_ok())
	var reset: DragimationOutcome = TimingPass.reset_all(animation)
	assert_eq(reset.error, OK, reset.message)
	assert_true(TimingPass.apply(animation, reset.value).is_ok())
	assert_eq(Fixtures.dump(animation), before, "Reset timing removes the pair")


func test_a_held_pose_the_timing_does_not_hold_is_refused() -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	var before: Array = Fixtures.dump(animation)
	var map: DragimationTimeMap = Fixtures.time_map([0.0, 2.0], [0.0, 3.0])
	for holds: PackedFloat64Array in [
		PackedFloat64Array([1.0]), PackedFloat64Array([NAN]), PackedFloat64Array([INF])
	]:
		var planned: DragimationOutcome = TimingPass.plan(
			animation, map, Fixtures.options({"holds": holds})
		)
		assert_eq(planned.error, ERR_INVALID_PARAMETER)
		assert_has(planned.message, "holds no pose")
	assert_eq(Fixtures.dump(animation), before, "nothing changed")


# Drags from the start to 0.25 s in 0.25 s, pauses 0.5 s (Shift held through
# it when shift), and on to 1 s in 0.75 s. Returns {"map"}.
func _shift_pause(drag: DragimationDragPerformance, shift: bool) -> Dictionary:
	var path: Array[Vector2] = [Vector2(100, 400), Vector2(250, 150), Vector2(400, 400)]
	assert_true(drag.begin(path[0], 0.0, 10.0), drag.failure().message)
	for e: int in range(1, 251):
		drag.motion(path[0].lerp(path[1], e / 500.0), 10.0 + e / EVENT_RATE)
	if shift:
		drag.mark_shift(true, 10.4)
		drag.mark_shift(false, 10.7)
	var from: Vector2 = path[0].lerp(path[1], 0.5)
	for e: int in range(1, 751):
		var u: float = e / 750.0
		var at: Vector2 = from.lerp(path[1], minf(1.0, 2.0 * u))
		if u > 0.5:
			at = path[1].lerp(path[2], 2.0 * u - 1.0)
		drag.motion(at, 10.75 + e / EVENT_RATE)
	var map: DragimationTimeMap = drag.finish(0.0, 2.0)
	assert_not_null(map, drag.failure().message)
	return {"map": map}


func test_a_held_pose_keys_only_the_tracks_in_scope_and_keeps_a_key_there() -> void:
	var scene: Node = add_child_autofree(_still_in_the_middle())
	var animation: Animation = (scene.get_node("Player") as AnimationPlayer).get_animation(&"pause")
	var before: Array = Fixtures.dump(animation)
	var ball: PackedFloat64Array = Fixtures.times(animation, 0)
	# Held at 0.6 s (where the rotation has a key) from 0.6 s to 1 s.
	var map: DragimationTimeMap = Fixtures.time_map([0.0, 0.6, 0.6, 1.5], [0.0, 0.6, 1.0, 1.9])
	var planned: DragimationOutcome = TimingPass.plan(
		animation,
		map,
		Fixtures.options({"holds": PackedFloat64Array([0.6]), "scope": PackedInt32Array([1])})
	)
	assert_eq(planned.error, OK, planned.message)
	assert_true(TimingPass.apply(animation, planned.value).is_ok())
	assert_eq(Fixtures.times(animation, 0), ball, "the track out of scope: key for key")
	var turn: PackedFloat64Array = Fixtures.times(animation, 1)
	assert_eq(turn.size(), 5, "the key at 0.6 s stays; one key added at 1 s")
	assert_almost_eq(turn[2], 1.0, 1e-9)
	assert_almost_eq(animation.track_get_key_value(1, 2), 0.5, 1e-6, "the pose at 0.6 s")
	assert_true(TimingPass.revert(animation, planned.value).is_ok())
	assert_eq(Fixtures.dump(animation), before)
