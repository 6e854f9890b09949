extends "res://tests/runner/test_case.gd"
## Time map operations of a kept timing: composing, keeping a loop's length,
## acting across a loop's seam, moving a beat; bad input refused.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")


func test_compose_is_one_map_after_the_other() -> void:
	var first: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var then: DragimationTimeMap = Fixtures.time_map([0.0, 0.5, 2.9], [0.0, 1.5, 2.0])
	var result: DragimationOutcome = TimeMapOps.compose(first, then)
	assert_eq(result.error, OK, result.message)
	var both: DragimationTimeMap = result.value
	for i: int in 61:
		var s: float = 0.05 * i
		var expected: float = then.playback_at(first.playback_at(s))
		assert_almost_eq(both.playback_at(s), expected, 1e-12, "source %s" % s)


func test_compose_keeps_holds_of_either_map() -> void:
	# first holds source 1 from 1.0 to 1.5; then holds its source 2 from 2 to 3.
	var first: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 1.5, 2.5])
	var then: DragimationTimeMap = Fixtures.time_map([0.0, 2.0, 2.0, 3.0], [0.0, 2.0, 3.0, 4.0])
	var result: DragimationOutcome = TimeMapOps.compose(first, then)
	assert_eq(result.error, OK, result.message)
	var both: DragimationTimeMap = result.value
	assert_eq(both.playback_at(1.0), 1.0, "first's hold starts where it arrived")
	assert_almost_eq(both.source_at(1.25), 1.0, 1e-12, "first's hold is still a hold")
	# then's hold at its source 2 = first's playback 2 = first's source 1.5.
	assert_almost_eq(both.playback_at(1.5), 2.0, 1e-12)
	assert_almost_eq(both.source_at(2.5), 1.5, 1e-12, "then's hold is still a hold")
	assert_almost_eq(both.playback_at(2.0), 3.5, 1e-12)


func test_compose_with_identity() -> void:
	var acted: DragimationTimeMap = Fixtures.time_map([0.0, 0.3, 1.7, 2.0], [0.0, 0.1, 1.9, 2.2])
	var identity: DragimationTimeMap = Fixtures.time_map([0.0, 2.0], [0.0, 2.0])
	var after_identity: DragimationOutcome = TimeMapOps.compose(identity, acted)
	assert_eq(after_identity.error, OK, after_identity.message)
	assert_eq(
		(after_identity.value as DragimationTimeMap).get_source(), acted.get_source(), "bit exact"
	)
	assert_eq((after_identity.value as DragimationTimeMap).get_playback(), acted.get_playback())
	# The identity's break at 2.0 lands inside a stretch of acted: one more
	# tuple on the same line, so equal up to rounding.
	var then_identity: DragimationOutcome = TimeMapOps.compose(acted, identity)
	assert_eq(then_identity.error, OK, then_identity.message)
	for s: float in [0.0, 0.3, 0.31, 1.0, 1.7, 1.99, 2.0]:
		assert_almost_eq(
			(then_identity.value as DragimationTimeMap).playback_at(s), acted.playback_at(s), 1e-12
		)


func test_re_acting_a_part_replaces_only_that_range() -> void:
	# The kept timing, then a performance over current time [1, 2] only,
	# finalized as the performances do: before it stays, after it shifts.
	var kept: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 4.0], [0.0, 0.5, 2.5, 4.0])
	var part: DragimationTimeMap = DragimationTimeMap.new()
	for tuple: Array in [[1.0, 10.0], [1.5, 10.2], [2.0, 10.3], [3.0, 11.5]]:
		assert_eq(part.add(tuple[0], tuple[1]), OK)
	assert_eq(part.finalize(0.0, 4.0, 1.0), OK, part.get_error_message())
	var result: DragimationOutcome = TimeMapOps.compose(kept, part)
	assert_eq(result.error, OK, result.message)
	var both: DragimationTimeMap = result.value
	for s: float in [0.0, 0.25, 0.5, 1.0]:
		# Original times whose key plays before current time 1 keep it exactly.
		assert_eq(both.playback_at(s), kept.playback_at(s), "before the range at %s" % s)
	var change: float = part.playback_at(3.0) - 3.0
	assert_almost_eq(change, -0.5, 1e-12)
	for s: float in [3.5, 4.0]:
		assert_almost_eq(
			both.playback_at(s), kept.playback_at(s) + change, 1e-12, "after the range at %s" % s
		)
	# Original 1.5 plays at current 1.5, which the new performance reached at 1.2.
	assert_almost_eq(both.playback_at(1.5), 1.2, 1e-12, "inside: the new acting")


