@tool
extends RefCounted
## The Dragimation tool in the editor: what is being timed, its motion path,
## and the drag (a small state machine: _begin, _move, _commit, _cancel).
##
## The plugin forwards viewport input and drawing here with a function that
## maps a global position to the viewport's screen, so the same code serves
## the 3D and the 2D editor.

signal message_changed(text: String, is_error: bool)
## A problem with something the user just did (a press, a release).
signal action_refused(text: String)
signal target_changed
signal retimed(animation: Animation)

## How a viewport press times the animation: drag the feature along its
## path (Dragimation), or draw a stroke anywhere and match it (Sketching).
enum Technique { DRAG, SKETCH }

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TargetFinder := preload("res://addons/dragimation/editor/target_finder.gd")
const PathOverlay := preload("res://addons/dragimation/editor/path_overlay.gd")
const RetimeAction := preload("res://addons/dragimation/editor/retime_action.gd")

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
## The undo manager the commit goes through (null in tests that do not need it).
var undo_redo: EditorUndoRedoManager
## Seconds on a monotonic clock; tests replace it.
var clock: Callable = func() -> float: return Time.get_ticks_usec() / 1e6
## The frame an event arrives in: events of one frame are timed over the
## interval since the previous one (-1: each event's clock time is exact;
## tests that script the clock use that). Issue 16 hook.
var burst: Callable = func() -> int: return Engine.get_process_frames()
## The last message shown to the user.
var message: String = ""
## The Scrubbing controller (scrub_controller.gd), whose playhead time the
## scene shows while it scrubs; held weakly, since it holds this tool. It also
## calls _say, _refuse_action and _stop_review: those are internal to the
## editor tool, not to this file.
var scrubber: WeakRef
## The Sketching controller (sketch_controller.gd), held weakly like the
## scrubber; viewport input goes to it while technique is SKETCH. It also
## calls _can_perform and _project, internal to the editor tool.
var sketcher: WeakRef
## The technique viewport presses use.
var technique: Technique = Technique.DRAG

var _times: PackedFloat64Array = PackedFloat64Array()
var _points: PackedVector3Array = PackedVector3Array()
var _key_times: PackedFloat64Array = PackedFloat64Array()
var _path_dirty: bool = true
var _watched: Animation
var _drag: DragimationDragPerformance
var _drag_start_time: float = 0.0
var _reviewing: bool = false
var _view_key: Variant = null
var _screen_cache: PackedVector2Array = PackedVector2Array()
var _drawables: Dictionary = {}
var _review_time: float = 0.0


## Goes back to the real clock (after a test replaced it).
func use_wall_clock() -> void:
	clock = func() -> float: return Time.get_ticks_usec() / 1e6
	burst = func() -> int: return Engine.get_process_frames()


## Chooses what to time from the edited scene and the selected node.
func select(scene_root: Node, node: Node) -> void:
	cancel()
	_stop_review()
	feature = null
	bone = -1
	player = null
	players = []
	animation_name = &""
	if node is Node2D or node is Node3D:
		feature = node
		players = TargetFinder.players_for(scene_root, node)
		if not players.is_empty():
			set_player(players[0])
	_update_message()
	target_changed.emit()


## Picks one of the candidate players and its default animation.
func set_player(p: AnimationPlayer) -> void:
	player = p
	var names: PackedStringArray = available_animations()
	var assigned: String = player.assigned_animation if player != null else ""
	# RESET is only ever timed when the user picks it.
	if not assigned.is_empty() and assigned in names and assigned != "RESET":
		set_animation(StringName(assigned))
	elif not names.is_empty():
		set_animation(StringName(names[0]))
	else:
		set_animation(&"")
	if feature is Skeleton3D and bone < 0:
		var bones: PackedStringArray = animated_bones()
		if not bones.is_empty():
			bone = (feature as Skeleton3D).find_bone(bones[0])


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
	animation_name = name
	var animation: Animation = get_animation()
	if _watched != null and _watched.changed.is_connected(_on_animation_changed):
		_watched.changed.disconnect(_on_animation_changed)
	_watched = animation
	if animation != null:
		animation.changed.connect(_on_animation_changed)
	_path_dirty = true
	_update_message()


