extends "res://tests/runner/test_case.gd"
## The kept timing's rules (docs/KEPT_TIMING.md) where they used to fail in
## combination: one named test per case found.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const TimingCodec := preload("res://addons/dragimation/kept_timing/timing_codec.gd")
const InbetweenKeys := preload("res://addons/dragimation/retime/inbetween_keys.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const RecordFormats := preload("res://tests/support/record_formats.gd")

var _held: float = NAN


# Snap to frames on a clip keyed at its end: the length snaps with its keys.
func test_a_snapped_timing_of_a_clip_keyed_at_its_end_is_applied() -> void:
	for end: float in [1.26, 1.24]:
		var a: Animation = _clip(1.0, [0.0, 0.5, 1.0])
		var planned: DragimationOutcome = TimingPass.plan(
			a, Fixtures.time_map([0.0, 1.0], [0.0, end]), Fixtures.options({"snap_step": 0.1})
		)
		assert_eq(planned.error, OK, "%s: %s" % [end, planned.message])
		TimingPass.apply(a, planned.value)
		assert_almost_eq(a.length, snappedf(end, 0.1), 1e-6, "the length on the frame grid")
		assert_almost_eq(Fixtures.times(a, 0)[2], a.length, 1e-6, "the last key ends the clip")


# A scoped timing that makes the clip faster, with an out-of-scope track keyed
# at the end (every rig keys the final pose), and one keyed past the end.
func test_a_scoped_faster_timing_keeps_the_other_tracks_and_the_length() -> void:
	for looped: bool in [false, true]:
		var a: Animation = _clip(2.0, [0.0, 1.0, 2.0])
		a.loop_mode = Animation.LOOP_LINEAR if looped else Animation.LOOP_NONE
		var t: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(t, "B:position")
		for time: float in [0.0, 1.0, 2.0, 2.5]:
			a.track_insert_key(t, time, Vector2(time, 0))
		var b: PackedFloat64Array = Fixtures.times(a, 1)
		for end: float in [1.0, 3.0]:
			var planned: DragimationOutcome = TimingPass.plan(
				a,
				Fixtures.time_map([0.0, 2.0], [0.0, end]),
				Fixtures.options({"scope": PackedInt32Array([0])})
			)
			assert_eq(planned.error, OK, planned.message)
			TimingPass.apply(a, planned.value)
			assert_eq(Fixtures.times(a, 1), b, "B keeps every key")
			assert_almost_eq(a.length, maxf(2.0, end), 1e-6, "the length B needs, or more")
			assert_almost_eq(Fixtures.times(a, 0)[2], end, 1e-9, "A timed")
			TimingPass.revert(a, planned.value)


# Re-acting a part of a loop with Keep the loop length: every key before it
# keeps its time exactly, the part comes out as acted, what follows absorbs.
func test_re_acting_a_part_of_a_loop_keeps_the_keys_before_it_and_its_acting() -> void:
	var a: Animation = _clip(2.0, [0.0, 0.5, 1.0, 1.5, 2.0])
	a.loop_mode = Animation.LOOP_LINEAR
	# The part from 0.5 to 1.0 s acted in 1.0 s (wall clock 10 to 11 s).
	var part: DragimationTimeMap = DragimationTimeMap.new()
	for tuple: Array in [[0.5, 10.0], [0.75, 10.5], [1.0, 11.0]]:
		assert_eq(part.add(tuple[0], tuple[1]), OK)
	assert_eq(part.finalize(0.0, a.length, 1.0), OK, part.get_error_message())
	var planned: DragimationOutcome = TimingPass.plan(
		a, part, Fixtures.options({"keep_length": true})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	var times: PackedFloat64Array = Fixtures.times(a, 0)
	assert_eq(times[0], 0.0)
	assert_eq(times[1], 0.5, "before the part: exactly")
	assert_almost_eq(times[2] - times[1], 1.0, 1e-9, "the part takes the 1.0 s acted")
	assert_almost_eq(times[3], 1.75, 1e-9, "what follows absorbs the change")
	assert_eq(a.length, 2.0, "the loop keeps its length")
	# Acted to the clip's end, nothing follows: the acted part is scaled.
	var b: Animation = _clip(2.0, [0.0, 0.5, 1.0, 1.5, 2.0])
	var to_end: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 1.0, 3.0])
	var kept: DragimationOutcome = TimeMapOps.keep_length(to_end, 2.0)
	assert_eq(kept.error, OK, kept.message)
	TimingPass.apply(b, TimingPass.plan(b, kept.value).value)
	assert_eq(Fixtures.times(b, 0)[2], 1.0, "before the acting: exactly")
	assert_almost_eq(Fixtures.times(b, 0)[3], 1.5, 1e-9, "the acted part scaled to fit")
	assert_eq(b.length, 2.0)


