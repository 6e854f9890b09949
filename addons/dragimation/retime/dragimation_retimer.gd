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
const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")


## Validates and computes a retime of animation by time_map (a finalized
## DragimationTimeMap) without touching it. snap_step > 0 snaps the keys the
## map moves to that step (see the time map's retime_keys for the policy),
## and the length with them. scope: the tracks retimed (indices; empty: all);
## the others keep every key and are never a reason to refuse. The new
## length is where the map puts the old one (snapped too), at least where the
## last key that was inside the clip lands, and, when a track with keys is
## left out, at least the old length (those tracks keep playing as they
## did). The plan's error is OK when it can be applied; otherwise its message
## says why.
static func plan(
	animation: Animation,
	time_map: DragimationTimeMap,
	snap_step: float = 0.0,
	scope: PackedInt32Array = PackedInt32Array()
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
	if not (is_finite(snap_step) and snap_step >= 0.0):
		return result.refuse(
			ERR_INVALID_PARAMETER, "The snap step must be 0 (off) or a positive number of seconds."
		)
	for t: int in scope:
		if t < 0 or t >= animation.get_track_count():
			return result.refuse(
				ERR_INVALID_PARAMETER, "The scope names track %d, which does not exist." % t
			)
	var length: float = animation.length
	var end: float = time_map.playback_at(length)
	if snap_step > 0.0 and end != length:
		end = maxf(snap_step, roundf(end / snap_step) * snap_step)
	var left_out: bool = false
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	for track: int in animation.get_track_count():
		if not scope.is_empty() and not track in scope:
			left_out = left_out or animation.track_get_key_count(track) > 0
			continue
		var entry: TrackRetime = TrackRetime.new()
		var problem: String = _plan_track(animation, time_map, snap_step, track, entry, keys)
		if not problem.is_empty():
			return result.refuse(
				ERR_INVALID_DATA,
				"Track %d (%s) %s" % [track, animation.track_get_path(track), problem]
			)
		# New times keep the keys' order, so the last key inside the clip (0 to
		# length) lands latest of those inside.
		var old_times: PackedFloat64Array = entry.old_times
		var last: int = old_times.bsearch(length, false) - 1
		if last >= 0 and old_times[last] >= 0.0:
			end = maxf(end, entry.new_times[last])
		result.tracks.append(entry)
	if left_out:
		end = maxf(end, length)
	var new_length: float = _stored_length(end)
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
					% [length, new_length]
				)
			)
		)
	result.track_count = animation.get_track_count()
	result.old_length = length
	result.new_length = new_length
	result.key_count = _key_count(animation)
	return result


## Carries out a plan made by [method plan]. Refused (nothing written) when
## the plan was refused or the animation changed since the plan was made.
static func apply(animation: Animation, retime_plan: DragimationRetimePlan) -> DragimationOutcome:
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var outcome: DragimationOutcome = _check_matches(animation, retime_plan, true, keys)
	if outcome.is_ok():
		outcome = _set_times(animation, retime_plan, false, keys)
	return outcome


## Takes back an applied plan: every key, handle and the length as they were.
## Refused (nothing written) when the animation is not as the plan left it.
static func revert(animation: Animation, retime_plan: DragimationRetimePlan) -> DragimationOutcome:
	var keys: DragimationTrackKeys = DragimationTrackKeys.new()
	var outcome: DragimationOutcome = _check_matches(animation, retime_plan, false, keys)
	if outcome.is_ok():
		outcome = _set_times(animation, retime_plan, true, keys)
	return outcome


## Plans and applies in one step; on failure the animation is untouched and
## the plan's error and message say why.
static func retime(
	animation: Animation,
	time_map: DragimationTimeMap,
	snap_step: float = 0.0,
	scope: PackedInt32Array = PackedInt32Array()
) -> DragimationRetimePlan:
	var result: DragimationRetimePlan = plan(animation, time_map, snap_step, scope)
	if result.is_ok():
		# Made from this animation a moment ago, with nothing run in between:
		# the fingerprint would read back the very keys the plan just read.
		var applied: DragimationOutcome = _set_times(
			animation, result, false, DragimationTrackKeys.new()
		)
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


# Fills entry with track's retime, or says why it cannot be retimed (the
# rest of a sentence that starts with the track's name).
static func _plan_track(
	animation: Animation,
	time_map: DragimationTimeMap,
	snap_step: float,
	track: int,
	entry: TrackRetime,
	keys: DragimationTrackKeys
) -> String:
	var old_times: PackedFloat64Array = keys.get_times(animation, track)
	var count: int = old_times.size()
	# Godot treats keys this close as one when inserting: moving them could
	# merge them, so refuse rather than lose a key.
	var close: int = keys.first_close_key(old_times)
	if close > 0:
		return (
			"has two keys too close together to move safely (at %.6f s); move them apart first."
			% old_times[close]
		)
	var new_times: PackedFloat64Array = time_map.retime_keys(
		old_times, MIN_SEPARATION, RELATIVE_SEPARATION, snap_step
	)
	if not time_map.get_error_message().is_empty():
		return "cannot be retimed: %s." % time_map.get_error_message()
	close = keys.first_close_key(new_times)
	if close > 0:
		return (
			"would get two keys too close for Godot to keep apart (at %.6f s); nothing was moved."
			% new_times[close]
		)
	# New times keep the keys' order, so the first key at or after the clip's
	# start lands earliest of those that must not go before it.
	var first: int = old_times.bsearch(0.0, true)
	if first < count and new_times[first] < 0.0:
		return (
			(
				"would get a key at %.6f s, before the clip's start: the time map does not "
				+ "cover the clip from 0. Perform it again."
			)
			% new_times[first]
		)
	entry.track = track
	entry.type = animation.track_get_type(track)
	entry.path = animation.track_get_path(track)
	entry.old_times = old_times
	entry.new_times = new_times
	if entry.type == Animation.TYPE_BEZIER and count > 0:
		var handles: String = _plan_handles(animation, time_map, entry)
		if not handles.is_empty():
			return "cannot be retimed: %s." % handles
	return ""


