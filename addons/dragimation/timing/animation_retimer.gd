class_name DragimationRetimer
extends RefCounted
## Applies a finalized time map to a Godot Animation: every key of every track
## moves to the playback time at which the performance reached it.
##
## Use [method plan] to validate and compute a retime without touching the
## animation, then [method apply] to carry it out (and [method revert] to take
## it back exactly: the editor's undo). [method retime] does both.
## A plan either applies completely or is refused with a message; keys are
## never lost, merged or reordered, and values, transitions, handle modes and
## track settings are kept (Animation.track_set_key_time moves the whole key).

## Smallest gap between two keys of a track after retiming, in seconds.
const MIN_SEPARATION: float = 1e-4
## Godot merges keys closer than 1e-5 times their time; stay clear of that.
const RELATIVE_SEPARATION: float = 3e-5


## Validates and computes a retime of animation by time_map (a finalized
## DragimationTimeMap). snap_step > 0 snaps keys to that step (see the time
## map's retime_keys for the policy). Returns {"ok", "error", "plan"}.
static func plan(
	animation: Animation, time_map: DragimationTimeMap, snap_step: float = 0.0
) -> Dictionary:
	var problem: String = check_editable(animation)
	if not problem.is_empty():
		return _refuse(problem)
	if time_map == null or not time_map.is_finalized():
		return _refuse("The performance is not finished (the time map is not finalized).")
	var tracks: Array[Dictionary] = []
	for track: int in animation.get_track_count():
		var count: int = animation.track_get_key_count(track)
		var old_times: PackedFloat64Array = PackedFloat64Array()
		old_times.resize(count)
		for key: int in count:
			old_times[key] = animation.track_get_key_time(track, key)
			# Godot treats keys this close as one when inserting: moving them
			# could merge them, so refuse rather than lose a key.
			if key > 0 and is_equal_approx(old_times[key - 1], old_times[key]):
				return _refuse(
					(
						(
							"Track %d (%s) has two keys too close together to move safely (at %.6f s); "
							+ "move them apart first."
						)
						% [track, animation.track_get_path(track), old_times[key]]
					)
				)
		var new_times: PackedFloat64Array = time_map.retime_keys(
			old_times, MIN_SEPARATION, RELATIVE_SEPARATION, snap_step
		)
		if not time_map.get_error().is_empty():
			return _refuse(
				(
					"Track %d (%s) cannot be retimed: %s."
					% [track, animation.track_get_path(track), time_map.get_error()]
				)
			)
		var entry: Dictionary = {"track": track, "old": old_times, "new": new_times}
		if animation.track_get_type(track) == Animation.TYPE_BEZIER and count > 0:
			_plan_handles(animation, time_map, entry)
		tracks.append(entry)
	var new_length: float = time_map.playback_at(animation.length)
	if not is_finite(new_length) or new_length <= 0.0:
		return _refuse("The performance gives the animation a length that is not valid.")
	var result: Dictionary = {
		"tracks": tracks,
		"old_length": animation.length,
		"new_length": new_length,
		"key_count": _key_count(animation),
	}
	return {"ok": true, "error": "", "plan": result}


## Carries out a plan made by [method plan] on the same, unchanged animation.
static func apply(animation: Animation, retime_plan: Dictionary) -> void:
	_set_times(animation, retime_plan, "old", "new")
	animation.length = retime_plan.new_length


## Takes back an applied plan: every key, handle and the length as they were.
static func revert(animation: Animation, retime_plan: Dictionary) -> void:
	_set_times(animation, retime_plan, "new", "old")
	animation.length = retime_plan.old_length


## Plans and applies in one step. Returns {"ok", "error", "plan"}; on failure
## the animation is untouched.
static func retime(
	animation: Animation, time_map: DragimationTimeMap, snap_step: float = 0.0
) -> Dictionary:
	var result: Dictionary = plan(animation, time_map, snap_step)
	if result.ok:
		apply(animation, result.plan)
	return result


