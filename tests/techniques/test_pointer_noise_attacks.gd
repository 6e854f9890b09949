extends "res://tests/runner/test_case.gd"
## Hostile performances against the acted map kept within the pointer's
## noise (pointer_noise.gd): each drag or scrub is acted twice with the same
## events, once as the plugin keeps it and once with the map as acted (a
## performance whose keeping is bypassed), and the kept map must stay within
## the stated tolerance of the acted one at every tuple of either, keep its
## ends and holds exactly, and hold every held pose it reports.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const PointerNoise := preload("res://addons/dragimation/techniques/pointer_noise.gd")
const HandMotion := preload("res://tests/support/hand_motion.gd")
const RATE: float = 1000.0
const SECONDS: float = 2.0


## A drag whose map is kept as acted: the reference the kept map is
## measured against.
class AsActedDrag:
	extends DragimationDragPerformance

	## The noise the last map's events showed (ActedMap.noise).
	func noise() -> float:
		return _noise

	func _known(map: DragimationTimeMap) -> DragimationTimeMap:
		return map


## A scrub whose map is kept as acted.
class AsActedScrub:
	extends DragimationScrubPerformance

	## The noise the last map's events showed (ActedMap.noise).
	func noise() -> float:
		return _noise

	func _known(map: DragimationTimeMap) -> DragimationTimeMap:
		return map


func test_a_noisy_steady_drag_stays_within_its_tolerance() -> void:
	_check_drag({"jitter": 2.0})


func test_a_rest_mid_drag_stays_a_hold() -> void:
	_check_drag({"jitter": 2.0, "rest": Vector2(0.8, 1.2)})
	_check_drag({"jitter": 2.0, "rest": Vector2(0.8, 1.2), "quiet": true})


