@tool
extends "res://tests/runner/test_case.gd"
## A click on the feature in the real (headless) editor, pushed into the
## editor's window as the OS would send it, so Godot's own 2D or 3D editor
## handles what the plugin lets through. Another node (the pad) lies under
## the feature: a click there must select the pad, as without the plugin; a
## click and a move must drag without the editor moving or selecting
## anything. Subclasses say which scene, feature, pad and viewport.

const TargetTiming := preload("res://tests/support/target_timing.gd")

var _plugin: EditorPlugin
var _tool: RefCounted
var _scene: Node
var _pad: Node
var _now: float = 100.0
## Events the tool was handed (it reads its clock once for each).
var _routed: int = 0
var _wall_clock: Callable


## The scene to open.
func _scene_path() -> String:
	return ""


## The main screen ("2D", "3D") and the animated node to select.
func _screen_name() -> String:
	return ""


func _feature_name() -> String:
	return ""


## A node that picks up clicks, to add at the feature's place.
func _make_pad() -> Node:
	return null


## The editor SubViewport the scene shows in.
func _viewport() -> SubViewport:
	return null


## Where a global position is in the viewport (the tool's screen).
func _screen(_world: Vector3) -> Vector2:
	return Vector2.ZERO


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	EditorInterface.open_scene_from_path(_scene_path())
	EditorInterface.reload_scene_from_path(_scene_path())
	EditorInterface.set_main_screen_editor(_screen_name())
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	(_scene.get_node("Player") as AnimationPlayer).seek(_start_time(), true)
	_pad = _make_pad()
	_pad.name = "Pad"
	_scene.add_child(_pad)
	_pad.owner = _scene
	_now = 100.0
	_routed = 0
	_wall_clock = _tool.clock
	_tool.clock = func() -> float:
		_routed += 1
		return _now
	_tool.burst = func() -> int: return -1
	await _select(_feature())
	for i: int in 3:
		await get_tree().process_frame


func after_each() -> void:
	_plugin._on_toggled(false)
	_tool.clock = _wall_clock
	if is_instance_valid(_pad):
		_pad.free()


func test_a_click_on_the_feature_selects_as_without_the_plugin() -> void:
	var at: Vector2 = _feature_on_screen()
	await _click(at)
	var without: Array[Node] = EditorInterface.get_selection().get_selected_nodes()
	assert_eq(without, [_pad] as Array[Node], "without the plugin the click selects the pad")
	await _select(_feature())
	_plugin._on_toggled(true)
	var version: int = _history().get_version()
	_routed = 0
	await _click(at)
	assert_eq(
		EditorInterface.get_selection().get_selected_nodes(), without, "the same with the plugin"
	)
	assert_eq(_routed, 2, "the tool got the press and the release, not the replayed pair")
	assert_false(_tool.is_dragging(), "no drag armed by the replay")
	assert_false(_plugin._clicks.is_replaying())
	assert_eq(_history().get_version(), version, "no undo step")


func test_a_second_click_falls_through_too() -> void:
	_plugin._on_toggled(true)
	for n: int in 2:
		await _select(_feature())
		await _click(_feature_on_screen())
		assert_eq(
			EditorInterface.get_selection().get_selected_nodes(),
			[_pad] as Array[Node],
			"click %d selects the pad" % n
		)
	assert_eq(_routed, 4, "each click's pair reached the tool once")


func test_a_click_and_move_drags_and_the_editor_does_nothing() -> void:
	_plugin._on_toggled(true)
	var animation: Animation = _tool.get_animation()
	var before: PackedFloat64Array = _key_times(animation)
	var version: int = _history().get_version()
	var path: Dictionary = _tool.path()
	var window: Window = _window()
	var offset: Vector2 = _viewport().get_parent().get_global_rect().position
	var start: float = _start_time()
	window.push_input(_button(_feature_on_screen(), true))
	for e: int in range(1, 101):
		_now = 100.0 + e * 0.01
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = offset + _screen(TargetTiming.world_at(path, start + e * 0.0025))
		motion.global_position = motion.position
		motion.button_mask = MOUSE_BUTTON_MASK_LEFT
		window.push_input(motion)
		if e == 50:
			assert_true(_tool.techniques.drag.is_dragging(), "the move started a drag")
	var end: Vector2 = offset + _screen(TargetTiming.world_at(path, start + 0.25))
	window.push_input(_button(end, false))
	for i: int in 3:
		await get_tree().process_frame
	assert_false(_tool.is_dragging())
	assert_ne(_key_times(animation), before, "the drag retimed the keys")
	assert_eq(_history().get_version(), version + 1, "one undo step, no editor move or grab")
	assert_has(_history().get_current_action_name(), "Dragimation: retime")
	assert_eq(
		EditorInterface.get_selection().get_selected_nodes(),
		[_feature()] as Array[Node],
		"the editor selected nothing (the pad lies under the press)"
	)
	assert_true(_history().undo())
	assert_eq(_key_times(animation), before, "undo restores the keys")


