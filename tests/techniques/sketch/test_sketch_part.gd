extends "res://tests/runner/test_case.gd"
## Re-acting part of a path with a sketch: a stroke drawn
## over the path from and to points away from its ends times only that part
## (keys before it exactly, keys after it shifted by its change); where the
## path passes the stroke's start twice, the pass whose salient points fit;
## a stroke drawn away from the path still times all of it.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const STROKE := DragimationSketchPerformance.Which.STROKE
const PATH := DragimationSketchPerformance.Which.PATH
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const RATE: float = 1000.0
const PEN_START: float = 50.0

var _player: AnimationPlayer
var _path: DragimationSampledPath


func before_each() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = scene.get_node("Player")
	_path = DragimationPathSampler.sample(_player, &"bounce", scene.get_node("Ball"))


func test_a_stroke_over_the_middle_retimes_only_that_part() -> void:
	# Over the path from 0.75 s (after the first apex) to 1.75 s: the floor
	# (1 s) in 0.4 s, on to the second apex (1.5 s) in 0.3 s, on in 0.5 s.
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, [0.75, 1.0, 1.5, 1.75], [0.0, 0.4, 0.7, 1.2])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_almost_eq(sketch.part, Vector2(0.75, 1.75), 0.005, "the part drawn over")
	assert_eq(sketch.get_salient(PATH).size(), 2, "the floor and the second apex")
	assert_true(sketch.is_matched(), "green")
	var got: PackedFloat64Array = _apply(sketch)
	assert_eq(got.size(), SOURCE_KEYS.size(), "no key lost or added")
	assert_eq(got[0], 0.0, "before the part: exactly")
	assert_eq(got[1], 0.5, "before the part: exactly")
	assert_almost_eq(got[2], 0.75 + 0.4, 0.002, "the floor as drawn")
	assert_almost_eq(got[3], 0.75 + 0.7, 0.002, "the apex as drawn")
	var change: float = 1.2 - 1.0  # the part took 1.2 s for 1 s
	assert_almost_eq(got[4], 2.0 + change, 0.002, "after the part: shifted by its change")


func test_a_stroke_to_the_path_end_keeps_the_keys_before_it() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, [0.75, 1.0, 1.5, 2.0], [0.0, 0.2, 0.6, 1.3])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_almost_eq(sketch.part, Vector2(0.75, 2.0), 0.005)
	var got: PackedFloat64Array = _apply(sketch)
	assert_eq(got[0], 0.0)
	assert_eq(got[1], 0.5)
	assert_almost_eq(got[2], 0.95, 0.002)
	assert_almost_eq(got[3], 1.35, 0.002)
	assert_almost_eq(got[4], 2.05, 0.002, "the end as drawn")


func test_a_stroke_from_the_path_start_to_mid_way() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, [0.0, 0.5, 1.0, 1.25], [0.0, 0.2, 0.6, 1.0])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_almost_eq(sketch.part, Vector2(0.0, 1.25), 0.005)
	var got: PackedFloat64Array = _apply(sketch)
	assert_eq(got[0], 0.0)
	assert_almost_eq(got[1], 0.2, 0.002)
	assert_almost_eq(got[2], 0.6, 0.002)
	assert_almost_eq(got[3], 1.5 + (1.0 - 1.25), 0.002, "after the part: shifted")
	assert_almost_eq(got[4], 2.0 + (1.0 - 1.25), 0.002)


func test_a_stroke_stopping_just_short_of_the_ends_times_all_of_the_path() -> void:
	# About 15 px along the path from either end (the proximity radius is 24).
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, [0.03, 0.5, 1.0, 1.5, 1.96], [0.0, 0.3, 1.1, 1.4, 2.2])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_eq(sketch.part, Vector2(0.0, 2.0), "the whole path")
	assert_true(sketch.is_matched())
	var got: PackedFloat64Array = _apply(sketch)
	assert_eq(got[0], 0.0)
	assert_almost_eq(got[1], 0.3, 0.002)
	assert_almost_eq(got[2], 1.1, 0.002)
	assert_almost_eq(got[3], 1.4, 0.002)
	assert_almost_eq(got[4], 2.2, 0.002, "the stroke's end is the path's")
	sketch.part_reach = 8.0
	_draw(sketch, [0.03, 0.5, 1.0, 1.5, 1.96], [0.0, 0.3, 1.1, 1.4, 2.2])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_gt(sketch.part.x, 0.0, "with a smaller reach: a part")


