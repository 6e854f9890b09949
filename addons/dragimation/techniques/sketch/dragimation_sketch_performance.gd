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

const SalientPoints := preload("res://addons/dragimation/techniques/sketch/salient_points.gd")
const SketchMap := preload("res://addons/dragimation/techniques/sketch/sketch_map.gd")
const SketchPart := preload("res://addons/dragimation/techniques/sketch/sketch_part.gd")
const SketchStroke := preload("res://addons/dragimation/techniques/sketch/sketch_stroke.gd")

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
		return Vector2(_path_times[_part.samples.x], _path_times[_part.samples.y])

var _matcher: DragimationSketchMatcher = DragimationSketchMatcher.new()
var _path_times: PackedFloat64Array = PackedFloat64Array()
var _path_points: PackedVector2Array = PackedVector2Array()
var _stroke: SketchStroke = SketchStroke.new()
var _salient: SalientPoints = SalientPoints.new()
var _drawing: bool = false
# Every salient point of the path (a part takes some of them), and the part.
var _path_salient_all: PackedInt32Array = PackedInt32Array()
var _part: SketchPart = SketchPart.new()
var _still: StillStretches = StillStretches.new()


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
	_part.measure(screen_points)
	_path_salient_all = _matcher.find_salient_points(screen_points, threshold)
	_whole_path()
	_still.find(times, screen_points, StillStretches.STILL_PIXELS, StillStretches.STILL_REACH)
	_succeed()
	return true


## Moves the path on screen (the view changed) keeping its salient points
## and the stroke: the samples are the same, only where they show moved.
func reproject(screen_points: PackedVector2Array) -> bool:
	if screen_points.size() != _path_points.size():
		_fail(ERR_INVALID_PARAMETER, "The motion path changed; draw the stroke again.")
		return false
	_path_points = screen_points
	_part.measure(screen_points)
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
	_stroke.start(pen, pen_time)
	_salient.set_points(Which.STROKE, PackedInt32Array())
	_start_recording(0.0, pen_time, burst, pen)
	_drawing = true
	_succeed()
	return true


## Records one pen sample (x, y, t) of the stroke.
func motion(pen: Vector2, pen_time: float, burst: int = -1) -> void:
	if not _drawing or not (is_finite(pen.x) and is_finite(pen.y) and is_finite(pen_time)):
		return
	# Every event counts for when the events of its frame happened...
	_record(0.0, pen_time, burst, pen)
	# ...but a repeated position or a clock going back carries no pace.
	_stroke.add(pen, pen_time, _recorded().size() - 1)


## Lifts the pen: finds the stroke's salient points. False (see [method
## failure]) when the stroke is too short to time anything; the stroke is
## then dropped.
func end_stroke() -> bool:
	if not _drawing:
		_fail(ERR_UNCONFIGURED, "No stroke was being drawn.")
		return false
	_drawing = false
	_input.set_held(false)
	_stroke.retime(_recorded())
	if _stroke.size() < 2 or _stroke.times[-1] <= _stroke.times[0]:
		cancel()
		_fail(ERR_INVALID_DATA, "The stroke was too short to time anything.")
		return false
	_find_stroke_salient()
	_succeed()
	return true


## Finds the salient points of both curves again with the current
## threshold, dropping manual edits.
func detect() -> void:
	_path_salient_all = _matcher.find_salient_points(_path_points, threshold)
	_whole_path()
	if has_stroke():
		_find_stroke_salient()


## True while the pen is down.
func is_drawing() -> bool:
	return _drawing


## True when a finished stroke waits to be applied or edited.
func has_stroke() -> bool:
	return is_active() and not _drawing


## True when the stroke is finished and both curves have as many salient
## points: the match is usable and the path shows green.
func is_matched() -> bool:
	return has_stroke() and mismatch() == 0


## Stroke's salient points minus the path's (0 when they match).
func mismatch() -> int:
	return _salient.of(Which.STROKE).size() - _salient.of(Which.PATH).size()


## The salient points of curve, as indices into its points.
func get_salient(curve: Which) -> PackedInt32Array:
	return _salient.of(curve)


## The points of curve on screen.
func get_points(curve: Which) -> PackedVector2Array:
	return _path_points if curve == Which.PATH else _stroke.points


