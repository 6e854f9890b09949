@tool
extends "res://tests/editor/editor_pose_case.gd"
## Saving and ending the loop in the 3D editor: the ball.


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_3d.tscn"


func _screen_name() -> String:
	return "3D"


func _feature_name() -> String:
	return "Ball"


func _nudge() -> Variant:
	return Vector3(0, 0, 0.5)


func _to_screen() -> Callable:
	var camera: Camera3D = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	return camera.unproject_position
