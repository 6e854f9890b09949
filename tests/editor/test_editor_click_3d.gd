@tool
extends "res://tests/editor/editor_click_case.gd"
## A click on the ball in the 3D editor, inside a box that picks up clicks.


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_3d.tscn"


func _screen_name() -> String:
	return "3D"


func _feature_name() -> String:
	return "Ball"


func _make_pad() -> Node:
	var pad: MeshInstance3D = MeshInstance3D.new()
	var box: BoxMesh = BoxMesh.new()
	box.size = Vector3.ONE
	pad.mesh = box
	pad.position = (_feature() as Node3D).position
	return pad


func _place(node: Node, at: Vector2) -> void:
	var offset: Vector2 = _viewport().get_parent().get_global_rect().position
	var camera: Camera3D = _viewport().get_camera_3d()
	var depth: float = camera.global_position.distance_to((_feature() as Node3D).global_position)
	(node as Node3D).position = camera.project_position(at - offset, depth)


func _viewport() -> SubViewport:
	return EditorInterface.get_editor_viewport_3d(0)


func _screen(world: Vector3) -> Vector2:
	return _viewport().get_camera_3d().unproject_position(world)


func _send_key(event: InputEventKey) -> bool:
	var camera: Camera3D = _viewport().get_camera_3d()
	return _plugin._forward_3d_gui_input(camera, event) == EditorPlugin.AFTER_GUI_INPUT_STOP
