extends RefCounted
## Keeps each burst's events in the burst's window: after the frame before
## handed over its events, by its own handing over (event_timing.gd). The
## rules that place them read the report period first, and one read wrong
## can put a run's grid, and the events on it, a frame or more before the
## events came; a placement that leaves an event outside its window is not
## used: the burst's events are moved into the window ([method keep]).


## Moves the events of each burst (starts: the index of each burst's first
## event, then the event count; bursts: each event's frame, -1 on its own)
## that times places outside the burst's window (arrivals: when each event
## was handed over) into it: the burst's span, cut to the window, holds its
## events as they were spaced (a burst after a rest keeps its place at the
## window's end); where nothing of it is left in the window, they are spread
## evenly over the window. The first burst has no frame before it: its
## window ends at its arrival and is taken as long as its events a report
## period p apart. Returns how many bursts moved.
static func keep(
	times: PackedFloat64Array,
	arrivals: PackedFloat64Array,
	bursts: PackedInt64Array,
	starts: PackedInt32Array,
	p: float
) -> int:
	var moved: int = 0
	for j: int in starts.size() - 1:
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		var last: int = first + n - 1
		if bursts[first] < 0:
			continue
		var by: float = arrivals[first]
		var after: float = arrivals[starts[j - 1]] if j > 0 else -INF
		var inside: bool = true
		for i: int in range(first, first + n):
			inside = inside and times[i] > after and times[i] <= by
		if inside:
			continue
		if j == 0:
			after = by - n * p
		# Two frames handed over at once leave no room between them.
		if not (by > after):
			continue
		var room: float = (by - after) / (2.0 * n)
		var lo: float = maxf(times[first], after + room)
		var hi: float = minf(times[last], by)
		var was: PackedFloat64Array = times.slice(first, first + n)
		for k: int in n:
			if n == 1:
				times[first] = clampf(was[0], after + room, by)
			elif hi > lo:
				times[first + k] = lo + (hi - lo) * (was[k] - was[0]) / (was[n - 1] - was[0])
			else:
				times[first + k] = after + (by - after) * (k + 0.5) / n
		moved += 1
	return moved
