extends RefCounted
## What the interval before each counted event of a performance was: as
## usual, a rest (long, the pointer hardly moved: the hand stopped, which no
## event reports), or a stalled frame (long, the pointer went on while the
## program did not listen); and when the hand set off.

enum Gap { STEADY, REST, STALL }

const PaceLine := preload("res://addons/dragimation/techniques/pace_line.gd")
const PixelEdges := preload("res://addons/dragimation/techniques/pixel_edges.gd")

## An interval between two events longer than this many event periods holds a rest.
const REST_PERIODS: float = 2.5
## ...and more than this many times the intervals around it...
const REST_RATIO: float = 3.0
## ...and, for a rest, longer than this (s): a whole-pixel pointer at a high
## event rate sends nothing for a few of its periods while a slow hand
## crosses one pixel, which is no rest (the hand moved through the pixel); at
## 120 Hz and below REST_PERIODS is this long already, so the rests found do
## not depend on the event rate.
const REST_SECONDS: float = 0.02
## ...unless the pointer moved more than this many usual steps across it.
const STALL_STEPS: float = 4.0
## Events no more than this many event periods apart are reports one after
## the other (the event clock places each within half a report).
const REPORT_GAP: float = 1.5
## The longest a hand setting off from rest is taken to stay in its press
## pixel (s): reports there for longer are a resting hand's tremor on a
## mouse that reports within a pixel, which tells nothing of when it set
## off. Losing a rest to them costs its whole length; a slow start that
## lingers longer loses only the bound its reports would give (a hand's
## slow starts stay in their pixel for less; a shorter rest is not told
## from one).
const MOST_IN_PRESS_PIXEL: float = 0.2
## Times closer than this (seconds) are one time: sums that reach one
## time differently differ by a rounding error.
const SAME_TIME: float = 1e-9
## The hand's pace after it set off is read from at most this many events...
const DEPARTURE_EVENTS: int = 6
## ...within this many seconds of the first.
const DEPARTURE_SPAN: float = 0.15
## Past events timed only loosely (after a stalled frame) the pace is read
## from every event over this many times the stretch back to the earliest
## departure, so it is extrapolated over no more than half its own length.
const PAST_LOOSE: float = 2.0
## Where the events of the burst the hand set off in show only that they
## came in its window, the set-off is read from at least this many events
## after them.
const MIN_KNOWN: int = 3
## An arrival read from the frames is read over the paces within this
## fraction of the one fitted either way...
const PACE_RANGE: float = 0.5
## ...in this many steps each way.
const PACE_STEPS: int = 50


## The pointer's usual motion between events (times, positions; picked: the
## events that count) that follow each other within a rest's interval:
## Vector2(median step in pixels, median speed in pixels per second); a step
## is at least a pixel.
static func typical_motion(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	picked: PackedInt32Array,
	period: float
) -> Vector2:
	var steps: PackedFloat64Array = PackedFloat64Array()
	var speeds: PackedFloat64Array = PackedFloat64Array()
	for n: int in range(1, picked.size()):
		var dt: float = times[picked[n]] - times[picked[n - 1]]
		var d: float = positions[picked[n]].distance_to(positions[picked[n - 1]])
		if dt > 0.0 and dt <= REST_PERIODS * period and d > 0.0:
			steps.append(d)
			speeds.append(d / dt)
	if steps.is_empty():
		return Vector2(1.0, 0.0)
	steps.sort()
	speeds.sort()
	return Vector2(maxf(1.0, steps[steps.size() / 2]), speeds[speeds.size() / 2])


