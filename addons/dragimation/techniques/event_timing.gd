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
##   every report is an event), or wherever it moves on a pointer that
##   reports every report, also within a pixel ([method each_report]);
## - a burst whose events fill its window at their spacing is spread over
##   it;
## - a burst that cannot have filled its window (a burst of n events filled
##   at most about n report periods of it) moved only part of the time: if
##   the motion ran on from the burst before and stops (a rest follows) its
##   events start the window; if the motion starts here (after the press, a
##   rest or a stalled frame) they end it, the last about half a spacing
##   before the burst arrived; moving through (a slow hand: fewer events
##   than reports), they are spread;
## - a burst of more motions than its window holds a report apart began
##   before the window (the frame before read its events a while before it
##   handled them): they go a report apart up to its arrival, and the burst
##   before ends a report before them (and each burst before that one, where
##   they need more than LATE_FULL times their window, so the events stay
##   in order).
##
## A frame handed over with no event is not seen, but the frame numbers
## show it: a burst after empty frames happened in its last frame. Without
## burst ids (burst -1) every event is its own burst and its arrival time
## is its time.

# Where a burst's events lie in its window: spread over it, at its start,
# at its end.
enum Fill { SPREAD, START, END }

const Measurements := preload("res://addons/dragimation/techniques/measurements.gd")
const BarCrossings := preload("res://addons/dragimation/techniques/bar_crossings.gd")
const ReportClock := preload("res://addons/dragimation/techniques/report_clock.gd")
const ReportGrid := preload("res://addons/dragimation/techniques/report_grid.gd")
const WithinWindows := preload("res://addons/dragimation/techniques/within_windows.gd")

## The period assumed when the motion shows none: a 125 Hz mouse.
const DEFAULT_PERIOD: float = 1.0 / 125.0
## The frame assumed when the bursts show none.
const DEFAULT_FRAME: float = 1.0 / 60.0
## A gap of more than this many report periods is a rest, not a slow hand.
const REST_REPORTS: float = 3.5
## How long an event may take to reach Godot after it happened, at most: a
## busy machine may hand it over a frame late (never early).
const LATENCY: float = 0.02
## How late an event may come after the frame before read its events under
## bursts of load (that frame may have read them well before it handled
## them): what one performance hands on to the next allows it (period_bounds).
const CARRIED_LATENCY: float = 0.05
## The report grid is found over runs of motion of at least this many events...
const MIN_GRID_EVENTS: int = 6
## ...its period within this part of the measured one...
const GRID_SEARCH: float = 0.03
## ...and taken from the windows where they pin it within this part of it.
const GRID_PIN: float = 0.02
## A burst where the hand starts or stops takes its pace from this much of
## the motion next to it.
const PACE_SPAN: float = 0.4
## A burst whose events a report apart take this much more than its window
## brought some of them late.
const LATE_FULL: float = 1.1
## Steps of this many pixels on average come from a hand that moves a pixel
## or more every report, so no report was skipped.
const FAST_STEP: float = 1.3
## Two report times closer than this part of a period are one report.
const SAME_REPORT: float = 1e-6
## A burst whose window is more than this many frames came after a stalled
## frame: where in it a slow hand's events happened the motion beside them
## tells only loosely.
const LOOSE_FRAMES: float = 2.0
## The events' times are worked on from a whole number of these seconds at
## or before the first (see _origin).
const ORIGIN_STEP: float = 1024.0

## The pointer moves along a straight bar whose source is linear in x (a
## scrub's timeline): each event's time is the time of the source it shows,
## with no fit to a path between, so a burst's events are kept within the
## burst's window (see [method _place_bursts]), and a slow hand's events, a
## pixel on each, go to the reports a steady pace through their windows
## shows (bar_crossings.gd). The bursts are placed again once it changes.
var along_bar: bool = false:
	set(value):
		along_bar = value
		_forget()
## The report periods earlier performances with this pointer allowed
## (DragimationPointerClock.bounds(); empty: none): the period and the
## report clock are read within DragimationPointerClock.within them. Kept
## across clear().
var carried: PackedFloat64Array = PackedFloat64Array()

