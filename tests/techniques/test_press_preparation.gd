extends "res://tests/runner/test_case.gd"
## What the drag and the scrub set up ahead of a press (prepare): a press
## with it prepared performs exactly as one that sets up itself, uses what
## was prepared only while the path and the settings are those it was made
## with, and the scene pose's plan follows an edited animation (the one
## thing the sketch prepares).

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const PreparedProbe := preload("res://tests/techniques/prepared_probe.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const BAR: Rect2 = Rect2(20, 0, 260, 20)

var _root: Node
var _player: AnimationPlayer
var _ball: Node2D
var _path: Dictionary
var _maps: Array[DragimationTimeMap] = []


func before_each() -> void:
	_root = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = _root.get_node("Player")
	_ball = _root.get_node("Ball")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", _ball)
	_path = {"times": sampled.times, "points": sampled.points}
	_player.assigned_animation = &"bounce"
	_player.seek(0.0, true)
	_maps.clear()


func test_a_prepared_drag_press_retimes_as_one_that_sets_up_itself() -> void:
	var prepared: RefCounted = _drag()
	prepared.prepare()
	var made: RefCounted = PreparedProbe.prepared(prepared)
	assert_true(made != null, "prepare() set a performance up")
	assert_true(prepared.is_prepared())
	var unprepared: RefCounted = _drag()
	var a: DragimationTimeMap = _act_drag(prepared, Vector2.ZERO)
	assert_true(PreparedProbe.prepared(prepared) == null, "the press took it")
	assert_false(prepared.is_prepared(), "the next press needs a new one")
	var b: DragimationTimeMap = _act_drag(unprepared, Vector2.ZERO)
	assert_true(a != null and b != null, "both drags gave a map")
	if a != null and b != null:
		assert_eq(a.get_source(), b.get_source(), "the same map, bit for bit")
		assert_eq(a.get_playback(), b.get_playback())


func test_a_setting_changed_after_preparing_is_the_press_own() -> void:
	var changed: RefCounted = _drag()
	changed.prepare()
	changed.smoothing_sigma = 16.0
	var fresh: RefCounted = _drag()
	fresh.smoothing_sigma = 16.0
	var as_prepared: RefCounted = _drag()
	var a: DragimationTimeMap = _act_drag(changed, Vector2.ZERO)
	var b: DragimationTimeMap = _act_drag(fresh, Vector2.ZERO)
	var c: DragimationTimeMap = _act_drag(as_prepared, Vector2.ZERO)
	assert_true(a != null and b != null and c != null, "every drag gave a map")
	if a != null and b != null and c != null:
		assert_eq(a.get_source(), b.get_source(), "dragged with the setting the press found")
		assert_ne(a.get_source(), c.get_source(), "the smoothing changes the map on this path")


func test_a_path_set_after_preparing_is_the_one_dragged() -> void:
	var drag: RefCounted = _drag()
	drag.prepare()
	var shift: Vector2 = Vector2(0, 300)
	var moved: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _path.points:
		moved.append(Vector2(p.x, p.y) + shift)
	drag.set_path(_path.times, moved, 2.0)
	var map: DragimationTimeMap = _act_drag(drag, shift)
	assert_true(map != null, "a press on the path as set now starts the drag")
	if map != null:
		_assert_target_timing(map)


func test_a_prepared_scrub_press_retimes_as_one_that_sets_up_itself() -> void:
	var prepared: RefCounted = _scrub()
	prepared.prepare()
	assert_true(PreparedProbe.prepared(prepared) != null, "prepare() set a scrub up")
	var a: DragimationTimeMap = _act_scrub(prepared)
	assert_true(PreparedProbe.prepared(prepared) == null, "the press took it")
	var b: DragimationTimeMap = _act_scrub(_scrub())
	assert_true(a != null and b != null, "both scrubs gave a map")
	if a != null and b != null:
		assert_eq(a.get_source(), b.get_source(), "the same map, bit for bit")
		assert_eq(a.get_playback(), b.get_playback())
	# A bar moved since: the press sets up on the bar as it is.
	var moved: RefCounted = _scrub()
	moved.prepare()
	moved.bar = Rect2(BAR.position + Vector2(100, 0), BAR.size)
	var c: DragimationTimeMap = _act_scrub(moved, 100.0)
	assert_true(c != null, "scrubbed on the moved bar")
	if c != null:
		_assert_target_timing(c)


# A stroke sets itself up at its press: what the sketch prepares ahead is
# the scene pose's plan alone, prepared until an edit drops it.
func test_a_sketch_prepares_the_pose_plan_only() -> void:
	var sketch: DragimationSketchController = DragimationSketchController.new()
	sketch.set_target(_player, &"bounce")
	assert_false(sketch.is_prepared(), "nothing planned before prepare()")
	sketch.prepare()
	assert_true(sketch.is_prepared(), "the pose's plan waits for the next press")
	assert_true(PreparedProbe.prepared(sketch) == null, "no performance set up ahead")
	_add_marker_track()
	assert_false(sketch.is_prepared(), "the edit dropped the plan")


# A track added after the plan was made is remembered and put back too.
func test_the_pose_plan_follows_an_edited_animation() -> void:
	var marker: Node2D = _marker()
	var drag: RefCounted = _drag()
	drag.prepare()
	assert_true(drag.is_pose_prepared())
	_add_marker_track()
	assert_false(drag.is_pose_prepared(), "the edit dropped the plan")
	_assert_marker_put_back(drag, marker)


# A node that a track names, added after the plan was made, is remembered
# and put back too.
func test_the_pose_plan_follows_a_node_added() -> void:
	_add_marker_track()
	var drag: RefCounted = _drag()
	drag.prepare()
	assert_true(drag.is_pose_prepared())
	var marker: Node2D = _marker()
	assert_false(drag.is_pose_prepared(), "the new node dropped the plan")
	_assert_marker_put_back(drag, marker)


func _marker() -> Node2D:
	var marker: Node2D = Node2D.new()
	marker.name = "Marker"
	_root.add_child(marker)
	return marker


func _add_marker_track() -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	var track: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(track, "Marker:rotation")
	animation.track_insert_key(track, 0.0, 0.0)
	animation.track_insert_key(track, 2.0, 3.0)


func _assert_marker_put_back(drag: RefCounted, marker: Node2D) -> void:
	marker.rotation = 0.25
	drag.pointer_event(_button(_at(0.0), true), 1.0)
	for e: int in range(1, 400):
		drag.pointer_event(_motion(_at(e / 200.0)), 1.0 + e / 1000.0)
	assert_true(drag.is_performing())
	assert_ne(marker.rotation, 0.25, "the drag seeks the new track too")
	drag.cancel()
	assert_eq(marker.rotation, 0.25, "put back as it was")


func _drag() -> RefCounted:
	var drag: RefCounted = DragimationDragController.new()
	drag.set_target(_player, &"bounce")
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _path.points:
		screen.append(Vector2(p.x, p.y))
	drag.set_path(_path.times, screen, 2.0)
	drag.finished.connect(func(map: DragimationTimeMap) -> void: _maps.append(map))
	return drag


func _scrub() -> RefCounted:
	var scrub: RefCounted = DragimationScrubController.new()
	scrub.set_target(_player, &"bounce")
	scrub.bar = BAR
	scrub.set_path(PackedFloat64Array(), PackedVector2Array(), 2.0)
	scrub.set_world_path(_path.times, _path.points)
	scrub.finished.connect(func(map: DragimationTimeMap) -> void: _maps.append(map))
	return scrub


# A perfect performer of the target timing along the path (offset on
# screen), 1 ms a step; the map it gave, or null.
func _act_drag(drag: RefCounted, offset: Vector2) -> DragimationTimeMap:
	_player.seek(0.0, true)
	var before: int = _maps.size()
	drag.pointer_event(_button(_at(0.0) + offset, true), 10.0)
	for e: int in range(1, 2201):
		var p: float = e / 1000.0
		var at: Vector2 = _at(TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS))
		drag.pointer_event(_motion(at + offset), 10.0 + p)
	drag.pointer_event(_button(_at(2.0) + offset, false), 12.2)
	return _maps[_maps.size() - 1] if _maps.size() > before else null


