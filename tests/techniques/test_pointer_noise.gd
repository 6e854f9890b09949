extends "res://tests/runner/test_case.gd"
## An acted map is kept within what the pointer's noise lets it be known by
## (pointer_noise.gd): a noisy pointer's map keeps only the bends that noise
## lets it know, within half of it and never more than a millisecond; an
## exact pointer's map is kept as acted; the clip's ends stay exact; a hand's
## map is of about one size through a mouse at any rate (acted_map.gd reads
## a noisy pointer at the hand's rate).

const Fixtures := preload("res://tests/support/fixtures.gd")
const PointerNoise := preload("res://addons/dragimation/techniques/pointer_noise.gd")
const RATE: float = 1000.0
const SECONDS: float = 2.0


func test_a_noisy_pointer_keeps_only_the_bends_its_noise_knows() -> void:
	var noisy: DragimationTimeMap = _dragged(2.0, 5)
	var exact: DragimationTimeMap = _dragged(0.0, 5)
	assert_not_null(noisy, "the noisy drag finishes")
	assert_not_null(exact, "the exact drag finishes")
	if noisy == null or exact == null:
		return
	# A map that kept a bend for most events of the 2000 (three in four, as
	# fitted) would be the pointer's noise at its rate.
	assert_lt(noisy.size(), int(SECONDS * RATE) / 3, "tuples of 2000 events")
	# Along a straight path at a steady pace the timing stays the hand's.
	for s: float in [0.25, 0.5, 1.0, 1.5, 1.75]:
		assert_almost_eq(noisy.playback_at(s), exact.playback_at(s), 0.01, "at %s s" % s)


# The same hand (easing in and out along the path, a tremor of 1 px
# correlated over 50 ms, 0.5 px of jitter, whole pixels) acted with a mouse
# at 1000 and at 120 Hz: the map knows the hand's timing, not the pointer's
# rate, so the faster mouse's map is not much longer; and it keeps the timing.
func test_the_same_hand_at_1000_and_120_hz_gives_maps_of_about_one_size() -> void:
	for seed: int in [3, 4, 5]:
		var fast: DragimationTimeMap = _by_hand(1000.0, seed)
		var slow: DragimationTimeMap = _by_hand(120.0, seed)
		assert_not_null(fast, "the 1000 Hz drag finishes")
		assert_not_null(slow, "the 120 Hz drag finishes")
		if fast == null or slow == null:
			return
		assert_true(
			fast.size() <= 1.2 * slow.size(),
			"seed %d: %d tuples at 1000 Hz, %d at 120 Hz" % [seed, fast.size(), slow.size()]
		)
		# Where the hand was along the path when: within a 30 fps frame.
		for u: float in [0.1, 0.25, 0.5, 0.75, 0.9]:
			var s: float = SECONDS * (u - sin(TAU * u) / TAU)
			assert_almost_eq(
				fast.playback_at(s), SECONDS * u, 1.0 / 30.0, "seed %d at %s" % [seed, u]
			)


func test_a_map_is_kept_within_its_tolerance_with_its_ends_exact() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 11
	var source: PackedFloat64Array = PackedFloat64Array()
	var playback: PackedFloat64Array = PackedFloat64Array()
	var n: int = 2000
	var end: float = 0.7 + 1.0 / 3.0
	for i: int in n:
		source.append(end * i / (n - 1))
		# Twice as slow, with 0.4 ms of wobble from one tuple to the next.
		playback.append(2.0 * source[i] + rng.randf_range(-0.0004, 0.0004))
	playback[0] = 0.0
	var map: DragimationTimeMap = _map(source, playback)
	var noise: float = 0.0006
	var within: float = PointerNoise.tolerance(map, noise)
	assert_almost_eq(within, PointerNoise.SHARE * noise * (playback[-1] / end), 1e-9, "tolerance")
	var kept: DragimationOutcome = PointerNoise.keep_known(map, noise)
	assert_true(kept.is_ok(), kept.message)
	if not kept.is_ok():
		return
	var simple: DragimationTimeMap = kept.value
	assert_lt(simple.size(), n / 4, "tuples kept of %d" % n)
	assert_eq(simple.get_source()[0], source[0], "first source")
	assert_eq(simple.get_playback()[0], playback[0], "first playback")
	assert_eq(simple.get_source()[-1], source[-1], "last source, off every grid")
	assert_eq(simple.get_playback()[-1], playback[-1], "last playback")
	var worst: float = 0.0
	for i: int in n:
		worst = maxf(worst, absf(simple.playback_at(source[i]) - playback[i]))
	assert_lt(worst, within + 1e-9, "farthest from the map, s")


