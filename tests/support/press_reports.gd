@tool
extends RefCounted
## What the press-pixel tests share: a clip whose feature eases along x, the
## reports a whole-pixel mouse makes while the hand acts out a target timing
## after a pause, and a game that hands every event over by the first of its
## frames after it was made, the press frame late.

const TargetTiming := preload("res://tests/support/target_timing.gd")
## The clip's keys, and when the acted timing puts them.
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.75, 1.2, 1.65, 2.3]
const FPS: float = 30.0
## The mouse's report period.
const REPORT: float = 0.01
## Where the feature starts, and how far it goes along x over the clip.
const START: Vector2 = Vector2(350.3, 389.0)
const LENGTH: float = 356.0
## Where a stroke is drawn: smaller than the path, beside it.
const SCALE: float = 0.7
const OFFSET: Vector2 = Vector2(40.0, 60.0)
## The game a drag is acted in, at 9 frames a second as the demo game draws
## under software rendering: [its frame, how long after the press the frame
## that handles it reads its events (between two reports: the game's clock
## is not the mouse's), and how long after that it handles them].
const DRAG_GAME: Array[float] = [0.11, 0.075, 0.02]
## The game a sketch is acted in, at 5 frames a second (as DRAG_GAME).
const SKETCH_GAME: Array[float] = [0.2, 0.045, 0.012]
## How long after it reads its events a frame other than the press frame
## handles them.
const HANDLED: float = 0.003


## Where the feature is at source time s: it eases out of the start and into
## the end along x (smoothstep over the clip).
static func at(s: float) -> Vector2:
	var u: float = clampf(s / SOURCE_KEYS[-1], 0.0, 1.0)
	return START + Vector2(LENGTH * u * u * (3.0 - 2.0 * u), 0.0)


## Where the pen is when the feature it copies is at source time s.
static func pen(s: float) -> Vector2:
	return START + (at(s) - START) * SCALE + OFFSET


## The clip's path sampled 961 times: [times, points].
static func path() -> Array:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 961:
		var s: float = 2.0 * i / 960.0
		times.append(s)
		points.append(at(s))
	return [times, points]


## Appends to made and where a report every period at pixel from the press
## to pause s after it (a resting hand's tremor).
static func add_rest(
	made: PackedFloat64Array, where: PackedVector2Array, pause: float, pixel: Vector2
) -> void:
	for r: int in range(1, roundi(pause / REPORT) + 1):
		made.append(r * REPORT)
		where.append(pixel)


## Appends to made and where a report every period (REPORT unless given) of
## the hand that set off pause s after the press and goes on at the target
## timing, up to where it arrives at the end; place gives the pixel for a
## source time (a Vector2, rounded here). Unless within, a report at the last
## one's pixel is not made (a mouse that reports only a new pixel).
static func add_acting(
	made: PackedFloat64Array,
	where: PackedVector2Array,
	pause: float,
	place: Callable,
	within: bool = true,
	period: float = REPORT
) -> void:
	for k: int in range(1, floori(TARGET_KEYS[-1] / period + 1e-9) + 1):
		var acted: float = k * period
		var pixel: Vector2 = place.call(TargetTiming.source_at(acted, TARGET_KEYS, SOURCE_KEYS))
		pixel = pixel.round()
		if within or pixel != where[-1]:
			made.append(pause + acted)
			where.append(pixel)


## When each event made at made is handled, and by which frame:
## [PackedFloat64Array, PackedInt32Array]. Framed, each is read by the first
## of game's frames after it was made (game as DRAG_GAME: the frames a frame
## apart, the press frame reading and handling late, the others HANDLED
## after they read, each event 10 us after the one before); otherwise each
## at its own time, frame -1.
static func handed_over(made: PackedFloat64Array, framed: bool, game: Array[float]) -> Array:
	var frame: float = game[0]
	var press_read: float = game[1]
	var press_handled: float = game[2]
	var handled: PackedFloat64Array = PackedFloat64Array()
	var frames: PackedInt32Array = PackedInt32Array()
	var index: int = 0
	var read: float = press_read
	for i: int in made.size():
		while made[i] > read:
			index += 1
			read += frame
		var late: float = press_handled if index == 0 else HANDLED
		handled.append(read + late + 1e-5 * i if framed else made[i])
		frames.append(index if framed else -1)
	return [handled, frames]


## Each key's signed error in frames of a drag along the path whose events
## are at where, handed over as handed_over gives (empty: no map).
static func dragged(where: PackedVector2Array, handled: Array) -> PackedFloat64Array:
	var along: Array = path()
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.proximity_radius = 32.0
	if not drag.setup(along[0], along[1]):
		return PackedFloat64Array()
	if not drag.begin(where[0], 0.0, handled[0][0], handled[1][0]):
		return PackedFloat64Array()
	for i: int in range(1, where.size()):
		drag.motion(where[i], handled[0][i], handled[1][i])
	return key_errors(drag.finish(0.0, SOURCE_KEYS[-1]))


## Each key's signed error in frames of a sketch of the path's shape whose
## events are at where, handed over as handed_over gives (empty: no map).
static func sketched(where: PackedVector2Array, handled: Array) -> PackedFloat64Array:
	var along: Array = path()
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	if not sketch.setup(along[0], along[1]):
		return PackedFloat64Array()
	if not sketch.begin(where[0], handled[0][0], handled[1][0]):
		return PackedFloat64Array()
	for i: int in range(1, where.size()):
		sketch.motion(where[i], handled[0][i], handled[1][i])
	if not sketch.end_stroke() or not sketch.is_matched():
		return PackedFloat64Array()
	return key_errors(sketch.finish(0.0, SOURCE_KEYS[-1]))


## Each key's signed error in frames of map against the target timing (empty
## when there is no map).
static func key_errors(map: DragimationTimeMap) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	if map == null:
		return out
	for k: int in SOURCE_KEYS.size():
		out.append((map.playback_at(SOURCE_KEYS[k]) - TARGET_KEYS[k]) * FPS)
	return out


## The mean of the errors' magnitudes.
static func mean(errors: PackedFloat64Array) -> float:
	var sum: float = 0.0
	for e: float in errors:
		sum += absf(e) / errors.size()
	return sum
