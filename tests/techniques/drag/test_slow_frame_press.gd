extends "res://tests/runner/test_case.gd"
## A drag in a game that draws at 9 frames a second, as the demo game does
## under software rendering: a 100 Hz whole-pixel mouse that, as X11 hands
## it over, reports every period while the hand moves, also within a pixel,
## and nothing while it rests; each frame hands over every event since the
## one before, and the frame that handles the press reads its events a while
## before it gets to them. The feature starts slowly (a crouch), so the
## first whole pixel away from the press comes several reports after the
## hand set off.

const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.75, 1.2, 1.65, 2.3]
const FPS: float = 30.0
const QUARTER_FRAME: float = 0.25
## The mouse's report period.
const REPORT: float = 0.01
## The game's frame.
const FRAME: float = 0.11
## How long after the press the frame that handles it reads its events
## (between two reports: the game's clock is not the mouse's)...
const PRESS_READ: float = 0.075
## ...and how long after that it handles them; other frames handle theirs
## at once.
const PRESS_HANDLED: float = 0.02
const HANDLED: float = 0.003
## Where the feature starts, and how far it goes along x over the clip.
const START: Vector2 = Vector2(350.3, 389.0)
const LENGTH: float = 356.0


func test_a_slow_start_sets_off_with_the_reports_at_the_press_pixel() -> void:
	# Each event at its exact time: the first whole pixel away comes 50 ms
	# after the hand set off, several reports after the first that showed
	# it moving within the press pixel.
	for pause: float in [0.05, 0.3, 0.6]:
		var errors: PackedFloat64Array = _dragged(pause, true)
		assert_false(errors.is_empty(), "the drag gave a map after a %s s pause" % pause)
		assert_lt(_mean(errors), QUARTER_FRAME, "after a %s s pause, mean key error" % pause)


func test_a_quick_reaction_in_the_press_frame_is_timed_where_it_happened() -> void:
	# The press frame reads the first motions well before it handles them,
	# so the next frame brings more motions than its own window holds a
	# report apart: the press frame's events came before them.
	for pause: float in [0.02, 0.05]:
		var errors: PackedFloat64Array = _dragged(pause)
		assert_false(errors.is_empty(), "the drag gave a map after a %s s pause" % pause)
		assert_lt(_mean(errors), QUARTER_FRAME, "after a %s s pause, mean key error" % pause)


# Each key's signed error in frames of the drag whose hand set off pause s
# after the press and went on at the target timing (empty: no map); exact:
# each event handed over on its own when it was made, otherwise by the
# game's frames.
func _dragged(pause: float, exact: bool = false) -> PackedFloat64Array:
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
