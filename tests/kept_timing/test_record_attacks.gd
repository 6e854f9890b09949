extends "res://tests/runner/test_case.gd"
## A hostile reader of the kept timing's record (format 6): fields of a key
## set or of the record edited by hand to another type, tracks that share a
## key set changed one at a time, and exactness of Reset at times a clip
## rarely has (below 0, 0, -0, far past the end, tiny and huge handles).

const Fixtures := preload("res://tests/support/fixtures.gd")
const RecordFormats := preload("res://tests/support/record_formats.gd")
const RefusedRecord := preload("res://tests/support/refused_record.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")


func test_a_check_or_format_that_is_not_text_is_refused() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 2.0])
	var cases: Dictionary = {
		"a key set's check a number": func(d: Dictionary) -> void: d.key_sets[0].check = 5,
		"a key set's check an Array": func(d: Dictionary) -> void: d.key_sets[1].check = [1],
		"a timing's check a number": func(d: Dictionary) -> void: d.timings[0].check = 7,
		"the format a number": func(d: Dictionary) -> void: d.format = 6,
	}
	for label: String in cases:
		var a: Animation = _timed(m)
		var bad: Dictionary = (a.get_meta(DragimationTiming.META_KEY) as Dictionary).duplicate(true)
		(cases[label] as Callable).call(bad)
		a.set_meta(DragimationTiming.META_KEY, bad)
		_assert_refused_everywhere(a, m, label)


func test_a_key_set_whose_bytes_are_too_few_is_refused_without_an_engine_error() -> void:
	# "bytes" is outside the check (it covers "data" only): one number edited
	# by hand must get the codec's message, not zlib's complaint.
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 2.0])
	for fewer: int in [8, 16]:
		var a: Animation = _timed(m)
		var bad: Dictionary = (a.get_meta(DragimationTiming.META_KEY) as Dictionary).duplicate(true)
		bad.key_sets[0].bytes -= fewer
		a.set_meta(DragimationTiming.META_KEY, bad)
		_assert_refused_everywhere(a, m, "bytes %d too few" % fewer)


func test_one_of_tracks_sharing_a_key_set_edited_by_hand_is_named() -> void:
	var a: Animation = _alike(3, 6)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 4.0])).value)
	var data: Dictionary = a.get_meta(DragimationTiming.META_KEY)
	assert_eq(data.tracks[0].keys, data.tracks[2].keys, "the alike tracks share a key set")
	a.track_set_key_time(2, 3, a.track_get_key_time(2, 3) + 0.05)
	var before: Array = Fixtures.dump(a)
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_ne(reset.error, OK, "Reset is refused after a key moved by hand")
	assert_has(reset.message, "A:p2", "the track moved by hand is named")
	var beat: DragimationOutcome = BeatEdits.move_beat(a, 1, 0.5)
	assert_ne(beat.error, OK, "a beat move is refused too")
	assert_eq(Fixtures.dump(a), before, "nothing moved")
	assert_eq(a.get_meta(DragimationTiming.META_KEY), data, "the record as it was")


func test_a_scoped_beat_on_a_shared_key_set_and_its_undo_are_exact() -> void:
	var a: Animation = _alike(3, 6)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 4.0])).value)
	var record_before: Dictionary = (
		(a.get_meta(DragimationTiming.META_KEY) as Dictionary).duplicate(true)
	)
	var before: Array = _bits_of(a)
	var scope: PassOptions = Fixtures.options({"scope": PackedInt32Array([1])})
	var moved: DragimationOutcome = BeatEdits.move_beat(a, 2, 1.9, scope)
	assert_eq(moved.error, OK, moved.message)
	if moved.error != OK:
		return
	TimingPass.apply(a, moved.value)
	var after: Array = _bits_of(a)
	assert_ne(after[1], before[1], "the track in scope moved")
	for t: int in [0, 2, 3]:
		assert_eq(after[t], before[t], "track %d out of scope keeps every key's bits" % t)
	var data: Dictionary = a.get_meta(DragimationTiming.META_KEY)
	assert_ne(data.tracks[1].keys, data.tracks[0].keys, "the moved track has its own key set")
	assert_eq(data.tracks[0].keys, data.tracks[2].keys, "the others still share theirs")
	var reset_one: DragimationOutcome = BeatEdits.reset_beat(a, 2, scope)
	assert_eq(reset_one.error, OK, reset_one.message)
	TimingPass.apply(a, reset_one.value)
	TimingPass.revert(a, reset_one.value)
	TimingPass.revert(a, moved.value)
	assert_eq(_bits_of(a), before, "two undos give every key back bit for bit")
	assert_eq(a.get_meta(DragimationTiming.META_KEY), record_before, "and the record")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(_bits_of(a), _bits_of(_alike(3, 6)), "Reset gives the authored keys bit for bit")


