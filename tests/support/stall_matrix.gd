extends RefCounted
## The matrix the event-timing tests act over: a 125 Hz whole-pixel mouse
## delivered as X11 and Godot deliver it (pointer_model.gd) at 5 to 144
## editor frames per second, with no stall or a stall of 50 to 400 ms at
## the press or mid-way, the hand setting off 0 to 0.6 s after the press and
## acting a timing whose pace changes at every key, then resting a moment
## before it lets go.

const PointerModel := preload("res://tests/support/pointer_model.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const PAUSES: Array[float] = [0.0, 0.02, 0.05, 0.1, 0.3, 0.6]
const FPS: Array[float] = [5.0, 10.0, 30.0, 144.0]
const STALLS: Array[float] = [0.05, 0.15, 0.4]
## The hand rests this long at the end before letting go.
const END_REST: float = 0.08
## The scrub's timeline bar: 260 px for the 2 s clip.
const BAR: Rect2 = Rect2(10, 0, 260, 20)
## Where the scrub's clock reads at the press (s): not zero, as an editor's.
const SCRUB_CLOCK: float = 40.0


## Every case: {"model" (a PointerModel at the case's frame rate and
## stall), "pause" (s after the press), "name" (what the case is, for a
## message)}.
static func cases() -> Array[Dictionary]:
	var out: Array[Dictionary] = []
	for fps: float in FPS:
		for pause: float in PAUSES:
			for stall: Vector2 in _stalls():
				var model: PointerModel = PointerModel.new()
				model.fps = fps
				model.stall_at_press = stall.x
				model.stall_mid = stall.y
				model.stall_at = pause + 1.0
				var name: String = (
					"%d fps, pause %.2f s, stall %.2f s at the press, %.2f s mid-way"
					% [fps, pause, stall.x, stall.y]
				)
				out.append({"model": model, "pause": pause, "name": name})
	return out


## How many cases there are.
static func count() -> int:
	return FPS.size() * PAUSES.size() * (1 + 2 * STALLS.size())


## How long the hand acts after the press when it sets off pause s after it.
static func acting(pause: float) -> float:
	return pause + TARGET_KEYS[-1] + END_REST


# No stall, then each stall at the press, then each mid-way.
static func _stalls() -> Array[Vector2]:
	var out: Array[Vector2] = [Vector2.ZERO]
	for s: float in STALLS:
		out.append(Vector2(s, 0.0))
	for s: float in STALLS:
		out.append(Vector2(0.0, s))
	return out


## The events model delivers of a hand that scrubs BAR at the target
## timing, setting off pause s after the press.
static func scrub_events(model: PointerModel, pause: float) -> Array[Dictionary]:
	var hand: Callable = func(t: float) -> Vector2:
		var s: float = TargetTiming.source_at(maxf(0.0, t - pause), TARGET_KEYS, SOURCE_KEYS)
		return Vector2(lerpf(BAR.position.x, BAR.end.x, s / SOURCE_KEYS[-1]), BAR.get_center().y)
	return model.deliver(hand, acting(pause))


## Gives scrub (set up on BAR) the press and motions of events, each at
## clock (the reading at the model's zero) plus its arrival; returns the
## events given, in order (the release ends the scrub: the caller finishes
## it).
static func scrubbed(
	scrub: DragimationScrubPerformance, events: Array[Dictionary], clock: float = SCRUB_CLOCK
) -> Array[Dictionary]:
	var given: Array[Dictionary] = []
	for e: Dictionary in events:
		if e.kind == "press":
			scrub.begin(e.at.x, clock + e.arrival, e.burst)
		elif e.kind == "motion":
			scrub.motion(e.at.x, clock + e.arrival, e.burst)
		else:
			continue
		given.append(e)
	return given