# Each event's arrival less the whole ORIGIN_STEP before the first's: the
# clock may read far from zero (an editor open for days), where the sums
# and comparisons of the windows would lose the digits they need and read
# the same events otherwise. The step is whole so that the difference is
# exact and a clock near zero is read as it always was.
var _origin: float = 0.0
var _arrivals: PackedFloat64Array = PackedFloat64Array()
var _bursts: PackedInt64Array = PackedInt64Array()
var _positions: PackedVector2Array = PackedVector2Array()
var _motions: Array[bool] = []
# Where times() looks for report grids' periods: what the last period() read
# its period within (DragimationPointerClock.within; empty: anywhere).
var _within: PackedFloat64Array = PackedFloat64Array()
# What the events gave since the last add(), each asked more than once by a
# finish and again when the performance is remembered (each a pass over
# every burst): the placement at each period asked ([times, after, by,
# window] by period), own_period (NAN: not read) and period_bounds (null:
# not read).
var _placements: Dictionary = {}
var _own: float = NAN
var _bounds_read: Variant = null


## Forgets every event.
func clear() -> void:
	_within = PackedFloat64Array()
	_forget()
	_arrivals = PackedFloat64Array()
	_bursts = PackedInt64Array()
	_positions = PackedVector2Array()
	_motions = []


## Records an event handled at arrival seconds in frame burst (events with
## one burst id arrived together; -1: on its own, at its exact time), the
## pointer then at at; moves: a motion (not a button). Returns its index.
func add(arrival: float, burst: int = -1, at: Vector2 = Vector2.ZERO, moves: bool = true) -> int:
	var last: int = _arrivals.size() - 1
	if last < 0:
		_origin = floorf(arrival / ORIGIN_STEP) * ORIGIN_STEP if is_finite(arrival) else 0.0
	arrival -= _origin
	# A clock that goes back (or is not a number) says nothing new.
	if not is_finite(arrival) or (last >= 0 and arrival < _arrivals[last]):
		arrival = _arrivals[last] if last >= 0 else 0.0
	_arrivals.append(arrival)
	_bursts.append(burst)
	_positions.append(at)
	_motions.append(moves)
	_within = PackedFloat64Array()
	_forget()
	return last + 1


## How many events were recorded.
func size() -> int:
	return _arrivals.size()


## The pointer's report period, in seconds, measured from the motion:
## where a fast hand moves (steps of FAST_STEP px on average, so no report was
## skipped; all of the motion on a pointer that reports every report) the
## time the bursts cover over their events, then the period whose report
## grid leaves the runs of such events the most room in their bursts'
## windows; without such motion, over all of it. Within what [member
## carried] and this performance both allow, where they overlap.
func period() -> float:
	var own: float = own_period()
	_within = (
		DragimationPointerClock.within(carried, period_bounds(), own)
		if carried.size() == 2
		else carried
	)
	return clampf(own, _within[0], _within[1]) if _within.size() == 2 else own


## The report periods (s, [slowest, fastest]) whose grids pass through the
## windows of every run of fast events, each up to CARRIED_LATENCY late (the
## burst after the press's LATENCY more): they hold the pointer's period on a
## loaded machine, the least delay [method period] reads at does not. Empty
## when no run pins the period.
func period_bounds() -> PackedFloat64Array:
	if _bounds_read == null:
		_bounds_read = _read_bounds()
	return _bounds_read


