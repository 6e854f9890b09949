@tool
extends "res://tests/editor/editor_drag_case.gd"
## The tool in the 2D editor: the coin's path through _forward_canvas_gui_input.


func test_selecting_finds_player_and_animation() -> void:
	check_selecting_finds_player_and_animation()


func test_drag_retimes_as_performed_and_undo_redo() -> void:
	await check_drag_retimes_as_performed_and_undo_redo()


func test_escape_cancels_and_restores() -> void:
	check_escape_cancels_and_restores()


func test_press_away_from_feature_goes_to_editor() -> void:
	check_press_away_from_feature_goes_to_editor()


func test_disabled_tool_passes_everything() -> void:
	check_disabled_tool_passes_everything()


func _scene_path() -> String:
	return "res://tests/editor/scenes/ball_2d.tscn"


func _feature_name() -> String:
	return "Coin"


func _send(event: InputEvent) -> bool:
	return _plugin._forward_canvas_gui_input(event)


func _screen(world: Vector3) -> Vector2:
	return _plugin._to_screen_2d(world)