## What the interval before each picked event was (Gap values; the first
## STEADY): a rest when long and the pointer hardly moved across it, a
## stalled frame when long and it went on. Long: more than REST_PERIODS
## event periods, and more than REST_RATIO times the intervals around it,
## for a slow hand steps a pixel every few reports without resting; and a
## rest lasts more than REST_SECONDS.
## speed: typical_motion's.
static func gaps(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	picked: PackedInt32Array,
	period: float,
	speed: Vector2
) -> Array[int]:
	var out: Array[int] = [Gap.STEADY]
	for n: int in range(1, picked.size()):
		var gap: float = times[picked[n]] - times[picked[n - 1]]
		# Reports on one clock make a gap exactly REST_RATIO times those
		# around it (three reports among single ones): not more, whichever
		# way the two sums round.
		var around: float = REST_RATIO * _around(times, picked, n) + SAME_TIME
		if gap <= REST_PERIODS * period or gap <= around:
			out.append(Gap.STEADY)
		elif positions[picked[n]].distance_to(positions[picked[n - 1]]) <= STALL_STEPS * speed.x:
			out.append(Gap.REST if gap > REST_SECONDS else Gap.STEADY)
		else:
			out.append(Gap.STALL)
	return out


# The median interval between picked events around interval n (the one
# before picked event n): up to two either side of it, itself left out;
# 0 when there is none.
static func _around(times: PackedFloat64Array, picked: PackedInt32Array, n: int) -> float:
	var near: PackedFloat64Array = PackedFloat64Array()
	for k: int in [n - 2, n - 1, n + 1, n + 2]:
		if k >= 1 and k < picked.size():
			near.append(times[picked[k]] - times[picked[k - 1]])
	if near.is_empty():
		return 0.0
	near.sort()
	return near[near.size() / 2]


## When the feature left the press point (event 0); first: the first event
## that moved. Moving on from the press (that event within a period and a
## half of it): at the press. After a pause: between the poll before that
## event (which saw no motion) and the event, so half a period before it;
## unless that event is many steps away (the program did not listen for a
## while): then as long before as the way takes at the usual speed (not
## before the press).
static func departure(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	first: int,
	period: float,
	speed: Vector2
) -> float:
	if times[first] - times[0] <= 1.5 * period:
		return times[0]
	var moved: float = positions[first].distance_to(positions[0])
	if moved > STALL_STEPS * speed.x and speed.y > 0.0:
		return maxf(times[0], times[first] - moved / speed.y)
	return times[first] - 0.5 * period


## The first of the reports that show the hand moving off the press point
## before event first (the first one away from it; those between are at
## it): a resting mouse reports nothing and a moving one every report, also
## within a pixel (Godot on X11 hands over each), so where those events
## come a report apart up to first, the hand set off between the poll
## before the first of them and it. NAN where none comes right before first
## (a pointer that reports only a new pixel).
static func moving_since(times: PackedFloat64Array, first: int, period: float) -> float:
	var k: int = first - 1
	if k < 1 or times[first] - times[k] > REPORT_GAP * period:
		return NAN
	while k > 1 and times[k] - times[k - 1] <= REPORT_GAP * period:
		k -= 1
	if times[first] - times[k] > MOST_IN_PRESS_PIXEL:
		return NAN
	return times[k]


## The last of the events after event last (each at its pixel: the pointer
## reported it again) where they show the hand still moving there: a moving
## mouse reports every report, also within a pixel, and nothing once the
## hand stops, so where those events come a report apart from event last to
## the final one, over no more than MOST_IN_PRESS_PIXEL, the hand moved
## within the report before the final one. NAN where none follows, or they
## do not come so.
static func moving_until(times: PackedFloat64Array, last: int, period: float) -> float:
	var end: int = times.size() - 1
	if last < 0 or end <= last or not (times[end] - times[last] <= MOST_IN_PRESS_PIXEL):
		return NAN
	for k: int in range(last + 1, end + 1):
		if not (times[k] - times[k - 1] <= REPORT_GAP * period):
			return NAN
	return times[end]


