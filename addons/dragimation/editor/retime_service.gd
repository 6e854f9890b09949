@tool
extends RefCounted
## The one way a timing changes in the editor: a technique's time map, a
## beat moved or reset, the whole timing reset, or a kept timing applied to
## another clip. Each is planned with TimingPass (the retime, all keys or
## none, and the clip's kept timing after it), snapped to frames when set,
## over the tracks in scope, and committed as one named undo step; a
## performance then starts the review loop. A refused performance puts the
## scene back through the controller that performed it. A performance's
## commit says how it went with signals (the tool's status line); the dock's
## edits return an outcome, whose words the dock shows beside the control.

signal committed(animation: Animation)
## A performance's map was refused; nothing changed.
signal refused(message: String)
## Something the user should know about a performance's commit that went through.
signal noted(message: String)

const PassAction := preload("res://addons/dragimation/editor/timing_pass_action.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const ReviewLoop := preload("res://addons/dragimation/techniques/review_loop.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const TimingReuse := preload("res://addons/dragimation/kept_timing/timing_reuse.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")
const PlannedPass := preload("res://addons/dragimation/kept_timing/planned_pass.gd")
const TrackChoice := preload("res://addons/dragimation/editor/track_choice.gd")

## The undo manager commits go through (null: applied without an undo step).
var undo_redo: EditorUndoRedoManager
## The result looping after a commit, until the next press.
var review: ReviewLoop = ReviewLoop.new()
## Which tracks every change works on (the feature's, the checked ones...).
var choice: TrackChoice = TrackChoice.new()


## Retimes animation_name of player by map (performed by technique) as one
## undo step and starts the review. controller: the technique controller
## that performed map. When the keys were changed by hand since the kept
## timing, that timing is dropped and a new one starts (the message says so).
func commit(
	player: AnimationPlayer,
	animation_name: StringName,
	map: DragimationTimeMap,
	controller: DragimationTechniqueController,
	technique: String = "retime"
) -> Error:
	var animation: Animation = player.get_animation(animation_name)
	# The held poses belong to this map alone: taken, so no later map gets them.
	var holds: Variant = null
	if controller != null:
		holds = controller.held_poses
		controller.held_poses = PackedFloat64Array()
	var planned: DragimationOutcome = _plan_map(player, animation, map, technique, {}, true, holds)
	if not planned.is_ok():
		if controller != null:
			controller.put_back()
		refused.emit(planned.message)
		return planned.error
	var notes: String = _commit(
		player, animation, planned.value, "Dragimation: retime '%s'" % animation_name
	)
	if not notes.is_empty():
		noted.emit(notes)
	# The loop ends with the scene's own pose, which the performer remembers.
	var put_back: Callable = Callable(controller, &"put_back") if controller != null else Callable()
	review.start(player, animation_name, put_back)
	return OK


## Moves beat index (BeatEdits.beats over the scope) to playback time to
## (snapped to frames when set). The outcome's value is what to say of it
## ("" or a note).
func move_beat(
	player: AnimationPlayer, animation_name: StringName, index: int, to: float
) -> DragimationOutcome:
	var found: DragimationOutcome = _edit_target(player, animation_name)
	if found.is_ok():
		found = BeatEdits.move_beat(found.value.animation, index, to, _beat_options(found.value))
	return _commit_planned(player, animation_name, found, "Dragimation: move beat")


## Puts beat index back between its neighbours as authored.
func reset_beat(
	player: AnimationPlayer, animation_name: StringName, index: int
) -> DragimationOutcome:
	var found: DragimationOutcome = _edit_target(player, animation_name)
	if found.is_ok():
		found = BeatEdits.reset_beat(found.value.animation, index, _beat_options(found.value))
	return _commit_planned(player, animation_name, found, "Dragimation: reset beat")


## Puts every key back exactly where it was before the first timing and
## drops the kept timing.
func reset_all(player: AnimationPlayer, animation_name: StringName) -> DragimationOutcome:
	var found: DragimationOutcome = _edit_target(player, animation_name, false)
	if found.is_ok():
		found = TimingPass.reset_all(found.value.animation)
	return _commit_planned(player, animation_name, found, "Dragimation: reset timing")


## Applies the kept timing of from_name to to_name (both of player) as a
## pass of its own. A clip of another length gets the map scaled to its
## length (source and playback alike). The outcome's value says what was
## done (and the scale).
func apply_timing_to(
	player: AnimationPlayer, from_name: StringName, to_name: StringName
) -> DragimationOutcome:
	var found: DragimationOutcome = _reuse(player, from_name, to_name)
	if not found.is_ok():
		return found
	var reuse: TimingReuse = found.value
	var settings: Dictionary = {"from": String(from_name), "scale": reuse.factor}
	var planned: DragimationOutcome = _plan_map(
		player, player.get_animation(to_name), reuse.map, "reuse", settings, false
	)
	var name: String = "Dragimation: apply the timing of '%s' to '%s'" % [from_name, to_name]
	var done: DragimationOutcome = _commit_planned(player, to_name, planned, name)
	if not done.is_ok():
		return done
	var said: PackedStringArray = ["Applied the timing of '%s' to '%s'." % [from_name, to_name]]
	if reuse.factor != 1.0:
		said.append(
			(
				"The timing of '%s' (%.3f s) was scaled to the length of '%s' (%.3f s)."
				% [from_name, reuse.from_length, to_name, player.get_animation(to_name).length]
			)
		)
	if not String(done.value).is_empty():
		said.append(done.value)
	return DragimationOutcome.ok(" ".join(said))


# Plans map on animation with the options the settings give: scope, snap,
# the loop's length kept, the acted in-betweens, held poses.
func _plan_map(
	player: AnimationPlayer,
	animation: Animation,
	map: DragimationTimeMap,
	technique: String,
	settings: Dictionary,
	restart: bool,
	holds: Variant = null
) -> DragimationOutcome:
	var found: DragimationOutcome = choice.scope(player, animation)
	if not found.is_ok():
		return found
	var options: PassOptions = PassOptions.new()
	options.scope = found.value
	options.technique = technique
	options.restart = restart
	options.settings = settings.duplicate()
	for name: String in ["k", "acting_speed", "snap_to_frames", "time_tracks"]:
		options.settings[name] = Settings.value(name)
	if bool(Settings.value("snap_to_frames")):
		options.snap_step = BeatEdits.frame_of(animation)
	if bool(Settings.value("keep_inbetweens")):
		options.inbetweens = true
		options.inbetween_tolerance = float(Settings.value("inbetween_tolerance_s"))
		options.settings.inbetween_tolerance_s = options.inbetween_tolerance
	if holds is PackedFloat64Array and not (holds as PackedFloat64Array).is_empty():
		options.holds = holds
		options.settings.held_poses = (holds as PackedFloat64Array).size()
	if animation.loop_mode != Animation.LOOP_NONE and bool(Settings.value("keep_loop_length")):
		options.keep_length = true
		options.settings.keep_loop_length = true
	return TimingPass.plan(animation, map, options)


# The options of a beat edit: the scope, and the snap when set.
func _beat_options(target: Dictionary) -> PassOptions:
	var options: PassOptions = PassOptions.new()
	options.scope = target.tracks
	if bool(Settings.value("snap_to_frames")):
		options.snap_step = BeatEdits.frame_of(target.animation)
	return options


# Commits a dock edit's plan; the outcome's value is what to say of it.
func _commit_planned(
	player: AnimationPlayer,
	animation_name: StringName,
	planned: DragimationOutcome,
	action_name: String
) -> DragimationOutcome:
	if not planned.is_ok():
		choice.note = ""
		return planned
	var animation: Animation = player.get_animation(animation_name)
	return DragimationOutcome.ok(_commit(player, animation, planned.value, action_name))


# The animation an edit works on and its scope: value {"animation",
# "tracks"} (no tracks unless scoped: a reset puts every track back, whatever
# the scope); stops the review (the edit shows its result).
func _edit_target(
	player: AnimationPlayer, animation_name: StringName, scoped: bool = true
) -> DragimationOutcome:
	review.stop()
	if player == null or not player.has_animation(animation_name):
		return DragimationOutcome.failed(
			ERR_DOES_NOT_EXIST, "Pick an animation to edit its timing."
		)
	var animation: Animation = player.get_animation(animation_name)
	var editable: DragimationOutcome = DragimationRetimer.check_editable(animation)
	if not editable.is_ok():
		return editable
	if not scoped:
		return DragimationOutcome.ok({"animation": animation, "tracks": PackedInt32Array()})
	var found: DragimationOutcome = choice.scope(player, animation)
	if not found.is_ok():
		return found
	return DragimationOutcome.ok({"animation": animation, "tracks": found.value})


# The kept timing of from_name as a map for to_name (a TimingReuse).
func _reuse(
	player: AnimationPlayer, from_name: StringName, to_name: StringName
) -> DragimationOutcome:
	var found: DragimationOutcome = _edit_target(player, from_name, false)
	if not found.is_ok():
		return found
	var target: Animation = player.get_animation(to_name) if player.has_animation(to_name) else null
	if from_name == to_name or target == null:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "Pick another animation of the same player."
		)
	var editable: DragimationOutcome = DragimationRetimer.check_editable(target)
	if not editable.is_ok():
		return editable
	var reuse: DragimationOutcome = TimingReuse.of(found.value.animation, target)
	# Before the scope: its words would ask to check tracks there are none of.
	if reuse.is_ok() and target.get_track_count() == 0:
		return DragimationOutcome.failed(
			ERR_DOES_NOT_EXIST, "'%s' has no tracks to retime." % to_name
		)
	return reuse.with_context("'%s'" % from_name)


# Commits timing_pass as one undo step; returns what to say of it ("": nothing).
func _commit(
	player: AnimationPlayer, animation: Animation, timing_pass: PlannedPass, action_name: String
) -> String:
	if timing_pass.moves:
		var action: RefCounted = PassAction.new(animation, timing_pass)
		if undo_redo != null:
			undo_redo.create_action(action_name, UndoRedo.MERGE_DISABLE, player)
			undo_redo.add_do_method(action, &"apply")
			undo_redo.add_undo_method(action, &"revert")
			undo_redo.commit_action(true)
		else:
			action.apply()
	# Taken before committed: the panel's refresh asks for a scope again.
	var scope_note: String = choice.note
	choice.note = ""
	committed.emit(animation)
	var notes: PackedStringArray = PackedStringArray()
	if not scope_note.is_empty():
		notes.append(scope_note)
	var note: String = timing_pass.note
	if not note.is_empty():
		notes.append(note[0].to_upper() + note.substr(1) + ".")
	return " ".join(notes)
