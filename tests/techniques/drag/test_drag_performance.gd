extends "res://tests/runner/test_case.gd"
## End to end: a scripted performer drags the feature along its sampled path,
## the performance records a time map, and the retime reaches the target.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
## Source key times of the fixture, and the timing the performer acts.
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
## A 1000 Hz pointer: event spacing bounds how exactly a kink in the timing
## can be recorded between two events.
const EVENT_RATE: float = 1000.0

var _player: AnimationPlayer
var _ball: Node2D


func before_each() -> void:
	_fresh_scene()


# Each performance retimes the animation, so a test that performs twice
# starts again from the equally spaced keys.
func _fresh_scene() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = scene.get_node("Player")
	_ball = scene.get_node("Ball")


func test_sampler_follows_the_animation_and_restores() -> void:
	_ball.position = Vector2(7, 7)
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", _ball)
	assert_true(sampled.is_ok(), sampled.message)
	assert_eq(_ball.position, Vector2(7, 7), "sampling restores the scene exactly")
	assert_eq(str(_player.assigned_animation), "", "the player is left as it was")
	assert_eq(_player.get_child_count(true), 0)
	assert_eq(_player.get_parent().get_child_count(true), 2, "the temporary player is gone")
	var times: PackedFloat64Array = sampled.times
	var points: PackedVector3Array = sampled.points
	var rate: float = DragimationPathSampler.DEFAULT_RATE
	assert_eq(times.size(), int(2.0 * rate) + 1, "the default rate over 2 s, both ends")
	assert_almost_eq(points[0], Vector3(100, 400, 0), 1e-3)
	assert_almost_eq(points[int(0.5 * rate)], Vector3(250, 150, 0), 1e-3, "at 0.5 s the first apex")
	assert_almost_eq(points[times.size() - 1], Vector3(600, 400, 0), 1e-3)


func test_perfect_performer_reaches_the_target_timing() -> void:
	var errors: Array[float] = _perform(1.0, 0.0, 0.5)
	for i: int in errors.size():
		assert_lt(absf(errors[i]), 0.001, "key %d within 1 ms of its target" % i)


func test_perfect_performer_any_k() -> void:
	for k: float in [0.0, 1.0, 2.0]:
		_fresh_scene()
		var errors: Array[float] = _perform(1.0, 0.0, k)
		for i: int in errors.size():
			assert_lt(absf(errors[i]), 0.001, "k=%s key %d" % [k, i])


func test_held_pose() -> void:
	# The performer stops for 0.4 s at the first apex: every later key shifts.
	var errors: Array[float] = _perform(1.0, 0.4, 0.5)
	for i: int in errors.size():
		assert_lt(absf(errors[i]), 0.001, "key %d within 1 ms with a hold" % i)


func test_half_speed_acting() -> void:
	# Acted at 0.5x in twice the time, the result is the target timing.
	var errors: Array[float] = _perform(0.5, 0.0, 0.5)
	for i: int in errors.size():
		assert_lt(absf(errors[i]), 0.001, "key %d within 1 ms at 0.5x" % i)


func test_press_far_from_feature_starts_nothing() -> void:
	var drag: DragimationDragPerformance = _setup_drag(0.5)
	assert_false(drag.begin(Vector2(600, 100), 0.0, 0.0))
	assert_false(drag.is_active())
	assert_has(drag.failure().message, "not near")
	assert_null(drag.finish(0.0, 2.0))


func test_backwards_drag_is_ignored() -> void:
	var drag: DragimationDragPerformance = _setup_drag(0.5)
	assert_true(drag.begin(Vector2(100, 400), 0.0, 0.0))
	var forward: float = drag.motion(Vector2(175, 275), 0.1)
	assert_almost_eq(forward, 0.25, 0.01)
	var back: float = drag.motion(Vector2(110, 390), 0.2)
	assert_eq(back, forward, "moving back does not go back in time")
	var map: DragimationTimeMap = drag.finish(0.0, 2.0)
	assert_not_null(map)
	var source: PackedFloat64Array = map.get_source()
	for i: int in range(1, source.size()):
		assert_true(source[i] >= source[i - 1], "the map never goes back")


func test_static_feature_is_refused() -> void:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 2.0])
	var points: PackedVector2Array = PackedVector2Array(
		[Vector2(5, 5), Vector2(5, 5), Vector2(5, 5)]
	)
	assert_false(drag.setup(times, points))
	assert_has(drag.failure().message, "does not move")


func test_bad_samples_are_refused() -> void:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	var nan_points: PackedVector2Array = PackedVector2Array([Vector2(0, 0), Vector2(NAN, 1)])
	assert_false(drag.setup(PackedFloat64Array([0.0, 1.0]), nan_points))
	assert_has(drag.failure().message, "finite")
	var ok_points: PackedVector2Array = PackedVector2Array([Vector2(0, 0), Vector2(9, 1)])
	assert_false(drag.setup(PackedFloat64Array([1.0, 0.0]), ok_points))
	assert_has(drag.failure().message, "backwards")
	assert_false(drag.setup(PackedFloat64Array([0.0]), PackedVector2Array([Vector2.ZERO])))
	assert_has(drag.failure().message, "at least two")


