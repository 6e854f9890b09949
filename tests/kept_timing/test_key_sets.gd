extends "res://tests/runner/test_case.gd"
## The record's key sets (format 6): every track's key times kept exactly in
## a coded entry that tracks keyed alike share, read back bit for bit, the
## older format still read, and a damaged or hand-edited entry refused with
## nothing changed.

const Fixtures := preload("res://tests/support/fixtures.gd")
const RecordFormats := preload("res://tests/support/record_formats.gd")
const RefusedRecord := preload("res://tests/support/refused_record.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const KeySetCode := preload("res://addons/dragimation/kept_timing/key_set_code.gd")


func test_tracks_keyed_alike_share_one_key_set() -> void:
	var a: Animation = _alike_clip(4, 40)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 4.0], [0.0, 5.0])).value)
	var data: Dictionary = a.get_meta(DragimationTiming.META_KEY)
	assert_eq(data.version, 6)
	# Four value tracks alike, one keyed elsewhere, a bezier track at the
	# value tracks' times (its handle times are its own).
	assert_eq((data.key_sets as Array).size(), 3, "alike tracks share their key set")
	for t: int in a.get_track_count():
		var held: Dictionary = RecordFormats.arrays(data.key_sets[data.tracks[t].keys])
		assert_eq(held.now, Fixtures.times(a, t), "track %d's keys now, as documented" % t)
		assert_eq(held.handles, a.track_get_type(t) == Animation.TYPE_BEZIER, "track %d" % t)
	var scoped: DragimationOutcome = TimingPass.plan(
		a,
		Fixtures.time_map([0.0, 5.0], [0.0, 4.0]),
		Fixtures.options({"scope": PackedInt32Array([0])})
	)
	assert_eq(scoped.error, OK, scoped.message)
	var others: Array = []
	for t: int in range(1, 4):
		others.append(Fixtures.times(a, t))
	TimingPass.apply(a, scoped.value)
	data = a.get_meta(DragimationTiming.META_KEY)
	assert_eq((data.key_sets as Array).size(), 4, "the track timed alone has its own key set now")
	for t: int in range(1, 4):
		assert_eq(Fixtures.times(a, t), others[t - 1], "track %d kept its keys" % t)
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), Fixtures.dump(_alike_clip(4, 40)), "reset gives every key back")


func test_key_sets_read_back_bit_for_bit() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 606
	var specials: Array = [0.0, -0.0, 1e-300, -1e-300, 3.4e38, -3.4e38, 1.0 / 3.0, 1e-45]
	for round: int in 300:
		var track: TimedTrack = TimedTrack.new()
		track.type = Animation.TYPE_BEZIER if rng.randf() < 0.4 else Animation.TYPE_VALUE
		var count: int = rng.randi_range(0, 60)
		var t: float = rng.randf_range(-5.0, 1.0) if rng.randf() < 0.3 else 0.0
		for k: int in count:
			t += rng.randf_range(1e-6, 0.5)
			var float32: PackedFloat32Array = PackedFloat32Array([t])
			track.original.append(float32[0] if rng.randf() < 0.5 else t)
			if track.type == Animation.TYPE_BEZIER:
				var pick: float = specials[rng.randi() % specials.size()]
				track.in_x.append(pick if rng.randf() < 0.2 else -rng.randf())
				track.out_x.append(pick if rng.randf() < 0.2 else rng.randf_range(-0.1, 1.0))
		track.now = track.original.duplicate()
		if rng.randf() < 0.6:
			for k: int in count:
				track.now[k] = track.original[k] * 1.3 + 0.01
		track.added.resize(track.now.size())
		track.added.fill(0)
		if rng.randf() < 0.5 and count > 0:
			var at: float = track.now[-1] + rng.randf_range(0.01, 1.0)
			track.now.append(at)
			track.added.append(1)
		var read: Variant = KeySetCode.decode(KeySetCode.encode(track))
		assert_false(read is String, "round %d: %s" % [round, read])
		if read is String:
			return
		var label: String = "round %d" % round
		assert_eq(read.original, _bits(track.original), label + ": original bit for bit")
		assert_eq(_bits(read.now), _bits(track.now), label + ": now bit for bit")
		assert_eq(read.added, track.added, label)
		assert_eq(read.handles, track.type == Animation.TYPE_BEZIER, label)
		if read.handles:
			assert_eq(read.in_x, _bits(track.in_x), label + ": in x bit for bit")
			assert_eq(read.out_x, _bits(track.out_x), label + ": out x bit for bit")
		var by_hand: Dictionary = RecordFormats.arrays(KeySetCode.encode(track))
		assert_eq(_bits(by_hand.now), _bits(track.now), label + ": the layout as documented")


func test_records_of_format_five_are_still_read() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var authored: Array = Fixtures.dump(a)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 2.2])).value)
	var six: DragimationTiming = DragimationTiming.read(a).value
	a.set_meta(
		DragimationTiming.META_KEY,
		RecordFormats.as_format_five(a.get_meta(DragimationTiming.META_KEY))
	)
	var read: DragimationOutcome = DragimationTiming.read(a)
	assert_true(read.is_ok(), read.message)
	if not read.is_ok():
		return
	var five: DragimationTiming = read.value
	assert_eq(five.tracks.size(), six.tracks.size())
	for t: int in six.tracks.size():
		for key: String in ["path", "type", "original", "now", "added", "in_x", "out_x", "timing"]:
			assert_eq(five.tracks[t].get(key), six.tracks[t].get(key), "track %d %s" % [t, key])
	assert_true(five.check(a).is_ok(), five.check(a).message)
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), authored, "reset from format 5")


