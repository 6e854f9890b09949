extends RefCounted
## When each pointer event of a performance happened. Godot gives input
## events no timestamp. On X11 it reads the pointer's events as they come,
## in order and none lost, and each frame hands over every event that came
## since the frame before (a burst, all handled at once). So an event of a
## burst happened after the previous frame took its events and before its
## own burst was handed over: in that burst's window. Where in the window
## is known from the pointer itself:
##
## - the pointer reports at most once a report period, which the motion
##   shows where the hand is fast (it moves a pixel or more every report, so
##   every report is an event);
## - a burst whose events fill its window at their spacing is spread over
##   it;
## - a burst that cannot have filled its window (a burst of n events filled
##   at most about n report periods of it) moved only part of the time: if
##   the motion ran on from the burst before and stops (a rest follows) its
##   events start the window; if the motion starts here (after the press, a
##   rest or a stalled frame) they end it, the last about half a spacing
##   before the burst arrived; moving through (a slow hand: fewer events
##   than reports), they are spread.
##
## A frame handed over with no event is not seen, but the frame numbers
## show it: a burst after empty frames happened in its last frame. Without
## burst ids (burst -1) every event is its own burst and its arrival time
## is its time.

# Where a burst's events lie in its window: spread over it, at its start,
# at its end.
enum Fill { SPREAD, START, END }

## The period assumed when the motion shows none: a 125 Hz mouse.
const DEFAULT_PERIOD: float = 1.0 / 125.0
## The frame assumed when the bursts show none.
const DEFAULT_FRAME: float = 1.0 / 60.0
## A gap of more than this many report periods is a rest, not a slow hand.
const REST_REPORTS: float = 3.5
## How long an event may take to reach Godot after it happened, at most: a
## busy machine may hand it over a frame late (never early).
const LATENCY: float = 0.02
## The report grid is found over runs of motion of at least this many events...
const MIN_GRID_EVENTS: int = 6
## ...its period within this part of the measured one...
const GRID_SEARCH: float = 0.03
## ...and taken from the windows where they pin it within this part of it.
const GRID_PIN: float = 0.02
## Steps of this many pixels on average come from a hand that moves a pixel
## or more every report, so no report was skipped.
const FAST_STEP: float = 1.3

var _arrivals: PackedFloat64Array = PackedFloat64Array()
var _bursts: PackedInt64Array = PackedInt64Array()
var _positions: PackedVector2Array = PackedVector2Array()
var _motions: Array[bool] = []


## Forgets every event.
func clear() -> void:
	_arrivals = PackedFloat64Array()
	_bursts = PackedInt64Array()
	_positions = PackedVector2Array()
	_motions = []


## Records an event handled at arrival seconds in frame burst (events with
## one burst id arrived together; -1: on its own, at its exact time), the
## pointer then at at; moves: a motion (not a button). Returns its index.
func add(arrival: float, burst: int = -1, at: Vector2 = Vector2.ZERO, moves: bool = true) -> int:
	var last: int = _arrivals.size() - 1
	# A clock that goes back (or is not a number) says nothing new.
	if not is_finite(arrival) or (last >= 0 and arrival < _arrivals[last]):
		arrival = _arrivals[last] if last >= 0 else 0.0
	_arrivals.append(arrival)
	_bursts.append(burst)
	_positions.append(at)
	_motions.append(moves)
	return last + 1


## How many events were recorded.
func size() -> int:
	return _arrivals.size()


## The pointer's report period, in seconds, measured from the motion:
## where a fast hand moves (steps of FAST_STEP px on average, so no report was
## skipped) the time the bursts cover over their events; without such
## motion, over all of it.
func period() -> float:
	var rough: float = _period(_burst_starts())
	if _arrivals.is_empty():
		return rough
	# The windows of runs of fast events pin the period down closer: only
	# the periods whose grids pass through all of them remain.
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(_arrivals.size())
	var bounds: Array[PackedFloat64Array] = _place_bursts(out, rough)
	var lowest: float = 0.6 * rough
	var highest: float = 1.6 * rough
	var slowest: float = lowest
	var fastest: float = highest
	for run: Vector2i in _fast_runs(out, rough):
		var widest: float = _widest(bounds[0], bounds[1], run, lowest, highest, 0.0)
		if not (_room(bounds[0], bounds[1], run, widest, 0.0)[0] > 0.0):
			continue
		slowest = maxf(slowest, _edge(bounds[0], bounds[1], run, widest, lowest, 0.0))
		fastest = minf(fastest, _edge(bounds[0], bounds[1], run, widest, highest, 0.0))
	if slowest <= fastest and slowest > lowest and fastest < highest:
		return (slowest + fastest) / 2.0
	return rough


