@tool
extends RefCounted
## One timing pass as an undo step (TimingPass: the retime and the kept
## timing after it): do applies it, undo reverts every key, the length and
## the record exactly.

const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const PlannedPass := preload("res://addons/dragimation/kept_timing/planned_pass.gd")

var _animation: Animation
var _pass: PlannedPass


func _init(animation: Animation, timing_pass: PlannedPass) -> void:
	_animation = animation
	_pass = timing_pass


## Applies the pass (the undo step's do).
func apply() -> void:
	var outcome: DragimationOutcome = TimingPass.apply(_animation, _pass)
	if not outcome.is_ok():
		push_error("Dragimation: " + outcome.message)


## Takes it back (the undo step's undo).
func revert() -> void:
	var outcome: DragimationOutcome = TimingPass.revert(_animation, _pass)
	if not outcome.is_ok():
		push_error("Dragimation: " + outcome.message)
