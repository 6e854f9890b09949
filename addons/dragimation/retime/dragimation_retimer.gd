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

## Smallest gap between two keys of a track after retiming, in seconds (keys
## that were closer keep the gap they had).
const MIN_SEPARATION: float = 1e-4
## Godot merges a key inserted within 1e-5 times its time of the key before
## it; 5% more keeps clear of that after key times are stored as 32-bit floats.
const RELATIVE_SEPARATION: float = 1.05e-5
## Godot's shortest animation (Animation.set_length refuses less).
const MIN_LENGTH: float = 0.001
## The largest finite 32-bit float: lengths and key times are stored as such.
const FLOAT32_MAX: float = 3.4028234663852886e38


## Validates and computes a retime of animation by time_map (a finalized
## DragimationTimeMap) without touching it. snap_step > 0 snaps keys to that
## step (see the time map's retime_keys for the policy). The plan's error is
## OK when it can be applied; otherwise its message says why.
static func plan(
	animation: Animation, time_map: DragimationTimeMap, snap_step: float = 0.0
) -> DragimationRetimePlan:
	var result: DragimationRetimePlan = DragimationRetimePlan.new()
	var editable: DragimationOutcome = check_editable(animation)
	if not editable.is_ok():
		return result.refuse(editable.error, editable.message)
	if time_map == null or not time_map.is_finalized():
		return result.refuse(
			ERR_UNCONFIGURED, "The performance is not finished (the time map is not finalized)."
		)
	if not (is_finite(animation.length) and animation.length > 0.0):
		return result.refuse(
			ERR_INVALID_DATA,
			(
				"The animation's length (%s s) is not a positive number; set it first."
				% animation.length
			)
		)
	var new_length: float = _stored_length(time_map.playback_at(animation.length))
	if not (is_finite(new_length) and new_length >= MIN_LENGTH and new_length <= FLOAT32_MAX):
		return (
			result
			. refuse(
				ERR_INVALID_DATA,
				(
					(
						"The time map gives the %.3f s animation a length of %s s, which Godot cannot hold; "
						+ "the map must cover the clip with playback times from 0 to a positive end."
					)
					% [animation.length, new_length]
				)
			)
		)
	for track: int in animation.get_track_count():
		var count: int = animation.track_get_key_count(track)
		var old_times: PackedFloat64Array = PackedFloat64Array()
		old_times.resize(count)
		for key: int in count:
			old_times[key] = animation.track_get_key_time(track, key)
			# Godot treats keys this close as one when inserting: moving them
			# could merge them, so refuse rather than lose a key.
			if key > 0 and is_equal_approx(old_times[key - 1], old_times[key]):
				return (
					result
					. refuse(
						ERR_INVALID_DATA,
						(
							(
								"Track %d (%s) has two keys too close together to move safely (at %.6f s); "
								+ "move them apart first."
							)
							% [track, animation.track_get_path(track), old_times[key]]
						)
					)
				)
		var new_times: PackedFloat64Array = time_map.retime_keys(
			old_times, MIN_SEPARATION, RELATIVE_SEPARATION, snap_step
		)
		if not time_map.get_error_message().is_empty():
			return result.refuse(
				ERR_INVALID_DATA,
				(
					"Track %d (%s) cannot be retimed: %s."
					% [track, animation.track_get_path(track), time_map.get_error_message()]
				)
			)
		var outside: int = _first_pushed_outside(old_times, new_times, animation.length, new_length)
		if outside >= 0:
			return result.refuse(
				ERR_INVALID_DATA,
				(
					(
						"Track %d (%s) would get a key at %.6f s, outside the retimed animation "
						+ "(0 to %.6f s): the performance passes its keys too fast to keep them "
						+ "apart, or the time map does not cover the clip. Perform it again."
					)
					% [track, animation.track_get_path(track), new_times[outside], new_length]
				)
			)
		var entry: Dictionary = {
			"track": track,
			"type": animation.track_get_type(track),
			"path": animation.track_get_path(track),
			"old": old_times,
			"new": new_times,
		}
		if animation.track_get_type(track) == Animation.TYPE_BEZIER and count > 0:
			var handles: String = _plan_handles(animation, time_map, entry)
			if not handles.is_empty():
				return result.refuse(
					ERR_INVALID_DATA,
					(
						"Track %d (%s) cannot be retimed: %s."
						% [track, animation.track_get_path(track), handles]
					)
				)
		result.tracks.append(entry)
	result.old_length = animation.length
	result.new_length = new_length
	result.key_count = _key_count(animation)
	return result


## Carries out a plan made by [method plan]. Refused (nothing written) when
## the plan was refused or the animation changed since the plan was made.
static func apply(animation: Animation, retime_plan: DragimationRetimePlan) -> DragimationOutcome:
	var outcome: DragimationOutcome = _check_matches(animation, retime_plan, "old")
	if outcome.is_ok():
		_set_times(animation, retime_plan, "old", "new")
		animation.length = retime_plan.new_length
	return outcome


## Takes back an applied plan: every key, handle and the length as they were.
## Refused (nothing written) when the animation is not as the plan left it.
static func revert(animation: Animation, retime_plan: DragimationRetimePlan) -> DragimationOutcome:
	var outcome: DragimationOutcome = _check_matches(animation, retime_plan, "new")
	if outcome.is_ok():
		_set_times(animation, retime_plan, "new", "old")
		animation.length = retime_plan.old_length
	return outcome


