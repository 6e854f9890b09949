class_name DragimationTechniqueController
extends RefCounted
## What the three technique controllers share (drag, scrub, sketch): pointer
## events in, with the time each happened, a performance in between, and one
## of two endings: finished(map) to commit, or refused(message). A front end
## (the editor tool, the demo's stage view) routes every pointer event of
## the technique to pointer_event() and commits the map; the controller seeks
## the scene live and, when a performance is cancelled or ends with nothing,
## puts the assigned animation, the playhead and the scene back as they were.
##
## Runtime-safe: no editor API.

## A performance ended with a time map to commit.
signal finished(map: DragimationTimeMap)
## Something the user just did cannot time the animation; nothing changed.
signal refused(message: String)
## A status line for the front end ("" clears it).
signal said(message: String, is_error: bool)

const ScenePose := preload("res://addons/dragimation/techniques/scene_pose.gd")

## Playback speed while acting: 0.5 acts in slow motion, a timing twice as fast.
var acting_speed: float = 1.0
## The source times at which the last finished map holds a pose the user
## asked to key (a pause with Shift held); the front end commits them with
## the map (TimingPass option "holds").
var held_poses: PackedFloat64Array = PackedFloat64Array()
## What this controller's performances showed of the pointer's report period,
## handed to each one (dragimation_pointer_clock.gd): a front end gives its
## controllers one between them, as one mouse acts them all.
var pointer_clock: DragimationPointerClock = DragimationPointerClock.new()

var _player: AnimationPlayer
var _animation_name: StringName = &""
var _times: PackedFloat64Array = PackedFloat64Array()
var _screen: PackedVector2Array = PackedVector2Array()
var _length: float = 0.0
var _performing: bool = false
var _follows: bool = false
var _restore_assigned: StringName = &""
var _restore_time: float = 0.0
var _restore_pose: RefCounted
# What remembering the scene's pose reads (ScenePose.plan), made ahead by
# prepare_pose for the player, root node and animation in _pose_for; an
# edit of the animation drops it.
var _pose_plan: Array = []
var _pose_for: Array = []
var _pose_watch: Array[Signal] = []
# A performance set up ahead by prepare() for the next press, and what it
# was set up with (_setup_key()).
var _prepared: DragimationPerformance
var _prepared_for: Array = []


## What the performance seeks live: player and the animation timed.
func set_target(player: AnimationPlayer, animation_name: StringName) -> void:
	cancel()
	_player = player
	_animation_name = animation_name
	_drop_pose_plan()


## Finds ahead what the tracks of the timed animation animate, so that the
## start of a performance only reads what they show (ScenePose).
func prepare_pose() -> void:
	var key: Array = _pose_key()
	if key.is_empty() or key == _pose_for:
		return
	_drop_pose_plan()
	var animation: Animation = key[2]
	_pose_plan = ScenePose.plan(_player, [animation] as Array[Animation])
	_pose_for = key
	# A track edited, or a node added, removed or renamed anywhere, may
	# change what the tracks animate.
	_pose_watch = [animation.changed]
	if _player.is_inside_tree():
		var tree: SceneTree = _player.get_tree()
		_pose_watch.append_array([tree.node_added, tree.node_removed, tree.node_renamed])
	for changed: Signal in _pose_watch:
		changed.connect(_on_pose_changed)


## True while what prepare() set up waits for the next press (the scene
## pose's plan too). A technique whose press sets nothing up ahead
## (_setup_key() empty, as the sketch's) waits for the pose's plan only.
func is_prepared() -> bool:
	if _setup_key().is_empty():
		return is_pose_prepared()
	return not _prepared_for.is_empty() and is_pose_prepared()


## Sets up the performance the next press needs (what _setup_key() names,
## as it is now), so that the press does not; and what remembering the
## scene's pose reads. Cheap when nothing changed since.
func prepare() -> void:
	prepare_pose()
	var key: Array = _setup_key()
	if key == _prepared_for:
		return
	_prepared = _prepared_performance()
	_prepared_for = key


## The feature's motion path: source times, where each sample shows on
## screen (the controller's event coordinates), and the animation's length.
func set_path(times: PackedFloat64Array, screen: PackedVector2Array, length: float) -> void:
	_times = times
	_screen = screen
	_length = length


## Handles one pointer or key event that was handled at now (seconds, on a
## monotonic clock) in the front end's frame burst (Engine's process frame;
## -1 when now is the event's own exact time, as in scripted input): the
## events of one frame are timed across the frame (see event_timing.gd).
## Returns true when the technique used it.
func pointer_event(_event: InputEvent, _now: float, _burst: int = -1) -> bool:
	return false


## True while a performance is in progress (the scene follows it).
func is_performing() -> bool:
	return _performing


## The source time the performance shows.
func get_source_time() -> float:
	return 0.0


## Drops what is in progress; the scene goes back to where it was.
func cancel() -> void:
	if _performing:
		_end_performance(false)


## The source time the player shows now (0 when it shows another animation).
func shown_time() -> float:
	if not is_instance_valid(_player) or _player.assigned_animation != _animation_name:
		return 0.0
	return _player.current_animation_position


## Shows the performance in progress in the scene again (the assigned
## animation at its source time) after put_back() showed the scene's own
## pose meanwhile, as a front end does around a save.
func show_again() -> void:
	if _performing and _follows and is_instance_valid(_player):
		_player.assigned_animation = _animation_name
		_seek(get_source_time())


