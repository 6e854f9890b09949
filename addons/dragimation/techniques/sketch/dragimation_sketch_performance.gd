class_name DragimationSketchPerformance
extends DragimationPerformance
## One Sketching performance (Terra & Metoyer, paper 4.1): a stroke drawn at
## the pace the animator wants, matched to the feature's screen-space motion
## path by salient points (local minima and maxima in x and y). The match can
## be fixed by hand (add, remove, move salient points on either curve) before
## [method finish] turns it into the same time map as Dragimation.
## [codeblock]
## var sketch := DragimationSketchPerformance.new()
## sketch.setup(times, screen_points)   # the path as the camera sees it
## sketch.begin(pen, now)               # anywhere on screen
## sketch.motion(pen, now)              # (x, y, t) recorded
## sketch.end_stroke()                  # salient points found on both curves
## if sketch.is_matched():              # same count: the path shows green
##     var time_map := sketch.finish(0.0, animation.length)
## [/codeblock]

## Which curve a salient point belongs to.
enum Which { PATH, STROKE }

## Prominence in pixels an extremum needs to be salient: the curve must come
## back at least this far along x (or y) on both sides before it turns again.
## Larger ignores more pen jitter; smaller finds gentler bends.
var threshold: float = 10.0
## How near the path (px) a stroke must begin and end to re-act only the
## part of the path between (the editor gives proximity_radius_px); within
## as far along the path from the path's start or end, it begins or ends
## there. A stroke drawn away from the path times the whole path.
var part_reach: float = 24.0
## The part of the path the stroke times (read only): its first and last
## source time, the path's own ends unless the stroke re-acts a part.
var part: Vector2:
	get:
		if _path_times.is_empty():
			return Vector2.ZERO
		return Vector2(_path_times[_part.x], _path_times[_part.y])

var _matcher: DragimationSketchMatcher = DragimationSketchMatcher.new()
var _path_times: PackedFloat64Array = PackedFloat64Array()
var _path_points: PackedVector2Array = PackedVector2Array()
var _stroke_times: PackedFloat64Array = PackedFloat64Array()
var _stroke_points: PackedVector2Array = PackedVector2Array()
var _salient: Array[PackedInt32Array] = [PackedInt32Array(), PackedInt32Array()]
var _drawing: bool = false
# The event each stroke point came from (its index in the event timing).
var _stroke_events: PackedInt32Array = PackedInt32Array()
# Re-acting a part: every salient point of the path, the path's arc length
# at each sample, and the first and last sample the stroke times.
var _path_salient_all: PackedInt32Array = PackedInt32Array()
var _path_arcs: PackedFloat64Array = PackedFloat64Array()
var _part: Vector2i = Vector2i(0, 0)


## Sets the motion path (source times and where the feature is on screen at
## each) and finds its salient points. Drops any stroke.
func setup(times: PackedFloat64Array, screen_points: PackedVector2Array) -> bool:
	cancel()
	if times.size() != screen_points.size() or times.size() < 2:
		_fail(ERR_INVALID_PARAMETER, "The motion path needs at least two points, each with a time.")
		return false
	if not (is_finite(threshold) and threshold >= 0.0):
		# The matcher would find no salient point and say nothing of why.
		_fail(ERR_INVALID_PARAMETER, "threshold must be a finite number >= 0, not %s" % threshold)
		return false
	_path_times = times
	_path_points = screen_points
	_measure_path()
	_path_salient_all = _matcher.find_salient_points(screen_points, threshold)
	_whole_path()
	_still = _find_still(times, screen_points, STILL_PIXELS, STILL_REACH)
	_succeed()
	return true


## Moves the path on screen (the view changed) keeping its salient points
## and the stroke: the samples are the same, only where they show moved.
func reproject(screen_points: PackedVector2Array) -> bool:
	if screen_points.size() != _path_points.size():
		_fail(ERR_INVALID_PARAMETER, "The motion path changed; draw the stroke again.")
		return false
	_path_points = screen_points
	_measure_path()
	_succeed()
	return true