# Bezier keys are rewritten whole through track_set_key_value ([value,
# in.x, in.y, out.x, out.y, mode]): the handle setters would re-balance the
# other handle in balanced mode, so the result would not be exact.
static func _plan_handles(
	animation: Animation, time_map: DragimationTimeMap, entry: TrackRetime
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
	var new_in_x: PackedFloat64Array = time_map.scale_in_handles(
		entry.old_times, entry.new_times, in_x
	)
	if not time_map.get_error_message().is_empty():
		return time_map.get_error_message()
	var new_out_x: PackedFloat64Array = time_map.scale_out_handles(
		entry.old_times, entry.new_times, out_x
	)
	if not time_map.get_error_message().is_empty():
		return time_map.get_error_message()
	var new_keys: Array[Array] = []
	for key: int in count:
		var data: Array = old_keys[key].duplicate()
		data[1] = new_in_x[key]
		data[3] = new_out_x[key]
		new_keys.append(data)
	entry.old_bezier = old_keys
	entry.new_bezier = new_keys
	return ""


# Each moving track is rebuilt in one native call: its keys are read whole
# (value and transition; a bezier key's value, given by the plan, carries its
# handles and handle mode), removed from the last, and inserted again in order
# at their new times. Every insertion is an append, so the cost is linear in
# the keys, and since new times keep the order and stay apart (see
# MIN_SEPARATION) no key can merge with another. Animation emits "changed" at
# every key inserted or removed, most of what each costs, so its signals are
# held until the whole animation (and its length) is written and "changed" is
# emitted once. before: from the new times back to the old ones (a revert).
static func _set_times(
	animation: Animation,
	retime_plan: DragimationRetimePlan,
	before: bool,
	keys: DragimationTrackKeys
) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	var blocked: bool = animation.is_blocking_signals()
	animation.set_block_signals(true)
	for entry: TrackRetime in retime_plan.tracks:
		# The entry's members straight (what moves(), times() and bezier() give):
		# this loop runs once per track of the clip.
		if entry.old_times == entry.new_times and entry.old_bezier == entry.new_bezier:
			continue
		var times: PackedFloat64Array = entry.old_times if before else entry.new_times
		var values: Array[Array] = entry.old_bezier if before else entry.new_bezier
		var error: Error = keys.rebuild(animation, entry.track, times, values) as Error
		if error != OK and outcome.is_ok():
			outcome = DragimationOutcome.failed(error, keys.get_error_message()).with_context(
				"track %d of the animation" % entry.track
			)
	animation.length = retime_plan.old_length if before else retime_plan.new_length
	animation.set_block_signals(blocked)
	if not blocked:
		animation.emit_changed()
	return outcome


static func _key_count(animation: Animation) -> int:
	var total: int = 0
	for track: int in animation.get_track_count():
		total += animation.track_get_key_count(track)
	return total


# The plan's fingerprint of the animation on its side (the old keys before
# apply, the new ones before revert): the track count, and each retimed
# track's type, path, key times and bezier values. Anything else would move
# the wrong keys.
static func _check_matches(
	animation: Animation,
	retime_plan: DragimationRetimePlan,
	before: bool,
	keys: DragimationTrackKeys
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
	if animation.get_track_count() != retime_plan.track_count:
		return outcome.refuse(ERR_INVALID_DATA, changed % "its tracks differ")
	for entry: TrackRetime in retime_plan.tracks:
		var track: int = entry.track
		var times: PackedFloat64Array = entry.times(before)
		if (
			animation.track_get_type(track) != entry.type
			or animation.track_get_path(track) != entry.path
			or animation.track_get_key_count(track) != times.size()
		):
			return outcome.refuse(ERR_INVALID_DATA, changed % ("track %d differs" % track))
		var moved: int = keys.first_moved_key(animation, track, times)
		if moved >= 0:
			return outcome.refuse(
				ERR_INVALID_DATA, changed % ("key %d of track %d moved" % [moved, track])
			)
		# A bezier key's value and handle mode (its handles are stored as
		# 32-bit floats: the key times stand for them).
		var values: Array[Array] = entry.bezier(before)
		for key: int in values.size():
			var now: Array = animation.track_get_key_value(track, key)
			if now[0] != values[key][0] or now.slice(5) != values[key].slice(5):
				return outcome.refuse(
					ERR_INVALID_DATA, changed % ("key %d of track %d changed" % [key, track])
				)
	return outcome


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
