extends RefCounted
## The stroke of a sketch: the pen's points as the pointer reports them, the
## time of each, and the recorded event each came from (a repeated position
## or a clock going back carries no pace and adds no point).

const EventLog := preload("res://addons/dragimation/techniques/event_log.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")

## The pen's points on screen.
var points: PackedVector2Array = PackedVector2Array()
## When the pen was at each point (wall clock seconds).
var times: PackedFloat64Array = PackedFloat64Array()
## The event each point came from: its index in the performance's event log.
var events: PackedInt32Array = PackedInt32Array()


## Starts the stroke at pen, at time (the press: event 0).
func start(pen: Vector2, time: float) -> void:
	points = PackedVector2Array([pen])
	times = PackedFloat64Array([time])
	events = PackedInt32Array([0])


## Adds the pen at pen at time, from event number event; false (nothing
## added) when it did not move or the clock went back.
func add(pen: Vector2, time: float, event: int) -> bool:
	var last: int = points.size() - 1
	if time < times[last] or pen == points[last]:
		return false
	points.append(pen)
	times.append(time)
	events.append(event)
	return true


## Drops the stroke.
func clear() -> void:
	points = PackedVector2Array()
	times = PackedFloat64Array()
	events = PackedInt32Array()


## How many points the stroke has.
func size() -> int:
	return points.size()


## Each point at its event's own time (log: the performance's events); the
## pen left its first point when it first moved (a pause after the press
## costs nothing).
func retime(log: EventLog) -> void:
	if events.size() < 2:
		return
	var period: float = log.period()
	var at: PackedFloat64Array = log.times()
	for n: int in range(1, events.size()):
		times[n] = at[events[n]]
	var positions: PackedVector2Array = log.positions()
	var speed: Vector2 = RestsAndStalls.typical_motion(at, positions, log.counted(), period)
	times[0] = RestsAndStalls.departure(at, positions, events[1], period, speed)


## The salient points found (indices into points), each moved to the middle
## in time of the whole-pixel run it ends: the pen reports whole pixels, so
## around an extremum it runs along one row (or column) for a while, and the
## extremum found is one end of that run, up to half the run early or late.
## Each stays between its neighbours.
func centred(found: PackedInt32Array) -> PackedInt32Array:
	var out: PackedInt32Array = found.duplicate()
	var last: int = points.size() - 1
	for n: int in out.size():
		var k: int = out[n]
		var best: Vector2i = Vector2i(k, k)
		for axis: int in 2:
			var lo: int = k
			var hi: int = k
			while lo > 0 and points[lo - 1][axis] == points[k][axis]:
				lo -= 1
			while hi < last and points[hi + 1][axis] == points[k][axis]:
				hi += 1
			if hi - lo > best.y - best.x:
				best = Vector2i(lo, hi)
		var middle: float = (times[best.x] + times[best.y]) / 2.0
		var at: int = best.x
		for i: int in range(best.x, best.y + 1):
			if absf(times[i] - middle) < absf(times[at] - middle):
				at = i
		var floor_index: int = (out[n - 1] + 1) if n > 0 else 1
		var ceiling: int = (found[n + 1] - 1) if n + 1 < out.size() else last - 1
		out[n] = clampi(at, floor_index, maxi(floor_index, ceiling))
	return out
