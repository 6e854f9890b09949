extends RefCounted
## The time map a drag or a scrub acted, built from its recorded events: the
## clock starts when the feature left the press point; a rest (a gap with no
## events) becomes a hold, the stretch before it ending at the arrival and the
## motion after it starting at the departure (at a still stretch of the path,
## the stretch gets the time rested); a rest with Shift held is a held pose;
## across a stalled frame the pointer went on at its usual speed. A noisy
## pointer's events are read at the hand's rate (HAND_PERIOD), not the
## pointer's, its rests, set-offs, arrivals, stalls, cusps, a loop's seam
## and its release as they are.

const EventLog := preload("res://addons/dragimation/techniques/event_log.gd")
const PathCusps := preload("res://addons/dragimation/techniques/path_cusps.gd")
const PixelEdges := preload("res://addons/dragimation/techniques/pixel_edges.gd")
const PointerNoise := preload("res://addons/dragimation/techniques/pointer_noise.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
const ShiftSpans := preload("res://addons/dragimation/techniques/shift_spans.gd")
const StillStretches := preload("res://addons/dragimation/techniques/still_stretches.gd")
const WholePixels := preload("res://addons/dragimation/techniques/whole_pixels.gd")

## The wall time (s) over which a hand's timing is one sample: it does not
## change within a few milliseconds, so the events a noisy pointer sends
## within it are one reading of the hand, whatever the pointer's rate.
const HAND_PERIOD: float = 1.0 / 120.0

## The map (empty when nothing after the press counts).
var map: DragimationTimeMap = DragimationTimeMap.new()
## The source times at which the map holds a pose for a pause with Shift held.
var held_poses: PackedFloat64Array = PackedFloat64Array()
## Where a looping clip's seam is among the events' sources (they run on
## past it, loop_seam.gd): the clip's length; 0 when it does not loop.
var seam: float = 0.0
## How far the events' sources strayed from the fit (s of source,
## PointerNoise.spread; 0 without the fit): the pointer's noise
## (pointer_noise.gd).
var noise: float = 0.0
## Where the path the pointer follows crosses the pixels' edges (a drag's;
## null: none, as along a scrub's bar, where the source is linear in x): on
## a whole-pixel pointer the hand's set-offs are read from where it was when
## it crossed them.
var edges: PixelEdges = null


## Builds the map of events. monotone: fit the sources with the closest
## non-decreasing sequence (least squares) instead of taking them as they
## are, so noise neither ratchets the timing forward nor is lost. shift: when
## Shift was held; still: where the path stands still; cusps: where it turns
## sharply (path_cusps.gd), each crossed timed from the events either side.
func build(
	events: EventLog,
	shift: ShiftSpans,
	still: StillStretches,
	monotone: bool,
	cusps: PackedFloat64Array = PackedFloat64Array()
) -> void:
	map.clear()
	held_poses = PackedFloat64Array()
	var period: float = events.period()
	var times: PackedFloat64Array = events.times()
	var positions: PackedVector2Array = events.positions()
	var picked: PackedInt32Array = events.counted()
	if picked.is_empty():
		return
	var values: PackedFloat64Array = PackedFloat64Array()
	for i: int in picked:
		values.append(events.source(i))
	var at: PackedFloat64Array = PackedFloat64Array()
	for i: int in picked:
		at.append(times[i])
	noise = 0.0
	if monotone:
		var fitted: PackedFloat64Array = map.fit_non_decreasing(values, at)
		noise = PointerNoise.spread(values, fitted)
		# Where a fit of the whole performance made the sources, what the
		# events showed strays from it by the pointer's noise, however
		# non-decreasing the fit already was.
		var shown: PackedFloat64Array = events.shown()
		if not shown.is_empty():
			var strayed: PackedFloat64Array = PackedFloat64Array()
			for i: int in picked:
				strayed.append(shown[i])
			noise = maxf(noise, PointerNoise.jitter(strayed, fitted))
		values = fitted
	var loose: Array[bool] = []
	var all_loose: Array[bool] = events.loose()
	var where: PackedVector2Array = PackedVector2Array()
	for i: int in picked:
		loose.append(all_loose[i])
		where.append(positions[i])
	var speed: Vector2 = RestsAndStalls.typical_motion(times, positions, picked, period)
	var gaps: Array[int] = RestsAndStalls.gaps(times, positions, picked, period, speed)
	var steady: Array[bool] = []
	for gap: int in gaps:
		steady.append(gap == RestsAndStalls.Gap.STEADY)
	# The cusps, the arrivals and the departures read from the pace undo what
	# a whole-pixel pointer hides (path_cusps.gd, RestsAndStalls.arrival and
	# set_off); finer positions show the hand where it was.
	var whole: bool = WholePixels.are_whole(positions)
	var crossings: PackedFloat64Array = PackedFloat64Array()
	if whole:
		crossings = PathCusps.time_crossings(cusps, at, values, steady)
	var next_crossing: int = 0
	var hand: Array[PackedFloat64Array] = []
	# The window each event's burst came in (EventLog.burst_windows), by
	# index of picked: a slow hand's first events after a slow frame show
	# only that.
	var windows: Array[PackedFloat64Array] = []
	if whole and edges != null:
		# Where the hand sets off: at the first event and after each rest.
		var starts: PackedInt32Array = PackedInt32Array([0])
		for n: int in range(1, gaps.size()):
			if gaps[n] == RestsAndStalls.Gap.REST:
				starts.append(n)
		hand = edges.hand_at(times, positions, picked, values, starts, period)
		var all_windows: Array[PackedFloat64Array] = events.burst_windows()
		windows = [PackedFloat64Array(), PackedFloat64Array(), PackedFloat64Array()]
		for i: int in picked:
			for w: int in windows.size():
				windows[w].append(all_windows[w][i])
	# Where the hand was at the events before the release.
	var arriving: Array[PackedFloat64Array] = []
	if whole and edges != null:
		arriving = edges.hand_before(times, positions, picked, values, picked.size() - 1, period)
	var start: float = events.source(0)
	# Not before the press.
	var earliest: float = times[0]
	var left: float = RestsAndStalls.departure(times, positions, picked[0], period, speed)
	if whole:
		var moving: float = RestsAndStalls.moving_since(times, picked[0], period)
		# Reports at the press pixel that show the hand moving bound its
		# set-off to the report before the first of them; where the hand
		# was at its pixels' edges is known no closer than a report either,
		# so that bound stands as the events' own pace reads it.
		var leaving: Array[PackedFloat64Array] = []
		if is_nan(moving):
			leaving = hand
		left = _set_off(
			start, at, values, 0, gaps, earliest, period, loose, moving, leaving, windows
		)
		if is_finite(moving) and not hand.is_empty():
			# Within its pixel a short rest's tremor looks like a slow start;
			# where the first pixels away read back to a set-off a rest's
			# length after the first of those reports, and further than the
			# first one's frame leaves it open, the hand rested there.
			var open: float = RestsAndStalls.REST_SECONDS
			if is_finite(windows[1][0]):
				open = maxf(open, windows[1][0] - windows[0][0])
			var unbound: float = _set_off(
				start, at, values, 0, gaps, earliest, period, loose, NAN, hand, windows
			)
			if unbound > moving + open:
				left = unbound
	# Which of the map's tuples are the performance's structure (its start,
	# holds, set-offs, arrivals, stalls and cusps), kept when the others
	# are read at the hand's rate.
	var fixed: Array[bool] = []
	if map.add(start, left) == OK:
		fixed.append(true)
	var previous: float = start
	# When the map's last tuple plays: the arrival at a rest that follows.
	var arrived: float = left
	# The first event since the hand last set off.
	var moving_since: int = 0
	for n: int in picked.size():
		var s: float = maxf(values[n], previous)
		var t: float = times[picked[n]]
		var before: float = times[picked[n - 1]] if n > 0 else t
		if gaps[n] != RestsAndStalls.Gap.STEADY:
			moving_since = n
		var stops: bool = n + 1 == picked.size() or gaps[n + 1] == RestsAndStalls.Gap.REST
		if stops and n > moving_since and whole:
			# At the release nothing follows that the hand must arrive before.
			if n + 1 == picked.size():
				t = RestsAndStalls.arrival(
					at, values, moving_since, n, period, where, arriving, windows
				)
			else:
				t = RestsAndStalls.arrival(at, values, moving_since, n)
		if n + 1 < picked.size() and gaps[n + 1] == RestsAndStalls.Gap.REST:
			if not shift.during(t, times[picked[n + 1]]):
				s = still.arrival_at(s, previous)
		if gaps[n] == RestsAndStalls.Gap.REST:
			# A rest: held from the arrival until the hand set off again.
			var held: float = previous
			if shift.during(before, t):
				held_poses.append(previous)
			else:
				held = still.departure_from(previous)
			var resumed: float = t - 0.5 * period
			if whole:
				resumed = _set_off(
					held, at, values, n, gaps, before, period, loose, NAN, hand, windows
				)
			if resumed <= arrived:
				# A set-off read no later than the arrival is the pace after the
				# rest misread (too steep or too shaky to read back): the hand
				# set off as the pointer shows, half a report before it.
				resumed = t - 0.5 * period
			if map.add(held, resumed) == OK:
				# Both ends of the hold: the tuple it holds from may be an
				# event's that did not stop (its own add was refused).
				_fix_last(fixed)
				fixed.append(true)
				arrived = resumed
			s = maxf(s, held)
		elif gaps[n] == RestsAndStalls.Gap.STALL and speed.y > 0.0:
			# The pointer went on while the program did not listen (a stalled
			# frame): it set off as long before as the way it went takes at
			# its usual speed.
			var moved: float = positions[picked[n]].distance_to(positions[picked[n - 1]])
			var went: float = maxf(before, t - moved / speed.y)
			if map.add(previous, went) == OK:
				_fix_last(fixed)
				fixed.append(true)
				arrived = went
		while next_crossing < crossings.size() and crossings[next_crossing] <= s:
			var cusp: float = crossings[next_crossing]
			var crossed: float = crossings[next_crossing + 1]
			if (
				cusp > previous
				and crossed > before
				and crossed < t
				and map.add(cusp, crossed) == OK
			):
				fixed.append(true)
				arrived = crossed
			next_crossing += 2
		# Two events with one time carry no timing; the map keeps the first,
		# and what follows goes on from it (a rest holds a source time the
		# map has, an arrival timed at the event before it not).
		if map.add(s, t) == OK:
			fixed.append(stops)
			previous = s
			arrived = t
	# The release is the map's last tuple, whichever add made it: its own
	# event's may have been refused (timed no later than the one before).
	_fix_last(fixed)
	if seam > 0.0:
		_fix_seam(map.get_source(), fixed, seam)
	if noise > 0.0:
		map = _at_hand_rate(map, fixed)


# When the hand set off from held before event first (of at, values), read
# from the events up to the next rest or stall (gaps); loose: which of them
# are timed only loosely; moving: when the reports showed it moving before
# event first (RestsAndStalls.moving_since; NAN: they do not); hand: where
# the hand was at each event (pixel_edges.gd; empty: where at and values put
# it); windows: the window each one's burst came in (EventLog.burst_windows,
# by index of at; empty: not known).
static func _set_off(
	held: float,
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	gaps: Array[int],
	earliest: float,
	period: float,
	loose: Array[bool],
	moving: float = NAN,
	hand: Array[PackedFloat64Array] = [],
	windows: Array[PackedFloat64Array] = []
) -> float:
	var end: int = first + 1
	while end < gaps.size() and gaps[end] == RestsAndStalls.Gap.STEADY:
		end += 1
	return RestsAndStalls.set_off(
		held, at, values, first, end, earliest, period, loose, moving, true, hand, windows
	)


# The tuple added last (if any) is fixed: the start of what was added after it.
static func _fix_last(fixed: Array[bool]) -> void:
	if not fixed.is_empty():
		fixed[-1] = true


# The tuples either side of where source passes seam are fixed: the wrapped
# map plays from when the hand crossed it, timed between those two.
static func _fix_seam(source: PackedFloat64Array, fixed: Array[bool], seam: float) -> void:
	for i: int in range(1, source.size()):
		if source[i - 1] <= seam and source[i] > seam:
			fixed[i - 1] = true
			fixed[i] = true
			return


# map (not finalized) read at the hand's rate: each run of its tuples that
# are not fixed and fall in one HAND_PERIOD of wall time (playback) becomes
# one tuple, their mean source and mean time; the fixed ones stay as they
# are. A mean lies between the run's first and last tuples (kept there
# against rounding, taken from the first so a clock far from zero keeps its
# digits), so the map stays in order and every hold stays where it was.
static func _at_hand_rate(map: DragimationTimeMap, fixed: Array[bool]) -> DragimationTimeMap:
	var source: PackedFloat64Array = map.get_source()
	var playback: PackedFloat64Array = map.get_playback()
	var out: DragimationTimeMap = DragimationTimeMap.new()
	var i: int = 0
	while i < source.size():
		var first: int = i
		i += 1
		if not fixed[first]:
			var bin: float = floorf((playback[first] - playback[0]) / HAND_PERIOD)
			while (
				i < source.size()
				and not fixed[i]
				and floorf((playback[i] - playback[0]) / HAND_PERIOD) == bin
			):
				i += 1
		var s: float = 0.0
		var t: float = 0.0
		for k: int in range(first, i):
			s += source[k] - source[first]
			t += playback[k] - playback[first]
		var count: int = i - first
		out.add(
			clampf(source[first] + s / count, source[first], source[i - 1]),
			clampf(playback[first] + t / count, playback[first], playback[i - 1])
		)
	return out
