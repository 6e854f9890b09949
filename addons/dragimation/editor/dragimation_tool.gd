@tool
extends RefCounted
## The Dragimation tool in the editor: what is timed (player, animation,
## feature or bone) and its motion path, and which technique controller
## (timing/*_controller.gd) the viewport's and the timeline's events go to,
## each with the time it arrived. Every controller's time map goes through
## the one retime service. The plugin forwards input and drawing with a
## function that maps a global position to the viewport's screen, so the
## same code serves the 3D and the 2D editor.

signal message_changed(text: String, is_error: bool)
## A problem with something the user just did (a press, a release).
signal action_refused(text: String)
signal target_changed
signal retimed(animation: Animation)

## What a viewport press does: drag the feature along its path
## (Dragimation), or draw a stroke anywhere and match it (Sketching).
enum Technique { DRAG, SKETCH }

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TargetFinder := preload("res://addons/dragimation/editor/target_finder.gd")
const FeaturePath := preload("res://addons/dragimation/editor/feature_path.gd")
const RetimeService := preload("res://addons/dragimation/editor/retime_service.gd")
const OwnResource := preload("res://addons/dragimation/editor/own_resource.gd")
const Techniques := preload("res://addons/dragimation/editor/techniques.gd")

## True while the toolbar toggle is on.
var enabled: bool = false
## The node whose motion is timed (Node2D, Node3D or the Skeleton3D of a bone).
var feature: Node
## The bone of a Skeleton3D feature, or -1.
var bone: int = -1
## The player that animates the feature, and the candidates.
var player: AnimationPlayer
var players: Array[AnimationPlayer] = []
## The animation being timed.
var animation_name: StringName = &""
## Seconds on a monotonic clock, the time every event arrives at; tests replace it.
var clock: Callable = func() -> float: return Time.get_ticks_usec() / 1e6
## The frame an event is handled in: the editor handles a frame's events in
## one burst, and a performance times them across the frame. Tests whose
## events carry their own times make it return -1.
var burst: Callable = func() -> int: return Engine.get_process_frames()
## The last message shown to the user.
var message: String = ""
## The technique viewport presses use.
var technique: Technique = Technique.DRAG
## The three technique controllers the events go to.
var techniques: Techniques = Techniques.new()
## The undo manager commits go through (null: no undo step, in tests).
var undo_redo: EditorUndoRedoManager:
	get:
		return _service.undo_redo
	set(value):
		_service.undo_redo = value

## The retime service every timing edit goes through (the timing panel's
## beats, reset and reuse call it with the tool's player and animation).
var service: RetimeService:
	get:
		return _service

var _service: RetimeService = RetimeService.new()
var _path: FeaturePath = FeaturePath.new()
var _watched: Animation


func _init() -> void:
	techniques.said.connect(_say)
	techniques.refused.connect(_refuse_action)
	techniques.finished.connect(_on_finished)
	_service.refused.connect(_refuse_action)
	_service.committed.connect(_on_committed)
	_service.noted.connect(_say.bind(false))


## Chooses what to time from the edited scene and the selected node.
func select(scene_root: Node, node: Node) -> void:
	feature = null
	bone = -1
	player = null
	players = []
	if node is Node2D or node is Node3D:
		feature = node
		players = TargetFinder.players_for(scene_root, node)
	_service.feature = feature
	_service.bone = bone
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
	cancel()
	_service.review.stop()
	animation_name = name
	var animation: Animation = get_animation()
	if _watched != null and _watched.changed.is_connected(_path.invalidate):
		_watched.changed.disconnect(_path.invalidate)
	_watched = animation
	if animation != null:
		animation.changed.connect(_path.invalidate)
	techniques.set_target(player, name)
	_path.invalidate()
	_update_message()
	target_changed.emit()


## Chooses the bone of a Skeleton3D feature.
func set_bone(index: int) -> void:
	cancel()
	bone = index
	_service.bone = index
	_path.invalidate()
	_update_message()
	target_changed.emit()


## Chooses what a viewport press does; drops what is in progress.
func set_technique(value: Technique) -> void:
	cancel()
	technique = value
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


## Saves a read-only imported animation to its own .tres in folder (default:
## the edited scene's folder) and times that. Returns the path, or "".
func make_own_resource(folder: String = "") -> String:
	if not needs_own_resource():
		return ""
	var error: PackedStringArray = PackedStringArray()
	var path: String = OwnResource.save_copy(player, animation_name, folder, undo_redo, error)
	if path.is_empty():
		_refuse_action(error[0])
		return ""
	set_animation(animation_name)
	_say("Saved the animation to %s; it is yours to time now." % path, false)
	return path


## True from a press on the feature to its release.
func is_dragging() -> bool:
	return techniques.drag.is_armed_or_dragging()


## True while the retimed animation plays for review.
func is_reviewing() -> bool:
	return _service.review.is_running()


## Moves the review playback on by delta seconds, looping.
func advance_review(delta: float) -> void:
	_service.review.advance(delta)


## The sampled path (global positions) and its source times.
func path() -> Dictionary:
	if not _path.is_sampled():
		if not _path.update(player, animation_name, feature, bone) and not _path.error.is_empty():
			_say(_path.error, true)
		else:
			_update_message()
	return {"times": _path.times, "points": _path.points}


