@tool
extends "res://tests/editor/editor_click_case.gd"
## A click on the coin in the 2D editor, with a polygon under it.


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_2d.tscn"


func _screen_name() -> String:
	return "2D"


func _feature_name() -> String:
	return "Coin"


# At 0.5 s the coin is inside the 2D editor's default view.
func _start_time() -> float:
	return 0.5


func _make_pad() -> Node:
	var pad: Polygon2D = Polygon2D.new()
	pad.polygon = PackedVector2Array(
		[Vector2(-30, -30), Vector2(30, -30), Vector2(30, 30), Vector2(-30, 30)]
	)
	pad.position = (_feature() as Node2D).position
	return pad


func _place(node: Node, at: Vector2) -> void:
	var offset: Vector2 = _viewport().get_parent().get_global_rect().position
	var to_world: Transform2D = _viewport().global_canvas_transform.affine_inverse()
	(node as Node2D).position = to_world * (at - offset)


func _viewport() -> SubViewport:
	return EditorInterface.get_editor_viewport_2d()


func _screen(world: Vector3) -> Vector2:
	return _plugin._to_screen_2d(world)


func _send_key(event: InputEventKey) -> bool:
	return _plugin._forward_canvas_gui_input(event)
