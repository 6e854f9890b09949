extends "res://tests/runner/test_case.gd"
## Acting across a looping clip's seam: a walk cycle's
## foot path, closed, acted by scripted pointers through the drag and scrub
## controllers from mid-way over the seam; every key retimed once, in order,
## within a quarter frame of the scripted pace; a clip that does not loop
## stops at its end as before.

const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const LoopSeam := preload("res://addons/dragimation/techniques/loop_seam.gd")
const LENGTH: float = 1.2
const SPAN: float = 0.2
## The foot's keys, one every SPAN: on the ground, then the swing back.
const KEYS: Array[Vector2] = [
	Vector2(100, 400),
	Vector2(220, 400),
	Vector2(340, 400),
	Vector2(380, 330),
	Vector2(240, 280),
	Vector2(120, 320),
]
## How long the performer takes over each span of the loop (span j runs
## from key j to key j + 1, the last back to key 0 over the seam).
const ACTED: Array[float] = [0.3, 0.15, 0.25, 0.12, 0.3, 0.18]
const FRAME: float = 1.0 / 30.0
const EVENT_RATE: float = 1000.0
const BAR_PIXELS_PER_SECOND: float = 200.0
const T0: float = 10.0

var _player: AnimationPlayer
var _maps: Array[DragimationTimeMap] = []
var _said: PackedStringArray = PackedStringArray()


func before_each() -> void:
	var root: Node2D = Node2D.new()
	var foot: Node2D = Node2D.new()
	foot.name = "Foot"
	root.add_child(foot)
	_player = AnimationPlayer.new()
	_player.name = "Player"
	root.add_child(_player)
	var animation: Animation = Animation.new()
	animation.length = LENGTH
	animation.loop_mode = Animation.LOOP_LINEAR
	var track: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(track, "Foot:position")
	animation.track_set_interpolation_type(track, Animation.INTERPOLATION_LINEAR)
	for i: int in KEYS.size():
		animation.track_insert_key(track, SPAN * i, KEYS[i])
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"walk", animation)
	_player.add_animation_library(&"", library)
	add_child_autofree(root)
	_player.assigned_animation = &"walk"
	_player.seek(0.0, true)
	_maps.clear()
	_said = PackedStringArray()


func test_the_walk_path_closes_at_the_seam() -> void:
	var sampled: DragimationSampledPath = _sampled()
	assert_eq(sampled.points[0], sampled.points[sampled.points.size() - 1], "closed")
	assert_almost_eq(_at(1.1), KEYS[5].lerp(KEYS[0], 0.5), 1e-3, "the loop's last span")


func test_a_drag_from_mid_way_across_the_seam_retimes_every_key_once() -> void:
	# From key 3 (0.6 s) round through the seam to 0.3 s: 0.3 .. 0.6 not acted.
	var map: DragimationTimeMap = _drag(0.6, 0.3 + LENGTH)
	assert_not_null(map, ",".join(_said))
	if map == null:
		return
	_check_keys(map, 0.6, 0.3, 1.0)
	var animation: Animation = _player.get_animation(&"walk")
	assert_almost_eq(animation.length, _expected_length(0.6, 0.3), FRAME / 4.0)


func test_keep_the_loop_length_scales_a_wrapped_drag_to_the_loop() -> void:
	var map: DragimationTimeMap = _drag(0.6, 0.3 + LENGTH, false)
	assert_not_null(map, ",".join(_said))
	if map == null:
		return
	var kept: DragimationOutcome = TimeMapOps.keep_length(map, LENGTH)
	assert_eq(kept.error, OK, kept.message)
	var factor: float = LENGTH / _expected_length(0.6, 0.3)
	_retime(kept.value)
	_check_keys(kept.value, 0.6, 0.3, factor, true)
	assert_almost_eq(_player.get_animation(&"walk").length, LENGTH, 1e-6, "the length kept")


