extends "res://tests/runner/test_case.gd"
## The runtime-safe technique controllers (techniques/*/dragimation_*_controller.gd) outside
## the editor, on a 2D ball whose screen path is its own positions: the
## drag's state machine (press arms, a move past the threshold starts, a
## click falls through, Escape restores), the scrub's bar, the sketch's
## refusals, the review loop and the scene pose.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const ReviewLoop := preload("res://addons/dragimation/techniques/review_loop.gd")
const ScenePose := preload("res://addons/dragimation/techniques/scene_pose.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]

var _root: Node
var _player: AnimationPlayer
var _ball: Node2D
var _path: Dictionary
var _maps: Array[DragimationTimeMap] = []
var _refusals: PackedStringArray = PackedStringArray()
var _said: PackedStringArray = PackedStringArray()


func before_each() -> void:
	_root = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = _root.get_node("Player")
	_ball = _root.get_node("Ball")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", _ball)
	_path = {"times": sampled.times, "points": sampled.points}
	_player.assigned_animation = &"bounce"
	_player.seek(0.0, true)
	_maps.clear()
	_refusals = PackedStringArray()
	_said = PackedStringArray()


func test_drag_press_arms_a_move_starts_release_finishes() -> void:
	var drag: RefCounted = _controller(DragimationDragController.new())
	var start: Vector2 = _at(0.0)
	assert_true(drag.pointer_event(_button(start, true), 10.0), "a press on the ball is used")
	assert_false(drag.is_performing(), "armed, not started")
	assert_true(drag.pointer_event(_motion(start + Vector2(3, 0)), 10.0005))
	assert_false(drag.is_performing(), "3 px is within the threshold")
	assert_eq(_ball.position, start, "the scene has not moved")
	for e: int in range(1, 2201):
		var p: float = e / 1000.0
		drag.pointer_event(
			_motion(_at(TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS))), 10.0 + p
		)
		if e == 10:
			assert_true(drag.is_performing(), "past the threshold the drag started")
	assert_true(drag.pointer_event(_button(_at(2.0), false), 12.2), "the release is the drag's")
	assert_eq(_maps.size(), 1, "finished once")
	if _maps.size() == 1:
		var animation: Animation = _player.get_animation(&"bounce")
		var result: DragimationRetimePlan = DragimationRetimer.plan(animation, _maps[0], 0.0)
		assert_true(result.is_ok(), result.message)
		DragimationRetimer.apply(animation, result)
		for i: int in SOURCE_KEYS.size():
			assert_almost_eq(
				animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.002, "key %d" % i
			)


func test_drag_click_falls_through_and_far_press_is_refused_quietly() -> void:
	var drag: RefCounted = _controller(DragimationDragController.new())
	assert_true(drag.pointer_event(_button(_at(0.0), true), 1.0))
	assert_false(drag.pointer_event(_button(_at(0.0), false), 1.1), "a click's release is not used")
	assert_false(drag.is_armed_or_dragging())
	assert_false(drag.pointer_event(_button(_at(0.0) + Vector2(200, 0), true), 2.0))
	assert_eq(_said[_said.size() - 1], drag.press_hint, "a far press is told where to press")
	assert_eq(_maps.size(), 0)
	assert_eq(_refusals.size(), 0)


func test_drag_escape_restores_assigned_animation_playhead_and_pose() -> void:
	var other: Animation = _player.get_animation(&"bounce").duplicate(true)
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"other", other)
	_player.add_animation_library(&"more", library)
	_player.assigned_animation = &"more/other"
	_player.seek(0.75, true)
	_ball.position = _at(0.0) + Vector2(0.5, 0)
	var held: Vector2 = _ball.position
	var drag: RefCounted = _controller(DragimationDragController.new())
	assert_true(drag.pointer_event(_button(_at(0.0), true), 1.0))
	drag.pointer_event(_motion(_at(0.4)), 1.2)
	assert_true(drag.is_performing())
	assert_eq(StringName(_player.assigned_animation), &"bounce", "the timed clip is shown")
	assert_ne(_ball.position, held)
	var escape: InputEventKey = InputEventKey.new()
	escape.keycode = KEY_ESCAPE
	escape.pressed = true
	assert_true(drag.pointer_event(escape, 1.3))
	assert_eq(StringName(_player.assigned_animation), &"more/other")
	assert_almost_eq(_player.current_animation_position, 0.75, 1e-9)
	assert_eq(_ball.position, held, "the pose is back exactly")
	assert_false(drag.pointer_event(_button(_at(0.4), false), 1.4), "nothing left to release")
	assert_eq(_maps.size(), 0)


