extends RefCounted
## What the interval before each counted event of a performance was: as
## usual, a rest (long, the pointer hardly moved: the hand stopped, which no
## event reports), or a stalled frame (long, the pointer went on while the
## program did not listen); and when the hand set off.

enum Gap { STEADY, REST, STALL }

## An interval between two events longer than this many event periods holds a rest.
const REST_PERIODS: float = 2.5
## ...unless the pointer moved more than this many usual steps across it.
const STALL_STEPS: float = 4.0


## The pointer's usual motion between events (times, positions; picked: the
## events that count) that follow each other within a rest's interval:
## Vector2(median step in pixels, median speed in pixels per second); a step
## is at least a pixel.
static func typical_motion(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	picked: PackedInt32Array,
	period: float
) -> Vector2:
	var steps: PackedFloat64Array = PackedFloat64Array()
	var speeds: PackedFloat64Array = PackedFloat64Array()
	for n: int in range(1, picked.size()):
		var dt: float = times[picked[n]] - times[picked[n - 1]]
		var d: float = positions[picked[n]].distance_to(positions[picked[n - 1]])
		if dt > 0.0 and dt <= REST_PERIODS * period and d > 0.0:
			steps.append(d)
			speeds.append(d / dt)
	if steps.is_empty():
		return Vector2(1.0, 0.0)
	steps.sort()
	speeds.sort()
	return Vector2(maxf(1.0, steps[steps.size() / 2]), speeds[speeds.size() / 2])


## What the interval before each picked event was (Gap values; the first
## STEADY): a rest when long and the pointer hardly moved across it, a
## stalled frame when long and it went on. speed: typical_motion's.
static func gaps(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	picked: PackedInt32Array,
	period: float,
	speed: Vector2
) -> Array[int]:
	var out: Array[int] = [Gap.STEADY]
	for n: int in range(1, picked.size()):
		if times[picked[n]] - times[picked[n - 1]] <= REST_PERIODS * period:
			out.append(Gap.STEADY)
		elif positions[picked[n]].distance_to(positions[picked[n - 1]]) <= STALL_STEPS * speed.x:
			out.append(Gap.REST)
		else:
			out.append(Gap.STALL)
	return out


## When the feature left the press point (event 0); first: the first event
## that moved. Moving on from the press (that event within a period and a
## half of it): at the press. After a pause: between the poll before that
## event (which saw no motion) and the event, so half a period before it;
## unless that event is many steps away (the program did not listen for a
## while): then as long before as the way takes at the usual speed (not
## before the press).
static func departure(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	first: int,
	period: float,
	speed: Vector2
) -> float:
	if times[first] - times[0] <= 1.5 * period:
		return times[0]
	var moved: float = positions[first].distance_to(positions[0])
	if moved > STALL_STEPS * speed.x and speed.y > 0.0:
		return maxf(times[0], times[first] - moved / speed.y)
	return times[first] - 0.5 * period
