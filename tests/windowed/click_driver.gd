@tool
extends RefCounted
## Sets up the real, windowed editor for a click on the feature
## (tests/windowed/click_*.sh): opens the test scene, puts a node that picks
## up clicks (the pad) under the feature, selects the feature, turns the tool
## on and writes where the feature is on the screen (at.json). After the
## shell's XTest click (the file clicked) it writes what the editor selected
## and whether anything was retimed (result.json). Mode 2d or 3d, files in
## DRAGIMATION_WINDOWED_DIR.

const DefaultSettings := preload("res://tests/support/default_settings.gd")
const DriverFiles := preload("res://tests/windowed/driver_files.gd")
const SCENE_2D: String = "res://tests/editor/scenes/ball_2d.tscn"
const SCENE_3D: String = "res://tests/editor/scenes/ball_3d.tscn"


## Drives the editor; quits it when the shell script says it is done.
func run(plugin: EditorPlugin) -> void:
	var tree: SceneTree = plugin.get_tree()
	var settings: DefaultSettings = DefaultSettings.new()
	settings.apply()
	var out_dir: String = OS.get_environment("DRAGIMATION_WINDOWED_DIR")
	var is_2d: bool = OS.get_environment("DRAGIMATION_WINDOWED_MODE") == "2d"
	EditorInterface.get_base_control().get_window().mode = Window.MODE_MAXIMIZED
	for i: int in 30:
		await tree.process_frame
	EditorInterface.open_scene_from_path(SCENE_2D if is_2d else SCENE_3D)
	EditorInterface.set_main_screen_editor("2D" if is_2d else "3D")
	for i: int in 30:
		await tree.process_frame
	var scene: Node = EditorInterface.get_edited_scene_root()
	var feature: Node = scene.get_node("Coin" if is_2d else "Ball")
	# At 0.5 s the coin is inside the 2D editor's default view.
	(scene.get_node("Player") as AnimationPlayer).seek(0.5 if is_2d else 0.0, true)
	var pad: Node = _pad(is_2d, feature)
	scene.add_child(pad)
	pad.owner = scene
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(feature)
	await tree.process_frame
	plugin._button_2d.button_pressed = true
	for i: int in 30:
		await tree.process_frame
	var animation: Animation = plugin.tool.get_animation()
	var keys: PackedFloat64Array = DriverFiles.first_track_times(animation)
	var viewport: SubViewport = (
		EditorInterface.get_editor_viewport_2d()
		if is_2d
		else EditorInterface.get_editor_viewport_3d(0)
	)
	var world: Vector3 = DragimationPathSampler.feature_position(feature)
	var local: Vector2 = (
		plugin._to_screen_2d(world) if is_2d else viewport.get_camera_3d().unproject_position(world)
	)
	var at: Vector2 = (
		Vector2(DisplayServer.window_get_position())
		+ (viewport.get_parent() as Control).get_global_rect().position
		+ local
	)
	DriverFiles.write_json(out_dir.path_join("at.json"), {"x": at.x, "y": at.y})
	await _wait_for(tree, out_dir.path_join("clicked"))
	for i: int in 10:
		await tree.process_frame
	var names: Array = []
	for node: Node in selection.get_selected_nodes():
		names.append(String(node.name))
	(
		DriverFiles
		. write_json(
			out_dir.path_join("result.json"),
			{
				"selected": names,
				"armed": plugin.tool.is_dragging(),
				"retimed": DriverFiles.first_track_times(animation) != keys,
				"message": plugin.tool.message,
			}
		)
	)
	await _wait_for(tree, out_dir.path_join("done"))
	pad.free()
	settings.restore()
	tree.quit(0)


# A polygon (2D) or a box (3D) round the feature: Godot selects it on a click there.
func _pad(is_2d: bool, feature: Node) -> Node:
	var pad: Node
	if is_2d:
		var polygon: Polygon2D = Polygon2D.new()
		polygon.polygon = PackedVector2Array(
			[Vector2(-30, -30), Vector2(30, -30), Vector2(30, 30), Vector2(-30, 30)]
		)
		polygon.color = Color(0.3, 0.5, 0.9, 0.6)
		polygon.position = (feature as Node2D).position
		pad = polygon
	else:
		var box: MeshInstance3D = MeshInstance3D.new()
		var mesh: BoxMesh = BoxMesh.new()
		mesh.size = Vector3.ONE
		box.mesh = mesh
		box.position = (feature as Node3D).position
		pad = box
	pad.name = "Pad"
	return pad


func _wait_for(tree: SceneTree, path: String) -> void:
	await DriverFiles.wait_for(tree, path, 120.0, 0.2)