func test_a_stroke_away_from_the_path_times_all_of_it() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, [0.75, 1.0, 1.5, 1.75], [0.0, 0.4, 0.7, 1.2], Vector2(0, 200))
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_eq(sketch.part, Vector2(0.0, 2.0), "drawn beside the path: the whole path")
	assert_false(sketch.is_matched(), "two salient points for the path's three: red")
	assert_null(sketch.finish(0.0, 2.0))
	assert_has(sketch.failure().message, "The path has 3 salient points and the stroke 2")


func test_hand_edits_stay_inside_the_part() -> void:
	var sketch: DragimationSketchPerformance = _setup()
	_draw(sketch, [0.75, 1.0, 1.5, 1.75], [0.0, 0.4, 0.7, 1.2])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	var points: PackedVector2Array = sketch.get_points(PATH)
	var apex: int = _path.times.bsearch(0.5)
	assert_eq(sketch.add_salient(PATH, points[apex], 2.0), -1, "no point before the part")
	assert_true(sketch.move_salient(PATH, 0, points[apex]), "moved as near as the part allows")
	var moved: int = sketch.get_salient(PATH)[0]
	assert_gt(_path.times[moved], 0.75, "still inside the part")
	sketch.cancel()
	assert_eq(sketch.part, Vector2(0.0, 2.0), "a dropped stroke leaves the whole path")


func test_where_the_path_passes_twice_the_pass_that_fits() -> void:
	# Right along y = 100 with a bump up at x = 200, a turn, back left along
	# y = 120 with a bump down at x = 100, on to x = -100. The stroke starts
	# between the two passes (nearer the first) and draws the second's bump.
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	var corners: Array[Vector2] = [
		Vector2(0, 100),
		Vector2(150, 100),
		Vector2(200, 50),
		Vector2(250, 100),
		Vector2(300, 100),
		Vector2(300, 120),
		Vector2(150, 120),
		Vector2(100, 170),
		Vector2(50, 120),
		Vector2(-100, 120),
	]
	for c: int in corners.size() - 1:
		for i: int in 100:
			times.append(c + i / 100.0)
			points.append(corners[c].lerp(corners[c + 1], i / 100.0))
	times.append(corners.size() - 1.0)
	points.append(corners[-1])
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(times, points), sketch.failure().message)
	assert_eq(sketch.get_salient(PATH).size(), 3, "two bumps and the turn")
	var stroke: Array[Vector2] = [
		Vector2(155, 109), Vector2(150, 120), Vector2(100, 170), Vector2(50, 120), Vector2(20, 120)
	]
	assert_true(sketch.begin(stroke[0], PEN_START))
	for e: int in range(1, 1001):
		var u: float = e / 1000.0 * (stroke.size() - 1)
		var k: int = mini(int(u), stroke.size() - 2)
		sketch.motion(stroke[k].lerp(stroke[k + 1], u - k), PEN_START + e / RATE)
	assert_true(sketch.end_stroke(), sketch.failure().message)
	var part: Vector2 = sketch.part
	assert_almost_eq(part.x, 6.0 - 5.0 / 150.0, 0.02, "starts on the second pass")
	assert_almost_eq(part.y, 8.2, 0.02, "ends where the stroke does")
	assert_true(sketch.is_matched())


# --- helpers ---


func _setup() -> DragimationSketchPerformance:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _path.points:
		screen.append(Vector2(p.x, p.y))
	assert_true(sketch.setup(_path.times, screen), sketch.failure().message)
	return sketch


# Draws over the path (offset by offset) from sources[0] to sources[-1],
# reaching sources[i] at pen time pen[i] after the first, linearly between.
func _draw(
	sketch: DragimationSketchPerformance, sources: Array, pen: Array, offset: Vector2 = Vector2.ZERO
) -> void:
	var samples: int = ceili(pen[-1] * RATE)
	for e: int in samples + 1:
		var p: float = minf(pen[-1], e / RATE)
		var j: int = 0
		while j + 2 < pen.size() and p > pen[j + 1]:
			j += 1
		var s: float = lerpf(sources[j], sources[j + 1], (p - pen[j]) / (pen[j + 1] - pen[j]))
		var w: Vector3 = TargetTiming.world_at(_path, s)
		var at: Vector2 = Vector2(w.x, w.y) + offset
		if e == 0:
			assert_true(sketch.begin(at, PEN_START), sketch.failure().message)
		else:
			sketch.motion(at, PEN_START + p)


# Applies the stroke to the bounce; its key times after.
func _apply(sketch: DragimationSketchPerformance) -> PackedFloat64Array:
	var animation: Animation = _player.get_animation(&"bounce")
	var map: DragimationTimeMap = sketch.finish(0.0, animation.length)
	assert_not_null(map, sketch.failure().message)
	if map == null:
		return PackedFloat64Array()
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	return Fixtures.times(animation, 0)