## Plans and applies in one step; on failure the animation is untouched and
## the plan's error and message say why.
static func retime(
	animation: Animation, time_map: DragimationTimeMap, snap_step: float = 0.0
) -> DragimationRetimePlan:
	var result: DragimationRetimePlan = plan(animation, time_map, snap_step)
	if result.is_ok():
		var applied: DragimationOutcome = apply(animation, result)
		if not applied.is_ok():
			result.refuse(applied.error, applied.message)
	return result


## Whether animation can be retimed in place; when not, the message says why
## and what to do.
static func check_editable(animation: Animation) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	if animation == null:
		return outcome.refuse(ERR_INVALID_PARAMETER, "There is no animation to retime.")
	var source: String = imported_source(animation)
	if not source.is_empty():
		return outcome.refuse(
			ERR_FILE_NO_PERMISSION,
			(
				(
					"This animation belongs to the imported file %s and is read-only. "
					+ "Save it to its own resource (the Dragimation dock's 'Save to its own file', "
					+ "AnimationPlayer > Animation > Manage Animations > Make Unique and Save, "
					+ "or the Import dock's 'Save to File'), then time that copy."
				)
				% source
			)
		)
	for track: int in animation.get_track_count():
		if animation.track_is_compressed(track):
			return (
				outcome
				. refuse(
					ERR_UNAVAILABLE,
					(
						(
							"Track %d (%s) is compressed and cannot be retimed. Re-import the file with "
							+ "animation compression disabled (Import dock > Animation > Compression)."
						)
						% [track, animation.track_get_path(track)]
					)
				)
			)
	return outcome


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
) -> String:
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
	if not time_map.get_error_message().is_empty():
		return time_map.get_error_message()
	var new_out_x: PackedFloat64Array = time_map.scale_out_handles(entry.old, entry.new, out_x)
	if not time_map.get_error_message().is_empty():
		return time_map.get_error_message()
	var new_keys: Array[Array] = []
	for key: int in count:
		var data: Array = old_keys[key].duplicate()
		data[1] = new_in_x[key]
		data[3] = new_out_x[key]
		new_keys.append(data)
	entry["old_bezier"] = old_keys
	entry["new_bezier"] = new_keys
	return ""


# Each track is rebuilt: its keys are read whole (value and transition; a
# bezier key's value carries its handles and handle mode), removed from the
# last, and inserted again in order at their new times. Every insertion is an
# append, so the cost is linear in the keys, and since new times keep the
# order and stay apart (see MIN_SEPARATION) no key can merge with another.
static func _set_times(
	animation: Animation, retime_plan: DragimationRetimePlan, from: String, to: String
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


# The plan's fingerprint of the animation on its side (the "old" keys before
# apply, the "new" ones before revert): tracks, key counts, key times and
# bezier values. Anything else would move the wrong keys.
static func _check_matches(
	animation: Animation, retime_plan: DragimationRetimePlan, side: String
) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	if retime_plan == null or not retime_plan.is_ok():
		return outcome.refuse(ERR_UNCONFIGURED, "This retime was refused when it was planned.")
	if animation == null:
		return outcome.refuse(ERR_INVALID_PARAMETER, "There is no animation to retime.")
	var changed: String = (
		"The animation changed since this retime was made (%s); nothing was moved. "
		+ "Perform it again."
	)
	if animation.get_track_count() != retime_plan.tracks.size():
		return outcome.refuse(ERR_INVALID_DATA, changed % "its tracks differ")
	for entry: Dictionary in retime_plan.tracks:
		var track: int = entry.track
		var times: PackedFloat64Array = entry[side]
		if (
			animation.track_get_type(track) != entry.type
			or animation.track_get_path(track) != entry.path
			or animation.track_get_key_count(track) != times.size()
		):
			return outcome.refuse(ERR_INVALID_DATA, changed % ("track %d differs" % track))
		for key: int in times.size():
			if animation.track_get_key_time(track, key) != times[key]:
				return outcome.refuse(
					ERR_INVALID_DATA, changed % ("key %d of track %d moved" % [key, track])
				)
		# A bezier key's value and handle mode, if the array carries it (its
		# handles are stored as 32-bit floats: the key times stand for them).
		if entry.has(side + "_bezier"):
			var values: Array = entry[side + "_bezier"]
			for key: int in values.size():
				var now: Array = animation.track_get_key_value(track, key)
				if now[0] != values[key][0] or now.slice(5) != values[key].slice(5):
					return outcome.refuse(
						ERR_INVALID_DATA, changed % ("key %d of track %d changed" % [key, track])
					)
	return outcome


# The first key that was inside the clip [0, old_length] and would land
# outside [0, new_length], or -1. A key the clip never played (past its end,
# as some real scenes have) moves with the map and is not a reason to refuse.
static func _first_pushed_outside(
	old_times: PackedFloat64Array,
	new_times: PackedFloat64Array,
	old_length: float,
	new_length: float
) -> int:
	for key: int in old_times.size():
		if old_times[key] < 0.0 or old_times[key] > old_length:
			continue
		if new_times[key] < 0.0 or new_times[key] > new_length:
			return key
	return -1


# The length the animation will hold: Animation stores it as a 32-bit float,
# so round up to the next one (never below the last key's double time).
static func _stored_length(length: float) -> float:
	if not (is_finite(length) and length > 0.0 and length <= FLOAT32_MAX):
		return length
	var bytes: PackedByteArray = PackedByteArray()
	bytes.resize(4)
	bytes.encode_float(0, length)
	var stored: float = bytes.decode_float(0)
	if stored < length:
		bytes.encode_u32(0, bytes.decode_u32(0) + 1)
		stored = bytes.decode_float(0)
	return stored
