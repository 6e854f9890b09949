extends "res://tests/runner/test_case.gd"
## The timing kept in an animation's metadata: recorded by every pass,
## composed, reset exactly, saved and reloaded as plain data, refused when
## the keys changed since; one step to apply and one to take back.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const RecordFormats := preload("res://tests/support/record_formats.gd")
const RefusedRecord := preload("res://tests/support/refused_record.gd")
const SAVED: String = "user://dragimation_test_timing.tres"


func after_each() -> void:
	super.after_each()
	if FileAccess.file_exists(SAVED):
		DirAccess.remove_absolute(ProjectSettings.globalize_path(SAVED))


func test_no_record_is_an_empty_timing_of_the_keys() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var read: DragimationOutcome = DragimationTiming.read(a)
	assert_true(read.is_ok(), read.message)
	var timing: DragimationTiming = read.value
	assert_true(timing.is_empty())
	assert_eq(timing.tracks.size(), a.get_track_count())
	assert_eq(timing.tracks[1].original, Fixtures.times(a, 1))
	assert_eq(timing.to_time_map_file().source, [0.0, 3.0], "the identity over the clip")
	assert_eq(timing.to_time_map_file().playback, [0.0, 3.0])
	timing.store_in(a)
	assert_false(a.has_meta(DragimationTiming.META_KEY), "an empty timing stores nothing")


func test_a_pass_records_and_one_step_takes_it_back() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var planned: DragimationOutcome = TimingPass.plan(
		a, m, Fixtures.options({"technique": "drag", "settings": {"k": 0.5}})
	)
	assert_eq(planned.error, OK, planned.message)
	assert_eq(Fixtures.dump(a), before, "planning changes nothing")
	assert_false(a.has_meta(DragimationTiming.META_KEY))
	TimingPass.apply(a, planned.value)
	var read: DragimationOutcome = DragimationTiming.read(a)
	assert_true(read.is_ok(), read.message)
	var timing: DragimationTiming = read.value
	assert_eq(timing.passes.size(), 1)
	assert_eq(timing.passes[0].technique, "drag")
	assert_eq(timing.passes[0].settings, {"k": 0.5})
	assert_true(timing.passes[0].scope.is_empty(), "every track in scope")
	assert_eq(timing.map_for().get_source(), m.get_source())
	assert_true(timing.check(a).is_ok(), timing.check(a).message)
	_assert_keys_follow(a, timing)
	TimingPass.revert(a, planned.value)
	assert_eq(Fixtures.dump(a), before, "undo gives back every key")
	assert_false(a.has_meta(DragimationTiming.META_KEY), "and the record as it was (none)")


func test_successive_timings_compose() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var maps: Array[DragimationTimeMap] = [
		Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9]),
		Fixtures.time_map([0.0, 0.5, 2.9], [0.0, 1.5, 2.0]),
		Fixtures.time_map([0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 1.5, 2.5]),
	]
	for m: DragimationTimeMap in maps:
		var planned: DragimationOutcome = TimingPass.plan(a, m)
		assert_eq(planned.error, OK, planned.message)
		TimingPass.apply(a, planned.value)
	var timing: DragimationTiming = DragimationTiming.read(a).value
	assert_eq(timing.passes.size(), 3)
	assert_true(timing.check(a).is_ok(), timing.check(a).message)
	_assert_keys_follow(a, timing)
	var map: DragimationTimeMap = timing.map_for()
	assert_almost_eq(map.playback_at(3.0), a.length, 1e-6, "the clip's length too (32-bit)")


func test_identity_records_nothing() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var planned: DragimationOutcome = TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 3.0]))
	assert_eq(planned.error, OK, planned.message)
	assert_false(planned.value.moves)
	TimingPass.apply(a, planned.value)
	assert_false(a.has_meta(DragimationTiming.META_KEY))
	assert_eq(Fixtures.dump(a), before)