## Starts a stroke at pen position (anywhere); pen_time is the wall clock in
## seconds, burst the frame the event arrived in (-1: its time is exact).
## The stroke's clock starts when the pen first moves.
func begin(pen: Vector2, pen_time: float, burst: int = -1) -> bool:
	if _path_points.size() < 2:
		_fail(ERR_UNCONFIGURED, "There is no motion path to sketch.")
		return false
	if not (is_finite(pen.x) and is_finite(pen.y) and is_finite(pen_time)):
		_fail(ERR_INVALID_PARAMETER, "The pen position or time is not a finite number.")
		return false
	_stroke_points = PackedVector2Array([pen])
	_stroke_times = PackedFloat64Array([pen_time])
	_stroke_events = PackedInt32Array([0])
	_salient[Which.STROKE] = PackedInt32Array()
	_record_press(0.0, pen_time, burst, pen)
	_drawing = true
	_active = true
	_succeed()
	return true


## Records one pen sample (x, y, t) of the stroke.
func motion(pen: Vector2, pen_time: float, burst: int = -1) -> void:
	if not _drawing or not (is_finite(pen.x) and is_finite(pen.y) and is_finite(pen_time)):
		return
	var last: int = _stroke_points.size() - 1
	# Every event counts for when the events of its frame happened...
	_record(0.0, pen_time, burst, pen)
	# ...but a repeated position or a clock going back carries no pace.
	if pen_time < _stroke_times[last] or pen == _stroke_points[last]:
		return
	_stroke_points.append(pen)
	_stroke_times.append(pen_time)
	_stroke_events.append(_timing.size() - 1)


## Lifts the pen: finds the stroke's salient points. False (see [method
## failure]) when the stroke is too short to time anything; the stroke is
## then dropped.
func end_stroke() -> bool:
	if not _drawing:
		_fail(ERR_UNCONFIGURED, "No stroke was being drawn.")
		return false
	_drawing = false
	_release_input()
	_time_stroke()
	if _stroke_points.size() < 2 or _stroke_times[-1] <= _stroke_times[0]:
		cancel()
		_fail(ERR_INVALID_DATA, "The stroke was too short to time anything.")
		return false
	_salient[Which.STROKE] = _centred(_matcher.find_salient_points(_stroke_points, threshold))
	_choose_part()
	_succeed()
	return true


## Finds the salient points of both curves again with the current
## threshold, dropping manual edits.
func detect() -> void:
	_path_salient_all = _matcher.find_salient_points(_path_points, threshold)
	_whole_path()
	if has_stroke():
		_salient[Which.STROKE] = _centred(_matcher.find_salient_points(_stroke_points, threshold))
		_choose_part()


## True while the pen is down.
func is_drawing() -> bool:
	return _drawing


## True when a finished stroke waits to be applied or edited.
func has_stroke() -> bool:
	return _active and not _drawing


## True when the stroke is finished and both curves have as many salient
## points: the match is usable and the path shows green.
func is_matched() -> bool:
	return has_stroke() and mismatch() == 0


## Stroke's salient points minus the path's (0 when they match).
func mismatch() -> int:
	return _salient[Which.STROKE].size() - _salient[Which.PATH].size()


## The salient points of curve, as indices into its points.
func get_salient(curve: Which) -> PackedInt32Array:
	return _salient[curve]


## The points of curve on screen.
func get_points(curve: Which) -> PackedVector2Array:
	return _path_points if curve == Which.PATH else _stroke_points


## The salient point of curve within radius of position: its number in
## get_salient(curve), or -1.
func salient_near(curve: Which, position: Vector2, radius: float) -> int:
	var points: PackedVector2Array = get_points(curve)
	var best: int = -1
	var best_distance: float = radius
	for n: int in _salient[curve].size():
		var d: float = points[_salient[curve][n]].distance_to(position)
		if d <= best_distance:
			best = n
			best_distance = d
	return best


## The salient point within radius of position on either curve, the
## stroke's first: Vector2i(curve, its number), or Vector2i(-1, -1).
func salient_under(position: Vector2, radius: float) -> Vector2i:
	for curve: Which in [Which.STROKE, Which.PATH]:
		var n: int = salient_near(curve, position, radius)
		if n >= 0:
			return Vector2i(curve, n)
	return Vector2i(-1, -1)


## Adds a salient point at position on whichever curve passes within
## radius of it, the stroke first. True when one was added.
func add_salient_at(position: Vector2, radius: float) -> bool:
	for curve: Which in [Which.STROKE, Which.PATH]:
		if add_salient(curve, position, radius) >= 0:
			return true
	return false