## The salient point of curve within radius of position: its number in
## get_salient(curve), or -1.
func salient_near(curve: Which, position: Vector2, radius: float) -> int:
	return _salient.near(curve, get_points(curve), position, radius)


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
	return _salient.add(curve, get_points(curve), _ends(curve), position, radius)


## Removes salient point number n of curve. False when there is none.
func remove_salient(curve: Which, n: int) -> bool:
	return _salient.remove(curve, n)


## Moves salient point number n of curve to the curve's point nearest to
## position, kept between its neighbours so the order along the curve holds.
func move_salient(curve: Which, n: int, position: Vector2) -> bool:
	return _salient.move(curve, get_points(curve), _ends(curve), n, position)


## Matches the stroke to the path and returns the finalized time map over
## [t0, t1], or null (see [method failure]) when there is no stroke or the
## salient points do not match. The stroke is kept on failure, so it can be
## fixed.
func finish(t0: float, t1: float) -> DragimationTimeMap:
	if not has_stroke():
		_fail(ERR_UNCONFIGURED, "Draw a stroke first.")
		return null
	var path_salient: PackedInt32Array = _salient.of(Which.PATH)
	var stroke_salient: PackedInt32Array = _salient.of(Which.STROKE)
	if mismatch() != 0:
		_fail(
			ERR_INVALID_DATA,
			(
				(
					"The path has %d salient points and the stroke %d: add or remove "
					+ "points until the path turns green."
				)
				% [path_salient.size(), stroke_salient.size()]
			)
		)
		return null
	# Only the part of the path the stroke was drawn over (all of it, unless
	# the stroke began or ended on the path away from its ends).
	var samples: Vector2i = _part.samples
	var part_salient: PackedInt32Array = path_salient.duplicate()
	for n: int in part_salient.size():
		part_salient[n] -= samples.x
	var part_times: PackedFloat64Array = _path_times.slice(samples.x, samples.y + 1)
	var part_points: PackedVector2Array = _path_points.slice(samples.x, samples.y + 1)
	# Where along the path the match puts each point of the stroke: the
	# stroke's ends are read from that pace (whole pixels hide them).
	var sources: PackedFloat64Array = _matcher.match(
		_stroke.times, _stroke.hand, stroke_salient, part_times, part_points, part_salient
	)
	_stroke.time_ends(sources)
	var playback: PackedFloat64Array = _matcher.match(
		part_times, part_points, part_salient, _stroke.times, _stroke.hand, stroke_salient
	)
	if playback.is_empty():
		_fail(ERR_INVALID_DATA, _matcher.get_error_message())
		return null
	var matched: SketchMap = SketchMap.new()
	matched.build(part_times, playback, _stroke, _recorded(), _shift_spans(), _still)
	_keep_held_poses(matched.held_poses)
	var map: DragimationTimeMap = _finish_map(
		matched.map, t0, t1, "Draw a stroke first.", "The stroke gave no timing."
	)
	# The stroke is spent once it gave a map; on failure it stays to be fixed.
	if map != null:
		_drop_stroke()
	else:
		_resume()
	return map


## Drops the stroke; nothing is recorded.
func cancel() -> void:
	_drop_stroke()


func _drop_stroke() -> void:
	_stop()
	_drawing = false
	_stroke.clear()
	_salient.set_points(Which.STROKE, PackedInt32Array())
	_whole_path()


# The whole path is timed, with all its salient points.
func _whole_path() -> void:
	_part.whole(_path_points.size())
	_salient.set_points(Which.PATH, _path_salient_all.duplicate())


# The stroke's salient points, and the part of the path they time.
func _find_stroke_salient() -> void:
	var found: PackedInt32Array = _matcher.find_salient_points(_stroke.points, threshold)
	var centred: PackedInt32Array = _stroke.centred(found)
	_stroke.time_turns(centred)
	_salient.set_points(Which.STROKE, centred)
	_salient.set_points(
		Which.PATH,
		_part.choose(
			_path_points, _path_salient_all, _stroke.points, _salient.of(Which.STROKE), part_reach
		)
	)


# The first and last index a salient point of curve lies between.
func _ends(curve: Which) -> Vector2i:
	return _part.samples if curve == Which.PATH else Vector2i(0, _stroke.size() - 1)