func test_reset_puts_every_key_back_exactly() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	for m: DragimationTimeMap in [
		Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 3.0]),
		Fixtures.time_map([0.0, 2.5, 3.0], [0.0, 0.7, 4.1]),
	]:
		var planned: DragimationOutcome = TimingPass.plan(
			a, m, Fixtures.options({"technique": "drag", "snap_step": 1.0 / 30.0})
		)
		assert_eq(planned.error, OK, planned.message)
		TimingPass.apply(a, planned.value)
	assert_ne(Fixtures.dump(a), before)
	var moved: Array = Fixtures.dump(a)
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), before, "keys, bezier handles and length back exactly")
	assert_false(a.has_meta(DragimationTiming.META_KEY))
	TimingPass.revert(a, reset.value)
	assert_eq(Fixtures.dump(a), moved, "the reset is one undo step")
	assert_true(a.has_meta(DragimationTiming.META_KEY))
	var none: DragimationOutcome = TimingPass.reset_all(Fixtures.every_track_kind())
	assert_eq(none.error, ERR_DOES_NOT_EXIST)
	assert_has(none.message, "no recorded timing")


func test_the_record_is_plain_data_and_survives_saving() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var planned: DragimationOutcome = TimingPass.plan(
		a,
		Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 3.0]),
		Fixtures.options({"technique": "scrub"})
	)
	TimingPass.apply(a, planned.value)
	var text: String = var_to_str(a.get_meta(DragimationTiming.META_KEY))
	for word: String in ["Object", "Resource", "Script", "res://"]:
		assert_false(text.contains(word), "no %s in the record" % word)
	_assert_plain(a.get_meta(DragimationTiming.META_KEY))
	assert_eq(ResourceSaver.save(a, SAVED), OK)
	var back: Animation = ResourceLoader.load(SAVED, "", ResourceLoader.CACHE_MODE_IGNORE)
	var read: DragimationOutcome = DragimationTiming.read(back)
	assert_true(read.is_ok(), read.message)
	var timing: DragimationTiming = read.value
	assert_eq(timing.passes[0].technique, "scrub")
	assert_true(
		timing.check(back).is_ok(), "the reloaded keys match: " + timing.check(back).message
	)
	var reset: DragimationOutcome = TimingPass.reset_all(back)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(back, reset.value)
	# A reload makes its own audio stream; everything else must be as authored.
	assert_eq(
		_without_streams(back), _without_streams(Fixtures.every_track_kind()), "reset after reload"
	)


