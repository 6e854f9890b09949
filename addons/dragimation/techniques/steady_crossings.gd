extends RefCounted
## Which report each of a slow hand's events came at, chosen for the run of
## them together. A whole-pixel pointer reports a new pixel at the first
## report after the hand crossed into it, so an event one pixel on from the
## one before is the report that follows the crossing; a frame's window
## holds several reports, and placed event by event a slow run's events come
## a report either way in turn. The hand's pace changes little from one
## pixel to the next except at a few places, so the crossings of a stretch of
## pixels lie on a line (a steady pace); each event's window bounds its
## crossing, and together the windows of a stretch pin the lines that pass
## through all of them far closer than any one window does: where every such
## line puts a crossing before one report, that is its event's report. The
## stretches are as long as a steady line passes, so the pace changes where
## no line passes any more, wherever that is.

## A stretch of fewer events than this pins its line too loosely to place them.
const MIN_EVENTS: int = 4
## The pace's spread over the lines of a stretch is read at this many paces
## for the mean report (the extremes are exact).
const PACE_SAMPLES: int = 16
## Two crossings closer than this part of a report are at one time.
const SAME: float = 1e-6


## The time of each of a run of events (one pixel on from the one before
## each, in order) on the report clock (a report at start, every q): the
## report every steady line through the run's windows puts it at; where the
## lines put it at one of two reports, the mean over them (a time between
## the two); NAN where they leave it wider, or its window holds no report
## or is open at one end.
## xs: each event's pixel; earliest, latest: its window (it happened after
## the first, by the second).
static func report_times(
	xs: PackedFloat64Array,
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	start: float,
	q: float
) -> PackedFloat64Array:
	var n: int = xs.size()
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(n)
	out.fill(NAN)
	# Each event's crossing came after the report before its window's first
	# and by its last (low < crossing <= high).
	var at: PackedFloat64Array = PackedFloat64Array()
	var low: PackedFloat64Array = PackedFloat64Array()
	var high: PackedFloat64Array = PackedFloat64Array()
	var index: PackedInt32Array = PackedInt32Array()
	for i: int in n:
		var first: float = ceilf((earliest[i] - start) / q - SAME)
		var last: float = floorf((latest[i] - start) / q + SAME)
		# A window open at one end bounds no line.
		if first <= last and is_finite(first) and is_finite(last):
			at.append(xs[i])
			low.append(start + q * (first - 1.0))
			high.append(start + q * last)
			index.append(i)
	# A stretch taken as long as a line passes runs on past where the pace
	# changed, as long as the windows there leave room for the old pace, so
	# its last events may be placed at a pace they no longer had; taken the
	# other way (from the end back) it is the first ones. Each event is
	# placed where the stretches both ways put it, half way between where
	# they differ by up to a report, and not at all where they differ more.
	var ahead: PackedFloat64Array = _placed_by_stretches(at, low, high, start, q, true)
	var back: PackedFloat64Array = _placed_by_stretches(at, low, high, start, q, false)
	for i: int in at.size():
		# Both are reports (or between two): a report apart is met however
		# the clock's reading rounds them.
		if absf(ahead[i] - back[i]) <= q * (1.0 + SAME):
			out[index[i]] = (ahead[i] + back[i]) / 2.0
	return out


## Puts the run of events from first (xs: each one's pixel, one on from
## the one before; times, earliest, latest: every event's time and window)
## at report_times' times where they lie in their windows. One that would
## then come no later than the event before it, or no earlier than the one
## after, stays where it was.
static func place_run(
	times: PackedFloat64Array,
	xs: PackedFloat64Array,
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	first: int,
	start: float,
	q: float
) -> void:
	var end: int = first + xs.size()
	var placed: PackedFloat64Array = report_times(
		xs, earliest.slice(first, end), latest.slice(first, end), start, q
	)
	var was: PackedFloat64Array = times.slice(first, end)
	for i: int in range(first, end):
		var t: float = placed[i - first]
		if is_finite(t) and t >= earliest[i] and t <= latest[i]:
			times[i] = t
	var moved: bool = true
	while moved:
		moved = false
		for i: int in range(first, end):
			var late: bool = i > 0 and times[i] <= times[i - 1] + SAME * q
			var early: bool = i + 1 < times.size() and times[i + 1] <= times[i] + SAME * q
			if (late or early) and times[i] != was[i - first]:
				times[i] = was[i - first]
				moved = true


