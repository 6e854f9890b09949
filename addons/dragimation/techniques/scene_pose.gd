extends RefCounted
## What the tracks of some animations show in the scene at one moment, kept
## so that a cancelled or refused performance, or the end of its review, can
## put the scene back exactly: each track's node property, node transform or
## bone pose as it was.
##
## Finding what the tracks animate (plan) can be done ahead; reading it
## (read) is what must happen at the moment kept.

var _entries: Array = []


## Records what every track of the animations (on player) currently shows.
static func capture(player: AnimationPlayer, animations: Array[Animation]) -> RefCounted:
	return read(plan(player, animations))


## What every track of the animations (on player) animates, for read(): each
## a node and what of it (a bone index, or the property's path).
static func plan(player: AnimationPlayer, animations: Array[Animation]) -> Array:
	var targets: Array = []
	var root: Node = player.get_node_or_null(player.root_node) if player != null else null
	if root == null:
		return targets
	for animation: Animation in animations:
		if animation != null:
			_plan_tracks(root, animation, targets)
	return targets


## Records what the targets of a plan() show now (nodes freed since are left out).
static func read(targets: Array) -> RefCounted:
	var pose: RefCounted = new()
	for target: Array in targets:
		var node: Node = target[0] if is_instance_valid(target[0]) else null
		if node == null:
			continue
		if target[1] is int:
			pose._entries.append([node, target[1], (node as Skeleton3D).get_bone_pose(target[1])])
		else:
			pose._entries.append([node, target[1], node.get_indexed(target[1])])
	return pose


## Puts every recorded value back (nodes freed since are skipped).
func restore() -> void:
	for entry: Array in _entries:
		if not is_instance_valid(entry[0]):
			continue
		if entry[1] is int:
			var skeleton: Skeleton3D = entry[0]
			var transform: Transform3D = entry[2]
			skeleton.set_bone_pose_position(entry[1], transform.origin)
			skeleton.set_bone_pose_rotation(entry[1], transform.basis.get_rotation_quaternion())
			skeleton.set_bone_pose_scale(entry[1], transform.basis.get_scale())
		else:
			(entry[0] as Node).set_indexed(entry[1], entry[2])


static func _plan_tracks(root: Node, animation: Animation, targets: Array) -> void:
	for track: int in animation.get_track_count():
		var path: NodePath = animation.track_get_path(track)
		var node: Node = root.get_node_or_null(NodePath(path.get_concatenated_names()))
		var sub: String = str(path.get_concatenated_subnames())
		if node == null:
			continue
		var type: Animation.TrackType = animation.track_get_type(track)
		if node is Skeleton3D and not sub.is_empty() and type != Animation.TYPE_VALUE:
			var bone: int = (node as Skeleton3D).find_bone(sub)
			if bone >= 0:
				targets.append([node, bone])
		elif (
			node is Node3D
			and (
				type
				in [Animation.TYPE_POSITION_3D, Animation.TYPE_ROTATION_3D, Animation.TYPE_SCALE_3D]
			)
		):
			targets.append([node, NodePath("transform")])
		elif type == Animation.TYPE_VALUE and not sub.is_empty():
			targets.append([node, NodePath(sub)])
