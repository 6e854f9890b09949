@tool
extends RefCounted
## A feature's path, its frame ticks and its keys (PathOverlay.build) kept in a
## canvas item of their own under a view's overlay and drawn behind what the
## overlay draws itself (the current point): the overlay's redraw at every
## drag event does not record them again. They are recorded anew only when
## they, their colour or the overlay change.

const PathOverlay := preload("res://addons/dragimation/view/path_overlay.gd")

var _item: RID = RID()
var _parent: RID = RID()
var _shown: Array = []
var _visible: bool = false


func _notification(what: int) -> void:
	if what == NOTIFICATION_PREDELETE and _item.is_valid():
		RenderingServer.free_rid(_item)


## Shows drawables in color under overlay; version names the drawables (a
## new one is recorded, the one shown is left as it is).
func show(overlay: CanvasItem, drawables: Dictionary, version: int, color: Color) -> void:
	if not _item.is_valid():
		_item = RenderingServer.canvas_item_create()
		RenderingServer.canvas_item_set_draw_behind_parent(_item, true)
	var parent: RID = overlay.get_canvas_item()
	if parent != _parent:
		RenderingServer.canvas_item_set_parent(_item, parent)
		_parent = parent
	if not _visible:
		RenderingServer.canvas_item_set_visible(_item, true)
		_visible = true
	var shown: Array = [version, color]
	if shown == _shown:
		return
	RenderingServer.canvas_item_clear(_item)
	PathOverlay.record_path(_item, drawables, color)
	_shown = shown


## Hides what it shows (the overlay has nothing of the path to show).
func hide() -> void:
	if _item.is_valid() and _visible:
		RenderingServer.canvas_item_set_visible(_item, false)
		_visible = false
