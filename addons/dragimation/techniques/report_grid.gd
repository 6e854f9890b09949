extends RefCounted
## The report grids a run of events, one report apart, can lie on: a grid is
## a report at a start time and every period after it; each event happened
## after its window's earliest (less a delay it may have reached the program
## late by) and by its latest. How much room a grid of one period leaves
## them, the period that leaves the most, where the grids stop passing, and
## the least delay that lets one pass: what the event clock (event_timing.gd)
## reads the pointer's report period and phase from.


## The least delay (0 up to latency) by which the events of run may have come
## late that lets a grid of a period in lowest..highest pass through all
## their windows; NAN when none does.
static func least_late(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	lowest: float,
	highest: float,
	latency: float
) -> float:
	if room_at(earliest, latest, run, lowest, highest, 0.0) > 0.0:
		return 0.0
	if not (room_at(earliest, latest, run, lowest, highest, latency) > 0.0):
		return NAN
	var late: float = 0.0
	var enough: float = latency
	for step: int in 20:
		var middle: float = (late + enough) / 2.0
		if room_at(earliest, latest, run, lowest, highest, middle) > 0.0:
			enough = middle
		else:
			late = middle
	return enough


## The most room a grid of a period in lowest..highest leaves the events of
## run (events late by up to late allowed).
static func room_at(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	lowest: float,
	highest: float,
	late: float
) -> float:
	var widest: float = widest(earliest, latest, run, lowest, highest, late)
	return room(earliest, latest, run, widest, late)[0]


## The period in lowest..highest whose grid leaves the events of run the most
## room in their windows (events late by up to late allowed): the room is
## concave in the period.
static func widest(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	lowest: float,
	highest: float,
	late: float
) -> float:
	var room_at: Callable = func(q: float) -> float: return room(earliest, latest, run, q, late)[0]
	return _peak(room_at, lowest, highest)


## The period between inside (whose grid passes through every window of the
## events of run) and outside where the grids stop passing (or outside).
static func edge(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	inside: float,
	outside: float,
	late: float
) -> float:
	if room(earliest, latest, run, outside, late)[0] > 0.0:
		return outside
	for step: int in 30:
		var middle: float = (inside + outside) / 2.0
		if room(earliest, latest, run, middle, late)[0] > 0.0:
			inside = middle
		else:
			outside = middle
	return inside


## [room, start] for the grid of period q over the events of run, one
## report apart (each may be late by up to late): how much later than the
## latest start any event's window allows the earliest end allows (negative:
## no grid of that period passes), and the start in the middle of the room.
static func room(
	earliest: PackedFloat64Array, latest: PackedFloat64Array, run: Vector2i, q: float, late: float
) -> PackedFloat64Array:
	var after: float = -INF
	var before: float = INF
	for k: int in range(run.x, run.y):
		after = maxf(after, earliest[k] - late - q * (k - run.x))
		before = minf(before, latest[k] - q * (k - run.x))
	return PackedFloat64Array([before - after, (before + after) / 2.0])


## The periods in lowest..highest whose grids pass through the windows of
## every one of runs (by run: when its events came after, afters, and how
## late they may be, lates; latest: by when each happened): [slowest,
## fastest], slowest above fastest where none passes them all.
static func passing(
	afters: Array[PackedFloat64Array],
	latest: PackedFloat64Array,
	runs: Array[Vector2i],
	lates: PackedFloat64Array,
	lowest: float,
	highest: float
) -> PackedFloat64Array:
	var slowest: float = lowest
	var fastest: float = highest
	for r: int in runs.size():
		var after: PackedFloat64Array = afters[r]
		var widest: float = widest(after, latest, runs[r], lowest, highest, lates[r])
		slowest = maxf(slowest, edge(after, latest, runs[r], widest, lowest, lates[r]))
		fastest = minf(fastest, edge(after, latest, runs[r], widest, highest, lates[r]))
	return PackedFloat64Array([slowest, fastest])


## The period in slowest..fastest (as [method passing] gives them for runs)
## whose grid leaves every run the most room in its windows. The periods
## that pass are not spread evenly about the true one (their grids stop
## passing where one touches a window's edge, nearer on one side), so their
## middle can be a percent off, which over a clip of a few hundred reports
## puts the clock a report or more astray; the grid that leaves every run the
## most room lies nearest the true one. The least room of the runs is
## concave in the period, as each is.
static func most_room(
	afters: Array[PackedFloat64Array],
	latest: PackedFloat64Array,
	runs: Array[Vector2i],
	lates: PackedFloat64Array,
	slowest: float,
	fastest: float
) -> float:
	var room_at: Callable = func(q: float) -> float:
		return least_room(afters, latest, runs, lates, q)
	return _peak(room_at, slowest, fastest)