## Puts the assigned animation, the playhead and the scene back as they were
## before the last performance (a front end that refuses its map calls it,
## and so does the end of the review loop of its map).
func put_back() -> void:
	if not is_instance_valid(_player) or _restore_pose == null:
		return
	# An animation that was never assigned cannot be unassigned: the timed
	# clip the performance assigned stays, at its start (as in a scene just
	# opened), so the next press does not start where this one or its review
	# was; only its tracks are posed by that seek, and the pose below puts
	# them back. Another clip assigned since is left alone.
	if not _restore_assigned.is_empty() and _player.has_animation(_restore_assigned):
		_player.assigned_animation = _restore_assigned
		_player.seek(_restore_time, true)
	elif _restore_assigned.is_empty() and StringName(_player.assigned_animation) == _animation_name:
		_player.seek(0.0, true)
	_restore_pose.restore()


# True (after dropping what is in progress and saying so) when event has no
# finite position or now is not finite: such an event cannot be timed. Only
# while busy; otherwise the event is not the technique's anyway.
func _rejects(event: InputEvent, now: float) -> bool:
	var at: Vector2 = (
		(event as InputEventMouse).position if event is InputEventMouse else Vector2.ZERO
	)
	if (is_finite(now) and is_finite(at.x) and is_finite(at.y)) or not _busy():
		return false
	cancel()
	refused.emit("An input event had no finite position or time; nothing was timed.")
	return true


# True while events belong to the technique (a performance in progress).
func _busy() -> bool:
	return _performing


# The one place a performance starts. What to restore is remembered first,
# for every technique: the review of its map plays in the scene too. follows:
# the scene follows the performance from source_time; a sketch's stroke
# leaves the scene alone.
func _start_performance(source_time: float, follows: bool = true) -> void:
	_performing = true
	_follows = follows
	_restore_pose = null
	if not is_instance_valid(_player):
		return
	_restore_assigned = StringName(_player.assigned_animation)
	_restore_time = 0.0 if _restore_assigned.is_empty() else _player.current_animation_position
	prepare_pose()
	var targets: Array = _pose_plan
	# The assigned animation's tracks too: putting its playhead back seeks it.
	if _player.has_animation(_restore_assigned) and _restore_assigned != _animation_name:
		var assigned: Array[Animation] = [_player.get_animation(_restore_assigned)]
		targets = _pose_plan + ScenePose.plan(_player, assigned)
	_restore_pose = ScenePose.read(targets)
	if follows:
		_player.assigned_animation = _animation_name
		_seek(source_time)


# Ends the performance with its map (null: it gave none, because why) and
# says so: finished(map) to commit, or the reason nothing was retimed.
func _conclude(map: DragimationTimeMap, why: String) -> void:
	_end_performance(map != null)
	if map == null:
		said.emit("Nothing was retimed: %s" % why, false)
	else:
		finished.emit(map)


# The one place a performance ends. kept: it gave a map to commit (the
# scene stays); otherwise everything is put back.
func _end_performance(kept: bool) -> void:
	_performing = false
	if not kept:
		put_back()


# The timed clip's length when it loops from its end to its start (a
# performance may then cross its seam), 0 when it does not. A ping-pong clip
# plays back from its end, which no forward-only map can act: a performance
# stops at its end, as on a clip that does not loop.
func _loop_length() -> float:
	if not is_instance_valid(_player) or not _player.has_animation(_animation_name):
		return 0.0
	var animation: Animation = _player.get_animation(_animation_name)
	return _length if animation.loop_mode == Animation.LOOP_LINEAR and _length > 0.0 else 0.0


# What a performance is set up with, the same while prepare()'s still fits
# the next press; empty: the press sets nothing up ahead.
func _setup_key() -> Array:
	return []


# The performance prepare() sets up for the next press (null: none that
# the press could take; it sets up its own and says what went wrong).
func _prepared_performance() -> DragimationPerformance:
	return null


# What prepare() set up, while it was set up as the press needs it now
# (null otherwise); either way the next press needs a new one.
func _take_prepared() -> DragimationPerformance:
	var prepared: DragimationPerformance = _prepared if _prepared_for == _setup_key() else null
	_prepared = null
	_prepared_for = []
	return prepared


# Shift held through a pause makes it a held pose: tells performance (any
# of the three) when Shift went down or up, from a Shift key event or the
# modifiers any other event carries.
func _mark_shift(performance: DragimationPerformance, event: InputEvent, now: float) -> void:
	if performance == null or not event is InputEventWithModifiers:
		return
	var shift: bool = (event as InputEventWithModifiers).shift_pressed
	if event is InputEventKey and (event as InputEventKey).keycode == KEY_SHIFT:
		shift = event.pressed
	performance.mark_shift(shift, now)


## True while the plan prepare_pose() made holds (or there is nothing to plan).
func is_pose_prepared() -> bool:
	return _pose_for == _pose_key()


# What a pose plan is for: the player, its root node and the timed
# animation; empty without them.
func _pose_key() -> Array:
	if not is_instance_valid(_player) or not _player.has_animation(_animation_name):
		return []
	return [_player, _player.root_node, _player.get_animation(_animation_name)]


func _drop_pose_plan() -> void:
	for changed: Signal in _pose_watch:
		if not changed.is_null() and changed.is_connected(_on_pose_changed):
			changed.disconnect(_on_pose_changed)
	_pose_watch = []
	_pose_plan = []
	_pose_for = []


# Connected to signals with and without a node argument.
func _on_pose_changed(_node: Node = null) -> void:
	_drop_pose_plan()


func _seek(source_time: float) -> void:
	if is_instance_valid(_player):
		_player.seek(source_time, true)
