extends Control
## One 3D view of a demo scene. The main view takes a player's performance
## with the current technique (C drag the feature, B scrub the bar at the
## bottom, A sketch and Apply) and shows the path; after a trial, and in the
## reference view, the result plays in a loop.

signal trial_finished(result: Dictionary)
signal said(text: String)

const Trial := preload("res://demo/game/trial.gd")
const PathOverlay := preload("res://addons/dragimation/editor/path_overlay.gd")
const PATH_COLOR := Color(1.0, 0.55, 0.1)
const BAR_MARGIN: float = 40.0
const PICK: float = 12.0

## "A", "B" or "C".
var technique: String = "C"

var _interactive: bool = false
var _viewport: SubViewport
var _overlay: Control
var _scene: RefCounted
var _screen: PackedVector2Array = PackedVector2Array()
var _drawables: Dictionary = {}
var _result: Dictionary = {}
var _loop_time: float = 0.0
var _drag: DragimationDragPerformance = DragimationDragPerformance.new()
var _scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
var _sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
var _moving: Vector2i = Vector2i(-1, -1)


func _init(interactive: bool) -> void:
	_interactive = interactive
	clip_contents = true
	var container: SubViewportContainer = SubViewportContainer.new()
	container.stretch = true
	container.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	container.mouse_filter = Control.MOUSE_FILTER_IGNORE
	add_child(container)
	_viewport = SubViewport.new()
	_viewport.own_world_3d = true
	container.add_child(_viewport)
	_overlay = Control.new()
	_overlay.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	_overlay.mouse_filter = Control.MOUSE_FILTER_IGNORE
	_overlay.draw.connect(_draw_overlay)
	add_child(_overlay)
	_drag.proximity_radius = 32.0
	# The stretched viewport has its new size once the container has.
	container.resized.connect(_refresh_path, CONNECT_DEFERRED)


## Shows scene (a demo_scene.gd, or null) in this view.
func show_scene(scene: RefCounted) -> void:
	if _scene != null:
		_scene.root.queue_free()
	_scene = scene
	_result = {}
	if scene == null:
		return
	_viewport.add_child(scene.root)
	scene.camera.make_current()
	_refresh_path()


## Plays a trial's result (from trial.gd) in a loop.
func show_result(result: Dictionary) -> void:
	_result = result
	_loop_time = 0.0
	_refresh_path()


## Back to the equally spaced keys, nothing playing.
func reset() -> void:
	_drag.cancel()
	_scrub.cancel()
	_sketch.cancel()
	if _scene != null and not _result.is_empty():
		Trial.revert(_scene, _result)
		_result = {}
		# The keys are back, so the path's timing is the one sampled before.
		_refresh_path()
	_seek(0.0)


## Applies the waiting sketch (technique A).
func apply_sketch() -> void:
	if technique != "A" or _scene == null:
		return
	if not _sketch.has_stroke():
		said.emit("Draw a stroke first.")
		return
	var map: DragimationTimeMap = _sketch.finish(0.0, _scene.animation.length)
	if map == null:
		said.emit(_sketch.error)
		return
	_finish(map)


## The demo scene shown (demo_scene.gd), or null.
func get_scene() -> RefCounted:
	return _scene


## Where the feature is on screen (window coordinates) at source time t.
func feature_on_screen(t: float) -> Vector2:
	if _scene == null or _screen.is_empty():
		return Vector2.ZERO
	return get_global_rect().position + PathOverlay.point_at(_screen, _scene.times, t)


## The point of the scrub bar at fraction u of its length (window coordinates).
func bar_point(u: float) -> Vector2:
	var bar: Rect2 = _bar()
	return (
		get_global_rect().position
		+ Vector2(lerpf(bar.position.x, bar.end.x, u), bar.get_center().y)
	)


func _process(delta: float) -> void:
	if _scene != null and _result.get("ok", false):
		_loop_time = fmod(_loop_time + delta, maxf(_scene.animation.length, 1e-3))
		_seek(_loop_time)
	_overlay.queue_redraw()


func _gui_input(event: InputEvent) -> void:
	if not _interactive or _scene == null:
		return
	if event is InputEventMouseButton:
		if event.pressed:
			_press(event)
		elif event.button_index == MOUSE_BUTTON_LEFT:
			_release()
	elif event is InputEventMouseMotion:
		_motion(event.position)


