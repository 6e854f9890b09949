class_name DragimationDragPerformance
extends "res://addons/dragimation/timing/performance.gd"
## One Dragimation performance: the press, the drag along the feature's
## screen-space motion path, and the time map it records (paper 4.3).
##
## Runtime-safe: the editor tool and the demo drive it the same way.
## [codeblock]
## var drag := DragimationDragPerformance.new()
## drag.setup(times, screen_points)        # the path as the camera sees it
## if drag.begin(press, current_time, now):  # near the feature?
##     drag.motion(cursor, now)               # -> source time to seek to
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

var _projector: DragimationDragProjector = DragimationDragProjector.new()


## Sets the path: source times and where the feature is on screen at each.
## Returns false (with error) on a path that cannot be dragged.
func setup(times: PackedFloat64Array, screen_points: PackedVector2Array) -> bool:
	_active = false
	if _projector.set_path_2d(times, screen_points, spacing, smoothing_sigma) != OK:
		error = _projector.get_error_message()
		return false
	error = ""
	return true


## Starts the drag when press is within the proximity radius of the feature
## at source_time. playback_time is the wall clock in seconds.
func begin(press: Vector2, source_time: float, playback_time: float) -> bool:
	_active = false
	_time_map.clear()
	if _projector.set_k(k) != OK:
		error = _projector.get_error_message()
		return false
	_active = _projector.begin(press, proximity_radius, source_time) == OK
	if not _active:
		error = _projector.get_error_message()
		return false
	_source_time = _projector.get_active_time()
	_time_map.add(_source_time, playback_time)
	error = ""
	return true


## Projects a cursor motion and records it. Returns the source time to show.
func motion(cursor: Vector2, playback_time: float) -> float:
	if not _active:
		return _source_time
	var result: Dictionary = _projector.move(cursor)
	_source_time = result.time
	# Two events with one timestamp carry no timing; the map keeps the first.
	_time_map.add(_source_time, playback_time)
	return _source_time


## Ends the drag and returns the finalized time map over [t0, t1], or null
## (with error) when nothing usable was performed.
func finish(t0: float, t1: float) -> DragimationTimeMap:
	_projector.end()
	return _finish_map(t0, t1, "No drag was in progress.", "The drag did not move along the path.")


## Drops the drag; nothing is recorded.
func cancel() -> void:
	_active = false
	_projector.end()
	_time_map.clear()


## The point on the screen path the drag has reached.
func get_active_point() -> Vector2:
	return _projector.get_active_point()