func test_escape_then_release_replays_nothing() -> void:
	_plugin._on_toggled(true)
	var window: Window = _window()
	window.push_input(_button(_feature_on_screen(), true))
	assert_true(_tool.is_dragging(), "armed")
	var escape: InputEventKey = InputEventKey.new()
	escape.keycode = KEY_ESCAPE
	escape.pressed = true
	assert_true(_send_key(escape), "Escape drops the press")
	window.push_input(_button(_feature_on_screen(), false))
	for i: int in 3:
		await get_tree().process_frame
	assert_eq(
		EditorInterface.get_selection().get_selected_nodes(),
		[_feature()] as Array[Node],
		"a dropped press is not replayed: nothing selected"
	)


# Hostile: the scene is reloaded between the press and the release (the
# pressed feature is gone): the release is not replayed into the new scene,
# nothing is retimed, and no error is raised.
func test_a_scene_change_between_press_and_release_replays_nothing() -> void:
	_plugin._on_toggled(true)
	var window: Window = _window()
	var at: Vector2 = _feature_on_screen()
	window.push_input(_button(at, true))
	assert_true(_tool.is_dragging(), "armed")
	EditorInterface.reload_scene_from_path(_scene_path())
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	assert_ne(_scene, null, "a scene is open")
	var selected: Array[Node] = EditorInterface.get_selection().get_selected_nodes()
	var version: int = _history().get_version() if _tool.player != null else -1
	window.push_input(_button(at, false))
	for i: int in 3:
		await get_tree().process_frame
	assert_false(_tool.is_dragging(), "nothing armed")
	assert_false(_plugin._clicks.is_replaying())
	assert_eq(
		EditorInterface.get_selection().get_selected_nodes(),
		selected,
		"the press from the old scene is not replayed into the new one"
	)
	if version >= 0:
		assert_eq(_history().get_version(), version, "no undo step")


# Hostile: the scene is reloaded in the middle of a drag (the reloaded
# scene shares the cached clip): the release retimes nothing and the clip
# keeps every key.
func test_a_scene_change_mid_drag_retimes_nothing() -> void:
	_plugin._on_toggled(true)
	var animation: Animation = _tool.get_animation()
	var before: PackedFloat64Array = _key_times(animation)
	var path: Dictionary = _tool.path()
	var window: Window = _window()
	var offset: Vector2 = _viewport().get_parent().get_global_rect().position
	var start: float = _start_time()
	window.push_input(_button(_feature_on_screen(), true))
	for e: int in range(1, 51):
		_now = 100.0 + e * 0.01
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = offset + _screen(TargetTiming.world_at(path, start + e * 0.0025))
		motion.global_position = motion.position
		motion.button_mask = MOUSE_BUTTON_MASK_LEFT
		window.push_input(motion)
	assert_true(_tool.techniques.drag.is_dragging(), "dragging")
	EditorInterface.reload_scene_from_path(_scene_path())
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	var end: Vector2 = offset + _screen(TargetTiming.world_at(path, start + 0.125))
	window.push_input(_button(end, false))
	for i: int in 3:
		await get_tree().process_frame
	assert_false(_tool.is_dragging(), "the drag is over")
	assert_eq(_key_times(animation), before, "the clip keeps every key")
	var now: Animation = _tool.get_animation()
	if now != null:
		assert_eq(_key_times(now), before, "the clip the new scene shows too")


# Decided: a press that misses the path keeps the selection. Without the
# plugin Godot's click on nothing clears it; with the tool on, the selection
# (and the path with it) stays, and the line says where to press.
func test_a_click_on_nothing_keeps_the_selection() -> void:
	var nothing: Vector2 = _nothing_on_screen()
	await _click(nothing)
	assert_eq(_selected(), [] as Array[Node], "without the plugin the click clears the selection")
	await _select(_feature())
	_plugin._on_toggled(true)
	var version: int = _history().get_version()
	await _click(nothing)
	assert_eq(_selected(), [_feature()] as Array[Node], "with the tool on it stays")
	assert_has(_tool.message, "highlighted point", "and the line says where to press")
	assert_eq(_history().get_version(), version, "no undo step")
	assert_false(_tool.is_holding_press())


# A press that misses and moves is not Godot's box selection.
func test_a_missed_drag_keeps_the_selection() -> void:
	var nothing: Vector2 = _nothing_on_screen()
	var across: Vector2 = nothing + Vector2(30, 30)
	await _drag(nothing, across)
	assert_eq(_selected(), [] as Array[Node], "without the plugin: a box selection of nothing")
	await _select(_feature())
	_plugin._on_toggled(true)
	var version: int = _history().get_version()
	var pad_at: Variant = _pad.get("position")
	await _drag(nothing, across)
	assert_eq(_selected(), [_feature()] as Array[Node], "with the tool on the selection stays")
	assert_eq(_pad.get("position"), pad_at, "nothing moved")
	assert_eq(_history().get_version(), version, "no undo step")