func test_changed_keys_are_refused_or_restart_on_request() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 2.0])
	assert_true(DragimationTiming.read(a).value.check(a).is_ok(), "no record")
	TimingPass.apply(a, TimingPass.plan(a, m).value)
	assert_true(DragimationTiming.read(a).value.check(a).is_ok(), "it fits")
	a.track_insert_key(0, 0.5, Color.WHITE)
	assert_has(
		DragimationTiming.read(a).value.check(a).message,
		"added or removed on track 0",
		"the one record check the command line words its own refusal with"
	)
	var changed: Array = Fixtures.dump(a)
	var meta: Variant = a.get_meta(DragimationTiming.META_KEY).duplicate(true)
	var refused: DragimationOutcome = TimingPass.plan(a, m)
	assert_eq(refused.error, ERR_INVALID_DATA)
	assert_has(refused.message, "added or removed on track 0")
	assert_has(refused.message, "restart the timing")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, ERR_INVALID_DATA)
	assert_has(reset.message, "added or removed")
	assert_eq(Fixtures.dump(a), changed, "nothing moved")
	assert_eq(a.get_meta(DragimationTiming.META_KEY), meta, "the record kept")
	var restarted: DragimationOutcome = TimingPass.plan(a, m, Fixtures.options({"restart": true}))
	assert_eq(restarted.error, OK, restarted.message)
	assert_has(restarted.value.note, "dropped")
	TimingPass.apply(a, restarted.value)
	var timing: DragimationTiming = DragimationTiming.read(a).value
	assert_eq(timing.passes.size(), 1, "a new timing")
	assert_eq(timing.tracks[0].original.size(), 4, "from the keys as they were")
	TimingPass.revert(a, restarted.value)
	assert_eq(a.get_meta(DragimationTiming.META_KEY), meta, "undo brings the old record back")
	# A renamed node keeps its timing; a track is known by path and type.
	var renamed: Animation = Fixtures.every_track_kind()
	TimingPass.apply(renamed, TimingPass.plan(renamed, m).value)
	renamed.track_set_path(1, "Renamed")
	var again: DragimationOutcome = TimingPass.plan(
		renamed, Fixtures.time_map([0.0, 2.0], [0.0, 2.5])
	)
	assert_eq(again.error, OK, again.message)
	TimingPass.apply(renamed, again.value)
	var followed: DragimationTiming = DragimationTiming.read(renamed).value
	assert_eq(followed.tracks[1].path, "Renamed", "the record follows the rename")
	assert_true(followed.passes[1].scope.is_empty(), "every track")
	var retyped: Animation = Fixtures.every_track_kind()
	TimingPass.apply(retyped, TimingPass.plan(retyped, m).value)
	var data: Dictionary = retyped.get_meta(DragimationTiming.META_KEY).duplicate(true)
	data.tracks[1].type = Animation.TYPE_SCALE_3D
	retyped.set_meta(DragimationTiming.META_KEY, data)
	assert_has(TimingPass.plan(retyped, m).message, "added or removed on track 3")
	# A key moved by hand counts as a change too.
	var b: Animation = Fixtures.every_track_kind()
	TimingPass.apply(b, TimingPass.plan(b, m).value)
	b.track_set_key_time(1, 0, 0.05)
	assert_has(TimingPass.plan(b, m).message, "moved since")


func test_malformed_records_are_refused() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 2.0])
	var good: Animation = Fixtures.every_track_kind()
	TimingPass.apply(good, TimingPass.plan(good, m).value)
	var data: Dictionary = good.get_meta(DragimationTiming.META_KEY)
	# The track arrays' own checks, on the format that stored them in each
	# track's entry (format 6 decodes its key sets into the same checks).
	var five: Dictionary = RecordFormats.as_format_five(data)
	var bad_map: Dictionary = five.duplicate(true)
	bad_map.version = 2
	bad_map.timings[0] = {
		"source": PackedFloat64Array([0.0, 3.0]), "playback": PackedFloat64Array([0.0, 0.0])
	}
	var nan_track: Dictionary = five.duplicate(true)
	nan_track.tracks[1].now[0] = NAN
	var short_track: Dictionary = five.duplicate(true)
	short_track.tracks[1].original = PackedInt64Array([0])
	var nan_bits: Dictionary = five.duplicate(true)
	nan_bits.tracks[5].in_x = PackedFloat64Array([NAN, 0.0, 0.0]).to_byte_array().to_int64_array()
	var float_times: Dictionary = five.duplicate(true)
	float_times.tracks[1].original = PackedFloat64Array(Fixtures.times(good, 1))
	var no_passes: Dictionary = data.duplicate(true)
	no_passes.passes = []
	var cases: Dictionary = {
		"not a dictionary": "timing",
		"format": _with(data, "format", "other"),
		"version": _with(data, "version", 7),
		"length": _with(data, "original_length", NAN),
		"map": bad_map,
		"tracks type": _with(data, "tracks", {}),
		"nan": nan_track,
		"sizes": short_track,
		"nan bits": nan_bits,
		"times not as bits": float_times,
		"passes": no_passes,
		"empty": {},
	}
	for label: String in cases:
		var a: Animation = Fixtures.every_track_kind()
		a.set_meta(DragimationTiming.META_KEY, cases[label])
		var before: Array = Fixtures.dump(a)
		var read: DragimationOutcome = DragimationTiming.read(a)
		assert_eq(read.error, ERR_INVALID_DATA, label)
		assert_has(read.message, "not valid", label)
		var refused: DragimationOutcome = TimingPass.plan(a, m)
		assert_eq(refused.error, ERR_INVALID_DATA, label)
		assert_has(refused.message, "not valid", label)
		assert_eq(Fixtures.dump(a), before, label + ": nothing moved")
		assert_ne(TimingPass.reset_all(a).error, OK, label)
		var beat: DragimationOutcome = BeatEdits.move_beat(a, 0, 0.1)
		assert_eq(beat.error, ERR_INVALID_DATA, label)
		assert_has(beat.message, "not valid", label)


