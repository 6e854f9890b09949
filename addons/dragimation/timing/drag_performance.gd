class_name DragimationDragPerformance
extends "res://addons/dragimation/timing/performance.gd"
## One Dragimation performance: the press, the drag along the feature's
## screen-space motion path, and the time map it records (paper 4.3).
##
## Runtime-safe: the editor tool and the demo drive it the same way. Pass
## each event's frame (Engine.get_process_frames()) as its burst, so the
## events one frame delivered are timed over the interval they happened in.
## [codeblock]
## var drag := DragimationDragPerformance.new()
## drag.setup(times, screen_points)        # the path as the camera sees it
## if drag.begin(press, current_time, now, frame):  # near the feature?
##     drag.motion(cursor, now, frame)                # -> source time to seek to
## var time_map := drag.finish(0.0, animation.length)
## [/codeblock]

## Arc-length weight of eq. 1 (the paper's k).
var k: float = 0.5
## Gaussian smoothing of the projected path, in pixels of arc length.
var smoothing_sigma: float = 0.0
## How close to the feature a press must be to start a drag, in pixels.
var proximity_radius: float = 24.0
## Screen-space spacing of the resampled path, in pixels.
var spacing: float = 1.0
## How far (pixels of arc) the recorded timing may fall behind the point
## shown, so a shaky hand is not ratcheted forward (0: forward only). 24 is
## what the quality benchmark picked (12 left head_turn's 1000 Hz jitter at
## 0.66 frames, 24 and 40 at 0.26).
var hysteresis: float = 24.0
## How much the cursor's direction weighs in choosing the branch, in pixels:
## a segment running against the motion costs as much as being this far off
## it (0: off). Off by default: in the quality benchmark it did not lower
## corner cutting on any scene and raised it on the bouncing ball.
var direction_weight: float = 0.0
## Half-width (pixels of arc) of the band around the live projection in
## which the whole drag is fitted to the path when it ends (0: no fit, the
## live projections stand).
var fit_band: float = 96.0
## How far (pixels of arc) the fit rounds the path's cusps off, for a hand
## that cuts corners: each event is matched to the path or to its copy
## smoothed by this much, whichever is nearer (0: the path alone).
var fit_rounding: float = 16.0

var _projector: DragimationDragProjector = DragimationDragProjector.new()
# Every event's cursor and live arc length, for the fit at the end.
var _cursors: PackedVector2Array = PackedVector2Array()
var _arcs: PackedFloat64Array = PackedFloat64Array()


## Sets the path: source times and where the feature is on screen at each.
## Returns false (with error) on a path that cannot be dragged.
func setup(times: PackedFloat64Array, screen_points: PackedVector2Array) -> bool:
	_active = false
	_release_input()
	if (
		_projector.set_fit_rounding(fit_rounding) != OK
		or _projector.set_path_2d(times, screen_points, spacing, smoothing_sigma) != OK
	):
		error = _projector.get_error_message()
		return false
	error = ""
	return true


## Starts the drag when press is within the proximity radius of the feature
## at source_time. playback_time is the wall clock in seconds; burst the
## frame the event arrived in (-1: its time is exact).
func begin(press: Vector2, source_time: float, playback_time: float, burst: int = -1) -> bool:
	_active = false
	_time_map.clear()
	if (
		_projector.set_k(k) != OK
		or _projector.set_hysteresis(hysteresis) != OK
		or _projector.set_direction_weight(direction_weight) != OK
	):
		error = _projector.get_error_message()
		return false
	_active = _projector.begin(press, proximity_radius, source_time) == OK
	if not _active:
		error = _projector.get_error_message()
		return false
	_source_time = _projector.get_active_time()
	_cursors = PackedVector2Array([press])
	_arcs = PackedFloat64Array([_projector.get_active_arc()])
	_record_press(_source_time, playback_time, burst, press)
	error = ""
	return true


## Projects a cursor motion and records it. Returns the source time to show
## (it only moves forward; the map is fitted to every event at the end).
func motion(cursor: Vector2, playback_time: float, burst: int = -1) -> float:
	if not _active:
		return _source_time
	var result: Dictionary = _projector.move(cursor)
	_source_time = result.time
	_record(result.get("raw_time", result.time), playback_time, burst, cursor)
	_cursors.append(cursor)
	_arcs.append(result.arc)
	return _source_time


## Ends the drag and returns the finalized time map over [t0, t1], or null
## (with error) when nothing usable was performed.
func finish(t0: float, t1: float) -> DragimationTimeMap:
	_projector.end()
	if _active:
		if fit_band > 0.0:
			var fitted: PackedFloat64Array = _projector.fit_times(_cursors, _arcs, fit_band)
			if fitted.size() == _sources.size():
				_sources = fitted
		_build_map(true)
	return _finish_map(t0, t1, "No drag was in progress.", "The drag did not move along the path.")


## Drops the drag; nothing is recorded.
func cancel() -> void:
	_active = false
	_release_input()
	_projector.end()
	_time_map.clear()


## The point on the screen path the drag has reached.
func get_active_point() -> Vector2:
	return _projector.get_active_point()
