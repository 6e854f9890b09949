class_name DragimationScrubPerformance
extends "res://addons/dragimation/timing/performance.gd"
## One Scrubbing performance (paper 4.2): the playhead is dragged along a
## timeline whose x maps linearly to source time. The playhead only moves
## forward (left to right), at sub-frame resolution, and each motion records
## (source time, playback time) for the same time map as Dragimation.

var _x0: float = 0.0
var _x1: float = 1.0
var _t0: float = 0.0
var _t1: float = 1.0


## Sets the timeline: x0..x1 on screen show source times t0..t1.
func setup(x0: float, x1: float, t0: float, t1: float) -> bool:
	_active = false
	if not (is_finite(x0) and is_finite(x1) and x1 > x0):
		error = "The timeline has no width."
		return false
	if not (is_finite(t0) and is_finite(t1) and t1 > t0):
		error = "The animation has no length to scrub."
		return false
	_x0 = x0
	_x1 = x1
	_t0 = t0
	_t1 = t1
	error = ""
	return true


## The source time under screen x (clamped to the timeline).
func time_at(x: float) -> float:
	return lerpf(_t0, _t1, clampf((x - _x0) / (_x1 - _x0), 0.0, 1.0))


## The screen x of source time t.
func x_at(t: float) -> float:
	return lerpf(_x0, _x1, clampf((t - _t0) / (_t1 - _t0), 0.0, 1.0))


## Starts scrubbing at screen x (the playhead jumps there); playback_time is
## the wall clock in seconds.
func begin(x: float, playback_time: float) -> bool:
	_time_map.clear()
	_source_time = time_at(x)
	_active = _time_map.add(_source_time, playback_time) == OK
	error = "" if _active else _time_map.get_error_message()
	return _active


## Moves the playhead to screen x, never backwards. Returns the source time to show.
func motion(x: float, playback_time: float) -> float:
	if not _active:
		return _source_time
	_source_time = maxf(_source_time, time_at(x))
	# Two events with one timestamp carry no timing; the map keeps the first.
	_time_map.add(_source_time, playback_time)
	return _source_time


## Ends scrubbing and returns the finalized time map over the timeline's
## range, or null (with error) when nothing usable was performed.
func finish() -> DragimationTimeMap:
	return _finish_map(_t0, _t1, "No scrub was in progress.", "The playhead did not move.")


## Drops the scrub; nothing is recorded.
func cancel() -> void:
	_active = false
	_time_map.clear()