func test_a_shaking_hand_across_the_seam_loses_and_doubles_no_key() -> void:
	# 2 px of jitter at a 120 Hz mouse, seeded: the fit may pull events back
	# and forth around the seam, but the map crosses it once (measured: keys
	# within 0.1 frame).
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 15
	var drag: RefCounted = _controller(DragimationDragController.new())
	assert_true(drag.pointer_event(_button(_at(0.6), true), T0))
	var end: float = _wall(0.6, 0.3 + LENGTH)
	var w: float = T0
	while w < end:
		w = minf(end, w + 1.0 / 120.0)
		var shake: Vector2 = Vector2(rng.randf_range(-2.0, 2.0), rng.randf_range(-2.0, 2.0))
		drag.pointer_event(_motion(_at(_unrolled_at(0.6, w)) + shake), w)
	drag.pointer_event(_button(_at(0.3 + LENGTH), false), end)
	var map: DragimationTimeMap = _ended(true)
	assert_not_null(map, ",".join(_said))
	if map == null:
		return
	var got: PackedFloat64Array = _key_times(_player.get_animation(&"walk"))
	assert_eq(got.size(), KEYS.size(), "every key once")
	for i: int in range(1, got.size()):
		assert_gt(got[i], got[i - 1], "order kept at key %d" % i)
	for i: int in got.size():
		assert_almost_eq(got[i], _expected(SPAN * i, 0.6, 0.3), FRAME / 4.0, "key %d" % i)


func test_a_scrub_past_the_bar_end_goes_on_from_the_start() -> void:
	var map: DragimationTimeMap = _scrub(0.6, 0.3 + LENGTH)
	assert_not_null(map, ",".join(_said))
	if map == null:
		return
	_check_keys(map, 0.6, 0.3, 1.0)


func test_a_whole_round_and_more_stays_at_where_it_started() -> void:
	# Round once from 0.6 and 0.1 s further: past the start it holds there.
	var map: DragimationTimeMap = _drag(0.6, 0.7 + LENGTH)
	assert_not_null(map, ",".join(_said))
	if map == null:
		return
	assert_eq(map.get_source()[map.size() - 1], LENGTH, "the map covers the loop")
	# Every key acted: those up to 0.6 after the seam, the rest before it,
	# after a hold at 0.6 for the 0.1 s gone past it.
	_check_keys(map, 0.6, 0.7, 1.0)


# Hostile: a drag that goes round twice. Past once round it holds where it
# started, so every key is still retimed once, in order, the map ends at
# the loop's end, and the stretch before the start lasts as acted.
func test_a_drag_going_round_twice_retimes_every_key_once() -> void:
	var map: DragimationTimeMap = _drag(0.6, 0.6 + 2.0 * LENGTH - 0.05)
	assert_not_null(map, ",".join(_said))
	if map == null:
		return
	assert_eq(map.get_source()[0], 0.0, "the map covers the loop")
	assert_eq(map.get_source()[map.size() - 1], LENGTH)
	var got: PackedFloat64Array = _key_times(_player.get_animation(&"walk"))
	assert_eq(got.size(), KEYS.size(), "every key once")
	for i: int in range(1, got.size()):
		assert_gt(got[i], got[i - 1], "order kept at key %d" % i)
	# Keys 0..2 (0 .. 0.4 s) were acted after the seam, as the first round
	# took them. (The press at key 3's corner starts a hair before 0.6 s on
	# the projector's smoothed path, so key 3 is the first key acted, before
	# the seam: it plays after the hold.)
	for i: int in 3:
		assert_almost_eq(got[i], _expected(SPAN * i, 0.6, 0.6), FRAME / 4.0, "key %d" % i)
	assert_gt(got[3] - got[2], LENGTH, "key 3 after the second round's hold")


func test_the_scene_shows_the_time_round_the_loop() -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.loop_length = LENGTH
	assert_true(scrub.setup(0.0, 240.0, 0.0, LENGTH), scrub.failure().message)
	assert_true(scrub.begin(120.0, T0), scrub.failure().message)
	assert_almost_eq(scrub.get_source_time(), 0.6, 1e-9)
	assert_almost_eq(scrub.motion(200.0, T0 + 0.1), 1.0, 1e-9)
	assert_almost_eq(scrub.motion(260.0, T0 + 0.2), 0.1, 1e-9, "past the bar's end: round")
	assert_almost_eq(scrub.motion(250.0, T0 + 0.3), 0.1, 1e-9, "still forward only")
	assert_almost_eq(scrub.motion(400.0, T0 + 0.4), 0.6, 1e-9, "once round: where it started")
	scrub.cancel()


func test_a_clip_that_does_not_loop_stops_at_its_end() -> void:
	_check_stops_at_its_end(Animation.LOOP_NONE)


# A ping-pong clip plays back from its end, not on from its start: the
# path does not go on across the end, so a drag or scrub stops there.
func test_a_ping_pong_clip_stops_at_its_end() -> void:
	_check_stops_at_its_end(Animation.LOOP_PINGPONG)