## Chooses the bone of a Skeleton3D feature.
func set_bone(index: int) -> void:
	bone = index
	_path_dirty = true
	_update_message()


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


## The Godot way out of a read-only imported animation: save a copy to its own
## .tres beside the edited scene and put it in place of the original in the
## player's library (one undo step). folder: where to save (default: the
## edited scene's folder). Returns the saved path, or "" with the message set.
func make_own_resource(folder: String = "") -> String:
	var animation: Animation = get_animation()
	if animation == null or not needs_own_resource():
		return ""
	var parts: PackedStringArray = String(animation_name).split("/")
	var library_name: StringName = StringName(parts[0]) if parts.size() > 1 else &""
	var clip: StringName = StringName(parts[parts.size() - 1])
	var old_library: AnimationLibrary = player.get_animation_library(library_name)
	if folder.is_empty():
		var scene: Node = EditorInterface.get_edited_scene_root()
		folder = (
			scene.scene_file_path.get_base_dir()
			if scene != null and not scene.scene_file_path.is_empty()
			else "res://"
		)
	var path: String = _free_path(folder, "%s.tres" % String(clip).validate_filename())
	var copy: Animation = animation.duplicate(true)
	copy.resource_name = clip
	var err: Error = ResourceSaver.save(copy, path)
	if err != OK:
		_refuse_action("Could not save %s (%s)." % [path, error_string(err)])
		return ""
	copy.take_over_path(path)
	var new_library: AnimationLibrary = AnimationLibrary.new()
	for name: StringName in old_library.get_animation_list():
		new_library.add_animation(name, copy if name == clip else old_library.get_animation(name))
	if undo_redo != null:
		undo_redo.create_action(
			"Dragimation: save '%s' to %s" % [animation_name, path], UndoRedo.MERGE_DISABLE, player
		)
		undo_redo.add_do_method(player, &"remove_animation_library", library_name)
		undo_redo.add_do_method(player, &"add_animation_library", library_name, new_library)
		undo_redo.add_undo_method(player, &"remove_animation_library", library_name)
		undo_redo.add_undo_method(player, &"add_animation_library", library_name, old_library)
		undo_redo.commit_action(true)
	else:
		player.remove_animation_library(library_name)
		player.add_animation_library(library_name, new_library)
	set_animation(animation_name)
	_say("Saved the animation to %s; it is yours to time now." % path, false)
	return path


## True when a drag is in progress.
func is_dragging() -> bool:
	return _drag != null and _drag.is_active()


## True while the retimed animation plays for review.
func is_reviewing() -> bool:
	return _reviewing


## The sampled path (global positions) and its source times; resampled only
## after the animation or the target changed.
func path() -> Dictionary:
	if _path_dirty:
		_resample()
	return {"times": _times, "points": _points}


## Handles a viewport event. to_screen maps a global position (Vector3; 2D
## has z = 0) to the viewport. Returns true when the tool used the event.
func gui_input(event: InputEvent, to_screen: Callable, view_key: Variant = null) -> bool:
	if not enabled:
		return false
	var sketch: RefCounted = _held(sketcher)
	if technique == Technique.SKETCH and sketch != null:
		return sketch.gui_input(event, to_screen, view_key)
	var used: bool = false
	if event is InputEventKey:
		used = event.pressed and event.keycode == KEY_ESCAPE and is_dragging()
		if used:
			_cancel()
	elif event is InputEventMouseButton and event.button_index == MOUSE_BUTTON_LEFT:
		if event.pressed:
			_stop_review()
			used = _begin(event.position, to_screen, view_key)
		elif is_dragging():
			_commit()
			used = true
	elif event is InputEventMouseMotion and is_dragging():
		_move(event.position)
		used = true
	return used


