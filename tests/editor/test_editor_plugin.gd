@tool
extends "res://tests/runner/test_case.gd"
## Enabling and disabling the plugin leaves nothing behind, and the tool
## explains what it cannot time.

const Fixtures := preload("res://tests/support/fixtures.gd")
const PLUGIN_SCRIPT: String = "res://addons/dragimation/plugin.gd"


func test_enable_then_disable_leaves_nothing_behind() -> void:
	var root: Node = get_tree().root
	var selection: EditorSelection = EditorInterface.get_selection()
	var nodes_before: int = _count(root)
	var connections_before: int = selection.selection_changed.get_connections().size()
	var second: EditorPlugin = load(PLUGIN_SCRIPT).new()
	EditorInterface.get_base_control().add_child(second)
	await get_tree().process_frame
	assert_gt(_count(root), nodes_before + 1, "the dock and the toolbar toggles were added")
	assert_eq(selection.selection_changed.get_connections().size(), connections_before + 1)
	EditorInterface.get_base_control().remove_child(second)
	second.free()
	for i: int in 3:
		await get_tree().process_frame
	assert_eq(_count(root), nodes_before, "every node it added is gone")
	assert_eq(selection.selection_changed.get_connections().size(), connections_before)


func test_read_only_animation_is_explained_and_untouched() -> void:
	var plugin: EditorPlugin = Engine.get_meta(&"dragimation_plugin")
	var tool: RefCounted = plugin.tool
	var scene_path: String = "res://tests/editor/scenes/ball_3d.tscn"
	EditorInterface.open_scene_from_path(scene_path)
	EditorInterface.reload_scene_from_path(scene_path)
	await get_tree().process_frame
	var scene: Node = EditorInterface.get_edited_scene_root()
	var player: AnimationPlayer = scene.get_node("Player")
	# An animation that lives in an imported file, as a glTF's does.
	var imported: Animation = player.get_animation(&"bounce").duplicate(true)
	imported.take_over_path("res://characters/hero.glb::Animation_bounce")
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"run", imported)
	player.add_animation_library(&"hero", library)
	tool.enabled = true
	tool.select(scene, scene.get_node("Ball"))
	tool.set_animation(&"hero/run")
	assert_has(tool.message, "hero.glb")
	assert_has(tool.message, "read-only")
	var before: Array = Fixtures.dump(imported)
	var camera: Camera3D = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = camera.unproject_position(scene.get_node("Ball").global_position)
	var to_screen: Callable = func(p: Vector3) -> Vector2: return camera.unproject_position(p)
	var toasts: Array[String] = []
	tool.action_refused.connect(func(text: String) -> void: toasts.append(text))
	assert_false(tool.gui_input(press, to_screen), "no drag starts on a read-only animation")
	assert_eq(toasts.size(), 1, "a refusal in the viewport is a toast, where the eye is")
	assert_eq(Fixtures.dump(imported), before)
	# The way out: save it to its own file, then it can be timed; one undo step.
	assert_true(tool.needs_own_resource())
	var folder: String = "res://build/test-own-resource"
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(folder))
	var saved: String = tool.make_own_resource(folder)
	assert_true(saved.begins_with(folder), "saved to %s" % saved)
	assert_true(FileAccess.file_exists(saved))
	assert_false(tool.needs_own_resource(), "the player now uses the saved copy")
	assert_eq(tool.get_animation().resource_path, saved)
	assert_eq(Fixtures.dump(tool.get_animation()), before, "the copy has the same keys")
	assert_eq(Fixtures.dump(imported), before, "the import is untouched")
	assert_true(tool.gui_input(press, to_screen), "now a drag starts")
	tool.cancel()
	var manager: EditorUndoRedoManager = plugin.get_undo_redo()
	manager.get_history_undo_redo(manager.get_object_history_id(player)).undo()
	assert_eq(player.get_animation(&"hero/run"), imported, "undo puts the import back")
	DirAccess.remove_absolute(ProjectSettings.globalize_path(saved))
	player.remove_animation_library(&"hero")
	tool.enabled = false


func _count(node: Node) -> int:
	var total: int = 1
	for child: Node in node.get_children(true):
		total += _count(child)
	return total
