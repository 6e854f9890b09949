extends "res://tests/runner/test_case.gd"
## Sketching: a scripted stroke that copies the path's shape (scaled and
## offset) at a known pace reproduces that timing; an extra wiggle is a
## mismatch until its salient points are removed; manual edits keep order.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const STROKE := DragimationSketchPerformance.Which.STROKE
const PATH := DragimationSketchPerformance.Which.PATH

var _player: AnimationPlayer
var _ball: Node2D
var _path: DragimationSampledPath


func before_each() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = scene.get_node("Player")
	_ball = scene.get_node("Ball")
	_path = DragimationPathSampler.sample(_player, &"bounce", _ball)


func test_copied_shape_reproduces_the_target_timing() -> void:
	for rate: float in [1000.0, 120.0]:
		before_each()
		var sketch: DragimationSketchPerformance = _setup()
		_draw(sketch, 0.6, Vector2(300, -80), rate, 0.0)
		assert_true(sketch.end_stroke(), sketch.failure().message)
		assert_eq(sketch.get_salient(PATH).size(), 3, "two apexes and the floor between")
		assert_true(sketch.is_matched(), "same count: green")
		var errors: Array[float] = _apply(sketch)
		# A salient point of the stroke is a pen sample: half a sample off at most.
		var tolerance: float = maxf(0.001, 0.5 / rate + 1e-6)
		for i: int in errors.size():
			assert_lt(absf(errors[i]), tolerance, "%d Hz pen, key %d" % [rate, i])


func test_extra_wiggle_is_red_until_removed() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	var animation: Animation = _player.get_animation(&"bounce")
	var before: PackedFloat64Array = _key_times(animation)
	var wiggle: Vector2 = _draw(sketch, 1.0, Vector2(0, 0), 1000.0, 40.0)
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_false(sketch.is_matched(), "the wiggle adds salient points: red")
	assert_eq(sketch.mismatch(), 2)
	assert_null(sketch.finish(0.0, animation.length))
	assert_has(sketch.failure().message, "The path has 3 salient points and the stroke 5")
	assert_eq(_key_times(animation), before, "a refused apply leaves the animation alone")
	assert_true(sketch.has_stroke(), "the stroke stays to be fixed")
	# The animator removes the wiggle's two points (the ones nearest to it).
	for n: int in 2:
		var which: int = sketch.salient_near(STROKE, wiggle, 60.0)
		assert_true(which >= 0, "a salient point on the wiggle")
		assert_true(sketch.remove_salient(STROKE, which))
	assert_true(sketch.is_matched(), "green after the fix")
	var errors: Array[float] = _apply(sketch)
	for i: int in errors.size():
		assert_lt(absf(errors[i]), 0.001, "key %d after removing the wiggle" % i)


func test_manual_add_and_move_keep_order() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, 1.0, Vector2(0, 300), 1000.0, 0.0)
	assert_true(sketch.end_stroke())
	var path_points: PackedVector2Array = sketch.get_points(PATH)
	# A point halfway up the first rise, added on both curves: still green.
	var on_path: Vector2 = path_points[path_points.size() / 8]
	var added: int = sketch.add_salient(PATH, on_path + Vector2(3, 0), 10.0)
	assert_eq(added, 0, "before the first apex: number 0")
	assert_false(sketch.is_matched(), "one more on the path: red")
	assert_eq(sketch.add_salient(STROKE, on_path + Vector2(0, 300), 10.0), 0)
	assert_true(sketch.is_matched())
	assert_eq(sketch.add_salient(PATH, Vector2(-500, -500), 10.0), -1, "far from the curve")
	assert_eq(sketch.salient_under(on_path, 10.0), Vector2i(PATH, 0), "the path's point there")
	assert_eq(sketch.salient_under(on_path + Vector2(0, 300), 10.0), Vector2i(STROKE, 0))
	assert_eq(sketch.salient_under(Vector2(-500, -500), 10.0), Vector2i(-1, -1))
	assert_false(sketch.add_salient_at(Vector2(-500, -500), 10.0), "no curve near")
	var first: Vector2 = path_points[sketch.get_salient(PATH)[0]]
	assert_eq(sketch.add_salient(PATH, first, 10.0), -1, "already salient")
	# Moving point 0 onto point 1 stops just before it.
	var salient: PackedInt32Array = sketch.get_salient(PATH)
	assert_true(sketch.move_salient(PATH, 0, path_points[salient[1]]))
	var moved: PackedInt32Array = sketch.get_salient(PATH)
	assert_eq(moved[0], salient[1] - 1, "kept before its neighbour")
	assert_false(sketch.move_salient(PATH, 9, Vector2.ZERO))
	assert_false(sketch.remove_salient(STROKE, -1))


