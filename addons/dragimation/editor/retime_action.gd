@tool
extends RefCounted
## One retime as an undo step: do applies the plan, undo reverts it exactly.

var _animation: Animation
var _plan: Dictionary


func _init(animation: Animation, retime_plan: Dictionary) -> void:
	_animation = animation
	_plan = retime_plan


## Applies the retime (the undo step's do).
func apply() -> void:
	DragimationRetimer.apply(_animation, _plan)


## Takes it back (the undo step's undo).
func revert() -> void:
	DragimationRetimer.revert(_animation, _plan)