## Handles a viewport event. to_screen maps a global position (Vector3; 2D
## has z = 0) to the viewport; view_key identifies the view while the
## projection holds. Returns true when the tool used the event.
func gui_input(event: InputEvent, to_screen: Callable, view_key: Variant = null) -> bool:
	if not enabled:
		return false
	var sketching: bool = technique == Technique.SKETCH
	var controller: RefCounted = techniques.sketch if sketching else techniques.drag
	var starts: bool = event is InputEventMouseButton and event.pressed
	starts = starts and event.button_index == MOUSE_BUTTON_LEFT
	if starts and not (sketching and techniques.sketch.has_stroke()):
		_service.review.stop()
		if not _can_perform("There is no motion path to drag along."):
			return false
		techniques.configure()
		controller.set_path(_path.times, _path.screen(to_screen, view_key), _length())
	return controller.pointer_event(event, clock.call(), burst.call())


## Handles an event of the dock's Scrubbing timeline, whose bar spans x0..x1.
func timeline_input(event: InputEvent, x0: float, x1: float, height: float) -> bool:
	if event is InputEventMouseButton and event.pressed and event.button_index == MOUSE_BUTTON_LEFT:
		_service.review.stop()
		if not _editable("Select an animated node and pick an animation to scrub."):
			return false
		techniques.configure()
		techniques.scrub.bar = Rect2(x0, 0.0, x1 - x0, height)
		techniques.scrub.grab_margin = x0
		techniques.scrub.set_path(PackedFloat64Array(), PackedVector2Array(), _length())
		# The path only says where the feature stands still (a scrub needs none).
		if _path.update(player, animation_name, feature, bone):
			techniques.scrub.set_world_path(_path.times, _path.points)
		else:
			techniques.scrub.set_world_path(PackedFloat64Array(), PackedVector3Array())
	return techniques.scrub.pointer_event(event, clock.call(), burst.call())


## Retimes by the waiting sketch (the dock's Apply).
func apply_sketch() -> bool:
	return techniques.sketch.apply()


## Draws the path overlay; the projected path, its ticks and key markers are
## reused while view_key stays the same, so a drag event only redraws.
func draw(overlay: Control, to_screen: Callable, view_key: Variant = null) -> void:
	if not enabled or feature == null or get_animation() == null:
		return
	path()
	if _path.points.size() < 2:
		return
	var screen: PackedVector2Array = _path.screen(to_screen, view_key)
	var step: float = get_animation().step if get_animation().step > 0.0 else 1.0 / 30.0
	var sketch: RefCounted = techniques.sketch
	_path.draw(overlay, step, current_time(), sketch.path_color(Settings.value("path_color")))
	if technique == Technique.SKETCH:
		sketch.set_path(_path.times, screen, _length())
		sketch.draw(overlay)


## The source time the scene shows.
func current_time() -> float:
	var performed: float = techniques.performed_time()
	if not is_nan(performed):
		return performed
	if is_reviewing():
		return _service.review.get_time()
	return techniques.drag.shown_time()


## Drops a performance in progress and puts the scene back where it was.
func cancel() -> void:
	techniques.cancel()


# Whether a performance may start on the target now; says why not (a
# refusal for an animation that cannot be edited, a message otherwise).
func _can_perform(no_path: String) -> bool:
	if feature == null or get_animation() == null or not _editable(""):
		return false
	path()
	var blocking: String = _blocking_problem()
	if _path.points.size() < 2 or not blocking.is_empty():
		_say(blocking if not blocking.is_empty() else no_path, true)
		return false
	return true


# Whether the animation exists and may be retimed over the tracks in scope;
# refuses why not (missing: what to say when there is no animation), so
# nobody acts a performance that cannot be kept.
func _editable(missing: String) -> bool:
	var animation: Animation = get_animation()
	var problem: String = (
		missing if animation == null else DragimationRetimer.check_editable(animation).message
	)
	if problem.is_empty() and animation != null:
		problem = _service.scope(player, animation).message
	if not problem.is_empty():
		_refuse_action(problem)
	return animation != null and problem.is_empty()


func _length() -> float:
	return get_animation().length if get_animation() != null else 0.0


func _on_finished(map: DragimationTimeMap, controller: RefCounted) -> void:
	var technique_name: String = "sketch" if controller == techniques.sketch else "drag"
	if controller == techniques.scrub:
		technique_name = "scrub"
	_service.commit(player, animation_name, map, controller, technique_name)


func _on_committed(animation: Animation) -> void:
	_path.invalidate()
	retimed.emit(animation)


func _blocking_problem() -> String:
	var moves: bool = not _path.is_sampled() or _path.points.size() < 2
	moves = moves or _path.world_length() > 1e-6
	return TargetFinder.problem(feature, player, get_animation(), animation_name, moves)


func _update_message() -> void:
	var problem: String = _blocking_problem()
	_say(problem, not problem.is_empty() and feature != null)


func _refuse_action(text: String) -> void:
	_say(text, true)
	action_refused.emit(text)


func _say(text: String, is_error: bool) -> void:
	message = text
	message_changed.emit(text, is_error)
