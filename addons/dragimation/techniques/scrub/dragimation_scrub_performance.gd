class_name DragimationScrubPerformance
extends DragimationPerformance
## One Scrubbing performance (paper 4.2): the playhead is dragged along a
## timeline whose x maps linearly to source time. The playhead only moves
## forward (left to right), at sub-frame resolution, and each motion records
## (source time, playback time) for the same time map as Dragimation.
## On a loop (loop_length > 0, the timeline showing the whole loop from 0)
## the pointer going on right past the bar's end goes on from the loop's
## start, as if the bar were laid again after its end: a scrub may cross the
## seam once (see loop_seam.gd). A pause with Shift held is a held pose, as
## for the drag. A rest where the feature stands still gives that stretch
## the time lingered: unlike on the drag's path, the stretch is as wide as
## its time on the bar, so it plays evenly from when the playhead reached
## it to when it left it (instead of holding where the playhead rested while
## what else moves stops).

## How near (as a part of the path's extent) a sample of the world path must
## stay to stand still: two keys at one pose give one position.
const STILL_PART: float = 1e-4

var _x0: float = 0.0
var _x1: float = 1.0
var _t0: float = 0.0
var _t1: float = 1.0
# The source time the playhead shows: it only moves forward.
var _playhead: float = 0.0
# Where the feature stands still, and the source times a rest within
# STILL_REACH px of each stretch on the bar lies between.
var _still: StillStretches = StillStretches.new()
# No still stretch for the acted map itself: the scrub spreads each one.
var _no_still: StillStretches = StillStretches.new()


## Sets the timeline: x0..x1 on screen show source times t0..t1.
func setup(x0: float, x1: float, t0: float, t1: float) -> bool:
	_stop()
	if not (is_finite(x0) and is_finite(x1) and x1 > x0):
		_fail(ERR_INVALID_PARAMETER, "The timeline has no width.")
		return false
	if not (is_finite(t0) and is_finite(t1) and t1 > t0):
		_fail(ERR_INVALID_PARAMETER, "The animation has no length to scrub.")
		return false
	if loop_length > 0.0 and (t0 != 0.0 or t1 != loop_length):
		_fail(ERR_INVALID_PARAMETER, "The timeline of a looping clip must show the whole loop.")
		return false
	_x0 = x0
	_x1 = x1
	_t0 = t0
	_t1 = t1
	_still.clear()
	_succeed()
	return true


## Where the feature stands still: its path in the world (points) at source
## times (after setup; empty arrays: nowhere). A rest of the playhead within
## StillStretches.STILL_REACH px of such a stretch on the timeline gives it the time rested.
func set_still_path(times: PackedFloat64Array, points: PackedVector3Array) -> bool:
	_still.clear()
	if times.size() != points.size():
		_fail(
			ERR_INVALID_PARAMETER, "The feature's path has a different number of times and points."
		)
		return false
	var extent: AABB = AABB()
	for i: int in points.size():
		if not is_finite(times[i]) or not points[i].is_finite():
			_fail(
				ERR_INVALID_DATA,
				"The feature's path has a time or point that is not a finite number."
			)
			return false
		extent = AABB(points[i], Vector3.ZERO) if i == 0 else extent.expand(points[i])
	if not (extent.size.length() > 0.0):
		return true  # a feature that never moves has no stretch to give a rest
	_still.find(times, points, STILL_PART * extent.size.length(), 0.0)
	_still.widen(StillStretches.STILL_REACH * (_t1 - _t0) / (_x1 - _x0))
	return true


## The source time under screen x (clamped to the timeline).
func time_at(x: float) -> float:
	return lerpf(_t0, _t1, clampf((x - _x0) / (_x1 - _x0), 0.0, 1.0))


## The screen x of source time t.
func x_at(t: float) -> float:
	return lerpf(_x0, _x1, clampf((t - _t0) / (_t1 - _t0), 0.0, 1.0))


