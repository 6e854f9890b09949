extends Control
## One 3D view of a demo scene. The main view takes a player's performance
## with the current technique (C drag the feature, B scrub the bar at the
## bottom, A sketch and Apply) through the same technique controllers the
## editor uses, and shows the path; after a trial, and in the reference
## view, the result plays in a loop.

## A trial retimed the scene: its score (trial.gd's apply: "achieved",
## "error_frames", "plan").
signal trial_finished(score: Dictionary)
signal said(text: String)

const Trial := preload("res://demo/game/trial.gd")
const PathOverlay := preload("res://addons/dragimation/view/path_overlay.gd")
const ScreenPath := preload("res://addons/dragimation/path/screen_path.gd")
const ReviewLoop := preload("res://addons/dragimation/techniques/review_loop.gd")
const InputAccumulation := preload("res://addons/dragimation/techniques/input_accumulation.gd")
const PATH_COLOR := Color(1.0, 0.55, 0.1)
const BAR_MARGIN: float = 40.0

## "A", "B" or "C".
var technique: String = "C"

var _interactive: bool = false
var _viewport: SubViewport
var _overlay: Control
var _scene: RefCounted
var _screen: PackedVector2Array = PackedVector2Array()
var _drawables: Dictionary = {}
var _result: DragimationOutcome = null
var _review: ReviewLoop = ReviewLoop.new()
var _drag: DragimationDragController = DragimationDragController.new()
var _scrub: DragimationScrubController = DragimationScrubController.new()
var _sketch: DragimationSketchController = DragimationSketchController.new()
var _input: InputAccumulation = InputAccumulation.new()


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
	_drag.press_hint = "Press on the yellow point (the feature) to drag it."
	_scrub.press_hint = "Press on the bar at the bottom and drag it to the right."
	_scrub.grab_margin = 12.0
	# One mouse plays every trial of the session, with any technique.
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	for controller: DragimationTechniqueController in [_drag, _scrub, _sketch]:
		controller.pointer_clock = clock
		controller.finished.connect(_finish)
		controller.said.connect(_on_said)
		controller.refused.connect(said.emit)
	# The stretched viewport has its new size once the container has.
	container.resized.connect(_refresh_path, CONNECT_DEFERRED)


## Shows scene (a demo_scene.gd, or null) in this view.
func show_scene(scene: RefCounted) -> void:
	if _scene != null:
		_scene.root.queue_free()
	_scene = scene
	_result = null
	if scene == null:
		return
	_viewport.add_child(scene.root)
	scene.camera.make_current()
	for controller: RefCounted in [_drag, _scrub, _sketch]:
		controller.set_target(scene.player, &"act")
	_refresh_path()


## Plays a trial's result (from trial.gd) in a loop; says why when it failed.
func show_result(result: DragimationOutcome) -> void:
	_result = result
	_refresh_path()
	if result.is_ok():
		_review.start(_scene.player, &"act")
	else:
		said.emit(result.with_context("Nothing was timed").message)


## Back to the equally spaced keys, nothing playing.
func reset() -> void:
	_review.stop()
	_drag.cancel()
	_scrub.cancel()
	_sketch.cancel()
	if _scene != null and _result != null:
		var reverted: DragimationOutcome = Trial.revert(_scene, _result)
		if not reverted.is_ok():
			said.emit(reverted.with_context("The keys could not be put back").message)
		_result = null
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
	_sketch.apply()


## The demo scene shown (demo_scene.gd), or null.
func get_scene() -> RefCounted:
	return _scene


## Where the feature is on screen (window coordinates) at source time t.
func feature_on_screen(t: float) -> Vector2:
	if _scene == null or _screen.is_empty():
		return Vector2.ZERO
	return get_global_rect().position + ScreenPath.point_at(_screen, _scene.times, t)


