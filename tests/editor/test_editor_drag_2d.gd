@tool
extends "res://tests/editor/editor_drag_case.gd"
## The tool in the 2D editor: the coin's path through _forward_canvas_gui_input.


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_2d.tscn"


func _feature_name() -> String:
	return "Coin"


func _send(event: InputEvent) -> bool:
	return _plugin._forward_canvas_gui_input(event)


func _screen(world: Vector3) -> Vector2:
	return _plugin._to_screen_2d(world)