func _read_bounds() -> PackedFloat64Array:
	var rough: float = _period(_burst_starts())
	var bounds: Array[PackedFloat64Array] = _placement(rough)
	var placed: PackedFloat64Array = bounds.pop_front()
	var runs: Array[Vector2i] = []
	var afters: Array[PackedFloat64Array] = []
	var lates: PackedFloat64Array = PackedFloat64Array()
	for run: Vector2i in _fast_runs(placed, rough):
		if run.y - run.x >= MIN_GRID_EVENTS:
			runs.append(run)
			afters.append(ReportGrid.eased(bounds[0], run, _press_next(), LATENCY))
			lates.append(CARRIED_LATENCY)
	var p: PackedFloat64Array = ReportGrid.passing(
		afters, bounds[1], runs, lates, 0.6 * rough, 1.6 * rough
	)
	# Each run's edges are where its grids stop passing, if any does.
	var middle: float = (p[0] + p[1]) / 2.0
	if runs.is_empty() or not (ReportGrid.least_room(afters, bounds[1], runs, lates, middle) > 0.0):
		return PackedFloat64Array()
	return p


## The report period these events alone show, nothing [member carried]
## (as [method period] reads it otherwise).
func own_period() -> float:
	if is_nan(_own):
		_own = _read_own_period()
	return _own


func _read_own_period() -> float:
	var rough: float = _period(_burst_starts())
	if _arrivals.is_empty():
		return rough
	# The windows of runs of fast events pin the period down closer: only
	# the periods whose grids pass through all of them remain.
	var bounds: Array[PackedFloat64Array] = _placement(rough)
	var out: PackedFloat64Array = bounds.pop_front()
	var lowest: float = 0.6 * rough
	var highest: float = 1.6 * rough
	var pinning: Array[Vector2i] = []
	# Each run's windows as they pin it: with the least delay that lets a
	# grid pass (the frame before may have read its events a few
	# milliseconds before it handled them, as _fit_grid allows for).
	var afters: Array[PackedFloat64Array] = []
	var lates: PackedFloat64Array = PackedFloat64Array()
	for run: Vector2i in _fast_runs(out, rough):
		var pinned: Array = ReportGrid.pinned(
			bounds[0], bounds[1], run, lowest, highest, LATENCY, _press_next(), LATENCY
		)
		if not is_nan(pinned[1]):
			pinning.append(pinned[2])
			afters.append(pinned[0])
			lates.append(pinned[1])
	var passing: PackedFloat64Array = ReportGrid.passing(
		afters, bounds[1], pinning, lates, lowest, highest
	)
	if not (passing[0] <= passing[1] and passing[0] > lowest and passing[1] < highest):
		return rough
	# Where some window asks a delay, each loaded frame asks its own: the
	# grid that asks the least of them altogether.
	for late: float in lates:
		if late > 0.0:
			return ReportGrid.least_delayed(afters, bounds[1], pinning, lowest, highest)
	return ReportGrid.most_room(afters, bounds[1], pinning, lates, passing[0], passing[1])


## Each event's estimated time, in order and strictly increasing; on a bar
## each in its burst's window (within_windows.gd).
## event_period: [method period] of these events (the caller needs it too,
## so it is estimated once; its report grids are looked for within what it
## read the period within).
func times(event_period: float) -> PackedFloat64Array:
	if _arrivals.is_empty():
		return PackedFloat64Array()
	var bounds: Array[PackedFloat64Array] = _placement(event_period)
	var out: PackedFloat64Array = bounds.pop_front()
	_on_report_clock(out, bounds[0], bounds[1], event_period)
	# Keep the order the events came in, each after the one before it.
	for i: int in range(1, out.size()):
		out[i] = maxf(out[i], out[i - 1] + 1e-6)
	if along_bar:
		WithinWindows.keep(out, _arrivals, _bursts, _burst_starts(), event_period)
	for i: int in out.size():
		out[i] += _origin
	return out


## Which events' times are known only loosely: a slow hand's events (steps
## of less than FAST_STEP px) in a burst that came after a stalled frame
## (its window more than LOOSE_FRAMES frames). Such a burst is placed at the
## pace of the motion beside it, which a hand that sets off slowly had not
## reached yet. event_period: [method period] of these events.
func loose(event_period: float) -> Array[bool]:
	var out: Array[bool] = []
	if _arrivals.is_empty():
		return out
	var windows: PackedFloat64Array = _placement(event_period)[3]
	var frame: float = _frame(_burst_starts())
	for i: int in _arrivals.size():
		out.append(
			(
				_bursts[i] >= 0
				and _motions[i]
				and windows[i] > LOOSE_FRAMES * frame
				and not _fast_here(i)
			)
		)
	return out