## Draws the path overlay. view_key identifies the view (camera or canvas
## transform and viewport size): while it stays the same, the projected path,
## its ticks and key markers are reused, so a drag event only redraws.
func draw(overlay: Control, to_screen: Callable, view_key: Variant = null) -> void:
	if not enabled or feature == null or get_animation() == null:
		return
	var data: Dictionary = path()
	if _points.size() < 2:
		return
	var screen: PackedVector2Array = _project(to_screen, view_key)
	if _drawables.is_empty():
		var animation: Animation = get_animation()
		var step: float = animation.step if animation.step > 0.0 else 1.0 / 30.0
		_drawables = PathOverlay.build(screen, data.times, step, _key_times)
	var color: Color = Settings.value("path_color")
	var sketch: RefCounted = _held(sketcher)
	if sketch != null:
		color = sketch.path_color(color)
	PathOverlay.draw(
		overlay, _drawables, PathOverlay.point_at(screen, data.times, current_time()), color
	)
	if sketch != null:
		sketch.draw(overlay, to_screen, view_key)


# The controller a weak reference holds, or null.
func _held(controller: WeakRef) -> RefCounted:
	return controller.get_ref() if controller != null else null


# The path's samples on screen, reused while view_key is unchanged (null:
# always projected anew).
func _project(to_screen: Callable, view_key: Variant = null) -> PackedVector2Array:
	if view_key != null and view_key == _view_key and _screen_cache.size() == _points.size():
		return _screen_cache
	var screen: PackedVector2Array = PackedVector2Array()
	screen.resize(_points.size())
	for i: int in _points.size():
		screen[i] = to_screen.call(_points[i])
	_screen_cache = screen
	_view_key = view_key
	_drawables = {}
	return screen


## The source time the scene shows.
func current_time() -> float:
	if is_dragging():
		return _drag.get_source_time()
	var scrub: RefCounted = _held(scrubber)
	if scrub != null and scrub.is_scrubbing():
		return scrub.get_source_time()
	if _reviewing:
		return _review_time
	if player != null and StringName(player.assigned_animation) == animation_name:
		return player.current_animation_position
	return 0.0


## Drops a drag in progress and puts the scene back where it was.
func cancel() -> void:
	if is_dragging():
		_cancel()
	var scrub: RefCounted = _held(scrubber)
	if scrub != null:
		scrub.cancel()
	var sketch: RefCounted = _held(sketcher)
	if sketch != null:
		sketch.cancel()


# Whether a performance may start on the target now; says why not (a
# refusal for an animation that cannot be edited, a message otherwise).
# no_path: what to say when there is no path. Samples the path if needed.
func _can_perform(no_path: String) -> bool:
	var animation: Animation = get_animation()
	if feature == null or animation == null:
		return false
	var problem: String = DragimationRetimer.check_editable(animation)
	if not problem.is_empty():
		_refuse_action(problem)
		return false
	path()
	var blocking: String = _blocking_problem()
	if _points.size() < 2 or not blocking.is_empty():
		_say(blocking if not blocking.is_empty() else no_path, true)
		return false
	return true


func _begin(press: Vector2, to_screen: Callable, view_key: Variant) -> bool:
	if not _can_perform("There is no motion path to drag along."):
		return false
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.k = Settings.value("k")
	drag.smoothing_sigma = Settings.value("smoothing_sigma_px")
	drag.proximity_radius = Settings.value("proximity_radius_px")
	drag.acting_speed = Settings.value("acting_speed")
	if not drag.setup(_times, _project(to_screen, view_key)):
		_refuse_action("Cannot drag this path: %s." % drag.error)
		return false
	var start: float = current_time()
	if not drag.begin(press, start, clock.call(), burst.call()):
		# Not near the feature: the press belongs to the editor.
		_say("Press on the highlighted point (the feature) to start a drag.", false)
		return false
	_drag = drag
	_drag_start_time = start
	player.assigned_animation = animation_name
	_say("", false)
	return true


func _move(cursor: Vector2) -> void:
	var source: float = _drag.motion(cursor, clock.call(), burst.call())
	player.seek(source, true)


func _commit() -> void:
	var animation: Animation = get_animation()
	var map: DragimationTimeMap = _drag.finish(0.0, animation.length)
	if map == null:
		_say("Nothing was retimed: %s" % _drag.error, false)
		player.seek(_drag_start_time, true)
		return
	_apply_map(map)