func test_scope_keeps_other_tracks_exactly() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var before: Array = Fixtures.dump(a)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 0.5, 3.0])
	var scope: PackedInt32Array = PackedInt32Array([1, 5])
	var planned: DragimationOutcome = TimingPass.plan(
		a, m, Fixtures.options({"scope": scope, "technique": "drag"})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	var after: Array = Fixtures.dump(a)
	for t: int in a.get_track_count():
		if t in scope:
			assert_ne(after[3 + t], before[3 + t], "track %d retimed" % t)
		else:
			assert_eq(after[3 + t], before[3 + t], "track %d kept key for key" % t)
	var timing: DragimationTiming = DragimationTiming.read(a).value
	assert_eq(timing.passes[0].scope, PackedStringArray(["Node3D", "Node:position:x"]))
	assert_true(timing.check(a).is_ok(), timing.check(a).message)
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), before)


func test_a_saved_timing_reused_on_another_clip() -> void:
	var walk: Animation = _five_keys()
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 0.3, 2.0])
	TimingPass.apply(walk, TimingPass.plan(walk, m).value)
	var file: Dictionary = DragimationTiming.read(walk).value.to_time_map_file()
	var saved: DragimationTimeMap = DragimationTimeMap.new()
	assert_eq(
		saved.from_dictionary(JSON.parse_string(JSON.stringify(file))),
		OK,
		saved.get_error_message()
	)
	var run: Animation = _five_keys()
	run.track_set_path(0, "Other:position")
	var planned: DragimationOutcome = TimingPass.plan(
		run, saved, Fixtures.options({"technique": "reuse"})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(run, planned.value)
	assert_eq(Fixtures.times(run, 0), Fixtures.times(walk, 0), "the family shares the timing")


func test_re_acting_a_part_replaces_only_that_range() -> void:
	var a: Animation = _five_keys()
	var first: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 0.4, 2.4])
	TimingPass.apply(a, TimingPass.plan(a, first).value)
	var now: PackedFloat64Array = Fixtures.times(a, 0)
	assert_eq(now, PackedFloat64Array([0.0, 0.2, 0.4, 1.4, 2.4]))
	# A performance over the clip's current [0.4, 1.4] only, as the
	# performances record it (wall clock 10..11.5 s).
	var part: DragimationTimeMap = DragimationTimeMap.new()
	for tuple: Array in [[0.4, 10.0], [0.9, 10.8], [1.4, 11.5]]:
		assert_eq(part.add(tuple[0], tuple[1]), OK)
	assert_eq(part.finalize(0.0, a.length, 1.0), OK, part.get_error_message())
	var planned: DragimationOutcome = TimingPass.plan(
		a, part, Fixtures.options({"technique": "scrub"})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	var after: PackedFloat64Array = Fixtures.times(a, 0)
	assert_eq(after[0], now[0], "keys before the range stay exactly")
	assert_eq(after[1], now[1])
	assert_eq(after[2], now[2], "the range's first key stays")
	assert_almost_eq(after[3], 1.9, 1e-12, "the range's end takes the new acting")
	assert_almost_eq(after[4], 2.9, 1e-12, "keys after shift by the range's change (+0.5 s)")
	_assert_keys_follow(a, DragimationTiming.read(a).value)


func test_a_loop_acted_across_its_seam_keeps_its_length() -> void:
	var a: Animation = _five_keys()
	a.loop_mode = Animation.LOOP_LINEAR
	# From source 1.5 over the seam to 0.5: the last quarter slow, the first fast.
	var acted: DragimationOutcome = TimeMapOps.wrap_seam(
		PackedFloat64Array([1.5, 2.0, 0.5]), PackedFloat64Array([3.0, 4.0, 4.25]), a.length, 1.0
	)
	assert_eq(acted.error, OK, acted.message)
	var kept: DragimationOutcome = TimeMapOps.keep_length(acted.value, a.length)
	assert_eq(kept.error, OK, kept.message)
	var planned: DragimationOutcome = TimingPass.plan(
		a, kept.value, Fixtures.options({"technique": "drag"})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	assert_eq(a.length, 2.0, "the loop keeps its length")
	# Unscaled: 0.5 -> 0.25, 1.5 -> 1.25, 2.0 -> 2.25; scaled by 2 / 2.25.
	var expected: Array = [0.0, 0.25, 0.75, 1.25, 2.25]
	for k: int in 5:
		assert_almost_eq(Fixtures.times(a, 0)[k], expected[k] * 2.0 / 2.25, 1e-9, "key %d" % k)


func test_random_passes_then_reset_give_back_every_key() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 1512
	var applied: int = 0
	var refused: int = 0
	for trial: int in 30:
		var a: Animation = Fixtures.every_track_kind()
		var before: Array = Fixtures.dump(a)
		for i: int in rng.randi_range(1, 5):
			var length: float = a.length
			var source: Array = [0.0]
			var playback: Array = [0.0]
			for j: int in rng.randi_range(1, 6):
				source.append(minf(length, source[-1] + rng.randf_range(0.0, length / 2.0)))
				playback.append(playback[-1] + rng.randf_range(0.05, length / 2.0))
			var options: Dictionary = {"technique": "random"}
			if rng.randf() < 0.3:
				options["scope"] = PackedInt32Array([1, 2, 5])
			if rng.randf() < 0.3:
				options["inbetweens"] = rng.randf_range(0.0, 0.05)
			if rng.randf() < 0.3:
				options["snap_step"] = 1.0 / 30.0
			var state: Array = Fixtures.dump(a)
			var planned: DragimationOutcome = TimingPass.plan(
				a, Fixtures.time_map(source, playback), Fixtures.options(options)
			)
			if planned.error != OK:
				refused += 1
				assert_eq(Fixtures.dump(a), state, "a refused pass changes nothing")
				continue
			TimingPass.apply(a, planned.value)
			applied += 1
			var timing: DragimationTiming = DragimationTiming.read(a).value
			assert_true(timing.check(a).is_ok(), "trial %d: %s" % [trial, timing.check(a).message])
		if not a.has_meta(DragimationTiming.META_KEY):
			continue
		var moved: Array = Fixtures.dump(a)
		var reset: DragimationOutcome = TimingPass.reset_all(a)
		assert_eq(reset.error, OK, reset.message)
		TimingPass.apply(a, reset.value)
		assert_eq(Fixtures.dump(a), before, "trial %d: reset gives back every key" % trial)
		TimingPass.revert(a, reset.value)
		assert_eq(Fixtures.dump(a), moved, "trial %d: and its undo the timed keys" % trial)
	assert_gt(applied, 40, "most passes applied (%d refused)" % refused)


func test_a_packed_timing_reads_back_exactly_within_the_tolerance() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 77
	var source: Array = [0.0]
	var playback: Array = [0.0]
	for i: int in 3000:
		var hold: bool = rng.randf() < 0.05
		source.append(source[-1] + (0.0 if hold else rng.randf_range(1e-6, 1e-3)))
		playback.append(playback[-1] + rng.randf_range(1e-4, 2e-3))
	source[-1] = 3.0
	var m: DragimationTimeMap = Fixtures.time_map(source, playback)
	var a: Animation = Fixtures.every_track_kind()
	var planned: DragimationOutcome = TimingPass.plan(a, m)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	var kept: DragimationTimeMap = DragimationTiming.read(a).value.map_for()
	var data: Dictionary = a.get_meta(DragimationTiming.META_KEY)
	assert_eq(data.version, 6)
	assert_eq(typeof(data.timings[0].data), TYPE_STRING, "a timing is packed")
	assert_eq(ResourceSaver.save(a, SAVED), OK)
	var back: Animation = ResourceLoader.load(SAVED, "", ResourceLoader.CACHE_MODE_IGNORE)
	var read: DragimationOutcome = DragimationTiming.read(back)
	assert_true(read.is_ok(), read.message)
	var again: DragimationTimeMap = read.value.map_for()
	assert_eq(again.get_source(), kept.get_source(), "every source time bit for bit")
	assert_eq(again.get_playback(), kept.get_playback(), "every playback time bit for bit")
	var worst: float = 0.0
	for x: float in PackedFloat64Array(source) + again.get_source():
		worst = maxf(worst, absf(again.playback_at(x) - m.playback_at(x)))
	assert_true(
		worst <= DragimationTiming.TOLERANCE, "within the tolerance of the unsimplified map"
	)
	assert_lt(data.timings[0].data.length(), 3000 * 8, "packed smaller than its times as text")


func test_a_damaged_packed_timing_is_refused_and_changes_nothing() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var good: Animation = Fixtures.every_track_kind()
	TimingPass.apply(good, TimingPass.plan(good, m).value)
	var data: Dictionary = good.get_meta(DragimationTiming.META_KEY)
	var entry: Dictionary = data.timings[0]
	var text: String = entry.data
	var stream: PackedByteArray = Marshalls.base64_to_raw(text)
	var longer: PackedByteArray = stream.duplicate()
	longer.append(0)
	var first: PackedByteArray = stream.duplicate()
	first[0] = 1
	var cases: Dictionary = {
		"cut short": _checked({"data": text.left(text.length() - 4)}),
		"garbled": {"data": text.left(2) + ("A" if text[2] != "A" else "B") + text.substr(3)},
		"count too high": {"count": entry.count + 1},
		"count too low": {"count": entry.count - 1},
		"count not a number": {"count": "4"},
		"no check": {"check": null},
		"not base64": _checked({"data": "!!!!"}),
		"bytes after the last tuple": _checked({"data": Marshalls.raw_to_base64(longer)}),
		"not started as a coded timing": _checked({"data": Marshalls.raw_to_base64(first)}),
		"more tuples than its bytes hold": {"count": 1000000},
	}
	_assert_refused(data, m, cases)


func test_a_damaged_packed_timing_of_format_four_is_refused_and_changes_nothing() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0, 3.0], [0.0, 0.4, 2.4, 2.9])
	var good: Animation = Fixtures.every_track_kind()
	TimingPass.apply(good, TimingPass.plan(good, m).value)
	var kept: DragimationTimeMap = DragimationTiming.read(good).value.map_for()
	var data: Dictionary = (good.get_meta(DragimationTiming.META_KEY) as Dictionary).duplicate(true)
	data.version = 4
	data.timings = [_format_four(kept)]
	var entry: Dictionary = data.timings[0]
	var text: String = entry.data
	var cases: Dictionary = {
		"cut short": {"data": text.left(text.length() - 4)},
		"garbled": {"data": text.left(2) + ("A" if text[2] != "A" else "B") + text.substr(3)},
		"count too high": {"count": entry.count + 1},
		"count too low": {"count": entry.count - 1},
		"bytes not a number": {"bytes": "12"},
		"no check": {"check": null},
		"not base64": _checked({"data": "!!!!"}),
		"source decreasing": _packed([0.0, 2.0, 1.0, 3.0], [0.0, 1.0, 2.0, 3.0]),
		"playback not increasing": _packed([0.0, 1.0, 2.0, 3.0], [0.0, 1.0, 1.0, 3.0]),
		"not finite": _packed([0.0, INF], [0.0, 1.0]),
		"bytes after the last tuple": _packed([0.0, 3.0], [0.0, 2.0], PackedByteArray([0])),
		"a raw code with bits": _packed([0.0, 3.0], [0.0, 2.0], PackedByteArray(), 11),
	}
	_assert_refused(data, m, cases)