## Adds a salient point on curve at its point nearest to position (within
## radius). Returns its number, or -1 when the curve is not that near, the
## point is an end of the curve, or it is already salient.
func add_salient(curve: Which, position: Vector2, radius: float) -> int:
	var ends: Vector2i = _ends(curve)
	var index: int = _nearest(get_points(curve), position, ends.x, ends.y)
	if index < 0 or get_points(curve)[index].distance_to(position) > radius:
		return -1
	var list: PackedInt32Array = _salient[curve]
	if index == ends.x or index == ends.y or list.has(index):
		return -1
	var at: int = list.bsearch(index)
	list.insert(at, index)
	_salient[curve] = list
	return at


## Removes salient point number n of curve. False when there is none.
func remove_salient(curve: Which, n: int) -> bool:
	if n < 0 or n >= _salient[curve].size():
		return false
	_salient[curve].remove_at(n)
	return true


## Moves salient point number n of curve to the curve's point nearest to
## position, kept between its neighbours so the order along the curve holds.
func move_salient(curve: Which, n: int, position: Vector2) -> bool:
	var list: PackedInt32Array = _salient[curve]
	if n < 0 or n >= list.size():
		return false
	var ends: Vector2i = _ends(curve)
	var lo: int = (list[n - 1] + 1) if n > 0 else ends.x + 1
	var hi: int = (list[n + 1] - 1) if n + 1 < list.size() else ends.y - 1
	var index: int = _nearest(get_points(curve), position, lo, hi)
	if index < 0:
		return false
	list[n] = index
	_salient[curve] = list
	return true


## Matches the stroke to the path and returns the finalized time map over
## [t0, t1], or null (see [method failure]) when there is no stroke or the
## salient points do not match. The stroke is kept on failure, so it can be
## fixed.
func finish(t0: float, t1: float) -> DragimationTimeMap:
	if not has_stroke():
		_fail(ERR_UNCONFIGURED, "Draw a stroke first.")
		return null
	if mismatch() != 0:
		_fail(
			ERR_INVALID_DATA,
			(
				(
					"The path has %d salient points and the stroke %d: add or remove "
					+ "points until the path turns green."
				)
				% [_salient[Which.PATH].size(), _salient[Which.STROKE].size()]
			)
		)
		return null
	# Only the part of the path the stroke was drawn over (all of it, unless
	# the stroke began or ended on the path away from its ends).
	var part_salient: PackedInt32Array = _salient[Which.PATH].duplicate()
	for n: int in part_salient.size():
		part_salient[n] -= _part.x
	var part_times: PackedFloat64Array = _path_times.slice(_part.x, _part.y + 1)
	var playback: PackedFloat64Array = _matcher.match(
		part_times,
		_path_points.slice(_part.x, _part.y + 1),
		part_salient,
		_stroke_times,
		_stroke_points,
		_salient[Which.STROKE]
	)
	if playback.is_empty():
		_fail(ERR_INVALID_DATA, _matcher.get_error_message())
		return null
	_add_matched(part_times, playback)
	var map: DragimationTimeMap = _finish_map(
		t0, t1, "Draw a stroke first.", "The stroke gave no timing."
	)
	# The stroke is spent once it gave a map; on failure it stays to be fixed.
	if map != null:
		_drop_stroke()
	else:
		_active = true
	return map


## Drops the stroke; nothing is recorded.
func cancel() -> void:
	_drop_stroke()
	_time_map.clear()


func _drop_stroke() -> void:
	_active = false
	_drawing = false
	_release_input()
	_stroke_events = PackedInt32Array()
	_stroke_points = PackedVector2Array()
	_stroke_times = PackedFloat64Array()
	_salient[Which.STROKE] = PackedInt32Array()
	_whole_path()


# --- Re-acting a part of the path ---


# The whole path is timed, with all its salient points.
func _whole_path() -> void:
	_part = Vector2i(0, maxi(0, _path_points.size() - 1))
	_salient[Which.PATH] = _path_salient_all.duplicate()


# The first and last index a salient point of curve lies between.
func _ends(curve: Which) -> Vector2i:
	return _part if curve == Which.PATH else Vector2i(0, _stroke_points.size() - 1)


func _measure_path() -> void:
	_path_arcs = PackedFloat64Array([0.0])
	for i: int in range(1, _path_points.size()):
		_path_arcs.append(_path_arcs[i - 1] + _path_points[i].distance_to(_path_points[i - 1]))


