extends RefCounted
## A retime that keeps the timing: plans a time map's retime of an animation
## (over a scope of tracks) together with the animation's DragimationTiming
## record after it, so that applying both is one step and reverting it gives
## back every key and the record as they were (the editor's undo step).
## Also the edits of a kept timing, each a pass of its own: move one beat,
## reset one beat, reset the whole timing. Runtime-safe: no editor API.
##
## Plans are DragimationOutcome whose value, when OK, is the pass: a
## Dictionary holding "plan" (a DragimationRetimer plan), "added" and
## "removed" (acted in-betweens inserted after it and removed before it),
## "before" and "after" (the metadata value or null), "note" (what the caller
## should tell the user, or "") and "moves" (false when no key and not the
## length changes: then nothing is recorded and nothing need be written).

const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const InbetweenKeys := preload("res://addons/dragimation/retime/inbetween_keys.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")


## Plans map (finalized, in the clip's time as it plays now) on animation.
## options (all optional): "scope" (PackedInt32Array of track indices; empty
## or absent: all), "technique" (String, recorded), "settings" (Dictionary,
## recorded), "snap_step" (seconds, 0: off), "restart" (bool: when the keys
## changed since the recorded timing, drop that record and start a new one
## from the keys as they are; otherwise that is refused, so the recorded
## reset stays exact; "restart_how" (String) says how to ask for the
## restart in that refusal, default "restart the timing"), "inbetweens"
## (tolerance in source seconds, absent: off; see InbetweenKeys;
## "inbetween_step" the frame step, default the animation's step or 1/30
## s), "holds" (PackedFloat64Array: source times
## where map holds a pose to key as a held pose, see HeldPoses).
static func plan(
	animation: Animation, map: DragimationTimeMap, options: Dictionary = {}
) -> DragimationOutcome:
	var problem: String = _check_options(options)
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	var scope: PackedInt32Array = options.get("scope", PackedInt32Array())
	var timing: DragimationOutcome = _timing_for(
		animation, options.get("restart", false), options.get("restart_how", "restart the timing")
	)
	if not timing.is_ok():
		return timing
	var record: DragimationTiming = timing.value.timing
	var retime_plan: DragimationRetimePlan = DragimationRetimer.plan(
		animation, map, options.get("snap_step", 0.0)
	)
	if not retime_plan.is_ok():
		return DragimationOutcome.failed(retime_plan.error, retime_plan.message)
	if not scope.is_empty():
		var narrowed: DragimationOutcome = TrackScope.restrict(animation, retime_plan, scope)
		if not narrowed.is_ok():
			return narrowed
		retime_plan = narrowed.value
	var moves: bool = retime_plan.new_length != retime_plan.old_length
	for entry: Dictionary in retime_plan.tracks:
		if entry.old != entry.new:
			moves = true
	var added: Array[Dictionary] = []
	if options.has("inbetweens"):
		var step: float = options.get(
			"inbetween_step", animation.step if animation.step > 0.0 else 1.0 / 30.0
		)
		var found: DragimationOutcome = InbetweenKeys.plan(
			animation, map, retime_plan, options.inbetweens, step
		)
		if not found.is_ok():
			return found
		added = found.value
		moves = moves or not added.is_empty()
	if options.has("holds") and not (options.holds as PackedFloat64Array).is_empty():
		var held: DragimationOutcome = HeldPoses.plan(animation, map, retime_plan, options.holds)
		if not held.is_ok():
			return held
		added = HeldPoses.merge(added, held.value)
		moves = moves or not added.is_empty()
	var after: Variant = _stored(animation)
	if moves:
		var next: DragimationOutcome = record.with_pass(
			map, retime_plan, options.get("technique", "retime"), options.get("settings", {}), added
		)
		if not next.is_ok():
			return next
		after = (next.value as DragimationTiming).to_data()
	var done: DragimationOutcome = _done(
		retime_plan, _stored(animation), after, moves, timing.value.note
	)
	done.value.added = added
	return done


## Plans putting every key back where it was before the first timing, and
## removing the record.
static func reset_all(animation: Animation) -> DragimationOutcome:
	var record: DragimationTiming = DragimationTiming.from_animation(animation)
	if not record.get_error().is_empty():
		return DragimationOutcome.failed(ERR_INVALID_DATA, record.get_error())
	if record.is_empty():
		return DragimationOutcome.failed(
			ERR_DOES_NOT_EXIST, "the animation has no recorded timing to reset"
		)
	var planned: DragimationOutcome = record.reset_plan(animation)
	if not planned.is_ok():
		return DragimationOutcome.failed(
			planned.error, "cannot reset the timing: " + planned.message
		)
	var done: DragimationOutcome = _done(planned.value.plan, _stored(animation), null, true, "")
	done.value.removed = planned.value.removed
	return done