func test_keep_length_scales_playback() -> void:
	var acted: DragimationTimeMap = Fixtures.time_map([0.0, 0.5, 2.0], [0.0, 1.0, 3.0])
	var result: DragimationOutcome = TimeMapOps.keep_length(acted, 2.0)
	assert_eq(result.error, OK, result.message)
	var kept: DragimationTimeMap = result.value
	assert_eq(kept.playback_at(2.0), 2.0, "the loop keeps its length")
	assert_almost_eq(kept.playback_at(0.5), 1.0 * 2.0 / 3.0, 1e-12, "the rest in proportion")
	var identity: DragimationTimeMap = Fixtures.time_map([0.0, 2.0], [0.0, 2.0])
	var same: DragimationOutcome = TimeMapOps.keep_length(identity, 2.0)
	assert_eq((same.value as DragimationTimeMap).get_playback(), identity.get_playback())


func test_keep_length_refuses_bad_input() -> void:
	var acted: DragimationTimeMap = Fixtures.time_map([0.0, 2.0], [0.0, 3.0])
	for length: float in [0.0, -1.0, NAN, INF]:
		assert_ne(TimeMapOps.keep_length(acted, length).error, OK, "length %s" % length)
	var late: DragimationTimeMap = Fixtures.time_map([0.0, 2.0], [0.5, 3.0])
	var refused: DragimationOutcome = TimeMapOps.keep_length(late, 2.0)
	assert_eq(refused.error, ERR_INVALID_DATA)
	assert_has(refused.message, "does not start at 0")
	assert_ne(TimeMapOps.keep_length(null, 2.0).error, OK)
	assert_ne(TimeMapOps.keep_length(DragimationTimeMap.new(), 2.0).error, OK)
	assert_ne(TimeMapOps.scale_playback(acted, 0.0).error, OK)
	assert_ne(TimeMapOps.scale_playback(acted, NAN).error, OK)


func test_wrap_across_the_seam() -> void:
	# A loop of 2 s acted from source 1.5 over the seam to source 0.5, at
	# wall-clock 10..12.
	var source: PackedFloat64Array = PackedFloat64Array([1.5, 1.75, 2.0, 0.25, 0.5])
	var playback: PackedFloat64Array = PackedFloat64Array([10.0, 10.25, 10.5, 11.0, 12.0])
	var result: DragimationOutcome = TimeMapOps.wrap_seam(source, playback, 2.0, 1.0)
	assert_eq(result.error, OK, result.message)
	var map: DragimationTimeMap = result.value
	# The seam: source 2.0 reached at 10.5, source 0.25 at 11.0 -> crossed at
	# 10.5 + 0.5 * 0 / 0.25 = 10.5 (source 2.0 is the end exactly).
	assert_eq(map.playback_at(0.0), 0.0)
	assert_almost_eq(map.playback_at(0.25), 0.5, 1e-12, "after the seam: acted, from 0")
	assert_almost_eq(map.playback_at(0.5), 1.5, 1e-12)
	# Not acted: 0.5 .. 1.5 keeps its second.
	assert_almost_eq(map.playback_at(1.5), 2.5, 1e-12)
	assert_almost_eq(map.playback_at(1.75), 2.75, 1e-12, "before the seam: acted")
	assert_almost_eq(map.playback_at(2.0), 3.0, 1e-12, "the seam ends the clip")
	var kept: DragimationOutcome = TimeMapOps.keep_length(map, 2.0)
	assert_eq(kept.error, OK, kept.message)
	assert_eq((kept.value as DragimationTimeMap).playback_at(2.0), 2.0)


