class_name DragimationSketchPerformance
extends "res://addons/dragimation/timing/performance.gd"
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

var _matcher: DragimationSketchMatcher = DragimationSketchMatcher.new()
var _path_times: PackedFloat64Array = PackedFloat64Array()
var _path_points: PackedVector2Array = PackedVector2Array()
var _stroke_times: PackedFloat64Array = PackedFloat64Array()
var _stroke_points: PackedVector2Array = PackedVector2Array()
var _salient: Array[PackedInt32Array] = [PackedInt32Array(), PackedInt32Array()]
var _drawing: bool = false
# The event each stroke point came from (its index in the event timing).
var _stroke_events: PackedInt32Array = PackedInt32Array()


## Sets the motion path (source times and where the feature is on screen at
## each) and finds its salient points. Drops any stroke.
func setup(times: PackedFloat64Array, screen_points: PackedVector2Array) -> bool:
	cancel()
	if times.size() != screen_points.size() or times.size() < 2:
		error = "The motion path needs at least two points, each with a time."
		return false
	_path_times = times
	_path_points = screen_points
	_salient[Which.PATH] = _matcher.find_salient_points(screen_points, threshold)
	_still = _find_still(times, screen_points, STILL_PIXELS, STILL_REACH)
	error = ""
	return true


## Moves the path on screen (the view changed) keeping its salient points
## and the stroke: the samples are the same, only where they show moved.
func reproject(screen_points: PackedVector2Array) -> bool:
	if screen_points.size() != _path_points.size():
		error = "The motion path changed; draw the stroke again."
		return false
	_path_points = screen_points
	return true


## Starts a stroke at pen position (anywhere); pen_time is the wall clock in
## seconds, burst the frame the event arrived in (-1: its time is exact).
## The stroke's clock starts when the pen first moves.
func begin(pen: Vector2, pen_time: float, burst: int = -1) -> bool:
	if _path_points.size() < 2:
		error = "There is no motion path to sketch."
		return false
	if not (is_finite(pen.x) and is_finite(pen.y) and is_finite(pen_time)):
		error = "The pen position or time is not a finite number."
		return false
	_stroke_points = PackedVector2Array([pen])
	_stroke_times = PackedFloat64Array([pen_time])
	_stroke_events = PackedInt32Array([0])
	_salient[Which.STROKE] = PackedInt32Array()
	_record_press(0.0, pen_time, burst, pen)
	_drawing = true
	_active = true
	error = ""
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


## Lifts the pen: finds the stroke's salient points. False (with error) when
## the stroke is too short to time anything; the stroke is then dropped.
func end_stroke() -> bool:
	if not _drawing:
		error = "No stroke was being drawn."
		return false
	_drawing = false
	_release_input()
	_time_stroke()
	if _stroke_points.size() < 2 or _stroke_times[-1] <= _stroke_times[0]:
		cancel()
		error = "The stroke was too short to time anything."
		return false
	_salient[Which.STROKE] = _centred(_matcher.find_salient_points(_stroke_points, threshold))
	error = ""
	return true


## Finds the salient points of both curves again with the current
## threshold, dropping manual edits.
func detect() -> void:
	_salient[Which.PATH] = _matcher.find_salient_points(_path_points, threshold)
	if has_stroke():
		_salient[Which.STROKE] = _centred(_matcher.find_salient_points(_stroke_points, threshold))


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
	var index: int = _nearest(get_points(curve), position, 0, get_points(curve).size() - 1)
	if index < 0 or get_points(curve)[index].distance_to(position) > radius:
		return -1
	var list: PackedInt32Array = _salient[curve]
	if index == 0 or index == get_points(curve).size() - 1 or list.has(index):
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
	var lo: int = (list[n - 1] + 1) if n > 0 else 1
	var hi: int = (list[n + 1] - 1) if n + 1 < list.size() else get_points(curve).size() - 2
	var index: int = _nearest(get_points(curve), position, lo, hi)
	if index < 0:
		return false
	list[n] = index
	_salient[curve] = list
	return true


## Matches the stroke to the path and returns the finalized time map over
## [t0, t1], or null (with error) when there is no stroke or the salient
## points do not match. The stroke is kept on failure, so it can be fixed.
func finish(t0: float, t1: float) -> DragimationTimeMap:
	if not has_stroke():
		error = "Draw a stroke first."
		return null
	if mismatch() != 0:
		error = (
			(
				"The path has %d salient points and the stroke %d: add or remove "
				+ "points until the path turns green."
			)
			% [_salient[Which.PATH].size(), _salient[Which.STROKE].size()]
		)
		return null
	var playback: PackedFloat64Array = _matcher.match(
		_path_times,
		_path_points,
		_salient[Which.PATH],
		_stroke_times,
		_stroke_points,
		_salient[Which.STROKE]
	)
	if playback.is_empty():
		error = _matcher.get_error_message()
		return null
	_add_matched(playback)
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


# The time map of the match (playback: the pen time of each path sample),
# with the stroke's rests: a rest at (or within STILL_REACH px of) a stretch
# the feature stands still in gives that stretch the time rested, by the
# drag's rule (the match alone spreads a rest over the stretch only when the
# pen rests right on its point); a rest with Shift held holds the pose there
# (a held pose); any other rest is as matched. Elsewhere the map is the match.
func _add_matched(playback: PackedFloat64Array) -> void:
	_time_map.clear()
	var holds: PackedFloat64Array = _rest_holds(playback)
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
		if k > 0 and (playback[j] <= holds[k - 3] or _path_times[j] < holds[k - 1]):
			continue  # inside the last hold
		_append_rising(sources, times, _path_times[j], playback[j])
	for i: int in sources.size():
		# A stretch the feature stands still in and is not rested at takes no
		# pen time; the map keeps the first point of it.
		_time_map.add(sources[i], times[i])


# The holds the stroke's rests make: four numbers each (arrival and departure
# pen times, the source held from and to); the source times of those with
# Shift held go to _held_poses.
func _rest_holds(playback: PackedFloat64Array) -> PackedFloat64Array:
	_held_poses = PackedFloat64Array()
	var out: PackedFloat64Array = PackedFloat64Array()
	var rests: PackedFloat64Array = _stroke_rests()
	for r: int in range(0, rests.size(), 2):
		var at: float = _matched_source(playback, rests[r])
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
	var times: PackedFloat64Array = _timing.times()
	var period: float = _timing.period()
	var speed: Vector2 = _typical_motion(times, _counted_events(), period)
	for n: int in range(2, _stroke_events.size()):
		if _is_rest(times, _stroke_events, n, period, speed):
			out.append_array([_stroke_times[n - 1], _stroke_times[n] - 0.5 * period])
	return out


# The source time the match gives pen time t (the path samples' playback
# times, non-decreasing): the first sample's at or after t, interpolated.
func _matched_source(playback: PackedFloat64Array, t: float) -> float:
	var i: int = playback.bsearch(t)
	if i <= 0:
		return _path_times[0]
	if i >= playback.size():
		return _path_times[-1]
	var span: float = playback[i] - playback[i - 1]
	var u: float = (t - playback[i - 1]) / span if span > 0.0 else 1.0
	return lerpf(_path_times[i - 1], _path_times[i], u)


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
	var times: PackedFloat64Array = _timing.times()
	for n: int in range(1, _stroke_events.size()):
		_stroke_times[n] = times[_stroke_events[n]]
	var period: float = _timing.period()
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
