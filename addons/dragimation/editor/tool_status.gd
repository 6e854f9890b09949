@tool
extends RefCounted
## What the tool tells the user, and when it refuses: one status line (what
## blocks timing the target, or a note), refusals of something the user just
## did, and the checks a press passes before a performance starts on the
## target, each saying why not when it fails. A refusal of something done in
## the viewport is also a toast, where the eye is (the viewport); one done in
## the dock is said on the dock's line beside the control, and only there.

## The status line changed ("" clears it).
signal said(text: String, is_error: bool)
## Something the user just did in the viewport cannot go on (a toast); the
## line says why too.
signal refused(text: String)

const TargetFinder := preload("res://addons/dragimation/editor/target_finder.gd")
const FeaturePath := preload("res://addons/dragimation/editor/feature_path.gd")

## The last line said, and whether it says a problem.
var text: String = ""
var is_error: bool = false
## True while the tool handles a viewport event (its refusals are toasts).
var in_viewport: bool = false

var _path: FeaturePath


## path: the tool's feature path, which the checks read.
func _init(path: FeaturePath) -> void:
	_path = path


## Shows line on the status line (error: as a problem).
func say(line: String, error: bool) -> void:
	text = line
	is_error = error
	said.emit(line, error)


## Refuses what the user just did and says why.
func refuse(line: String) -> void:
	say(line, true)
	if in_viewport:
		refused.emit(line)


# Ok when nothing blocks timing animation (animation_name of player) on
# feature; else refused saying what does. A path not sampled yet is taken to
# move.
func _blocking(
	feature: Node, player: AnimationPlayer, animation: Animation, animation_name: StringName
) -> DragimationOutcome:
	var moves: bool = not _path.is_sampled() or _path.points.size() < 2
	moves = moves or _path.world_length() > 1e-6
	return TargetFinder.check(feature, player, animation, animation_name, moves)


## Says what blocks timing the target, or clears the line; without a feature
## there is nothing wrong yet, only what to do.
func show_blocking(
	feature: Node, player: AnimationPlayer, animation: Animation, animation_name: StringName
) -> void:
	var blocked: DragimationOutcome = _blocking(feature, player, animation, animation_name)
	say(blocked.message, not blocked.is_ok() and feature != null)


## Whether animation exists and may be retimed; refuses why not (missing:
## the words when there is no animation).
func editable(animation: Animation, missing: String) -> bool:
	if animation == null:
		if not missing.is_empty():
			refuse(missing)
		return false
	var editable: DragimationOutcome = DragimationRetimer.check_editable(animation)
	if not editable.is_ok():
		refuse(editable.message)
	return editable.is_ok()


## Whether a performance may start on the target, whose path the caller has
## sampled; says why not (a refusal for an animation that cannot be edited,
## the blocking problem or no_path otherwise).
func may_perform(
	feature: Node,
	player: AnimationPlayer,
	animation: Animation,
	animation_name: StringName,
	no_path: String
) -> bool:
	var blocked: DragimationOutcome = _blocking(feature, player, animation, animation_name)
	if not blocked.is_ok():
		say(blocked.message, true)
		return false
	if _path.points.size() < 2:
		say(no_path, true)
		return false
	return true
