@tool
extends RefCounted
## The Godot way out of a read-only imported animation: a copy saved to its
## own .tres, put in place of the import in the player's library as one undo
## step. The import itself is never written.


## Saves animation_name of player to a free name in folder (default: the
## edited scene's) and swaps it into the player's library. The outcome's
## value is the saved path.
static func save_copy(
	player: AnimationPlayer,
	animation_name: StringName,
	folder: String,
	undo_redo: EditorUndoRedoManager
) -> DragimationOutcome:
	if folder.is_empty():
		var scene: Node = EditorInterface.get_edited_scene_root()
		var has_file: bool = scene != null and not scene.scene_file_path.is_empty()
		folder = scene.scene_file_path.get_base_dir() if has_file else "res://"
	var animation: Animation = player.get_animation(animation_name)
	var parts: PackedStringArray = String(animation_name).split("/")
	var library_name: StringName = StringName(parts[0]) if parts.size() > 1 else &""
	var clip: StringName = StringName(parts[parts.size() - 1])
	var old_library: AnimationLibrary = player.get_animation_library(library_name)
	var path: String = _free_path(folder, "%s.tres" % String(clip).validate_filename())
	var copy: Animation = animation.duplicate(true)
	copy.resource_name = clip
	var err: Error = ResourceSaver.save(copy, path)
	if err != OK:
		return DragimationOutcome.failed(err, "Could not save %s (%s)." % [path, error_string(err)])
	copy.take_over_path(path)
	var new_library: AnimationLibrary = AnimationLibrary.new()
	for name: StringName in old_library.get_animation_list():
		new_library.add_animation(name, copy if name == clip else old_library.get_animation(name))
	if undo_redo != null:
		undo_redo.create_action(
			"Dragimation: save '%s' to %s" % [animation_name, path], UndoRedo.MERGE_DISABLE, player
		)
		undo_redo.add_do_method(player, &"remove_animation_library", library_name)
		undo_redo.add_do_method(player, &"add_animation_library", library_name, new_library)
		undo_redo.add_undo_method(player, &"remove_animation_library", library_name)
		undo_redo.add_undo_method(player, &"add_animation_library", library_name, old_library)
		undo_redo.commit_action(true)
	else:
		player.remove_animation_library(library_name)
		player.add_animation_library(library_name, new_library)
	return DragimationOutcome.ok(path)


static func _free_path(folder: String, file: String) -> String:
	var path: String = folder.path_join(file)
	var n: int = 2
	while FileAccess.file_exists(path):
		path = folder.path_join("%s_%d.%s" % [file.get_basename(), n, file.get_extension()])
		n += 1
	return path
