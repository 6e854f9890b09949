extends RefCounted
## The jumping lamp: a desk lamp (base, two arm segments, head) hops to the
## right with anticipation and follow-through. The feature is the head, whose
## path comes from the base's jump and the arms' bending together. Target:
## a slow crouch, a snap into the jump, a hang at the top, a quick landing,
## a squash and a slow settle.

const Parts := preload("res://demo/scenes/build/parts.gd")
const ARM: float = 0.9
const TARGET: Array[float] = [0.0, 0.8, 1.05, 1.45, 1.75, 2.0, 2.7]


## {"root", "feature", "title", "about", "target_keys"}.
static func build() -> Dictionary:
	var root: Node3D = Parts.stage(Vector3(0, 1.8, 8.5), Vector3(0, 1.2, 0))
	var metal: Color = Color(0.85, 0.85, 0.8)
	var lamp: Node3D = Node3D.new()
	lamp.name = "Lamp"
	lamp.position = Vector3(-2.0, 0.0, 0.0)
	Parts.add(root, lamp, root)
	var base: MeshInstance3D = Parts.mesh("BaseMesh", _disc(), metal)
	base.position.y = 0.05
	Parts.add(lamp, base, root)
	var lower: Node3D = _segment("LowerArm", Vector3(0, 0.1, 0), metal, lamp, root)
	var upper: Node3D = _segment("UpperArm", Vector3(0, ARM, 0), metal, lower, root)
	var head: Node3D = Node3D.new()
	head.name = "Head"
	head.position = Vector3(0, ARM, 0)
	Parts.add(upper, head, root)
	var shade: CylinderMesh = CylinderMesh.new()
	shade.top_radius = 0.08
	shade.bottom_radius = 0.3
	shade.height = 0.4
	var shade_mesh: MeshInstance3D = Parts.mesh("Shade", shade, Color(0.95, 0.8, 0.3))
	shade_mesh.rotation_degrees = Vector3(0, 0, -110)
	shade_mesh.position = Vector3(0.15, 0.0, 0.0)
	Parts.add(head, shade_mesh, root)
	# rest, crouch, stretch (take-off), apex, touch down, squash, settle
	var base_at: Array = [
		Vector3(-2.0, 0, 0),
		Vector3(-2.0, 0, 0),
		Vector3(-1.5, 0.35, 0),
		Vector3(0.0, 1.5, 0),
		Vector3(1.6, 0.0, 0),
		Vector3(1.7, 0.0, 0),
		Vector3(1.7, 0.0, 0),
	]
	var times: Array[float] = Parts.equal_spacing(TARGET.size(), 2.4)
	var bend: Vector3 = Vector3(0, 0, 1)
	(
		Parts
		. animate(
			root,
			times,
			[
				[Animation.TYPE_POSITION_3D, "Lamp", base_at, Animation.INTERPOLATION_CUBIC],
				[
					Animation.TYPE_ROTATION_3D,
					"Lamp/LowerArm",
					Parts.turns(bend, [-25.0, -55.0, -5.0, -20.0, 5.0, -60.0, -25.0]),
					Animation.INTERPOLATION_CUBIC
				],
				[
					Animation.TYPE_ROTATION_3D,
					"Lamp/LowerArm/UpperArm",
					Parts.turns(bend, [60.0, 120.0, 15.0, 45.0, 30.0, 125.0, 60.0]),
					Animation.INTERPOLATION_CUBIC
				],
			]
		)
	)
	return {
		"root": root,
		"feature": "Lamp/LowerArm/UpperArm/Head",
		"title": "Jumping lamp",
		"about": "A hop with anticipation and follow-through; the feature is the lamp's head.",
		"target_keys": TARGET,
	}


static func _disc() -> CylinderMesh:
	var disc: CylinderMesh = CylinderMesh.new()
	disc.top_radius = 0.35
	disc.bottom_radius = 0.4
	disc.height = 0.1
	return disc


static func _segment(name: String, at: Vector3, colour: Color, parent: Node, root: Node) -> Node3D:
	var pivot: Node3D = Node3D.new()
	pivot.name = name
	pivot.position = at
	Parts.add(parent, pivot, root)
	var rod: MeshInstance3D = Parts.mesh(name + "Mesh", Parts.capsule(0.05, ARM), colour)
	rod.position.y = ARM / 2.0
	Parts.add(pivot, rod, root)
	return pivot