## Moves the events from first up to before placed (the first of a run
## that report_times placed; all of one frame, in which the motion starts)
## later together, as far as keeps each at least a report per event before
## placed (times: every event's time; q: the report period). Those events
## end their frame as late as it allows, at the pace of the motion after
## them, but a hand that sets off fast and slows in that frame had not yet
## reached that pace: its first slow events still came a report apart, so
## the pace put them, and the fast ones before them, early; the lines place
## the later of them from the frames after. Where the pace already puts
## them that late or later, they stay.
static func before_placed(times: PackedFloat64Array, first: int, placed: int, q: float) -> void:
	var shift: float = INF
	for i: int in range(first, placed):
		shift = minf(shift, times[placed] - (placed - i) * q - times[i])
	if shift > 0.0 and is_finite(shift):
		for i: int in range(first, placed):
			times[i] += shift


## How many of a run's first events keep the pace of the fast events before
## it: a fast hand moves a pixel or more every report, so each of its events
## is the report after the one before, and where its pace is steady a line
## in pixels per report passes through every one of them (each within half
## a pixel of its pixel). fast: their pixels, in order (a report apart);
## run: the run's pixels. Counts the run's events from its first, each the
## report after the one before, that such a line still passes through; 0
## where no line passes through the fast ones, or fewer than MIN_EVENTS of
## them give one.
static func keeping_pace(fast: PackedFloat64Array, run: PackedFloat64Array) -> int:
	var reports: PackedFloat64Array = PackedFloat64Array()
	var low: PackedFloat64Array = PackedFloat64Array()
	var high: PackedFloat64Array = PackedFloat64Array()
	for x: float in fast + run:
		reports.append(reports.size())
		low.append(x - 0.5)
		high.append(x + 0.5)
	var good: int = fast.size()
	if good < MIN_EVENTS or not _passes(reports, low, high, 0, good, true):
		return 0
	# A run's pixels are one on from the one before, so such a line may pass
	# through all of it: not one event more at a time (_most_passing).
	return _most_passing(reports, low, high, 0, true, good, reports.size()) - fast.size()


## Moves the events from first up to before placed (times: every event's;
## all of one frame, in which the motion starts) earlier together where
## they come later than a report per event before the latest report that
## report_times allows placed (at: its time there, a report or a mean
## between two): the pointer reports no faster than that. Where that bound
## is not a number (no period, no time), they stay.
static func before_latest(
	times: PackedFloat64Array, first: int, placed: int, at: float, start: float, q: float
) -> void:
	var latest: float = start + q * ceilf((at - start) / q - SAME)
	if not (q > 0.0 and is_finite(q) and is_finite(latest)):
		return
	var shift: float = 0.0
	for i: int in range(first, placed):
		shift = minf(shift, latest - (placed - i) * q - times[i])
	if shift < 0.0 and is_finite(shift):
		for i: int in range(first, placed):
			times[i] += shift


# Each event's time (_place) in the longest stretches with a steady line,
# taken from the first event on (forward) or from the last one back; NAN
# where no such stretch of MIN_EVENTS holds it.
static func _placed_by_stretches(
	at: PackedFloat64Array,
	low: PackedFloat64Array,
	high: PackedFloat64Array,
	start: float,
	q: float,
	forward: bool
) -> PackedFloat64Array:
	var m: int = at.size()
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(m)
	out.fill(NAN)
	var edge: int = 0 if forward else m
	while (edge + MIN_EVENTS <= m) if forward else (edge - MIN_EVENTS >= 0):
		var other: int = _longest(at, low, high, edge, forward)
		var j: int = edge if forward else other
		var end: int = other if forward else edge
		if end - j < MIN_EVENTS:
			edge += 1 if forward else -1
			continue
		var placed: PackedFloat64Array = _place(at, low, high, j, end, start, q)
		for i: int in range(j, end):
			out[i] = placed[i - j]
		edge = other
	return out


# The other end of the longest stretch from edge through whose boxes a
# steady line passes: forward, the end (exclusive) of the one from edge on
# (edge + 1 when none passes through two); back, the first event of the one
# that ends before edge (edge - 1 likewise).
static func _longest(
	at: PackedFloat64Array,
	low: PackedFloat64Array,
	high: PackedFloat64Array,
	edge: int,
	forward: bool
) -> int:
	var room: int = at.size() - edge if forward else edge
	var sign: int = 1 if forward else -1
	return edge + sign * _most_passing(at, low, high, edge, forward, 1, room)


# The most events, from good (through whose boxes a steady line passes) up
# to room, from edge on (forward) or before it whose boxes a steady line
# passes through: doubling, then halving, as adding a box only takes lines
# away, so a long stretch costs a few tries, not one for every event.
static func _most_passing(
	at: PackedFloat64Array,
	low: PackedFloat64Array,
	high: PackedFloat64Array,
	edge: int,
	forward: bool,
	good: int,
	room: int
) -> int:
	var bad: int = room + 1
	var step: int = 1
	while good < room:
		var next: int = mini(room, good + step)
		if not _passes(at, low, high, edge, next, forward):
			bad = next
			break
		good = next
		step *= 2
	while bad - good > 1:
		var middle: int = (good + bad) / 2
		if _passes(at, low, high, edge, middle, forward):
			good = middle
		else:
			bad = middle
	return good


