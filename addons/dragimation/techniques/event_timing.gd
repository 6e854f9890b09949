extends RefCounted
## When each pointer event of a performance happened. Godot gives input
## events no timestamp and handles them once per frame, so the events of one
## frame arrive together (a burst) after the fact. This estimates each
## event's own time from when its burst arrived:
##
## - the pointer's event period is the time the bursts of steady motion
##   cover over their events, so a 125 Hz mouse at 10 editor frames per
##   second is told from one event per frame;
## - a burst that fills its interval is spread evenly over it (the events
##   happened during the interval since the previous burst);
## - a pointer at rest sends nothing, so a long interval is a rest: the burst
##   that ends it is placed at its end (the motion resumed just before it
##   arrived), and a short burst before a rest at its start (the motion ran
##   on from the previous frame, then stopped).
##
## Without burst ids (burst -1) every event is its own burst and its arrival
## time is its time.

## The period assumed before two bursts have been seen: a 125 Hz mouse.
const DEFAULT_PERIOD: float = 1.0 / 125.0
## A burst whose events at the pointer's period cover less than this share of
## its interval did not move all through it.
const FULL_SHARE: float = 0.75
## An interval this many times the typical frame interval holds a rest.
const REST_FRAMES: float = 1.5

var _arrivals: PackedFloat64Array = PackedFloat64Array()
var _bursts: PackedInt64Array = PackedInt64Array()


## Forgets every event.
func clear() -> void:
	_arrivals = PackedFloat64Array()
	_bursts = PackedInt64Array()


## Records an event that was handled at arrival seconds, in the frame burst
## (events with one burst id arrived together; -1: on its own). Returns its index.
func add(arrival: float, burst: int = -1) -> int:
	var last: int = _arrivals.size() - 1
	# A clock that goes back (or is not a number) says nothing new.
	if not is_finite(arrival) or (last >= 0 and arrival < _arrivals[last]):
		arrival = _arrivals[last] if last >= 0 else 0.0
	_arrivals.append(arrival)
	_bursts.append(burst)
	return last + 1


## How many events were recorded.
func size() -> int:
	return _arrivals.size()


## The pointer's event period estimated from the bursts, in seconds: the
## time the bursts of steady motion (intervals of a frame, no rest) cover
## over their events.
func period() -> float:
	var starts: PackedInt32Array = _burst_starts()
	var frame: float = _frame_interval(starts)
	var covered: float = 0.0
	var events: int = 0
	for j: int in range(1, starts.size() - 1):
		var gap: float = _arrivals[starts[j]] - _arrivals[starts[j - 1]]
		if gap > 0.0 and gap <= REST_FRAMES * frame:
			covered += gap
			events += starts[j + 1] - starts[j]
	return covered / events if events > 0 and covered > 0.0 else DEFAULT_PERIOD


## Each event's estimated time, in order and strictly increasing.
## event_period: [method period] of these events (the caller needs it too,
## so it is estimated once).
func times(event_period: float) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(_arrivals.size())
	if _arrivals.is_empty():
		return out
	var starts: PackedInt32Array = _burst_starts()
	var count: int = starts.size() - 1
	var p: float = event_period
	var gaps: PackedFloat64Array = PackedFloat64Array()
	gaps.resize(count)
	gaps[0] = INF
	for j: int in range(1, count):
		gaps[j] = _arrivals[starts[j]] - _arrivals[starts[j - 1]]
	var frame: float = _frame_interval(starts)
	var full: Array[bool] = []
	for j: int in count:
		var n: int = starts[j + 1] - starts[j]
		full.append(j > 0 and gaps[j] <= REST_FRAMES * frame and n * p >= FULL_SHARE * gaps[j])
	for j: int in count:
		var n: int = starts[j + 1] - starts[j]
		var arrived: float = _arrivals[starts[j]]
		var after_rest: bool = j == 0 or gaps[j] > REST_FRAMES * frame
		var rest_follows: bool = j + 1 == count or gaps[j + 1] > REST_FRAMES * frame
		for i: int in n:
			var t: float
			if full[j] or (not after_rest and not rest_follows):
				t = arrived - gaps[j] + (i + 1) * gaps[j] / n
			elif not after_rest and j > 0 and full[j - 1]:
				# Ran on from the previous frame, then stopped: at the start.
				t = arrived - gaps[j] + (i + 1) * minf(p, gaps[j] / n)
			else:
				# Resumed after a rest: the burst ends when it arrived.
				t = arrived - (n - 1 - i) * p
			out[starts[j] + i] = t
	# Keep the order the events came in, each after the one before it.
	for i: int in range(1, out.size()):
		out[i] = maxf(out[i], out[i - 1] + 1e-6)
	return out


# Index of each burst's first event, then the event count.
func _burst_starts() -> PackedInt32Array:
	var starts: PackedInt32Array = PackedInt32Array()
	for i: int in _arrivals.size():
		if i == 0 or _bursts[i] < 0 or _bursts[i] != _bursts[i - 1]:
			starts.append(i)
	starts.append(_arrivals.size())
	return starts


# The typical interval between bursts: the median (rests are few).
func _frame_interval(starts: PackedInt32Array) -> float:
	var gaps: PackedFloat64Array = PackedFloat64Array()
	for j: int in range(1, starts.size() - 1):
		gaps.append(_arrivals[starts[j]] - _arrivals[starts[j - 1]])
	return _median(gaps, DEFAULT_PERIOD)


func _median(values: PackedFloat64Array, fallback: float) -> float:
	if values.is_empty():
		return fallback
	values.sort()
	return values[values.size() / 2]