## Each event's window as its burst places it (see _place_bursts): [after
## this, by that (its burst's arrival), how long its burst's window was].
func windows(event_period: float) -> Array[PackedFloat64Array]:
	var out: Array[PackedFloat64Array] = _placement(event_period).slice(1)
	for b: int in 2:
		var bound: PackedFloat64Array = out[b]
		for i: int in bound.size():
			bound[i] += _origin
		out[b] = bound
	return out


# The events' times as _place_bursts places them at period p, then its
# windows: [times, after, by, window], each a copy the caller may change.
func _placement(p: float) -> Array[PackedFloat64Array]:
	if not _placements.has(p):
		var placed: PackedFloat64Array = PackedFloat64Array()
		placed.resize(_arrivals.size())
		var bounds: Array[PackedFloat64Array] = _place_bursts(placed, p)
		_placements[p] = [placed, bounds[0], bounds[1], bounds[2]]
	var out: Array[PackedFloat64Array] = []
	for values: PackedFloat64Array in _placements[p]:
		out.append(values.duplicate())
	return out


# The events changed: what was read from them is read again when asked.
func _forget() -> void:
	_placements = {}
	_own = NAN
	_bounds_read = null


# Places every event (into out) burst by burst at report period p. Returns
# each event's window: after the first array's time, by the second's; and
# the third, how long its burst's window was.
func _place_bursts(out: PackedFloat64Array, p: float) -> Array[PackedFloat64Array]:
	var starts: PackedInt32Array = _burst_starts()
	var count: int = starts.size() - 1
	var frame: float = _frame(starts)
	var fills: Array[Fill] = []
	var windows: PackedFloat64Array = PackedFloat64Array()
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
	var ends: PackedInt32Array = _late_groups(starts, windows, fills, p)
	# Each event's window: after this, not after that (its burst's arrival).
	var earliest: PackedFloat64Array = PackedFloat64Array()
	var latest: PackedFloat64Array = PackedFloat64Array()
	var lengths: PackedFloat64Array = PackedFloat64Array()
	earliest.resize(out.size())
	latest.resize(out.size())
	lengths.resize(out.size())
	for k: int in count:
		for i: int in range(starts[k], starts[k + 1]):
			lengths[i] = windows[k]
	# By burst, how many times its window its events a report apart need
	# where that is more than the window (0: it holds them).
	var overfull: PackedFloat64Array = PackedFloat64Array()
	overfull.resize(count)
	var j: int = 0
	while j < count:
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		var arrived: float = _arrivals[first]
		if _bursts[first] < 0:
			out[first] = arrived
			earliest[first] = arrived
			latest[first] = arrived
			j += 1
			continue
		var window: float = windows[j]
		if ends[j] > j:
			_place_group(out, earliest, latest, starts, windows, j, ends[j], p)
			j = ends[j] + 1
			continue
		var span: float = p
		if fills[j] != Fill.SPREAD:
			var paced: float = _pace_beside(
				starts, j, -1 if fills[j] == Fill.START else 1, p, frame
			)
			if not is_nan(paced):
				span = paced
		var spans: PackedFloat64Array = _spans(
			first, n, p, window if fills[j] == Fill.SPREAD else 0.0, span
		)
		var fill: Fill = fills[j]
		# Where the motion starts or stops in this burst its events take the
		# pace of the motion beside it, but a slow hand's events come one,
		# two or three reports apart, so a frame can bring more of them than
		# that pace fits in its window. They happened in it: spread over it,
		# none is timed after its frame handed it over. On a bar an event's
		# time is its source's time as it is; the drag's events are fitted
		# to its path after, and its timing after a stalled frame was
		# measured with them as they were, so there they are left as they
		# were for now.
		if along_bar and fill != Fill.SPREAD and Measurements.total(spans) > window:
			spans = _spans(first, n, p, window, span)
			fill = Fill.SPREAD
		# A pointer reports no faster than its period, so motions that need
		# more than their window a report apart cannot be squeezed into it:
		# the frame before took its events earlier than it handled them, and
		# the first of these came before that. They go a report apart, the
		# last half a report before they were handed over. The frame that
		# handles the press is known to take its events a while before it
		# handles them, so the first motions after it began before its
		# window already where they need more than it in the middle of their
		# reports (n of them), as spread they would come closer than a
		# report.
		if (
			not along_bar
			and fill == Fill.SPREAD
			and _motions_in(first, n) == n
			and ((n - 1) * p > window or (n * p > window and _after_press(starts, j)))
		):
			spans.fill(p)
			fill = Fill.END
			overfull[j] = maxf(n - 1, n if _after_press(starts, j) else 0) * p / window
		var at: float = arrived - window
		if fill == Fill.END:
			at = arrived
			for k: int in n:
				at -= spans[k]
		for i: int in n:
			out[first + i] = at + spans[i] / 2.0
			at += spans[i]
			earliest[first + i] = _arrivals[starts[j - 1]] if j > 0 else -INF
			latest[first + i] = arrived
		j += 1
	_before_overfull(out, starts, overfull, p)
	# On a bar the press is no report: in the frame that brought it with the
	# first motions it happened anywhere from that frame's start to the first
	# motion, so it goes to the middle of that, not a span before the motion
	# (the set-off is read no earlier than the press).
	if along_bar and count > 0 and _bursts[0] >= 0 and not _motions[0] and starts[1] > 1:
		out[0] = minf(out[0], (_arrivals[0] - windows[0] + out[1]) / 2.0)
	return [earliest, latest, lengths]