# A held pose holds every track in scope, bezier included (bezier tracks kept
# moving through a Shift pause).
func test_a_held_pose_holds_bezier_tracks_too() -> void:
	var a: Animation = _clip(2.0, [0.0, 2.0])
	var bz: int = a.add_track(Animation.TYPE_BEZIER)
	a.track_set_path(bz, "Ball:position:y")
	a.bezier_track_insert_key(bz, 0.0, 0.0, Vector2(-0.1, 0), Vector2(0.5, 20.0))
	a.bezier_track_insert_key(bz, 2.0, 100.0, Vector2(-0.5, -20.0), Vector2(0.1, 0))
	var pose: float = a.bezier_track_interpolate(bz, 1.0)
	# Held at source 1.0 s from playback 1.0 to 1.5 s.
	var map: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 1.5, 2.5])
	var planned: DragimationOutcome = TimingPass.plan(
		a, map, Fixtures.options({"holds": PackedFloat64Array([1.0])})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	for at: float in [1.0, 1.1, 1.25, 1.4, 1.5]:
		assert_almost_eq(a.bezier_track_interpolate(bz, at), pose, 1e-4, "held at %s s" % at)
		assert_almost_eq(a.value_track_interpolate(0, at), Vector2(1.0, 1.0), 1e-6)
	assert_almost_eq(a.bezier_track_interpolate(bz, 2.5), 100.0, 1e-4, "and on after it")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	TimingPass.apply(a, reset.value)
	assert_eq(a.track_get_key_count(bz), 2, "Reset removes the pair")


# Tracks are known by path and type: a track moved up in the track editor
# keeps its own timing and its Reset (Reset put one track's original times
# on another).
func test_reordered_tracks_keep_their_timing_and_their_reset() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var authored: Animation = Fixtures.every_track_kind()
	# One stream for both, so that their dumps compare.
	authored.audio_track_set_key_stream(7, 0, a.audio_track_get_key_stream(7, 0))
	var slow: DragimationTimeMap = Fixtures.time_map([0.0, 3.0], [0.0, 4.5])
	TimingPass.apply(
		a, TimingPass.plan(a, slow, Fixtures.options({"scope": PackedInt32Array([1])})).value
	)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 4.5], [0.0, 3.0])).value)
	var node3d: PackedFloat64Array = Fixtures.times(a, 1)
	for clip: Animation in [a, authored]:
		clip.track_move_to(1, 0)
		clip.track_swap(5, 6)
	assert_eq(str(a.track_get_path(0)), "Node3D", "moved to the top")
	var beats: DragimationOutcome = BeatEdits.beats(a, PackedInt32Array([0]))
	assert_eq(beats.value.playback, node3d, "its beats are its keys")
	assert_almost_eq(beats.value.map.playback_at(3.0), 3.0, 1e-9, "its timing: both passes")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.dump(a), Fixtures.dump(authored), "every track back to its own keys")


# Tracks added or removed since the timing are no reason to refuse: an added
# track joins as authored, a removed one is forgotten.
func test_tracks_added_or_removed_since_keep_the_others_timing() -> void:
	var a: Animation = _clip(2.0, [0.0, 1.0, 2.0])
	var second: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(second, "Post:position")
	a.track_insert_key(second, 1.0, Vector2.ONE)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 2.0], [0.0, 3.0])).value)
	a.remove_track(second)
	var added: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(added, "Late:position")
	a.track_insert_key(added, 0.7, Vector2.ONE)
	assert_true(DragimationTiming.read(a).value.check(a).is_ok(), "no change by hand")
	var again: DragimationOutcome = TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 1.5]))
	assert_eq(again.error, OK, again.message)
	TimingPass.apply(a, again.value)
	assert_almost_eq(Fixtures.times(a, 1)[0], 0.35, 1e-9, "the new track is timed from where it is")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.times(a, 0), PackedFloat64Array([0.0, 1.0, 2.0]), "the old track: authored")
	assert_eq(Fixtures.times(a, 1), PackedFloat64Array([0.7]), "the new one: as it was added")
	assert_eq(a.length, 2.0)


