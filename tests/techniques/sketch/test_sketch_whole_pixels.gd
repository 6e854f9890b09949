extends "res://tests/runner/test_case.gd"
## Sketching on a pointer that reports whole pixels (a mouse): a perfect hand
## copying a quarter circle that starts slowly (its first pixel is crossed
## long after it left) and turns from across to down (the pixel staircase is
## longer than the hand's way on the slant between) is timed within a
## quarter frame at each key on a 1000 Hz mouse; a turn the hand passes
## along one column of pixels is timed where it turned, on a 1000 and a
## 125 Hz one.

const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.45, 1.1, 1.5, 2.3]
## A timing as fast after the middle key as before it.
const SYMMETRIC_KEYS: Array[float] = [0.0, 0.5, 1.1, 1.7, 2.2]
const FPS: float = 30.0
## Where the stroke is drawn: smaller than the path, beside it.
const SCALE: float = 0.7
const OFFSET: Vector2 = Vector2(40.0, 60.0)

var _times: PackedFloat64Array = PackedFloat64Array()
var _points: PackedVector2Array = PackedVector2Array()


func test_a_slow_start_on_a_whole_pixel_mouse_is_timed_where_the_hand_was() -> void:
	# A quarter circle of 200 px, eased in: no salient point.
	_times = PackedFloat64Array()
	_points = PackedVector2Array()
	for i: int in 1001:
		var s: float = i * 0.002
		var u: float = s / 2.0
		var angle: float = 0.5 * PI * u * u
		_times.append(s)
		_points.append(Vector2(400.3 + 200.0 * sin(angle), 180.6 + 200.0 * (1.0 - cos(angle))))
	var map: DragimationTimeMap = _sketched(1000.0, 0, TARGET_KEYS)
	if map == null:
		return
	for i: int in SOURCE_KEYS.size():
		var error: float = (map.playback_at(SOURCE_KEYS[i]) - TARGET_KEYS[i]) * FPS
		assert_lt(absf(error), 0.25, "key %d: %.3f frames off" % [i, error])


func test_a_turn_along_a_column_is_timed_where_the_hand_turned() -> void:
	# The path goes 60 px right and back (its turn at source 1.0, the middle
	# key) while it drifts 24 px down: at the turn the hand stays in one
	# column while a few rows go by, and leaves it only at the report after
	# the last one. A sketch times its salient points and its ends; between
	# them it spreads time along the stroke, so only those are checked.
	_times = PackedFloat64Array()
	_points = PackedVector2Array()
	for i: int in 1001:
		var s: float = i * 0.002
		_times.append(s)
		_points.append(Vector2(500.3 + 60.0 * sin(0.5 * PI * s), 300.6 + 12.0 * s))
	for rate: float in [1000.0, 125.0]:
		var map: DragimationTimeMap = _sketched(rate, 1, SYMMETRIC_KEYS)
		if map == null:
			continue
		for i: int in [2, 4]:
			var error: float = (map.playback_at(SOURCE_KEYS[i]) - SYMMETRIC_KEYS[i]) * FPS
			assert_lt(absf(error), 0.25, "%d Hz, key %d: %.3f frames off" % [rate, i, error])


# The map of the path sketched at rate on a whole-pixel mouse at the target
# pace, the curves matched with salient salient points each (null when it
# failed, which is asserted).
func _sketched(rate: float, salient: int, target: Array[float]) -> DragimationTimeMap:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(_times, _points), sketch.failure().message)
	_draw(sketch, rate, target)
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_true(sketch.is_matched(), "%d Hz: the same salient points on both curves" % rate)
	assert_eq(sketch.get_salient(DragimationSketchPerformance.Which.PATH).size(), salient)
	var map: DragimationTimeMap = sketch.finish(0.0, 2.0)
	assert_not_null(map, sketch.failure().message)
	return map


# The stroke a perfect hand draws at the target pace, reported as a mouse
# does: whole pixels, an event only when the pixel changes, each at its
# report's time.
func _draw(sketch: DragimationSketchPerformance, rate: float, target: Array[float]) -> void:
	var start: float = 10.0
	var origin: Vector2 = _points[0]
	var last: Vector2 = Vector2.INF
	for e: int in ceili(target[-1] * rate) + 1:
		var p: float = minf(target[-1], e / rate)
		var s: float = TargetTiming.source_at(p, target, SOURCE_KEYS)
		var pen: Vector2 = (origin + (_point_at(s) - origin) * SCALE + OFFSET).round()
		if e == 0:
			sketch.begin(pen, start)
		elif pen != last:
			sketch.motion(pen, start + p)
		last = pen


# The path's point at source time s.
func _point_at(s: float) -> Vector2:
	var i: int = clampi(_times.bsearch(s), 1, _times.size() - 1)
	var u: float = clampf((s - _times[i - 1]) / (_times[i] - _times[i - 1]), 0.0, 1.0)
	return _points[i - 1].lerp(_points[i], u)