## The beats of animation's timing: the distinct original key times of the
## tracks in scope (empty: all), sorted, with the playback time each has now.
## The outcome's value is {"source": PackedFloat64Array, "playback":
## PackedFloat64Array}; refused when the record cannot be read.
static func beats(
	animation: Animation, scope: PackedInt32Array = PackedInt32Array()
) -> DragimationOutcome:
	var record: DragimationTiming = DragimationTiming.from_animation(animation)
	if not record.get_error().is_empty():
		return DragimationOutcome.failed(ERR_INVALID_DATA, record.get_error())
	var times: PackedFloat64Array = PackedFloat64Array()
	for t: int in record.tracks.size():
		if scope.is_empty() or t in scope:
			times.append_array(record.tracks[t].original)
	times.sort()
	var source: PackedFloat64Array = PackedFloat64Array()
	for time: float in times:
		if source.is_empty() or source[source.size() - 1] != time:
			source.append(time)
	var map: DragimationTimeMap = record.get_map()
	var playback: PackedFloat64Array = PackedFloat64Array()
	for time: float in source:
		playback.append(map.playback_at(time))
	return DragimationOutcome.ok({"source": source, "playback": playback})


## Plans moving beat index (see [method beats]) to playback time moved_to:
## the spans to the neighbouring beats stretch, the order is kept, beats
## after the next one keep their time (the last beat moves the clip's end).
static func move_beat(
	animation: Animation, index: int, moved_to: float, scope: PackedInt32Array = PackedInt32Array()
) -> DragimationOutcome:
	var found: DragimationOutcome = beats(animation, scope)
	if not found.is_ok():
		return found
	var playback: PackedFloat64Array = found.value.playback
	if index < 0 or index >= playback.size():
		return DragimationOutcome.failed(
			ERR_PARAMETER_RANGE_ERROR,
			"there is no beat %d (the timing has %d)" % [index, playback.size()]
		)
	return _warp(animation, playback, index, moved_to, scope, "move beat")


## Plans resetting beat index: it goes back to its original place between the
## neighbouring beats (their spacing as authored), which stay where they are.
static func reset_beat(
	animation: Animation, index: int, scope: PackedInt32Array = PackedInt32Array()
) -> DragimationOutcome:
	var found: DragimationOutcome = beats(animation, scope)
	if not found.is_ok():
		return found
	var source: PackedFloat64Array = found.value.source
	var playback: PackedFloat64Array = found.value.playback
	var n: int = source.size()
	if index < 0 or index >= n:
		return DragimationOutcome.failed(
			ERR_PARAMETER_RANGE_ERROR, "there is no beat %d (the timing has %d)" % [index, n]
		)
	var to: float = source[index]
	if index > 0 and index < n - 1:
		var u: float = (source[index] - source[index - 1]) / (source[index + 1] - source[index - 1])
		to = playback[index - 1] + u * (playback[index + 1] - playback[index - 1])
	elif index > 0:
		to = playback[index - 1] + (source[index] - source[index - 1])
	elif index < n - 1:
		to = playback[index + 1] - (source[index + 1] - source[index])
	return _warp(animation, playback, index, to, scope, "reset beat")


## Carries out a pass: the retime and the record after it. Refused, with
## nothing changed, when the animation is no longer as the pass was planned
## on (the retimer's check, made before any key is touched).
static func apply(animation: Animation, timing_pass: Dictionary) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	if not timing_pass.moves:
		return outcome
	var removed: Array = timing_pass.removed
	var found: Array[int] = []
	for key: Dictionary in removed:
		var index: int = animation.track_find_key(key.track, key.time, Animation.FIND_MODE_EXACT)
		if index < 0:
			return outcome.refuse(
				ERR_INVALID_DATA,
				"The animation changed since this timing was planned; nothing was moved."
			)
		found.append(index)
	# The in-betweens a reset removes go first: the plan's keys are the others.
	for i: int in range(removed.size() - 1, -1, -1):
		animation.track_remove_key(removed[i].track, found[i])
	var applied: DragimationOutcome = DragimationRetimer.apply(animation, timing_pass.plan)
	if not applied.is_ok():
		for key: Dictionary in removed:
			animation.track_insert_key(key.track, key.time, key.value, key.transition)
		return applied
	InbetweenKeys.apply(animation, timing_pass.added)
	_restore(animation, timing_pass.after)
	return outcome