# A stroke that begins and ends within part_reach of the path times only the
# part between: it starts at the path's point nearest the stroke's first one
# (where the path passes there more than once, the pass that fits best),
# takes the path's next salient points, as many as the stroke has, and ends
# at the path's point nearest the stroke's last one before the salient point
# after those. Of the candidates, the one whose ends and salient points lie
# nearest the stroke's wins; with none, the whole path is timed (as when the
# stroke is drawn away from it).
func _choose_part() -> void:
	_whole_path()
	var n: int = _path_points.size()
	if n < 2 or _stroke_points.size() < 2:
		return
	var first: Vector2 = _stroke_points[0]
	var last: Vector2 = _stroke_points[_stroke_points.size() - 1]
	var stroke_salient: PackedInt32Array = _salient[Which.STROKE]
	var m: int = stroke_salient.size()
	var best_fit: float = INF
	for start: int in _passes_near(first):
		var a: int = 0 if _path_arcs[start] <= part_reach else start
		var after: PackedInt32Array = PackedInt32Array()
		for k: int in _path_salient_all:
			if k > a:
				after.append(k)
		if after.size() < m:
			continue
		var lo: int = (after[m - 1] + 1) if m > 0 else a + 1
		var hi: int = (after[m] - 1) if after.size() > m else n - 1
		var b: int = _nearest(_path_points, last, lo, hi)
		if b < 0 or _path_points[b].distance_to(last) > part_reach:
			continue
		if _path_arcs[n - 1] - _path_arcs[b] <= part_reach:
			b = n - 1
		var fit: float = (
			first.distance_squared_to(_path_points[a]) + last.distance_squared_to(_path_points[b])
		)
		for j: int in m:
			fit += _stroke_points[stroke_salient[j]].distance_squared_to(_path_points[after[j]])
		if fit < best_fit:
			best_fit = fit
			_part = Vector2i(a, b)
			_salient[Which.PATH] = after.slice(0, m)


# For each pass of the path within part_reach of at, the sample nearest it.
func _passes_near(at: Vector2) -> PackedInt32Array:
	var found: PackedInt32Array = PackedInt32Array()
	var nearest: int = -1
	for i: int in _path_points.size():
		var d: float = _path_points[i].distance_to(at)
		if d <= part_reach:
			if nearest < 0 or d < _path_points[nearest].distance_to(at):
				nearest = i
		elif nearest >= 0:
			found.append(nearest)
			nearest = -1
	if nearest >= 0:
		found.append(nearest)
	return found


# --- end of re-acting a part ---


# The time map of the match (playback: the pen time of each path sample),
# with the stroke's rests: a rest at (or within STILL_REACH px of) a stretch
# the feature stands still in gives that stretch the time rested, by the
# drag's rule (the match alone spreads a rest over the stretch only when the
# pen rests right on its point); a rest with Shift held holds the pose there
# (a held pose); any other rest is as matched. Elsewhere the map is the match.
func _add_matched(path_times: PackedFloat64Array, playback: PackedFloat64Array) -> void:
	_time_map.clear()
	var holds: PackedFloat64Array = _rest_holds(path_times, playback)
	# The map's tuples: source times and pen times, both non-decreasing.
	var sources: PackedFloat64Array = PackedFloat64Array()
	var times: PackedFloat64Array = PackedFloat64Array()
	var k: int = 0
	for j: int in playback.size() + 1:
		while k < holds.size() and (j == playback.size() or playback[j] >= holds[k]):
			# The samples of the still stretch arrived at before the rest are its.
			while not sources.is_empty() and sources[-1] > holds[k + 2]:
				sources.resize(sources.size() - 1)
				times.resize(times.size() - 1)
			_append_rising(sources, times, holds[k + 2], holds[k])
			_append_rising(sources, times, holds[k + 3], holds[k + 1])
			k += 4
		if j == playback.size():
			break
		if k > 0 and (playback[j] <= holds[k - 3] or path_times[j] < holds[k - 1]):
			continue  # inside the last hold
		_append_rising(sources, times, path_times[j], playback[j])
	for i: int in sources.size():
		# A stretch the feature stands still in and is not rested at takes no
		# pen time; the map keeps the first point of it.
		_time_map.add(sources[i], times[i])