## When the hand set off from source held (at the press, or after a rest),
## read from the events after it (at: their times, values: their source
## times, from index first up to before end, the next rest or stall). Where
## the feature starts slowly the first whole pixel comes several reports
## after the hand set off, so the time is extrapolated back along the first
## events' (source, time): the pace the hand acts is steady over a few events
## (the path's own ease is in its source times). Events whose times are known
## only loosely (loose, by index of at: a slow hand's events after a stalled
## frame) are left out where events after them are known; the line is then
## read over longer (PAST_LOOSE), each event timed where the hand was at its
## pixel (see [method arrival]). Not before earliest; before the first event.
## moving: the first report that showed the hand moving before the first
## event ([method moving_since]; NAN: none), which puts the set-off within
## the report before it: the pace of the first whole pixels reads it back no
## further, and where they show no pace, half a report before it. paced:
## false where the pace of the first whole pixels cannot tell where within
## that report the hand set off (the set-off is then half a report before
## moving). hand: where the hand was at each event ([times, sources] by index
## of at, NAN where an event shows nothing, as pixel_edges.gd reads them;
## empty: not known). Where none of the events is left out as loose, the line
## runs through where the hand was (PixelEdges.leaving) instead, and where
## that shows no pace, half a report before the first event; where those
## first events came in a slow frame that shows only that they came in it
## (windows: the window each event's burst came in, by index of at, as
## EventLog.burst_windows gives them; empty: not known), the pace is read
## from the events after them and the set-off from the room the frames'
## windows leave at that pace; unless those events read at their own times
## and sources (each at its pixel's middle, ahead of where a slow hand was,
## so read back early) reach back to earliest: then nothing shows that the
## hand waited after it, and the set-off is read as without.
static func set_off(
	held: float,
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	end: int,
	earliest: float,
	period: float,
	loose: Array[bool] = [],
	moving: float = NAN,
	paced: bool = true,
	hand: Array[PackedFloat64Array] = [],
	windows: Array[PackedFloat64Array] = []
) -> float:
	var t0: float = at[first]
	var latest: float = t0 - 0.25 * period
	var lowest: float = minf(earliest, latest)
	var unread: float = t0 - 0.5 * period
	if is_finite(moving):
		latest = minf(latest, moving)
		lowest = minf(maxf(lowest, moving - period), latest)
		unread = moving - 0.5 * period
		if not paced:
			return clampf(unread, lowest, latest)
	var from: int = first
	while from + 2 < end and from < loose.size() and loose[from]:
		from += 1
	var span: float = DEPARTURE_SPAN
	var count: int = DEPARTURE_EVENTS
	if from > first:
		span = maxf(span, PAST_LOOSE * (at[from] - earliest))
		count = end
	var last: int = mini(end, from + count)
	while last > from + 1 and at[last - 1] - at[from] > span:
		last -= 1
	var passed: PackedFloat64Array = (
		_at_pixel_middles(at, from, last, end, period) if from > first else at.slice(from, last)
	)
	var line: PackedFloat64Array = PaceLine.fit(passed, values.slice(from, last), 0, last - from)
	if from == first and hand.size() == 2:
		var shown: Array[PackedFloat64Array] = PixelEdges.leaving(hand, at, values, first, end)
		var early: PackedFloat64Array = PaceLine.fit(shown[2], shown[3], 0, shown[2].size())
		var waited: bool = not (is_finite(early[0]) and early[0] + early[1] * held <= earliest)
		if waited:
			line = PaceLine.fit(shown[0], shown[1], 0, shown[0].size())
			var framed: PackedFloat64Array = _framed_set_off(
				held, at, values, first, end, period, hand, windows
			)
			if is_finite(framed[0]):
				line = framed
	if is_finite(line[0]):
		var d: float = line[0] + line[1] * held
		if is_finite(d):
			return clampf(d, lowest, latest)
	return clampf(unread, lowest, latest)


