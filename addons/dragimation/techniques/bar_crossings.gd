extends RefCounted
## Places a slow hand's events on a bar (a scrub's timeline, whose source is
## linear in x) once the report clock has put the fast ones on their
## reports (event_timing.gd): each run of motions a pixel on from the one
## before goes to the reports a steady pace through their frames' windows
## shows (steady_crossings.gd), and the events of the frame where the motion
## starts before such a run end no later than the run allows.

const SteadyCrossings := preload("res://addons/dragimation/techniques/steady_crossings.gd")

## The fast pace a slow run's first events may keep is read from this many events at most.
const PACE_EVENTS: int = 64

var _bursts: PackedInt64Array
var _motions: Array[bool]
var _positions: PackedVector2Array
var _starts: PackedInt32Array
var _loose_window: float
var _min_fast: int


## The events of one performance: each one's frame (bursts, -1: on its own),
## whether it is a motion, where the pointer was; starts: the index of each
## burst's first event, then the event count. A window longer than
## loose_window (s) after frames with no event is only a loose bound; a run
## of fast events of at least min_fast events set the pace a slow run's
## first events may keep.
func _init(
	bursts: PackedInt64Array,
	motions: Array[bool],
	positions: PackedVector2Array,
	starts: PackedInt32Array,
	loose_window: float,
	min_fast: int
) -> void:
	_bursts = bursts
	_motions = motions
	_positions = positions
	_starts = starts
	_loose_window = loose_window
	_min_fast = min_fast


## Puts the events of a slow hand on the reports the runs of them show
## together (steady_crossings.gd): each run of motions one pixel on from
## the one before, none put on a run's grid (gridded). Where the first event
## the lines place is in the frame where the motion starts (right after the
## press), the events of that frame before it end no later than it allows
## (SteadyCrossings.before_placed). A window after frames
## with no event is only a loose bound (the events came in its last frame,
## whose start only the usual frame's length tells), so where it is longer
## than the loose window its events stay as they were placed; a stalled frame's
## window is known, and the line through the events beside it places them.
## times: where the report clock (a report at start, every q) put each
## event; earliest, latest: each one's window.
func place(
	times: PackedFloat64Array,
	gridded: Array[bool],
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	start: float,
	q: float
) -> void:
	var n: int = times.size()
	var starts: PackedInt32Array = _starts
	# Whether each event's window is known: its frame came right after the
	# frame of the burst before, or the window is short anyway.
	var known: Array[bool] = []
	for j: int in starts.size() - 1:
		var follows: bool = j > 0 and _bursts[starts[j]] == _bursts[starts[j - 1]] + 1
		for i: int in range(starts[j], starts[j + 1]):
			known.append(follows or latest[i] - earliest[i] <= _loose_window)
	# Which events the lines of a run before placed.
	var lined: Array[bool] = []
	lined.resize(n)
	lined.fill(false)
	var k: int = 1
	while k < n:
		var first: int = k
		while (
			k < n
			and _motions[k]
			and _bursts[k] >= 0
			and not gridded[k]
			and known[k]
			and _positions[k].x - _positions[k - 1].x == 1.0
		):
			k += 1
		var set_off: int = _set_off_start(first)
		if set_off >= 0 and first - set_off >= _min_fast and k - first >= 2:
			var fast: PackedFloat64Array = _xs(maxi(set_off, first - PACE_EVENTS), first)
			first += SteadyCrossings.keeping_pace(fast, _xs(first, k))
		if k - first >= SteadyCrossings.MIN_EVENTS:
			var xs: PackedFloat64Array = _xs(first, k)
			if set_off >= 0 and not gridded.slice(set_off, first).has(true):
				_before_lines(times, xs, earliest, latest, set_off, first, start, q)
			var was: PackedFloat64Array = times.slice(first, k)
			SteadyCrossings.place_run(times, xs, earliest, latest, first, start, q)
			var placed: int = first
			while placed < k and times[placed] == was[placed - first]:
				placed += 1
			if placed < k:
				_before_first_placed(times, gridded, placed, q)
				_before_placed_in_stall(times, gridded, earliest, latest, lined, placed, q)
			for i: int in range(first, k):
				lined[i] = lined[i] or times[i] != was[i - first]
		k = maxi(k, first + 1)


# Where event placed (the first a run's steady lines placed) came in the
# frame where the motion starts, that frame's events before it go as late
# as it allows (SteadyCrossings.before_placed), unless a grid placed any of
# them.
func _before_first_placed(
	times: PackedFloat64Array, gridded: Array[bool], placed: int, q: float
) -> void:
	var set_off: int = _set_off_start(placed)
	if set_off >= 0 and not gridded.slice(set_off, placed).has(true):
		SteadyCrossings.before_placed(times, set_off, placed, q)


# Where event placed (the first a run's steady lines placed) came in a
# stalled frame (its window longer than the loose window, known: the frame
# before handed over its events) other than the one where the motion starts,
# the fast motion of that frame before it, which no window pins (its reports
# are where the frame's fill put them, spread over the window at the slow
# events' pace), ends no earlier than it allows: the frame's events before
# placed, back to the last one the lines placed or a grid put, go as late as
# keeps each a report per event before it (SteadyCrossings.before_placed).
func _before_placed_in_stall(
	times: PackedFloat64Array,
	gridded: Array[bool],
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	lined: Array[bool],
	placed: int,
	q: float
) -> void:
	if _set_off_start(placed) >= 0 or not (latest[placed] - earliest[placed] > _loose_window):
		return
	var g: int = placed
	while (
		g > 1
		and _bursts[g - 1] == _bursts[placed]
		and _motions[g - 1]
		and not gridded[g - 1]
		and not lined[g - 1]
	):
		g -= 1
	var fast: bool = false
	for i: int in range(g, placed):
		fast = fast or absf(_positions[i].x - _positions[i - 1].x) > 1.0
	if fast:
		SteadyCrossings.before_placed(times, g, placed, q)


# Where the first event the lines place of the run from first (xs: its
# pixels) lies in the frame where the motion starts (from set_off), that
# frame's events before it, placed at the pace of the motion after them,
# may come later than the pointer allows before it (and place_run would
# leave it): they end a report per event before the latest report the
# lines allow it (SteadyCrossings.before_latest).
func _before_lines(
	times: PackedFloat64Array,
	xs: PackedFloat64Array,
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	set_off: int,
	first: int,
	start: float,
	q: float
) -> void:
	var end: int = first + xs.size()
	var at: PackedFloat64Array = SteadyCrossings.report_times(
		xs, earliest.slice(first, end), latest.slice(first, end), start, q
	)
	for i: int in range(first, end):
		var t: float = at[i - first]
		if _bursts[i] != _bursts[set_off]:
			return
		if is_finite(t) and t >= earliest[i] and t <= latest[i]:
			SteadyCrossings.before_latest(times, set_off, i, t, start, q)
			return


# The first event of event i's frame where the motion starts in that frame
# (the event before it is no motion: the press); -1 otherwise.
func _set_off_start(i: int) -> int:
	var out: int = i
	while out > 0 and _bursts[out - 1] == _bursts[i]:
		out -= 1
	return out if out > 0 and not _motions[out - 1] else -1


# The pixels (x) of the events from first to before end.
func _xs(first: int, end: int) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for i: int in range(first, end):
		out.append(_positions[i].x)
	return out