# True when a steady line passes through the boxes of the count events
# from edge on (forward) or before it.
static func _passes(
	at: PackedFloat64Array,
	low: PackedFloat64Array,
	high: PackedFloat64Array,
	edge: int,
	count: int,
	forward: bool
) -> bool:
	var j: int = edge if forward else edge - count
	var room: Array[PackedFloat64Array] = _room_by_pace(at, low, high, j, j + count)
	if room.is_empty():
		return false
	for k: int in room[0].size():
		if room[2][k] - room[1][k] > 0.0:
			return true
	return false


# The lines through the boxes of j..end (exclusive): a crossing at pixel x
# at a + d (x - at[j]), d the time a pixel takes. The boxes bound a for each
# d from below (after: the highest of low - d u, u = x - at[j]) and above
# (before: the lowest of high - d u), both piecewise linear in d; the lines
# are the polygon between them. Returns its corners, [d, after, before] by
# d (empty: no line passes); where one passes, hulls gets the two bounds'
# hulls (_hull's: after's, then before's).
static func _lines(
	at: PackedFloat64Array,
	low: PackedFloat64Array,
	high: PackedFloat64Array,
	j: int,
	end: int,
	hulls: Array = []
) -> Array[PackedFloat64Array]:
	var corners: Array[PackedFloat64Array] = []
	var room: Array[PackedFloat64Array] = _room_by_pace(at, low, high, j, end)
	if room.is_empty():
		return corners
	var ds: PackedFloat64Array = room[0]
	var lows: PackedFloat64Array = room[1]
	var highs: PackedFloat64Array = room[2]
	var after: Array[PackedFloat64Array] = [room[3], room[4], room[5]]
	var before: Array[PackedFloat64Array] = [room[6], room[7], room[8]]
	# The room (highs - lows) is concave in d: it is positive on one
	# interval, whose ends lie between a corner with room and one without.
	var from: int = -1
	var to: int = -1
	for k: int in ds.size():
		if highs[k] - lows[k] > 0.0:
			to = k
			if from < 0:
				from = k
	if from < 0:
		return corners
	var paces: PackedFloat64Array = ds.slice(from, to + 1)
	if from > 0:
		var r0: float = highs[from - 1] - lows[from - 1]
		var r1: float = highs[from] - lows[from]
		paces.insert(0, lerpf(ds[from - 1], ds[from], -r0 / (r1 - r0)))
	if to + 1 < ds.size():
		var r0: float = highs[to] - lows[to]
		var r1: float = highs[to + 1] - lows[to + 1]
		paces.append(lerpf(ds[to], ds[to + 1], r0 / (r0 - r1)))
	lows = _hull_at(after, paces, 1.0)
	highs = _hull_at(before, paces, -1.0)
	for k: int in paces.size():
		corners.append(PackedFloat64Array([paces[k], lows[k], highs[k]]))
	hulls.append(after)
	hulls.append(before)
	return corners


# The bounds the boxes of j..end (exclusive) put on a (see _lines) at each
# pace where either bound bends, from 0 to the slowest a line can have:
# [the paces, after at each, before at each, then after's hull and
# before's (_hull's three arrays each)]; empty where no pace is possible.
static func _room_by_pace(
	at: PackedFloat64Array, low: PackedFloat64Array, high: PackedFloat64Array, j: int, end: int
) -> Array[PackedFloat64Array]:
	var out: Array[PackedFloat64Array] = []
	var span: float = at[end - 1] - at[j]
	if end - j < 2 or not (span > 0.0):
		return out
	# No pace is slower than crossing the span between its boxes' extremes.
	var slowest: float = (high[end - 1] - low[j]) / span
	if not (slowest > 0.0):
		return out
	var after: Array[PackedFloat64Array] = _hull(at, low, j, end, 1.0)
	var before: Array[PackedFloat64Array] = _hull(at, high, j, end, -1.0)
	var ds: PackedFloat64Array = PackedFloat64Array([0.0, slowest])
	for d: float in after[2] + before[2]:
		if d > 0.0 and d < slowest:
			ds.append(d)
	ds.sort()
	out.append(ds)
	out.append(_hull_at(after, ds, 1.0))
	out.append(_hull_at(before, ds, -1.0))
	out.append_array(after)
	out.append_array(before)
	return out


