extends "res://tests/runner/test_case.gd"
## Checked tracks, loop seams, sketches of parts and Shift pauses used as a
## hostile user would:
## checked-track metadata that is garbage, huge, duplicated or stale; loop
## seams with no length, NaN and a pointer that leaves the bar; a sketch of
## one point, from the path's end, over a part with no salient point; Shift
## tapped mid-scrub. Each either gives a clear refusal and leaves the keys
## exactly as they were, or a timing that keeps every key once, in order.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const LoopSeam := preload("res://addons/dragimation/techniques/loop_seam.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const SOURCE_KEYS: PackedFloat64Array = [0.0, 0.5, 1.0, 1.5, 2.0]
const RATE: float = 1000.0
const PEN_START: float = 50.0

var _player: AnimationPlayer
var _path: DragimationSampledPath
var _maps: Array[DragimationTimeMap] = []
var _said: PackedStringArray = PackedStringArray()


func before_each() -> void:
	var scene: Node = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = scene.get_node("Player")
	_path = DragimationPathSampler.sample(_player, &"bounce", scene.get_node("Ball"))
	_maps.clear()
	_said = PackedStringArray()


# --- the checked list in the clip's metadata ---


func test_checked_metadata_that_is_not_a_list_of_paths_is_refused() -> void:
	var animation: Animation = _animation()
	for garbage: Variant in [
		5, "Ball:position", ["Ball:position"], {"Ball:position": true}, Vector2.ONE, 1.5
	]:
		animation.set_meta(TrackScope.CHECKED_META, garbage)
		var got: DragimationOutcome = TrackScope.checked(animation)
		assert_eq(got.error, ERR_INVALID_DATA, "refused: %s" % var_to_str(garbage))
		assert_has(got.message, "check the tracks to time again")
	assert_eq(Fixtures.times(animation, 0), SOURCE_KEYS, "no key moved")


func test_a_huge_checked_list_with_duplicates_and_removed_paths() -> void:
	var animation: Animation = _animation()
	var extra: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(extra, "Ball:modulate")
	animation.track_insert_key(extra, 1.0, Color.RED)
	var paths: PackedStringArray = PackedStringArray()
	for i: int in 20000:
		paths.append("Ball:position")
		paths.append("Gone%d:position" % (i % 7))
	animation.set_meta(TrackScope.CHECKED_META, paths)
	var got: DragimationOutcome = TrackScope.checked(animation)
	assert_eq(got.error, OK, got.message)
	if not got.is_ok():
		return
	assert_eq(got.value.tracks, PackedInt32Array([0]), "the one track, once; not the unchecked one")
	assert_eq((got.value.dropped as PackedStringArray).size(), 7, "each removed path once")
	assert_eq(
		TrackScope.from_paths(animation, PackedStringArray(["Nope:x"])).error, ERR_DOES_NOT_EXIST
	)


# --- loops ---


func test_a_seam_with_no_length_or_nan_is_refused() -> void:
	var source: PackedFloat64Array = PackedFloat64Array([0.5, 0.8, 1.2])
	var playback: PackedFloat64Array = PackedFloat64Array([0.0, 0.3, 0.7])
	assert_ne(LoopSeam.finish(source, playback, 0.0, 1.0).error, OK, "length 0")
	assert_ne(LoopSeam.finish(source, playback, NAN, 1.0).error, OK, "length NaN")
	var nan_source: PackedFloat64Array = PackedFloat64Array([0.5, NAN, 1.2])
	assert_ne(LoopSeam.finish(nan_source, playback, 1.0, 1.0).error, OK, "a NaN source")
	assert_eq(LoopSeam.unroll(_path.times, _screen(), 0.0), [], "no loop of length 0")
	assert_true(is_nan(LoopSeam.on_loop(NAN, 1.0)), "NaN stays NaN, is not wrapped")


func test_a_nan_cursor_mid_seam_drops_the_scrub_and_keeps_the_keys() -> void:
	var animation: Animation = _animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var scrub: RefCounted = _scrub_controller()
	assert_true(scrub.pointer_event(_button(Vector2(300, 10), true), 10.0), "starts")
	for e: int in 120:
		scrub.pointer_event(_motion(Vector2(300 + 2 * e, 10)), 10.0 + e / 60.0)
	assert_true(scrub.is_performing(), "across the seam, still scrubbing")
	assert_true(scrub.pointer_event(_motion(Vector2(NAN, 10)), 12.1), "the NaN event is taken")
	assert_false(scrub.is_performing(), "and drops the scrub")
	scrub.pointer_event(_button(Vector2(500, 10), false), 12.2)
	assert_eq(_maps.size(), 0, "no timing")
	assert_has(",".join(_said), "no finite position")
	assert_eq(Fixtures.times(animation, 0), SOURCE_KEYS, "every key where it was")


