extends RefCounted
## The cusps of a path on screen: where it turns sharply (a bounce, a key
## the feature turns at). Near a cusp a whole-pixel cursor lies as near the
## way in as the way out, so which side an event near it projects to is a
## toss-up, and the key at the cusp would be timed by that toss-up. A drag
## times each cusp from the events on either side of it instead.

## A turn sharper than this (radians) over TURN_PIXELS either side is a cusp.
const TURN: float = PI / 3.0
## How far along the path (px) either side the turn is measured over.
const TURN_PIXELS: float = 3.0
const PaceLine := preload("res://addons/dragimation/techniques/pace_line.gd")
## Events this near (px along the path) a cusp are timed from those beyond.
const REACH_PIXELS: float = 1.5
## The pace either side of a cusp is read from at most this many events.
const SIDE_EVENTS: int = 4


## The cusps of the path (source times, screen points): three source times
## each, flat and in order (the cusp's, and the first and last within
## REACH_PIXELS of it along the path).
static func find(times: PackedFloat64Array, points: PackedVector2Array) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var n: int = mini(times.size(), points.size())
	if n < 3:
		return out
	var arcs: PackedFloat64Array = PackedFloat64Array([0.0])
	for i: int in range(1, n):
		arcs.append(arcs[i - 1] + points[i].distance_to(points[i - 1]))
	var turns: PackedFloat64Array = PackedFloat64Array()
	turns.resize(n)
	for i: int in n:
		if arcs[i] < TURN_PIXELS or arcs[n - 1] - arcs[i] < TURN_PIXELS:
			continue
		var back: Vector2 = points[i] - _point_at(arcs, points, arcs[i] - TURN_PIXELS)
		var ahead: Vector2 = _point_at(arcs, points, arcs[i] + TURN_PIXELS) - points[i]
		if back.length() > 0.0 and ahead.length() > 0.0:
			turns[i] = absf(back.angle_to(ahead))
	var i: int = 0
	while i < n:
		if turns[i] <= TURN:
			i += 1
			continue
		# The sharpest sample of this run of turning ones.
		var best: int = i
		while i < n and turns[i] > TURN:
			if turns[i] > turns[best]:
				best = i
			i += 1
		out.append_array(
			[
				times[best],
				_time_at(arcs, times, arcs[best] - REACH_PIXELS),
				_time_at(arcs, times, arcs[best] + REACH_PIXELS)
			]
		)
	return out


## Times the cusps (find()'s) a performance passed. at, values: each counted
## event's time and source time (values non-decreasing); steady: false where
## the interval before an event was a rest or a stall. Each cusp crossed in
## steady motion is timed where the lines through the events on either side
## of it (outside its reach) meet it, and the events within its reach move
## onto those lines (each on the side its time puts it). Changes values;
## returns each cusp's source time and time, flat and in order.
static func time_crossings(
	cusps: PackedFloat64Array,
	at: PackedFloat64Array,
	values: PackedFloat64Array,
	steady: Array[bool]
) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var n: int = values.size()
	for c: int in range(0, cusps.size(), 3):
		var cusp: float = cusps[c]
		# The events before, within and after the cusp's reach.
		var lo: int = values.bsearch(cusps[c + 1], false)  # first beyond the way in
		var hi: int = values.bsearch(cusps[c + 2])  # first on the way out
		if lo < 1 or hi >= n:
			continue
		var first: int = maxi(0, lo - SIDE_EVENTS)
		var last: int = mini(n, hi + SIDE_EVENTS)
		var through: bool = true
		for k: int in range(first + 1, last):
			through = through and steady[k]
		if not through:
			continue
		var before: PackedFloat64Array = PaceLine.fit(at, values, first, lo)
		var after: PackedFloat64Array = PaceLine.fit(at, values, hi, last)
		var guesses: PackedFloat64Array = PackedFloat64Array()
		if is_finite(before[0]):
			guesses.append(before[0] + before[1] * cusp)
		if is_finite(after[0]):
			guesses.append(after[0] + after[1] * cusp)
		if guesses.is_empty():
			continue
		var t: float = clampf((guesses[0] + guesses[-1]) / 2.0, at[lo - 1], at[hi])
		for k: int in range(lo, hi):
			var line: PackedFloat64Array = before if at[k] < t else after
			if is_finite(line[0]) and line[1] > 0.0:
				var s: float = (at[k] - line[0]) / line[1]
				values[k] = minf(s, cusp) if at[k] < t else maxf(s, cusp)
			else:
				values[k] = cusp
		out.append_array([cusp, t])
	return out


static func _point_at(arcs: PackedFloat64Array, points: PackedVector2Array, arc: float) -> Vector2:
	var i: int = clampi(arcs.bsearch(arc), 1, arcs.size() - 1)
	var span: float = arcs[i] - arcs[i - 1]
	var u: float = clampf((arc - arcs[i - 1]) / span, 0.0, 1.0) if span > 0.0 else 1.0
	return points[i - 1].lerp(points[i], u)


static func _time_at(arcs: PackedFloat64Array, times: PackedFloat64Array, arc: float) -> float:
	var i: int = clampi(arcs.bsearch(arc), 1, arcs.size() - 1)
	var span: float = arcs[i] - arcs[i - 1]
	var u: float = clampf((arc - arcs[i - 1]) / span, 0.0, 1.0) if span > 0.0 else 1.0
	return lerpf(times[i - 1], times[i], u)