# The bound the boxes' edges put on a at each pace (edge: low with side 1,
# the highest of low - d u; high with side -1, the lowest of high - d u):
# the upper envelope of the lines side * (edge - d u) in d, u = at - at[j],
# by the usual monotone hull over their slopes in order. Returns [the hull's
# slopes, its heights, the paces at which each line gives way to the next].
static func _hull(
	at: PackedFloat64Array, edge: PackedFloat64Array, j: int, end: int, side: float
) -> Array[PackedFloat64Array]:
	var slopes: PackedFloat64Array = PackedFloat64Array()
	var heights: PackedFloat64Array = PackedFloat64Array()
	for k: int in end - j:
		# Slopes -side u in increasing order: u falls for side 1, rises for -1.
		var i: int = end - 1 - k if side > 0.0 else j + k
		var slope: float = -side * (at[i] - at[j])
		var height: float = side * edge[i]
		while slopes.size() >= 2:
			var a: int = slopes.size() - 2
			var b: int = slopes.size() - 1
			var a_i: float = (heights[a] - height) / (slope - slopes[a])
			var a_b: float = (heights[a] - heights[b]) / (slopes[b] - slopes[a])
			if a_i <= a_b:
				slopes.resize(b)
				heights.resize(b)
			else:
				break
		slopes.append(slope)
		heights.append(height)
	var bends: PackedFloat64Array = PackedFloat64Array()
	for h: int in range(1, slopes.size()):
		bends.append((heights[h - 1] - heights[h]) / (slopes[h] - slopes[h - 1]))
	return [slopes, heights, bends]


# The bound a hull (_hull's, side as there) puts on a at each of paces (in
# increasing order).
static func _hull_at(
	hull: Array[PackedFloat64Array], paces: PackedFloat64Array, side: float
) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var h: int = 0
	for d: float in paces:
		while h < hull[2].size() and d > hull[2][h]:
			h += 1
		out.append(side * (hull[0][h] * d + hull[1][h]))
	return out


# The times of the events j..end (exclusive) through whose boxes a steady
# line passes: each the report after its crossing where every line puts the
# crossing before one report; the mean report over the lines where they
# put it before one of two; NAN otherwise.
static func _place(
	at: PackedFloat64Array,
	low: PackedFloat64Array,
	high: PackedFloat64Array,
	j: int,
	end: int,
	start: float,
	q: float
) -> PackedFloat64Array:
	var hulls: Array = []
	var corners: Array[PackedFloat64Array] = _lines(at, low, high, j, end, hulls)
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(end - j)
	out.fill(NAN)
	var undecided: PackedInt32Array = PackedInt32Array()
	for i: int in range(j, end):
		var u: float = at[i] - at[j]
		# The crossing is linear in the line, so its extremes are at corners.
		var earliest: float = INF
		var latest: float = -INF
		for c: PackedFloat64Array in corners:
			earliest = minf(earliest, c[1] + c[0] * u)
			latest = maxf(latest, c[2] + c[0] * u)
		var first: float = ceilf((earliest - start) / q - SAME)
		var last: float = ceilf((latest - start) / q - SAME)
		if first == last:
			out[i - j] = start + q * first
		elif last - first == 1.0:
			undecided.append(i)
	if undecided.is_empty() or corners.is_empty():
		return out
	# Between two reports: the mean of the report after the crossing over
	# every line (each pace weighted by how many lines it has).
	var lowest: float = corners[0][0]
	var highest: float = corners[corners.size() - 1][0]
	var sums: PackedFloat64Array = PackedFloat64Array()
	sums.resize(undecided.size())
	sums.fill(0.0)
	var weight: float = 0.0
	var samples: PackedFloat64Array = PackedFloat64Array()
	for s: int in PACE_SAMPLES + 1:
		samples.append(lerpf(lowest, highest, float(s) / PACE_SAMPLES))
	# The hulls give the bounds at a pace without a look at every box.
	var afters: PackedFloat64Array = _hull_at(hulls[0], samples, 1.0)
	var befores: PackedFloat64Array = _hull_at(hulls[1], samples, -1.0)
	for s: int in samples.size():
		var d: float = samples[s]
		var room: float = befores[s] - afters[s]
		if not (room > 0.0):
			continue
		weight += room
		for k: int in undecided.size():
			var u: float = at[undecided[k]] - at[j]
			sums[k] += room * _mean_report(afters[s] + d * u, befores[s] + d * u, start, q)
	if not (weight > 0.0):
		return out
	for k: int in undecided.size():
		out[undecided[k] - j] = sums[k] / weight
	return out


# The mean of the report after a crossing anywhere from after to by (evenly).
static func _mean_report(after: float, by: float, start: float, q: float) -> float:
	var report: float = ceilf((after - start) / q - SAME)
	var sum: float = 0.0
	var from: float = after
	while from < by:
		var to: float = minf(by, start + q * report)
		sum += (to - from) * (start + q * report)
		from = to
		report += 1.0
	return sum / (by - after) if by > after else start + q * report