func test_a_shift_pause_mid_drag_keeps_its_held_pose() -> void:
	for options: Dictionary in [
		{"jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true},
		{"jitter": 2.0, "rest": Vector2(1.7, 2.0), "shift": true, "quiet": true},
		{"jitter": 0.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true},
	]:
		var pair: Array = _check_drag(options)
		if not pair.is_empty():
			assert_eq(pair[2].size(), 1, "one held pose: %s" % options)


func test_a_rest_at_the_start_and_at_the_end() -> void:
	_check_drag({"jitter": 2.0, "rest": Vector2(0.0, 0.3)})
	_check_drag({"jitter": 2.0, "rest": Vector2(1.7, 2.0)})
	_check_drag({"jitter": 2.0, "rest": Vector2(0.0, 0.3), "shift": true})
	_check_drag({"jitter": 2.0, "rest": Vector2(1.7, 2.0), "shift": true})


func test_acting_speed_half_and_double() -> void:
	_check_drag({"jitter": 2.0, "speed": 0.5})
	_check_drag({"jitter": 2.0, "speed": 2.0})


func test_ends_off_every_grid() -> void:
	_check_drag({"jitter": 2.0, "t0": 0.0, "t1": 0.7 + 1.0 / 3.0})
	_check_drag({"jitter": 2.0, "t0": 1.0 / 7.0, "t1": 1.0 / 7.0 + 0.7 + 1.0 / 3.0})


func test_ends_off_every_grid_with_a_fine_tolerance() -> void:
	for jitter: float in [0.3, 0.5, 1.0]:
		for speed: float in [0.5, 0.25]:
			_check_drag(
				{
					"jitter": jitter,
					"speed": speed,
					"t0": 1.0 / 7.0,
					"t1": 1.0 / 7.0 + 0.7 + 1.0 / 3.0
				}
			)


# A map whose ends are off the record's grid, simplified within a fine
# tolerance: the ends put back exactly must leave it within that tolerance.
func test_a_map_with_its_ends_put_back_stays_within_its_tolerance() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 3
	var bad: int = 0
	var failed: int = 0
	var used: int = 0
	for trial: int in 300:
		var n: int = rng.randi_range(3, 60)
		var source: PackedFloat64Array = PackedFloat64Array()
		var playback: PackedFloat64Array = PackedFloat64Array()
		var s0: float = rng.randf() * 0.01
		var step: float = rng.randf_range(2e-6, 3e-4)
		var pace: float = rng.randf_range(0.25, 4.0)
		for i: int in n:
			source.append(s0 + step * i + rng.randf() * step * 0.5)
			playback.append(pace * source[i] + rng.randf_range(-1e-5, 1e-5))
		for i: int in range(1, n):
			if not playback[i] > playback[i - 1]:
				playback[i] = playback[i - 1] + 1e-7
		var map: DragimationTimeMap = Fixtures.time_map(Array(source), Array(playback))
		if map.size() != source.size():
			continue
		used += 1
		var noise: float = rng.randf_range(1e-6, 5e-5)
		var within: float = PointerNoise.tolerance(map, noise)
		var kept: DragimationOutcome = PointerNoise.keep_known(map, noise)
		if not kept.is_ok():
			failed += 1
			if failed < 4:
				print("  FAILED ", kept.message, " ", source, " ", playback, " noise ", noise)
			continue
		var simple: DragimationTimeMap = kept.value
		var worst: float = 0.0
		for x: float in source + simple.get_source():
			worst = maxf(worst, absf(simple.playback_at(x) - map.playback_at(x)))
		if worst > within + 1e-12:
			bad += 1
			if bad < 4:
				print("  OUT ", worst, " > ", within, " ", source, " ", playback)
	assert_gt(used, 250, "maps made of 300")
	assert_eq(failed, 0, "keep_known failed")
	assert_eq(bad, 0, "out of tolerance")


func test_acted_inbetweens_stay_within_their_tolerance() -> void:
	for options: Dictionary in [
		{"jitter": 2.0, "ease": true},
		{"jitter": 2.0, "stops": 8},
		{"jitter": 2.0, "back": true},
	]:
		var pair: Array = _check_drag(options)
		if pair.is_empty():
			continue
		var kept: DragimationTimeMap = pair[0]
		var acted: DragimationTimeMap = pair[1]
		var apart: float = 0.0
		for frame: int in 601:
			var f: float = frame / 300.0
			apart = maxf(apart, absf(kept.source_at(f) - acted.source_at(f)))
		for tolerance: float in [0.0, 0.005, 0.02]:
			var counts: Array[int] = []
			for map: DragimationTimeMap in [kept, acted]:
				var a: Animation = _line()
				var planned: DragimationOutcome = TimingPass.plan(
					a,
					map,
					Fixtures.options({"inbetweens": tolerance, "inbetween_step": 1.0 / 300.0})
				)
				assert_eq(planned.error, OK, planned.message)
				if planned.error != OK:
					continue
				counts.append(planned.value.added.size())
				assert_true(TimingPass.apply(a, planned.value).is_ok(), "applied")
				var worst: float = 0.0
				for frame: int in 601:
					var f: float = frame / 300.0
					var shown: float = a.value_track_interpolate(0, f) / 10.0
					worst = maxf(worst, absf(shown - acted.source_at(f)))
				# Within the in-betweens' own tolerance of the map applied, and
				# that map within apart of the acted one.
				var bound: float = tolerance + (apart if map == kept else 0.0)
				if tolerance == 0.0:
					continue
				assert_true(
					worst <= bound + 2e-6,
					(
						"%s at %s: %s s of source from the acted timing, bound %s"
						% [options, tolerance, worst, bound]
					)
				)
			print(
				(
					"  %s in-betweens at %s: kept, acted %s; maps %s s apart in source"
					% [options, tolerance, counts, apart]
				)
			)


# Five keys, the pose 10 times the source time, linear.
func _line() -> Animation:
	var a: Animation = Animation.new()
	a.length = SECONDS
	a.step = 1.0 / 300.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Ball:x")
	for i: int in 5:
		a.track_insert_key(t, 0.5 * i, 5.0 * i)
	return a


func test_going_back_and_on_again() -> void:
	_check_drag({"jitter": 2.0, "back": true})
	_check_drag({"jitter": 0.0, "back": true})


# The noise is the pointer's: a hand that goes back along the path once, on
# purpose (re-acting a part within one drag), has the same pointer, so its
# map must be kept within about the same tolerance, not the 1 ms cap its
# going back reads as (the fit flattens it, and the flattened part counts
# as spread).
func test_going_back_once_is_not_read_as_the_pointers_noise() -> void:
	for jitter: float in [0.0, 2.0]:
		var forward: Array = _tolerances({"jitter": jitter})
		var back: Array = _tolerances({"jitter": jitter, "back": true})
		if forward.is_empty() or back.is_empty():
			continue
		assert_true(
			back[0] <= 2.0 * forward[0],
			(
				"jitter %s px: tolerance going back %s s against %s s going on"
				% [jitter, back[0], forward[0]]
			)
		)


# [the tolerance the drag options describe is kept within], or [].
func _tolerances(options: Dictionary) -> Array:
	var reference: AsActedDrag = AsActedDrag.new()
	var acted: DragimationTimeMap = _drag_with(reference, options)
	assert_not_null(acted, "%s: %s" % [options, reference.failure().message])
	if acted == null:
		return []
	return [PointerNoise.tolerance(acted, reference.noise())]


func test_a_drag_round_a_loop_across_its_seam() -> void:
	_check_drag({"jitter": 2.0, "loop": true})
	_check_drag({"jitter": 2.0, "loop": true, "rest": Vector2(0.8, 1.2), "quiet": true})
	_check_drag(
		{"jitter": 2.0, "loop": true, "rest": Vector2(0.9, 1.2), "quiet": true, "shift": true}
	)
	_check_drag({"jitter": 2.0, "loop": true, "speed": 2.0})
	_check_drag({"jitter": 0.0, "loop": true})


func test_very_few_events() -> void:
	for events: int in [1, 2, 3, 5]:
		_check_drag({"jitter": 2.0, "events": events})
		_check_drag({"jitter": 0.0, "events": events})


func test_a_clock_far_from_zero() -> void:
	_check_drag({"jitter": 2.0, "base": 1e9})
	_check_drag({"jitter": 2.0, "base": 1e12})


func test_events_not_finite_among_the_drag() -> void:
	for bad: Array in [
		[Vector2(NAN, NAN), null],
		[Vector2(INF, 200.0), null],
		[Vector2(300.0, 200.0), NAN],
		[Vector2(300.0, 200.0), INF],
		[Vector2(300.0, 200.0), -INF],
		[Vector2(1e300, -1e300), null],
		[Vector2(300.0, 200.0), 1e300],
	]:
		_check_drag({"jitter": 2.0, "bad": bad, "may_fail": true})


func test_a_hundred_thousand_events() -> void:
	var started: int = Time.get_ticks_msec()
	var pair: Array = _check_drag({"jitter": 2.0, "events": 100000, "ease": true})
	print("  100,000 events, both drags: %d ms" % (Time.get_ticks_msec() - started))
	assert_false(pair.is_empty(), "finished")


func test_a_hand_that_stands_still_in_parts() -> void:
	_check_drag({"jitter": 2.0, "stops": 8})


func test_a_noisy_scrub_stays_within_its_tolerance() -> void:
	_check_scrub({"jitter": 2.0})
	_check_scrub({"jitter": 2.0, "rest": Vector2(0.8, 1.2)})
	_check_scrub({"jitter": 2.0, "rest": Vector2(0.8, 1.2), "quiet": true})
	_check_scrub({"jitter": 0.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true})
	_check_scrub(
		{"jitter": 0.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true, "sub": true}
	)


# A pause with Shift held in a scrub by a hand that jitters (2 px) before
# it rests: the held pose the scrub reports must be a hold of its map, as
# acted and as kept (TimingPass refuses a held pose its map does not hold).
func test_a_jittering_scrubs_held_pose_is_a_hold_of_its_map() -> void:
	_check_scrub({"jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true})


func test_an_exact_pointer_keeps_its_map_tuple_for_tuple() -> void:
	for options: Dictionary in [
		{"jitter": 0.0},
		{"jitter": 0.0, "curve": true},
		{"jitter": 0.0, "curve": true, "subpixel": true},
		{"jitter": 0.0, "rest": Vector2(0.8, 1.2)},
		{"jitter": 0.0, "ease": true},
		{"jitter": 0.0, "vee": true},
		{"jitter": 0.0, "vee": true, "subpixel": true},
		{"jitter": 0.0, "vee": true, "ease": true, "subpixel": true},
		{"jitter": 0.0, "loop": true, "subpixel": true},
	]:
		var pair: Array = _check_drag(options)
		if pair.is_empty():
			continue
		var kept: DragimationTimeMap = pair[0]
		var acted: DragimationTimeMap = pair[1]
		assert_eq(kept.get_source(), acted.get_source(), "source tuple for tuple: %s" % options)
		assert_eq(kept.get_playback(), acted.get_playback(), "playback: %s" % options)


# Acts the drag options describe on the plugin's drag and on the as-acted
# one, checks the kept map against the acted one; [kept, acted, held poses]
# or [] when either failed.
func _check_drag(options: Dictionary) -> Array:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	var reference: AsActedDrag = AsActedDrag.new()
	var kept: DragimationTimeMap = _drag_with(drag, options)
	var acted: DragimationTimeMap = _drag_with(reference, options)
	if kept == null and acted == null and options.get("may_fail", false):
		# Refused as acted: the keeping refuses it alike.
		assert_eq(drag.failure().message, reference.failure().message, "%s" % options)
		return []
	assert_not_null(kept, "%s: %s" % [options, drag.failure().message])
	assert_not_null(acted, "%s: %s" % [options, reference.failure().message])
	if kept == null or acted == null:
		return []
	_compare(kept, acted, reference.noise(), options)
	var held: PackedFloat64Array = drag.get_held_poses()
	assert_eq(held, reference.get_held_poses(), "the same held poses: %s" % options)
	_check_holds(kept, acted, held, options)
	return [kept, acted, held]


func _check_scrub(options: Dictionary) -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	var reference: AsActedScrub = AsActedScrub.new()
	var kept: DragimationTimeMap = _scrub_with(scrub, options)
	var acted: DragimationTimeMap = _scrub_with(reference, options)
	assert_not_null(kept, "%s: %s" % [options, scrub.failure().message])
	assert_not_null(acted, "%s: %s" % [options, reference.failure().message])
	if kept == null or acted == null:
		return
	_compare(kept, acted, reference.noise(), options)
	var held: PackedFloat64Array = scrub.get_held_poses()
	assert_eq(held, reference.get_held_poses(), "the same held poses: %s" % options)
	_check_holds(kept, acted, held, options)


func _compare(
	kept: DragimationTimeMap, acted: DragimationTimeMap, noise: float, options: Dictionary
) -> void:
	var within: float = PointerNoise.tolerance(acted, noise)
	assert_true(within <= PointerNoise.MOST, "at most a millisecond: %s" % options)
	var ks: PackedFloat64Array = kept.get_source()
	var kp: PackedFloat64Array = kept.get_playback()
	var acted_source: PackedFloat64Array = acted.get_source()
	var ap: PackedFloat64Array = acted.get_playback()
	assert_eq(ks[0], acted_source[0], "first source: %s" % options)
	assert_eq(kp[0], ap[0], "first playback: %s" % options)
	assert_eq(ks[-1], acted_source[-1], "last source: %s" % options)
	assert_eq(kp[-1], ap[-1], "last playback: %s" % options)
	var worst: float = 0.0
	var where: float = 0.0
	for s: float in acted_source + ks:
		var d: float = absf(kept.playback_at(s) - acted.playback_at(s))
		if d > worst:
			worst = d
			where = s
	assert_true(
		worst <= within + 1e-9,
		(
			"%s: kept %d of %d tuples, farthest %s s at source %s, tolerance %s"
			% [options, kept.size(), acted.size(), worst, where, within]
		)
	)
	print(
		(
			"  %s: noise %s, tolerance %s, tuples %d -> %d, farthest %s"
			% [options, noise, within, acted.size(), kept.size(), worst]
		)
	)


# Every hold of the acted map (two tuples at one source time) is one of the
# kept map at the same source time; every held pose is a hold of both.
func _check_holds(
	kept: DragimationTimeMap,
	acted: DragimationTimeMap,
	held: PackedFloat64Array,
	options: Dictionary
) -> void:
	var kept_holds: PackedFloat64Array = _holds(kept)
	for s: float in _holds(acted):
		assert_true(kept_holds.has(s), "the hold at %s stays a hold: %s" % [s, options])
	for s: float in held:
		assert_eq(HeldPoses.hold_at(acted, s).size(), 2, "held as acted at %s: %s" % [s, options])
		var span: PackedFloat64Array = HeldPoses.hold_at(kept, s)
		assert_eq(span.size(), 2, "the held pose at %s is held: %s" % [s, options])
		if span.size() == 2:
			var as_acted: PackedFloat64Array = HeldPoses.hold_at(acted, s)
			assert_almost_eq(span[0], as_acted[0], PointerNoise.MOST, "held from: %s" % options)
			assert_almost_eq(span[1], as_acted[1], PointerNoise.MOST, "held to: %s" % options)


static func _holds(map: DragimationTimeMap) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var s: PackedFloat64Array = map.get_source()
	for i: int in range(1, s.size()):
		if s[i] == s[i - 1] and not out.has(s[i]):
			out.append(s[i])
	return out


func _drag_with(drag: DragimationDragPerformance, options: Dictionary) -> DragimationTimeMap:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	var t0: float = options.get("t0", 0.0)
	var t1: float = options.get("t1", SECONDS)
	for i: int in 401:
		times.append(t0 + (t1 - t0) * i / 400.0)
		points.append(HandMotion.at(i / 400.0, options))
	drag.acting_speed = options.get("speed", 1.0)
	var looped: bool = options.get("loop", false)
	if looped:
		drag.loop_length = t1 - t0
	if not drag.setup(times, points):
		return null
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 5
	var jitter: float = options.get("jitter", 0.0)
	var exact: bool = jitter == 0.0 and options.get("subpixel", false)
	var start: Vector2 = HandMotion.at(0.5 if looped else 0.0, options)
	var base: float = options.get("base", 0.0)
	var events: int = options.get("events", int(SECONDS * RATE))
	if not drag.begin(start, t0 + (0.5 * (t1 - t0) if looped else 0.0), base):
		return null
	var last: Vector2 = start
	var rest: Vector2 = options.get("rest", Vector2(-1.0, -1.0))
	for e: int in range(1, events + 1):
		var w: float = e * SECONDS / events
		if options.has("bad") and e % 97 == 0:
			var bad: Array = options.bad
			drag.motion(bad[0], base + (w if bad[1] == null else float(bad[1])))
		if options.get("shift", false) and is_equal_approx(w, rest.x + 0.05):
			drag.mark_shift(true, w)
		if options.get("shift", false) and is_equal_approx(w, rest.y - 0.05):
			drag.mark_shift(false, w)
		var u: float = HandMotion.progress(w, options, SECONDS)
		var at: Vector2 = HandMotion.at(0.5 + 0.95 * u if looped else u, options)
		if options.get("quiet", false) and w > rest.x and w < rest.y:
			continue
		if jitter > 0.0:
			at += Vector2(rng.randf_range(-jitter, jitter), rng.randf_range(-jitter, jitter))
		if not exact:
			at = at.round()
		if at != last:
			last = at
			drag.motion(at, base + w)
	return drag.finish(t0, t1)


func _scrub_with(scrub: DragimationScrubPerformance, options: Dictionary) -> DragimationTimeMap:
	if not scrub.setup(100.0, 500.0, 0.0, SECONDS):
		return null
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 7
	var jitter: float = options.get("jitter", 0.0)
	if not scrub.begin(100.0, 0.0):
		return null
	var last: float = 100.0
	var rest: Vector2 = options.get("rest", Vector2(-1.0, -1.0))
	for e: int in range(1, int(SECONDS * RATE) + 1):
		var w: float = e / RATE
		if options.get("shift", false) and is_equal_approx(w, rest.x + 0.05):
			scrub.mark_shift(true, w)
		if options.get("shift", false) and is_equal_approx(w, rest.y - 0.05):
			scrub.mark_shift(false, w)
		var x: float = 100.0 + 400.0 * HandMotion.progress(w, options, SECONDS)
		if options.get("quiet", false) and w > rest.x and w < rest.y:
			continue
		if jitter > 0.0:
			x += rng.randf_range(-jitter, jitter)
		if not options.get("sub", false):
			x = roundf(x)
		if x != last:
			last = x
			scrub.motion(x, w)
	return scrub.finish()
