@tool
extends RefCounted
## What the editor times: the feature (a Node2D, a Node3D or a Skeleton3D's
## bone), the player that animates it and the animation, chosen from the
## selection and the dock. The tool (dragimation_tool.gd) extends it: it drops
## what is in progress before the target changes (_leave_target) and follows
## the new one after (_enter_target).

## The feature, the player, the animation or the bone changed.
signal target_changed

const TargetFinder := preload("res://addons/dragimation/editor/target_finder.gd")

## The node whose motion is timed (Node2D, Node3D or the Skeleton3D of a bone).
var feature: Node
## The bone of a Skeleton3D feature, or -1.
var bone: int = -1
## The player that animates the feature, and the candidates.
var player: AnimationPlayer
var players: Array[AnimationPlayer] = []
## The animation being timed.
var animation_name: StringName = &""


## Chooses what to time from the edited scene and the selected node.
func select(scene_root: Node, node: Node) -> void:
	feature = null
	bone = -1
	player = null
	players = []
	if node is Node2D or node is Node3D:
		feature = node
		players = TargetFinder.players_for(scene_root, node)
	# Both ways end in set_animation (and set_bone), which say target_changed.
	if not players.is_empty():
		set_player(players[0])
	else:
		set_animation(&"")


## Picks one of the candidate players and its default animation.
func set_player(p: AnimationPlayer) -> void:
	player = p
	set_animation(TargetFinder.default_animation(player, feature))
	if feature is Skeleton3D and bone < 0:
		var bones: PackedStringArray = animated_bones()
		if not bones.is_empty():
			set_bone((feature as Skeleton3D).find_bone(bones[0]))


## Animations of the player that move the feature.
func available_animations() -> PackedStringArray:
	if player == null or feature == null:
		return PackedStringArray()
	return TargetFinder.animations_for(player, feature)


## Bones of a Skeleton3D feature that the animation animates.
func animated_bones() -> PackedStringArray:
	if not feature is Skeleton3D or player == null:
		return PackedStringArray()
	return TargetFinder.animated_bones(player, get_animation(), feature)


## Chooses the animation to time.
func set_animation(name: StringName) -> void:
	_leave_target()
	animation_name = name
	_enter_target()
	target_changed.emit()


## Chooses the bone of a Skeleton3D feature.
func set_bone(index: int) -> void:
	_leave_target()
	bone = index
	_enter_target()
	target_changed.emit()


## The animation being timed, or null.
func get_animation() -> Animation:
	if player == null or animation_name.is_empty() or not player.has_animation(animation_name):
		return null
	return player.get_animation(animation_name)


## True when the animation lives in an imported file and must be saved to a
## resource of its own before it can be timed.
func needs_own_resource() -> bool:
	var animation: Animation = get_animation()
	return animation != null and not DragimationRetimer.imported_source(animation).is_empty()


# Called before the animation or the bone changes.
func _leave_target() -> void:
	pass


# Called once the animation or the bone changed, before target_changed.
func _enter_target() -> void:
	pass