func test_wrap_between_tuples_splits_the_gap() -> void:
	# 0.2 s of source before the seam and 0.2 after it, in 0.4 s of playback.
	var source: PackedFloat64Array = PackedFloat64Array([1.0, 1.8, 0.2, 0.6])
	var playback: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 1.4, 2.0])
	var result: DragimationOutcome = TimeMapOps.wrap_seam(source, playback, 2.0, 1.0)
	assert_eq(result.error, OK, result.message)
	var map: DragimationTimeMap = result.value
	assert_almost_eq(map.playback_at(0.2), 0.2, 1e-12, "half the gap after the seam")
	assert_almost_eq(map.playback_at(0.6), 0.8, 1e-12)
	assert_almost_eq(map.playback_at(1.0), 1.2, 1e-12, "the 0.4 s not acted kept")
	assert_almost_eq(map.playback_at(2.0), 2.4, 1e-12, "1 s acted plus half the gap")


func test_wrap_without_a_seam_is_finalize() -> void:
	var source: PackedFloat64Array = PackedFloat64Array([0.5, 1.0])
	var playback: PackedFloat64Array = PackedFloat64Array([3.0, 4.0])
	var result: DragimationOutcome = TimeMapOps.wrap_seam(source, playback, 2.0, 0.5)
	assert_eq(result.error, OK, result.message)
	var plain: DragimationTimeMap = DragimationTimeMap.new()
	plain.add(0.5, 3.0)
	plain.add(1.0, 4.0)
	plain.finalize(0.0, 2.0, 0.5)
	assert_eq((result.value as DragimationTimeMap).get_playback(), plain.get_playback())


func test_wrap_refuses_bad_performances() -> void:
	var cases: Array = [
		["twice", [1.5, 0.5, 1.8, 0.2], [0.0, 1.0, 2.0, 3.0], 2.0, "seam twice"],
		["more than a loop", [1.0, 1.9, 0.1, 1.5], [0.0, 1.0, 2.0, 3.0], 2.0, "more than once"],
		["outside", [1.0, 2.5], [0.0, 1.0], 2.0, "outside the loop"],
		["NaN", [1.0, NAN], [0.0, 1.0], 2.0, "not a finite"],
		["flat playback", [1.0, 1.5], [1.0, 1.0], 2.0, "do not increase"],
		["one tuple", [1.0], [0.0], 2.0, "fewer than two"],
		["sizes", [1.0, 1.2], [0.0], 2.0, "differ in length"],
		["no length", [1.0, 1.2], [0.0, 1.0], 0.0, "positive"],
	]
	for c: Array in cases:
		var result: DragimationOutcome = TimeMapOps.wrap_seam(
			PackedFloat64Array(c[1]), PackedFloat64Array(c[2]), c[3], 1.0
		)
		assert_ne(result.error, OK, c[0])
		assert_has(result.message, c[4], c[0])
		assert_null(result.value, c[0])


func test_move_beat_stretches_its_neighbours_only() -> void:
	var result: DragimationOutcome = TimeMapOps.move_beat(1.0, 2.0, 4.0, 3.0)
	assert_eq(result.error, OK, result.message)
	var warp: DragimationTimeMap = result.value
	assert_eq(warp.playback_at(0.5), 0.5, "before the previous beat: untouched")
	assert_eq(warp.playback_at(1.0), 1.0)
	assert_eq(warp.playback_at(2.0), 3.0, "the beat moved")
	assert_almost_eq(warp.playback_at(1.5), 2.0, 1e-12, "the span before stretched")
	assert_almost_eq(warp.playback_at(3.0), 3.5, 1e-12, "the span after squeezed")
	assert_eq(warp.playback_at(4.0), 4.0)
	assert_eq(warp.playback_at(5.0), 5.0, "after the next beat: untouched")
	var last: DragimationOutcome = TimeMapOps.move_beat(1.0, 2.0, NAN, 2.5)
	assert_eq(last.error, OK, last.message)
	assert_almost_eq((last.value as DragimationTimeMap).playback_at(3.0), 3.5, 1e-12, "end shifts")


