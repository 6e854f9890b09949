class_name DragimationDragPerformance
extends DragimationPerformance
## One Dragimation performance: the press, the drag along the feature's
## screen-space motion path, and the time map it records (paper 4.3).
##
## Runtime-safe: the editor tool and the demo drive it the same way. Pass
## each event's frame (Engine.get_process_frames()) as its burst, so the
## events one frame delivered are timed over the interval they happened in.
## [codeblock]
## var drag := DragimationDragPerformance.new()
## drag.setup(times, screen_points)        # the path as the camera sees it
## if drag.begin(press, current_time, now, frame):  # near the path?
##     drag.motion(cursor, now, frame)                # -> source time to seek to
## var time_map := drag.finish(0.0, animation.length)
## [/codeblock]

const ScreenPath := preload("res://addons/dragimation/path/screen_path.gd")
const PathCusps := preload("res://addons/dragimation/techniques/path_cusps.gd")
const PixelEdges := preload("res://addons/dragimation/techniques/pixel_edges.gd")
## How near (px) the path's end a drag's last event must be, along the path
## and on screen, for the drag to have reached the end (a shaking hand
## cannot pass the end, so it stops a little short of it on average).
const END_REACH: float = 6.0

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
## what the quality benchmark picked (docs/PRECISION.md).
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
## How firmly the fitted drag is held to a few changes of pace against the
## hand's jitter (the trend filter of core/path_fit_trend.h, weighed by the
## jitter measured in the drag itself, so a steady hand, and a mouse's
## whole-pixel steps, are left as they are; 0: off). 2 is what the quality
## benchmark picked (docs/PRECISION.md).
var fit_trend: float = 2.0

# The path as set up (unsmoothed), for where a press starts.
var _path_times: PackedFloat64Array = PackedFloat64Array()
var _path_points: PackedVector2Array = PackedVector2Array()

var _projector: DragimationDragProjector = DragimationDragProjector.new()
# Where the drag can end: the path's end, or on a loop, once round from the start.
var _end_time: float = 0.0
var _still: StillStretches = StillStretches.new()
var _cusps: PackedFloat64Array = PackedFloat64Array()


## Sets the path: source times and where the feature is on screen at each.
## On a loop (loop_length > 0) the path must run from 0 to loop_length: it
## is gone round once more past its end, so a drag may cross the seam.
## Returns false (see [method failure]) on a path that cannot be dragged.
func setup(times: PackedFloat64Array, screen_points: PackedVector2Array) -> bool:
	_stop()
	if loop_length > 0.0:
		var unrolled: Array = LoopSeam.unroll(times, screen_points, loop_length)
		if unrolled.is_empty():
			_fail(
				ERR_INVALID_DATA,
				"the path of a looping clip must run from 0 to its length %s" % loop_length
			)
			return false
		times = unrolled[0]
		screen_points = unrolled[1]
	var err: Error = _projector.set_fit_rounding(fit_rounding)
	if err == OK:
		err = _projector.set_path_2d(times, screen_points, spacing, smoothing_sigma)
	if err != OK:
		_fail(err, _projector.get_error_message())
		return false
	_path_times = times
	_path_points = screen_points
	_still.find(times, screen_points, StillStretches.STILL_PIXELS, StillStretches.STILL_REACH)
	_cusps = PathCusps.find(times, screen_points)
	_edges = PixelEdges.new()
	_edges.setup(times, screen_points)
	_succeed()
	return true


## Starts the drag when press is within the proximity radius of the path:
## at source_time when it is that near the feature there, otherwise at the
## nearest point of the path (where the path passes the press more than
## once, the pass nearest in time to source_time), so a part of the timing
## can be acted again. playback_time is the wall clock in seconds; burst the
## frame the event arrived in (-1: its time is exact).
func begin(press: Vector2, source_time: float, playback_time: float, burst: int = -1) -> bool:
	_stop()
	var err: Error = _projector.set_k(k)
	if err == OK:
		err = _projector.set_hysteresis(hysteresis)
	if err == OK:
		err = _projector.set_direction_weight(direction_weight)
	if err != OK:
		_fail(err, _projector.get_error_message())
		return false
	if not (is_finite(fit_trend) and fit_trend >= 0.0):
		_fail(ERR_INVALID_PARAMETER, "fit_trend must be a finite number >= 0, not %s" % fit_trend)
		return false
	var start: float = start_time_for(press, source_time)
	if loop_length > 0.0 and start > loop_length:
		start -= loop_length  # the same point, on the loop's first time round
	var radius: float = proximity_radius
	if is_nan(start):
		start = source_time  # the projector says why the press is refused
	elif start != source_time:
		# The press is within the radius of the unsmoothed path; the
		# projector's resampled path may lie a sample's width off it.
		radius += 2.0 * spacing
	err = _projector.begin(press, radius, start)
	if err != OK:
		_fail(err, _projector.get_error_message())
		return false
	var from: float = _projector.get_active_time()
	_end_time = _path_times[_path_times.size() - 1]
	if loop_length > 0.0:
		_end_time = minf(_end_time, from + loop_length)
	_start_recording(from, playback_time, burst, press)
	_succeed()
	return true