# A record edited by hand is checked strictly and refused, changing nothing
# (original times [0, 2, 2] made Reset drop a key; an original length of
# 1e300 gave an infinite length).
func test_a_hand_edited_record_is_refused() -> void:
	var good: Animation = _clip(2.0, [0.0, 1.0, 2.0])
	TimingPass.apply(good, TimingPass.plan(good, Fixtures.time_map([0.0, 2.0], [0.0, 3.0])).value)
	var data: Dictionary = good.get_meta(DragimationTiming.META_KEY)
	var cases: Dictionary = {
		"repeated original": ["original", PackedFloat64Array([0.0, 2.0, 2.0]), "strictly"],
		"unordered original": ["original", PackedFloat64Array([0.0, 2.0, 1.0]), "strictly"],
		"huge original": ["original", PackedFloat64Array([0.0, 1.0, 1e300]), "32-bit"],
		"huge length": ["original_length", 1e300, "32-bit"],
		"negative length": ["original_length", -1.0, "positive"],
		"int length": ["original_length", 2, "positive"],
		"now unordered": ["now", PackedFloat64Array([0.0, 3.0, 1.5]), "strictly"],
		"timing out of range": ["timing", 7, "timing"],
		"mask of 2": ["added", PackedInt32Array([0, 2, 0]), "marks"],
		"no passes": ["passes", [], "no timing"],
	}
	for label: String in cases:
		var a: Animation = _clip(2.0, [0.0, 1.0, 2.0])
		TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 2.0], [0.0, 3.0])).value)
		# Format 5 holds the arrays in each track's entry, where a hand edits
		# them; format 6's key sets go through the same checks once decoded.
		var edited: Dictionary = RecordFormats.as_format_five(data)
		var what: Array = cases[label]
		if what[0] in ["original_length", "passes"]:
			edited[what[0]] = what[1]
		elif what[0] == "original":
			edited.tracks[0].original = (
				(what[1] as PackedFloat64Array).to_byte_array().to_int64_array()
			)
		else:
			edited.tracks[0][what[0]] = what[1]
		a.set_meta(DragimationTiming.META_KEY, edited)
		var before: Array = Fixtures.dump(a)
		var read: DragimationOutcome = DragimationTiming.read(a)
		assert_eq(read.error, ERR_INVALID_DATA, label)
		assert_has(read.message, "not valid", label)
		assert_has(read.message, what[2], label)
		assert_ne(TimingPass.reset_all(a).error, OK, label + ": no reset")
		assert_ne(TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 2.0])).error, OK, label)
		assert_eq(Fixtures.dump(a), before, label + ": nothing changed")
		assert_eq(a.get_meta(DragimationTiming.META_KEY), edited, label + ": the record kept")


# A record of the first format (every pass's map, one composed map for all
# tracks), as users' scenes hold them, reads into the new form: each track's
# timing from the passes that named it.
func test_a_format_1_record_reads_into_the_new_form() -> void:
	var a: Animation = _clip(2.0, [0.0, 1.0, 2.0])
	var b: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(b, "B:position")
	for time: float in [0.0, 1.0, 2.0]:
		a.track_insert_key(b, time, Vector2(time, 0))
	# As format 1 left it after a pass on A only mapping 1 -> 0.5.
	a.track_set_key_time(0, 1, 0.5)
	var first: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 2.0])
	var pass_map: Dictionary = {
		"technique": "drag",
		"scope": PackedStringArray(["A:position"]),
		"settings": {"k": 0.5},
		"source": PackedFloat64Array([0.0, 1.0, 2.0]),
		"playback": PackedFloat64Array([0.0, 0.5, 2.0]),
	}
	var v1: Dictionary = {
		"format": "dragimation-timing",
		"version": 1,
		"original_length": 2.0,
		"source": PackedFloat64Array([0.0, 1.0, 2.0]),
		"playback": PackedFloat64Array([0.0, 0.5, 2.0]),
		"tracks":
		[
			_v1_track("A:position", first, PackedFloat64Array([0.0, 0.5, 2.0])),
			_v1_track("B:position", first, first),
		],
		"passes": [pass_map],
	}
	a.set_meta(DragimationTiming.META_KEY, v1)
	var read: DragimationOutcome = DragimationTiming.read(a)
	assert_eq(read.error, OK, read.message)
	var record: DragimationTiming = read.value
	assert_true(record.check(a).is_ok(), record.check(a).message)
	assert_eq(record.passes[0].technique, "drag")
	assert_almost_eq(
		record.map_for(PackedInt32Array([0])).playback_at(1.0), 0.5, 1e-12, "A's timing"
	)
	assert_eq(record.map_for(PackedInt32Array([1])).playback_at(1.0), 1.0, "B was never timed")
	var beats: DragimationOutcome = BeatEdits.beats(a, PackedInt32Array([1]))
	assert_eq(beats.value.playback, first, "B's beats")
	var reset: DragimationOutcome = TimingPass.reset_all(a)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_eq(Fixtures.times(a, 0), first)
	var bad: Dictionary = v1.duplicate(true)
	bad.passes[0].playback = PackedFloat64Array([0.0, 0.0, 2.0])
	a.set_meta(DragimationTiming.META_KEY, bad)
	assert_has(DragimationTiming.read(a).message, "timing 0's map", "a broken format 1 is refused")


