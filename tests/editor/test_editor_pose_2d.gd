@tool
extends "res://tests/editor/editor_pose_case.gd"
## Saving and ending the loop in the 2D editor: the coin.


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_2d.tscn"


func _screen_name() -> String:
	return "2D"


func _feature_name() -> String:
	return "Coin"


func _nudge() -> Variant:
	return Vector2(0, 30)


func _to_screen() -> Callable:
	return _plugin._to_screen_2d