## Takes a pass back: every key, the length and the record as they were.
static func revert(animation: Animation, timing_pass: Dictionary) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	if not timing_pass.moves:
		return outcome
	InbetweenKeys.revert(animation, timing_pass.added)
	var reverted: DragimationOutcome = DragimationRetimer.revert(animation, timing_pass.plan)
	if not reverted.is_ok():
		InbetweenKeys.apply(animation, timing_pass.added)
		return reverted
	for key: Dictionary in timing_pass.removed:
		animation.track_insert_key(key.track, key.time, key.value, key.transition)
	_restore(animation, timing_pass.before)
	return outcome


static func _warp(
	animation: Animation,
	playback: PackedFloat64Array,
	index: int,
	to: float,
	scope: PackedInt32Array,
	technique: String
) -> DragimationOutcome:
	var n: int = playback.size()
	var before: float = playback[index - 1] if index > 0 else NAN
	var after: float = playback[index + 1] if index < n - 1 else NAN
	var warp: DragimationOutcome = TimeMapOps.move_beat(before, playback[index], after, to)
	if not warp.is_ok():
		return warp
	return plan(
		animation,
		warp.value,
		{"scope": scope, "technique": technique, "settings": {"beat": index, "to": to}}
	)


static func _check_options(options: Dictionary) -> String:
	var types: Dictionary = {
		"scope": [TYPE_PACKED_INT32_ARRAY],
		"technique": [TYPE_STRING],
		"settings": [TYPE_DICTIONARY],
		"snap_step": [TYPE_FLOAT, TYPE_INT],
		"restart": [TYPE_BOOL],
		"restart_how": [TYPE_STRING],
		"inbetweens": [TYPE_FLOAT, TYPE_INT],
		"inbetween_step": [TYPE_FLOAT, TYPE_INT],
		"holds": [TYPE_PACKED_FLOAT64_ARRAY],
	}
	for key: Variant in options:
		if not types.has(key):
			return "unknown retime option '%s'" % key
		if not typeof(options[key]) in types[key]:
			return (
				"the retime option '%s' has the wrong type (%s)"
				% [key, type_string(typeof(options[key]))]
			)
	var snap: float = options.get("snap_step", 0.0)
	if not is_finite(snap) or snap < 0.0:
		return "the snap step must be 0 (off) or a positive number of seconds"
	return ""


## Why record, the kept timing of animation, cannot be carried on by
## another pass: it could not be read, or animation's keys are no longer the
## ones it was recorded on (changed by hand); "" when it can (an empty record
## can). A plan refuses such a record unless "restart" is given.
static func record_problem(record: DragimationTiming, animation: Animation) -> String:
	var problem: String = record.get_error()
	if problem.is_empty() and not record.is_empty() and record.check(animation) != OK:
		problem = record.get_error()
	return problem


# The record a pass carries on: value {"timing", "note"}; a record that
# cannot be carried on is refused unless restart (how: the words that ask
# for the restart).
static func _timing_for(animation: Animation, restart: bool, how: String) -> DragimationOutcome:
	if animation == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation to retime")
	var record: DragimationTiming = DragimationTiming.from_animation(animation)
	var note: String = ""
	var problem: String = record_problem(record, animation)
	if not problem.is_empty():
		if not restart:
			return (
				DragimationOutcome
				. failed(
					ERR_INVALID_DATA,
					(
						(
							"%s; refused so that resetting the timing stays exact (to drop the recorded timing "
							+ "and start a new one from the keys as they are now, %s)"
						)
						% [problem, how]
					)
				)
			)
		note = (
			"the recorded timing was dropped (%s); a new timing starts from the keys as they are now"
			% problem
		)
		record = DragimationTiming.from_keys(animation)
	record.follow_paths(animation)
	return DragimationOutcome.ok({"timing": record, "note": note})


static func _stored(animation: Animation) -> Variant:
	if animation.has_meta(DragimationTiming.META_KEY):
		var data: Variant = animation.get_meta(DragimationTiming.META_KEY)
		return data.duplicate(true) if data is Dictionary else data
	return null


static func _restore(animation: Animation, data: Variant) -> void:
	DragimationTiming.write_data(animation, data)


static func _done(
	retime_plan: DragimationRetimePlan, before: Variant, after: Variant, moves: bool, note: String
) -> DragimationOutcome:
	return (
		DragimationOutcome
		. ok(
			{
				"plan": retime_plan,
				"added": [],
				"removed": [],
				"before": before,
				"after": after,
				"moves": moves,
				"note": note,
			}
		)
	)
