@tool
extends RefCounted
## The real assets of the throwaway asset project (tools/asset_project.py):
## every scene or imported file under res://data and its animations.


## Paths of every .glb, .gltf and .tscn under res://data.
static func files(folder: String = "res://data") -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	var dir: DirAccess = DirAccess.open(folder)
	if dir == null:
		return out
	for name: String in dir.get_files():
		if name.get_extension() in ["glb", "gltf", "tscn"]:
			out.append(folder.path_join(name))
	for sub: String in dir.get_directories():
		out.append_array(files(folder.path_join(sub)))
	out.sort()
	return out


## Instantiates file; the caller frees the root. The Godot demo scenes name
## scripts that are not shipped with them, which logs errors: those are not
## what the tests check, so they are not counted while loading.
static func instantiate(file: String) -> Node:
	ResourceLoader.set_abort_on_missing_resources(false)
	var logger: Object = Engine.get_meta(&"dragimation_test_logger", null)
	if logger != null:
		logger.call(&"ignore_errors", true)
	var scene: PackedScene = load(file)
	var root: Node = scene.instantiate() if scene != null else null
	if logger != null:
		logger.call(&"ignore_errors", false)
	return root


## Every AnimationPlayer under root.
static func players(root: Node) -> Array[AnimationPlayer]:
	var out: Array[AnimationPlayer] = []
	for node: Node in root.find_children("*", "AnimationPlayer", true, false):
		out.append(node)
	return out