## Returns why animation cannot be retimed in place, or "" when it can.
static func check_editable(animation: Animation) -> String:
	if animation == null:
		return "There is no animation to retime."
	var source: String = imported_source(animation)
	if not source.is_empty():
		return (
			(
				"This animation belongs to the imported file %s and is read-only. "
				+ "Save it to its own resource (the Dragimation dock's 'Save to its own file', "
				+ "AnimationPlayer > Animation > Manage Animations > Make Unique and Save, "
				+ "or the Import dock's 'Save to File'), then time that copy."
			)
			% source
		)
	for track: int in animation.get_track_count():
		if animation.track_is_compressed(track):
			return (
				(
					"Track %d (%s) is compressed and cannot be retimed. Re-import the file with "
					+ "animation compression disabled (Import dock > Animation > Compression)."
				)
				% [track, animation.track_get_path(track)]
			)
	return ""


## The imported file (.glb, .gltf, .fbx, ...) an animation lives in, or "".
static func imported_source(animation: Animation) -> String:
	var path: String = animation.resource_path
	if not path.contains("::"):
		return ""
	var file: String = path.get_slice("::", 0)
	if file.get_extension().to_lower() in ["tscn", "scn", "tres", "res"]:
		return ""
	return file


# Bezier keys are rewritten whole through track_set_key_value ([value,
# in.x, in.y, out.x, out.y, mode]): the handle setters would re-balance the
# other handle in balanced mode, so the result would not be exact.
static func _plan_handles(
	animation: Animation, time_map: DragimationTimeMap, entry: Dictionary
) -> void:
	var track: int = entry.track
	var count: int = animation.track_get_key_count(track)
	var in_x: PackedFloat64Array = PackedFloat64Array()
	var out_x: PackedFloat64Array = PackedFloat64Array()
	in_x.resize(count)
	out_x.resize(count)
	var old_keys: Array[Array] = []
	for key: int in count:
		var data: Array = animation.track_get_key_value(track, key)
		old_keys.append(data)
		in_x[key] = data[1]
		out_x[key] = data[3]
	var new_in_x: PackedFloat64Array = time_map.scale_in_handles(entry.old, entry.new, in_x)
	var new_out_x: PackedFloat64Array = time_map.scale_out_handles(entry.old, entry.new, out_x)
	var new_keys: Array[Array] = []
	for key: int in count:
		var data: Array = old_keys[key].duplicate()
		data[1] = new_in_x[key]
		data[3] = new_out_x[key]
		new_keys.append(data)
	entry["old_bezier"] = old_keys
	entry["new_bezier"] = new_keys


# Each track is rebuilt: its keys are read whole (value and transition; a
# bezier key's value carries its handles and handle mode), removed from the
# last, and inserted again in order at their new times. Every insertion is an
# append, so the cost is linear in the keys, and since new times keep the
# order and stay apart (see MIN_SEPARATION) no key can merge with another.
static func _set_times(
	animation: Animation, retime_plan: Dictionary, from: String, to: String
) -> void:
	for entry: Dictionary in retime_plan.tracks:
		var track: int = entry.track
		var src: PackedFloat64Array = entry[from]
		var dst: PackedFloat64Array = entry[to]
		if src == dst and not entry.has("new_bezier"):
			continue
		var count: int = dst.size()
		var values: Array = []
		var transitions: PackedFloat32Array = PackedFloat32Array()
		values.resize(count)
		transitions.resize(count)
		if entry.has("new_bezier"):
			values = entry[to + "_bezier"]
		else:
			for key: int in count:
				values[key] = animation.track_get_key_value(track, key)
		for key: int in count:
			transitions[key] = animation.track_get_key_transition(track, key)
		for i: int in count:
			animation.track_remove_key(track, count - 1 - i)
		for key: int in count:
			animation.track_insert_key(track, dst[key], values[key], transitions[key])


static func _key_count(animation: Animation) -> int:
	var total: int = 0
	for track: int in animation.get_track_count():
		total += animation.track_get_key_count(track)
	return total


static func _refuse(message: String) -> Dictionary:
	return {"ok": false, "error": message, "plan": {}}
