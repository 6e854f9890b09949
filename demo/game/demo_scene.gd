extends RefCounted
## One demo scene with its target timing (demo/scenes/NAME.tscn and
## NAME.target.json), and what a trial needs from it: the animation, the
## feature's motion path on screen, the key times before and the target.

## The scenes in the order the demo offers them.
const NAMES: Array[String] = ["tutorial_jump", "bouncing_ball", "jumping_lamp", "head_turn"]

var name: String = ""
var title: String = ""
var about: String = ""
var root: Node3D
var player: AnimationPlayer
var animation: Animation
var feature: Node3D
var camera: Camera3D
var fps: float = 30.0
## Key times as authored (equally spaced) and as the target wants them.
var source_keys: PackedFloat64Array = PackedFloat64Array()
var target_keys: PackedFloat64Array = PackedFloat64Array()
## The feature's sampled path: source times and global positions.
var times: PackedFloat64Array = PackedFloat64Array()
var points: PackedVector3Array = PackedVector3Array()
var _viewport: SubViewport


## Instantiates scene name (not yet in a tree). The outcome's value is the
## scene; refused when the scene or its target is missing or broken.
static func open(scene_name: String) -> DragimationOutcome:
	var scene: RefCounted = new()
	scene.name = scene_name
	var loaded: DragimationOutcome = scene._load()
	if not loaded.is_ok():
		if is_instance_valid(scene.root):
			scene.root.free()
		return loaded.with_context("demo scene %s" % scene_name)
	return DragimationOutcome.ok(scene)


## Puts the scene under parent in a viewport of view_size of its own, so its
## camera projects at that size whatever the window is (headless: 64 px).
func mount(parent: Node, view_size: Vector2i = Vector2i(1280, 720)) -> void:
	_viewport = SubViewport.new()
	_viewport.size = view_size
	_viewport.own_world_3d = true
	parent.add_child(_viewport)
	_viewport.add_child(root)
	camera.make_current()


## Frees the scene and the viewport mount() made.
func unmount() -> void:
	if _viewport != null:
		_viewport.get_parent().remove_child(_viewport)
		_viewport.free()
	elif is_instance_valid(root):
		root.free()


## Samples the feature's path; call once the root is in a tree. The
## outcome says why when it could not be sampled (times and points stay).
func sample() -> DragimationOutcome:
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(player, &"act", feature)
	if sampled.is_ok():
		times = sampled.times
		points = sampled.points
	return sampled


## The path as the scene's camera shows it.
func screen_path() -> PackedVector2Array:
	var out: PackedVector2Array = PackedVector2Array()
	out.resize(points.size())
	for i: int in points.size():
		out[i] = camera.unproject_position(points[i])
	return out


## The animation's distinct key times now (every track shares them).
func key_times() -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in animation.track_get_key_count(0):
		out.append(animation.track_get_key_time(0, k))
	return out


## The time map that plays the target timing: key i's source time at its
## target time, linear between keys.
func target_map() -> DragimationTimeMap:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	for i: int in source_keys.size():
		map.add(source_keys[i], target_keys[i])
	map.finalize(0.0, animation.length, 1.0)
	return map


func _load() -> DragimationOutcome:
	var base: String = "res://demo/scenes/%s" % name
	var packed: PackedScene = load(base + ".tscn") as PackedScene
	var text: String = FileAccess.get_file_as_string(base + ".target.json")
	var target: Variant = JSON.parse_string(text)
	if packed == null or not target is Dictionary:
		return DragimationOutcome.failed(
			ERR_FILE_NOT_FOUND, "missing %s.tscn or its .target.json" % base
		)
	root = packed.instantiate() as Node3D
	player = root.get_node_or_null(NodePath(target.get("player", "Player"))) as AnimationPlayer
	feature = root.get_node_or_null(NodePath(target.get("feature", ""))) as Node3D
	camera = root.get_node_or_null("Camera") as Camera3D
	if player == null or feature == null or camera == null:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "the scene lacks its player, feature or camera"
		)
	# Instances of one scene share its animation resource: each demo scene
	# retimes a copy of its own, so the reference view and reloads stay put.
	var shared: AnimationLibrary = player.get_animation_library(&"")
	var own: AnimationLibrary = AnimationLibrary.new()
	for clip: StringName in shared.get_animation_list():
		own.add_animation(clip, shared.get_animation(clip).duplicate(true))
	player.remove_animation_library(&"")
	player.add_animation_library(&"", own)
	animation = player.get_animation(StringName(target.get("animation", "act")))
	title = target.get("title", name)
	about = target.get("about", "")
	fps = target.get("fps", 30.0)
	source_keys = PackedFloat64Array(target.get("source_keys", []))
	target_keys = PackedFloat64Array(target.get("target_keys", []))
	if animation == null or source_keys.size() != target_keys.size() or source_keys.size() < 2:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "the target timing does not fit the animation"
		)
	if key_times().size() != source_keys.size():
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "the scene's keys are not the ones its target timing names"
		)
	return DragimationOutcome.ok()
