@tool
extends RefCounted
## Finds the AnimationPlayers that animate a feature: a player animates a
## node when one of its tracks' paths, taken from the player's root node,
## reaches that node or one of its ancestors (moving a parent moves it too).


## Players under scene_root that animate feature, those animating it directly first.
static func players_for(scene_root: Node, feature: Node) -> Array[AnimationPlayer]:
	var direct: Array[AnimationPlayer] = []
	var through_parent: Array[AnimationPlayer] = []
	if scene_root == null or feature == null:
		return direct
	var candidates: Array[Node] = scene_root.find_children("*", "AnimationPlayer", true, false)
	if scene_root is AnimationPlayer:
		candidates.push_front(scene_root)
	for node: Node in candidates:
		var player: AnimationPlayer = node
		var reach: int = _reach(player, feature)
		if reach == 2:
			direct.append(player)
		elif reach == 1:
			through_parent.append(player)
	direct.append_array(through_parent)
	return direct


## Animation names of player that animate feature (RESET last).
static func animations_for(player: AnimationPlayer, feature: Node) -> PackedStringArray:
	var names: PackedStringArray = PackedStringArray()
	var reset: PackedStringArray = PackedStringArray()
	for name: StringName in player.get_animation_list():
		if _animation_reach(player, player.get_animation(name), feature) > 0:
			if name == &"RESET":
				reset.append(name)
			else:
				names.append(name)
	names.append_array(reset)
	return names


## The animation to time first: the player's assigned one when it moves
## feature (and is not RESET, timed only when picked), else the first that does.
static func default_animation(player: AnimationPlayer, feature: Node) -> StringName:
	if player == null or feature == null:
		return &""
	var names: PackedStringArray = animations_for(player, feature)
	var assigned: String = player.assigned_animation
	if not assigned.is_empty() and assigned in names and assigned != "RESET":
		return StringName(assigned)
	return StringName(names[0]) if not names.is_empty() else &""


## Bones of skeleton that the player's animation animates, by name.
static func animated_bones(
	player: AnimationPlayer, animation: Animation, skeleton: Skeleton3D
) -> PackedStringArray:
	var bones: PackedStringArray = PackedStringArray()
	var root: Node = player.get_node_or_null(player.root_node)
	if root == null or animation == null:
		return bones
	for track: int in animation.get_track_count():
		var path: NodePath = animation.track_get_path(track)
		if root.get_node_or_null(NodePath(path.get_concatenated_names())) != skeleton:
			continue
		var bone: String = str(path.get_concatenated_subnames())
		if not bone.is_empty() and skeleton.find_bone(bone) >= 0 and not bone in bones:
			bones.append(bone)
	return bones


## Ok when feature can be timed with animation (animation_name of player);
## else refused saying what keeps it from it. moves: whether its path has a
## length.
static func check(
	feature: Node,
	player: AnimationPlayer,
	animation: Animation,
	animation_name: StringName,
	moves: bool
) -> DragimationOutcome:
	if feature == null:
		return _blocked("Select a Node2D or Node3D to time its motion.")
	if player == null:
		return _blocked("No AnimationPlayer in this scene animates %s." % feature.name)
	if animation == null:
		return _blocked("Pick an animation to time.")
	var editable: DragimationOutcome = DragimationRetimer.check_editable(animation)
	if not editable.is_ok():
		return editable
	if not moves:
		return _blocked(
			(
				"%s does not move in '%s': there is no path to drag along."
				% [feature.name, animation_name]
			)
		)
	return DragimationOutcome.ok()


static func _blocked(why: String) -> DragimationOutcome:
	return DragimationOutcome.failed(ERR_UNCONFIGURED, why)


# 2: a track targets the feature itself; 1: an ancestor; 0: neither.
static func _reach(player: AnimationPlayer, feature: Node) -> int:
	var best: int = 0
	for name: StringName in player.get_animation_list():
		best = maxi(best, _animation_reach(player, player.get_animation(name), feature))
		if best == 2:
			break
	return best


static func _animation_reach(player: AnimationPlayer, animation: Animation, feature: Node) -> int:
	var root: Node = player.get_node_or_null(player.root_node)
	if root == null or animation == null:
		return 0
	var best: int = 0
	for track: int in animation.get_track_count():
		var path: NodePath = animation.track_get_path(track)
		var node: Node = root.get_node_or_null(NodePath(path.get_concatenated_names()))
		if node == null:
			continue
		if node == feature:
			return 2
		if node.is_ancestor_of(feature):
			best = 1
	return best