## Each event's estimated time, in order and strictly increasing.
## event_period: [method period] of these events (the caller needs it too,
## so it is estimated once).
func times(event_period: float) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(_arrivals.size())
	if _arrivals.is_empty():
		return out
	var bounds: Array[PackedFloat64Array] = _place_bursts(out, event_period)
	_on_report_clock(out, bounds[0], bounds[1], event_period)
	# Keep the order the events came in, each after the one before it.
	for i: int in range(1, out.size()):
		out[i] = maxf(out[i], out[i - 1] + 1e-6)
	return out


# Places every event (into out) burst by burst at report period p. Returns
# each event's window: after the first array's time, by the second's.
func _place_bursts(out: PackedFloat64Array, p: float) -> Array[PackedFloat64Array]:
	var starts: PackedInt32Array = _burst_starts()
	var count: int = starts.size() - 1
	var frame: float = _frame(starts)
	var fills: Array[Fill] = []
	var windows: PackedFloat64Array = PackedFloat64Array()
	# How long a slow event takes in each burst spread over its window (NAN
	# where none is): a burst where the hand starts or stops takes the pace
	# of the slow hand next to it.
	var slow: PackedFloat64Array = PackedFloat64Array()
	for j: int in count:
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		var arrived: float = _arrivals[first]
		var known: bool = (
			j > 0 and _bursts[starts[j - 1]] >= 0 and _bursts[first] == _bursts[starts[j - 1]] + 1
		)
		var motions: int = _motions_in(first, n)
		var window: float = arrived - _arrivals[starts[j - 1]] if j > 0 else INF
		if not known:
			# After frames with no event, or before the press: the burst
			# came in its last frame, or as long as its events need.
			window = minf(window, maxf(frame, motions * p if motions > 0 else frame))
		var fill: Fill = Fill.SPREAD
		if _bursts[first] >= 0 and motions > 0 and n * p < window:
			var moving_in: bool = (
				known and fills[j - 1] != Fill.START and _motions[first - 1] and _motions[first]
			)
			var moving_out: bool = (
				j + 1 < count
				and _bursts[starts[j + 1]] == _bursts[first] + 1
				and _motions[starts[j + 1]]
				and _motions[first + n - 1]
			)
			if moving_in and not moving_out:
				fill = Fill.START
			elif not moving_in:
				fill = Fill.END
		fills.append(fill)
		windows.append(window)
		slow.append(_slow_span(first, n, p, window) if fill == Fill.SPREAD else NAN)
	# Each event's window: after this, not after that (its burst's arrival).
	var earliest: PackedFloat64Array = PackedFloat64Array()
	var latest: PackedFloat64Array = PackedFloat64Array()
	earliest.resize(out.size())
	latest.resize(out.size())
	for j: int in count:
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		var arrived: float = _arrivals[first]
		if _bursts[first] < 0:
			out[first] = arrived
			earliest[first] = arrived
			latest[first] = arrived
			continue
		var window: float = windows[j]
		var span: float = p
		if fills[j] != Fill.SPREAD:
			var step: int = -1 if fills[j] == Fill.START else 1
			var k: int = j + step
			while k >= 0 and k < count and is_nan(slow[k]):
				k += step
			if k >= 0 and k < count:
				span = slow[k]
		var spans: PackedFloat64Array = _spans(
			first, n, p, window if fills[j] == Fill.SPREAD else 0.0, span
		)
		var at: float = arrived - window
		if fills[j] == Fill.END:
			at = arrived
			for k: int in n:
				at -= spans[k]
		for i: int in n:
			out[first + i] = at + spans[i] / 2.0
			at += spans[i]
			earliest[first + i] = _arrivals[starts[j - 1]] if j > 0 else -INF
			latest[first + i] = arrived
	return [earliest, latest]