## Starts scrubbing at screen x (the playhead jumps there); playback_time is
## the wall clock in seconds, burst the frame the event arrived in (-1: its
## time is exact).
func begin(x: float, playback_time: float, burst: int = -1) -> bool:
	_stop()
	if not (is_finite(x) and is_finite(playback_time)):
		_fail(ERR_INVALID_PARAMETER, "The press position or time is not a finite number.")
		return false
	_playhead = time_at(x)
	_start_recording(_playhead, playback_time, burst, Vector2(x, 0.0))
	_recorded().set_along_bar(true)
	_succeed()
	return true


## Moves the playhead to screen x, never backwards. Returns the source time to show.
func motion(x: float, playback_time: float, burst: int = -1) -> float:
	if not is_active() or not is_finite(x):
		return get_source_time()
	var at: float = _acted_time(x)
	_playhead = maxf(_playhead, at)
	_show(_playhead)
	# The map is fitted to every event at the end, so a shaky hand moving
	# back a little is not lost, nor ratcheted forward.
	_record(at, playback_time, burst, Vector2(x, 0.0))
	return get_source_time()


## Ends scrubbing and returns the finalized time map over the timeline's
## range, or null (see [method failure]) when nothing usable was performed.
func finish() -> DragimationTimeMap:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if is_active():
		var acted: ActedMap = _acted_map(true, _no_still)
		map = acted.map
		for k: int in _still.count():
			map = _spread_still(map, _still.stretch(k), acted.held_poses)
	return _finish_map(map, _t0, _t1, "No scrub was in progress.", "The playhead did not move.")


# The map with, where it rests (holds a source time, not one of held, the
# held poses) within the rest window of still (its first and last source
# time, the window's), the stretch playing evenly from when the map reached
# it (or the rest began) to when it left it (or the rest ended). A scrub
# that did not cross the whole stretch keeps its map.
func _spread_still(
	map: DragimationTimeMap, still: PackedFloat64Array, held: PackedFloat64Array
) -> DragimationTimeMap:
	var source: PackedFloat64Array = map.get_source()
	var playback: PackedFloat64Array = map.get_playback()
	var n: int = source.size()
	if n < 2 or source[0] > still[0] or source[n - 1] < still[1]:
		return map
	var entry: float = INF
	var leave: float = -INF
	for i: int in n - 1:
		var s: float = source[i]
		if s == source[i + 1] and s >= still[2] and s <= still[3] and not held.has(s):
			entry = minf(entry, playback[i])
			var j: int = i + 1
			while j + 1 < n and source[j + 1] == s:
				j += 1
			leave = maxf(leave, playback[j])
	if entry == INF:
		return map
	entry = minf(entry, _time_reaching(source, playback, still[0]))
	leave = maxf(leave, _time_leaving(source, playback, still[1]))
	var spread: DragimationTimeMap = DragimationTimeMap.new()
	for i: int in n:
		if playback[i] < entry and source[i] < still[0]:
			spread.add(source[i], playback[i])
	spread.add(still[0], entry)
	spread.add(still[1], leave)
	for i: int in n:
		if playback[i] > leave and source[i] >= still[1]:
			spread.add(source[i], playback[i])
	return spread


# When the map (source non-decreasing) first reaches source time s.
static func _time_reaching(
	source: PackedFloat64Array, playback: PackedFloat64Array, s: float
) -> float:
	var i: int = source.bsearch(s)
	if i <= 0 or source[i] == s:
		return playback[i]
	return lerpf(playback[i - 1], playback[i], (s - source[i - 1]) / (source[i] - source[i - 1]))


# When the map last shows source time s before it goes past it.
static func _time_leaving(
	source: PackedFloat64Array, playback: PackedFloat64Array, s: float
) -> float:
	var i: int = source.bsearch(s, false) - 1
	if i >= source.size() - 1 or source[i] == s:
		return playback[i]
	return lerpf(playback[i], playback[i + 1], (s - source[i]) / (source[i + 1] - source[i]))


## Drops the scrub; nothing is recorded.
func cancel() -> void:
	_stop()


# The source time the pointer at x acts: the bar's, and on a loop, past the
# bar's end the next time round (the bar laid again after it), up to a
# second loop's end.
func _acted_time(x: float) -> float:
	if loop_length > 0.0 and x > _x1:
		return minf(_t1 + (x - _x1) / (_x1 - _x0) * (_t1 - _t0), 2.0 * _t1)
	return time_at(x)