func _check_stops_at_its_end(mode: Animation.LoopMode) -> void:
	var animation: Animation = _player.get_animation(&"walk")
	animation.loop_mode = mode
	var before: PackedFloat64Array = _key_times(animation)
	for technique: String in ["drag", "scrub"]:
		var map: DragimationTimeMap = (
			_drag(0.6, 0.3 + LENGTH) if technique == "drag" else _scrub(0.6, 0.3 + LENGTH)
		)
		assert_not_null(map, technique)
		if map == null:
			continue
		var got: PackedFloat64Array = _key_times(animation)
		assert_eq(got.size(), before.size(), technique + ": no key lost or added")
		for i: int in 3:
			assert_eq(
				got[i], before[i], "%s: key %d before the start stays exactly" % [technique, i]
			)
		assert_true(map.get_source()[0] == 0.0, technique)
		for i: int in range(1, got.size()):
			assert_gt(got[i], got[i - 1], "%s: order kept at key %d" % [technique, i])
		# Back as authored for the next technique.
		for i: int in before.size():
			animation.track_set_key_time(0, i, before[i])
		animation.length = LENGTH


func test_unroll_and_wrap() -> void:
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 0.5, 1.0])
	var closed: PackedVector2Array = PackedVector2Array(
		[Vector2(0, 0), Vector2(5, 0), Vector2(0, 0)]
	)
	var unrolled: Array = LoopSeam.unroll(times, closed, 1.0)
	assert_eq(unrolled[0], PackedFloat64Array([0.0, 0.5, 1.0, 1.5, 2.0]), "one sample at the seam")
	assert_eq((unrolled[1] as PackedVector2Array).size(), 5)
	var open: PackedVector2Array = PackedVector2Array([Vector2(0, 0), Vector2(5, 0), Vector2(9, 0)])
	unrolled = LoopSeam.unroll(times, open, 1.0)
	assert_eq(unrolled[0], PackedFloat64Array([0.0, 0.5, 1.0, 1.0, 1.5, 2.0]), "the jump: no time")
	assert_eq(LoopSeam.unroll(times, closed, 2.0), [], "a path that does not cover the loop")
	assert_eq(LoopSeam.unroll(PackedFloat64Array([0.0]), closed, 1.0), [])
	assert_eq(LoopSeam.on_loop(1.0, 1.0), 1.0, "the end stays the end")
	assert_eq(LoopSeam.on_loop(1.25, 1.0), 0.25)
	assert_eq(LoopSeam.on_loop(1.25, 0.0), 1.25, "not a loop")
	var bad: DragimationOutcome = LoopSeam.finish(
		PackedFloat64Array(), PackedFloat64Array(), 1.0, 1.0
	)
	assert_ne(bad.error, OK)


func test_a_looping_drag_refuses_a_path_that_is_not_the_loop() -> void:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.loop_length = 2.0
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 1.0])
	var points: PackedVector2Array = PackedVector2Array([Vector2(0, 0), Vector2(50, 0)])
	assert_false(drag.setup(times, points))
	assert_has(drag.failure().message, "from 0 to its length")
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.loop_length = 2.0
	assert_false(scrub.setup(0.0, 100.0, 0.0, 1.0))
	assert_has(scrub.failure().message, "whole loop")


# --- the scripted performer ---


# Drags from source start round to the unrolled source stop at the scripted
# pace, through the controller, and retimes the walk with the map (unless
# not retime). Returns the map (null when none came).
func _drag(start: float, stop: float, retime: bool = true) -> DragimationTimeMap:
	var drag: RefCounted = _controller(DragimationDragController.new())
	var press: Vector2 = _at(start)
	assert_true(drag.pointer_event(_button(press, true), T0), "the press on the path arms")
	_perform(drag, start, stop, func(u: float) -> InputEvent: return _motion(_at(u)))
	drag.pointer_event(_button(_at(stop), false), _wall(start, stop))
	return _ended(retime)


func _scrub(start: float, stop: float, retime: bool = true) -> DragimationTimeMap:
	var scrub: RefCounted = _controller(DragimationScrubController.new())
	scrub.bar = Rect2(0, 0, LENGTH * BAR_PIXELS_PER_SECOND, 20)
	var press: Vector2 = Vector2(start * BAR_PIXELS_PER_SECOND, 10)
	assert_true(scrub.pointer_event(_button(press, true), T0), "the press on the bar starts")
	_perform(
		scrub,
		start,
		stop,
		func(u: float) -> InputEvent: return _motion(Vector2(u * BAR_PIXELS_PER_SECOND, 10))
	)
	scrub.pointer_event(_button(Vector2(stop * BAR_PIXELS_PER_SECOND, 10), false), 99.0)
	return _ended(retime)