func test_release_without_motion_gives_no_map() -> void:
	var drag: DragimationDragPerformance = _setup_drag(0.5)
	assert_true(drag.begin(Vector2(100, 400), 0.0, 0.0))
	assert_null(drag.finish(0.0, 2.0))
	assert_has(drag.failure().message, "did not move")


func _setup_drag(k: float) -> DragimationDragPerformance:
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", _ball)
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in sampled.points:
		screen.append(Vector2(p.x, p.y))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.k = k
	assert_true(drag.setup(sampled.times, screen), drag.failure().message)
	return drag


# The performer's cursor is where the ball is at the source time the target
# timing shows at each playback instant (seeking the player, as a person
# would follow the ball). Returns each key's error after the retime.
func _perform(speed: float, hold: float, k: float) -> Array[float]:
	var drag: DragimationDragPerformance = _setup_drag(k)
	drag.acting_speed = speed
	var animation: Animation = _player.get_animation(&"bounce")
	var hold_at: float = TARGET_KEYS[1]
	var total: float = TARGET_KEYS[-1] + hold
	var start: float = 10.0
	_player.assigned_animation = &"bounce"
	_player.seek(0.0, true)
	assert_true(drag.begin(_ball.position, 0.0, start), drag.failure().message)
	var events: int = ceili(total * EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = minf(total, e / EVENT_RATE)
		var acted: float = p if p < hold_at else maxf(hold_at, p - hold)
		_player.seek(TargetTiming.source_at(acted, TARGET_KEYS, SOURCE_KEYS), true)
		drag.motion(_ball.position, start + p / speed)
	var map: DragimationTimeMap = drag.finish(0.0, animation.length)
	assert_not_null(map, drag.failure().message)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var out: Array[float] = []
	var track: int = 0
	for i: int in SOURCE_KEYS.size():
		var expected: float = TARGET_KEYS[i] + (hold if i >= 2 else 0.0)
		out.append(animation.track_get_key_time(track, i) - expected)
	return out


func test_looping_clip_path_closes() -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	animation.loop_mode = Animation.LOOP_LINEAR
	animation.length = 2.5
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", _ball)
	assert_true(sampled.is_ok(), sampled.message)
	var points: PackedVector3Array = sampled.points
	assert_almost_eq(points[points.size() - 1], points[0], 1e-3, "the path returns to its start")
	var half: Vector3 = points[int(2.25 * DragimationPathSampler.DEFAULT_RATE)]
	assert_almost_eq(
		half, (Vector3(600, 400, 0) + Vector3(100, 400, 0)) / 2.0, 1e-2, "wrapping back"
	)


# A drag released a few pixels short of the path's end (a shaking hand
# cannot pass the end) reached the end at its last event; one released
# well before the end did not: the rest runs out at the authored pace.
func test_a_release_at_the_end_reaches_it_a_release_before_does_not() -> void:
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", _ball)
	assert_true(sampled.is_ok(), sampled.message)
	var end: Vector3 = sampled.points[sampled.points.size() - 1]
	for short: float in [3.0, 30.0]:
		_fresh_scene()
		var stop: float = 2.0
		for i: int in range(sampled.times.size() - 1, -1, -1):
			if sampled.points[i].distance_to(end) >= short:
				stop = sampled.times[i]
				break
		var drag: DragimationDragPerformance = _setup_drag(0.5)
		var animation: Animation = _player.get_animation(&"bounce")
		_player.assigned_animation = &"bounce"
		_player.seek(0.0, true)
		assert_true(drag.begin(_ball.position, 0.0, 10.0), drag.failure().message)
		var last: float = 10.0
		for e: int in range(1, ceili(TARGET_KEYS[-1] * EVENT_RATE) + 1):
			var p: float = e / EVENT_RATE
			var s: float = TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
			if s > stop:
				break
			_player.seek(s, true)
			last = 10.0 + p
			drag.motion(_ball.position, last)
		var map: DragimationTimeMap = drag.finish(0.0, animation.length)
		assert_not_null(map, drag.failure().message)
		var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
		assert_true(result.is_ok(), result.message)
		var end_key: float = animation.track_get_key_time(0, SOURCE_KEYS.size() - 1)
		if short < DragimationDragPerformance.END_REACH:
			assert_almost_eq(end_key, last - 10.0, 2e-3, "%s px short: the end is reached" % short)
		else:
			assert_gt(end_key, last - 10.0 + 0.5 * (2.0 - stop), "%s px short: not reached" % short)