# The kept timing is simplified within TOLERANCE of the exact map at every
# source time, whatever the pointer's event rate, and reusing it gives keys
# within that of the exact map's.
func test_a_kept_map_is_within_its_tolerance_at_any_rate() -> void:
	var sizes: Array[int] = []
	for rate: float in [120.0, 1000.0]:
		var exact: DragimationTimeMap = _acted(rate)
		var a: Animation = _clip(5.0, [0.0, 1.0, 2.0, 3.0, 4.0, 5.0])
		TimingPass.apply(a, TimingPass.plan(a, exact).value)
		var kept: DragimationTimeMap = DragimationTiming.read(a).value.map_for()
		sizes.append(kept.get_source().size())
		var worst: float = 0.0
		for i: int in 20001:
			var s: float = 5.0 * i / 20000.0
			worst = maxf(worst, absf(kept.playback_at(s) - exact.playback_at(s)))
		for s: float in exact.get_source():
			worst = maxf(worst, absf(kept.playback_at(s) - exact.playback_at(s)))
		assert_lt(worst, DragimationTiming.TOLERANCE + 1e-12, "%d Hz: within 0.1 ms" % rate)
		assert_gt(worst, 0.0, "%d Hz: simplified, not copied" % rate)
		assert_almost_eq(
			kept.playback_at(_held), exact.playback_at(_held), 1e-7, "a hold's start kept"
		)
		assert_almost_eq(
			kept.source_at(exact.playback_at(_held) + 0.2), _held, 1e-7, "and the hold"
		)
		var b: Animation = _clip(5.0, [0.0, 0.3, 1.7, 2.0, 2.9, 4.4, 5.0])
		var c: Animation = b.duplicate(true)
		DragimationRetimer.retime(b, exact)
		DragimationRetimer.retime(c, kept)
		for k: int in b.track_get_key_count(0):
			assert_almost_eq(
				c.track_get_key_time(0, k), b.track_get_key_time(0, k), DragimationTiming.TOLERANCE
			)
	assert_lt(sizes[1], sizes[0] * 2, "the size does not follow the event rate: %s" % [sizes])


# A 5 s clip acted in 6 s at rate Hz: a smooth ease with a little jitter,
# held for 0.3 s at the source time it reached at 2.4 s (_held).
func _acted(rate: float) -> DragimationTimeMap:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 7
	var s: float = 0.0
	var n: int = int(6.0 * rate)
	_held = NAN
	for i: int in n + 1:
		var p: float = 6.0 * i / n
		if p >= 2.4 and p <= 2.7:
			if is_nan(_held):
				_held = s
			map.add(_held, p)
			continue
		var t: float = p if p < 2.4 else p - 0.3
		var want: float = 5.0 * (0.5 - 0.5 * cos(PI * t / 5.7))
		s = clampf(maxf(s, want + rng.randf_range(-1e-5, 1e-5)), 0.0, 5.0)
		map.add(s, p)
	map.finalize(0.0, 5.0, 1.0)
	return map


func _v1_track(path: String, original: PackedFloat64Array, now: PackedFloat64Array) -> Dictionary:
	var mask: PackedInt32Array = PackedInt32Array()
	mask.resize(now.size())
	mask.fill(0)
	return {
		"path": path,
		"type": Animation.TYPE_VALUE,
		"original": original.to_byte_array().to_int64_array(),
		"now": now,
		"inbetween": mask,
	}


# A clip of length with one value track "A:position" keyed at times.
func _clip(length: float, times: Array) -> Animation:
	var a: Animation = Animation.new()
	a.length = length
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "A:position")
	for time: float in times:
		a.track_insert_key(t, time, Vector2(time, time))
	return a
