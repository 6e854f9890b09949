extends RefCounted
## A retime that keeps the timing: plans a time map's retime of an animation
## (over a scope of tracks) together with the animation's DragimationTiming
## record after it, so that applying both is one step and reverting it gives
## back every key and the record as they were (the editor's undo step); and
## the reset of the whole timing. Every change of a kept timing, from every
## technique, the dock (beat_edits.gd, timing_reuse.gd) and the command line,
## is planned here. Runtime-safe: no editor API.
##
## Plans are DragimationOutcome whose value, when OK, is a PlannedPass.

const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")
const PlannedPass := preload("res://addons/dragimation/kept_timing/planned_pass.gd")
const PassRecord := preload("res://addons/dragimation/kept_timing/pass_record.gd")
const ResetPlan := preload("res://addons/dragimation/kept_timing/reset_plan.gd")
const TrackMatch := preload("res://addons/dragimation/kept_timing/track_match.gd")
const InbetweenKeys := preload("res://addons/dragimation/retime/inbetween_keys.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const KeyCopy := preload("res://addons/dragimation/retime/key_copy.gd")
const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")


## Plans map (finalized, in the clip's time as it plays now) on animation as
## options ask (null: every track, nothing else). Every track in scope moves
## from where it is now by map (see DragimationRetimer.plan for the keys and
## the length); the others keep every key.
static func plan(
	animation: Animation, map: DragimationTimeMap, options: PassOptions = null
) -> DragimationOutcome:
	var asked: PassOptions = options if options != null else PassOptions.new()
	var usable: DragimationOutcome = asked.check()
	if not usable.is_ok():
		return usable
	var kept: DragimationOutcome = _timing_for(animation, asked)
	if not kept.is_ok():
		return kept
	var record: DragimationTiming = kept.value.record
	var matched: TrackMatch = kept.value.matched
	if asked.keep_length:
		var fitted: DragimationOutcome = TimeMapOps.keep_length(map, animation.length)
		if not fitted.is_ok():
			return fitted.with_context("cannot keep the clip's length")
		map = fitted.value
	var retime_plan: DragimationRetimePlan = DragimationRetimer.plan(
		animation, map, asked.snap_step, asked.scope
	)
	if not retime_plan.is_ok():
		return DragimationOutcome.failed(retime_plan.error, retime_plan.message)
	var added: Array[KeyCopy] = []
	if asked.inbetweens:
		var step: float = asked.inbetween_step
		if step <= 0.0:
			step = animation.step if animation.step > 0.0 else 1.0 / 30.0
		var found: DragimationOutcome = InbetweenKeys.plan(
			animation, map, retime_plan, asked.inbetween_tolerance, step
		)
		if not found.is_ok():
			return found
		added = found.value
	if not asked.holds.is_empty():
		var held: DragimationOutcome = HeldPoses.plan(animation, map, retime_plan, asked.holds)
		if not held.is_ok():
			return held
		added = HeldPoses.merge(added, held.value)
	var out: PlannedPass = PlannedPass.new()
	out.plan = retime_plan
	out.added = added
	out.before = _stored(animation)
	out.after = out.before
	out.moves = retime_plan.moves() or not added.is_empty()
	out.note = kept.value.note
	if out.moves:
		var next: DragimationOutcome = record.with_pass(
			animation, matched, retime_plan, map, _summary(animation, retime_plan, asked), added
		)
		if not next.is_ok():
			return next
		out.after = (next.value as DragimationTiming).to_data()
	return DragimationOutcome.ok(out)


## Plans putting every key back where it was before the first timing, and
## removing the record.
static func reset_all(animation: Animation) -> DragimationOutcome:
	if animation == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation to reset")
	var read: DragimationOutcome = DragimationTiming.read(animation)
	if not read.is_ok():
		return read
	var record: DragimationTiming = read.value
	if record.is_empty():
		return DragimationOutcome.failed(
			ERR_DOES_NOT_EXIST, "the animation has no recorded timing to reset"
		)
	var checked: DragimationOutcome = record.check(animation)
	if checked.is_ok():
		checked = ResetPlan.of(record, animation, checked.value)
	if not checked.is_ok():
		return checked.with_context("cannot reset the timing")
	var reset: ResetPlan = checked.value
	var out: PlannedPass = PlannedPass.new()
	out.plan = reset.plan
	out.removed = reset.removed
	out.before = _stored(animation)
	out.after = null
	out.moves = true
	return DragimationOutcome.ok(out)


## Carries out a pass: the retime and the record after it. Refused, with
## nothing changed, when the animation is no longer as the pass was planned
## on (the retimer's check, made before any key is touched).
static func apply(animation: Animation, planned: PlannedPass) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	if not planned.moves:
		return outcome
	for key: KeyCopy in planned.removed:
		if animation.track_find_key(key.track, key.time, Animation.FIND_MODE_EXACT) < 0:
			return outcome.refuse(
				ERR_INVALID_DATA,
				"The animation changed since this timing was planned; nothing was moved."
			)
	# The keys a reset removes go first: the plan's keys are the others.
	for i: int in range(planned.removed.size() - 1, -1, -1):
		planned.removed[i].remove_from(animation)
	var applied: DragimationOutcome = DragimationRetimer.apply(animation, planned.plan)
	if not applied.is_ok():
		for key: KeyCopy in planned.removed:
			key.insert_into(animation)
		return applied
	InbetweenKeys.apply(animation, planned.added)
	DragimationTiming.write_data(animation, planned.after)
	return outcome


## Takes a pass back: every key, the length and the record as they were.
static func revert(animation: Animation, planned: PlannedPass) -> DragimationOutcome:
	var outcome: DragimationOutcome = DragimationOutcome.new()
	if not planned.moves:
		return outcome
	InbetweenKeys.revert(animation, planned.added)
	var reverted: DragimationOutcome = DragimationRetimer.revert(animation, planned.plan)
	if not reverted.is_ok():
		InbetweenKeys.apply(animation, planned.added)
		return reverted
	for key: KeyCopy in planned.removed:
		key.insert_into(animation)
	DragimationTiming.write_data(animation, planned.before)
	return outcome


# The record a pass carries on and the match of the animation's tracks to
# it: value {"record", "matched", "note"}; a record that cannot be carried
# on (unreadable, or keys changed by hand) is refused unless asked.restart.
static func _timing_for(animation: Animation, asked: PassOptions) -> DragimationOutcome:
	if animation == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation to retime")
	var read: DragimationOutcome = DragimationTiming.read(animation)
	var checked: DragimationOutcome = read
	if read.is_ok():
		checked = (read.value as DragimationTiming).check(animation)
	var note: String = ""
	if not checked.is_ok():
		if not asked.restart:
			return (
				checked
				. with_remedy(
					(
						(
							"refused so that resetting the timing stays exact (to drop the recorded timing "
							+ "and start a new one from the keys as they are now, %s)"
						)
						% asked.restart_how
					)
				)
			)
		note = (
			checked
			. with_context("the recorded timing was dropped")
			. with_remedy("a new timing starts from the keys as they are now")
			. message
		)
		read = DragimationOutcome.ok(DragimationTiming.of_keys(animation))
		checked = (read.value as DragimationTiming).check(animation)
	return DragimationOutcome.ok({"record": read.value, "matched": checked.value, "note": note})


# The pass as the list of passes keeps it: its scope by path, each once
# (none when it timed every track).
static func _summary(
	animation: Animation, retime_plan: DragimationRetimePlan, asked: PassOptions
) -> PassRecord:
	var summary: PassRecord = PassRecord.new()
	summary.technique = asked.technique
	summary.settings = asked.settings.duplicate(true)
	if retime_plan.tracks.size() < animation.get_track_count():
		for entry: TrackRetime in retime_plan.tracks:
			if not str(entry.path) in summary.scope:
				summary.scope.append(str(entry.path))
	return summary


static func _stored(animation: Animation) -> Variant:
	if animation.has_meta(DragimationTiming.META_KEY):
		var data: Variant = animation.get_meta(DragimationTiming.META_KEY)
		return data.duplicate(true) if data is Dictionary else data
	return null
