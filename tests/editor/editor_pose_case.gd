@tool
extends "res://tests/runner/test_case.gd"
## Nothing the review loop or a drag in progress shows is saved, and the loop
## ends with the scene's own pose, in the real (headless) editor. The test
## scene is copied to build/ and saved there by the editor's own save: a save
## mid-loop (or mid-drag) gives the file the save before the take gave, byte
## for byte apart from the retimed clip. The scene's own pose is one the
## timed clip never shows: another clip assigned at 1 s, and the feature
## nudged off it. Subclasses say which scene, feature and view.

const TargetTiming := preload("res://tests/support/target_timing.gd")
const PathOverlay := preload("res://addons/dragimation/view/path_overlay.gd")
const PLUGIN_SCRIPT: String = "res://addons/dragimation/plugin.gd"
const FOLDER: String = "res://build/test-save"

var _plugin: EditorPlugin
var _tool: RefCounted
var _scene: Node
var _copy: String = ""
var _now: float = 100.0
var _wall_clock: Callable
## The feature's own pose (the nudged one) and the file saved before the take.
var _own: Variant
var _before: String = ""


## The scene to copy and open.
func _scene_path() -> String:
	return ""


## The main screen ("2D", "3D") and the animated node.
func _screen_name() -> String:
	return ""


func _feature_name() -> String:
	return ""


## An unkeyed nudge of the feature's own pose.
func _nudge() -> Variant:
	return null


## Maps a global position to the viewport (the tool's screen).
func _to_screen() -> Callable:
	return Callable()


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(FOLDER))
	_copy = FOLDER.path_join(_scene_path().get_file())
	DirAccess.copy_absolute(
		ProjectSettings.globalize_path(_scene_path()), ProjectSettings.globalize_path(_copy)
	)
	EditorInterface.open_scene_from_path(_copy)
	EditorInterface.set_main_screen_editor(_screen_name())
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	var player: AnimationPlayer = _scene.get_node("Player")
	var feature: Node = _feature()
	# Another clip, shown at 1 s, holding the feature where it is.
	var hold: Animation = Animation.new()
	hold.length = 2.0
	var track: int = hold.add_track(Animation.TYPE_VALUE)
	hold.track_set_path(track, NodePath("%s:position" % _feature_name()))
	hold.track_insert_key(track, 0.0, feature.position)
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"hold", hold)
	player.add_animation_library(&"test", library)
	player.assigned_animation = &"test/hold"
	player.seek(1.0, true)
	feature.position += _nudge()
	_own = feature.position
	_now = 100.0
	_wall_clock = _tool.clock
	_tool.clock = func() -> float: return _now
	_tool.burst = func() -> int: return -1
	_plugin._on_toggled(true)
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(feature)
	await get_tree().process_frame
	_plugin._on_selection_changed()
	_tool.set_animation(_timed())
	assert_eq(_save(), OK, "saved before the take")
	_before = _read()


func after_each() -> void:
	_plugin._on_toggled(false)
	_tool.clock = _wall_clock
	if EditorInterface.get_edited_scene_root() == _scene:
		EditorInterface.close_scene()
	DirAccess.remove_absolute(ProjectSettings.globalize_path(_copy))


func test_a_save_mid_loop_saves_the_scenes_own_pose() -> void:
	await _take()
	await _frames(10)
	assert_true(_tool.is_reviewing(), "the result loops")
	assert_ne(_feature().position, _own, "the loop shows another pose")
	var shown: Variant = _feature().position
	assert_eq(_save(), OK)
	_assert_saved_as_before("Save (Ctrl+S)")
	await _frames(1)
	assert_true(_tool.is_reviewing(), "the loop goes on after the save")
	assert_ne(_feature().position, _own, "and shows its pose again")
	assert_eq(StringName(_player().assigned_animation), _tool.animation_name)
	await _frames(5)
	_save(EditorInterface.save_all_scenes)
	_assert_saved_as_before("Save All")
	await _frames(5)
	_save(EditorInterface.save_scene_as.bind(_copy))
	_assert_saved_as_before("Save As")
	assert_ne(shown, null)