func test_a_record_of_many_alike_tracks_is_small() -> void:
	var a: Animation = _alike_clip(200, 500)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 2.0, 4.0], [0.0, 1.3, 5.0])
	TimingPass.apply(a, TimingPass.plan(a, m).value)
	var data: Dictionary = a.get_meta(DragimationTiming.META_KEY)
	var six: int = var_to_str(data).length()
	var five: int = var_to_str(RecordFormats.as_format_five(data)).length()
	assert_lt(six * 20, five, "format 6 (%d chars) against format 5 (%d)" % [six, five])


func test_a_damaged_key_set_is_refused_and_changes_nothing() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 2.0])
	var good: Animation = Fixtures.every_track_kind()
	TimingPass.apply(good, TimingPass.plan(good, m).value)
	var data: Dictionary = good.get_meta(DragimationTiming.META_KEY)
	var value: Dictionary = RecordFormats.arrays(data.key_sets[data.tracks[1].keys])
	var bezier_set: int = data.tracks[5].keys
	var unordered: Dictionary = value.duplicate(true)
	unordered.original[2] = unordered.original[1]
	var not_finite: Dictionary = value.duplicate(true)
	not_finite.now[0] = INF
	var cut: Dictionary = data.key_sets[0].duplicate()
	cut.data = (cut.data as String).left(cut.data.length() - 4)
	cut.check = (cut.data as String).sha256_text().left(16)
	var cases: Dictionary = {
		"the check": [0, {"check": "0000000000000000"}, "check"],
		"cut short": [0, cut, "inflate"],
		"bytes": [0, {"bytes": data.key_sets[0].bytes + 8}, "inflate"],
		"bytes too many": [0, {"bytes": 1 << 40}, "not a stream"],
		"count": [0, {"count": data.key_sets[0].count + 1}, "counts"],
		"count huge": [0, {"count": KeySetCode.MOST_KEYS + 1}, "not a stream"],
		"unordered": [1, RecordFormats.key_set(unordered), "strictly"],
		"not finite": [1, RecordFormats.key_set(not_finite), "finite"],
		"mode": [1, RecordFormats.key_set(value, RecordFormats.BY_XOR, {3: 7}), "mode"],
		"flags": [1, RecordFormats.key_set(value, RecordFormats.BY_XOR, {2: 8}), "flags"],
		"counts": [1, RecordFormats.key_set(value, RecordFormats.BY_XOR, {0: 99}), "counts"],
		"overflow":
		[
			1,
			RecordFormats.key_set(value, RecordFormats.BY_DIFFERENCE, {5: 9223372036854775807}),
			"range"
		],
		"handles": [bezier_set, RecordFormats.key_set(value), "handle times do not fit"],
	}
	for label: String in cases:
		var bad: Dictionary = data.duplicate(true)
		var what: Array = cases[label]
		var set_index: int = what[0] if label != "handles" else data.tracks[1].keys
		var entry: Dictionary = (bad.key_sets[set_index] as Dictionary).duplicate()
		entry.merge(what[1], true)
		if label == "handles":
			bad.tracks[5].keys = bad.key_sets.size()
			bad.key_sets.append(entry)
		else:
			bad.key_sets[set_index] = entry
		if label == "cut short":
			# zlib's own complaint at a stream cut short, once for each of
			# the read, the plan, the reset and the two beat edits.
			expect_engine_errors(5)
		_assert_refused(bad, m, label, what[2])
	var index: Dictionary = data.duplicate(true)
	index.tracks[0].keys = data.key_sets.size()
	_assert_refused(index, m, "keys out of range", "index of one of its")
	var typed: Dictionary = data.duplicate(true)
	typed.tracks[0].keys = "0"
	_assert_refused(typed, m, "keys as text", "index of one of its")
	var no_sets: Dictionary = data.duplicate(true)
	no_sets.key_sets = {}
	_assert_refused(no_sets, m, "key sets not an Array", "key_sets must be an Array")


# bad stored in a clip timed by m is refused everywhere, saying wanted, and
# changes neither keys nor record.
func _assert_refused(bad: Dictionary, m: DragimationTimeMap, label: String, wanted: String) -> void:
	var a: Animation = Fixtures.every_track_kind()
	TimingPass.apply(a, TimingPass.plan(a, m).value)
	a.set_meta(DragimationTiming.META_KEY, bad)
	RefusedRecord.assert_refused(self, a, m, label, wanted)


# A clip of length 4 with alike value tracks keyed count times, one value
# track keyed elsewhere and a bezier track at the alike tracks' times.
func _alike_clip(alike: int, count: int) -> Animation:
	var a: Animation = Animation.new()
	a.length = 4.0
	for t: int in alike + 2:
		var kind: int = Animation.TYPE_BEZIER if t == alike + 1 else Animation.TYPE_VALUE
		var track: int = a.add_track(kind)
		a.track_set_path(track, "Root:meta_%d" % t)
		for k: int in count:
			var time: float = 4.0 * k / count + (0.001 if t == alike else 0.0)
			if kind == Animation.TYPE_BEZIER:
				a.bezier_track_insert_key(track, time, k, Vector2(-0.001, 0.0), Vector2(0.001, 0.0))
			else:
				a.track_insert_key(track, time, float(k % 5))
	return a


static func _bits(times: PackedFloat64Array) -> PackedInt64Array:
	return times.to_byte_array().to_int64_array()
