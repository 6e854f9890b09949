extends "res://tests/runner/test_case.gd"
## Hostile performances against a noisy pointer read at the hand's rate
## (ActedMap.HAND_PERIOD): each drag or scrub is acted three times with the
## same events, by the plugin, by a performance whose map is read at the
## hand's rate but not kept within the noise, and by one whose map is the
## events as the pointer sent them. The map read at the hand's rate must
## keep the start, the release, every hold and held pose exactly as sent,
## and stay within the pointer's noise of the map as sent.

const ActedMap := preload("res://addons/dragimation/techniques/acted_map.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const PointerNoise := preload("res://addons/dragimation/techniques/pointer_noise.gd")
const HandMotion := preload("res://tests/support/hand_motion.gd")
const SECONDS: float = 2.0
## The shortest rest (RestsAndStalls.REST_SECONDS).
const REST: float = 0.02


## An acted map read as the pointer sent it (the reference).
class AsSent:
	extends ActedMap

	static func _at_hand_rate(map: DragimationTimeMap, _fixed: Array[bool]) -> DragimationTimeMap:
		return map


## An acted map read at the hand's rate that checks the reading: one mark
## (fixed or not) for every tuple of the map, and every fixed tuple in the
## map read, exactly. Faults collects what broke either.
class Checked:
	extends ActedMap

	## What broke since it was last cleared.
	static var faults: PackedStringArray = PackedStringArray()

	static func _at_hand_rate(map: DragimationTimeMap, fixed: Array[bool]) -> DragimationTimeMap:
		if fixed.size() != map.size():
			faults.append("%d marks for %d tuples" % [fixed.size(), map.size()])
			return map
		var out: DragimationTimeMap = ActedMap._at_hand_rate(map, fixed)
		var source: PackedFloat64Array = map.get_source()
		var playback: PackedFloat64Array = map.get_playback()
		var read_source: PackedFloat64Array = out.get_source()
		var read_playback: PackedFloat64Array = out.get_playback()
		var j: int = 0
		for i: int in source.size():
			if not fixed[i]:
				continue
			while j < read_playback.size() and read_playback[j] < playback[i]:
				j += 1
			if (
				j == read_playback.size()
				or read_playback[j] != playback[i]
				or read_source[j] != source[i]
			):
				faults.append("fixed tuple %d (%s, %s) not read" % [i, source[i], playback[i]])
		return out


## How BareDrag and BareScrub build their maps.
class BareMap:
	extends RefCounted

	## The acted map of performance built as the plugin builds it from what
	## _acted_map was given ([monotone, still, cusps]), read at the hand's
	## rate and checked (reading, across the loop's seam) or as sent, its
	## held poses and noise kept.
	static func of(performance: DragimationPerformance, reading: bool, given: Array) -> ActedMap:
		var acted: ActedMap = AsSent.new()
		if reading:
			acted = Checked.new()
			acted.seam = performance.loop_length
		acted.build(
			performance._recorded(), performance._shift_spans(), given[1], given[0], given[2]
		)
		performance._keep_held_poses(acted.held_poses)
		performance._noise = acted.noise
		return acted


## A drag whose map is read as sent (AsSent) or, reading, at the hand's rate
## and checked (Checked), and not kept within the noise.
class BareDrag:
	extends DragimationDragPerformance

	## Whether the map is read at the hand's rate.
	var reading: bool = false

	func _init(read: bool) -> void:
		reading = read

	## The noise the last map's events showed (ActedMap.noise).
	func noise() -> float:
		return _noise

	func _acted_map(
		monotone: bool, still: StillStretches, cusps: PackedFloat64Array = PackedFloat64Array()
	) -> ActedMap:
		return BareMap.of(self, reading, [monotone, still, cusps])

	func _known(map: DragimationTimeMap) -> DragimationTimeMap:
		return map


## The scrub's side of BareDrag.
class BareScrub:
	extends DragimationScrubPerformance

	## Whether the map is read at the hand's rate.
	var reading: bool = false

	func _init(read: bool) -> void:
		reading = read

	## The noise the last map's events showed (ActedMap.noise).
	func noise() -> float:
		return _noise

	func _acted_map(
		monotone: bool, still: StillStretches, cusps: PackedFloat64Array = PackedFloat64Array()
	) -> ActedMap:
		return BareMap.of(self, reading, [monotone, still, cusps])

	func _known(map: DragimationTimeMap) -> DragimationTimeMap:
		return map


# (A drag's jitter at 1000 Hz and below shows no noise: its projected
# sources do not step back. At 8000 Hz, with an ease or on the timeline they
# do, so those are the performances read at the hand's rate below.)
func test_the_reference_is_read_as_sent() -> void:
	var three: Array = _check({"jitter": 2.0, "rate": 8000.0})
	if three.is_empty():
		return
	assert_true(
		three[2].size() > 2 * three[1].size(),
		"as sent %d tuples, at the hand's rate %d" % [three[2].size(), three[1].size()]
	)


func test_a_noisy_drag_at_many_rates() -> void:
	for rate: float in [120.0, 240.0, 1000.0, 8000.0]:
		_check({"jitter": 2.0, "rate": rate})
		_check({"jitter": 0.5, "rate": rate, "ease": true})


# The same jitter through a pointer at 120 Hz to 8000 Hz, on the path and
# on the timeline: the map the plugin keeps is of about one size (the 1.2x
# of docs/KEPT_TIMING.md). A drag's sources come out of the path's fit, which
# never steps back, so its noise is read from what each event showed against
# that fit (at 1000 Hz with 2 px it was read as none, and the map kept 1911
# tuples against 234 at 120 Hz). Not held, and said in KEPT_TIMING.md's
# limits: a 0.5 px jitter whose whole pixels never step back at 120-240 Hz
# shows no noise at all (its map is kept as sent, 241 and 348 tuples), and a
# 2 px drag at 8000 Hz keeps 1.5x the 120 Hz map's tuples (the fit there is
# closer to the hand and wanders by about the 1 ms tolerance).
func test_a_jitter_keeps_a_map_of_about_one_size_at_any_rate() -> void:
	for scrub: bool in [false, true]:
		var sizes: Dictionary = {}
		var rates: Array[float] = [120.0, 240.0, 1000.0]
		if scrub:
			rates.append(8000.0)
		for rate: float in rates:
			var three: Array = _check({"scrub": scrub, "jitter": 2.0, "rate": rate})
			if not three.is_empty():
				sizes[rate] = three[0].size()
		assert_eq(sizes.size(), rates.size(), "every rate gave a map")
		for rate: float in sizes:
			assert_true(
				sizes[rate] <= 1.2 * sizes.get(120.0, 0),
				(
					"scrub %s, jitter 2 px at %s Hz: %d tuples kept, %d at 120 Hz"
					% [scrub, rate, sizes[rate], sizes.get(120.0, 0)]
				)
			)


func test_two_events_at_one_time_at_the_release() -> void:
	_check({"jitter": 2.0, "twice": true})
	_check({"jitter": 2.0, "twice": true, "ease": true})
	_check({"jitter": 2.0, "twice": true, "rate": 240.0})
	_check({"jitter": 2.0, "twice": true, "rate": 8000.0})
	_check({"jitter": 0.5, "twice": true, "ease": true})


# A scrub's release on whole pixels is timed at the hand's arrival, which
# may be no later than the event before it: the map refuses that tuple and
# ends at an event that did not stop, which must stay as acted all the same.
func test_the_release_stays_as_acted_when_its_own_tuple_is_refused() -> void:
	_check({"scrub": true, "jitter": 2.0, "rest": Vector2(0.8, 0.812), "quiet": true})
	_check({"scrub": true, "jitter": 2.0, "rest": Vector2(0.8, 1.1), "quiet": true})
	_check({"scrub": true, "jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true})


# Round a loop, the map plays from where the hand crossed the seam, timed
# between the tuples either side of it: the hold past the seam must stay
# where it was acted, not move with tuples read at the hand's rate there.
func test_a_hold_past_the_loops_seam_stays_where_it_was_acted() -> void:
	_check({"jitter": 2.0, "rate": 8000.0, "loop": true})
	_check(
		{
			"jitter": 2.0,
			"rate": 8000.0,
			"loop": true,
			"rest": Vector2(0.9, 1.2),
			"quiet": true,
			"shift": true
		}
	)


func test_rests_shorter_and_longer_than_a_hand_period() -> void:
	for length: float in [0.004, 0.012, 0.03, 0.3]:
		_check({"jitter": 2.0, "rest": Vector2(0.8, 0.8 + length), "quiet": true})
		_check({"jitter": 2.0, "rest": Vector2(0.8, 0.8 + length)})
		_check({"jitter": 2.0, "rate": 8000.0, "rest": Vector2(0.8, 0.8 + length), "quiet": true})
		_check({"scrub": true, "jitter": 2.0, "rest": Vector2(0.8, 0.8 + length), "quiet": true})


func test_a_rest_at_the_start_and_just_before_the_release() -> void:
	_check({"jitter": 2.0, "rest": Vector2(0.0, 0.3), "quiet": true})
	_check({"jitter": 2.0, "rest": Vector2(1.7, 1.995), "quiet": true})
	_check({"jitter": 2.0, "rest": Vector2(1.7, 1.995), "quiet": true, "twice": true})
	_check({"jitter": 2.0, "rest": Vector2(1.9, 2.0), "quiet": true, "shift": true})
	_check({"jitter": 2.0, "rate": 8000.0, "rest": Vector2(0.0, 0.3), "quiet": true})
	_check({"jitter": 2.0, "rate": 8000.0, "rest": Vector2(1.7, 1.995), "quiet": true})
	_check({"scrub": true, "jitter": 2.0, "rest": Vector2(1.7, 1.995), "quiet": true})
	_check(
		{"scrub": true, "jitter": 2.0, "rest": Vector2(1.7, 1.995), "quiet": true, "twice": true}
	)


func test_shift_held_poses() -> void:
	for options: Dictionary in [
		{"jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true},
		{"jitter": 2.0, "rest": Vector2(0.0, 0.3), "shift": true, "quiet": true},
		{"jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true},
		{"jitter": 2.0, "rest": Vector2(0.8, 0.83), "shift": true, "quiet": true},
		{"jitter": 2.0, "rate": 8000.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true},
		{"jitter": 2.0, "rate": 8000.0, "rest": Vector2(0.8, 0.83), "shift": true, "quiet": true},
	]:
		var three: Array = _check(options)
		if not three.is_empty() and options.get("quiet", false):
			assert_eq(
				three[3].size(), 0 if options.rest.x == 0.0 else 1, "held poses: %s" % options
			)


func test_a_stall_mid_drag() -> void:
	_check({"jitter": 2.0, "stall": Vector2(0.8, 0.9)})
	_check({"jitter": 2.0, "stall": Vector2(0.8, 0.86), "rate": 240.0})
	_check({"jitter": 2.0, "stall": Vector2(0.8, 0.9), "rate": 8000.0})
	_check({"scrub": true, "jitter": 2.0, "stall": Vector2(0.8, 0.9)})


func test_acting_speed_half_and_double() -> void:
	_check({"jitter": 2.0, "speed": 0.5})
	_check({"jitter": 2.0, "speed": 2.0, "rest": Vector2(0.8, 1.2), "quiet": true})
	_check({"jitter": 2.0, "rate": 8000.0, "speed": 0.5})
	_check({"jitter": 2.0, "rate": 8000.0, "speed": 2.0, "rest": Vector2(0.8, 1.2), "quiet": true})
	_check({"scrub": true, "jitter": 2.0, "speed": 0.5})


func test_a_looping_clip_across_its_seam() -> void:
	_check({"jitter": 2.0, "loop": true})
	_check({"jitter": 2.0, "loop": true, "rest": Vector2(0.9, 1.2), "quiet": true, "shift": true})


func test_a_clock_far_from_zero() -> void:
	for base: float in [1e6, 1e9]:
		_check({"jitter": 2.0, "base": base})
		_check({"jitter": 2.0, "base": base, "rest": Vector2(0.8, 1.2), "quiet": true})
		_check({"jitter": 2.0, "rate": 8000.0, "base": base})
		_check({"scrub": true, "jitter": 2.0, "base": base, "rest": Vector2(0.8, 1.2)})


func test_very_few_events() -> void:
	for events: int in [1, 2, 3, 5, 9]:
		_check({"jitter": 2.0, "events": events, "may_fail": events < 2})
		_check({"scrub": true, "jitter": 2.0, "events": events, "may_fail": events < 2})


func test_a_hundred_thousand_events() -> void:
	var started: int = Time.get_ticks_msec()
	var three: Array = _check({"jitter": 2.0, "events": 100000, "ease": true})
	print("  100,000 events, three drags: %d ms" % (Time.get_ticks_msec() - started))
	assert_false(three.is_empty(), "finished")


func test_a_path_that_stands_still_in_parts() -> void:
	_check({"jitter": 2.0, "still": true})
	_check({"jitter": 2.0, "still": true, "rest": Vector2(0.9, 1.1), "quiet": true})
	_check({"jitter": 2.0, "rate": 8000.0, "still": true})


func test_re_acting_a_part_and_stops() -> void:
	_check({"jitter": 2.0, "back": true})
	_check({"jitter": 2.0, "stops": 8})
	_check({"jitter": 2.0, "rate": 8000.0, "back": true})
	_check({"scrub": true, "jitter": 2.0, "back": true})


func test_a_bouncing_path_with_a_cusp() -> void:
	_check({"jitter": 2.0, "vee": true})
	_check({"jitter": 0.5, "vee": true, "rate": 8000.0})
	# Noisy, and the cusp crossed is timed (a tuple of its own).
	_check({"jitter": 1.0, "vee": true})
	_check({"jitter": 1.0, "vee": true, "ease": true})
	_check({"jitter": 0.5, "vee": true, "rate": 4000.0})


func test_a_noisy_scrub_with_shift_pauses() -> void:
	_check({"scrub": true, "jitter": 2.0})
	_check({"scrub": true, "jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true, "quiet": true})
	_check({"scrub": true, "jitter": 2.0, "rest": Vector2(0.8, 1.2), "shift": true})
	_check({"scrub": true, "jitter": 2.0, "twice": true})


# Without noise the map is read tuple for tuple as sent.
func test_a_pointer_without_noise_is_read_as_sent() -> void:
	for options: Dictionary in [
		{"jitter": 0.0},
		{"jitter": 0.0, "subpixel": true},
		{"jitter": 0.0, "ease": true, "rate": 8000.0},
		{"jitter": 0.0, "rest": Vector2(0.8, 1.2), "quiet": true},
		{"scrub": true, "jitter": 0.0},
	]:
		var three: Array = _check(options)
		if three.is_empty():
			continue
		assert_eq(three[4], 0.0, "no noise: %s" % options)
		assert_eq(three[1].get_source(), three[2].get_source(), "source: %s" % options)
		assert_eq(three[1].get_playback(), three[2].get_playback(), "playback: %s" % options)


# Acts options on the three performances and checks them; [plugin's map,
# read at the hand's rate, as sent, held poses, noise] or [].
func _check(options: Dictionary) -> Array:
	var scrub: bool = options.get("scrub", false)
	var plugin: DragimationPerformance = (
		DragimationScrubPerformance.new() if scrub else DragimationDragPerformance.new()
	)
	var reader: DragimationPerformance = BareScrub.new(true) if scrub else BareDrag.new(true)
	var sender: DragimationPerformance = BareScrub.new(false) if scrub else BareDrag.new(false)
	Checked.faults = PackedStringArray()
	var maps: Array[DragimationTimeMap] = []
	for performance: DragimationPerformance in [plugin, reader, sender]:
		maps.append(_act(performance, options))
	if maps[2] == null and options.get("may_fail", false):
		for m: DragimationTimeMap in maps:
			assert_null(m, "refused alike: %s" % options)
		return []
	for k: int in 3:
		assert_not_null(
			maps[k], "%s %d: %s" % [options, k, [plugin, reader, sender][k].failure().message]
		)
	if maps.has(null):
		return []
	assert_eq(Checked.faults, PackedStringArray(), "read at the hand's rate: %s" % options)
	var kept: DragimationTimeMap = maps[0]
	var read: DragimationTimeMap = maps[1]
	var sent: DragimationTimeMap = maps[2]
	var noise: float = sender.noise()
	var rs: PackedFloat64Array = read.get_source()
	var rp: PackedFloat64Array = read.get_playback()
	var ss: PackedFloat64Array = sent.get_source()
	var sp: PackedFloat64Array = sent.get_playback()
	assert_eq([rs[0], rp[0]], [ss[0], sp[0]], "the start as sent: %s" % options)
	assert_eq([rs[-1], rp[-1]], [ss[-1], sp[-1]], "the release as sent: %s" % options)
	var held: PackedFloat64Array = sender.get_held_poses()
	assert_eq(reader.get_held_poses(), held, "held poses as sent: %s" % options)
	assert_eq(plugin.get_held_poses(), held, "the plugin's held poses: %s" % options)
	# The rests' holds (the fit's own flats, a pointer's noise, are not).
	for s: float in _holds(sent, REST):
		assert_eq(
			HeldPoses.hold_at(read, s), HeldPoses.hold_at(sent, s), "hold at %s: %s" % [s, options]
		)
	for s: float in held:
		assert_eq(HeldPoses.hold_at(sent, s).size(), 2, "held as sent at %s: %s" % [s, options])
		assert_eq(HeldPoses.hold_at(kept, s).size(), 2, "held as kept at %s: %s" % [s, options])
	# The pointer's noise in playback, at the map's mean pace.
	var pace: float = (sp[-1] - sp[0]) / maxf(ss[-1] - ss[0], 1e-12)
	var allowed: float = noise * pace
	var within: float = PointerNoise.tolerance(read, noise)
	var worst: float = 0.0
	var where: float = 0.0
	var worst_kept: float = 0.0
	for s: float in ss + rs:
		var d: float = absf(read.playback_at(s) - sent.playback_at(s))
		if d > worst:
			worst = d
			where = s
		worst_kept = maxf(worst_kept, absf(kept.playback_at(s) - sent.playback_at(s)))
	var truth: Vector2 = _from_truth([read, sent], options)
	if truth.x >= 0.0:
		assert_true(
			truth.x <= truth.y + allowed + 1e-9,
			(
				"%s: keys read at the hand's rate %s s from the hand, as sent %s, noise %s"
				% [options, truth.x, truth.y, allowed]
			)
		)
	print(
		(
			(
				"  %s: noise %s s, tuples %d sent, %d read, %d kept; read %s s off as sent at %s,"
				+ " kept %s; keys from the hand: read %s, sent %s"
			)
			% [
				options,
				allowed,
				sent.size(),
				read.size(),
				kept.size(),
				worst,
				where,
				worst_kept,
				truth.x,
				truth.y
			]
		)
	)
	return [kept, read, sent, held, noise]


# The source times map holds for at least shortest (s of playback).
static func _holds(map: DragimationTimeMap, shortest: float) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var s: PackedFloat64Array = map.get_source()
	var p: PackedFloat64Array = map.get_playback()
	for i: int in range(1, s.size()):
		if s[i] == s[i - 1] and p[i] - p[i - 1] >= shortest and not out.has(s[i]):
			out.append(s[i])
	return out


# How far keys every 0.05 s of source (past the ends and holds) play from
# when the hand was there, by each of maps[0] and maps[1] (the farthest), on
# a straight path and its timeline; (-1, -1) for the other paths.
func _from_truth(maps: Array[DragimationTimeMap], options: Dictionary) -> Vector2:
	for other: String in ["loop", "vee", "back", "stops", "still"]:
		if options.get(other, false) or options.has(other):
			return Vector2(-1.0, -1.0)
	if options.get("speed", 1.0) != 1.0 or options.get("events", 1000) < 100:
		return Vector2(-1.0, -1.0)
	var keys: PackedFloat64Array = PackedFloat64Array()
	var walls: PackedFloat64Array = PackedFloat64Array()
	for k: int in range(1, 40):
		var s: float = 0.05 * k
		if _holds(maps[1], 0.0).has(s):
			continue
		# When the hand was at s (bisection on its progress).
		var lo: float = 0.0
		var hi: float = SECONDS
		for i: int in 60:
			var mid: float = 0.5 * (lo + hi)
			if SECONDS * HandMotion.progress(mid, options, SECONDS) < s:
				lo = mid
			else:
				hi = mid
		keys.append(s)
		walls.append(hi)
	# The maps' playback is the wall clock from when the feature left: one
	# offset for both (their starts are one), the median of the differences.
	var offsets: Array[float] = []
	for i: int in keys.size():
		offsets.append(walls[i] - maps[1].playback_at(keys[i]))
	offsets.sort()
	var offset: float = offsets[offsets.size() / 2]
	var out: Vector2 = Vector2.ZERO
	for i: int in keys.size():
		for m: int in 2:
			out[m] = maxf(out[m], absf(maps[m].playback_at(keys[i]) + offset - walls[i]))
	return out


# The path's keys: 401 along the way, or (still) holding their pose for a
# while at a quarter, a half and three quarters of the way.
static func _path(options: Dictionary) -> Array:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 401:
		var u: float = i / 400.0
		if options.get("still", false):
			for mark: float in [0.25, 0.5, 0.75]:
				if u > mark and u < mark + 0.05:
					u = mark
		times.append(SECONDS * i / 400.0)
		points.append(HandMotion.at(u, options))
	return [times, points]


# The map the performance acts with the events options describe, or null.
func _act(performance: DragimationPerformance, options: Dictionary) -> DragimationTimeMap:
	var rate: float = options.get("rate", 1000.0)
	var looped: bool = options.get("loop", false)
	var base: float = options.get("base", 0.0)
	var scrub: bool = options.get("scrub", false)
	performance.acting_speed = options.get("speed", 1.0)
	var start: Vector2 = HandMotion.at(0.5 if looped else 0.0, options)
	if scrub:
		var scrubbing: DragimationScrubPerformance = performance
		if not scrubbing.setup(100.0, 500.0, 0.0, SECONDS) or not scrubbing.begin(100.0, base):
			return null
	else:
		var dragging: DragimationDragPerformance = performance
		if looped:
			dragging.loop_length = SECONDS
		var path: Array = _path(options)
		if not dragging.setup(path[0], path[1]):
			return null
		if not dragging.begin(start, 0.5 * SECONDS if looped else 0.0, base):
			return null
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 5
	var jitter: float = options.get("jitter", 0.0)
	var events: int = options.get("events", int(SECONDS * rate))
	var rest: Vector2 = options.get("rest", Vector2(-1.0, -1.0))
	var stall: Vector2 = options.get("stall", Vector2(-1.0, -1.0))
	var last: Vector2 = start
	var sent: float = base
	for e: int in range(1, events + 1):
		var w: float = e * SECONDS / events
		if options.get("shift", false) and is_equal_approx(w, rest.x + 0.002):
			performance.mark_shift(true, base + w)
		if options.get("shift", false) and is_equal_approx(w, rest.y - 0.002):
			performance.mark_shift(false, base + w)
		if options.get("quiet", false) and w > rest.x and w < rest.y:
			continue
		if w > stall.x and w < stall.y:
			continue
		var u: float = HandMotion.progress(w, options, SECONDS)
		var at: Vector2 = HandMotion.at(0.5 + 0.95 * u if looped else u, options)
		if jitter > 0.0:
			at += Vector2(rng.randf_range(-jitter, jitter), rng.randf_range(-jitter, jitter))
		if not options.get("subpixel", false):
			at = at.round()
		if at == last:
			continue
		last = at
		sent = base + w
		_send(performance, at, sent)
	if options.get("twice", false):
		_send(performance, last + Vector2(1.0, 0.0), sent)
	if scrub:
		var scrubbing: DragimationScrubPerformance = performance
		return scrubbing.finish()
	var dragging: DragimationDragPerformance = performance
	return dragging.finish(0.0, SECONDS)


static func _send(performance: DragimationPerformance, at: Vector2, when: float) -> void:
	if performance is DragimationScrubPerformance:
		(performance as DragimationScrubPerformance).motion(at.x, when)
	else:
		(performance as DragimationDragPerformance).motion(at, when)