func test_a_save_mid_drag_saves_the_scenes_own_pose() -> void:
	var path: Dictionary = _tool.path()
	assert_true(_event(_button(_at(path, 0.0), true)), "a press on the feature")
	for e: int in range(1, 201):
		_now = 100.0 + e * 0.005
		_event(_motion(_at(path, e * 0.005)))
	assert_true(_tool.techniques.drag.is_dragging(), "dragging")
	assert_ne(_feature().position, _own, "the scene follows the drag")
	var dragged: Variant = _feature().position
	assert_eq(_save(), OK)
	assert_eq(_read(), _before, "the file as before the drag, byte for byte")
	await _frames(1)
	assert_true(_tool.techniques.drag.is_dragging(), "the drag goes on")
	assert_eq(_feature().position, dragged, "showing where the pointer is")
	_event(_button(_at(path, 1.0), false))
	assert_true(_tool.is_reviewing())


func test_the_loop_ends_with_the_scenes_own_pose() -> void:
	var player: AnimationPlayer = _player()
	# A click away from the path ends it.
	await _take()
	await _frames(5)
	_event(_button(Vector2(-1000, -1000), true))
	_event(_button(Vector2(-1000, -1000), false))
	assert_false(_tool.is_reviewing(), "a click ends the loop")
	_assert_own_pose(player, "after a click")
	# Undo ends it (the keys it showed are gone).
	await _take()
	await _frames(5)
	assert_true(_history().undo())
	assert_false(_tool.is_reviewing(), "undo ends the loop")
	_assert_own_pose(player, "after undo")
	# The tool turned off ends it.
	await _take()
	await _frames(5)
	_plugin._on_toggled(false)
	assert_false(_tool.is_reviewing(), "the tool off ends the loop")
	_assert_own_pose(player, "after the tool is turned off")
	_plugin._on_toggled(true)
	_plugin._on_selection_changed()
	_tool.set_animation(_timed())
	# Another scene's tab ends it.
	await _take()
	await _frames(5)
	EditorInterface.open_scene_from_path(_scene_path())
	await _frames(3)
	assert_false(_tool.is_reviewing(), "another scene ends the loop")
	_assert_own_pose(player, "after another scene was opened")
	EditorInterface.close_scene()
	EditorInterface.open_scene_from_path(_copy)
	await _frames(3)
	assert_eq(EditorInterface.get_edited_scene_root(), _scene, "back on the copy")


# After undoing a beat move the overlay is drawn again at once (the 2D
# editor redraws it only when asked), with the clip's keys as they are.
func test_undoing_a_beat_move_draws_the_path_again() -> void:
	await _take()
	var animation: Animation = _tool.get_animation()
	var retimed: PackedFloat64Array = PathOverlay.key_times(animation)
	var moved: DragimationOutcome = _tool.service.move_beat(
		_tool.player, _tool.animation_name, 2, (retimed[1] + retimed[2]) / 2.0
	)
	assert_eq(moved.error, OK, moved.message)
	await _frames(3)
	assert_true(_history().undo(), "the beat move undone")
	assert_false(_tool._path.is_sampled(), "the path is stale")
	await _frames(3)
	assert_true(_tool._path.is_sampled(), "the overlay was drawn again, the path sampled anew")
	assert_eq(_tool._path.key_times, retimed, "a dot at every key as the clip has them")


# The loop moves the scene when the frame begins: every node's processing
# in that frame sees the new pose, the editor's viewports too (where the
# transform gizmo and the selection box follow the selected node), so they
# do not trail the node by a frame.
func test_the_loop_moves_the_scene_before_the_frame_is_processed() -> void:
	await _take()
	var first: FrameProbe = FrameProbe.new(_feature(), -1000000)
	var last: FrameProbe = FrameProbe.new(_feature(), 1000000)
	add_child_autofree(first)
	add_child_autofree(last)
	await _frames(12)
	assert_true(_tool.is_reviewing())
	assert_gt(first.seen.size(), 8, "frames seen")
	assert_eq(first.seen, last.seen, "the first and the last node to process see one pose")
	var moving: bool = false
	for i: int in range(1, first.seen.size()):
		moving = moving or first.seen[i] != first.seen[i - 1]
	assert_true(moving, "while the loop moves it")