# The target timing scrubbed on the bar shifted right by shift px.
func _act_scrub(scrub: RefCounted, shift: float = 0.0) -> DragimationTimeMap:
	_player.seek(0.0, true)
	var before: int = _maps.size()
	var x0: float = BAR.position.x + shift
	scrub.pointer_event(_button(Vector2(x0, 10), true), 10.0)
	for e: int in range(1, 2201):
		var p: float = e / 1000.0
		var source: float = TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS)
		scrub.pointer_event(_motion(Vector2(x0 + BAR.size.x * source / 2.0, 10)), 10.0 + p)
	scrub.pointer_event(_button(Vector2(x0 + BAR.size.x, 10), false), 12.2)
	return _maps[_maps.size() - 1] if _maps.size() > before else null


func _assert_target_timing(map: DragimationTimeMap) -> void:
	var animation: Animation = _player.get_animation(&"bounce")
	var result: DragimationRetimePlan = DragimationRetimer.plan(animation, map, 0.0)
	assert_true(result.is_ok(), result.message)
	if not result.is_ok():
		return
	DragimationRetimer.apply(animation, result)
	for i: int in SOURCE_KEYS.size():
		assert_almost_eq(animation.track_get_key_time(0, i), TARGET_KEYS[i], 0.002, "key %d" % i)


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
