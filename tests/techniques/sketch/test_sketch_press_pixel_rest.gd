extends "res://tests/runner/test_case.gd"
## The sketch's side of test_press_pixel_rest.gd: the pen rests 0.3 / 0.6 s
## after the press while the mouse reports within the press pixel every
## period (a high-resolution mouse under a held hand's tremor), then the
## stroke sets off slowly as in test_sketch_press_pixel_reports.gd. Those
## reports lost the rest when read as the hand moving
## (RestsAndStalls.moving_since); the keys must come out as from a mouse
## that reports only a new pixel.

const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.75, 1.2, 1.65, 2.3]
const FPS: float = 30.0
## How much worse (frames) than a mouse that shows nothing within a pixel
## the reports of a resting hand may make the keys: none beyond rounding.
const SAME_ERROR: float = 0.02
## The mouse's report period.
const REPORT: float = 0.01
## Where the feature starts, and how far it goes along x over the clip.
const START: Vector2 = Vector2(350.3, 389.0)
const LENGTH: float = 356.0
## Where the stroke is drawn: smaller than the path, beside it.
const SCALE: float = 0.7
const OFFSET: Vector2 = Vector2(40.0, 60.0)
## The game's frame.
const FRAME: float = 0.2
## How long after the press the frame that handles it reads its events...
const PRESS_READ: float = 0.045
## ...and how long after that it handles them; other frames handle theirs
## at once.
const PRESS_HANDLED: float = 0.012
const HANDLED: float = 0.003


func test_a_rest_reported_within_the_press_pixel_is_not_lost() -> void:
	for pause: float in [0.3, 0.6]:
		for framed: bool in [false, true]:
			var errors: PackedFloat64Array = _sketched(pause, framed, true)
			var unseen: PackedFloat64Array = _sketched(pause, framed, false)
			var what: String = "after a %s s rest (%s)" % [pause, "frames" if framed else "exact"]
			assert_false(errors.is_empty() or unseen.is_empty(), what + ": a map")
			assert_lt(
				_mean(errors),
				_mean(unseen) + SAME_ERROR,
				what + ": mean key error against a mouse that reports only a new pixel"
			)


# Each key's signed error in frames of the sketch whose hand rested pause s
# after the press, reporting, and drew the path's shape at the target timing, each
# report an event at its own time, or handed over in the game's frames
# (framed; empty: no map); within: the mouse reports every period, also
# within a pixel, otherwise only a new pixel.
func _sketched(pause: float, framed: bool, within: bool) -> PackedFloat64Array:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 961:
		var s: float = 2.0 * i / 960.0
		times.append(s)
		points.append(_at(s))
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	var out: PackedFloat64Array = PackedFloat64Array()
	if not sketch.setup(times, points):
		return out
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([_pen(0.0).round()])
	# The rest: a report every period at the press pixel (none from a
	# mouse that reports only a new pixel).
	for r: int in range(1, roundi(pause / REPORT) + 1 if within else 1):
		made.append(r * REPORT)
		where.append(_pen(0.0).round())
	for k: int in range(1, roundi(TARGET_KEYS[-1] / REPORT) + 1):
		var acted: float = k * REPORT
		var at: Vector2 = _pen(TargetTiming.source_at(acted, TARGET_KEYS, SOURCE_KEYS)).round()
		if within or at != where[-1]:
			made.append(pause + acted)
			where.append(at)
	# Each event is read by the first frame after it was made.
	var frame: int = 0
	var read: float = PRESS_READ
	var handled: PackedFloat64Array = PackedFloat64Array()
	var frames: PackedInt32Array = PackedInt32Array()
	for i: int in made.size():
		while made[i] > read:
			frame += 1
			read += FRAME
		var late: float = PRESS_HANDLED if frame == 0 else HANDLED
		handled.append(read + late + 1e-5 * i if framed else made[i])
		frames.append(frame if framed else -1)
	if not sketch.begin(where[0], handled[0], frames[0]):
		return out
	for i: int in range(1, made.size()):
		sketch.motion(where[i], handled[i], frames[i])
	if not sketch.end_stroke() or not sketch.is_matched():
		return out
	var map: DragimationTimeMap = sketch.finish(0.0, SOURCE_KEYS[-1])
	if map == null:
		return out
	for k: int in SOURCE_KEYS.size():
		out.append((map.playback_at(SOURCE_KEYS[k]) - TARGET_KEYS[k]) * FPS)
	return out


# Where the feature is at source time s: it eases out of the start and into
# the end along x (smoothstep over the clip).
func _at(s: float) -> Vector2:
	var u: float = clampf(s / SOURCE_KEYS[-1], 0.0, 1.0)
	return START + Vector2(LENGTH * u * u * (3.0 - 2.0 * u), 0.0)


# Where the pen is when the feature it copies is at source time s.
func _pen(s: float) -> Vector2:
	return START + (_at(s) - START) * SCALE + OFFSET


func _mean(errors: PackedFloat64Array) -> float:
	var sum: float = 0.0
	for e: float in errors:
		sum += absf(e) / errors.size()
	return sum
