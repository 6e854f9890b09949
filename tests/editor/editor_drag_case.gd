@tool
extends "res://tests/runner/test_case.gd"
## Shared cases for the Dragimation tool in the real (headless) editor:
## synthesized mouse events through the plugin's input hook on a test scene.
## Subclasses say which scene, feature and hook (3D or 2D); the runner runs
## these test_ methods once for each subclass.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const SketchDrawing := preload("res://addons/dragimation/techniques/sketch/sketch_drawing.gd")
const SketchProbe := preload("res://tests/support/sketch_probe.gd")
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const EVENT_RATE: float = 1000.0

var _plugin: EditorPlugin
var _tool: RefCounted
var _scene: Node
var _now: float = 100.0
var _wall_clock: Callable


## The scene to open.
func _scene_path() -> String:
	return ""


## The animated node to select.
func _feature_name() -> String:
	return ""


## Sends an event through the plugin's hook; true when the tool used it.
func _send(_event: InputEvent) -> bool:
	return false


## Where a global position appears in the viewport.
func _screen(_world: Vector3) -> Vector2:
	return Vector2.ZERO


func before_each() -> void:
	_plugin = Engine.get_meta(&"dragimation_plugin")
	_tool = _plugin.tool
	EditorInterface.open_scene_from_path(_scene_path())
	EditorInterface.reload_scene_from_path(_scene_path())
	for i: int in 3:
		await get_tree().process_frame
	_scene = EditorInterface.get_edited_scene_root()
	# The suite object lives through all its tests: start each one's clock anew.
	_now = 100.0
	_wall_clock = _tool.clock
	_tool.clock = func() -> float: return _now
	# Scripted events carry their own times, not their frame's.
	_tool.burst = func() -> int: return -1
	_plugin._on_toggled(true)
	await _select(_feature_name())


func after_each() -> void:
	_plugin._dock._on_technique_selected(0)
	_plugin._on_toggled(false)
	_tool.clock = _wall_clock


func test_selecting_finds_player_and_animation() -> void:
	assert_eq(_tool.feature, _scene.get_node(_feature_name()))
	assert_eq(_tool.player, _scene.get_node("Player"))
	assert_eq(_tool.animation_name, StringName(_tool.get_animation().resource_name))
	assert_eq(_tool.message, "")
	var expected: int = int(2.0 * DragimationPathSampler.DEFAULT_RATE) + 1
	assert_eq(_tool.path().points.size(), expected, "sampled at the default rate")


