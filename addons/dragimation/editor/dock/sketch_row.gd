@tool
extends HBoxContainer
## The dock's Sketching buttons: Apply sketch (Enter in the viewport) while a
## stroke waits whose salient points match the path's, Clear (Escape) while
## there is a stroke; both are disabled with nothing to apply or clear.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")

## Retimes by the waiting stroke.
var apply: Button
## Drops the stroke.
var clear: Button

var _tool: DragimationTool


func _init(tool: DragimationTool) -> void:
	_tool = tool
	apply = Button.new()
	apply.text = "Apply sketch"
	apply.tooltip_text = "Retime by the stroke (Enter in the viewport)."
	apply.pressed.connect(_on_apply_pressed)
	add_child(apply)
	clear = Button.new()
	clear.text = "Clear"
	clear.tooltip_text = "Drop the stroke (Escape in the viewport)."
	clear.pressed.connect(_tool.cancel)
	add_child(clear)
	refresh()


## Enables what there is something for.
func refresh() -> void:
	var sketch: RefCounted = _tool.techniques.sketch
	apply.disabled = not sketch.is_matched()
	clear.disabled = not (sketch.has_stroke() or sketch.is_drawing())


func _on_apply_pressed() -> void:
	_tool.apply_sketch()
	refresh()
