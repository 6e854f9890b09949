@tool
extends "res://tests/editor/editor_drag_case.gd"
## The tool in the 3D editor: the ball's 3D path through _forward_3d_gui_input.

var _camera: Camera3D


func before_each() -> void:
	_camera = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	await super()


func test_static_feature_and_unanimated_node_explain() -> void:
	await _select("Post")
	assert_eq(_tool.player, _scene.get_node("Player"))
	_tool.path()
	assert_has(_tool.message, "does not move")
	assert_false(_press(_screen(Vector3(0, -1, -1))))
	await _select("Loose")
	assert_null(_tool.player)
	assert_has(_tool.message, "No AnimationPlayer")


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_3d.tscn"


func _feature_name() -> String:
	return "Ball"


func _send(event: InputEvent) -> bool:
	return _plugin._forward_3d_gui_input(_camera, event) == EditorPlugin.AFTER_GUI_INPUT_STOP


func _screen(world: Vector3) -> Vector2:
	return _camera.unproject_position(world)