func test_drag_retimes_as_performed_and_undo_redo() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	_perform_target()
	# The drag resamples the path every pixel of arc (its spacing), which
	# cuts each corner of the bounce by up to half a pixel: a key at a corner
	# lands up to about 2 ms off at this pace, by how the corner falls between
	# the samples, so by the path's size on screen (the viewport's).
	for i: int in SOURCE_KEYS.size():
		var got: float = animation.track_get_key_time(0, i)
		assert_almost_eq(got, TARGET_KEYS[i], 0.002, "key %d at its target time" % i)
	assert_almost_eq(animation.length, 2.2, 0.001)
	assert_true(_tool.is_reviewing(), "the result plays for review")
	_assert_kept(animation, "drag")
	var ball: Node = _scene.get_node(_feature_name())
	var shown: Variant = ball.position
	for i: int in 20:
		await get_tree().process_frame
	assert_ne(ball.position, shown, "the review playback moves the scene")
	_press(Vector2(-1000, -1000))
	assert_false(_tool.is_reviewing(), "the next click ends the review")
	var history: UndoRedo = _history()
	assert_true(history.undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	assert_false(animation.has_meta(DragimationTiming.META_KEY), "undo drops the kept timing")
	assert_true(history.redo())
	assert_almost_eq(animation.track_get_key_time(0, 1), 0.3, 0.002, "redo reapplies")
	history.undo()


func test_escape_cancels_and_restores() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var ball: Node = _scene.get_node(_feature_name())
	var start: Variant = ball.position
	assert_true(_press(_screen(DragimationPathSampler.feature_position(ball))))
	_motion(_screen(TargetTiming.world_at(_tool.path(), 0.7)))
	assert_ne(ball.position, start, "the scene follows the drag live")
	var escape: InputEventKey = InputEventKey.new()
	escape.keycode = KEY_ESCAPE
	escape.pressed = true
	assert_true(_send(escape))
	assert_false(_tool.is_dragging())
	assert_almost_eq(ball.position, start, 1e-4, "back where it was")
	_release(_screen(TargetTiming.world_at(_tool.path(), 0.7)))
	assert_eq(Fixtures.dump(animation), before, "nothing retimed")


func test_click_without_moving_falls_through() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var version: int = _history().get_version()
	var at: Vector2 = _screen(DragimationPathSampler.feature_position(_feature()))
	assert_true(_press(at), "a press on the feature arms a drag")
	assert_true(_tool.is_dragging(), "armed")
	assert_false(_tool.techniques.drag.is_dragging(), "not a drag before it moves")
	# These events never went through the window (no global_position), so
	# they are not replayed (editor_click_case.gd pushes real clicks).
	assert_false(_release_used(at), "a made-up click's release is not replayed, it goes on")
	assert_false(_tool.is_dragging())
	assert_eq(Fixtures.dump(animation), before, "nothing retimed")
	assert_eq(_history().get_version(), version, "no undo step")


func test_a_move_within_the_threshold_is_still_a_click() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var ball: Node = _feature()
	var start: Variant = ball.position
	var at: Vector2 = _screen(DragimationPathSampler.feature_position(ball))
	assert_true(_press(at))
	_motion(at + Vector2(2, 2))
	assert_false(_tool.techniques.drag.is_dragging(), "3 px is not a drag")
	assert_eq(ball.position, start, "the scene does not move before the drag starts")
	_motion(at + Vector2(1, 0))
	assert_false(_release_used(at + Vector2(1, 0)))
	assert_eq(Fixtures.dump(animation), before)


func test_escape_restores_assigned_animation_playhead_and_scene() -> void:
	var player: AnimationPlayer = _tool.player
	var ball: Node = _feature()
	# Another clip shown at 1.0 s, holding the feature where the timed one starts.
	var hold: Animation = Animation.new()
	hold.length = 2.0
	var track: int = hold.add_track(Animation.TYPE_VALUE)
	hold.track_set_path(track, NodePath("%s:position" % _feature_name()))
	var start: Variant = DragimationPathSampler.feature_position(ball)
	hold.track_insert_key(track, 0.0, ball.position)
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"hold", hold)
	player.add_animation_library(&"test", library)
	player.assigned_animation = &"test/hold"
	player.seek(1.0, true)
	# An unkeyed nudge the animation would overwrite: it must come back too.
	ball.position += Vector3(0, 0, 0.01) if ball is Node3D else Vector2(0, 0.25)
	var nudged: Variant = ball.position
	assert_true(_press(_screen(start)))
	_motion(_screen(TargetTiming.world_at(_tool.path(), 0.7)))
	assert_true(_tool.techniques.drag.is_dragging(), "past the threshold the drag starts")
	assert_ne(ball.position, nudged, "the scene follows the drag")
	assert_true(_key(KEY_ESCAPE), "Escape cancels")
	assert_eq(StringName(player.assigned_animation), &"test/hold", "the assigned animation is back")
	assert_almost_eq(player.current_animation_position, 1.0, 1e-9, "the playhead is back")
	assert_eq(ball.position, nudged, "the scene is back exactly")
	player.remove_animation_library(&"test")