# The events of the burst before each overfull one (overfull: by burst, see
# _place_bursts) were read before its first event came, so where they were
# placed later than a report before it (a frame that takes long to handle
# its events after reading them, as the one with the press does) they move
# back to end a report before it. A button event last is no report, so it
# may come closer. Motions that need more than LATE_FULL times their window
# (more than a period read a little off can make of it) reach back past the
# frame before, so each burst before them that now ends too late moves back
# too, to end before the one after it, a report before where it ends in a
# motion: the events stay in the order they came, a report apart.
func _before_overfull(
	out: PackedFloat64Array, starts: PackedInt32Array, overfull: PackedFloat64Array, p: float
) -> void:
	var reaching: bool = false
	for b: int in range(overfull.size() - 1, 0, -1):
		var pushed: bool = overfull[b] > 0.0 or reaching
		reaching = reaching or overfull[b] > LATE_FULL
		var last: int = starts[b] - 1
		var room: float = out[starts[b]] - (p if _motions[last] else SAME_REPORT * p)
		var moves: bool = _motions[last] or reaching
		if not pushed or not moves or out[last] <= room:
			reaching = false
			continue
		var back: float = out[last] - room
		for i: int in range(starts[b - 1], starts[b]):
			out[i] -= back


# True when burst j is the first motion after the press, in the frame right
# after the press's.
func _after_press(starts: PackedInt32Array, j: int) -> bool:
	return (
		j > 0
		and _bursts[starts[j - 1]] >= 0
		and _bursts[starts[j]] == _bursts[starts[j - 1]] + 1
		and not _motions[starts[j] - 1]
	)