## The point of the scrub bar at fraction u of its length (window coordinates).
func bar_point(u: float) -> Vector2:
	var bar: Rect2 = _bar()
	return (
		get_global_rect().position
		+ Vector2(lerpf(bar.position.x, bar.end.x, u), bar.get_center().y)
	)


# Input accumulation is off while the pointer is over an interactive stage:
# the frame that handles a press may hold the first motions too, which
# Godot would otherwise merge into one before the press reached the trial.
func _notification(what: int) -> void:
	if what == NOTIFICATION_MOUSE_ENTER and _interactive:
		_input.set_held(true)
	elif what in [NOTIFICATION_MOUSE_EXIT, NOTIFICATION_PREDELETE]:
		_input.set_held(false)


func _process(delta: float) -> void:
	_review.advance(delta)
	_overlay.queue_redraw()


# Every pointer event goes to the technique's controller with its time; a
# new performance first resets the last trial.
func _gui_input(event: InputEvent) -> void:
	if not _interactive or _scene == null:
		return
	var controller: DragimationTechniqueController = _controller()
	var press: bool = event is InputEventMouseButton and event.pressed
	if press and event.button_index == MOUSE_BUTTON_LEFT and not _sketch.has_stroke():
		reset()
		controller.set_path(_scene.times, _screen, _scene.animation.length)
		_scrub.bar = _bar()
	# The frame the event is handled in: a frame's events are timed across it.
	controller.pointer_event(event, Time.get_ticks_usec() / 1e6, Engine.get_process_frames())


func _controller() -> DragimationTechniqueController:
	match technique:
		"A":
			return _sketch
		"B":
			return _scrub
	return _drag


func _finish(map: DragimationTimeMap) -> void:
	var result: DragimationOutcome = Trial.apply(_scene, map)
	if not result.is_ok():
		_controller().put_back()
		said.emit(result.with_context("Nothing was timed").message)
		return
	show_result(result)
	trial_finished.emit(result.value)


func _on_said(text: String, _is_error: bool) -> void:
	if not text.is_empty():
		said.emit(text)


func _seek(t: float) -> void:
	if _scene != null:
		_scene.player.assigned_animation = &"act"
		_scene.player.seek(t, true)


func _current_time() -> float:
	if _drag.is_dragging():
		return _drag.get_source_time()
	if _scrub.is_performing():
		return _scrub.get_source_time()
	if _review.is_running():
		return _review.get_time()
	return _drag.shown_time()


func _refresh_path() -> void:
	_drawables = {}
	if _scene == null or not _scene.root.is_inside_tree():
		return
	var sampled: DragimationOutcome = _scene.sample()
	if not sampled.is_ok():
		said.emit(sampled.with_context("The path cannot be shown").message)
	_screen = _scene.screen_path()
	_drawables = PathOverlay.build(
		_screen, _scene.times, 1.0 / _scene.fps, PathOverlay.key_times(_scene.animation)
	)
	for controller: RefCounted in [_drag, _scrub, _sketch]:
		controller.set_path(_scene.times, _screen, _scene.animation.length)
	_scrub.bar = _bar()


func _bar() -> Rect2:
	return Rect2(BAR_MARGIN, size.y - 34.0, size.x - 2.0 * BAR_MARGIN, 20.0)


func _draw_overlay() -> void:
	if _scene == null or _drawables.is_empty() or not _interactive:
		return
	var color: Color = _sketch.path_color(PATH_COLOR)
	var current: Vector2 = ScreenPath.point_at(_screen, _scene.times, _current_time())
	PathOverlay.draw(_overlay, _drawables, current, color)
	if technique == "A":
		_sketch.draw(_overlay)
	if technique == "B":
		var bar: Rect2 = _bar()
		_overlay.draw_rect(bar, Color(0.1, 0.1, 0.12, 0.85))
		var x: float = _scrub.x_at(_current_time())
		_overlay.draw_line(
			Vector2(x, bar.position.y - 4), Vector2(x, bar.end.y + 4), Color(1, 0.95, 0.4), 3.0
		)