func _press(event: InputEventMouseButton) -> void:
	if technique == "A" and _sketch.has_stroke() and _edit_sketch(event):
		return
	if event.button_index != MOUSE_BUTTON_LEFT:
		return
	reset()
	var now: float = Time.get_ticks_usec() / 1e6
	# Issue 16 hook: the frame an event arrived in times the events of a burst.
	var frame: int = Engine.get_process_frames()
	match technique:
		"C":
			_drag.setup(_scene.times, _screen)
			if not _drag.begin(event.position, 0.0, now, frame):
				said.emit("Press on the yellow point (the feature) to drag it.")
		"B":
			var bar: Rect2 = _bar()
			if bar.grow(12.0).has_point(event.position):
				_scrub.setup(bar.position.x, bar.end.x, 0.0, _scene.animation.length)
				_scrub.begin(event.position.x, now, frame)
			else:
				said.emit("Press on the bar at the bottom and drag it to the right.")
		"A":
			_sketch.setup(_scene.times, _screen)
			_sketch.begin(event.position, now, frame)


func _motion(at: Vector2) -> void:
	var now: float = Time.get_ticks_usec() / 1e6
	var frame: int = Engine.get_process_frames()
	if _drag.is_active():
		_seek(_drag.motion(at, now, frame))
	elif _scrub.is_active():
		_seek(_scrub.motion(at.x, now, frame))
	elif _sketch.is_drawing():
		_sketch.motion(at, now, frame)
	elif _moving.x >= 0:
		_sketch.move_salient(_moving.x, _moving.y, at)


func _release() -> void:
	_moving = Vector2i(-1, -1)
	var map: DragimationTimeMap = null
	var why: String = ""
	if _drag.is_active():
		map = _drag.finish(0.0, _scene.animation.length)
		why = _drag.error
	elif _scrub.is_active():
		map = _scrub.finish()
		why = _scrub.error
	elif _sketch.is_drawing():
		if _sketch.end_stroke():
			said.emit(_sketch_state())
		else:
			said.emit(_sketch.error)
		return
	else:
		return
	if map == null:
		said.emit("Nothing was timed: %s" % why)
		_seek(0.0)
		return
	_finish(map)


func _finish(map: DragimationTimeMap) -> void:
	var result: Dictionary = Trial.apply(_scene, map)
	if not result.ok:
		said.emit("Nothing was timed: %s" % result.error)
		return
	show_result(result)
	trial_finished.emit(result)


# Ctrl+click adds a salient point, right-click removes one, a press on one
# moves it. True when the press edited the match.
func _edit_sketch(event: InputEventMouseButton) -> bool:
	var hit: Vector2i = _sketch.salient_under(event.position, PICK)
	var edited: bool = false
	if event.button_index == MOUSE_BUTTON_RIGHT:
		edited = hit.x >= 0 and _sketch.remove_salient(hit.x, hit.y)
	elif event.button_index == MOUSE_BUTTON_LEFT and event.ctrl_pressed:
		edited = _sketch.add_salient_at(event.position, PICK)
	elif event.button_index == MOUSE_BUTTON_LEFT and hit.x >= 0:
		_moving = hit
		edited = true
	if edited:
		said.emit(_sketch_state())
	return edited


func _sketch_state() -> String:
	if _sketch.is_matched():
		return "Matched (green): Apply or Enter times the scene."
	return (
		"Path %d, stroke %d salient points: fix them until the path is green."
		% [_sketch.get_salient(0).size(), _sketch.get_salient(1).size()]
	)


func _seek(t: float) -> void:
	if _scene != null:
		_scene.player.assigned_animation = &"act"
		_scene.player.seek(t, true)


func _current_time() -> float:
	if _scene == null or str(_scene.player.assigned_animation) != "act":
		return 0.0
	return _scene.player.current_animation_position


func _refresh_path() -> void:
	_drawables = {}
	if _scene == null or not _scene.root.is_inside_tree():
		return
	_scene.sample()
	_screen = _scene.screen_path()
	_drawables = PathOverlay.build(
		_screen, _scene.times, 1.0 / _scene.fps, PathOverlay.key_times(_scene.animation)
	)
	if _sketch.has_stroke():
		_sketch.reproject(_screen)


func _bar() -> Rect2:
	return Rect2(BAR_MARGIN, size.y - 34.0, size.x - 2.0 * BAR_MARGIN, 20.0)


func _draw_overlay() -> void:
	if _scene == null or _drawables.is_empty() or not _interactive:
		return
	var color: Color = PathOverlay.sketch_color(_sketch, PATH_COLOR)
	var current: Vector2 = PathOverlay.point_at(_screen, _scene.times, _current_time())
	PathOverlay.draw(_overlay, _drawables, current, color)
	if technique == "A":
		PathOverlay.draw_sketch(_overlay, _sketch)
	if technique == "B":
		var bar: Rect2 = _bar()
		_overlay.draw_rect(bar, Color(0.1, 0.1, 0.12, 0.85))
		var shown: float = _scrub.get_source_time() if _scrub.is_active() else _current_time()
		var x: float = lerpf(bar.position.x, bar.end.x, shown / _scene.animation.length)
		_overlay.draw_line(
			Vector2(x, bar.position.y - 4), Vector2(x, bar.end.y + 4), Color(1, 0.95, 0.4), 3.0
		)