func test_a_non_finite_event_drops_the_performance_and_says_so() -> void:
	var drag: RefCounted = _controller(DragimationDragController.new())
	var start: Vector2 = _ball.position
	assert_true(drag.pointer_event(_button(_at(0.0), true), 1.0))
	drag.pointer_event(_motion(_at(0.4)), 1.2)
	assert_true(drag.is_performing())
	assert_true(drag.pointer_event(_motion(Vector2(NAN, 10)), 1.3), "a NaN motion is handled")
	assert_false(drag.is_armed_or_dragging(), "the drag is dropped")
	assert_eq(_refusals.size(), 1, "and the user told")
	assert_eq(_ball.position, start, "the scene is back")
	assert_false(drag.pointer_event(_button(_at(0.4), false), 1.4))
	assert_eq(_maps.size(), 0, "nothing to commit")
	var scrub: RefCounted = _controller(DragimationScrubController.new())
	scrub.bar = Rect2(100, 0, 600, 20)
	assert_true(scrub.pointer_event(_button(Vector2(100, 10), true), 2.0))
	assert_true(scrub.pointer_event(_motion(Vector2(400, 10)), INF), "an infinite time too")
	assert_false(scrub.is_performing())
	assert_eq(_refusals.size(), 2)
	var sketch: RefCounted = _controller(DragimationSketchController.new())
	assert_false(sketch.pointer_event(_motion(Vector2(INF, 0)), 3.0), "idle: not the sketch's")
	assert_eq(_refusals.size(), 2, "nothing to refuse while idle")
	sketch.pointer_event(_button(Vector2(50, 50), true), INF)
	assert_false(sketch.is_performing(), "a stroke cannot start at an infinite time")
	assert_eq(_refusals.size(), 3, "and the user is told")


func test_scrub_bar_press_outside_inside_and_finish() -> void:
	var scrub: RefCounted = _controller(DragimationScrubController.new())
	scrub.bar = Rect2(100, 0, 600, 20)
	assert_false(scrub.pointer_event(_button(Vector2(50, 10), true), 1.0), "off the bar")
	assert_true(scrub.pointer_event(_button(Vector2(100, 10), true), 1.0))
	assert_true(scrub.is_performing())
	scrub.pointer_event(_motion(Vector2(400, 10)), 1.5)
	assert_almost_eq(_player.current_animation_position, 1.0, 1e-9, "the scene follows")
	scrub.pointer_event(_motion(Vector2(700, 10)), 2.0)
	assert_true(scrub.pointer_event(_button(Vector2(700, 10), false), 2.0))
	assert_eq(_maps.size(), 1)
	assert_false(scrub.is_performing())


func test_sketch_apply_without_or_with_an_unmatched_stroke_is_refused() -> void:
	var sketch: RefCounted = _controller(DragimationSketchController.new())
	assert_false(sketch.apply())
	assert_eq(_refusals.size(), 1, "no stroke: refused")
	assert_true(
		sketch.pointer_event(_button(Vector2(50, 50), true), 1.0), "a press starts a stroke"
	)
	assert_true(sketch.is_performing())
	sketch.pointer_event(_motion(Vector2(300, 60)), 1.5)
	assert_true(sketch.pointer_event(_button(Vector2(300, 60), false), 2.0))
	assert_true(sketch.has_stroke())
	assert_false(sketch.apply(), "a straight stroke does not match a bouncing path")
	assert_eq(_refusals.size(), 2)
	assert_true(sketch.has_stroke(), "the stroke stays to be fixed")
	assert_eq(_maps.size(), 0)


func test_review_loop_wraps_and_stops() -> void:
	var review: RefCounted = ReviewLoop.new()
	review.start(_player, &"bounce")
	assert_true(review.is_running())
	review.advance(1.5)
	review.advance(1.0)
	assert_almost_eq(review.get_time(), 0.5, 1e-9, "wraps at the 2 s end")
	assert_almost_eq(_player.current_animation_position, 0.5, 1e-9)
	review.stop()
	assert_false(review.is_running())
	review.advance(0.25)
	assert_almost_eq(_player.current_animation_position, 0.5, 1e-9, "a stopped loop seeks nothing")


func test_review_loop_puts_the_pose_back_when_it_stops_and_around_a_save() -> void:
	var review: RefCounted = ReviewLoop.new()
	var put_back: Array[int] = [0]
	review.start(_player, &"bounce", func() -> void: put_back[0] += 1)
	review.advance(0.75)
	review.put_back()
	assert_eq(put_back[0], 1, "put back while it goes on")
	assert_true(review.is_running())
	_player.seek(0.1, true)
	review.show_again()
	assert_almost_eq(_player.current_animation_position, 0.75, 1e-9, "shown where it was")
	review.stop()
	assert_eq(put_back[0], 2, "and when it stops")
	review.stop()
	assert_eq(put_back[0], 2, "a loop that does not run puts nothing back")