func test_records_of_format_four_are_still_read() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 1.0, 3.0], [0.0, 2.0, 2.5, 3.0])
	_assert_read_in_format(
		m, 4, func(kept: DragimationTimeMap) -> Dictionary: return _format_four(kept)
	)


func test_records_of_format_two_are_still_read() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 3.0])
	_assert_read_in_format(
		m,
		2,
		func(kept: DragimationTimeMap) -> Dictionary:
			return {"source": kept.get_source(), "playback": kept.get_playback()}
	)


func test_records_of_format_three_are_still_read() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 1.0, 3.0], [0.0, 2.0, 2.5, 3.0])
	# Format 3 packed its times on grids of 1e-7, 1e-9 and 1e-11 s.
	var kept_now: DragimationTimeMap = _kept_after(Fixtures.every_track_kind(), m)
	assert_ne(
		Marshalls.base64_to_raw(kept_now.pack(1e-7)),
		Marshalls.base64_to_raw(kept_now.pack(1e-5)),
		"the grids tell the formats apart"
	)
	_assert_read_in_format(
		m,
		3,
		func(kept: DragimationTimeMap) -> Dictionary:
			var stream: PackedByteArray = Marshalls.base64_to_raw(kept.pack(1e-7))
			return _checked(
				{
					"count": kept.size(),
					"bytes": stream.size(),
					"data":
					Marshalls.raw_to_base64(stream.compress(FileAccess.COMPRESSION_DEFLATE)),
				}
			)
	)


