@tool
extends "res://tests/runner/test_case.gd"
## Soak test in the headless editor (tools/dev test runs it as its own step):
## 1000 performances, drag, scrub and sketch in turn, in blocks on the 3D
## and the 2D test scene, each one retimed, undone, redone and undone again
## through the editor's undo history. Every undo must give the animation back
## exactly, every redo the retime exactly; no engine or script error may be
## logged; and what memory and objects grow by per performance, beyond what
## the editor's own undo history grows by per action (measured here with
## empty actions: Godot 4.6 keeps about one object per committed action), is
## reported and bounded.


## An undo action that does nothing: the editor's own cost per action.
class EmptyAction:
	extends RefCounted

	## Does nothing (the undo step's do).
	func apply() -> void:
		pass

	## Does nothing (the undo step's undo).
	func revert() -> void:
		pass


const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const PERFORMANCES: int = 1000
const BLOCK: int = 100
const WARM_UP: int = 30
## Pointer events per performance (the target lasts 2.2 s: 45 Hz).
const EVENTS: int = 100
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
## name -> [scene, feature]
const SCENES: Dictionary = {
	"3d": ["res://tests/editor/scenes/ball_3d.tscn", "Ball"],
	"2d": ["res://tests/editor/scenes/ball_2d.tscn", "Coin"],
}
## Bounds on what a performance may leave behind beyond the editor's own
## cost of one undo action: each performance's action is dropped by the next
## one, so nothing of ours should accumulate; one leaked object or 1 KB per
## performance exceeds them.
const MAX_EXTRA_OBJECTS: float = 0.25
const MAX_EXTRA_BYTES: float = 512.0

var _plugin: EditorPlugin
var _tool: RefCounted
var _now: float = 1000.0
var _wall_clock: Callable
var _frame_burst: Callable
var _bad_undo: int = 0
var _bad_redo: int = 0
var _not_retimed: int = 0


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	_wall_clock = _tool.clock
	_tool.clock = func() -> float: return _now
	# Scripted events carry their own times (no frame bursts to spread).
	_frame_burst = _tool.burst
	_tool.burst = func() -> int: return -1
	_plugin._on_toggled(true)


func after_each() -> void:
	_tool.set_technique(_tool.Technique.DRAG)
	_plugin._on_toggled(false)
	_tool.clock = _wall_clock
	_tool.burst = _frame_burst


func test_a_thousand_performances_undo_exactly_and_stay_bounded() -> void:
	for name: String in SCENES:
		await _open(name)
		for i: int in WARM_UP:
			_perform(i)
	var editor_cost: Vector2 = _editor_cost_per_action()
	var memory_before: int = OS.get_static_memory_usage()
	var objects_before: int = _objects()
	var t0: int = Time.get_ticks_msec()
	for block: int in PERFORMANCES / BLOCK:
		await _open(SCENES.keys()[block % SCENES.size()])
		for i: int in BLOCK:
			_perform(block * BLOCK + i)
	var seconds: float = (Time.get_ticks_msec() - t0) / 1000.0
	var bytes: float = float(OS.get_static_memory_usage() - memory_before) / PERFORMANCES
	var objects: float = float(_objects() - objects_before) / PERFORMANCES
	print(
		(
			(
				"soak: %d performances (drag, scrub, sketch; 3D and 2D) in %.1f s; per performance "
				+ "memory %+.1f bytes, objects %+.3f; the editor's own per undo action: %+.1f "
				+ "bytes, %+.3f objects"
			)
			% [PERFORMANCES, seconds, bytes, objects, editor_cost.y, editor_cost.x]
		)
	)
	assert_eq(_not_retimed, 0, "every performance retimed the animation")
	assert_eq(_bad_undo, 0, "every undo gave the animation back exactly")
	assert_eq(_bad_redo, 0, "every redo gave the retime back exactly")
	assert_lt(objects - editor_cost.x, MAX_EXTRA_OBJECTS, "no objects pile up")
	assert_lt(bytes - editor_cost.y, MAX_EXTRA_BYTES, "memory does not grow with performances")


# What one committed and undone action of nothing costs the editor's undo
# history: Vector2(objects, bytes), averaged over as many as the soak makes.
func _editor_cost_per_action() -> Vector2:
	var history: UndoRedo = _history()
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	var memory_before: int = OS.get_static_memory_usage()
	var objects_before: int = _objects()
	for i: int in PERFORMANCES:
		var action: EmptyAction = EmptyAction.new()
		manager.create_action("Soak: nothing", UndoRedo.MERGE_DISABLE, _tool.player)
		manager.add_do_method(action, &"apply")
		manager.add_undo_method(action, &"revert")
		manager.commit_action(true)
		history.undo()
	return Vector2(
		float(_objects() - objects_before) / PERFORMANCES,
		float(OS.get_static_memory_usage() - memory_before) / PERFORMANCES
	)


