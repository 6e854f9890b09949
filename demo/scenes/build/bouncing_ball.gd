extends RefCounted
## The bouncing ball: three bounces of falling height moving right, sharp
## cusps at the floor. Keys sit at fixed heights of each arc; the target is
## the physical timing (slow at the apex, fast at the floor), so equally
## spaced keys are visibly wrong.

const Parts := preload("res://demo/scenes/build/parts.gd")
const HEIGHTS: Array[float] = [2.2, 1.3, 0.7]
## Fractions of an arc's height at its keys, on the way up then down.
const RISE: Array[float] = [0.0, 0.55, 0.9]
const GRAVITY: float = 9.8
const RADIUS: float = 0.3


## {"root", "feature", "title", "about", "target_keys"}.
static func build() -> Dictionary:
	var root: Node3D = Parts.stage(Vector3(0, 1.6, 11), Vector3(0, 1.1, 0))
	var ball: MeshInstance3D = Parts.mesh("Ball", Parts.sphere(RADIUS), Color(0.9, 0.35, 0.2))
	Parts.add(root, ball, root)
	var target: Array[float] = []
	var heights: Array[float] = []
	var clock: float = 0.0
	for h: float in HEIGHTS:
		var duration: float = 2.0 * sqrt(2.0 * h / GRAVITY)
		for f: float in RISE + [1.0, 0.9, 0.55]:
			target.append(clock + _time_at_height(f, target.size() % 6 >= 3) * duration)
			heights.append(h * f)
		clock += duration
	target.append(clock)
	heights.append(0.0)
	var speed: float = 8.0 / clock
	var positions: Array = []
	var squash: Array = []
	for i: int in target.size():
		positions.append(Vector3(-4.0 + speed * target[i], RADIUS + heights[i], 0.0))
		var floor_key: bool = heights[i] == 0.0
		squash.append(Vector3(1.25, 0.75, 1.25) if floor_key and i > 0 else Vector3.ONE)
	var times: Array[float] = Parts.equal_spacing(target.size(), 3.0)
	(
		Parts
		. animate(
			root,
			times,
			[
				[Animation.TYPE_POSITION_3D, "Ball", positions, Animation.INTERPOLATION_LINEAR],
				[Animation.TYPE_SCALE_3D, "Ball", squash, Animation.INTERPOLATION_LINEAR],
			]
		)
	)
	return {
		"root": root,
		"feature": "Ball",
		"title": "Bouncing ball",
		"about": "Three bounces; keys at fixed heights. Target: gravity (slow at the top).",
		"target_keys": target,
	}


# The fraction of an arc's duration at which a thrown ball is at height
# fraction f: h(u) = 4u(1 - u), so u = (1 - sqrt(1 - f)) / 2 on the way up.
static func _time_at_height(f: float, falling: bool) -> float:
	var u: float = (1.0 - sqrt(maxf(0.0, 1.0 - f))) / 2.0
	return 1.0 - u if falling else u