func test_a_scrub_that_leaves_the_bar_and_comes_back_keeps_every_key_once() -> void:
	var animation: Animation = _animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var scrub: RefCounted = _scrub_controller()
	var w: float = 10.0
	assert_true(scrub.pointer_event(_button(Vector2(250, 10), true), w))
	# Right past the bar's end (next time round), up off it, back onto the
	# bar's start and left of it, then right again.
	var xs: Array[float] = []
	for e: int in 200:
		xs.append(250.0 + 2.5 * e)
	for e: int in 200:
		xs.append(750.0 - 4.0 * e)
	for e: int in 100:
		xs.append(-50.0 + 3.0 * e)
	for x: float in xs:
		w += 1.0 / 120.0
		scrub.pointer_event(_motion(Vector2(x, 10 if x < 600 else -80)), w)
	scrub.pointer_event(_button(Vector2(250, 10), false), w + 0.01)
	assert_eq(_maps.size(), 1, ",".join(_said))
	if _maps.size() != 1:
		return
	var map: DragimationTimeMap = _maps[0]
	assert_eq(map.get_source()[0], 0.0, "over the whole loop")
	assert_eq(map.get_source()[map.size() - 1], 2.0)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got.size(), SOURCE_KEYS.size(), "no key lost or added")
	for i: int in range(1, got.size()):
		assert_gt(got[i], got[i - 1], "order kept at key %d" % i)


func test_a_loop_scrub_pressed_at_the_bar_end_goes_round_once() -> void:
	var animation: Animation = _animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var scrub: RefCounted = _scrub_controller()
	var w: float = 10.0
	assert_true(scrub.pointer_event(_button(Vector2(499.9, 10), true), w), "at the bar's end")
	for e: int in range(1, 301):
		w += 1.0 / 120.0
		scrub.pointer_event(_motion(Vector2(500 + 2 * e, 10)), w)
	scrub.pointer_event(_button(Vector2(1100, 10), false), w + 0.01)
	assert_eq(_maps.size(), 1, ",".join(_said))
	if _maps.size() != 1:
		return
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, _maps[0])
	assert_true(result.is_ok(), result.message)
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got.size(), SOURCE_KEYS.size(), "no key lost or added")
	for i: int in range(1, got.size()):
		assert_gt(got[i], got[i - 1], "order kept at key %d" % i)


func test_a_shift_pause_past_once_round_holds_where_the_scrub_started() -> void:
	var animation: Animation = _animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var scrub: RefCounted = _scrub_controller()
	var w: float = 10.0
	assert_true(scrub.pointer_event(_button(Vector2(125, 10), true), w), "at 0.5 s")
	for e: int in range(1, 301):
		w += 1.0 / 120.0
		scrub.pointer_event(_motion(Vector2(125 + 3 * e, 10)), w)
	# Far past once round (1025 px: unrolled 4.1 s, the start is 2.5 s):
	# Shift held through a pause there, then on.
	scrub.pointer_event(_shift(true), w + 0.01)
	w += 0.5
	scrub.pointer_event(_shift(false), w)
	for e: int in range(1, 11):
		w += 1.0 / 120.0
		scrub.pointer_event(_motion(Vector2(1025 + 3 * e, 10)), w)
	scrub.pointer_event(_button(Vector2(1055, 10), false), w + 0.01)
	assert_eq(_maps.size(), 1, ",".join(_said))
	if _maps.size() != 1:
		return
	var map: DragimationTimeMap = _maps[0]
	assert_eq(scrub.held_poses.size(), 1, "the pause is a held pose")
	for held: float in scrub.held_poses:
		assert_almost_eq(held, 0.5, 1e-9, "a pause past once round is at the start")
		var hold: PackedFloat64Array = HeldPoses.hold_at(map, held)
		assert_eq(hold.size(), 2, "the timing holds the pose it keys")
		if hold.size() == 2:
			assert_gt(hold[1] - hold[0], 0.4, "for about the pause")
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)


