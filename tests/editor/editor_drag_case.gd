@tool
extends "res://tests/runner/test_case.gd"
## Shared cases for the Dragimation tool in the real (headless) editor:
## synthesized mouse events through the plugin's input hook on a test scene.
## Subclasses say which scene, feature and hook (3D or 2D); the runner runs
## these test_ methods once for each subclass.

const Fixtures := preload("res://tests/timing/fixtures.gd")
const TargetTiming := preload("res://tests/timing/target_timing.gd")
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const EVENT_RATE: float = 1000.0

var _plugin: EditorPlugin
var _tool: RefCounted
var _scene: Node
var _now: float = 100.0


## The scene to open.
func _scene_path() -> String:
	return ""


## The animated node to select.
func _feature_name() -> String:
	return ""


## Sends an event through the plugin's hook; true when the tool used it.
func _send(_event: InputEvent) -> bool:
	return false


## Where a global position appears in the viewport.
func _screen(_world: Vector3) -> Vector2:
	return Vector2.ZERO


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	EditorInterface.open_scene_from_path(_scene_path())
	EditorInterface.reload_scene_from_path(_scene_path())
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	# The suite object lives through all its tests: start each one's clock anew.
	_now = 100.0
	_tool.clock = func() -> float: return _now
	_plugin._on_toggled(true)
	await _select(_feature_name())


func after_each() -> void:
	_plugin._on_toggled(false)
	_tool.use_wall_clock()


func test_selecting_finds_player_and_animation() -> void:
	assert_eq(_tool.feature, _scene.get_node(_feature_name()))
	assert_eq(_tool.player, _scene.get_node("Player"))
	assert_eq(_tool.animation_name, StringName(_tool.get_animation().resource_name))
	assert_eq(_tool.message, "")
	var expected: int = int(2.0 * DragimationPathSampler.DEFAULT_RATE) + 1
	assert_eq(_tool.path().points.size(), expected, "sampled at the default rate")


func test_drag_retimes_as_performed_and_undo_redo() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	_perform_target()
	for i: int in SOURCE_KEYS.size():
		var got: float = animation.track_get_key_time(0, i)
		assert_almost_eq(got, TARGET_KEYS[i], 0.001, "key %d at its target time" % i)
	assert_almost_eq(animation.length, 2.2, 0.001)
	assert_true(_tool.is_reviewing(), "the result plays for review")
	var ball: Node = _scene.get_node(_feature_name())
	var shown: Variant = ball.position
	for i: int in 20:
		await get_tree().process_frame
	assert_ne(ball.position, shown, "the review playback moves the scene")
	_press(Vector2(-1000, -1000))
	assert_false(_tool.is_reviewing(), "the next click ends the review")
	var history: UndoRedo = _history()
	assert_true(history.undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	assert_true(history.redo())
	assert_almost_eq(animation.track_get_key_time(0, 1), 0.3, 0.001, "redo reapplies")
	history.undo()


func test_escape_cancels_and_restores() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var ball: Node = _scene.get_node(_feature_name())
	var start: Variant = ball.position
	assert_true(_press(_screen(DragimationPathSampler.feature_position(ball))))
	_motion(_screen(TargetTiming.world_at(_tool.path(), 0.7)))
	assert_ne(ball.position, start, "the scene follows the drag live")
	var escape: InputEventKey = InputEventKey.new()
	escape.keycode = KEY_ESCAPE
	escape.pressed = true
	assert_true(_send(escape))
	assert_false(_tool.is_dragging())
	assert_almost_eq(ball.position, start, 1e-4, "back where it was")
	_release(_screen(TargetTiming.world_at(_tool.path(), 0.7)))
	assert_eq(Fixtures.dump(animation), before, "nothing retimed")


func test_press_away_from_feature_goes_to_editor() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var far: Vector2 = (
		_screen(DragimationPathSampler.feature_position(_scene.get_node(_feature_name())))
		+ Vector2(200, 200)
	)
	assert_false(_press(far), "the press passes through")
	assert_false(_tool.is_dragging())
	assert_has(_tool.message, "highlighted point")
	assert_eq(Fixtures.dump(animation), before)


func test_disabled_tool_passes_everything() -> void:
	_plugin._on_toggled(false)
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	assert_false(
		_press(_screen(DragimationPathSampler.feature_position(_scene.get_node(_feature_name()))))
	)
	assert_eq(Fixtures.dump(animation), before)


func _perform_target() -> void:
	var ball: Node = _scene.get_node(_feature_name())
	assert_true(
		_press(_screen(DragimationPathSampler.feature_position(ball))),
		"the press on the ball starts a drag"
	)
	var total: float = TARGET_KEYS[-1]
	var events: int = ceili(total * EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		_motion(
			_screen(
				TargetTiming.world_at(
					_tool.path(), TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
				)
			)
		)
	_release(_screen(TargetTiming.world_at(_tool.path(), 2.0)))


func test_scrub_timeline_retimes_and_undoes() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var timeline: Control = _plugin._dock.timeline
	timeline.size = Vector2(420, 44)
	var ends: Vector2 = timeline.bar_ends()
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = Vector2(ends.x, 20)
	timeline._gui_input(press)
	assert_true(timeline.scrub.is_scrubbing(), "a press on the bar starts scrubbing")
	var events: int = ceili(TARGET_KEYS[-1] * EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		var source: float = TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = Vector2(lerpf(ends.x, ends.y, source / animation.length), 20)
		timeline._gui_input(motion)
		if e == events / 2:
			assert_almost_eq(
				_tool.current_time(),
				timeline.scrub.get_source_time(),
				1e-9,
				"the playhead shows it"
			)
			assert_gt(_tool.current_time(), 0.5)
	var release: InputEventMouseButton = InputEventMouseButton.new()
	release.button_index = MOUSE_BUTTON_LEFT
	release.position = Vector2(ends.y, 20)
	timeline._gui_input(release)
	assert_false(timeline.scrub.is_scrubbing(), _tool.message)
	assert_eq(_tool.message, "", "no complaint")
	for i: int in SOURCE_KEYS.size():
		assert_almost_eq(animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.001, "key %d" % i)
	assert_true(_history().undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")


func _select(node_name: String) -> void:
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(_scene.get_node(node_name))
	await get_tree().process_frame
	_plugin._on_selection_changed()


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_tool.player))


func _press(at: Vector2) -> bool:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = true
	event.position = at
	return _send(event)


func _motion(at: Vector2) -> void:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	event.button_mask = MOUSE_BUTTON_MASK_LEFT
	_send(event)


func _release(at: Vector2) -> void:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = false
	event.position = at
	_send(event)
