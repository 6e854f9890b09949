extends "res://tests/runner/test_case.gd"
## A sketch's quick reaction on a 125 Hz whole-pixel mouse that reports every
## report while the hand moves, also within a pixel, and nothing while it
## rests: the hand sets off a moment after the press while the frame that
## handles the press stalls for 0.15 s. Pressed near the edge of its pixel
## that it leaves by, the hand is in the next pixel by its first report; the
## stroke is measured from the middle of the press pixel, so the first
## pixels' pace reads the set-off back by what the pen takes to cross the
## part of that pixel it never crossed. The reports say when it set off
## (none came before that first one), and where in its pixel it was pressed
## (the pace of its first crossings back to then). Each case's mean key is
## checked, and its last, the arrival: a pen that steps across and down
## within two reports and goes on in its last pixel leaves its last point no
## pace, and the reports after it still bound when it arrived.

const PressReports := preload("res://tests/support/press_reports.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = PressReports.SOURCE_KEYS
const TARGET_KEYS: Array[float] = PressReports.TARGET_KEYS
const REPORT: float = 1.0 / 125.0
const FRAME: float = 1.0 / 60.0
const STALL: float = 0.15
## How long after the press the hand sets off (s).
const PAUSES: Array[float] = [0.02, 0.05, 0.1, 0.3]
## The feature goes along this straight line over the clip, at a steady pace.
const START: Vector2 = Vector2(300.0, 200.0)
const WAY: Vector2 = Vector2(40.0, 25.0)
## Where the stroke is drawn: smaller than the path, beside it.
const SCALE: float = 0.7
const OFFSET: Vector2 = Vector2(40.0, 60.0)
const QUARTER_FRAME: float = 0.25


func test_a_quick_reaction_is_timed_wherever_in_its_pixel_the_pen_was_pressed() -> void:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 801:
		var s: float = SOURCE_KEYS[-1] * i / 800.0
		times.append(s)
		points.append(_at(s))
	# Where in its pixel the pen was pressed: a fifth of a pixel apart, up to
	# nearly the edges it leaves by (the pen moves right and down).
	for pause: float in PAUSES:
		for i: int in 5:
			for j: int in 5:
				var pressed: Vector2 = Vector2(i - 2, j - 2) * 0.2 + Vector2(0.05, 0.05)
				var errors: PackedFloat64Array = _sketched(times, points, pressed, pause)
				var case: String = "pressed at %s, a %s s pause" % [pressed, pause]
				assert_false(errors.is_empty(), "%s: the sketch gave a map" % case)
				if errors.is_empty():
					continue
				var mean: float = 0.0
				for e: float in errors:
					mean += absf(e) / errors.size()
				assert_lt(mean, QUARTER_FRAME, "%s: mean error of %s" % [case, errors])
				assert_lt(
					absf(errors[-1]), QUARTER_FRAME, "%s: the last key of %s" % [case, errors]
				)


# Where the feature is at source time s.
func _at(s: float) -> Vector2:
	return START + WAY * s


# Each key's signed error in frames of the sketch pressed at pressed (px
# from its pixel's middle), the hand drawing the path's shape at the target
# timing pause s after the press (empty: no map).
func _sketched(
	times: PackedFloat64Array, points: PackedVector2Array, pressed: Vector2, pause: float
) -> PackedFloat64Array:
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([_pen(0.0, pressed)])
	var end: float = pause + TARGET_KEYS[-1]
	for r: int in range(1, ceili(end / REPORT) + 1):
		var t: float = minf(end, r * REPORT)
		if t <= pause:
			continue
		made.append(t)
		where.append(_pen(TargetTiming.source_at(t - pause, TARGET_KEYS, SOURCE_KEYS), pressed))
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(times, points), sketch.failure().message)
	# Handed over once a frame, the first a third of a frame after the press,
	# the one that handles the press lasting STALL.
	var poll: float = 0.37 * FRAME
	var length: float = STALL
	var burst: int = 0
	for i: int in made.size():
		while made[i] >= poll:
			poll += length
			length = FRAME
			burst += 1
		if i == 0:
			sketch.begin(where[i], poll, burst)
		else:
			sketch.motion(where[i], poll, burst)
	if not (sketch.end_stroke() and sketch.is_matched()):
		return PackedFloat64Array()
	return PressReports.key_errors(sketch.finish(0.0, SOURCE_KEYS[-1]))


# The whole pixel the pen shows when the feature it copies is at source time
# s, pressed at pressed from the middle of its first pixel.
func _pen(s: float, pressed: Vector2) -> Vector2:
	return ((START + OFFSET + pressed) + (_at(s) - START) * SCALE).round()