## Projects a cursor motion and records it. Returns the source time to show
## (it only moves forward, on a loop on through the seam from the start; the
## map is fitted to every event at the end).
func motion(cursor: Vector2, playback_time: float, burst: int = -1) -> float:
	if not is_active():
		return get_source_time()
	var at: float = _projector.move(cursor)
	_show(at)
	_record(at, playback_time, burst, cursor)
	return get_source_time()


## Ends the drag and returns the finalized time map over [t0, t1], or null
## (see [method failure]) when nothing usable was performed.
func finish(t0: float, t1: float) -> DragimationTimeMap:
	_projector.end()
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if is_active():
		var events: EventLog = _recorded()
		# The projector recorded the drag: the source times are the whole
		# drag fitted to the path, or without the fit each event's raw
		# projection, found now for all of them.
		var sources: PackedFloat64Array = (
			_projector.fit_times(fit_band, events.times(), fit_trend)
			if fit_band > 0.0
			else _projector.raw_times()
		)
		# The projector fits nothing it cannot (see fit_times): the live
		# projections stand.
		if sources.size() == events.size():
			# What the fit made of the events is measured against what each
			# showed: the pointer's noise (ActedMap.noise).
			events.set_sources(sources, _projector.raw_times() if fit_band > 0.0 else sources)
		_reach_end()
		map = _acted_map(true, _still, _cusps).map
	return _finish_map(
		map, t0, t1, "No drag was in progress.", "The drag did not move along the path."
	)


## Drops the drag; nothing is recorded.
func cancel() -> void:
	_stop()
	_projector.end()


## The point on the screen path the drag has reached.
func get_active_point() -> Vector2:
	return _projector.get_active_point()


## The source time a press at press starts the drag from: source_time when
## the press is within the proximity radius of the feature there; otherwise
## the nearest point of the path within the radius, of the pass nearest in
## time to source_time; NAN when no point of the path is that near (or the
## path is not set up).
func start_time_for(press: Vector2, source_time: float) -> float:
	if _path_times.size() < 2 or not (is_finite(press.x) and is_finite(press.y)):
		return NAN
	var shown: Vector2 = (
		_path_points[0]
		if is_nan(source_time)
		else ScreenPath.point_at(_path_points, _path_times, source_time)
	)
	if shown.distance_to(press) <= proximity_radius:
		return source_time
	var best: float = NAN
	var run_distance: float = INF
	var run_time: float = NAN
	for i: int in _path_times.size() - 1:
		var a: Vector2 = _path_points[i]
		var d: Vector2 = _path_points[i + 1] - a
		var u: float = 0.0
		if d.length_squared() > 0.0:
			u = clampf((press - a).dot(d) / d.length_squared(), 0.0, 1.0)
		var distance: float = press.distance_to(a + d * u)
		if distance <= proximity_radius:
			# One pass near the press: its nearest point.
			if distance < run_distance:
				run_distance = distance
				run_time = lerpf(_path_times[i], _path_times[i + 1], u)
		elif not is_nan(run_time):
			best = _nearer_in_time(best, run_time, source_time)
			run_distance = INF
			run_time = NAN
	return _nearer_in_time(best, run_time, source_time)


# Of two candidate start times (NAN: none), the one nearer source_time.
static func _nearer_in_time(a: float, b: float, source_time: float) -> float:
	if is_nan(a):
		return b
	if is_nan(b):
		return a
	return b if absf(b - source_time) < absf(a - source_time) else a


# A shaking hand cannot pass the path's end, so the projection of its last
# events falls short of the end on average, and the map would run the rest
# out at the authored pace (the last key late). A drag whose last event is
# within END_REACH px of the end, along the path and on screen, reached it.
# On a loop the end is once round from the start.
func _reach_end() -> void:
	var events: EventLog = _recorded()
	var last: int = events.size() - 1
	while last > 0 and not events.counts(last):
		last -= 1
	if last <= 0 or _path_times.size() < 2:
		return
	var n: int = _path_times.size()
	var end_time: float = _end_time
	var reached: float = events.source(last)
	if not (reached < end_time):
		return
	var end_point: Vector2 = _path_points[n - 1]
	if end_time < _path_times[n - 1]:
		end_point = ScreenPath.point_at(_path_points, _path_times, end_time)
	var along: float = 0.0
	var at: Vector2 = ScreenPath.point_at(_path_points, _path_times, reached)
	for i: int in range(_path_times.bsearch(reached, false), n):
		if _path_times[i] > end_time:
			along += at.distance_to(end_point)
			break
		along += at.distance_to(_path_points[i])
		at = _path_points[i]
		if along > END_REACH:
			return
	if along <= END_REACH and events.positions()[last].distance_to(end_point) <= END_REACH:
		events.set_source(last, end_time)