# How long a slow event takes in the burst (first, n events) spread over
# window, or NAN where it has none (or its events fill the window).
func _slow_span(first: int, n: int, p: float, window: float) -> float:
	var slow: int = 0
	for i: int in n:
		if _motions[first + i] and not _fast_here(first + i):
			slow += 1
	if slow == 0 or n * p >= window:
		return NAN
	return (window - (n - slow) * p) / slow


# The pointer reports on a steady clock, so its events lie on a grid of
# report periods. Where the hand is fast (it moves FAST_STEP px a report on
# average), every report is an event, one period after the one before.
# Placed burst by burst, each event can be up to half a spacing off; but each
# happened in its own burst's window (after earliest, by latest), and few
# grids of about the measured period pass through all the windows of a run
# of fast events: the one in the middle of those that do puts the run's
# events on it. The clock ticks on through rests and slow stretches (which
# skip reports): every other event goes to the report nearest where it was
# placed, in its window, on the grid found over the longest run. Where no
# grid passes (the clock was not steady), each half of the run is tried on
# its own, and events that fit no grid stay where they were placed.
func _on_report_clock(
	times: PackedFloat64Array, earliest: PackedFloat64Array, latest: PackedFloat64Array, p: float
) -> void:
	var n: int = times.size()
	var placed: PackedFloat64Array = times.duplicate()
	# The grids found: [time of the run's first report, period, events].
	var grids: Array[PackedFloat64Array] = []
	for run: Vector2i in _fast_runs(placed, p):
		_fit_run(times, earliest, latest, p, run, grids)
	if grids.is_empty():
		return
	var best: PackedFloat64Array = grids[0]
	for grid: PackedFloat64Array in grids:
		if grid[2] > best[2]:
			best = grid
	var start: float = best[0]
	var q: float = best[1]
	for k: int in n:
		# An event with its own exact time is where it happened already.
		if not _motions[k] or times[k] != placed[k] or _bursts[k] < 0:
			continue
		var t: float = start + q * roundf((placed[k] - start) / q)
		if k > 0 and t <= times[k - 1]:
			t += q * ceilf((times[k - 1] - t) / q + 1e-6)
		while t > latest[k] and t - q > earliest[k] - LATENCY:
			t -= q
		if t > earliest[k] - LATENCY and t <= latest[k] and (k == 0 or t > times[k - 1]):
			times[k] = t


# The runs of fast motion (first, end): events one report apart, no rest
# between (placed: where they were placed at period p); each starts with
# the event before its first fast one, which stepped into its first report.
func _fast_runs(placed: PackedFloat64Array, p: float) -> Array[Vector2i]:
	var out: Array[Vector2i] = []
	var n: int = placed.size()
	var fast: Array[bool] = []
	for i: int in n:
		var moving: bool = _motions[i] and i > 0 and _motions[i - 1]
		fast.append(moving and _fast_here(i) and _bursts[i] >= 0)
	var i: int = 0
	while i < n:
		if not fast[i]:
			i += 1
			continue
		var end: int = i + 1
		while end < n and fast[end] and placed[end] - placed[end - 1] <= REST_REPORTS * p:
			end += 1
		out.append(Vector2i(i - 1, end))
		i = end
	return out


# True when the hand was fast around event i: the events near it stepped
# FAST_STEP px or more on average.
func _fast_here(i: int) -> bool:
	var moved: float = 0.0
	var steps: int = 0
	for k: int in range(maxi(1, i - 2), mini(_positions.size(), i + 3)):
		if _motions[k] and _motions[k - 1]:
			moved += _positions[k].distance_to(_positions[k - 1])
			steps += 1
	return steps > 0 and moved >= FAST_STEP * steps


# Puts the events of run (first, end) of fast motion, one report apart, on
# one report grid; where none passes through all their windows, each half on
# its own. Each grid that puts events on it is added to grids.
func _fit_run(
	times: PackedFloat64Array,
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	p: float,
	run: Vector2i,
	grids: Array[PackedFloat64Array]
) -> void:
	if run.y - run.x < MIN_GRID_EVENTS:
		return
	var grid: PackedFloat64Array = _fit_grid(times, earliest, latest, p, run)
	if is_nan(grid[0]):
		var half: int = (run.x + run.y) / 2
		_fit_run(times, earliest, latest, p, Vector2i(run.x, half), grids)
		_fit_run(times, earliest, latest, p, Vector2i(half, run.y), grids)
	elif grid[2] > 0.0:
		grids.append(grid)