func test_move_beat_keeps_the_order() -> void:
	var cases: Array = [
		[1.0, 2.0, 4.0, 1.0, "before it"],
		[1.0, 2.0, 4.0, 0.5, "before it"],
		[1.0, 2.0, 4.0, 4.0, "after it"],
		[NAN, 2.0, 4.0, -0.1, "clip's start"],
		[1.0, 2.0, 4.0, NAN, "finite"],
		[1.0, INF, 4.0, 3.0, "finite"],
	]
	for c: Array in cases:
		var result: DragimationOutcome = TimeMapOps.move_beat(c[0], c[1], c[2], c[3])
		assert_eq(result.error, ERR_INVALID_PARAMETER, str(c))
		assert_has(result.message, c[4], str(c))


func test_compose_where_the_maps_cover_different_ranges() -> void:
	var first: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 6.0])
	var then: DragimationTimeMap = Fixtures.time_map([1.0, 2.0], [1.0, 1.5])
	var result: DragimationOutcome = TimeMapOps.compose(first, then)
	assert_eq(result.error, OK, result.message)
	for s: float in [-1.0, 0.0, 0.25, 0.5, 0.75, 1.0, 2.0, 3.0, 4.0]:
		assert_almost_eq(
			(result.value as DragimationTimeMap).playback_at(s),
			then.playback_at(first.playback_at(s)),
			1e-12,
			"source %s (outside a map it extends with slope 1)" % s
		)


func test_compose_huge_maps() -> void:
	var source: PackedFloat64Array = PackedFloat64Array()
	var playback: PackedFloat64Array = PackedFloat64Array()
	var other: PackedFloat64Array = PackedFloat64Array()
	var n: int = 50000
	for i: int in n:
		var s: float = float(i) / n * 100.0
		source.append(s)
		playback.append(s + 0.5 * sin(s))
		other.append(s * 1.01 + 0.3 * sin(3.0 * s))
	var first: DragimationTimeMap = Fixtures.time_map(Array(source), Array(playback))
	var then: DragimationTimeMap = Fixtures.time_map(Array(source), Array(other))
	assert_true(first.is_finalized() and then.is_finalized(), "both maps valid")
	var result: DragimationOutcome = TimeMapOps.compose(first, then)
	assert_eq(result.error, OK, result.message)
	var both: DragimationTimeMap = result.value
	assert_lt(both.size(), 2 * n + 1, "no more tuples than both maps' breaks")
	for i: int in 101:
		var s: float = i * 0.99
		assert_almost_eq(both.playback_at(s), then.playback_at(first.playback_at(s)), 1e-9)


func test_compose_matches_nesting_on_random_maps() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 15
	var worst: float = 0.0
	for trial: int in 200:
		var first: DragimationTimeMap = _random_map(rng)
		var then: DragimationTimeMap = _random_map(rng)
		var result: DragimationOutcome = TimeMapOps.compose(first, then)
		assert_eq(result.error, OK, "trial %d: %s" % [trial, result.message])
		if result.error != OK:
			continue
		var both: DragimationTimeMap = result.value
		for i: int in 40:
			var s: float = rng.randf_range(-1.0, 6.0)
			worst = maxf(worst, absf(both.playback_at(s) - then.playback_at(first.playback_at(s))))
		# Every tuple's source time, holds included: the composed map arrives
		# where the first arrived.
		for held: float in first.get_source():
			worst = maxf(
				worst, absf(both.playback_at(held) - then.playback_at(first.playback_at(held)))
			)
	assert_lt(worst, 1e-9, "composed = nested on every sample")


# A finalized map over about [0, 5] with 2-10 tuples, some of them holds.
func _random_map(rng: RandomNumberGenerator) -> DragimationTimeMap:
	var source: Array = [0.0]
	var playback: Array = [rng.randf_range(0.0, 0.5)]
	for i: int in rng.randi_range(1, 9):
		var hold: bool = rng.randf() < 0.25
		source.append(source[-1] + (0.0 if hold else rng.randf_range(0.05, 1.0)))
		playback.append(playback[-1] + rng.randf_range(0.01, 1.5))
	return Fixtures.time_map(source, playback)