func test_cancel_and_bad_strokes_record_nothing() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	var animation: Animation = _player.get_animation(&"bounce")
	var before: PackedFloat64Array = _key_times(animation)
	assert_null(sketch.finish(0.0, 2.0), "no stroke yet")
	assert_has(sketch.failure().message, "Draw a stroke")
	assert_true(sketch.begin(Vector2(10, 10), 5.0))
	assert_false(sketch.end_stroke(), "a dot is no stroke")
	assert_has(sketch.failure().message, "too short")
	assert_false(sketch.has_stroke())
	_draw(sketch, 1.0, Vector2.ZERO, 1000.0, 0.0)
	assert_true(sketch.end_stroke())
	sketch.cancel()
	assert_false(sketch.has_stroke())
	assert_null(sketch.finish(0.0, 2.0))
	assert_eq(_key_times(animation), before)
	var bad: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_false(bad.setup(PackedFloat64Array([0.0]), PackedVector2Array([Vector2.ZERO])))
	assert_false(bad.begin(Vector2.ZERO, 0.0), "no path")


func test_threshold_is_a_prominence_in_pixels() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	# A 25 px bump against a rise of 8 px per half bump comes back 17 px.
	_draw(sketch, 1.0, Vector2.ZERO, 1000.0, 25.0)
	assert_true(sketch.end_stroke())
	assert_eq(sketch.mismatch(), 2, "the wiggle counts at 10 px")
	sketch.threshold = 30.0
	sketch.detect()
	assert_eq(sketch.mismatch(), 0, "and not at 30 px")
	assert_eq(sketch.get_salient(PATH).size(), 3, "the path's 150 px bounces still count")


func _setup() -> DragimationSketchPerformance:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(_path.times, _screen(_path.points)), sketch.failure().message)
	return sketch


func _screen(points: PackedVector3Array) -> PackedVector2Array:
	var out: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in points:
		out.append(Vector2(p.x, p.y))
	return out


# Draws the path scaled and offset, at the target pace, with pen samples at
# rate; wiggle > 0 adds a quick bump of that height on the first rise.
# Returns where the wiggle is.
func _draw(
	sketch: DragimationSketchPerformance, scale: float, offset: Vector2, rate: float, wiggle: float
) -> Vector2:
	var start: float = 50.0
	var samples: int = ceili(TARGET_KEYS[-1] * rate)
	var bump_at: int = int(0.1 * rate)
	var bump_len: int = maxi(4, int(0.02 * rate))
	var bump_point: Vector2 = Vector2.ZERO
	for e: int in samples + 1:
		var p: float = minf(TARGET_KEYS[-1], e / rate)
		var s: float = TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
		var w: Vector3 = TargetTiming.world_at(_path, s)
		var pen: Vector2 = Vector2(w.x, w.y) * scale + offset
		if wiggle > 0.0 and e >= bump_at and e < bump_at + bump_len:
			pen.y -= wiggle * sin(float(e - bump_at) * PI / bump_len)
			bump_point = pen
		if e == 0:
			sketch.begin(pen, start)
		else:
			sketch.motion(pen, start + p)
	return bump_point


func _apply(sketch: DragimationSketchPerformance) -> Array[float]:
	var animation: Animation = _player.get_animation(&"bounce")
	var map: DragimationTimeMap = sketch.finish(0.0, animation.length)
	assert_not_null(map, sketch.failure().message)
	var out: Array[float] = []
	if map == null:
		return out
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	for i: int in SOURCE_KEYS.size():
		out.append(animation.track_get_key_time(0, i) - TARGET_KEYS[i])
	return out


func _key_times(animation: Animation) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for i: int in animation.track_get_key_count(0):
		out.append(animation.track_get_key_time(0, i))
	return out


func test_a_moved_view_keeps_the_stroke_and_the_points() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, 0.6, Vector2(300, -80), 1000.0, 0.0)
	assert_true(sketch.end_stroke())
	var edited: int = sketch.add_salient(PATH, sketch.get_points(PATH)[100], 1.0)
	assert_true(edited >= 0, "a hand-added point")
	var salient: PackedInt32Array = sketch.get_salient(PATH)
	var moved: PackedVector2Array = PackedVector2Array()
	for p: Vector2 in sketch.get_points(PATH):
		moved.append(p * 0.5 + Vector2(40, 10))
	assert_true(sketch.reproject(moved), sketch.failure().message)
	assert_eq(sketch.get_salient(PATH), salient, "the points stay on the same samples")
	assert_true(sketch.has_stroke(), "the stroke waits still")
	assert_eq(sketch.get_points(PATH)[0], moved[0])
	assert_false(sketch.reproject(PackedVector2Array([Vector2.ZERO])), "another path is refused")
	assert_has(sketch.failure().message, "draw the stroke again")
