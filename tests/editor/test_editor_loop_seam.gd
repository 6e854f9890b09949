@tool
extends "res://tests/runner/test_case.gd"
## Acting across a loop's seam in the real (headless) editor: the dock's
## scrub bar on the 2D ball's clip made to loop; the pointer going on right
## past the bar's end goes on from the clip's start.

const Fixtures := preload("res://tests/support/fixtures.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const SCENE: String = "res://tests/editor/scenes/ball_2d.tscn"
const EVENT_RATE: float = 1000.0

var _plugin: EditorPlugin
var _tool: RefCounted
var _now: float = 100.0
var _wall_clock: Callable


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	EditorInterface.open_scene_from_path(SCENE)
	EditorInterface.reload_scene_from_path(SCENE)
	for i: int in 3:
		await get_tree().process_frame
	_now = 100.0
	_wall_clock = _tool.clock
	_tool.clock = func() -> float: return _now
	_tool.burst = func() -> int: return -1
	_plugin._on_toggled(true)
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(EditorInterface.get_edited_scene_root().get_node("Coin"))
	await get_tree().process_frame
	_plugin._on_selection_changed()


func after_each() -> void:
	_plugin._on_toggled(false)
	_tool.clock = _wall_clock


func test_a_scrub_on_a_loop_goes_on_past_the_bar_end() -> void:
	var animation: Animation = _tool.get_animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var before: Array = Fixtures.dump(animation)
	var timeline: Control = _plugin._dock.timeline
	timeline.size = Vector2(420, 44)
	var ends: Vector2 = timeline.bar_ends()
	var x_at: Callable = func(t: float) -> float: return lerpf(ends.x, ends.y, t / 2.0)
	timeline._gui_input(_button_event(Vector2(x_at.call(1.0), 20), true))
	# From 1 s to the end in 0.8 s, then on past the bar's end to 0.5 s of
	# the next time round in 0.6 s.
	for e: int in range(1, 1401):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		var unrolled: float = 1.0 + p / 0.8 if p <= 0.8 else 2.0 + 0.5 * (p - 0.8) / 0.6
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = Vector2(x_at.call(unrolled), 20)
		timeline._gui_input(motion)
		if e == 1000:
			assert_almost_eq(_tool.techniques.scrub.get_source_time(), 1.0 / 6.0, 0.002, "round")
	timeline._gui_input(_button_event(Vector2(x_at.call(2.5), 20), false))
	assert_eq(_tool.message, "", "no complaint")
	# After the seam 0 .. 0.5 s in 0.6 s; 0.5 .. 1 s not acted keeps its 0.5 s;
	# 1 .. 2 s in 0.8 s: 1.9 s, scaled back to 2 s when the length is kept.
	var factor: float = 2.0 / 1.9 if bool(Settings.value("keep_loop_length")) else 1.0
	var want: Array[float] = [0.0, 0.6, 1.1, 1.5, 1.9]
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got.size(), want.size(), "every key once")
	for i: int in want.size():
		assert_almost_eq(got[i], want[i] * factor, 0.005, "key %d" % i)
	assert_almost_eq(animation.length, 1.9 * factor, 0.005)
	assert_true(_history().undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	animation.loop_mode = Animation.LOOP_NONE


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_tool.player))


func _button_event(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event