# The holds the stroke's rests make: four numbers each (arrival and departure
# pen times, the source held from and to); the source times of those with
# Shift held go to _held_poses.
func _rest_holds(
	path_times: PackedFloat64Array, playback: PackedFloat64Array
) -> PackedFloat64Array:
	_held_poses = PackedFloat64Array()
	var out: PackedFloat64Array = PackedFloat64Array()
	var rests: PackedFloat64Array = _stroke_rests()
	for r: int in range(0, rests.size(), 2):
		var at: float = _matched_source(path_times, playback, rests[r])
		if _shift_during(rests[r], rests[r + 1]):
			_held_poses.append(at)
			out.append_array([rests[r], rests[r + 1], at, at])
			continue
		var still: PackedFloat64Array = _still_stretch(at)
		if not still.is_empty():
			out.append_array([rests[r], rests[r + 1], minf(at, still[0]), maxf(at, still[1])])
	return out


# The rests of the stroke after its first motion: [arrival, departure] pen
# times (flat), where the pen stayed put longer than a rest's interval, as
# for the drag (the departure half a period before the first event after).
func _stroke_rests() -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var period: float = _timing.period()
	var times: PackedFloat64Array = _timing.times(period)
	var speed: Vector2 = _typical_motion(times, _counted_events(), period)
	var gaps: Array[Gap] = _gaps(times, _stroke_events, period, speed)
	for n: int in range(2, _stroke_events.size()):
		if gaps[n] == Gap.REST:
			out.append_array([_stroke_times[n - 1], _stroke_times[n] - 0.5 * period])
	return out


# The source time the match gives pen time t (the path samples' playback
# times, non-decreasing): the first sample's at or after t, interpolated.
func _matched_source(
	path_times: PackedFloat64Array, playback: PackedFloat64Array, t: float
) -> float:
	var i: int = playback.bsearch(t)
	if i <= 0:
		return path_times[0]
	if i >= playback.size():
		return path_times[-1]
	var span: float = playback[i] - playback[i - 1]
	var u: float = (t - playback[i - 1]) / span if span > 0.0 else 1.0
	return lerpf(path_times[i - 1], path_times[i], u)


# Appends tuple (s, t) unless it would take the map back in either time.
static func _append_rising(
	sources: PackedFloat64Array, times: PackedFloat64Array, s: float, t: float
) -> void:
	if sources.is_empty() or (s >= sources[-1] and t >= times[-1]):
		sources.append(s)
		times.append(t)


# Each stroke point at its event's own time; the pen left its first point
# when it first moved (a pause after the press costs nothing).
func _time_stroke() -> void:
	if _stroke_events.size() < 2:
		return
	var period: float = _timing.period()
	var times: PackedFloat64Array = _timing.times(period)
	for n: int in range(1, _stroke_events.size()):
		_stroke_times[n] = times[_stroke_events[n]]
	var speed: Vector2 = _typical_motion(times, _counted_events(), period)
	_stroke_times[0] = _departure(times, _stroke_events[1], period, speed)


# Pen positions are whole pixels, so around an extremum the pen runs along
# one row (or column) for a while, and the extremum the matcher finds is one
# end of that run: up to half the run early or late. The salient point
# moves to the run's middle in time (kept between its neighbours).
func _centred(found: PackedInt32Array) -> PackedInt32Array:
	var out: PackedInt32Array = found.duplicate()
	var last: int = _stroke_points.size() - 1
	for n: int in out.size():
		var k: int = out[n]
		var best: Vector2i = Vector2i(k, k)
		for axis: int in 2:
			var lo: int = k
			var hi: int = k
			while lo > 0 and _stroke_points[lo - 1][axis] == _stroke_points[k][axis]:
				lo -= 1
			while hi < last and _stroke_points[hi + 1][axis] == _stroke_points[k][axis]:
				hi += 1
			if hi - lo > best.y - best.x:
				best = Vector2i(lo, hi)
		var middle: float = (_stroke_times[best.x] + _stroke_times[best.y]) / 2.0
		var at: int = best.x
		for i: int in range(best.x, best.y + 1):
			if absf(_stroke_times[i] - middle) < absf(_stroke_times[at] - middle):
				at = i
		var floor_index: int = (out[n - 1] + 1) if n > 0 else 1
		var ceiling: int = (found[n + 1] - 1) if n + 1 < out.size() else last - 1
		out[n] = clampi(at, floor_index, maxi(floor_index, ceiling))
	return out


func _nearest(points: PackedVector2Array, position: Vector2, lo: int, hi: int) -> int:
	var best: int = -1
	var best_distance: float = INF
	for i: int in range(maxi(lo, 0), mini(hi, points.size() - 1) + 1):
		var d: float = points[i].distance_squared_to(position)
		if d < best_distance:
			best = i
			best_distance = d
	return best