# The timing a pass of m leaves in a (applied to it).
func _kept_after(a: Animation, m: DragimationTimeMap) -> DragimationTimeMap:
	TimingPass.apply(a, TimingPass.plan(a, m).value)
	return DragimationTiming.read(a).value.map_for()


# A pass of m over a clip, its record written again as format version with
# the timing that timing_of(kept map) gives: it reads back as the same map,
# checks against the keys, and Reset puts every key back as authored.
func _assert_read_in_format(m: DragimationTimeMap, version: int, timing_of: Callable) -> void:
	var a: Animation = Fixtures.every_track_kind()
	var authored: Array = Fixtures.dump(a)
	var kept: DragimationTimeMap = _kept_after(a, m)
	var data: Dictionary = RecordFormats.as_format_five(a.get_meta(DragimationTiming.META_KEY))
	data.version = version
	data.timings = [timing_of.call(kept)]
	a.set_meta(DragimationTiming.META_KEY, data)
	var read: DragimationOutcome = DragimationTiming.read(a)
	assert_true(read.is_ok(), "format %d: %s" % [version, read.message])
	if not read.is_ok():
		return
	assert_eq(read.value.map_for().get_source(), kept.get_source(), "format %d" % version)
	assert_eq(read.value.map_for().get_playback(), kept.get_playback(), "format %d" % version)
	assert_true(read.value.check(a).is_ok(), read.value.check(a).message)
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), authored, "reset from format %d" % version)