# The pace line [a, b] (time = a + b * source) a set-off is read from where
# the hand set off in a burst (from event first on, of at, values) of one
# event, or of events further apart than a report (a slow hand in a slow
# frame): placed in its window at the pace of the motion after them, which
# the hand had not reached yet, they show only that they happened in it. The
# pace (b) is then read, each event weighted by how closely its burst pins
# it, through where the hand was at the events after that burst, over
# PixelEdges.PACE_SPAN; and when the hand set off (a), from the frames: where
# the hand was at each event within PixelEdges.HAND_SPAN of the first (that
# burst's too) lies within its window (after the window's start less a
# report: it crossed into its pixel within the report before its event; by
# its burst's arrival), so at that pace the set-off lies in the room every
# window leaves, taken in its middle; where they leave none, the pace line as
# read. [NAN, NAN] where the first burst's events show their own times (a
# report apart, or events with their own exact times), or too few events
# follow it. hand: as pixel_edges.gd reads it, windows: as
# EventLog.burst_windows gives them, both by index of at.
static func _framed_set_off(
	held: float,
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	end: int,
	period: float,
	hand: Array[PackedFloat64Array],
	windows: Array[PackedFloat64Array]
) -> PackedFloat64Array:
	var none: PackedFloat64Array = PackedFloat64Array([NAN, NAN])
	var lone: int = _in_first_window(windows, first, end)
	if lone == 0 or (lone > 1 and _reports_apart(at, first, first + lone, period)):
		return none
	var known: Array[PackedFloat64Array] = PixelEdges.leaving(
		hand,
		at,
		values,
		first + lone,
		end,
		PixelEdges.PACE_EVENTS,
		PixelEdges.PACE_SPAN,
		windows[2]
	)
	if known[0].size() < MIN_KNOWN:
		return none
	var pace: PackedFloat64Array = PaceLine.fit_weighted(known[0], known[1], known[4])
	if not is_finite(pace[0]):
		return none
	var room: PackedFloat64Array = _room(pace[1], held, at, first, end, period, hand, windows)
	if not (room[0] <= room[1]):
		return pace
	return PackedFloat64Array([(room[0] + room[1]) / 2.0 - pace[1] * held, pace[1]])


# [earliest, latest] a hand that set off from held and went on at pace (s
# of time per s of source) can have set off, where the hand was at each
# event within PixelEdges.HAND_SPAN of event first (hand, by index of at)
# in its burst's window (windows, as EventLog.burst_windows gives them):
# after the window's start less a report (it crossed into its pixel within
# the report before its event), by its burst's arrival.
static func _room(
	pace: float,
	held: float,
	at: PackedFloat64Array,
	first: int,
	end: int,
	period: float,
	hand: Array[PackedFloat64Array],
	windows: Array[PackedFloat64Array]
) -> PackedFloat64Array:
	var lo: float = -INF
	var hi: float = INF
	for k: int in range(first, mini(end, hand[1].size())):
		if at[k] - at[first] > PixelEdges.HAND_SPAN:
			break
		if is_finite(hand[1][k]) and is_finite(windows[1][k]):
			var shown: float = pace * (hand[1][k] - held)
			# A step of several pixels is where the hand was at its event.
			var crossed: float = 0.0 if hand[0][k] == at[k] else period
			lo = maxf(lo, windows[0][k] - crossed - shown)
			hi = minf(hi, windows[1][k] - shown)
	return PackedFloat64Array([lo, hi])


# How many events from first (of at, before end) came in the burst of
# event first (windows: as EventLog.burst_windows gives them, by index
# of at; one burst's events share their window): 0 where first has its own
# exact time.
static func _in_first_window(windows: Array[PackedFloat64Array], first: int, end: int) -> int:
	if windows.size() != 3 or first >= windows[1].size() or not is_finite(windows[1][first]):
		return 0
	var k: int = first + 1
	while k < mini(end, windows[1].size()) and windows[1][k] == windows[1][first]:
		k += 1
	return k - first


# True when events from to before to (of at) came a report apart (within
# REPORT_GAP periods): a hand that crossed a pixel every report, whose
# burst places them where they happened.
static func _reports_apart(at: PackedFloat64Array, from: int, to: int, period: float) -> bool:
	for k: int in range(from + 1, to):
		if at[k] - at[k - 1] > REPORT_GAP * period:
			return false
	return true