# A click on another node away from the path selects it, as without the plugin.
func test_a_click_on_another_node_selects_it() -> void:
	var nothing: Vector2 = _nothing_on_screen()
	var other: Node = _make_pad()
	other.name = "Other"
	_scene.add_child(other)
	other.owner = _scene
	_place(other, nothing)
	await _frames(2)
	await _click(nothing)
	assert_eq(_selected(), [other] as Array[Node], "without the plugin the click selects it")
	await _select(_feature())
	_plugin._on_toggled(true)
	await _click(nothing)
	assert_eq(_selected(), [other] as Array[Node], "the same with the tool on")
	other.free()


# The click that ends the review loop keeps the selection too.
func test_a_click_that_stops_the_review_keeps_the_selection() -> void:
	_plugin._on_toggled(true)
	await _drag_along_the_path()
	assert_true(_tool.is_reviewing(), "the result loops")
	await _frames(3)
	await _click(_nothing_on_screen())
	assert_false(_tool.is_reviewing(), "the click ends the loop")
	assert_eq(_selected(), [_feature()] as Array[Node], "and keeps the selection")
	assert_true(_history().undo())


## Hands a key to the plugin's viewport hook; true when the tool used it.
func _send_key(_event: InputEventKey) -> bool:
	return false


## Puts node (made by _make_pad) where the window point at shows.
func _place(_node: Node, _at: Vector2) -> void:
	pass


# The source time the feature shows when a test starts.
func _start_time() -> float:
	return 0.0


func _feature() -> Node:
	return _scene.get_node(_feature_name())


func _feature_on_screen() -> Vector2:
	var offset: Vector2 = _viewport().get_parent().get_global_rect().position
	return offset + _screen(DragimationPathSampler.feature_position(_feature()))


func _window() -> Window:
	return _viewport().get_parent().get_window()


func _button(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.button_mask = MOUSE_BUTTON_MASK_LEFT if pressed else 0
	event.position = at
	event.global_position = at
	return event


# A click as the OS sends it, one frame between the press and the release.
func _click(at: Vector2) -> void:
	_window().push_input(_button(at, true))
	await get_tree().process_frame
	_window().push_input(_button(at, false))
	for i: int in 3:
		await get_tree().process_frame


# A window point in the viewport far (80 px) from the path and the pad, the
# one nearest the middle (the viewport's corners hold its menus and zoom).
func _nothing_on_screen() -> Vector2:
	var rect: Rect2 = _viewport().get_parent().get_global_rect()
	var drawn: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _tool.path().points:
		drawn.append(rect.position + _screen(p))
	drawn.append(_feature_on_screen())
	var best: Vector2 = Vector2.INF
	for y: int in range(60, int(rect.size.y) - 60, 10):
		for x: int in range(60, int(rect.size.x) - 60, 10):
			var at: Vector2 = rect.position + Vector2(x, y)
			var far: bool = true
			for p: Vector2 in drawn:
				far = far and p.distance_to(at) > 80.0
			var nearer: bool = (
				at.distance_to(rect.get_center()) < best.distance_to(rect.get_center())
			)
			if far and (best == Vector2.INF or nearer):
				best = at
	assert_ne(best, Vector2.INF, "an empty point in the viewport")
	return best


# A press, a move in ten steps and a release, through the window.
func _drag(from: Vector2, to: Vector2) -> void:
	_window().push_input(_button(from, true))
	await get_tree().process_frame
	for i: int in range(1, 11):
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = from.lerp(to, i / 10.0)
		motion.global_position = motion.position
		motion.button_mask = MOUSE_BUTTON_MASK_LEFT
		_window().push_input(motion)
		await get_tree().process_frame
	_window().push_input(_button(to, false))
	await _frames(3)


# Drags the feature a quarter of its path (one retime and its review).
func _drag_along_the_path() -> void:
	var path: Dictionary = _tool.path()
	var offset: Vector2 = _viewport().get_parent().get_global_rect().position
	var start: float = _start_time()
	_window().push_input(_button(_feature_on_screen(), true))
	for e: int in range(1, 101):
		_now = 100.0 + e * 0.01
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = offset + _screen(TargetTiming.world_at(path, start + e * 0.0025))
		motion.global_position = motion.position
		motion.button_mask = MOUSE_BUTTON_MASK_LEFT
		_window().push_input(motion)
	var end: Vector2 = offset + _screen(TargetTiming.world_at(path, start + 0.25))
	_window().push_input(_button(end, false))
	await _frames(3)


func _selected() -> Array[Node]:
	return EditorInterface.get_selection().get_selected_nodes()


func _frames(count: int) -> void:
	for i: int in count:
		await get_tree().process_frame


func _select(node: Node) -> void:
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(node)
	await get_tree().process_frame
	_plugin._on_selection_changed()


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_scene))


func _key_times(animation: Animation) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in animation.track_get_key_count(0):
		out.append(animation.track_get_key_time(0, k))
	return out