# Each case merged into timing 0 of data is refused everywhere, naming
# timing map 0, and changes nothing.
func _assert_refused(data: Dictionary, m: DragimationTimeMap, cases: Dictionary) -> void:
	for label: String in cases:
		var bad: Dictionary = data.duplicate(true)
		bad.timings[0].merge(cases[label], true)
		var a: Animation = Fixtures.every_track_kind()
		TimingPass.apply(a, TimingPass.plan(a, m).value)
		a.set_meta(DragimationTiming.META_KEY, bad)
		RefusedRecord.assert_refused(self, a, m, label, "timing map 0")


# map's timing entry as format 4 wrote it (its varint stream, deflated).
func _format_four(map: DragimationTimeMap) -> Dictionary:
	var stream: PackedByteArray = Marshalls.base64_to_raw(map.pack(1e-5))
	return _checked(
		{
			"count": map.size(),
			"bytes": stream.size(),
			"data": Marshalls.raw_to_base64(stream.compress(FileAccess.COMPRESSION_DEFLATE)),
		}
	)


# A packed timing entry of source and playback, written here as the format
# 4 says (independently of the codec): every time raw (code 3 and its 8
# bytes), then extra; raw_code replaces the raw code.
func _packed(
	source: Array, playback: Array, extra: PackedByteArray = PackedByteArray(), raw_code: int = 3
) -> Dictionary:
	var stream: PackedByteArray = PackedByteArray()
	for t: float in source + playback:
		stream.append(raw_code)
		var raw: PackedByteArray = PackedByteArray()
		raw.resize(8)
		raw.encode_double(0, t)
		stream.append_array(raw)
	stream.append_array(extra)
	var entry: Dictionary = {
		"count": source.size(),
		"bytes": stream.size(),
		"data": Marshalls.raw_to_base64(stream.compress(FileAccess.COMPRESSION_DEFLATE)),
	}
	return _checked(entry)


