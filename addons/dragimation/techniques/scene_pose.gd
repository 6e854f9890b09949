extends RefCounted
## What the tracks of some animations show in the scene at one moment, kept
## so that a cancelled or refused performance, or the end of its review, can
## put the scene back exactly: each track's node property, node transform or
## bone pose as it was.

var _entries: Array = []


## Records what every track of the animations (on player) currently shows.
static func capture(player: AnimationPlayer, animations: Array[Animation]) -> RefCounted:
	var pose: RefCounted = new()
	var root: Node = player.get_node_or_null(player.root_node) if player != null else null
	if root == null:
		return pose
	for animation: Animation in animations:
		if animation != null:
			pose._add(root, animation)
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


func _add(root: Node, animation: Animation) -> void:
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
				_entries.append([node, bone, (node as Skeleton3D).get_bone_pose(bone)])
		elif (
			node is Node3D
			and (
				type
				in [Animation.TYPE_POSITION_3D, Animation.TYPE_ROTATION_3D, Animation.TYPE_SCALE_3D]
			)
		):
			_entries.append([node, NodePath("transform"), (node as Node3D).transform])
		elif type == Animation.TYPE_VALUE and not sub.is_empty():
			_entries.append([node, NodePath(sub), node.get_indexed(NodePath(sub))])