## When the hand arrived at the source time of event last (of at, values),
## where a rest or the release follows it: the pointer reports the arrival
## at its first report after it, up to a report late, so the time is read
## from the pace of the events before it (from first on, since the last
## rest) where there are enough; not before the event before, nor after
## event last. With period (the pointer's report period) and positions
## (where each event was), at the release: a whole pixel shows the hand
## once it has entered it, about half a report before its event, and it
## left about half a report before the next event, so each event is timed
## half way between (where the hand was at the pixel's middle); a hand that
## moved steadily into its last pixel (each of the events read at a pixel
## none of the others is at, where a shaking hand goes back to pixels it
## was on) went on at that pace after its last event, so its arrival is
## read from that pace beyond it too. hand: where the hand was at each of
## the events before it ([times, sources] by index of at, as
## PixelEdges.hand_before reads them; empty: not known), windows: the
## window each one's burst came in (EventLog.burst_windows, by index of at):
## where the last events came in a slow frame that shows only that they came
## in it, the arrival is read from the room the frames' windows leave.
static func arrival(
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	last: int,
	period: float = 0.0,
	positions: PackedVector2Array = PackedVector2Array(),
	hand: Array[PackedFloat64Array] = [],
	windows: Array[PackedFloat64Array] = []
) -> float:
	if not hand.is_empty() and last >= 1:
		var framed: float = _framed_arrival(at, values, first, last, period, hand, windows)
		if is_finite(framed):
			return maxf(framed, at[last - 1])
	var from: int = pace_from(at, first, last)
	var steady: bool = (
		period > 0.0
		and last - from >= 2
		and last < positions.size()
		and visits_once(positions, from, last)
	)
	var passed: PackedFloat64Array = (
		_at_pixel_middles(at, from, last, last + 1, period) if steady else at.slice(from, last)
	)
	var line: PackedFloat64Array = PaceLine.fit(passed, values.slice(from, last), 0, last - from)
	if last < 1 or not is_finite(line[0]):
		return at[last]
	return clampf(line[0] + line[1] * values[last], at[last - 1], INF if steady else at[last])


# When the hand arrived at the source time of event last (of at, values,
# from first on) where the burst it came in (windows, as
# EventLog.burst_windows gives them, by index of at) was one event, or
# events the hand went through further apart than a report, in a window
# of more than a report an event (a slow hand easing into rest in a slow
# frame): placed in their windows at the pace of the motion before
# them, which the hand was leaving, they show only that they came in them,
# and a pace read through where they were placed decides how far beyond
# them the arrival is read. Where the hand was at each event (hand, as
# PixelEdges.hand_before reads it, by index of at) within
# PixelEdges.PACE_SPAN of the last lies in its burst's window, so a hand
# going on at a steady pace arrived in the room every window leaves at that
# pace; the paces within PACE_RANGE of the one fitted through where the
# hand was at the events before that burst (each weighted by how closely
# its burst pins it) each leave their own, and the arrival is their middle,
# each weighted by its room's length. Where no pace leaves any, the pace
# line as fitted. NAN where that burst's events show their own times (a
# short window, or pixels' middles a report apart at the fitted pace), the
# last event shows nothing of where the hand was, or too few events come
# before that burst.
static func _framed_arrival(
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	last: int,
	period: float,
	hand: Array[PackedFloat64Array],
	windows: Array[PackedFloat64Array]
) -> float:
	var lone: int = _in_last_window(windows, first, last)
	# A window no longer than a report or so a burst's event shows its own
	# time well enough.
	if lone == 0 or windows[2][last] <= REPORT_GAP * period:
		return NAN
	# The arrival is read on from where the hand was at the last event; one
	# that shows nothing of that (a step the path does not cross near it)
	# leaves the frames nothing to read it beyond.
	if last >= hand[1].size() or not is_finite(hand[1][last]):
		return NAN
	var end: int = last + 1 - lone
	var from: int = end
	while (
		from > first
		and end - from < PixelEdges.PACE_EVENTS
		and at[end - 1] - at[from - 1] <= PixelEdges.PACE_SPAN
	):
		from -= 1
	var known: Array[PackedFloat64Array] = PixelEdges.leaving(
		hand, at, values, from, end, end - from, INF, windows[2]
	)
	if known[0].size() < MIN_KNOWN:
		return NAN
	var pace: PackedFloat64Array = PaceLine.fit_weighted(known[0], known[1], known[4])
	if not is_finite(pace[0]):
		return NAN
	# A burst whose pixels' middles the hand passed a report apart at that
	# pace came where they happened (its window held a rest after them).
	if lone > 1 and pace[1] * (values[last] - values[end]) <= REPORT_GAP * period * (lone - 1):
		return NAN
	# The frames bound the pace too: a fitted pace steeper or shallower
	# than the hand's, through events placed within their windows, would
	# read the arrival off by as much over the way still to go.
	var weight: float = 0.0
	var sum: float = 0.0
	for step: int in range(-PACE_STEPS, PACE_STEPS + 1):
		var room: PackedFloat64Array = _arrival_room(
			pace[1] * (1.0 + PACE_RANGE * step / PACE_STEPS),
			at,
			values,
			first,
			last,
			period,
			hand,
			windows
		)
		if room[0] <= room[1]:
			weight += room[1] - room[0]
			sum += (room[1] - room[0]) * (room[0] + room[1]) / 2.0
	if weight > 0.0:
		return sum / weight
	return pace[0] + pace[1] * values[last]


