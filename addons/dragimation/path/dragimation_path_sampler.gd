class_name DragimationPathSampler
extends RefCounted
## Samples a feature's global motion path over an animation by seeking its
## AnimationPlayer, so parents, other tracks and skinning all count.
##
## The feature is a Node2D, a Node3D, or a bone of a Skeleton3D. Sampling
## restores the scene exactly: every property the animation animates gets the
## value it had before, and the player itself is never touched (a temporary
## player beside it, sharing its root node and the animation, is seeked).

## Samples per second of animation when none is given.
const DEFAULT_RATE: float = 480.0


## Samples feature (bone >= 0: that bone of the Skeleton3D feature) over the
## player's animation animation_name. The result's error is OK with its
## times and points, or says why the path could not be sampled.
static func sample(
	player: AnimationPlayer,
	animation_name: StringName,
	feature: Node,
	bone: int = -1,
	rate: float = DEFAULT_RATE
) -> DragimationSampledPath:
	var result: DragimationSampledPath = DragimationSampledPath.new()
	var problem: String = _check(player, animation_name, feature, bone, rate)
	if not problem.is_empty():
		result.refuse(ERR_INVALID_PARAMETER, problem)
		return result
	var animation: Animation = player.get_animation(animation_name)
	var saved: Array = snapshot(player, animation)
	var seeker: AnimationPlayer = _make_seeker(player, animation)
	var count: int = maxi(2, ceili(animation.length * rate) + 1)
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector3Array = PackedVector3Array()
	times.resize(count)
	points.resize(count)
	for i: int in count:
		var t: float = animation.length * float(i) / float(count - 1)
		seeker.seek(t, true)
		times[i] = t
		points[i] = feature_position(feature, bone)
	seeker.get_parent().remove_child(seeker)
	seeker.free()
	restore(saved)
	result.times = times
	result.points = points
	return result


## The feature's global position now (2D as z = 0).
static func feature_position(feature: Node, bone: int = -1) -> Vector3:
	if feature is Skeleton3D and bone >= 0:
		var skeleton: Skeleton3D = feature
		return skeleton.global_transform * skeleton.get_bone_global_pose(bone).origin
	if feature is Node3D:
		return (feature as Node3D).global_position
	if feature is Node2D:
		var p: Vector2 = (feature as Node2D).global_position
		return Vector3(p.x, p.y, 0.0)
	return Vector3.ZERO


## Records the current value of everything animation animates under player.
static func snapshot(player: AnimationPlayer, animation: Animation) -> Array:
	var root: Node = player.get_node_or_null(player.root_node)
	var saved: Array = []
	if root == null:
		return saved
	for track: int in animation.get_track_count():
		var path: NodePath = animation.track_get_path(track)
		var node: Node = root.get_node_or_null(NodePath(path.get_concatenated_names()))
		if node == null:
			continue
		var sub: String = str(path.get_concatenated_subnames())
		match animation.track_get_type(track):
			Animation.TYPE_VALUE, Animation.TYPE_BEZIER:
				if not sub.is_empty():
					saved.append([node, "property", sub, node.get_indexed(NodePath(sub))])
			Animation.TYPE_POSITION_3D, Animation.TYPE_ROTATION_3D, Animation.TYPE_SCALE_3D:
				if node is Skeleton3D and not sub.is_empty():
					var skeleton: Skeleton3D = node
					var index: int = skeleton.find_bone(sub)
					if index >= 0:
						saved.append([node, "bone", index, skeleton.get_bone_pose(index)])
				elif node is Node3D:
					saved.append([node, "property", "transform", (node as Node3D).transform])
			Animation.TYPE_BLEND_SHAPE:
				if node is MeshInstance3D:
					var mesh: MeshInstance3D = node
					var shape: int = mesh.find_blend_shape_by_name(StringName(sub))
					if shape >= 0:
						saved.append([node, "blend", shape, mesh.get_blend_shape_value(shape)])
	return saved


## Puts back what snapshot() recorded, last first.
static func restore(saved: Array) -> void:
	for i: int in saved.size():
		var entry: Array = saved[saved.size() - 1 - i]
		var node: Node = entry[0]
		if not is_instance_valid(node):
			continue
		match entry[1]:
			"property":
				node.set_indexed(NodePath(entry[2]), entry[3])
			"bone":
				var pose: Transform3D = entry[3]
				var skeleton: Skeleton3D = node
				skeleton.set_bone_pose_position(entry[2], pose.origin)
				skeleton.set_bone_pose_rotation(entry[2], pose.basis.get_rotation_quaternion())
				skeleton.set_bone_pose_scale(entry[2], pose.basis.get_scale())
			"blend":
				(node as MeshInstance3D).set_blend_shape_value(entry[2], entry[3])


static func _check(
	player: AnimationPlayer, animation_name: StringName, feature: Node, bone: int, rate: float
) -> String:
	if player == null or not player.is_inside_tree() or player.get_parent() == null:
		return "No AnimationPlayer in the scene to sample with."
	if player.get_node_or_null(player.root_node) == null:
		return "The AnimationPlayer's root node is missing."
	if not player.has_animation(animation_name):
		return "The player has no animation named '%s'." % animation_name
	if feature == null or not (feature is Node2D or feature is Node3D):
		return "The feature must be a Node2D, a Node3D or a Skeleton3D bone."
	if (
		bone >= 0
		and (not feature is Skeleton3D or bone >= (feature as Skeleton3D).get_bone_count())
	):
		return "Bone %d does not exist on the feature." % bone
	if not (rate > 0.0 and is_finite(rate)):
		return "The sampling rate must be a positive number."
	var animation: Animation = player.get_animation(animation_name)
	if not (animation.length > 0.0):
		return "The animation has no length to sample."
	return ""


# A player of our own, beside the user's, that plays the same animation on the
# same nodes: the user's player keeps its animation, position and state.
static func _make_seeker(player: AnimationPlayer, animation: Animation) -> AnimationPlayer:
	var seeker: AnimationPlayer = AnimationPlayer.new()
	seeker.name = "DragimationPathSampler"
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"sampled", animation)
	seeker.add_animation_library(&"", library)
	seeker.callback_mode_method = AnimationMixer.ANIMATION_CALLBACK_MODE_METHOD_DEFERRED
	player.get_parent().add_child(seeker, false, Node.INTERNAL_MODE_BACK)
	seeker.root_node = seeker.get_path_to(player.get_node(player.root_node))
	seeker.assigned_animation = &"sampled"
	return seeker
