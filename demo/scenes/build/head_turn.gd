extends RefCounted
## The head turn: a simple character looks slowly from one side to the other
## and back, nodding a little so the nose draws a loop. The feature is a
## marker on the nose: rotation becomes a spatial path. Target: each sweep
## eases in and out (the head lingers at the sides).

const Parts := preload("res://demo/scenes/build/parts.gd")
const YAW: Array[float] = [-60.0, -30.0, 0.0, 30.0, 60.0, 30.0, 0.0, -30.0, -60.0]
const PITCH: Array[float] = [0.0, 8.0, 12.0, 8.0, 0.0, -8.0, -12.0, -8.0, 0.0]
const SWEEP: float = 2.2


## {"root", "feature", "title", "about", "target_keys"}.
static func build() -> Dictionary:
	var root: Node3D = Parts.stage(Vector3(0, 2.6, 3.6), Vector3(0, 1.6, 0))
	var skin: Color = Color(0.95, 0.75, 0.6)
	var body: MeshInstance3D = Parts.mesh("Body", Parts.capsule(0.4, 1.3), Color(0.3, 0.45, 0.8))
	body.position.y = 0.65
	Parts.add(root, body, root)
	var head: Node3D = Node3D.new()
	head.name = "Head"
	head.position = Vector3(0, 1.6, 0)
	Parts.add(root, head, root)
	Parts.add(head, Parts.mesh("Skull", Parts.sphere(0.32), skin), root)
	for side: float in [-1.0, 1.0]:
		var eye: MeshInstance3D = Parts.mesh(
			"Eye" + ("L" if side < 0 else "R"), Parts.sphere(0.05), Color(0.1, 0.1, 0.12)
		)
		eye.position = Vector3(0.11 * side, 0.08, 0.28)
		Parts.add(head, eye, root)
	var nose: MeshInstance3D = Parts.mesh("Nose", Parts.sphere(0.06), Color(0.9, 0.45, 0.4))
	nose.position = Vector3(0, -0.02, 0.34)
	Parts.add(head, nose, root)
	var turns: Array = []
	for i: int in YAW.size():
		var yaw: Quaternion = Quaternion(Vector3.UP, deg_to_rad(YAW[i]))
		turns.append(yaw * Quaternion(Vector3.RIGHT, deg_to_rad(PITCH[i])))
	var times: Array[float] = Parts.equal_spacing(YAW.size(), 4.0)
	Parts.animate(
		root, times, [[Animation.TYPE_ROTATION_3D, "Head", turns, Animation.INTERPOLATION_LINEAR]]
	)
	var target: Array[float] = []
	for i: int in YAW.size():
		# A sweep from -60 to 60 degrees as yaw = -60 cos(pi u): u = acos(-yaw / 60) / pi.
		var sweep: int = 0 if i <= 4 else 1
		var yaw_in_sweep: float = YAW[i] if sweep == 0 else -YAW[i]
		target.append((sweep + acos(clampf(-yaw_in_sweep / 60.0, -1.0, 1.0)) / PI) * SWEEP)
	return {
		"root": root,
		"feature": "Head/Nose",
		"title": "Head turn",
		"about":
		"Looking left to right and back; the nose marker draws the path. Target: ease in and out.",
		"target_keys": target,
	}
