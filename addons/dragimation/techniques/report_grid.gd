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
	var a: float = lowest
	var b: float = highest
	for step: int in 40:
		var u: float = lerpf(a, b, 1.0 / 3.0)
		var v: float = lerpf(a, b, 2.0 / 3.0)
		if room(earliest, latest, run, u, late)[0] < room(earliest, latest, run, v, late)[0]:
			a = u
		else:
			b = v
	return (a + b) / 2.0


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
