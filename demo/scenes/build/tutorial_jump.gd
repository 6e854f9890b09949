extends RefCounted
## The tutorial: a humanoid made of capsules crouches, jumps forward and
## lands. Short and simple, to learn a technique on. The feature is the hips.

const Parts := preload("res://demo/scenes/build/parts.gd")
const TARGET: Array[float] = [0.0, 0.75, 1.2, 1.65, 2.3]


## {"root", "feature", "title", "about", "target_keys"}.
static func build() -> Dictionary:
	var root: Node3D = Parts.stage(Vector3(0, 1.6, 8), Vector3(0, 1.2, 0))
	var cloth: Color = Color(0.35, 0.7, 0.45)
	var hips: Node3D = Node3D.new()
	hips.name = "Hips"
	hips.position = Vector3(-1.8, 1.0, 0)
	Parts.add(root, hips, root)
	var torso: MeshInstance3D = Parts.mesh("Torso", Parts.capsule(0.22, 0.8), cloth)
	torso.position.y = 0.4
	Parts.add(hips, torso, root)
	var head: MeshInstance3D = Parts.mesh("Head", Parts.sphere(0.17), Color(0.95, 0.75, 0.6))
	head.position.y = 0.98
	Parts.add(hips, head, root)
	for side: float in [-1.0, 1.0]:
		var leg: MeshInstance3D = Parts.mesh(
			"Leg%d" % side, Parts.capsule(0.09, 0.95), cloth.darkened(0.3)
		)
		leg.position = Vector3(0, -0.47, 0.12 * side)
		Parts.add(hips, leg, root)
		var arm: MeshInstance3D = Parts.mesh(
			"Arm%d" % side, Parts.capsule(0.07, 0.7), cloth.lightened(0.2)
		)
		arm.position = Vector3(0, 0.45, 0.3 * side)
		Parts.add(hips, arm, root)
	# stand, crouch, apex, land (knees bent), stand
	var at: Array = [
		Vector3(-1.8, 1.0, 0),
		Vector3(-1.6, 0.7, 0),
		Vector3(0.0, 2.0, 0),
		Vector3(1.6, 0.7, 0),
		Vector3(1.8, 1.0, 0),
	]
	var lean: Array = Parts.turns(Vector3(0, 0, 1), [0.0, -20.0, 5.0, -25.0, 0.0])
	(
		Parts
		. animate(
			root,
			Parts.equal_spacing(TARGET.size(), 2.0),
			[
				[Animation.TYPE_POSITION_3D, "Hips", at, Animation.INTERPOLATION_CUBIC],
				[Animation.TYPE_ROTATION_3D, "Hips", lean, Animation.INTERPOLATION_LINEAR],
			]
		)
	)
	return {
		"root": root,
		"feature": "Hips",
		"title": "Tutorial: a jump",
		"about": "Crouch, jump, land. Short and simple; the feature is the hips.",
		"target_keys": TARGET,
	}