func test_disabling_the_plugin_ends_the_loop_with_the_scenes_own_pose() -> void:
	# A second instance of the plugin, driven directly, then removed.
	var second: EditorPlugin = load(PLUGIN_SCRIPT).new()
	EditorInterface.get_base_control().add_child(second)
	await get_tree().process_frame
	var tool: RefCounted = second.tool
	tool.clock = func() -> float: return _now
	tool.burst = func() -> int: return -1
	tool.enabled = true
	tool.select(_scene, _feature())
	tool.set_animation(_timed())
	await _take(tool)
	await _frames(5)
	assert_true(tool.is_reviewing(), "the second plugin's loop runs")
	assert_ne(_feature().position, _own)
	EditorInterface.get_base_control().remove_child(second)
	second.free()
	_assert_own_pose(_player(), "after the plugin was disabled")


# Drags the feature from its start to its end in one second (tool: the one
# to drive, the plugin's by default).
func _take(tool: RefCounted = null) -> void:
	var by: RefCounted = tool if tool != null else _tool
	var path: Dictionary = by.path()
	_now += 1.0
	assert_true(by.gui_input(_button(_at(path, 0.0), true), _to_screen()), "press: " + by.message)
	for e: int in range(1, 101):
		_now += 0.01
		by.gui_input(_motion(_at(path, e * 0.02)), _to_screen())
	by.gui_input(_button(_at(path, 2.0), false), _to_screen())
	assert_true(by.is_reviewing(), "the take retimed and loops")
	await get_tree().process_frame


func _assert_saved_as_before(how: String) -> void:
	var after: String = _read()
	var clip: String = _clip(_before)
	assert_ne(_clip(after), clip, "%s: the clip is retimed" % how)
	assert_eq(
		after.replace(_clip(after), ""),
		_before.replace(clip, ""),
		"%s: the rest of the file is as saved before the take, byte for byte" % how
	)


func _assert_own_pose(player: AnimationPlayer, when: String) -> void:
	assert_eq(_feature().position, _own, "the feature's own pose %s" % when)
	assert_eq(StringName(player.assigned_animation), &"test/hold", "the clip assigned %s" % when)
	assert_almost_eq(player.current_animation_position, 1.0, 1e-9, "its playhead %s" % when)


# The timed clip's sub-resource in a saved scene's text.
func _clip(text: String) -> String:
	var named: String = 'resource_name = "%s"' % _tool.animation_name
	for block: String in text.split("\n["):
		if block.begins_with('sub_resource type="Animation"') and named in block:
			return block
	return ""


# Saves with the editor's own save (how: Save by default). The headless
# editor's dummy renderer cannot make the scene's thumbnail and says so:
# those engine errors belong to the headless run, not to the save.
func _save(how: Callable = EditorInterface.save_scene) -> Variant:
	ignore_engine_errors(true)
	var result: Variant = how.call()
	ignore_engine_errors(false)
	return result


# The clip the takes time (the scene's own, not the one assigned).
func _timed() -> StringName:
	return _player().get_animation_library(&"").get_animation_list()[0]


func _read() -> String:
	return FileAccess.get_file_as_string(_copy)


func _event(event: InputEvent) -> bool:
	return _tool.gui_input(event, _to_screen())


func _at(path: Dictionary, t: float) -> Vector2:
	return _to_screen().call(TargetTiming.world_at(path, t))


func _feature() -> Node:
	return _scene.get_node(_feature_name())


func _player() -> AnimationPlayer:
	return _scene.get_node("Player")


func _frames(count: int) -> void:
	for i: int in count:
		await get_tree().process_frame


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_scene))


func _button(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


func _motion(at: Vector2) -> InputEventMouseMotion:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	event.button_mask = MOUSE_BUTTON_MASK_LEFT
	return event


## Records where a node is when it processes, at a process priority.
class FrameProbe:
	extends Node
	## The position seen at each frame.
	var seen: Array = []
	var _node: Node

	func _init(node: Node, priority: int) -> void:
		_node = node
		process_priority = priority

	func _process(_delta: float) -> void:
		seen.append(_node.get("position"))
