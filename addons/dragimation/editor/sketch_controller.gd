@tool
extends RefCounted
## Sketching in the editor (Terra & Metoyer, paper 4.1): the stroke is drawn
## anywhere in the viewport, then matched to the motion path by salient
## points that can be fixed by hand before Apply. Drag a numbered point to
## move it, Ctrl+click a curve to add one, right-click a point to remove it;
## Enter applies, Escape drops the stroke. Apply hands the time map to the
## tool, so it retimes, undoes and reviews like Dragimation.

const PathOverlay := preload("res://addons/dragimation/editor/path_overlay.gd")
## How close a click must be to a salient point or a curve, in pixels.
const PICK_RADIUS: float = 12.0
const PATH := DragimationSketchPerformance.Which.PATH
const STROKE := DragimationSketchPerformance.Which.STROKE

var _tool: RefCounted
var _sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
## The salient point being moved: Vector2i(curve, number), x < 0 when none.
var _moving: Vector2i = Vector2i(-1, -1)
var _view_key: Variant = null


func _init(tool: RefCounted) -> void:
	_tool = tool
	_tool.sketcher = weakref(self)


## Handles a viewport event while the tool is in Sketching mode. Returns
## true when it used the event.
func gui_input(event: InputEvent, to_screen: Callable, view_key: Variant) -> bool:
	if event is InputEventKey:
		return _key(event)
	if event is InputEventMouseButton:
		if event.pressed:
			return _press(event, to_screen, view_key)
		# Only the left button draws and moves points; the others stay the editor's.
		return _release() if event.button_index == MOUSE_BUTTON_LEFT else false
	if event is InputEventMouseMotion:
		if _sketch.is_drawing():
			_sketch.motion(event.position, _tool.clock.call(), _tool.burst.call())
			return true
		if _moving.x >= 0:
			_sketch.move_salient(_moving.x, _moving.y, event.position)
			_report()
			return true
	return false


## True when a finished stroke waits for Apply.
func has_stroke() -> bool:
	return _sketch.has_stroke()


## True while the pen is down.
func is_drawing() -> bool:
	return _sketch.is_drawing()


## The performance (for tests and the dock's status).
func get_sketch() -> DragimationSketchPerformance:
	return _sketch


## Retimes by the stroke. False (with the tool's message set) when the
## salient points do not match or there is nothing to apply.
func apply() -> bool:
	var animation: Animation = _tool.get_animation()
	if animation == null or not has_stroke():
		_tool._refuse_action("Draw a stroke in the viewport first, then apply.")
		return false
	_sketch.acting_speed = _tool.Settings.value("acting_speed")
	var map: DragimationTimeMap = _sketch.finish(0.0, animation.length)
	if map == null:
		_tool._refuse_action("Nothing was retimed: %s" % _sketch.error)
		return false
	_tool.apply_map(map, _tool.current_time())
	return true


## Drops the stroke; the animation is not touched.
func cancel() -> void:
	if has_stroke() or _sketch.is_drawing():
		_sketch.cancel()
		_moving = Vector2i(-1, -1)
		_tool._say("Sketch cleared; nothing changed.", false)


## The path colour while a stroke waits: green when the salient points
## match, red when not; fallback otherwise.
func path_color(fallback: Color) -> Color:
	return PathOverlay.sketch_color(_sketch, fallback)


## Draws the stroke and the numbered salient points of both curves.
func draw(overlay: Control, to_screen: Callable, view_key: Variant) -> void:
	if has_stroke() and view_key != _view_key:
		_sketch.reproject(_tool._project(to_screen, view_key))
		_view_key = view_key
	PathOverlay.draw_sketch(overlay, _sketch)


func _key(event: InputEventKey) -> bool:
	if not event.pressed or event.echo:
		return false
	if event.keycode == KEY_ESCAPE and (has_stroke() or _sketch.is_drawing()):
		cancel()
		return true
	if event.keycode in [KEY_ENTER, KEY_KP_ENTER] and has_stroke():
		apply()
		return true
	return false


func _release() -> bool:
	if _sketch.is_drawing():
		if _sketch.end_stroke():
			_report()
		else:
			_tool._say("Nothing to match: %s" % _sketch.error, false)
		return true
	var was_moving: bool = _moving.x >= 0
	_moving = Vector2i(-1, -1)
	return was_moving


func _press(event: InputEventMouseButton, to_screen: Callable, view_key: Variant) -> bool:
	var hit: Vector2i = (
		_sketch.salient_under(event.position, PICK_RADIUS) if has_stroke() else Vector2i(-1, -1)
	)
	if has_stroke() and event.button_index == MOUSE_BUTTON_RIGHT:
		if hit.x >= 0:
			_sketch.remove_salient(hit.x, hit.y)
			_report()
		return hit.x >= 0
	if event.button_index != MOUSE_BUTTON_LEFT:
		return false
	if has_stroke():
		if event.ctrl_pressed or event.meta_pressed:
			var added: bool = _sketch.add_salient_at(event.position, PICK_RADIUS)
			if added:
				_report()
			return added
		if hit.x >= 0:
			_moving = hit
			return true
	return _begin_stroke(event.position, to_screen, view_key)


func _begin_stroke(pen: Vector2, to_screen: Callable, view_key: Variant) -> bool:
	_tool._stop_review()
	if not _tool._can_perform("There is no motion path."):
		return false
	var data: Dictionary = _tool.path()
	_sketch.threshold = _tool.Settings.value("sketch_threshold_px")
	if not _sketch.setup(data.times, _tool._project(to_screen, view_key)):
		_tool._refuse_action("Cannot sketch this path: %s" % _sketch.error)
		return false
	_view_key = view_key
	_sketch.begin(pen, _tool.clock.call(), _tool.burst.call())
	_tool._say("Drawing: release to match the stroke to the path.", false)
	return true


# The dock says how far the match is from green and what to do about it.
func _report() -> void:
	var on_path: int = _sketch.get_salient(PATH).size()
	var on_stroke: int = _sketch.get_salient(STROKE).size()
	if _sketch.is_matched():
		_tool._say(
			"Matched: %d salient points on each curve. Enter (or Apply) retimes." % on_path, false
		)
		return
	var fix: String = (
		"remove %d from the stroke" % (on_stroke - on_path)
		if on_stroke > on_path
		else "add %d to the stroke" % (on_path - on_stroke)
	)
	_tool._say(
		(
			(
				"Path %d, stroke %d salient points: %s or change the path's "
				+ "(drag moves, Ctrl+click adds, right-click removes)."
			)
			% [on_path, on_stroke, fix]
		),
		true
	)