# Bursts that brought events late: a busy machine can hand an event over a
# frame or more after it happened, so a frame may bring fewer events than
# the hand made in it and the next one more than can have happened in its
# own window (n events a report apart take (n - 1) report periods). Such an
# overfull burst and the bursts of motion before it, back (over up to
# PACE_SPAN of their windows) to where their windows hold their events,
# are one stretch of motion spread over their windows together, provided
# the events fill those windows (a hand that rested in them is left as it
# was). A burst that also brings the release is not grouped: the late
# delivery of a drag's last frame stays as it came. Returns, for each burst
# that starts such a group, the group's last burst (each other burst:
# itself; -1 inside a group).
func _late_groups(
	starts: PackedInt32Array, windows: PackedFloat64Array, fills: Array[Fill], p: float
) -> PackedInt32Array:
	var count: int = starts.size() - 1
	var ends: PackedInt32Array = PackedInt32Array()
	ends.resize(count)
	for j: int in count:
		ends[j] = j
	for j: int in range(1, count):
		var first: int = starts[j]
		var n: int = starts[j + 1] - first
		if not _joins(starts, fills, j) or not ((n - 1) * p > LATE_FULL * windows[j]):
			continue
		var g: int = j
		var events: int = n
		var spent: float = windows[j]
		while (
			g > 0
			and (events - 1) * p > LATE_FULL * spent
			and spent - windows[j] < PACE_SPAN
			and _joins(starts, fills, g - 1)
			and ends[g - 1] == g - 1
		):
			g -= 1
			events += starts[g + 1] - starts[g]
			spent += windows[g]
		var holds: bool = not ((events - 1) * p > LATE_FULL * spent)
		if g < j and holds and events * p * LATE_FULL >= spent:
			ends[g] = j
			for k: int in range(g + 1, j + 1):
				ends[k] = -1
	return ends


# True when burst j can be one stretch of motion with the burst before it:
# all its events and the one before it are motions, in the frame right after
# it, spread over its window.
func _joins(starts: PackedInt32Array, fills: Array[Fill], j: int) -> bool:
	if j < 1:
		return false
	var first: int = starts[j]
	var n: int = starts[j + 1] - first
	return (
		fills[j] == Fill.SPREAD
		and _bursts[first] >= 0
		and _bursts[first] == _bursts[starts[j - 1]] + 1
		and _motions_in(first, n) == n
		and _motions[first - 1]
	)


# Places the events of bursts g to last (one group of _late_groups) over
# their windows together, each event's window from before the first burst's
# to its own burst's arrival.
func _place_group(
	out: PackedFloat64Array,
	earliest: PackedFloat64Array,
	latest: PackedFloat64Array,
	starts: PackedInt32Array,
	windows: PackedFloat64Array,
	g: int,
	last: int,
	p: float
) -> void:
	var first: int = starts[g]
	var n: int = starts[last + 1] - first
	var window: float = 0.0
	for k: int in range(g, last + 1):
		window += windows[k]
	var spans: PackedFloat64Array = _spans(first, n, p, window, p)
	var at: float = _arrivals[starts[last]] - window
	var after: float = _arrivals[starts[g - 1]] if g > 0 else -INF
	for k: int in range(g, last + 1):
		for i: int in range(starts[k], starts[k + 1]):
			out[i] = at + spans[i - first] / 2.0
			at += spans[i - first]
			earliest[i] = after
			latest[i] = _arrivals[starts[k]]


# How long an event takes next to burst j (starts: _burst_starts()), on its
# side step (-1: before it, 1: after it), at report period p: the time
# between the arrivals of the bursts there over the events they brought,
# over PACE_SPAN of motion or up to a rest or a press. A slow hand crosses a
# pixel every few reports, so a burst with one or two of its events often
# comes after frames with none: the time since the burst before is then the
# hand's own, give or take a frame (frame: the editor's), so a rest is a gap
# of more than REST_REPORTS reports an event beyond that frame; a fast hand
# brings an event a report. At least p; NAN where no such burst is there.
func _pace_beside(starts: PackedInt32Array, j: int, step: int, p: float, frame: float) -> float:
	var count: int = starts.size() - 1
	var spent: float = 0.0
	var events: int = 0
	# The bursts whose time since the burst before counts: after j, from j + 1
	# on; before it, from j - 1 back to the second burst.
	var k: int = j + 1 if step > 0 else j - 1
	# Frames a whole number of times into PACE_SPAN reach it exactly: a sum
	# of their arrivals' differences within SAME_REPORT of it is that time.
	while k >= 1 and k < count and spent < PACE_SPAN - SAME_REPORT * p:
		var first: int = starts[k]
		var n: int = starts[k + 1] - first
		if _bursts[first] < 0 or _motions_in(first, n) != n or not _motions[first - 1]:
			break
		var gap: float = _arrivals[first] - _arrivals[starts[k - 1]]
		if not (gap > 0.0) or gap > REST_REPORTS * p * n + frame:
			break
		spent += gap
		events += n
		k += step
	if events == 0:
		return NAN
	return maxf(p, spent / events)


