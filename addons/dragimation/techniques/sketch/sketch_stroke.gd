extends RefCounted
## The stroke of a sketch: the pen's points as the pointer reports them, the
## time of each, and the recorded event each came from (a repeated position
## or a clock going back carries no pace and adds no point).

const EventLog := preload("res://addons/dragimation/techniques/event_log.gd")
const PaceLine := preload("res://addons/dragimation/techniques/pace_line.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
const WholePixels := preload("res://addons/dragimation/techniques/whole_pixels.gd")
## A turn is timed from at most this many points on either side of it...
const LEG_POINTS: int = 4
## ...within this many seconds of it.
const LEG_SPAN: float = 0.08

## The pen's points on screen.
var points: PackedVector2Array = PackedVector2Array()
## When the pen was at each point (wall clock seconds).
var times: PackedFloat64Array = PackedFloat64Array()
## The event each point came from: its index in the performance's event log.
var events: PackedInt32Array = PackedInt32Array()
## Where the hand was at each point (after [method retime]): on a pointer
## that reports whole pixels, not at the pixel's middle but where the times
## of its crossings into pixels put it; else [member points]. The match
## measures the stroke along it: the pixel staircase is longer than the
## hand's way, more so on a slant.
var hand: PackedVector2Array = PackedVector2Array()

# What retime() found for time_ends(): the pen reports whole pixels, its
# report period, the earliest it can have left, its last point's event time,
# the last event's (the release), whether the pointer reports every report
# of a moving hand, whether the hand shook as it set off, how far along the
# stroke each point is, where the steady motion after the press ends and
# where the last one begins.
var _whole: bool = false
var _period: float = 0.0
var _earliest: float = 0.0
var _last_event: float = 0.0
var _released: float = 0.0
# Where each event of the log was (also the reports that repeat a point).
var _positions: PackedVector2Array = PackedVector2Array()
var _each_report: bool = false
var _shook: bool = false
# The first of the reports at the first point that showed the hand moving
# (RestsAndStalls.moving_since; NAN: none did).
var _moving: float = NAN
# True when the first event after the press was already away from its pixel
# on a pointer that reports every report (_moving_since): the hand set off
# in the report before it, at the edge it crossed.
var _left_at_once: bool = false
# The last of the reports after the last point that showed the hand still
# moving there (RestsAndStalls.moving_until; NAN: none did).
var _still_moving: float = NAN
var _along: PackedFloat64Array = PackedFloat64Array()
var _raw: PackedFloat64Array = PackedFloat64Array()
var _hand: PackedVector2Array = PackedVector2Array()
var _gaps: Array[int] = []
var _steady_end: int = 2
var _since: int = 1


## Starts the stroke at pen, at time (the press: event 0).
func start(pen: Vector2, time: float) -> void:
	points = PackedVector2Array([pen])
	times = PackedFloat64Array([time])
	events = PackedInt32Array([0])
	hand = points.duplicate()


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
	hand = PackedVector2Array()


## How many points the stroke has.
func size() -> int:
	return points.size()


## Each point at its event's own time (log: the performance's events); the
## pen left its first point when it first moved (a pause after the press
## costs nothing), read from the pace of its first points along the stroke
## (rests_and_stalls.gd), and arrived at its last one, where a pause (or the
## release) follows, at the pace of the points before it. On a whole-pixel
## pointer [member hand] is where the times of its crossings into pixels put
## the hand, and [method time_ends] reads both ends again once the match says
## where along the path each point is.
func retime(log: EventLog) -> void:
	_whole = false
	hand = points.duplicate()
	if events.size() < 2:
		return
	_period = log.period()
	var at: PackedFloat64Array = log.times()
	for n: int in range(1, events.size()):
		times[n] = at[events[n]]
	var positions: PackedVector2Array = log.positions()
	var speed: Vector2 = RestsAndStalls.typical_motion(at, positions, log.counted(), _period)
	var gaps: Array[int] = RestsAndStalls.gaps(at, positions, events, _period, speed)
	# Read from the pace only where the pen reports whole pixels (see
	# acted_map.gd); finer positions show it where it was.
	if not WholePixels.are_whole(positions):
		times[0] = RestsAndStalls.departure(at, positions, events[1], _period, speed)
		return
	_whole = true
	# Not before the press, as for the drag.
	_earliest = at[0]
	# As for the drag: a moving mouse reports every report, also within the
	# pixel it was pressed at, so the events there a report apart up to
	# the first pixel away show when the hand set off; and where there are
	# none, it set off within the report before the first pixel away.
	_each_report = log.each_report()
	_moving = _moving_since(at)
	_still_moving = RestsAndStalls.moving_until(at, events[-1], _period)
	_last_event = times[-1]
	_released = at[-1]
	_positions = positions
	_steady_end = 2
	while _steady_end < events.size() and gaps[_steady_end] == RestsAndStalls.Gap.STEADY:
		_steady_end += 1
	var last: int = times.size() - 1
	_since = last
	while _since > 1 and gaps[_since] == RestsAndStalls.Gap.STEADY:
		_since -= 1
	# Where the reports pin when the hand set off, they also show where in
	# its pixel it was pressed: back along the pace of its first crossings.
	var departed: float = NAN
	if is_finite(_moving):
		departed = RestsAndStalls.set_off(
			times[0], times, times, 1, _steady_end, _earliest, _period, [], _moving, false
		)
	for axis: int in 2:
		_cross(axis, departed)
	_shook = _shaken()
	_raw = times.duplicate()
	_hand = hand.duplicate()
	_gaps = gaps
	# How far along the stroke each point is: its pace is the pen's.
	var along: PackedFloat64Array = PackedFloat64Array([0.0])
	for n: int in range(1, hand.size()):
		along.append(along[n - 1] + hand[n].distance_to(hand[n - 1]))
	_along = along
	_time_ends(along)


## Reads again when the pen left its first point and arrived at its last one
## on a whole-pixel pointer (nothing otherwise), from the pace in source
## (one source time per point: where along the path the match puts it)
## instead of along the stroke: where the feature starts or ends slowly (a
## crouch, an ease into the last key) the pen eases as the path does, its
## first whole pixel is crossed well after it left and its last well before
## it arrived, and the path's own ease is in its source times, as for the
## drag. A hand that shook as it set off (it went back to a pixel it was at)
## shows no pace there to read back along; its departure stays read along
## the stroke.
func time_ends(source: PackedFloat64Array) -> void:
	if _whole and source.size() == times.size():
		_time_ends(source)


# The departure from the first point, read back along the pace of the
# points after it (values: how far along each is) where the pointer did not
# report from inside the press pixel, and the arrival at the last one: the
# hand is anywhere in its last pixel (its middle, as hand has it), got there
# some time after it crossed into it, at the pace of the points before, and
# not after the release (on a pointer that reports every report, not after
# the report after the last event).
func _time_ends(values: PackedFloat64Array) -> void:
	var last: int = times.size() - 1
	times[last] = _last_event
	var leaving: PackedFloat64Array = _along if _shook else values
	# Where in its pixel the hand was pressed is unknown (anywhere in it),
	# and the pace is read from where it crossed into the next ones, so it
	# places the set-off only to within the time the hand took to leave the
	# press pixel. Where the pointer reported from inside that pixel
	# (moving), that took more than a report: more than the report before
	# moving that those reports leave the set-off in, so it is placed in the
	# middle of that report.
	var departed: float = RestsAndStalls.set_off(
		leaving[0], times, leaving, 1, _steady_end, _earliest, _period, [], _moving, false
	)
	if last >= 2:
		var from: int = RestsAndStalls.pace_from(times, _since, last)
		var line: PackedFloat64Array = PaceLine.fit(times, values, from, last)
		var arrived: float = line[0] + line[1] * values[last]
		# Events after the last point (the pointer reported it again) end
		# where the hand was still; without them, a hand that moved steadily
		# into its last pixel went on at that pace (as for the drag), one
		# that shook there, or whose pointer reported it again within a
		# pixel on the way (a moving mouse that reports every report, and
		# nothing once the hand stops), arrived by its last event.
		var latest: float = _released
		if _released <= _last_event:
			var steady: bool = RestsAndStalls.visits_once(_positions, events[from], events[last])
			latest = INF if steady else _last_event
			# A pointer that reports every report of a moving hand sent none
			# after it: the hand stopped before its next report.
			if _each_report:
				latest = minf(latest, _last_event + _period)
		# Reports at the last point a report apart up to the last one show
		# the hand moving within its pixel until the report before that one
		# (half way through it, as where a set-off shows no pace), however
		# early the pace of an ease into it reads.
		var lowest: float = maxf(times[last - 1], _last_event - _period)
		if is_finite(_still_moving):
			lowest = clampf(_still_moving - 0.5 * _period, lowest, latest)
		# With no pace to read (a rest before the last point leaves it one
		# point), the last event still lies within what the reports allow.
		times[last] = clampf(arrived if is_finite(arrived) else _last_event, lowest, latest)
	times[0] = departed


# The first report that showed the hand moving off its press pixel (at: the
# log's times; NAN: none shows it): the reports there a report apart up to
# the first point away (RestsAndStalls.moving_since); and where the first
# point away came more than a report after the event before it (the press,
# or a report from inside the press pixel: a tremor, or a creep the hand
# rested after), on a pointer that reports every report of a moving hand,
# that point: the hand did not move before the report before it, however
# early the pace of the first pixels reads back (measured from the press
# pixel's middle, it is off by where in that pixel the pen was).
func _moving_since(at: PackedFloat64Array) -> float:
	var first: int = events[1]
	var moving: float = RestsAndStalls.moving_since(at, first, _period)
	_left_at_once = (
		is_nan(moving)
		and _each_report
		and at[first] - at[first - 1] > RestsAndStalls.REPORT_GAP * _period
	)
	return at[first] if _left_at_once else moving


# True when the hand shook as it set off: one of the first points the
# departure is read from is at a pixel it was at before.
func _shaken() -> bool:
	var last: int = mini(_steady_end, RestsAndStalls.DEPARTURE_EVENTS + 1)
	return not RestsAndStalls.visits_once(points, 0, mini(last, points.size()) - 1)


# Where the hand was along axis (0 x, 1 y) at each point: a whole-pixel
# pointer reports a pixel once the hand is in it, at its first report after
# the hand crossed its edge; a hand that crosses a pixel in a report or less
# is anywhere in it (its middle, as reported), but a slower one has only
# just crossed the edge (its step a report's way past it). Between its
# crossings along axis the hand moved at a steady pace; the first and last
# point are where the hand is anywhere in its pixel (its middle), unless
# departed (NAN: not known) pins when the hand left the first one: it was
# then where _pressed_at puts it.
func _cross(axis: int, departed: float) -> void:
	var last: int = points.size() - 1
	var known: PackedInt32Array = PackedInt32Array([0])
	var crossed: float = times[0]
	for n: int in range(1, last):
		var step: float = points[n][axis] - points[n - 1][axis]
		if step == 0.0:
			continue
		var way: float = absf(step) / maxf(times[n] - crossed, _period) * _period
		hand[n][axis] = points[n][axis] - signf(step) * (0.5 - minf(0.5, way / 2.0))
		crossed = times[n]
		known.append(n)
	known.append(last)
	var start: float = times[0]
	if is_finite(departed):
		start = departed
		hand[0][axis] = _pressed_at(axis, known, departed)
	for k: int in range(1, known.size()):
		var a: int = known[k - 1]
		var b: int = known[k]
		var from: float = start if a == 0 else times[a]
		var span: float = times[b] - from
		for n: int in range(a + 1, b):
			var u: float = (times[n] - from) / span if span > 0.0 else 0.0
			hand[n][axis] = lerpf(hand[a][axis], hand[b][axis], u)


# Where along axis the hand was in its press pixel when it set off at
# departed (known: the points where it crossed into a pixel along axis,
# between the first and the last): it crossed into each pixel at its edge
# within the report before the event that showed it, at a steady pace
# between its first two crossings, so it was as far before the first as
# that pace takes back to departed; with one crossing, at the edge where it
# crossed at once. Inside the pixel; its middle where nothing shows more: a
# first step of more than a pixel shows nothing of it (the hand crossed the
# rest of the press pixel and more within the report, so the edge it was
# reported past is not the press pixel's).
func _pressed_at(axis: int, known: PackedInt32Array, departed: float) -> float:
	var middle: float = points[0][axis]
	if known.size() < 3:
		return middle
	var first: int = known[1]
	if absf(points[first][axis] - middle) > 1.0:
		return middle
	var edge: float = _edge(first, axis)
	var at: float = edge if first == 1 and _left_at_once else middle
	if known.size() > 3:
		var next: int = known[2]
		var way: float = _edge(next, axis) - edge
		var span: float = times[next] - times[first]
		if span > 0.0 and signf(way) == signf(points[first][axis] - middle):
			at = edge - way / span * (times[first] - 0.5 * _period - departed)
	return clampf(at, middle - 0.5, middle + 0.5)


# The edge of its pixel point n crossed into along axis from point n - 1's.
func _edge(n: int, axis: int) -> float:
	return points[n][axis] - signf(points[n][axis] - points[n - 1][axis]) * 0.5


## The salient points found (indices into points), each moved to the middle
## in time of the whole-pixel run it ends: the pen reports whole pixels, so
## around an extremum it runs along one row (or column) for a while, and the
## extremum found is one end of that run, up to half the run early or late.
## Each stays between its neighbours. On a pointer that reports whole pixels
## the run is the one along the axis the point turns in, the hand was in it
## from its first report until the report after its last, and the point
## nearest that middle is timed at it, where the hand was then.
func centred(found: PackedInt32Array) -> PackedInt32Array:
	var out: PackedInt32Array = found.duplicate()
	var last: int = points.size() - 1
	if _whole:
		# Found again (another threshold): each point as reported first.
		for n: int in range(1, last):
			times[n] = _raw[n]
			hand[n] = _hand[n]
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
		var turn: Vector2i = _turn(k)
		if _whole and turn.x >= 0:
			best = _run(k, turn.x)
		var middle: float = (times[best.x] + times[best.y]) / 2.0
		var moving: bool = _whole and best.y < last and not _rests_in(best.x + 1, best.y + 1)
		if moving:
			# The hand left the row when the point after the run was reported,
			# as it entered it when the run's first point was.
			middle = (_raw[best.x] + _raw[best.y + 1]) / 2.0
		# Reports a period apart put the middle of a run of an even number of
		# them halfway between two: the earlier is taken, whichever way the
		# two differences round.
		var at: int = best.x
		for i: int in range(best.x, best.y + 1):
			if absf(times[i] - middle) < absf(times[at] - middle) - RestsAndStalls.SAME_TIME:
				at = i
		var floor_index: int = (out[n - 1] + 1) if n > 0 else 1
		var ceiling: int = (found[n + 1] - 1) if n + 1 < out.size() else last - 1
		out[n] = clampi(at, floor_index, maxi(floor_index, ceiling))
		if moving and out[n] == at and at > 0:
			_place(at, clampf(middle, times[at - 1], times[at + 1]))
	return out


# True when the hand rested before one of points from to to (included): a
# turn it rests at is timed at its arrival there, the rest after it.
func _rests_in(from: int, to: int) -> bool:
	for n: int in range(from, to + 1):
		if _gaps[n] == RestsAndStalls.Gap.REST:
			return true
	return false


# The run of points on point k's row (axis 1) or column (axis 0): its first
# and last index.
func _run(k: int, axis: int) -> Vector2i:
	var lo: int = k
	var hi: int = k
	while lo > 0 and points[lo - 1][axis] == points[k][axis]:
		lo -= 1
	while hi < points.size() - 1 and points[hi + 1][axis] == points[k][axis]:
		hi += 1
	return Vector2i(lo, hi)


# Times point at at t (between its neighbours' reports) with the hand where
# it was then, on its way between them.
func _place(at: int, t: float) -> void:
	var span: float = _raw[at + 1] - _raw[at - 1]
	var u: float = (t - _raw[at - 1]) / span if span > 0.0 else 0.5
	hand[at] = _hand[at - 1].lerp(_hand[at + 1], u)
	times[at] = t


## Times each salient point (indices into points, as centred() gives them)
## where the pen turned: where the lines through the points on either side
## of it (off the whole-pixel row or column it turns on) meet, along the
## axis it turns in. A sharp turn is passed between two reports, and the
## point that shows it is the one reported after it; a rounded one runs
## along its row for a while. Where the sides do not give two lines that
## meet there, the point keeps its time.
func time_turns(salient: PackedInt32Array) -> void:
	for k: int in salient:
		var turn: Vector2i = _turn(k)
		if turn.x < 0:
			continue
		var row: float = points[k][turn.x]
		# Each side's coordinate turned to rise with time.
		var before: PackedFloat64Array = _leg(k, turn.x, row, -1, -turn.y)
		var after: PackedFloat64Array = _leg(k, turn.x, row, 1, turn.y)
		if not (is_finite(before[0]) and is_finite(after[0])) or before[1] == after[1]:
			continue
		# Each leg is time = a + b * value: where they meet.
		var met: float = (after[0] - before[0]) / (before[1] - after[1])
		var t: float = before[0] + before[1] * met
		var lo: float = times[k - 1] if k > 0 else -INF
		var hi: float = times[k + 1] if k + 1 < times.size() else INF
		if is_finite(t) and t > lo and t < hi:
			times[k] = t


# Vector2i(the axis point k is an extremum of (0 x, 1 y), 1 for a minimum
# or -1 for a maximum), or x -1 when it is neither.
func _turn(k: int) -> Vector2i:
	if k <= 0 or k >= points.size() - 1:
		return Vector2i(-1, 0)
	var best: Vector2i = Vector2i(-1, 0)
	var best_run: int = -1
	for axis: int in 2:
		var lo: int = k
		while lo > 0 and points[lo - 1][axis] == points[k][axis]:
			lo -= 1
		var hi: int = k
		while hi < points.size() - 1 and points[hi + 1][axis] == points[k][axis]:
			hi += 1
		if lo == 0 or hi == points.size() - 1:
			continue
		var side: float = signf(points[lo - 1][axis] - points[k][axis])
		if side == 0.0 or side != signf(points[hi + 1][axis] - points[k][axis]):
			continue
		if hi - lo > best_run:
			best = Vector2i(axis, int(side))
			best_run = hi - lo
	return best


# The line time = a + b * value (the axis' coordinate), [a, b], through the points
# on one side (direction -1 or 1) of point k that are off row; rising:
# 1 when the coordinate rises with time on that side, -1 when it falls.
func _leg(k: int, axis: int, row: float, direction: int, rising: int) -> PackedFloat64Array:
	var at: PackedFloat64Array = PackedFloat64Array()
	var values: PackedFloat64Array = PackedFloat64Array()
	var i: int = k + direction
	while i >= 0 and i < points.size() and at.size() < LEG_POINTS:
		if absf(times[i] - times[k]) > LEG_SPAN:
			break
		if points[i][axis] != row:
			at.append(times[i])
			values.append(points[i][axis] * rising)
		i += direction
	var line: PackedFloat64Array = PaceLine.fit(at, values, 0, at.size())
	return PackedFloat64Array([line[0], line[1] * rising])
