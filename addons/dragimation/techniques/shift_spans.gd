extends RefCounted
## When Shift was held during a performance: a pause made with Shift held
## becomes a held pose (the whole character keyed still for the pause).
## Kept as pairs of wall-clock times, the clock the events use.

# Shift down and up times, flat; up INF while it is held.
var _spans: PackedFloat64Array = PackedFloat64Array()


## Forgets every span.
func clear() -> void:
	_spans = PackedFloat64Array()


## Shift went down (or up) at time; a time that is not a finite number says
## nothing about when it did.
func mark(down: bool, time: float) -> void:
	if not is_finite(time):
		return
	var is_down: bool = not _spans.is_empty() and _spans[-1] == INF
	if down and not is_down:
		_spans.append_array([time, INF])
	elif not down and is_down:
		_spans[-1] = time


## True when Shift was down at some time between from and to.
func during(from: float, to: float) -> bool:
	for i: int in range(0, _spans.size(), 2):
		if _spans[i] < to and _spans[i + 1] > from:
			return true
	return false