func test_the_tolerance_is_at_most_a_millisecond() -> void:
	var map: DragimationTimeMap = _map(
		PackedFloat64Array([0.0, 0.5, 1.0]), PackedFloat64Array([0.0, 1.0, 2.0])
	)
	assert_eq(PointerNoise.tolerance(map, 0.5), PointerNoise.MOST, "a very noisy pointer")
	assert_eq(PointerNoise.tolerance(map, 0.0), 0.0, "an exact pointer")
	assert_eq(PointerNoise.tolerance(map, NAN), 0.0, "no noise known")


func test_an_exact_pointer_keeps_its_map_as_acted() -> void:
	var map: DragimationTimeMap = _map(
		PackedFloat64Array([0.0, 0.1, 0.2, 0.3, 1.0]),
		PackedFloat64Array([0.0, 0.1001, 0.2003, 0.3, 1.0])
	)
	var kept: DragimationOutcome = PointerNoise.keep_known(map, 0.0)
	assert_true(kept.is_ok(), kept.message)
	assert_true(kept.value == map, "the same map, every tuple")
	var values: PackedFloat64Array = PackedFloat64Array([0.0, 0.2, 0.1])
	assert_eq(PointerNoise.spread(values, values), 0.0, "no spread from itself")
	# Fewer than a run: the root mean square of them all.
	assert_almost_eq(
		PointerNoise.spread(values, PackedFloat64Array([0.0, 0.15, 0.15])),
		sqrt(2.0 * 0.05 * 0.05 / 3.0),
		1e-12,
		"root mean square"
	)
	# Three runs, each 1 ms off but one far off (a hand that went back): the
	# median run.
	var strayed: PackedFloat64Array = PackedFloat64Array()
	var fit: PackedFloat64Array = PackedFloat64Array()
	for i: int in 3 * PointerNoise.BLOCK:
		fit.append(0.01 * i)
		var off: float = 0.001 if i % 2 == 0 else -0.001
		if i >= PointerNoise.BLOCK and i < 2 * PointerNoise.BLOCK:
			off = 0.2
		strayed.append(0.01 * i + off)
	assert_almost_eq(PointerNoise.spread(strayed, fit), 0.001, 1e-12, "a run far off moves none")
	assert_eq(PointerNoise.spread(PackedFloat64Array(), PackedFloat64Array()), 0.0, "none")


# A drag along a straight 400 px path over SECONDS of source at a steady
# pace, RATE events a second, each off by up to jitter px and rounded to
# whole pixels when jitter is not 0 (seed: its noise).
func _dragged(jitter: float, seed: int) -> DragimationTimeMap:
	var drag: DragimationDragPerformance = _straight_drag()
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = seed
	var last: Vector2 = Vector2(100.0, 200.0)
	for e: int in range(1, int(SECONDS * RATE) + 1):
		var at: Vector2 = Vector2(100.0 + 400.0 * e / (SECONDS * RATE), 200.0)
		if jitter > 0.0:
			at = (at + Vector2(rng.randf_range(-jitter, jitter), 0.0)).round()
		if at != last:
			last = at
			drag.motion(at, e / RATE)
	return drag.finish(0.0, SECONDS)


# A hand easing in and out along a straight 400 px path over SECONDS, with
# a tremor of 1 px correlated over 50 ms and 0.5 px of jitter, through a
# mouse at rate events a second that reports whole pixels and nothing until
# it moved one (seed: the hand's noise).
func _by_hand(rate: float, seed: int) -> DragimationTimeMap:
	var drag: DragimationDragPerformance = _straight_drag()
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = seed
	var keep: float = exp(-1.0 / (rate * 0.05))
	var tremor: Vector2 = Vector2.ZERO
	var last: Vector2 = Vector2(100.0, 200.0)
	var events: int = int(SECONDS * rate)
	for e: int in range(1, events + 1):
		var u: float = float(e) / events
		var along: float = u - sin(TAU * u) / TAU
		var shake: Vector2 = Vector2(rng.randfn(0.0, 1.0), rng.randfn(0.0, 1.0))
		tremor = tremor * keep + shake * sqrt(1.0 - keep * keep)
		var jitter: Vector2 = Vector2(rng.randfn(0.0, 0.5), rng.randfn(0.0, 0.5))
		var at: Vector2 = (Vector2(100.0 + 400.0 * along, 200.0) + tremor + jitter).round()
		if at != last:
			last = at
			drag.motion(at, u * SECONDS)
	return drag.finish(0.0, SECONDS)


# A drag begun at the start of a straight 400 px path from (100, 200) to
# the right over SECONDS of source.
func _straight_drag() -> DragimationDragPerformance:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 401:
		times.append(SECONDS * i / 400.0)
		points.append(Vector2(100.0 + i, 200.0))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	assert_true(drag.setup(times, points), "the path is set up")
	drag.begin(points[0], 0.0, 0.0)
	return drag


func _map(source: PackedFloat64Array, playback: PackedFloat64Array) -> DragimationTimeMap:
	var map: DragimationTimeMap = Fixtures.time_map(Array(source), Array(playback))
	assert_eq(map.size(), source.size(), map.get_error_message())
	return map