func test_a_shift_pause_at_the_seam_is_held_by_the_timing() -> void:
	var animation: Animation = _animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var scrub: RefCounted = _scrub_controller()
	var w: float = 10.0
	assert_true(scrub.pointer_event(_button(Vector2(125, 10), true), w), "at 0.5 s")
	for e: int in range(1, 126):
		w += 1.0 / 120.0
		scrub.pointer_event(_motion(Vector2(125 + 3 * e, 10)), w)
	# At the bar's end (the seam), Shift held through a pause, then on.
	scrub.pointer_event(_shift(true), w + 0.01)
	w += 0.5
	scrub.pointer_event(_shift(false), w)
	for e: int in range(1, 51):
		w += 1.0 / 120.0
		scrub.pointer_event(_motion(Vector2(500 + 3 * e, 10)), w)
	scrub.pointer_event(_button(Vector2(650, 10), false), w + 0.01)
	assert_eq(_maps.size(), 1, ",".join(_said))
	if _maps.size() != 1:
		return
	assert_eq(scrub.held_poses.size(), 1, "the pause is a held pose")
	for held: float in scrub.held_poses:
		var hold: PackedFloat64Array = HeldPoses.hold_at(_maps[0], held)
		assert_eq(hold.size(), 2, "the timing holds the pose it keys (at %s s)" % held)
		if hold.size() == 2:
			assert_gt(hold[1] - hold[0], 0.4, "for about the pause")
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, _maps[0])
	assert_true(result.is_ok(), result.message)


func test_a_loop_of_length_zero_scrubs_nothing() -> void:
	var animation: Animation = _animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var scrub: RefCounted = DragimationScrubController.new()
	scrub.set_target(_player, &"bounce")
	scrub.set_path(_path.times, _screen(), 0.0)
	scrub.bar = Rect2(0, 0, 500, 20)
	scrub.refused.connect(func(text: String) -> void: _said.append(text))
	scrub.pointer_event(_button(Vector2(100, 10), true), 10.0)
	assert_false(scrub.is_performing(), "nothing to scrub")
	assert_has(",".join(_said), "no length")
	assert_eq(Fixtures.times(animation, 0), SOURCE_KEYS)


func test_shift_tapped_rapidly_mid_scrub_makes_no_held_pose_while_moving() -> void:
	var animation: Animation = _animation()
	var scrub: RefCounted = _scrub_controller()
	var w: float = 10.0
	assert_true(scrub.pointer_event(_button(Vector2(0, 10), true), w))
	for e: int in 400:
		w += 1.0 / 200.0
		scrub.pointer_event(_motion(Vector2(e, 10)), w)
		# Down and up within the same few milliseconds, every other event.
		if e % 2 == 0:
			scrub.pointer_event(_shift(true), w + 0.001)
			scrub.pointer_event(_shift(false), w + 0.002)
	scrub.pointer_event(_button(Vector2(400, 10), false), w + 0.005)
	assert_eq(_maps.size(), 1, ",".join(_said))
	assert_eq(scrub.held_poses, PackedFloat64Array(), "no pause, so no held pose")
	if _maps.size() == 1:
		var result: DragimationRetimePlan = DragimationRetimer.retime(animation, _maps[0])
		assert_true(result.is_ok(), result.message)
		assert_eq(Fixtures.times(animation, 0).size(), SOURCE_KEYS.size())


# --- a partial sketch ---


func test_a_sketch_of_one_point_is_refused_and_changes_nothing() -> void:
	var sketch: DragimationSketchPerformance = _sketch()
	var on_path: Vector3 = TargetTiming.world_at(_path, 1.0)
	assert_true(sketch.begin(Vector2(on_path.x, on_path.y), PEN_START))
	for e: int in 10:
		sketch.motion(Vector2(on_path.x, on_path.y), PEN_START + e / RATE)
	assert_false(sketch.end_stroke(), "one point times nothing")
	assert_has(sketch.failure().message, "too short")
	assert_null(sketch.finish(0.0, 2.0))
	assert_eq(Fixtures.times(_animation(), 0), SOURCE_KEYS)


