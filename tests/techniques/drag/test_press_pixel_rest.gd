extends "res://tests/runner/test_case.gd"
## A drag whose hand rests after the press holding the mouse, which reports
## within the press pixel every period while it rests (a high-resolution
## mouse under a hand's tremor: Godot on X11 hands over a motion for every
## report, also within a pixel), then sets off slowly as in
## test_slow_frame_press.gd. Reports at the press pixel a period apart read
## as the hand moving (RestsAndStalls.moving_since) put the departure at the
## first of them, at the press, and lost the rest (keys 7-14 frames off).
## Within a pixel a rest cannot be told from a slow start, so reports there
## for longer than a start takes to leave its pixel tell nothing of the
## departure, which is read back from the pace of the first pixels away
## (not within the quarter frame the reports give a slow start after a
## silent rest: docs/PRECISION.md).

const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.75, 1.2, 1.65, 2.3]
const FPS: float = 30.0
## The most a kept rest's keys are off (frames): a rest lost puts them its
## whole length off (9 and 18 frames here); kept, the departure is read back
## from the pace of the first pixels away, within a frame and a half.
const KEPT: float = 1.5
## The mouse's report period.
const REPORT: float = 0.01
## The game's frame.
const FRAME: float = 0.11
## How long after the press the frame that handles it reads its events...
const PRESS_READ: float = 0.075
## ...and how long after that it handles them; other frames handle theirs
## at once.
const PRESS_HANDLED: float = 0.02
const HANDLED: float = 0.003
## Where the feature starts, and how far it goes along x over the clip.
const START: Vector2 = Vector2(350.3, 389.0)
const LENGTH: float = 356.0


func test_a_rest_reported_within_the_press_pixel_is_not_lost() -> void:
	for pause: float in [0.3, 0.6]:
		for exact: bool in [true, false]:
			var errors: PackedFloat64Array = _dragged(pause, exact)
			var what: String = "after a %s s rest (%s)" % [pause, "exact" if exact else "frames"]
			assert_false(errors.is_empty(), what + ": a map")
			assert_lt(_mean(errors), KEPT, what + ": mean key error")


# Each key's signed error in frames of the drag whose hand rested pause s
# after the press, reporting, and went on at the target timing (empty: no
# map); exact: each event handed over on its own when it was made,
# otherwise by the game's frames.
func _dragged(pause: float, exact: bool) -> PackedFloat64Array:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 961:
		var s: float = 2.0 * i / 960.0
		times.append(s)
		points.append(_at(s))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.proximity_radius = 32.0
	if not drag.setup(times, points):
		return PackedFloat64Array()
	# The press at 0, then a report every period from the set-off on, the
	# last where the hand arrives at the end.
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([START.round()])
	# The rest: a report every period at the press pixel.
	for r: int in range(1, roundi(pause / REPORT) + 1):
		made.append(r * REPORT)
		where.append(START.round())
	for k: int in range(1, roundi(TARGET_KEYS[-1] / REPORT) + 1):
		var acted: float = k * REPORT
		made.append(pause + acted)
		where.append(_at(TargetTiming.source_at(acted, TARGET_KEYS, SOURCE_KEYS)).round())
	# Each event is read by the first frame after it was made.
	var frame: int = 0
	var read: float = PRESS_READ
	var handled: Array = [[], []]
	for i: int in made.size():
		while made[i] > read:
			frame += 1
			read += FRAME
		var late: float = PRESS_HANDLED if frame == 0 else HANDLED
		handled[0].append(made[i] if exact else read + late + 1e-5 * i)
		handled[1].append(-1 if exact else frame)
	if not drag.begin(where[0], 0.0, handled[0][0], handled[1][0]):
		return PackedFloat64Array()
	for i: int in range(1, made.size()):
		drag.motion(where[i], handled[0][i], handled[1][i])
	var map: DragimationTimeMap = drag.finish(0.0, SOURCE_KEYS[-1])
	var out: PackedFloat64Array = PackedFloat64Array()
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


func _mean(errors: PackedFloat64Array) -> float:
	var sum: float = 0.0
	for e: float in errors:
		sum += absf(e) / errors.size()
	return sum
