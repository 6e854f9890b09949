@tool
extends "res://tests/runner/test_case.gd"
## The Dragimation tool in the real (headless) editor: synthesized mouse
## events through the plugin's 3D input hook on a test scene.

const SCENE: String = "res://tests/editor/scenes/ball_3d.tscn"
const Fixtures := preload("res://tests/timing/fixtures.gd")
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const EVENT_RATE: float = 1000.0

var _plugin: EditorPlugin
var _tool: RefCounted
var _camera: Camera3D
var _scene: Node
var _now: float = 100.0


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	EditorInterface.open_scene_from_path(SCENE)
	EditorInterface.reload_scene_from_path(SCENE)
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	_camera = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	_tool.clock = func() -> float: return _now
	_plugin._on_toggled(true)
	await _select("Ball")


func after_each() -> void:
	_plugin._on_toggled(false)


func test_selecting_finds_player_and_animation() -> void:
	assert_eq(_tool.feature, _scene.get_node("Ball"))
	assert_eq(_tool.player, _scene.get_node("Player"))
	assert_eq(_tool.animation_name, &"bounce")
	assert_eq(_tool.message, "")
	assert_eq(_tool.path().points.size(), 481, "sampled at 240 per second")


func test_drag_retimes_as_performed_and_undo_redo() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	_perform_target()
	for i: int in SOURCE_KEYS.size():
		var got: float = animation.track_get_key_time(0, i)
		assert_almost_eq(got, TARGET_KEYS[i], 0.001, "key %d at its target time" % i)
	assert_almost_eq(animation.length, 2.2, 0.001)
	var history: UndoRedo = _history()
	assert_true(history.undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	assert_true(history.redo())
	assert_almost_eq(animation.track_get_key_time(0, 1), 0.3, 0.001, "redo reapplies")
	history.undo()


func test_escape_cancels_and_restores() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var ball: Node3D = _scene.get_node("Ball")
	var start: Vector3 = ball.position
	assert_true(_press(_screen(ball.global_position)))
	_motion(_screen(_world_at(0.7)))
	assert_ne(ball.position, start, "the scene follows the drag live")
	var escape: InputEventKey = InputEventKey.new()
	escape.keycode = KEY_ESCAPE
	escape.pressed = true
	assert_eq(_plugin._forward_3d_gui_input(_camera, escape), EditorPlugin.AFTER_GUI_INPUT_STOP)
	assert_false(_tool.is_dragging())
	assert_almost_eq(ball.position, start, 1e-4, "back where it was")
	_release(_screen(_world_at(0.7)))
	assert_eq(Fixtures.dump(animation), before, "nothing retimed")


func test_press_away_from_feature_goes_to_editor() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var far: Vector2 = _screen(_scene.get_node("Ball").global_position) + Vector2(200, 200)
	assert_false(_press(far), "the press passes through")
	assert_false(_tool.is_dragging())
	assert_has(_tool.message, "highlighted point")
	assert_eq(Fixtures.dump(animation), before)


func test_static_feature_and_unanimated_node_explain() -> void:
	await _select("Post")
	assert_eq(_tool.player, _scene.get_node("Player"))
	_tool.path()
	_tool._update_message()
	assert_has(_tool.message, "does not move")
	assert_false(_press(_screen(Vector3(0, -1, -1))))
	await _select("Loose")
	assert_null(_tool.player)
	assert_has(_tool.message, "No AnimationPlayer")


func test_disabled_tool_passes_everything() -> void:
	_plugin._on_toggled(false)
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	assert_false(_press(_screen(_scene.get_node("Ball").global_position)))
	assert_eq(Fixtures.dump(animation), before)


func _perform_target() -> void:
	var ball: Node3D = _scene.get_node("Ball")
	assert_true(_press(_screen(ball.global_position)), "the press on the ball starts a drag")
	var total: float = TARGET_KEYS[-1]
	var events: int = ceili(total * EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		_motion(_screen(_world_at(_source_at(p))))
	_release(_screen(_world_at(2.0)))


func _select(node_name: String) -> void:
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(_scene.get_node(node_name))
	await get_tree().process_frame
	_plugin._on_selection_changed()


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_tool.player))


func _screen(world: Vector3) -> Vector2:
	return _camera.unproject_position(world)


# Where the ball is at source time t (the sampled path, linear between samples).
func _world_at(t: float) -> Vector3:
	var data: Dictionary = _tool.path()
	var times: PackedFloat64Array = data.times
	var points: PackedVector3Array = data.points
	var i: int = clampi(times.bsearch(t), 1, times.size() - 1)
	var u: float = clampf((t - times[i - 1]) / (times[i] - times[i - 1]), 0.0, 1.0)
	return points[i - 1].lerp(points[i], u)


func _source_at(p: float) -> float:
	for i: int in range(1, TARGET_KEYS.size()):
		if p <= TARGET_KEYS[i]:
			var u: float = (p - TARGET_KEYS[i - 1]) / (TARGET_KEYS[i] - TARGET_KEYS[i - 1])
			return lerpf(SOURCE_KEYS[i - 1], SOURCE_KEYS[i], u)
	return SOURCE_KEYS[-1]


func _press(at: Vector2) -> bool:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = true
	event.position = at
	return _plugin._forward_3d_gui_input(_camera, event) == EditorPlugin.AFTER_GUI_INPUT_STOP


func _motion(at: Vector2) -> void:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	event.button_mask = MOUSE_BUTTON_MASK_LEFT
	_plugin._forward_3d_gui_input(_camera, event)


func _release(at: Vector2) -> void:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = false
	event.position = at
	_plugin._forward_3d_gui_input(_camera, event)