# The pointer reports on a steady clock, so its events lie on a grid of
# report periods. Where the hand is fast (it moves FAST_STEP px a report on
# average), every report is an event, one period after the one before.
# Placed burst by burst, each event can be up to half a spacing off; but each
# happened in its own burst's window (after earliest, by latest), and few
# grids of about the measured period pass through all the windows of a run
# of fast events: the one in the middle of those that do puts the run's
# events on it. The clock ticks on through rests and slow stretches (which
# skip reports): every other event goes to the report nearest where it was
# placed, in its window, on the clock through every run's grid
# (ReportClock.joint). Where no grid passes (the clock was not steady), each half
# of the run is tried on its own, and events that fit no grid stay where
# they were placed.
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
	var clock: PackedFloat64Array = ReportClock.joint(grids, GRID_SEARCH)
	var start: float = clock[0]
	var q: float = clock[1]
	# A run's grid put these events where they are.
	var gridded: Array[bool] = []
	for k: int in n:
		gridded.append(times[k] != placed[k])
	for k: int in n:
		# An event with its own exact time is where it happened already.
		if not _motions[k] or times[k] != placed[k] or _bursts[k] < 0:
			continue
		var t: float = start + q * roundf((placed[k] - start) / q)
		# Two events are never one report. The report before may have been
		# reached by another sum (a run's own grid, or a step from the one
		# before it) and lie a rounding error either side of this one: the
		# same report still, so this event goes on the next.
		if k > 0 and t <= times[k - 1] + SAME_REPORT * q:
			t += q * ceilf((times[k - 1] - t) / q + SAME_REPORT)
		# Stepped back into its window it may land on that report again.
		while t > latest[k] and t - q > earliest[k] - LATENCY:
			t -= q
		var after: bool = k == 0 or t > times[k - 1] + SAME_REPORT * q
		if t > earliest[k] - LATENCY and t <= latest[k] and after:
			times[k] = t
	if along_bar:
		var starts: PackedInt32Array = _burst_starts()
		var frame: float = _frame(starts)
		var crossings: BarCrossings = BarCrossings.new(
			_bursts, _motions, _positions, starts, LOOSE_FRAMES * frame, MIN_GRID_EVENTS
		)
		crossings.place(times, gridded, earliest, latest, start, q)


# The runs of fast motion (first, end): events one report apart, no rest
# between (placed: where they were placed at period p); each starts with
# the event before its first fast one, which stepped into its first report,
# unless that step (or the last one) was a pixel or less: a slow hand
# speeding up (or slowing down) skipped a report there, however fast the
# hand around. On a pointer that reports every report (each_report) no
# report is skipped: every motion, slow or fast, is in a run.
func _fast_runs(placed: PackedFloat64Array, p: float) -> Array[Vector2i]:
	var out: Array[Vector2i] = []
	var n: int = placed.size()
	var fast: Array[bool] = []
	var each: bool = each_report()
	for i: int in n:
		var moving: bool = _motions[i] and i > 0 and _motions[i - 1]
		fast.append(moving and (each or _fast_here(i)) and _bursts[i] >= 0)
	var i: int = 0
	while i < n:
		if not fast[i]:
			i += 1
			continue
		var end: int = i + 1
		while end < n and fast[end] and placed[end] - placed[end - 1] <= REST_REPORTS * p:
			end += 1
		var first: int = i - 1
		while not each and first + 1 < end and _step(first + 1) <= 1.0:
			first += 1
		var last: int = end
		while not each and last - 1 > first and _step(last - 1) <= 1.0:
			last -= 1
		out.append(Vector2i(first, last))
		i = end
	return out