# Puts the events of run (first, end), one report apart, on the report grid
# through all their windows, if there is one. An event may reach Godot a
# little late (later on a busy machine), so a frame late: the least such
# delay (up to LATENCY) that lets a grid pass is allowed for. Returns
# [the time of the run's first report, the period, how many events it
# put on the grid: 0 when the windows leave it too much room to place them
# better than they were); NAN first when no grid passes.
func _fit_grid(
	times: PackedFloat64Array,
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	p: float,
	run: Vector2i
) -> PackedFloat64Array:
	var lowest: float = (1.0 - GRID_SEARCH) * p
	var highest: float = (1.0 + GRID_SEARCH) * p
	var late: float = 0.0
	var widest: float = _widest(earliest, latest, run, lowest, highest, late)
	if not (_room(earliest, latest, run, widest, late)[0] > 0.0):
		if not (_room_at(earliest, latest, run, lowest, highest, LATENCY) > 0.0):
			return PackedFloat64Array([NAN, NAN, 0.0])
		var enough: float = LATENCY
		for step: int in 20:
			var middle: float = (late + enough) / 2.0
			if _room_at(earliest, latest, run, lowest, highest, middle) > 0.0:
				enough = middle
			else:
				late = middle
		late = enough
		widest = _widest(earliest, latest, run, lowest, highest, late)
	# The periods whose grids pass: where the windows pin them down, the
	# middle of them; otherwise the measured period, or the nearest that
	# passes.
	var slowest: float = _edge(earliest, latest, run, widest, lowest, late)
	var fastest: float = _edge(earliest, latest, run, widest, highest, late)
	var q: float = p
	if fastest - slowest <= GRID_PIN * p:
		q = (slowest + fastest) / 2.0
	elif p < slowest or p > fastest:
		q = slowest if absf(slowest - p) < absf(fastest - p) else fastest
	var room: PackedFloat64Array = _room(earliest, latest, run, q, late)
	if not (room[0] > 0.0):
		return PackedFloat64Array([NAN, NAN, 0.0])
	if room[0] > p + late:
		return PackedFloat64Array([room[1], q, 0.0])
	for k: int in range(run.x, run.y):
		times[k] = room[1] + q * (k - run.x)
	return PackedFloat64Array([room[1], q, run.y - run.x])


# The most room a grid of a period in lowest..highest leaves the events of
# run (events late by up to late allowed).
func _room_at(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	lowest: float,
	highest: float,
	late: float
) -> float:
	var widest: float = _widest(earliest, latest, run, lowest, highest, late)
	return _room(earliest, latest, run, widest, late)[0]