func _objects() -> int:
	return int(Performance.get_monitor(Performance.OBJECT_COUNT))


# Performs number n (drag, scrub, sketch in turn), then undo, redo, undo.
func _perform(n: int) -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	_tool.player.seek(0.0, true)
	match n % 3:
		0:
			_drag()
		1:
			_scrub()
		2:
			_sketch()
	var after: Array = Fixtures.dump(animation)
	var key: float = animation.track_get_key_time(0, 1)
	if after == before or absf(key - TARGET_KEYS[1]) > 0.02:
		_not_retimed += 1
		if _not_retimed == 1:
			assert_true(false, "performance %d: key 1 at %f; %s" % [n, key, _tool.message])
	var history: UndoRedo = _history()
	history.undo()
	_bad_undo += 0 if Fixtures.dump(animation) == before else 1
	history.redo()
	_bad_redo += 0 if Fixtures.dump(animation) == after else 1
	history.undo()
	_bad_undo += 0 if Fixtures.dump(animation) == before else 1


func _drag() -> void:
	_tool.set_technique(_tool.Technique.DRAG)
	var path: Dictionary = _tool.path()
	_button(_screen(path.points[0]), true)
	for e: int in range(1, EVENTS + 1):
		_now += TARGET_KEYS[-1] / EVENTS
		_move(_screen(TargetTiming.world_at(path, _source(e))))
	_button(_screen(path.points[path.points.size() - 1]), false)


func _scrub() -> void:
	var x0: float = 10.0
	var x1: float = 410.0
	var length: float = _tool.get_animation().length
	var press: InputEventMouseButton = _button_event(Vector2(x0, 20), true)
	_tool.timeline_input(press, x0, x1, 44.0)
	for e: int in range(1, EVENTS + 1):
		_now += TARGET_KEYS[-1] / EVENTS
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = Vector2(lerpf(x0, x1, _source(e) / length), 20)
		_tool.timeline_input(motion, x0, x1, 44.0)
	_tool.timeline_input(_button_event(Vector2(x1, 20), false), x0, x1, 44.0)


func _sketch() -> void:
	_tool.set_technique(_tool.Technique.SKETCH)
	var path: Dictionary = _tool.path()
	var start: Vector2 = _screen(path.points[0])
	for e: int in EVENTS + 1:
		var on_screen: Vector2 = _screen(TargetTiming.world_at(path, _source(e)))
		var pen: Vector2 = start + (on_screen - start) * 0.7 + Vector2(30, 40)
		if e == 0:
			_button(pen, true)
		else:
			_now += TARGET_KEYS[-1] / EVENTS
			_move(pen)
	_button(start, false)
	var enter: InputEventKey = InputEventKey.new()
	enter.keycode = KEY_ENTER
	enter.pressed = true
	_send(enter)


func _source(e: int) -> float:
	return TargetTiming.source_at(e * TARGET_KEYS[-1] / EVENTS, TARGET_KEYS, SOURCE_KEYS)


func _open(name: String) -> void:
	var scene_path: String = SCENES[name][0]
	EditorInterface.open_scene_from_path(scene_path)
	EditorInterface.set_main_screen_editor("3D" if name == "3d" else "2D")
	for i: int in 3:
		await get_tree().process_frame
	var scene: Node = EditorInterface.get_edited_scene_root()
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(scene.get_node(SCENES[name][1]))
	await get_tree().process_frame
	_plugin._on_selection_changed()


func _is_3d() -> bool:
	return _tool.feature is Node3D


func _screen(world: Vector3) -> Vector2:
	if _is_3d():
		return EditorInterface.get_editor_viewport_3d(0).get_camera_3d().unproject_position(world)
	var viewport: SubViewport = EditorInterface.get_editor_viewport_2d()
	return viewport.global_canvas_transform * Vector2(world.x, world.y)


func _send(event: InputEvent) -> bool:
	if _is_3d():
		var camera: Camera3D = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
		return _plugin._forward_3d_gui_input(camera, event) == EditorPlugin.AFTER_GUI_INPUT_STOP
	return _plugin._forward_canvas_gui_input(event)


func _button_event(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


func _button(at: Vector2, pressed: bool) -> void:
	_send(_button_event(at, pressed))


func _move(at: Vector2) -> void:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	event.button_mask = MOUSE_BUTTON_MASK_LEFT
	_send(event)


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_tool.player))
