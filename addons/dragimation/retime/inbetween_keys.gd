extends RefCounted
## Acted in-betweens: keys added where the acted timing departs from what the
## interpolation between two retimed keys would show, so that the pose at
## every frame follows the performance, not only the pose at the keys.
##
## Between two keys retimed to playback t0 and t1, the track shows at
## playback f the pose of source time s0 + (f - t0) / (t1 - t0) * (s1 - s0);
## the performance reached source_at(f). Where the two differ by more than
## the tolerance (in source seconds) at a frame, a key is added at the frame
## of the largest difference, with the pose of the acted source time, and
## both halves are checked again, so keys land where the acted timing bends
## and no more are added than the tolerance needs (with 0, every departure
## above a microsecond counts). Tracks that do not blend poses (method, audio,
## animation, nearest or discrete value tracks) and bezier tracks (an added
## key would need handles the performance does not give) get none.
## Runtime-safe: no editor API.

const KeyCopy := preload("res://addons/dragimation/retime/key_copy.gd")
const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")
## Frames closer than this fraction of a frame to a key are not candidates.
const KEY_CLEARANCE: float = 0.25
## Departures below this (seconds of source time) are rounding, not acting:
## a microsecond is far below a frame, and frame times themselves are rounded
## (a 1/30 s step is stored in 32 bits).
const ROUNDING: float = 1e-6
## Track types whose keys blend into poses besides value tracks.
const BLENDED: Array[Animation.TrackType] = [
	Animation.TYPE_POSITION_3D,
	Animation.TYPE_ROTATION_3D,
	Animation.TYPE_SCALE_3D,
	Animation.TYPE_BLEND_SHAPE,
]


## The keys to add, from animation before the retime (its poses) and
## retime_plan (a DragimationRetimer plan of map over the same animation:
## its tracks are the ones in scope). The outcome's value is an
## Array[KeyCopy] (time: playback) in track order and, per track, time order.
static func plan(
	animation: Animation,
	map: DragimationTimeMap,
	retime_plan: DragimationRetimePlan,
	tolerance: float,
	frame_step: float
) -> DragimationOutcome:
	if not is_finite(tolerance) or tolerance < 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "the in-between tolerance must be 0 or more seconds"
		)
	if not is_finite(frame_step) or frame_step <= 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER,
			"the frame step for in-betweens must be a positive number of seconds"
		)
	if map == null or not map.is_finalized():
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "the timing is not finished (the time map is not finalized)"
		)
	var added: Array[KeyCopy] = []
	for entry: TrackRetime in retime_plan.tracks:
		var track: int = entry.track
		if not blends(animation, track):
			continue
		var old_times: PackedFloat64Array = entry.old_times
		var new_times: PackedFloat64Array = entry.new_times
		for k: int in range(1, new_times.size()):
			var found: Array[Dictionary] = []
			_split(
				map,
				frame_step,
				tolerance,
				[new_times[k - 1], old_times[k - 1], new_times[k], old_times[k]],
				found
			)
			found.sort_custom(func(a: Dictionary, b: Dictionary) -> bool: return a.time < b.time)
			for key: Dictionary in found:
				added.append(KeyCopy.new(track, key.time, pose(animation, track, key.source)))
	return DragimationOutcome.ok(added)


## True when track interpolates between its keys, so in-betweens change it.
## A 3D or blend shape track keyed only past the clip's end shows no pose
## Godot can sample (it says the track is unavailable): it gets none.
static func blends(animation: Animation, track: int) -> bool:
	if animation.track_get_interpolation_type(track) == Animation.INTERPOLATION_NEAREST:
		return false
	var kind: Animation.TrackType = animation.track_get_type(track)
	if kind == Animation.TYPE_VALUE:
		return animation.value_track_get_update_mode(track) == Animation.UPDATE_CONTINUOUS
	if animation.track_get_key_count(track) == 0:
		return false
	return kind in BLENDED and animation.track_get_key_time(track, 0) <= animation.length


## True when track shows a pose between its keys that a held pose must hold:
## the blending tracks and bezier tracks.
static func holds(animation: Animation, track: int) -> bool:
	return animation.track_get_type(track) == Animation.TYPE_BEZIER or blends(animation, track)


## The pose track has at source time (before any retime); a bezier track's
## height there.
static func pose(animation: Animation, track: int, time: float) -> Variant:
	match animation.track_get_type(track):
		Animation.TYPE_BEZIER:
			return animation.bezier_track_interpolate(track, time)
		Animation.TYPE_POSITION_3D:
			return animation.position_track_interpolate(track, time)
		Animation.TYPE_ROTATION_3D:
			return animation.rotation_track_interpolate(track, time)
		Animation.TYPE_SCALE_3D:
			return animation.scale_track_interpolate(track, time)
		Animation.TYPE_BLEND_SHAPE:
			return animation.blend_shape_track_interpolate(track, time)
	return animation.value_track_interpolate(track, time)


## Inserts the keys of a plan (after the retime).
static func apply(animation: Animation, added: Array[KeyCopy]) -> void:
	for key: KeyCopy in added:
		key.insert_into(animation)


## Removes the keys apply inserted.
static func revert(animation: Animation, added: Array[KeyCopy]) -> void:
	for i: int in range(added.size() - 1, -1, -1):
		added[i].remove_from(animation)


# segment: [t0, s0, t1, s1]. Adds {"time", "source"} to found for the frame
# of largest departure when above tolerance, then checks both halves.
static func _split(
	map: DragimationTimeMap, step: float, tolerance: float, segment: Array, found: Array[Dictionary]
) -> void:
	var t0: float = segment[0]
	var s0: float = segment[1]
	var t1: float = segment[2]
	var s1: float = segment[3]
	var worst: float = maxf(tolerance, ROUNDING)
	var at: float = NAN
	var acted_at: float = NAN
	var frame: int = floori(t0 / step) + 1
	while frame * step < t1 - KEY_CLEARANCE * step:
		var f: float = frame * step
		frame += 1
		if f <= t0 + KEY_CLEARANCE * step:
			continue
		var shown: float = s0 + (f - t0) / (t1 - t0) * (s1 - s0)
		var acted: float = clampf(map.source_at(f), s0, s1)
		var departure: float = absf(acted - shown)
		if departure > worst:
			worst = departure
			at = f
			acted_at = acted
	if is_nan(at):
		return
	found.append({"time": at, "source": acted_at})
	_split(map, step, tolerance, [t0, s0, at, acted_at], found)
	_split(map, step, tolerance, [at, acted_at, t1, s1], found)