func test_a_sketch_starting_on_the_path_end_keeps_every_key_once() -> void:
	# From the path's end back to 1.25 s: against the path's direction.
	var sketch: DragimationSketchPerformance = _sketch()
	_draw(sketch, [2.0, 1.5, 1.25], [0.0, 0.4, 0.8])
	if not sketch.end_stroke():
		assert_ne(sketch.failure().message, "", "a refusal says why")
		return
	_check_applied(sketch)


func test_a_sketch_over_a_part_with_no_salient_point() -> void:
	# From 0.6 s to 0.9 s: a straight fall, no turn on either curve.
	var sketch: DragimationSketchPerformance = _sketch()
	_draw(sketch, [0.6, 0.9], [0.0, 0.5])
	assert_true(sketch.end_stroke(), sketch.failure().message)
	assert_eq(sketch.get_salient(DragimationSketchPerformance.Which.STROKE).size(), 0)
	assert_almost_eq(sketch.part, Vector2(0.6, 0.9), 0.01, "only that part")
	var got: PackedFloat64Array = _check_applied(sketch)
	if got.size() == SOURCE_KEYS.size():
		for i: int in 2:
			assert_eq(got[i], SOURCE_KEYS[i], "before the part: exactly")
		for i: int in range(2, 5):
			assert_almost_eq(got[i], SOURCE_KEYS[i] + 0.2, 0.002, "after it: shifted by 0.2")


# --- helpers ---


func _animation() -> Animation:
	return _player.get_animation(&"bounce")


func _screen() -> PackedVector2Array:
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _path.points:
		screen.append(Vector2(p.x, p.y))
	return screen


func _sketch() -> DragimationSketchPerformance:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(_path.times, _screen()), sketch.failure().message)
	return sketch


# Draws over the path from sources[0] to sources[-1], reaching sources[i]
# at pen time pen[i], linearly between.
func _draw(sketch: DragimationSketchPerformance, sources: Array, pen: Array) -> void:
	var samples: int = ceili(pen[-1] * RATE)
	for e: int in samples + 1:
		var p: float = minf(pen[-1], e / RATE)
		var j: int = 0
		while j + 2 < pen.size() and p > pen[j + 1]:
			j += 1
		var s: float = lerpf(sources[j], sources[j + 1], (p - pen[j]) / (pen[j + 1] - pen[j]))
		var w: Vector3 = TargetTiming.world_at(_path, s)
		if e == 0:
			assert_true(sketch.begin(Vector2(w.x, w.y), PEN_START), sketch.failure().message)
		else:
			sketch.motion(Vector2(w.x, w.y), PEN_START + p)


# Applies a matched stroke (or checks its refusal leaves the keys); returns
# the key times after, every key once and in order.
func _check_applied(sketch: DragimationSketchPerformance) -> PackedFloat64Array:
	var animation: Animation = _animation()
	var map: DragimationTimeMap = sketch.finish(0.0, animation.length)
	if map == null:
		assert_ne(sketch.failure().message, "", "a refusal says why")
		assert_eq(Fixtures.times(animation, 0), SOURCE_KEYS, "refused: no key moved")
		return PackedFloat64Array()
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var got: PackedFloat64Array = Fixtures.times(animation, 0)
	assert_eq(got.size(), SOURCE_KEYS.size(), "no key lost or added")
	for i: int in range(1, got.size()):
		assert_gt(got[i], got[i - 1], "order kept at key %d" % i)
	return got


# A scrub controller over a 500 px bar showing the bounce's 2 s.
func _scrub_controller() -> RefCounted:
	var scrub: RefCounted = DragimationScrubController.new()
	scrub.set_target(_player, &"bounce")
	scrub.set_path(_path.times, _screen(), _animation().length)
	scrub.bar = Rect2(0, 0, 500, 20)
	scrub.finished.connect(func(map: DragimationTimeMap) -> void: _maps.append(map))
	scrub.refused.connect(func(text: String) -> void: _said.append(text))
	scrub.said.connect(func(text: String, _error: bool) -> void: _said.append(text))
	return scrub


static func _button(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


static func _motion(at: Vector2) -> InputEventMouseMotion:
	var event: InputEventMouseMotion = InputEventMouseMotion.new()
	event.position = at
	return event


static func _shift(down: bool) -> InputEventKey:
	var event: InputEventKey = InputEventKey.new()
	event.keycode = KEY_SHIFT
	event.pressed = down
	event.shift_pressed = down
	return event