func test_losing_focus_cancels_a_drag() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var ball: Node = _feature()
	var start: Variant = ball.position
	assert_true(_press(_screen(DragimationPathSampler.feature_position(ball))))
	_motion(_screen(TargetTiming.world_at(_tool.path(), 0.7)))
	assert_true(_tool.techniques.drag.is_dragging())
	_plugin.notification(Node.NOTIFICATION_APPLICATION_FOCUS_OUT)
	assert_false(_tool.is_dragging(), "the drag is dropped")
	assert_almost_eq(ball.position, start, 1e-6, "the scene is back")
	assert_false(_release_used(_screen(TargetTiming.world_at(_tool.path(), 0.7))))
	assert_eq(Fixtures.dump(animation), before, "nothing retimed")


# A press away from the path is held from Godot (no box selection): a
# click's release is given back (the plugin replays the click), a missed
# drag's is kept too. editor_click_case.gd clicks through the window.
func test_a_press_away_from_the_feature_is_held_and_changes_nothing() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var far: Vector2 = (
		_screen(DragimationPathSampler.feature_position(_scene.get_node(_feature_name())))
		+ Vector2(200, 200)
	)
	assert_true(_press(far), "the press is held from Godot")
	assert_false(_tool.is_dragging(), "no drag")
	assert_true(_tool.is_holding_press())
	assert_has(_tool.message, "highlighted point")
	assert_false(_release_used(far), "a click's release goes on, to be replayed")
	assert_false(_tool.is_holding_press())
	assert_true(_press(far))
	_motion(far + Vector2(60, 0))
	assert_true(_release_used(far + Vector2(60, 0)), "a missed drag's release is held too")
	assert_eq(Fixtures.dump(animation), before)


func test_disabled_tool_passes_everything() -> void:
	_plugin._on_toggled(false)
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	assert_false(
		_press(_screen(DragimationPathSampler.feature_position(_scene.get_node(_feature_name()))))
	)
	assert_eq(Fixtures.dump(animation), before)