func test_keys_added_to_one_track_of_a_shared_key_set_leave_the_others() -> void:
	var a: Animation = _alike(3, 6)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 3.3])).value)
	var before: Array = _bits_of(a)
	# Held at source 1.2 s from playback 1.2 to 1.7 s, on track 1 and the
	# bezier track only, with acted in-betweens.
	var hold: DragimationTimeMap = Fixtures.time_map([0.0, 1.2, 1.2, 3.3], [0.0, 1.2, 1.7, 3.8])
	var planned: DragimationOutcome = (
		TimingPass
		. plan(
			a,
			hold,
			(
				Fixtures
				. options(
					{
						"scope": PackedInt32Array([1, 3]),
						"holds": PackedFloat64Array([1.2]),
						"inbetweens": 0.0,
					}
				)
			)
		)
	)
	assert_eq(planned.error, OK, planned.message)
	if planned.error != OK:
		return
	TimingPass.apply(a, planned.value)
	assert_gt(a.track_get_key_count(1), 6, "the held track got keys")
	var after: Array = _bits_of(a)
	assert_eq(after[0], before[0], "track 0 keeps every key's bits")
	assert_eq(after[2], before[2], "track 2 keeps every key's bits")
	# The record through the text a scene stores it as, then read back.
	var stored: Variant = str_to_var(var_to_str(a.get_meta(DragimationTiming.META_KEY)))
	a.set_meta(DragimationTiming.META_KEY, stored)
	var read: DragimationOutcome = DragimationTiming.read(a)
	assert_eq(read.error, OK, read.message)
	var checked: DragimationOutcome = (read.value as DragimationTiming).check(a)
	assert_true(checked.is_ok(), "the record matches the keys: %s" % checked.message)
	var data: Dictionary = a.get_meta(DragimationTiming.META_KEY)
	assert_eq(data.tracks[0].keys, data.tracks[2].keys, "tracks 0 and 2 still share a key set")
	assert_ne(data.tracks[1].keys, data.tracks[0].keys, "track 1 has its own")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(_bits_of(a), _bits_of(_alike(3, 6)), "Reset removes the added keys, bit for bit")


func test_reset_is_exact_at_odd_times_and_handles() -> void:
	var a: Animation = Animation.new()
	a.length = 2.0
	var value: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(value, "A:before_zero")
	for time: float in [-0.5, -1e-30, 0.0, 1e6, 3.4e38]:
		a.track_insert_key(value, time, time)
	var bezier: int = a.add_track(Animation.TYPE_BEZIER)
	a.track_set_path(bezier, "A:position:x")
	var handles: Array = [
		[Vector2(-1e-40, 1.0), Vector2(3.0e38, -2.0)],
		[Vector2(-0.0, 0.0), Vector2(1.0 / 3.0, 0.5)],
		[Vector2(-7e5, 2.0), Vector2(1e-7, 0.0)],
	]
	for k: int in 3:
		a.bezier_track_insert_key(bezier, 0.1 + 0.7 * k + 1e-9 * k, k, handles[k][0], handles[k][1])
	var moving: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(moving, "A:moving")
	for k: int in 5:
		a.track_insert_key(moving, 0.4 * k + 1.0 / 7.0, k)
	var authored: Array = _bits_of(a)
	var dump: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 1.6, 2.4])
	for scope: PackedInt32Array in [PackedInt32Array([2]), PackedInt32Array([1, 2])]:
		var planned: DragimationOutcome = TimingPass.plan(a, m, Fixtures.options({"scope": scope}))
		assert_eq(planned.error, OK, planned.message)
		if planned.error != OK:
			return
		TimingPass.apply(a, planned.value)
		assert_eq(_bits_of(a)[0], authored[0], "the track out of scope keeps its odd times")
		var reset: DragimationOutcome = TimingPass.reset_all(a)
		assert_eq(reset.error, OK, reset.message)
		TimingPass.apply(a, reset.value)
		assert_eq(_bits_of(a), authored, "Reset is bit for bit, handles included (%s)" % scope)
		assert_eq(Fixtures.dump(a), dump, "values and the length as authored (%s)" % scope)


# a refused everywhere, with nothing changed and no engine error.
func _assert_refused_everywhere(a: Animation, m: DragimationTimeMap, label: String) -> void:
	RefusedRecord.assert_refused(self, a, m, label)


func _timed(m: DragimationTimeMap) -> Animation:
	var a: Animation = Fixtures.every_track_kind()
	TimingPass.apply(a, TimingPass.plan(a, m).value)
	return a


# alike value tracks A:p0.. keyed count times at the same times, and one
# bezier track at them.
func _alike(alike: int, count: int) -> Animation:
	var a: Animation = Animation.new()
	a.length = 3.0
	for t: int in alike:
		var track: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(track, "A:p%d" % t)
		for k: int in count:
			a.track_insert_key(track, 3.0 * k / count, float(k))
	var b: int = a.add_track(Animation.TYPE_BEZIER)
	a.track_set_path(b, "A:position:y")
	for k: int in count:
		a.bezier_track_insert_key(
			b, 3.0 * k / count, k, Vector2(-0.01 * k, 0.1), Vector2(0.02, -0.1)
		)
	return a


# Per track: each key's time bits, and a bezier key's handle x bits.
func _bits_of(a: Animation) -> Array:
	var out: Array = []
	for t: int in a.get_track_count():
		var bits: PackedFloat64Array = PackedFloat64Array()
		for k: int in a.track_get_key_count(t):
			bits.append(a.track_get_key_time(t, k))
			if a.track_get_type(t) == Animation.TYPE_BEZIER:
				bits.append(a.bezier_track_get_key_in_handle(t, k).x)
				bits.append(a.bezier_track_get_key_out_handle(t, k).x)
		out.append(bits.to_byte_array().to_int64_array())
	out.append(PackedFloat64Array([a.length]).to_byte_array().to_int64_array())
	return out