func _checked(entry: Dictionary) -> Dictionary:
	entry["check"] = (entry.data as String).sha256_text().left(16)
	return entry


func _assert_keys_follow(a: Animation, timing: DragimationTiming) -> void:
	for t: int in a.get_track_count():
		var map: DragimationTimeMap = timing.map_for(PackedInt32Array([t]))
		var original: PackedFloat64Array = timing.tracks[t].original
		for k: int in original.size():
			# The kept timing is simplified within TOLERANCE per pass.
			assert_almost_eq(
				a.track_get_key_time(t, k),
				map.playback_at(original[k]),
				4.0 * DragimationTiming.TOLERANCE,
				"track %d key %d: playback_at(original) is its time now" % [t, k]
			)


func _assert_plain(value: Variant) -> void:
	match typeof(value):
		TYPE_DICTIONARY:
			for key: Variant in value:
				assert_eq(typeof(key), TYPE_STRING, "keys are strings")
				_assert_plain(value[key])
		TYPE_ARRAY:
			for item: Variant in value:
				_assert_plain(item)
		_:
			assert_has(
				[
					TYPE_STRING,
					TYPE_INT,
					TYPE_FLOAT,
					TYPE_BOOL,
					TYPE_PACKED_FLOAT64_ARRAY,
					TYPE_PACKED_INT64_ARRAY,
					TYPE_PACKED_INT32_ARRAY,
					TYPE_PACKED_STRING_ARRAY
				],
				typeof(value),
				"plain value %s" % value
			)


func _without_streams(a: Animation) -> Array:
	var out: Array = Fixtures.dump(a)
	for t: int in a.get_track_count():
		if a.track_get_type(t) == Animation.TYPE_AUDIO:
			for key: Array in out[3 + t][out[3 + t].size() - 1]:
				key[2][0] = null
	return out


func _with(data: Dictionary, key: String, value: Variant) -> Dictionary:
	var out: Dictionary = data.duplicate(true)
	out[key] = value
	return out


func _five_keys() -> Animation:
	var a: Animation = Animation.new()
	a.length = 2.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Ball:position")
	for i: int in 5:
		a.track_insert_key(t, 0.5 * i, Vector2(i, i * i))
	return a