## True when the pointer shows that it reports every report of a moving
## hand, also within a pixel: a motion at the pixel of the motion before it
## (Godot on X11 hands over each such report). A pointer that reports only a
## new pixel skips reports where the hand is slow; this one does not, so its
## slow events are reports one after the other as its fast ones are (the
## count of them between frames pins its period over the whole motion), and
## where it sends none the hand did not move.
func each_report() -> bool:
	for i: int in range(2, _positions.size()):
		if _motions[i] and _motions[i - 1] and _positions[i] == _positions[i - 1]:
			return true
	return false


# How far the pointer went from the event before i to event i, in pixels.
func _step(i: int) -> float:
	return _positions[i].distance_to(_positions[i - 1])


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
	var latency: float = LATENCY
	# At the least delay a few loaded frames allow, a grid's period can come
	# out a few percent short: within what earlier performances allow, not.
	if _within.size() == 2 and _within[0] <= highest and _within[1] >= lowest:
		lowest = maxf(lowest, _within[0])
		highest = minf(highest, _within[1])
		latency = CARRIED_LATENCY
	var pinned: Array = ReportGrid.pinned(
		earliest, latest, run, lowest, highest, latency, _press_next(), LATENCY
	)
	var after: PackedFloat64Array = pinned[0]
	var late: float = pinned[1]
	run = pinned[2]
	if is_nan(late):
		return PackedFloat64Array([NAN, NAN, 0.0])
	var widest: float = ReportGrid.widest(after, latest, run, lowest, highest, late)
	# The periods whose grids pass: where the windows pin them down, the
	# middle of them; otherwise the measured period, or the nearest that
	# passes.
	var slowest: float = ReportGrid.edge(after, latest, run, widest, lowest, late)
	var fastest: float = ReportGrid.edge(after, latest, run, widest, highest, late)
	var q: float = p
	if fastest - slowest <= GRID_PIN * p:
		q = (slowest + fastest) / 2.0
	elif p < slowest or p > fastest:
		q = slowest if absf(slowest - p) < absf(fastest - p) else fastest
	# A frame that read its events early asks its own delay of its burst
	# alone: the grid that asks the least of them altogether, so one such
	# frame does not turn the grid to meet it at the others' expense.
	if late > 0.0:
		var afters: Array[PackedFloat64Array] = [after]
		var runs: Array[Vector2i] = [run]
		var least: float = ReportGrid.least_delayed(afters, latest, runs, lowest, highest)
		var its_late: float = ReportGrid.least_late(after, latest, run, least, least, latency)
		if not is_nan(its_late):
			q = least
			late = its_late
	var room: PackedFloat64Array = ReportGrid.room(after, latest, run, q, late)
	if not (room[0] > 0.0):
		return PackedFloat64Array([NAN, NAN, 0.0])
	if room[0] > p + late:
		return PackedFloat64Array([room[1], q, 0.0])
	for k: int in range(run.x, run.y):
		times[k] = room[1] + q * (k - run.x)
	return PackedFloat64Array([room[1], q, run.y - run.x])


# The burst after the press's (its events [first, end); none without burst
# ids): the frame that handles the press reads its events a while before it
# gets to them (ReportGrid.pinned).
func _press_next() -> Vector2i:
	var starts: PackedInt32Array = _burst_starts()
	if _bursts[0] < 0 or starts.size() < 3:
		return Vector2i.ZERO
	return Vector2i(starts[1], starts[2])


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
# before, which also moved; only_fast: only bursts of fast steps, unless
# the pointer reports every report, which skips none where slow), leaving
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
	var usual: float = Measurements.median(Measurements.finite(per), DEFAULT_PERIOD)
	var covered: PackedFloat64Array = PackedFloat64Array([0.0, 0.0])
	only_fast = only_fast and not each_report()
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
	return Measurements.median(per, DEFAULT_FRAME)