func _perform_target() -> void:
	var ball: Node = _scene.get_node(_feature_name())
	assert_true(
		_press(_screen(DragimationPathSampler.feature_position(ball))),
		"the press on the ball starts a drag"
	)
	var total: float = TARGET_KEYS[-1]
	var events: int = ceili(total * EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		_motion(
			_screen(
				TargetTiming.world_at(
					_tool.path(), TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
				)
			)
		)
	_release(_screen(TargetTiming.world_at(_tool.path(), 2.0)))


func test_scrub_timeline_retimes_and_undoes() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var timeline: Control = _plugin._dock.timeline
	timeline.size = Vector2(420, 44)
	var ends: Vector2 = timeline.bar_ends()
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = Vector2(ends.x, 20)
	timeline._gui_input(press)
	assert_true(_tool.techniques.scrub.is_performing(), "a press on the bar starts scrubbing")
	var events: int = ceili(TARGET_KEYS[-1] * EVENT_RATE)
	for e: int in range(1, events + 1):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		var source: float = TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = Vector2(lerpf(ends.x, ends.y, source / animation.length), 20)
		timeline._gui_input(motion)
		if e == events / 2:
			assert_almost_eq(
				_tool.current_time(),
				_tool.techniques.scrub.get_source_time(),
				1e-9,
				"the playhead shows it"
			)
			assert_gt(_tool.current_time(), 0.5)
	var release: InputEventMouseButton = InputEventMouseButton.new()
	release.button_index = MOUSE_BUTTON_LEFT
	release.position = Vector2(ends.y, 20)
	timeline._gui_input(release)
	assert_false(_tool.techniques.scrub.is_performing(), _tool.message)
	assert_eq(_tool.message, "", "no complaint")
	for i: int in SOURCE_KEYS.size():
		assert_almost_eq(animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.001, "key %d" % i)
	_assert_kept(animation, "scrub")
	assert_true(_history().undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	assert_false(animation.has_meta(DragimationTiming.META_KEY), "undo drops the kept timing")


func test_a_partial_drag_replaces_only_its_range() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var beats_before: PackedFloat64Array = _beats()
	# The playhead at 0; the press on the path where it is at 1 s, then the
	# way to 1.25 s acted in 0.5 s: twice as slow.
	_tool.player.assigned_animation = _tool.animation_name
	_tool.player.seek(0.0, true)
	assert_true(_press(_screen(TargetTiming.world_at(_tool.path(), 1.0))), _tool.message)
	for e: int in range(1, 501):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		_motion(_screen(TargetTiming.world_at(_tool.path(), 1.0 + 0.5 * p)))
	_release(_screen(TargetTiming.world_at(_tool.path(), 1.25)))
	assert_eq(_tool.message, "", "no complaint")
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	for i: int in 3:
		assert_eq(got[i], SOURCE_KEYS[i], "key %d before the acted range: exactly" % i)
	var shift: float = got[3] - SOURCE_KEYS[3]
	assert_almost_eq(shift, 0.25, 0.005, "the range took 0.25 s longer")
	assert_almost_eq(got[4] - SOURCE_KEYS[4], shift, 1e-9, "every later key: the same shift")
	_assert_kept(animation, "drag")
	_plugin._dock.timing.refresh()
	var beats: PackedFloat64Array = _beats()
	assert_eq(beats.size(), beats_before.size(), "the graph shows every beat")
	for i: int in 3:
		assert_eq(beats[i], beats_before[i], "beat %d keeps its playback time exactly" % i)
	for i: int in range(3, beats.size()):
		assert_almost_eq(beats[i] - beats_before[i], shift, 1e-9, "beat %d shifts" % i)
	assert_true(_history().undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")


func test_a_partial_scrub_replaces_only_its_range() -> void:
	var animation: Animation = _tool.get_animation()
	var timeline: Control = _plugin._dock.timeline
	timeline.size = Vector2(420, 44)
	var ends: Vector2 = timeline.bar_ends()
	var x_at: Callable = func(t: float) -> float: return lerpf(ends.x, ends.y, t / 2.0)
	var press: InputEventMouseButton = _button_event(Vector2(x_at.call(1.0), 20), true)
	timeline._gui_input(press)
	assert_true(_tool.techniques.scrub.is_performing(), "a press mid-bar starts scrubbing there")
	for e: int in range(1, 501):
		var p: float = e / EVENT_RATE
		_now = 100.0 + p
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = Vector2(x_at.call(1.0 + 0.5 * p), 20)
		timeline._gui_input(motion)
	timeline._gui_input(_button_event(Vector2(x_at.call(1.25), 20), false))
	assert_eq(_tool.message, "", "no complaint")
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	for i: int in 3:
		assert_eq(got[i], SOURCE_KEYS[i], "key %d before the scrubbed range: exactly" % i)
	var shift: float = got[3] - SOURCE_KEYS[3]
	assert_almost_eq(shift, 0.25, 0.005)
	assert_almost_eq(got[4] - SOURCE_KEYS[4], shift, 1e-9, "every later key: the same shift")
	assert_true(_history().undo(), "one undo step")


func test_a_pause_with_shift_held_keys_a_held_pose() -> void:
	_drag_pause_with_shift()
	_scrub_or_sketch_pause_with_shift()


# The drag: a pause with Shift held keys a held pose.
func _drag_pause_with_shift() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var keys: int = animation.track_get_key_count(0)
	var version: int = _history().get_version()
	assert_true(_press(_screen(DragimationPathSampler.feature_position(_feature()))))
	# To 0.25 s in 0.25 s, a 0.5 s pause with Shift held, on to 1 s.
	for e: int in range(1, 251):
		_now = 100.0 + e / EVENT_RATE
		_motion(_screen(TargetTiming.world_at(_tool.path(), e / EVENT_RATE)))
	_now = 100.4
	assert_true(_send(_shift(true)), "Shift during a drag is the drag's")
	_now = 100.7
	assert_true(_send(_shift(false)))
	for e: int in range(1, 751):
		_now = 100.75 + e / EVENT_RATE
		_motion(_screen(TargetTiming.world_at(_tool.path(), 0.25 + e / EVENT_RATE)))
	_release(_screen(TargetTiming.world_at(_tool.path(), 1.0)))
	assert_eq(_tool.message, "", "no complaint")
	assert_eq(_tool.techniques.drag.held_poses.size(), 0, "the commit took the held pose")
	assert_eq(animation.track_get_key_count(0), keys + 2, "a key pair on the feature's track")
	var pair: PackedFloat64Array = PackedFloat64Array()
	for k: int in animation.track_get_key_count(0):
		var t: float = animation.track_get_key_time(0, k)
		if absf(t - 0.25) < 0.01 or absf(t - 0.75) < 0.01:
			pair.append(t)
	assert_eq(pair.size(), 2, "at the pause's start and end")
	assert_eq(_history().get_version(), version + 1, "one undo step")
	assert_true(_history().undo())
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")


# The scrub and the sketch: a pause with Shift held keys a held pose.
func _scrub_or_sketch_pause_with_shift() -> void:
	_scrub_pause_with_shift()
	_sketch_pause_with_shift()


# Scrubs with a pause with Shift held: a key pair, one undo step, and Reset
# timing removes it.
func _scrub_pause_with_shift() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var keys: int = animation.track_get_key_count(0)
	var version: int = _history().get_version()
	var timeline: Control = _plugin._dock.timeline
	timeline.size = Vector2(420, 44)
	var ends: Vector2 = timeline.bar_ends()
	var x_at: Callable = func(t: float) -> Vector2:
		return Vector2(lerpf(ends.x, ends.y, t / 2.0), 20)
	# After the drag's part: a clock that only goes on, from the press.
	_now += 10.0
	var base: float = _now
	timeline._gui_input(_button_event(x_at.call(0.0), true))
	assert_true(_tool.techniques.scrub.is_performing())
	# To 0.25 s in 0.25 s, a 0.5 s pause with Shift held, on to 1 s.
	for e: int in range(1, 251):
		_now = base + e / EVENT_RATE
		_timeline_motion(timeline, x_at.call(e / EVENT_RATE))
	_now = base + 0.4
	timeline._gui_input(_shift(true))
	_now = base + 0.7
	timeline._gui_input(_shift(false))
	for e: int in range(1, 751):
		_now = base + 0.75 + e / EVENT_RATE
		_timeline_motion(timeline, x_at.call(0.25 + e / EVENT_RATE))
	timeline._gui_input(_button_event(x_at.call(1.0), false))
	assert_eq(_tool.message, "", "no complaint")
	assert_eq(_tool.techniques.scrub.held_poses.size(), 0, "the commit took the held pose")
	assert_eq(animation.track_get_key_count(0), keys + 2, "a key pair on the feature's track")
	assert_eq(_pair_near(animation, 0.25, 0.75).size(), 2, "at the pause's start and end")
	assert_eq(_history().get_version(), version + 1, "one undo step")
	_assert_kept(animation, "scrub")
	assert_eq(_tool.service.reset_all(_tool.player, _tool.animation_name).message, "", "done")
	assert_eq(Fixtures.dump(animation), before, "Reset timing removes the pair")
	assert_true(_history().undo(), "the reset is undone")
	assert_eq(animation.track_get_key_count(0), keys + 2)
	assert_true(_history().undo())
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")


# Sketches with a pause with Shift held: a key pair, one undo step.
func _sketch_pause_with_shift() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var keys: int = animation.track_get_key_count(0)
	var version: int = _history().get_version()
	var sketch: RefCounted = _sketch_mode()
	var path: Dictionary = _tool.path()
	var start: Vector2 = _screen(path.points[0])
	# A copy of the path beside it: to 0.25 s in 0.25 s, a 0.5 s pause with
	# Shift held, on to the end at the authored pace.
	var pen_at: Callable = func(source: float) -> Vector2:
		var on_screen: Vector2 = _screen(TargetTiming.world_at(path, source))
		return start + (on_screen - start) * 0.7 + Vector2(30, 40)
	_now = 200.0
	assert_true(_press(pen_at.call(0.0)))
	for e: int in range(1, 251):
		_now = 200.0 + e / EVENT_RATE
		_motion(pen_at.call(e / EVENT_RATE))
	_now = 200.4
	assert_true(_send(_shift(true)), "Shift while drawing is the sketch's")
	_now = 200.7
	assert_true(_send(_shift(false)))
	for e: int in range(1, 1751):
		_now = 200.75 + e / EVENT_RATE
		_motion(pen_at.call(0.25 + e / EVENT_RATE))
	_release(pen_at.call(2.0))
	assert_true(sketch.has_stroke(), _tool.message)
	assert_has(_tool.message, "Matched")
	assert_true(_key(KEY_ENTER), "Enter applies")
	assert_eq(sketch.held_poses.size(), 0, "the commit took the held pose")
	assert_eq(animation.track_get_key_count(0), keys + 2, "a key pair on the feature's track")
	assert_eq(_pair_near(animation, 0.25, 0.75).size(), 2, "at the pause's start and end")
	assert_eq(_history().get_version(), version + 1, "one undo step")
	assert_true(_history().undo())
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")


func _timeline_motion(timeline: Control, at: Vector2) -> void:
	var motion: InputEventMouseMotion = InputEventMouseMotion.new()
	motion.position = at
	timeline._gui_input(motion)


# The keys of track 0 within 0.01 s of a or b.
func _pair_near(animation: Animation, a: float, b: float) -> PackedFloat64Array:
	var pair: PackedFloat64Array = PackedFloat64Array()
	for k: int in animation.track_get_key_count(0):
		var t: float = animation.track_get_key_time(0, k)
		if absf(t - a) < 0.01 or absf(t - b) < 0.01:
			pair.append(t)
	return pair


func _shift(pressed: bool) -> InputEventKey:
	var event: InputEventKey = InputEventKey.new()
	event.keycode = KEY_SHIFT
	event.pressed = pressed
	event.shift_pressed = pressed
	return event


# The beats the dock's timing graph shows: each key's playback time now.
func _beats() -> PackedFloat64Array:
	_plugin._dock.timing.refresh()
	return _plugin._dock.timing.graph._beat_now.duplicate()


func _button_event(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


func test_sketch_applies_when_green_and_undoes() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var sketch: RefCounted = _sketch_mode()
	assert_eq(_tool.technique, _tool.Technique.SKETCH)
	var row: HBoxContainer = _plugin._dock.sketch_row
	assert_true(row.apply.disabled and row.clear.disabled, "nothing to apply or clear yet")
	_sketch_stroke(0.0)
	assert_true(sketch.has_stroke(), _tool.message)
	assert_has(_tool.message, "Matched")
	assert_false(row.apply.disabled or row.clear.disabled, "a matched stroke to apply or clear")
	assert_eq(sketch.path_color(Color.BLACK), SketchDrawing.MATCHED, "the path shows green")
	assert_eq(Fixtures.dump(animation), before, "nothing changes before Apply")
	assert_true(_key(KEY_ENTER), "Enter applies")
	for i: int in SOURCE_KEYS.size():
		assert_almost_eq(animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.001, "key %d" % i)
	assert_false(sketch.has_stroke(), "the stroke is spent")
	assert_true(row.apply.disabled and row.clear.disabled, "nothing left to apply or clear")
	_assert_kept(animation, "sketch")
	assert_true(_history().undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	assert_false(animation.has_meta(DragimationTiming.META_KEY), "undo drops the kept timing")


func test_a_partial_sketch_replaces_only_its_range() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var beats_before: PackedFloat64Array = _beats()
	var sketch: RefCounted = _sketch_mode()
	# Over the path from 0.75 s to 1.75 s: the floor (1 s) in 0.4 s, the
	# second apex (1.5 s) 0.3 s later, the end of the stroke 0.5 s after that.
	var path: Dictionary = _tool.path()
	var sources: Array[float] = [0.75, 1.0, 1.5, 1.75]
	var pen: Array[float] = [0.0, 0.4, 0.7, 1.2]
	for e: int in int(pen[-1] * EVENT_RATE) + 1:
		var p: float = e / EVENT_RATE
		_now = 300.0 + p
		var j: int = 0
		while j + 2 < pen.size() and p > pen[j + 1]:
			j += 1
		var s: float = lerpf(sources[j], sources[j + 1], (p - pen[j]) / (pen[j + 1] - pen[j]))
		var at: Vector2 = _screen(TargetTiming.world_at(path, s))
		if e == 0:
			assert_true(_press(at), "a press on the path starts a stroke")
		else:
			_motion(at)
	_release(_screen(TargetTiming.world_at(path, 1.75)))
	assert_has(_tool.message, "Matched", "the part's salient points match")
	assert_almost_eq(
		SketchProbe.performance(sketch).part, Vector2(0.75, 1.75), 0.01, "the part drawn over"
	)
	assert_true(_key(KEY_ENTER), "Enter applies")
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got.size(), SOURCE_KEYS.size(), "no key lost or added")
	for i: int in 2:
		assert_eq(got[i], SOURCE_KEYS[i], "key %d before the sketched part: exactly" % i)
	assert_almost_eq(got[2], 1.15, 0.005, "the floor as drawn")
	assert_almost_eq(got[3], 1.45, 0.005, "the apex as drawn")
	var shift: float = got[4] - SOURCE_KEYS[4]
	assert_almost_eq(shift, 0.2, 0.005, "after the part: its 0.2 s longer")
	_assert_kept(animation, "sketch")
	_plugin._dock.timing.refresh()
	var beats: PackedFloat64Array = _beats()
	assert_eq(beats.size(), beats_before.size(), "the graph shows every beat")
	for i: int in 2:
		assert_eq(beats[i], beats_before[i], "beat %d keeps its playback time exactly" % i)
	assert_almost_eq(beats[4] - beats_before[4], shift, 1e-9, "the last beat shifts")
	assert_true(_history().undo(), "one undo step")
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")


func test_sketch_wiggle_is_red_then_fixed_by_hand() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var sketch: RefCounted = _sketch_mode()
	var wiggle: Vector2 = _sketch_stroke(40.0)
	assert_eq(sketch.path_color(Color.BLACK), SketchDrawing.UNMATCHED, "an extra wiggle shows red")
	assert_has(_tool.message, "remove 2 from the stroke")
	var row: HBoxContainer = _plugin._dock.sketch_row
	assert_true(row.apply.disabled, "Apply waits for a match")
	assert_false(row.clear.disabled, "the stroke can be cleared")
	_key(KEY_ENTER)
	assert_true(sketch.has_stroke(), "Enter is refused; the stroke stays to be fixed")
	assert_has(_tool.message, "salient points")
	assert_eq(Fixtures.dump(animation), before, "refused: untouched")
	for n: int in 2:
		var nearest: Vector2 = _nearest_salient(SketchProbe.performance(sketch), wiggle)
		assert_true(_click(nearest, MOUSE_BUTTON_RIGHT), "right-click removes a point")
	assert_eq(sketch.path_color(Color.BLACK), SketchDrawing.MATCHED, "green after the fix")
	assert_false(row.apply.disabled, "Apply once green")
	row.apply.pressed.emit()
	for i: int in SOURCE_KEYS.size():
		assert_almost_eq(animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.001, "key %d" % i)
	_history().undo()
	assert_eq(Fixtures.dump(animation), before)


func test_sketch_escape_drops_the_stroke() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var sketch: RefCounted = _sketch_mode()
	_sketch_stroke(0.0)
	assert_true(_key(KEY_ESCAPE))
	assert_false(sketch.has_stroke())
	assert_false(_key(KEY_ENTER), "nothing left to apply")
	assert_eq(Fixtures.dump(animation), before)


func test_sketch_other_buttons_do_not_end_a_stroke() -> void:
	var sketch: RefCounted = _sketch_mode()
	var at: Vector2 = _screen(_tool.path().points[0]) + Vector2(0, 80)
	assert_true(_press(at))
	_motion(at + Vector2(40, -30))
	var wheel: InputEventMouseButton = InputEventMouseButton.new()
	wheel.button_index = MOUSE_BUTTON_WHEEL_UP
	wheel.position = at
	assert_false(_send(wheel), "the wheel stays the editor's (zoom)")
	wheel.pressed = false
	assert_false(_send(wheel))
	assert_true(sketch.is_drawing(), "a wheel release does not lift the pen")
	_motion(at + Vector2(80, 0))
	_release(at + Vector2(80, 0))
	assert_false(sketch.is_drawing(), "the left release does")


# Picks Sketching in the dock; returns its controller.
func _sketch_mode() -> RefCounted:
	_plugin._dock._on_technique_selected(1)
	return _tool.techniques.sketch


# Draws a copy of the path as the viewport shows it, shrunk to 70 % beside
# itself, at the target pace; wiggle > 0 adds a quick bump on the first
# rise. Returns where the bump is.
func _sketch_stroke(wiggle: float) -> Vector2:
	var path: Dictionary = _tool.path()
	var start: Vector2 = _screen(path.points[0])
	var bump: Vector2 = Vector2.ZERO
	var events: int = ceili(TARGET_KEYS[-1] * EVENT_RATE)
	for e: int in events + 1:
		var p: float = e / EVENT_RATE
		_now = 200.0 + p
		var source: float = TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
		var on_screen: Vector2 = _screen(TargetTiming.world_at(path, source))
		var pen: Vector2 = start + (on_screen - start) * 0.7 + Vector2(30, 40)
		if wiggle > 0.0 and e >= 100 and e < 120:
			pen.y -= wiggle * sin((e - 100) * PI / 20.0)
			bump = pen
		if e == 0:
			assert_true(_press(pen), "a press anywhere starts a stroke")
		else:
			_motion(pen)
	_release(start)
	return bump


func _nearest_salient(sketch: DragimationSketchPerformance, near: Vector2) -> Vector2:
	var stroke: PackedVector2Array = sketch.get_points(sketch.Which.STROKE)
	var best: Vector2 = Vector2.INF
	for i: int in sketch.get_salient(sketch.Which.STROKE):
		if stroke[i].distance_to(near) < best.distance_to(near):
			best = stroke[i]
	return best


func _key(keycode: Key) -> bool:
	var event: InputEventKey = InputEventKey.new()
	event.keycode = keycode
	event.pressed = true
	return _send(event)


func _click(at: Vector2, button: MouseButton) -> bool:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = button
	event.pressed = true
	event.position = at
	return _send(event)


func _select(node_name: String) -> void:
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(_scene.get_node(node_name))
	await get_tree().process_frame
	_plugin._on_selection_changed()


func _history() -> UndoRedo:
	var manager: EditorUndoRedoManager = _plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(_tool.player))


func _press(at: Vector2) -> bool:
	return _click(at, MOUSE_BUTTON_LEFT)


func _motion(at: Vector2) -> void:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	event.button_mask = MOUSE_BUTTON_MASK_LEFT
	_send(event)


func _release(at: Vector2) -> void:
	_release_used(at)


func _release_used(at: Vector2) -> bool:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = false
	event.position = at
	return _send(event)


func _feature() -> Node:
	return _scene.get_node(_feature_name())


# The performance was kept as the clip's timing, by technique.
func _assert_kept(animation: Animation, technique: String) -> void:
	var read: DragimationOutcome = DragimationTiming.read(animation)
	assert_true(read.is_ok(), read.message)
	var record: DragimationTiming = read.value
	assert_eq(record.passes.size(), 1, "the performance is kept as a timing")
	if record.passes.size() == 1:
		assert_eq(record.passes[0].technique, technique)
