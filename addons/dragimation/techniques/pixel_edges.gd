extends RefCounted
## Where a slow hand was on a pointer that reports whole pixels, read from
## where its path crosses the pixels' edges. Such a pointer reports a pixel
## at its first report after the hand crossed into it: a hand that steps one
## pixel at a time has only just crossed the edge between the two pixels
## (within the report before the event), not reached the pixel's middle,
## which on a slow start (an ease out of rest) it reaches a long time later.
## Where the path crosses that edge is the source time the hand was at half
## a report before the event, on either axis (a slanted path steps on x and
## y in turn, each pixel's middle passed at a different time than its
## events show). A hand that steps several pixels a report is anywhere in
## its pixel: its event stays as it is.

## How far (pixels along the path) from where an event's source time puts
## the feature the path's crossing of the edge it stepped over is looked
## for: the hand it reports is within a pixel of the path's point there,
## the edge half a pixel from the pixel's middle.
const NEAR: float = 3.0
## A set-off is read back along the line through at most this many events...
const HAND_EVENTS: int = 12
## ...within this many seconds of the first: each shows where the hand was
## to within half a report, not biased as the hand speeds up (a pixel's
## middle is), so the line is read through more of them than
## RestsAndStalls.set_off reads its events through, which averages their
## timing over a longer way while the pace the hand acts stays steady.
const HAND_SPAN: float = 0.3
## Where the first events after a set-off show only the frame they came in
## (RestsAndStalls.set_off), the pace is read through at most this many of
## the events after them...
const PACE_EVENTS: int = 20
## ...within this many seconds of the first: the line is extrapolated back
## over a slow frame, which its slope decides, so it is read over longer.
const PACE_SPAN: float = 0.5

var _times: PackedFloat64Array = PackedFloat64Array()
var _points: PackedVector2Array = PackedVector2Array()


## Sets the path the hand follows: source times and the screen point at each.
func setup(times: PackedFloat64Array, points: PackedVector2Array) -> void:
	_times = times
	_points = points


## For each of the events picked (indices into times and positions, whose
## source times are values, one per picked event): [times, sources] where
## the hand was, for the HAND_EVENTS + PACE_EVENTS from each of starts on (by index of
## picked: where the hand set off; NAN elsewhere). An event a step of one
## pixel on an axis from the report before it crossed that pixel's edge
## within that report: half a report (period) before its own time, at the
## source time where the path crosses the edge near the event's (the mean
## of the two where it stepped on both axes). One that stepped further
## stays at its own time and source; one that did not move, or whose edges
## the path does not cross near it, is NAN (it shows nothing of where the
## hand was).
func hand_at(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	picked: PackedInt32Array,
	values: PackedFloat64Array,
	starts: PackedInt32Array,
	period: float
) -> Array[PackedFloat64Array]:
	var at: PackedFloat64Array = _unknown(picked.size())
	var sources: PackedFloat64Array = _unknown(picked.size())
	for start: int in starts:
		for n: int in range(maxi(start, 0), mini(start + HAND_EVENTS + PACE_EVENTS, picked.size())):
			var read: PackedFloat64Array = _where(times, positions, picked[n], values[n], period)
			at[n] = read[0]
			sources[n] = read[1]
	return [at, sources]


## As [method hand_at], for the events up to last (by index of picked:
## where the hand arrived) within PACE_SPAN of it, NAN elsewhere.
func hand_before(
	times: PackedFloat64Array,
	positions: PackedVector2Array,
	picked: PackedInt32Array,
	values: PackedFloat64Array,
	last: int,
	period: float
) -> Array[PackedFloat64Array]:
	var at: PackedFloat64Array = _unknown(picked.size())
	var sources: PackedFloat64Array = _unknown(picked.size())
	var n: int = last
	while n >= 0 and times[picked[last]] - times[picked[n]] <= PACE_SPAN:
		var read: PackedFloat64Array = _where(times, positions, picked[n], values[n], period)
		at[n] = read[0]
		sources[n] = read[1]
		n -= 1
	return [at, sources]


# [time, source] where the hand was at event i (of times, positions),
# whose source time is value, as [method hand_at] reads it (doubles: the
# time is the clock's, which a Vector2's single precision rounds by a
# millisecond at 10^4 s).
func _where(
	times: PackedFloat64Array, positions: PackedVector2Array, i: int, value: float, period: float
) -> PackedFloat64Array:
	var step: Vector2 = positions[i] - positions[i - 1] if i > 0 else Vector2.ZERO
	if absf(step.x) > 1.0 or absf(step.y) > 1.0:
		return PackedFloat64Array([times[i], value])
	var crossed: float = 0.0
	var count: int = 0
	for axis: int in 2:
		if step[axis] == 0.0:
			continue
		var edge: float = positions[i][axis] - step[axis] / 2.0
		var s: float = _crossing(axis, edge, signf(step[axis]), value)
		if is_finite(s):
			crossed += s
			count += 1
	if count == 0:
		return PackedFloat64Array([NAN, NAN])
	return PackedFloat64Array([times[i] - 0.5 * period, crossed / count])


# The source time nearest near where the path crosses edge along axis (0 x,
# 1 y) going in direction (1 rising, -1 falling), within NEAR pixels along
# the path of its point at near; NAN when it does not cross it there.
func _crossing(axis: int, edge: float, direction: float, near: float) -> float:
	if _times.size() < 2:
		return NAN
	var middle: int = clampi(_times.bsearch(near), 1, _times.size() - 1)
	var best: float = NAN
	for way: int in [-1, 1]:
		var i: int = middle - 1 if way < 0 else middle
		var along: float = 0.0
		while i >= 0 and i + 1 < _times.size() and along <= NEAR:
			var a: float = (_points[i][axis] - edge) * direction
			var b: float = (_points[i + 1][axis] - edge) * direction
			if a < 0.0 and b >= 0.0:
				var s: float = lerpf(_times[i], _times[i + 1], -a / (b - a))
				if is_nan(best) or absf(s - near) < absf(best - near):
					best = s
				break
			along += _points[i].distance_to(_points[i + 1])
			i += way
	return best


## Where the hand was at events first up to before end (hand, as [method
## hand_at] gives it, by index of at and values: the events' times and
## sources), the pace a set-off is read back along: [times, sources] of up
## to events of them within span seconds of the first, those that show
## where the hand was, then [times, sources] of the same events as they
## came (each at its own time and its pixel's middle), then their spacing
## (how closely each one's time is known, by index as at; empty when
## spacing is).
static func leaving(
	hand: Array[PackedFloat64Array],
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	first: int,
	end: int,
	events: int = HAND_EVENTS,
	span: float = HAND_SPAN,
	spacing: PackedFloat64Array = PackedFloat64Array()
) -> Array[PackedFloat64Array]:
	var last: int = mini(mini(end, hand[0].size()), first + events)
	while last > first + 1 and at[last - 1] - at[first] > span:
		last -= 1
	var out: Array[PackedFloat64Array] = [
		PackedFloat64Array(),
		PackedFloat64Array(),
		PackedFloat64Array(),
		PackedFloat64Array(),
		PackedFloat64Array()
	]
	for k: int in range(first, last):
		if is_finite(hand[0][k]) and is_finite(hand[1][k]):
			out[0].append(hand[0][k])
			out[1].append(hand[1][k])
			out[2].append(at[k])
			out[3].append(values[k])
			if k < spacing.size():
				out[4].append(spacing[k])
	return out


# n values not known yet (NAN).
static func _unknown(n: int) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	out.resize(n)
	out.fill(NAN)
	return out
