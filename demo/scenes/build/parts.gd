extends RefCounted
## What every demo scene is made of: a stage (camera, light, floor), simple
## meshes, and an animation whose keys are all at the same, equally spaced
## times (as in the paper's study), one track per animated property.

## Frames per second of every demo animation: errors are counted in these.
const FPS: float = 30.0


## A stage with a camera at eye looking at target, a light and a floor.
static func stage(eye: Vector3, target: Vector3) -> Node3D:
	var root: Node3D = Node3D.new()
	root.name = "Stage"
	var camera: Camera3D = Camera3D.new()
	camera.name = "Camera"
	camera.fov = 50.0
	camera.transform = Transform3D(Basis.looking_at(target - eye), eye)
	camera.current = true
	root.add_child(camera)
	var light: DirectionalLight3D = DirectionalLight3D.new()
	light.name = "Sun"
	light.rotation_degrees = Vector3(-50, -30, 0)
	light.shadow_enabled = true
	root.add_child(light)
	var environment: WorldEnvironment = WorldEnvironment.new()
	environment.name = "Environment"
	environment.environment = Environment.new()
	environment.environment.background_mode = Environment.BG_COLOR
	environment.environment.background_color = Color(0.16, 0.18, 0.22)
	environment.environment.ambient_light_source = Environment.AMBIENT_SOURCE_COLOR
	environment.environment.ambient_light_color = Color(0.45, 0.47, 0.5)
	root.add_child(environment)
	var plane: PlaneMesh = PlaneMesh.new()
	plane.size = Vector2(20, 12)
	root.add_child(mesh("Floor", plane, Color(0.32, 0.34, 0.36)))
	return root


## A MeshInstance3D named name showing shape in colour.
static func mesh(name: String, shape: Mesh, colour: Color) -> MeshInstance3D:
	var instance: MeshInstance3D = MeshInstance3D.new()
	instance.name = name
	instance.mesh = shape
	var material: StandardMaterial3D = StandardMaterial3D.new()
	material.albedo_color = colour
	instance.material_override = material
	return instance


## A sphere mesh of radius.
static func sphere(radius: float) -> SphereMesh:
	var s: SphereMesh = SphereMesh.new()
	s.radius = radius
	s.height = radius * 2.0
	return s


## A capsule mesh of radius and total height.
static func capsule(radius: float, height: float) -> CapsuleMesh:
	var c: CapsuleMesh = CapsuleMesh.new()
	c.radius = radius
	c.height = height
	return c


## Adds child under parent and makes root its owner, so it is saved.
static func add(parent: Node, child: Node, root: Node) -> Node:
	parent.add_child(child)
	_own(child, root)
	return child


## The animation "act" under a new AnimationPlayer "Player" of root: keys at
## times[i] for every track in tracks ([type, path, values, interpolation]).
static func animate(root: Node, times: Array[float], tracks: Array) -> Animation:
	var animation: Animation = Animation.new()
	animation.length = times[-1]
	animation.step = 1.0 / FPS
	for spec: Array in tracks:
		var track: int = animation.add_track(spec[0])
		animation.track_set_path(track, spec[1])
		animation.track_set_interpolation_type(track, spec[3])
		var values: Array = spec[2]
		for i: int in times.size():
			animation.track_insert_key(track, times[i], values[i])
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"act", animation)
	var player: AnimationPlayer = AnimationPlayer.new()
	player.name = "Player"
	player.add_animation_library(&"", library)
	root.add_child(player)
	player.owner = root
	return animation


## n times equally spaced from 0 to length.
static func equal_spacing(n: int, length: float) -> Array[float]:
	var out: Array[float] = []
	for i: int in n:
		out.append(length * i / (n - 1))
	return out


## Rotations about z (degrees) as quaternions, for a rotation track.
static func turns(axis: Vector3, degrees: Array) -> Array:
	var out: Array = []
	for d: float in degrees:
		out.append(Quaternion(axis, deg_to_rad(d)))
	return out


## Gives every node under root (not root itself) root as owner.
static func own_all(root: Node) -> void:
	for child: Node in root.get_children():
		_own(child, root)


static func _own(node: Node, root: Node) -> void:
	node.owner = root
	for child: Node in node.get_children():
		_own(child, root)