## The period in lowest..highest whose grid asks the least delay of the
## windows of runs altogether (by run: when its events came after, afters;
## latest: by when each happened), where no grid passes them all without
## one: a frame that read its events early delays every event of its
## burst, and frames are loaded one at a time, so the sum of the delays
## each window asks is a measure a single loaded frame does not tilt, as
## the least delay they all share is (the grid then turns to meet that
## frame's window at the others' expense). The sum is convex in the
## period.
static func least_delayed(
	afters: Array[PackedFloat64Array],
	latest: PackedFloat64Array,
	runs: Array[Vector2i],
	lowest: float,
	highest: float
) -> float:
	var room_at: Callable = func(q: float) -> float: return -delays(afters, latest, runs, q)
	return _peak(room_at, lowest, highest)


## The delays the windows of runs ask of the grids of period q, summed
## (each run's grid as late as its events' latest allow; a window: the
## events of a run that came after one time, the first of them the one
## that asks it).
static func delays(
	afters: Array[PackedFloat64Array], latest: PackedFloat64Array, runs: Array[Vector2i], q: float
) -> float:
	var total: float = 0.0
	for r: int in runs.size():
		var after: PackedFloat64Array = afters[r]
		var run: Vector2i = runs[r]
		var before: float = INF
		for k: int in range(run.x, run.y):
			before = minf(before, latest[k] - q * (k - run.x))
		for k: int in range(run.x, run.y):
			if k == run.x or after[k] != after[k - 1]:
				total += maxf(0.0, after[k] - before - q * (k - run.x))
	return total


## The least room a grid of period q leaves any of runs in its windows (by
## run: when its events came after and how late they may be; latest: by
## when).
static func least_room(
	afters: Array[PackedFloat64Array],
	latest: PackedFloat64Array,
	runs: Array[Vector2i],
	lates: PackedFloat64Array,
	q: float
) -> float:
	var least: float = INF
	for r: int in runs.size():
		least = minf(least, room(afters[r], latest, runs[r], q, lates[r])[0])
	return least


## [when each event of run came after, the least delay (up to latency) that
## lets a grid of a period in lowest..highest pass, the run that delay is
## for] (NAN delay: none passes): each event after earliest, but where the
## events of burst (first, end: one burst's, which the frame before read a
## while before it handled them) need a longer delay than the rest, they
## come after up to by more before it, so that burst does not hold every
## other window of the run to its delay. A run starts with the event before
## its first fast one, taken to be a report before it; a hand that sped up
## across that step took longer (a step of two pixels can span three
## reports), so where the run needs a delay and passes without one once that
## event is left out, it is left out (its window says it came earlier).
static func pinned(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	lowest: float,
	highest: float,
	latency: float,
	burst: Vector2i,
	by: float
) -> Array:
	var late: float = least_late(earliest, latest, run, lowest, highest, latency)
	if not (late == 0.0) and run.y - run.x > 2:
		var rest: Vector2i = Vector2i(run.x + 1, run.y)
		if least_late(earliest, latest, rest, lowest, highest, latency) == 0.0:
			return [earliest, 0.0, rest]
	if late == 0.0 or burst.y <= burst.x:
		return [earliest, late, run]
	var after: PackedFloat64Array = eased(earliest, run, burst, by)
	var eased_late: float = least_late(after, latest, run, lowest, highest, latency)
	if is_nan(eased_late) or (not is_nan(late) and eased_late >= late):
		return [earliest, late, run]
	return [after, eased_late, run]


## earliest with those of the events of run in burst (first, end) by earlier.
static func eased(
	earliest: PackedFloat64Array, run: Vector2i, burst: Vector2i, by: float
) -> PackedFloat64Array:
	var out: PackedFloat64Array = earliest.duplicate()
	for i: int in range(maxi(burst.x, run.x), mini(burst.y, run.y)):
		out[i] -= by
	return out


# Where in a..b the concave room_at (a period -> the room its grid leaves)
# peaks: thirds taken off the side that leaves less, 40 times over (a part
# in 10^7 of the span).
static func _peak(room_at: Callable, a: float, b: float) -> float:
	for step: int in 40:
		var u: float = lerpf(a, b, 1.0 / 3.0)
		var v: float = lerpf(a, b, 2.0 / 3.0)
		if room_at.call(u) < room_at.call(v):
			a = u
		else:
			b = v
	return (a + b) / 2.0
