extends RefCounted
## Opens a scene (.tscn, .scn, or an imported .glb/.gltf/...) or a resource
## (.tres/.res Animation or AnimationLibrary) and lists its animations.

const FileNames := preload("res://addons/dragimation/cli/file_names.gd")
const EDITABLE: PackedStringArray = ["tscn", "scn", "tres", "res"]

## Set by the command line: what Godot reported while loading (load_errors.gd).
static var errors: Logger = null


## The outcome's value is the source: {"root", "resource", "imported",
## "path", "animations": [{"player", "player_path", "library", "name",
## "qualified", "animation"}]}. in_tree: add the scene to the running tree
## (sampling needs it).
static func open(
	file: String, player_path: String = "", in_tree: bool = false
) -> DragimationOutcome:
	var path: String = FileNames.localize(file)
	var openable: DragimationOutcome = check_openable(file)
	if not openable.is_ok():
		return openable
	if errors != null:
		errors.clear()
	var resource: Resource = ResourceLoader.load(path, "", ResourceLoader.CACHE_MODE_IGNORE)
	if resource == null:
		var why: String = errors.first(path) if errors != null else ""
		return DragimationOutcome.failed(
			ERR_FILE_CORRUPT,
			(
				"%s could not be loaded%s; open it in Godot's editor to fix it, or restore it"
				% [file, (": " + why) if not why.is_empty() else ""]
			)
		)
	var out: Dictionary = {
		"root": null,
		"resource": resource,
		"imported": not path.get_extension().to_lower() in EDITABLE,
		"animations": [],
		"path": path,
	}
	if resource is PackedScene:
		var root: Node = (resource as PackedScene).instantiate()
		if root == null:
			return DragimationOutcome.failed(ERR_CANT_CREATE, "%s could not be instantiated" % file)
		out.root = root
		if in_tree:
			(Engine.get_main_loop() as SceneTree).root.add_child(root)
		var players: Array[Node] = []
		if player_path.is_empty():
			players = root.find_children("*", "AnimationMixer", true, false)
			if root is AnimationMixer:
				players.push_front(root)
		else:
			var player: Node = root.get_node_or_null(NodePath(player_path))
			if not player is AnimationMixer:
				close(out)
				return DragimationOutcome.failed(
					ERR_DOES_NOT_EXIST, "no AnimationPlayer '%s' in %s" % [player_path, file]
				)
			players = [player]
		for mixer: Node in players:
			_add_mixer(out, root, mixer)
	elif resource is Animation:
		out.animations.append(_entry(null, "", "", resource.resource_name, resource))
	elif resource is AnimationLibrary:
		var library: AnimationLibrary = resource
		for name: StringName in library.get_animation_list():
			out.animations.append(_entry(null, "", "", name, library.get_animation(name)))
	else:
		return DragimationOutcome.failed(
			ERR_FILE_UNRECOGNIZED, "%s is neither a scene nor an animation resource" % file
		)
	return DragimationOutcome.ok(out)


## The entry named qualified ("name" or "library/name") as the outcome's
## value, {} when there is none; refused when players at different paths
## both hold one.
static func find(source: Dictionary, qualified: String) -> DragimationOutcome:
	var found: Array[Dictionary] = []
	for entry: Dictionary in source.animations:
		if entry.qualified == qualified:
			found.append(entry)
	if found.size() > 1:
		var players: PackedStringArray = []
		for entry: Dictionary in found:
			players.append(entry.player_path)
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER,
			(
				"animation '%s' is in %d players of %s (%s); pick one with --player"
				% [qualified, found.size(), source.path, ", ".join(players)]
			)
		)
	return DragimationOutcome.ok(found[0] if not found.is_empty() else {})


## Opens file, finds the animation named qualified in it (among player's,
## when player is not ""), gives the outcome of action.call(source, entry)
## and closes the file. in_tree: as for open.
static func with_entry(
	file: String, player: String, qualified: String, in_tree: bool, action: Callable
) -> DragimationOutcome:
	var opened: DragimationOutcome = open(file, player, in_tree)
	if not opened.is_ok():
		return opened
	var source: Dictionary = opened.value
	var result: DragimationOutcome = find(source, qualified)
	if result.is_ok():
		result = (
			no_animation(qualified, file)
			if result.value.is_empty()
			else action.call(source, result.value)
		)
	close(source)
	return result


## The refusal of an animation that file does not hold.
static func no_animation(qualified: String, file: String) -> DragimationOutcome:
	return DragimationOutcome.failed(
		ERR_DOES_NOT_EXIST, "no animation named '%s' in %s" % [qualified, file]
	)


## Frees what open() instantiated.
static func close(source: Dictionary) -> void:
	var root: Node = source.get("root")
	if root != null and is_instance_valid(root):
		if root.is_inside_tree():
			root.get_parent().remove_child(root)
		root.free()


## Ok when file can be opened; else why not: a folder, missing, not a
## scene or animation, a missing sub-scene.
static func check_openable(file: String) -> DragimationOutcome:
	var path: String = FileNames.localize(file)
	var absolute: String = ProjectSettings.globalize_path(path)
	if DirAccess.dir_exists_absolute(absolute):
		return (
			DragimationOutcome
			. failed(
				ERR_FILE_CANT_OPEN,
				(
					(
						"%s is a folder; give a scene (.tscn, .scn), an animation resource (.tres, .res) "
						% file
					)
					+ "or an imported file (.glb, .gltf, ...) in it"
				)
			)
		)
	if not FileAccess.file_exists(absolute):
		return DragimationOutcome.failed(
			ERR_FILE_NOT_FOUND, "no such file %s; check the path" % file
		)
	if not ResourceLoader.exists(path):
		return DragimationOutcome.failed(
			ERR_FILE_UNRECOGNIZED,
			(
				(
					"%s is not a file Godot opens as a scene or animation (.%s); give a .tscn, "
					+ ".scn, .tres, .res or an imported file such as .glb"
				)
				% [file, path.get_extension()]
			)
		)
	for dependency: String in ResourceLoader.get_dependencies(path):
		var needed: String = dependency.get_slice("::", dependency.get_slice_count("::") - 1)
		if (
			needed.get_extension().to_lower() in ["tscn", "scn"]
			and not ResourceLoader.exists(needed)
		):
			return DragimationOutcome.failed(
				ERR_FILE_MISSING_DEPENDENCIES,
				(
					"%s instances the scene %s, which is missing; restore it or remove the instance"
					% [file, needed]
				)
			)
	return DragimationOutcome.ok()


static func _add_mixer(out: Dictionary, root: Node, mixer: Node) -> void:
	var m: AnimationMixer = mixer
	var player_path: String = str(root.get_path_to(m))
	for library_name: StringName in m.get_animation_library_list():
		var library: AnimationLibrary = m.get_animation_library(library_name)
		for name: StringName in library.get_animation_list():
			var qualified: String = (
				name if library_name.is_empty() else "%s/%s" % [library_name, name]
			)
			var entry: Dictionary = _entry(
				m, player_path, library_name, qualified, library.get_animation(name)
			)
			out.animations.append(entry)


static func _entry(
	player: AnimationMixer,
	player_path: String,
	library: String,
	qualified: String,
	animation: Animation
) -> Dictionary:
	return {
		"player": player,
		"player_path": player_path,
		"library": library,
		"name": StringName(qualified),
		"qualified": qualified,
		"animation": animation,
	}