## Where every technique ends: one time map, one retime, one undo step, then
## the review loop. restore_time: where the scene goes back to on refusal.
func apply_map(map: DragimationTimeMap, restore_time: float) -> void:
	_drag_start_time = restore_time
	_apply_map(map)


func _apply_map(map: DragimationTimeMap) -> void:
	var animation: Animation = get_animation()
	var snap: float = animation.step if bool(Settings.value("snap_to_frames")) else 0.0
	var result: Dictionary = DragimationRetimer.plan(animation, map, snap)
	if not result.ok:
		_refuse_action(result.error)
		player.seek(_drag_start_time, true)
		return
	var action: RefCounted = RetimeAction.new(animation, result.plan)
	if undo_redo != null:
		undo_redo.create_action(
			"Dragimation: retime '%s'" % animation_name, UndoRedo.MERGE_DISABLE, player
		)
		undo_redo.add_do_method(action, &"apply")
		undo_redo.add_undo_method(action, &"revert")
		undo_redo.commit_action(true)
	else:
		action.apply()
	_path_dirty = true
	retimed.emit(animation)
	_start_review()


func _cancel() -> void:
	_drag.cancel()
	player.seek(_drag_start_time, true)
	_say("Drag cancelled; nothing changed.", false)


# The paper's review step: the result plays in a loop until the next click.
# The editor does not advance a player on its own, so the tool does, from
# advance_review() each frame.
func _start_review() -> void:
	if player == null:
		return
	_reviewing = true
	_review_time = 0.0
	player.seek(0.0, true)


## Moves the review playback on by delta seconds, looping.
func advance_review(delta: float) -> void:
	var animation: Animation = get_animation()
	if not _reviewing or animation == null or not is_instance_valid(player):
		return
	_review_time = fmod(_review_time + delta, maxf(animation.length, 1e-3))
	player.seek(_review_time, true)


func _stop_review() -> void:
	_reviewing = false


func _on_animation_changed() -> void:
	_path_dirty = true


func _resample() -> void:
	_path_dirty = false
	_view_key = null
	_drawables = {}
	_times = PackedFloat64Array()
	_points = PackedVector3Array()
	_key_times = PackedFloat64Array()
	var animation: Animation = get_animation()
	if feature == null or animation == null:
		return
	var sampled: Dictionary = DragimationPathSampler.sample(player, animation_name, feature, bone)
	if not sampled.ok:
		_say(sampled.error, true)
		return
	_times = sampled.times
	_points = sampled.points
	_key_times = PathOverlay.key_times(animation)
	_update_message()


func _free_path(folder: String, file: String) -> String:
	var path: String = folder.path_join(file)
	var n: int = 2
	while FileAccess.file_exists(path):
		path = folder.path_join("%s_%d.%s" % [file.get_basename(), n, file.get_extension()])
		n += 1
	return path


func _path_length() -> float:
	var total: float = 0.0
	for i: int in range(1, _points.size()):
		total += _points[i].distance_to(_points[i - 1])
	return total


func _blocking_problem() -> String:
	if feature == null:
		return "Select a Node2D or Node3D to time its motion."
	if player == null:
		return "No AnimationPlayer in this scene animates %s." % feature.name
	var animation: Animation = get_animation()
	if animation == null:
		return "Pick an animation to time."
	var problem: String = DragimationRetimer.check_editable(animation)
	if not problem.is_empty():
		return problem
	if not _path_dirty and _points.size() >= 2 and _path_length() <= 1e-6:
		return (
			"%s does not move in '%s': there is no path to drag along."
			% [feature.name, animation_name]
		)
	return ""


func _update_message() -> void:
	var problem: String = _blocking_problem()
	_say(problem, not problem.is_empty() and feature != null)


func _refuse_action(text: String) -> void:
	_say(text, true)
	action_refused.emit(text)


func _say(text: String, is_error: bool) -> void:
	message = text
	message_changed.emit(text, is_error)