# The period in lowest..highest whose grid leaves the events of run the most
# room in their windows (events late by up to late allowed): the room is
# concave in the period.
func _widest(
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
		if _room(earliest, latest, run, u, late)[0] < _room(earliest, latest, run, v, late)[0]:
			a = u
		else:
			b = v
	return (a + b) / 2.0


# The period between inside (whose grid passes through every window of the
# events of run) and outside where the grids stop passing (or outside).
func _edge(
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	run: Vector2i,
	inside: float,
	outside: float,
	late: float
) -> float:
	if _room(earliest, latest, run, outside, late)[0] > 0.0:
		return outside
	for step: int in 30:
		var middle: float = (inside + outside) / 2.0
		if _room(earliest, latest, run, middle, late)[0] > 0.0:
			inside = middle
		else:
			outside = middle
	return inside


# [room, start] for the grid of period q over the events of run, one
# report apart (each may be late by up to late): how much later than the
# latest start any event's window allows the earliest end allows (negative:
# no grid of that period passes), and the start in the middle of the room.
func _room(
	earliest: PackedFloat64Array, latest: PackedFloat64Array, run: Vector2i, q: float, late: float
) -> PackedFloat64Array:
	var after: float = -INF
	var before: float = INF
	for k: int in range(run.x, run.y):
		after = maxf(after, earliest[k] - late - q * (k - run.x))
		before = minf(before, latest[k] - q * (k - run.x))
	return PackedFloat64Array([before - after, (before + after) / 2.0])


# How long each of the n events from first took (the time since the event
# before, each event in the middle of its span): a report period where the
# hand was fast (every report an event); spread over window (when not 0),
# the rest of it shared among the slow events (a slow hand skips reports),
# or all of it evenly when the events fill it; otherwise slow ones take
# slow_span.
func _spans(first: int, n: int, p: float, window: float, slow_span: float) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(n)
	out.fill(p)
	if window <= 0.0:
		for i: int in n:
			if not _fast_here(first + i):
				out[i] = maxf(p, slow_span)
		return out
	if n * p >= window:
		out.fill(window / n)
		return out
	var slow: int = 0
	for i: int in n:
		if not _fast_here(first + i):
			slow += 1
	if slow == 0:
		out.fill(window / n)
		return out
	var rest: float = (window - (n - slow) * p) / slow
	for i: int in n:
		if not _fast_here(first + i):
			out[i] = rest
	return out


# The report period over the bursts (starts: _burst_starts()).
func _period(starts: PackedInt32Array) -> float:
	var fast: PackedFloat64Array = _covered(starts, true)
	if fast[1] >= 8.0:
		return fast[0] / fast[1]
	var any: PackedFloat64Array = _covered(starts, false)
	if not (any[1] > 0.0 and any[0] > 0.0):
		return DEFAULT_PERIOD
	# Too little fast motion to measure it. Where the events show a slow
	# hand, it skipped reports, so the time per event over all the motion is
	# only a bound above the period; events without positions are taken as
	# one a report.
	if _moved():
		return minf(DEFAULT_PERIOD, any[0] / any[1])
	return any[0] / any[1]


# True when some event's position differs from the first's.
func _moved() -> bool:
	for at: Vector2 in _positions:
		if at != _positions[0]:
			return true
	return false


# [time, events] the bursts of motion cover (each from the burst
# before, which also moved; only_fast: only bursts of fast steps), leaving
# out intervals over three times the usual time per event (rests) and the
# last burst before each (where the hand stopped, part of the way).
func _covered(starts: PackedInt32Array, only_fast: bool) -> PackedFloat64Array:
	var count: int = starts.size() - 1
	var per: PackedFloat64Array = PackedFloat64Array()
	per.resize(count)
	per.fill(INF)
	for j: int in range(1, count):
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		var gap: float = _arrivals[first] - _arrivals[starts[j - 1]]
		if _motions[first - 1] and _motions_in(first, n) == n and gap > 0.0:
			per[j] = gap / n
	var usual: float = _median(_finite(per), DEFAULT_PERIOD)
	var covered: PackedFloat64Array = PackedFloat64Array([0.0, 0.0])
	for j: int in range(1, count - 1):
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		if per[j] > 3.0 * usual or per[j + 1] > 3.0 * usual:
			continue
		if only_fast and not _fast(first, n):
			continue
		covered[0] += per[j] * n
		covered[1] += n
	return covered


# The finite ones of values.
static func _finite(values: PackedFloat64Array) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for v: float in values:
		if is_finite(v):
			out.append(v)
	return out


# True when the hand was fast at every event of the burst (first, n events).
func _fast(first: int, n: int) -> bool:
	for i: int in range(first, first + n):
		if not _fast_here(i):
			return false
	return true


# How many of the n events from first are motions.
func _motions_in(first: int, n: int) -> int:
	var m: int = 0
	for i: int in range(first, first + n):
		if _motions[i]:
			m += 1
	return m


# Index of each burst's first event, then the event count.
func _burst_starts() -> PackedInt32Array:
	var starts: PackedInt32Array = PackedInt32Array()
	for i: int in _arrivals.size():
		if i == 0 or _bursts[i] < 0 or _bursts[i] != _bursts[i - 1]:
			starts.append(i)
	starts.append(_arrivals.size())
	return starts


# The typical frame: the median time per frame between bursts.
func _frame(starts: PackedInt32Array) -> float:
	var per: PackedFloat64Array = PackedFloat64Array()
	for j: int in range(1, starts.size() - 1):
		var frames: int = _bursts[starts[j]] - _bursts[starts[j - 1]]
		if _bursts[starts[j - 1]] >= 0 and frames > 0:
			per.append((_arrivals[starts[j]] - _arrivals[starts[j - 1]]) / frames)
	return _median(per, DEFAULT_FRAME)


func _median(values: PackedFloat64Array, fallback: float) -> float:
	if values.is_empty():
		return fallback
	var sorted: PackedFloat64Array = values.duplicate()
	sorted.sort()
	return sorted[sorted.size() / 2]
