class_name DragimationScrubPerformance
extends "res://addons/dragimation/timing/performance.gd"
## One Scrubbing performance (paper 4.2): the playhead is dragged along a
## timeline whose x maps linearly to source time. The playhead only moves
## forward (left to right), at sub-frame resolution, and each motion records
## (source time, playback time) for the same time map as Dragimation.
## On a loop (loop_length > 0, the timeline showing the whole loop from 0)
## the pointer going on right past the bar's end goes on from the loop's
## start, as if the bar were laid again after its end: a scrub may cross the
## seam once (see loop_seam.gd).

var _x0: float = 0.0
var _x1: float = 1.0
var _t0: float = 0.0
var _t1: float = 1.0


## Sets the timeline: x0..x1 on screen show source times t0..t1.
func setup(x0: float, x1: float, t0: float, t1: float) -> bool:
	_active = false
	_release_input()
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
	_succeed()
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
	_release_input()
	_time_map.clear()
	if not (is_finite(x) and is_finite(playback_time)):
		_fail(ERR_INVALID_PARAMETER, "The press position or time is not a finite number.")
		return false
	_source_time = time_at(x)
	_record_press(_source_time, playback_time, burst, Vector2(x, 0.0))
	_active = true
	_succeed()
	return true


## Moves the playhead to screen x, never backwards. Returns the source time to show.
func motion(x: float, playback_time: float, burst: int = -1) -> float:
	if not _active or not is_finite(x):
		return get_source_time()
	var at: float = _acted_time(x)
	_source_time = maxf(_source_time, at)
	# The map is fitted to every event at the end, so a shaky hand moving
	# back a little is not lost, nor ratcheted forward.
	_record(at, playback_time, burst, Vector2(x, 0.0))
	return get_source_time()


## Ends scrubbing and returns the finalized time map over the timeline's
## range, or null (see [method failure]) when nothing usable was performed.
func finish() -> DragimationTimeMap:
	if _active:
		_build_map(true)
	return _finish_map(_t0, _t1, "No scrub was in progress.", "The playhead did not move.")


## Drops the scrub; nothing is recorded.
func cancel() -> void:
	_active = false
	_release_input()
	_time_map.clear()


# The source time the pointer at x acts: the bar's, and on a loop, past the
# bar's end the next time round (the bar laid again after it), up to a
# second loop's end.
func _acted_time(x: float) -> float:
	if loop_length > 0.0 and x > _x1:
		return minf(_t1 + (x - _x1) / (_x1 - _x0) * (_t1 - _t0), 2.0 * _t1)
	return time_at(x)