func _perform(controller: RefCounted, start: float, stop: float, event_at: Callable) -> void:
	var end: float = _wall(start, stop)
	var e: int = 1
	while T0 + e / EVENT_RATE < end:
		var w: float = T0 + e / EVENT_RATE
		controller.pointer_event(event_at.call(_unrolled_at(start, w)), w)
		e += 1
	controller.pointer_event(event_at.call(stop), end)


func _ended(retime: bool) -> DragimationTimeMap:
	if _maps.size() != 1:
		return null
	if retime:
		_retime(_maps[0])
	return _maps[0]


func _retime(map: DragimationTimeMap) -> void:
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		_player.get_animation(&"walk"), map
	)
	assert_true(result.is_ok(), result.message)


# Every key of the walk where the scripted pace puts it (times factor), and
# the map agrees; the keys keep their count and order. retimed: the walk was
# retimed with map.
func _check_keys(
	map: DragimationTimeMap, start: float, stop: float, factor: float, retimed: bool = true
) -> void:
	var got: PackedFloat64Array = _key_times(_player.get_animation(&"walk"))
	assert_eq(got.size(), KEYS.size(), "every key once: none lost or added")
	for i: int in KEYS.size():
		var want: float = _expected(SPAN * i, start, stop) * factor
		assert_almost_eq(map.playback_at(SPAN * i), want, FRAME / 4.0, "map at key %d" % i)
		if retimed and i < got.size():
			assert_almost_eq(got[i], want, FRAME / 4.0, "key %d" % i)
		if i > 0 and i < got.size():
			assert_gt(got[i], got[i - 1], "order kept at key %d" % i)


# Where the scripted performance puts source k on the loop: acted from start
# over the seam to stop, a time on the loop (stop < start: the stretch
# between, not acted, keeps its duration; stop >= start: round and past the
# start, which holds there for the rest). See TimeMapOps.wrap_seam.
func _expected(k: float, start: float, stop: float) -> float:
	var crossed: float = _wall(start, LENGTH)
	var resumed: float = _wall(start, stop + LENGTH) - crossed
	if k <= minf(start, stop):
		return _wall(start, k + LENGTH) - crossed
	if k < start:
		return resumed + (k - stop)
	return resumed + maxf(0.0, start - stop) + _wall(start, k) - T0


func _expected_length(start: float, stop: float) -> float:
	return _expected(LENGTH, start, stop)


# The wall-clock time at which the performer, starting at source start at
# T0, reaches unrolled source u (u >= start).
func _wall(start: float, u: float) -> float:
	return T0 + _acted_until(u) - _acted_until(start)


# How long the performer takes from unrolled source 0 to u (span m of the
# unrolled loop takes ACTED[m mod the key count]).
func _acted_until(u: float) -> float:
	var m: int = clampi(int(floorf(u / SPAN)), 0, 4 * KEYS.size())
	var total: float = 0.0
	for i: int in m:
		total += ACTED[i % KEYS.size()]
	return total + (u - SPAN * m) / SPAN * ACTED[m % KEYS.size()]


# The unrolled source the performer shows at wall-clock w.
func _unrolled_at(start: float, w: float) -> float:
	var lo: float = start
	var hi: float = start + 2.0 * LENGTH
	for i: int in 60:
		var mid: float = 0.5 * (lo + hi)
		if _wall(start, mid) < w:
			lo = mid
		else:
			hi = mid
	return 0.5 * (lo + hi)


# Where the foot is at (unrolled) source time u.
func _at(u: float) -> Vector2:
	var s: float = fposmod(u, LENGTH)
	var j: int = mini(int(floorf(s / SPAN)), KEYS.size() - 1)
	return KEYS[j].lerp(KEYS[(j + 1) % KEYS.size()], (s - SPAN * j) / SPAN)


func _sampled() -> DragimationSampledPath:
	var foot: Node = _player.get_parent().get_node("Foot")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"walk", foot)
	assert_true(sampled.is_ok(), sampled.message)
	return sampled


func _controller(controller: RefCounted) -> RefCounted:
	var sampled: DragimationSampledPath = _sampled()
	controller.set_target(_player, &"walk")
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in sampled.points:
		screen.append(Vector2(p.x, p.y))
	controller.set_path(sampled.times, screen, LENGTH)
	controller.finished.connect(func(map: DragimationTimeMap) -> void: _maps.append(map))
	controller.refused.connect(func(text: String) -> void: _said.append(text))
	controller.said.connect(func(text: String, _error: bool) -> void: _said.append(text))
	_maps.clear()
	return controller


static func _key_times(animation: Animation) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for i: int in animation.track_get_key_count(0):
		out.append(animation.track_get_key_time(0, i))
	return out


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
