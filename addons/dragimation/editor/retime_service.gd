@tool
extends RefCounted
## The one way a technique's time map becomes a retime in the editor, for
## every technique: the plan (all keys or none), snapped to frames when set,
## one named undo step, then the review loop. A refused plan puts the scene
## back through the controller that performed it.

signal committed(animation: Animation)
signal refused(message: String)

const RetimeAction := preload("res://addons/dragimation/editor/retime_action.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const ReviewLoop := preload("res://addons/dragimation/timing/review_loop.gd")

## The undo manager commits go through (null: applied without an undo step).
var undo_redo: EditorUndoRedoManager
## The result looping after a commit, until the next press.
var review: ReviewLoop = ReviewLoop.new()


## Retimes animation_name of player by map as one undo step and starts the
## review. controller: the technique controller that performed map.
func commit(
	player: AnimationPlayer,
	animation_name: StringName,
	map: DragimationTimeMap,
	controller: RefCounted
) -> Error:
	var animation: Animation = player.get_animation(animation_name)
	var snap: float = animation.step if bool(Settings.value("snap_to_frames")) else 0.0
	var result: DragimationRetimePlan = DragimationRetimer.plan(animation, map, snap)
	if not result.is_ok():
		controller.put_back()
		refused.emit(result.message)
		return result.error
	var action: RefCounted = RetimeAction.new(animation, result)
	if undo_redo != null:
		undo_redo.create_action(
			"Dragimation: retime '%s'" % animation_name, UndoRedo.MERGE_DISABLE, player
		)
		undo_redo.add_do_method(action, &"apply")
		undo_redo.add_undo_method(action, &"revert")
		undo_redo.commit_action(true)
	else:
		action.apply()
	committed.emit(animation)
	review.start(player, animation_name)
	return OK
