class_name DragimationSketchController
extends DragimationTechniqueController
## Sketching's gestures (Terra & Metoyer, paper 4.1): a left press anywhere
## starts a stroke, drawn at the pace wanted; on release the salient points
## of the stroke and the path are matched, and can be fixed by hand before
## apply(): drag a numbered point to move it, Ctrl+click a curve to add one,
## right-click a point to remove it. Enter applies (finished(map)), Escape
## drops the stroke. Draws the stroke and the numbered points.

const SketchDrawing := preload("res://addons/dragimation/techniques/sketch/sketch_drawing.gd")
## How close a click must be to a salient point or a curve, in pixels.
const PICK_RADIUS: float = 12.0
const PATH := DragimationSketchPerformance.Which.PATH
const STROKE := DragimationSketchPerformance.Which.STROKE

## Salient-point prominence in pixels (see DragimationSketchPerformance.threshold).
var threshold: float = 10.0
## How near the path (px) a stroke must begin and end to re-act only that
## part (see DragimationSketchPerformance.part_reach).
var part_reach: float = 24.0

var _sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
## The salient point being moved: Vector2i(curve, number), x < 0 when none.
var _moving: Vector2i = Vector2i(-1, -1)


func pointer_event(event: InputEvent, now: float, burst: int = -1) -> bool:
	if _rejects(event, now):
		return true
	if _sketch.is_drawing():
		_mark_shift(_sketch, event, now)
	if event is InputEventKey:
		return _key(event)
	if event is InputEventMouseButton:
		if event.pressed:
			return _press(event, now, burst)
		# Only the left button draws and moves points; the others stay the front end's.
		return _release() if event.button_index == MOUSE_BUTTON_LEFT else false
	if event is InputEventMouseMotion:
		return _motion(event.position, now, burst)
	return false


## The path moved on screen (the view changed): a waiting stroke keeps its
## salient points, which follow the path.
func set_path(times: PackedFloat64Array, screen: PackedVector2Array, length: float) -> void:
	super(times, screen, length)
	if has_stroke():
		_sketch.reproject(screen)


## True when a finished stroke waits for apply().
func has_stroke() -> bool:
	return _sketch.has_stroke()


## True when a finished stroke waits whose salient points match the path's
## (apply() would retime).
func is_matched() -> bool:
	return has_stroke() and _sketch.is_matched()


## True while the pen is down.
func is_drawing() -> bool:
	return _sketch.is_drawing()


## Retimes by the waiting stroke: finished(map), or refused(message) when
## there is none or its salient points do not match (the stroke stays).
func apply() -> bool:
	if not has_stroke():
		refused.emit("Draw a stroke in the viewport first, then apply.")
		return false
	_sketch.acting_speed = acting_speed
	var map: DragimationTimeMap = _sketch.finish(0.0, _length)
	if map == null:
		refused.emit(_sketch.failure().with_context("Nothing was retimed").message)
		return false
	_moving = Vector2i(-1, -1)
	held_poses = _sketch.get_held_poses()
	finished.emit(map)
	return true


## Drops the stroke; the animation is not touched.
func cancel() -> void:
	if has_stroke() or _sketch.is_drawing():
		_sketch.cancel()
		_moving = Vector2i(-1, -1)
		said.emit("Sketch cleared; nothing changed.", false)
	super()


## The path colour while a stroke waits: green when the salient points
## match, red when not; fallback otherwise.
func path_color(fallback: Color) -> Color:
	return SketchDrawing.sketch_color(_sketch, fallback)


## Draws the stroke and the numbered salient points of both curves.
func draw(overlay: Control) -> void:
	SketchDrawing.draw_sketch(overlay, _sketch)


# A stroke being drawn or a point being moved.
func _busy() -> bool:
	return _sketch.is_drawing() or _moving.x >= 0


func _key(event: InputEventKey) -> bool:
	if event.keycode == KEY_SHIFT and _sketch.is_drawing():
		return true  # a pause with Shift held is a held pose
	if not event.pressed or event.echo:
		return false
	if event.keycode == KEY_ESCAPE and (has_stroke() or _sketch.is_drawing()):
		cancel()
		return true
	if event.keycode in [KEY_ENTER, KEY_KP_ENTER] and has_stroke():
		apply()
		return true
	return false


func _motion(at: Vector2, now: float, burst: int) -> bool:
	if _sketch.is_drawing():
		_sketch.motion(at, now, burst)
		return true
	if _moving.x >= 0:
		_sketch.move_salient(_moving.x, _moving.y, at)
		_report()
		return true
	return false


func _release() -> bool:
	if _sketch.is_drawing():
		var stroke_ok: bool = _sketch.end_stroke()
		_end_performance(stroke_ok)
		if stroke_ok:
			_report()
		else:
			said.emit(_sketch.failure().with_context("Nothing to match").message, false)
		return true
	var was_moving: bool = _moving.x >= 0
	_moving = Vector2i(-1, -1)
	return was_moving


func _press(event: InputEventMouseButton, now: float, burst: int) -> bool:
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
	return _begin_stroke(event.position, now, burst)


# The performance is the stroke, pen down to pen up; it does not move the scene.
func _begin_stroke(pen: Vector2, now: float, burst: int) -> bool:
	_sketch.threshold = threshold
	_sketch.part_reach = part_reach
	if not _sketch.setup(_times, _screen):
		refused.emit(_sketch.failure().with_context("Cannot sketch this path").message)
		return false
	_sketch.pointer_clock = pointer_clock
	if not _sketch.begin(pen, now, burst):
		refused.emit(_sketch.failure().with_context("Cannot start a stroke here").message)
		return false
	_start_performance(0.0, false)
	said.emit("Drawing: release to match the stroke to the path.", false)
	return true


# Says how far the match is from green and what to do about it.
func _report() -> void:
	var on_path: int = _sketch.get_salient(PATH).size()
	var on_stroke: int = _sketch.get_salient(STROKE).size()
	if _sketch.is_matched():
		said.emit(
			"Matched: %d salient points on each curve. Enter (or Apply) retimes." % on_path, false
		)
		return
	var fix: String = (
		"remove %d from the stroke" % (on_stroke - on_path)
		if on_stroke > on_path
		else "add %d to the stroke" % (on_path - on_stroke)
	)
	said.emit(
		(
			(
				"Path %d, stroke %d salient points: %s or change the path's "
				+ "(drag moves, Ctrl+click adds, right-click removes)."
			)
			% [on_path, on_stroke, fix]
		),
		true
	)