# [earliest, latest] a hand going at pace (s of time per s of source) can
# have arrived at the source time of event last (of at, values), where the
# hand was at each event within PixelEdges.PACE_SPAN of last (hand, by index
# of at) in its burst's window (windows, as EventLog.burst_windows gives
# them): after the window's start less a report (it crossed into its pixel
# within the report before its event), by its burst's arrival.
static func _arrival_room(
	pace: float,
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	last: int,
	period: float,
	hand: Array[PackedFloat64Array],
	windows: Array[PackedFloat64Array]
) -> PackedFloat64Array:
	var lo: float = -INF
	var hi: float = INF
	for k: int in range(last, first - 1, -1):
		if at[last] - at[k] > PixelEdges.PACE_SPAN or k >= hand[1].size():
			break
		if is_finite(hand[1][k]) and is_finite(windows[1][k]):
			var still_to_go: float = pace * (values[last] - hand[1][k])
			# A step of several pixels is where the hand was at its event.
			var crossed: float = 0.0 if hand[0][k] == at[k] else period
			lo = maxf(lo, windows[0][k] - crossed + still_to_go)
			hi = minf(hi, windows[1][k] + still_to_go)
	return PackedFloat64Array([lo, hi])


# How many events up to last (of at, from first on) came in the burst of
# event last (windows: as EventLog.burst_windows gives them); 0 where last
# has its own exact time.
static func _in_last_window(windows: Array[PackedFloat64Array], first: int, last: int) -> int:
	if windows.size() != 3 or last >= windows[1].size() or not is_finite(windows[1][last]):
		return 0
	var k: int = last - 1
	while k >= first and windows[1][k] == windows[1][last]:
		k -= 1
	return last - k


## The first of the events before last (of at, from first on) whose pace an
## arrival at last is read from: up to DEPARTURE_EVENTS of them within
## DEPARTURE_SPAN of the one before last.
static func pace_from(at: PackedFloat64Array, first: int, last: int) -> int:
	var from: int = maxi(first, last - DEPARTURE_EVENTS)
	while from < last - 1 and at[last - 1] - at[from] > DEPARTURE_SPAN:
		from += 1
	return from


## True when the points from to last (included) are each at a pixel none of
## the others is at (a shaking hand goes back to pixels it was on).
static func visits_once(positions: PackedVector2Array, from: int, last: int) -> bool:
	for i: int in range(from, last + 1):
		for k: int in range(i + 1, last + 1):
			if positions[i] == positions[k]:
				return false
	return true


# The times of events from to before to (of at), each moved to where the
# hand was at its pixel's middle: half way between when it entered the
# pixel (its event, up to a report late) and when it left it (the next
# event, before stop, a report earlier than that).
static func _at_pixel_middles(
	at: PackedFloat64Array, from: int, to: int, stop: int, period: float
) -> PackedFloat64Array:
	var passed: PackedFloat64Array = at.slice(from, to)
	for k: int in range(from, to):
		if k + 1 < stop:
			passed[k - from] += maxf(0.0, at[k + 1] - at[k] - period) / 2.0
	return passed