func test_scene_pose_restores_bone_poses() -> void:
	var skeleton: Skeleton3D = Skeleton3D.new()
	skeleton.name = "Skeleton"
	skeleton.add_bone("arm")
	var player: AnimationPlayer = AnimationPlayer.new()
	skeleton.add_child(player)
	player.root_node = NodePath("..")
	add_child_autofree(skeleton)
	var animation: Animation = Animation.new()
	var track: int = animation.add_track(Animation.TYPE_POSITION_3D)
	animation.track_set_path(track, NodePath(".:arm"))
	animation.position_track_insert_key(track, 0.0, Vector3(1, 2, 3))
	skeleton.set_bone_pose_position(0, Vector3(4, 5, 6))
	skeleton.set_bone_pose_rotation(0, Quaternion(Vector3.UP, 0.5))
	var pose: RefCounted = ScenePose.capture(player, [animation] as Array[Animation])
	skeleton.set_bone_pose_position(0, Vector3.ZERO)
	skeleton.set_bone_pose_rotation(0, Quaternion.IDENTITY)
	pose.restore()
	assert_almost_eq(skeleton.get_bone_pose_position(0), Vector3(4, 5, 6), 1e-6)
	assert_true(skeleton.get_bone_pose_rotation(0).is_equal_approx(Quaternion(Vector3.UP, 0.5)))


# controller set up on the ball's path, timing player's clip (null: the
# fixture's).
func _controller(controller: RefCounted, player: AnimationPlayer = null) -> RefCounted:
	controller.set_target(player if player != null else _player, &"bounce")
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _path.points:
		screen.append(Vector2(p.x, p.y))
	controller.set_path(_path.times, screen, 2.0)
	controller.finished.connect(func(map: DragimationTimeMap) -> void: _maps.append(map))
	controller.refused.connect(func(text: String) -> void: _refusals.append(text))
	controller.said.connect(func(text: String, _error: bool) -> void: _said.append(text))
	return controller


func _at(source: float) -> Vector2:
	var p: Vector3 = TargetTiming.world_at(_path, source)
	return Vector2(p.x, p.y)


func _button(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


func _motion(at: Vector2) -> InputEventMouseMotion:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	return event


# Input accumulation is off while a performance runs and back as the user had
# it after every way one ends: a drag, a click, Escape, a scrub, a stroke.
func test_input_accumulation_comes_back_after_every_ending() -> void:
	var saved: bool = Input.use_accumulated_input
	Input.use_accumulated_input = true
	var drag: RefCounted = _controller(DragimationDragController.new())
	drag.pointer_event(_button(_at(0.0), true), 1.0, 7)
	assert_false(Input.use_accumulated_input, "off from the press")
	drag.pointer_event(_button(_at(0.0), false), 1.1, 8)
	assert_true(Input.use_accumulated_input, "back after a click")
	drag.pointer_event(_button(_at(0.0), true), 2.0, 9)
	drag.pointer_event(_motion(_at(0.4)), 2.2, 10)
	var escape: InputEventKey = InputEventKey.new()
	escape.keycode = KEY_ESCAPE
	escape.pressed = true
	drag.pointer_event(escape, 2.3, 11)
	assert_true(Input.use_accumulated_input, "back after Escape")
	drag.pointer_event(_button(_at(0.0), true), 3.0, 12)
	for i: int in 20:
		drag.pointer_event(_motion(_at(0.1 * (i + 1))), 3.0 + 0.1 * (i + 1), 13 + i)
	drag.pointer_event(_button(_at(2.0), false), 5.1, 40)
	assert_true(Input.use_accumulated_input, "back after a finished drag")
	Input.use_accumulated_input = false
	drag.pointer_event(_button(_at(0.0), true), 6.0, 41)
	drag.pointer_event(_button(_at(0.0), false), 6.1, 42)
	assert_false(Input.use_accumulated_input, "a user's own setting (off) is kept")
	Input.use_accumulated_input = saved


# A player with no clip assigned (a scene as saved) gets the timed clip
# assigned by the drag, and a player cannot be unassigned: putting the scene
# back leaves that clip at its start, so the next press starts from where a
# freshly opened scene would, not from where the drag (or its review) was.
func test_put_back_leaves_a_clip_assigned_by_the_take_at_its_start() -> void:
	var root: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	var player: AnimationPlayer = root.get_node("Player")
	var ball: Node2D = root.get_node("Ball")
	assert_eq(str(player.assigned_animation), "", "nothing assigned yet")
	var own: Vector2 = ball.position
	var drag: RefCounted = _controller(DragimationDragController.new(), player)
	assert_true(drag.pointer_event(_button(_at(0.0), true), 10.0), "a press on the ball")
	for e: int in range(1, 101):
		drag.pointer_event(_motion(_at(e * 0.01)), 10.0 + e * 0.01)
	drag.pointer_event(_button(_at(1.0), false), 11.1)
	assert_eq(player.assigned_animation, &"bounce", "the drag assigned the clip")
	drag.put_back()
	assert_eq(ball.position, own, "the scene's own pose")
	assert_almost_eq(player.current_animation_position, 0.0, 1e-9, "the clip at its start")
	assert_almost_eq(drag.shown_time(), 0.0, 1e-9, "where the next press starts")
