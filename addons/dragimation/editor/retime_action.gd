@tool
extends RefCounted
## One retime as an undo step: do applies the plan, undo reverts it exactly.

var _animation: Animation
var _plan: DragimationRetimePlan


func _init(animation: Animation, retime_plan: DragimationRetimePlan) -> void:
	_animation = animation
	_plan = retime_plan


## Applies the retime (the undo step's do).
func apply() -> void:
	var outcome: DragimationOutcome = DragimationRetimer.apply(_animation, _plan)
	if not outcome.is_ok():
		push_error("Dragimation: " + outcome.message)


## Takes it back (the undo step's undo).
func revert() -> void:
	var outcome: DragimationOutcome = DragimationRetimer.revert(_animation, _plan)
	if not outcome.is_ok():
		push_error("Dragimation: " + outcome.message)
