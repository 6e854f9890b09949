@tool
extends RefCounted
## Nothing the tool shows in the scene is saved. A performance in progress
## (the scene follows the pointer) and the review loop pose the scene at
## another time of the animation than the scene's own; every way the editor
## saves a scene (Save, Save All, save before running, autosave, saving on
## close) first asks the plugins to apply their changes (EditorPlugin
## _apply_changes), and then the scene's own pose is put back: the
## assigned animation, its playhead and every animated value as they were
## before the take. Once the save is over, what was shown is shown again.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")

var _tool: DragimationTool
var _showing_again: bool = false


func _init(tool: DragimationTool) -> void:
	_tool = tool


## Puts the scene's own pose back before a save, and shows the performance
## or the review again right after it (deferred: the save runs first).
func before_save() -> void:
	var shown: bool = false
	for controller: RefCounted in [_tool.techniques.drag, _tool.techniques.scrub]:
		if controller.is_performing():
			controller.put_back()
			shown = true
	if _tool.is_reviewing():
		_tool.service.review.put_back()
		shown = true
	if shown and not _showing_again:
		_showing_again = true
		_show_again.call_deferred()


func _show_again() -> void:
	_showing_again = false
	_tool.techniques.drag.show_again()
	_tool.techniques.scrub.show_again()
	_tool.service.review.show_again()
