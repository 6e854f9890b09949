@tool
extends "res://tests/runner/test_case.gd"
## The overlay in the real (headless) editor: the path, its ticks and keys
## are made once per path and view and kept in a canvas item of their own
## (a redraw draws only the current point); the tool asks for a redraw only
## when what it shows changed (not for a hover or a press, but for a drag's
## motion and a new view); the path is hidden when the tool is off; and what
## a press needs is made ready before it, once the view stays still.

const OverlayProbe := preload("res://tests/editor/overlay_probe.gd")
const PreparedProbe := preload("res://tests/techniques/prepared_probe.gd")
const SCENE: String = "res://tests/editor/scenes/ball_3d.tscn"

var _plugin: EditorPlugin
var _tool: RefCounted
var _scene: Node
var _camera: Camera3D
var _overlay: Control
var _view: Array = []


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	# The plugin's own frames would prepare and draw for its view in between.
	_plugin.set_process(false)
	EditorInterface.open_scene_from_path(SCENE)
	EditorInterface.reload_scene_from_path(SCENE)
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	_camera = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	_view = [_camera.get_camera_transform(), _camera.get_viewport().get_visible_rect().size]
	_tool.enabled = true
	_tool.select(_scene, _scene.get_node("Ball"))
	_overlay = Control.new()
	_overlay.set_anchors_preset(Control.PRESET_FULL_RECT)
	EditorInterface.get_base_control().add_child(_overlay)
	_overlay.draw.connect(func() -> void: _tool.draw(_overlay, _to_screen, _view))


func after_each() -> void:
	_tool.cancel()
	_tool.enabled = false
	_overlay.queue_free()
	_plugin.set_process(true)


func test_the_path_is_made_once_per_view_and_redrawn_from_it() -> void:
	await _redraw()
	var version: int = OverlayProbe.version(_tool)
	var made: Dictionary = OverlayProbe.drawables(_tool)
	assert_false(made.is_empty(), "the path was made")
	assert_true(OverlayProbe.is_shown(_tool, _overlay), "and is shown")
	await _redraw()
	assert_eq(OverlayProbe.version(_tool), version, "the same path on the same view")
	assert_true(is_same(OverlayProbe.drawables(_tool), made), "not made again")
	_view = [Transform3D.IDENTITY, Vector2(640, 480)]
	await _redraw()
	assert_gt(OverlayProbe.version(_tool), version, "a new view projects it anew")
	assert_false(is_same(OverlayProbe.drawables(_tool), made), "and makes it again")


func test_only_what_moves_asks_for_a_redraw() -> void:
	await _redraw()
	assert_false(_tool.redraw_needed(_view), "nothing changed since it was drawn")
	var at: Vector2 = _to_screen.call(_scene.get_node("Ball").global_position)
	_tool.gui_input(_motion(at + Vector2(40, 40)), _to_screen, _view)
	assert_false(_tool.redraw_needed(_view), "a hover shows nothing new")
	assert_true(_tool.gui_input(_button(at, true), _to_screen, _view), "the press arms")
	assert_false(_tool.redraw_needed(_view), "neither does the press")
	var path: Dictionary = _tool.path()
	for i: int in range(1, 60):
		_tool.gui_input(_motion(_to_screen.call(path.points[i * 8])), _to_screen, _view)
	assert_true(_tool.is_dragging(), "the drag started")
	assert_true(_tool.redraw_needed(_view), "the current point moved")
	await _redraw()
	assert_false(_tool.redraw_needed(_view), "drawn where it is")
	assert_true(_tool.redraw_needed([Transform3D.IDENTITY, Vector2(1, 1)]), "another view")


func test_the_path_is_hidden_when_the_tool_is_off_or_has_no_feature() -> void:
	await _redraw()
	assert_true(OverlayProbe.is_shown(_tool, _overlay))
	_tool.enabled = false
	assert_false(OverlayProbe.is_shown(_tool, _overlay), "hidden with the tool off")
	_tool.enabled = true
	await _redraw()
	assert_true(OverlayProbe.is_shown(_tool, _overlay), "shown again")
	_tool.select(_scene, null)
	assert_false(OverlayProbe.is_shown(_tool, _overlay), "hidden with nothing selected")


func test_what_a_press_needs_is_made_ready_once_the_view_stays() -> void:
	await _redraw()
	_tool.prepare_press(_to_screen, [Transform3D.IDENTITY, Vector2(2, 2)])
	_tool.prepare_press(_to_screen, _view)
	assert_true(
		PreparedProbe.prepared(_tool.techniques.drag) == null, "not while the view still moves"
	)
	_tool.prepare_press(_to_screen, _view)
	var made: RefCounted = PreparedProbe.prepared(_tool.techniques.drag)
	assert_true(made != null, "ready once the view stayed")
	assert_true(_tool.techniques.is_prepared())
	var at: Vector2 = _to_screen.call(_scene.get_node("Ball").global_position)
	assert_true(_tool.gui_input(_button(at, true), _to_screen, _view), "the press arms")
	assert_true(PreparedProbe.prepared(_tool.techniques.drag) == null, "and took it")


func _redraw() -> void:
	_overlay.queue_redraw()
	await get_tree().process_frame


func _to_screen(p: Vector3) -> Vector2:
	return _camera.unproject_position(p)


func _button(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


func _motion(at: Vector2) -> InputEventMouseMotion:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	return event
