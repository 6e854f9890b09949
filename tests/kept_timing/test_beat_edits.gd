extends "res://tests/runner/test_case.gd"
## The dock's beat edits: the beats of a scope are its own tracks' keys, a
## moved beat stretches the spans to its neighbours, stops a frame from them,
## and a reset puts it back between them as authored.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")


func test_beats_move_and_reset() -> void:
	var a: Animation = _five_keys()
	var beats: DragimationOutcome = BeatEdits.beats(a)
	assert_eq(beats.value.source, PackedFloat64Array([0.0, 0.5, 1.0, 1.5, 2.0]))
	var moved: DragimationOutcome = BeatEdits.move_beat(a, 2, 1.25)
	assert_eq(moved.error, OK, moved.message)
	TimingPass.apply(a, moved.value)
	assert_eq(Fixtures.times(a, 0)[1], 0.5, "the beat before stays")
	assert_almost_eq(Fixtures.times(a, 0)[2], 1.25, 1e-12, "the beat moved")
	assert_eq(Fixtures.times(a, 0)[3], 1.5, "the beat after stays")
	var timing: DragimationTiming = DragimationTiming.read(a).value
	assert_eq(timing.passes[0].technique, "move beat")
	var again: DragimationOutcome = BeatEdits.beats(a)
	assert_almost_eq(again.value.playback[2], 1.25, 1e-12, "beats read the kept timing")
	var reset: DragimationOutcome = BeatEdits.reset_beat(a, 2)
	assert_eq(reset.error, OK, reset.message)
	TimingPass.apply(a, reset.value)
	assert_almost_eq(Fixtures.times(a, 0)[2], 1.0, 1e-12, "back between its neighbours")
	assert_eq(DragimationTiming.read(a).value.passes.size(), 2, "each edit is a pass")
	var last: DragimationOutcome = BeatEdits.move_beat(a, 4, 3.0)
	assert_eq(last.error, OK, last.message)
	TimingPass.apply(a, last.value)
	assert_almost_eq(a.length, 3.0, 1e-6, "the last beat moves the end")
	var whole: DragimationOutcome = TimingPass.reset_all(a)
	TimingPass.apply(a, whole.value)
	assert_eq(Fixtures.dump(a), Fixtures.dump(_five_keys()))


func test_beat_edits_refuse_bad_input() -> void:
	var a: Animation = _five_keys()
	var before: Array = Fixtures.dump(a)
	var cases: Array = [
		[BeatEdits.move_beat(a, 2, NAN), "finite"],
		[BeatEdits.move_beat(a, 2, INF), "finite"],
		[BeatEdits.move_beat(a, 0, -0.5), "before the clip's start"],
		[BeatEdits.move_beat(a, 7, 1.0), "no beat 7"],
		[BeatEdits.move_beat(a, -1, 1.0), "no beat -1"],
		[BeatEdits.reset_beat(a, 5), "no beat 5"],
		[BeatEdits.beats(a, PackedInt32Array([3])), "track 3"],
	]
	for c: Array in cases:
		assert_ne(c[0].error, OK, c[1])
		assert_has(c[0].message, c[1])
	assert_eq(Fixtures.dump(a), before)


# The rule: a beat dragged to or past its neighbour stops one frame (the
# clip's step) from it, and the pass says so; the order is kept.
func test_a_beat_dragged_into_its_neighbour_stops_a_frame_from_it() -> void:
	var a: Animation = _five_keys()
	a.step = 0.1
	for case: Array in [
		[0.5, 0.6, "after the beat before"],
		[0.2, 0.6, "after the beat before"],
		[1.5, 1.4, "before the beat after"],
		[9.0, 1.4, "before the beat after"]
	]:
		var moved: DragimationOutcome = BeatEdits.move_beat(a, 2, case[0])
		assert_eq(moved.error, OK, moved.message)
		assert_has(moved.value.note, case[2], "said")
		assert_has(moved.value.note, "a frame (0.100 s)")
		TimingPass.apply(a, moved.value)
		# The frame is the step as Animation keeps it (32 bits).
		assert_almost_eq(Fixtures.times(a, 0)[2], case[1], 1e-6, "to %s: a frame away" % case[0])
		TimingPass.revert(a, moved.value)
	var within: DragimationOutcome = BeatEdits.move_beat(a, 2, 0.7)
	assert_eq(within.value.note, "", "a move that keeps a frame away says nothing")
	a.step = 0.0
	var fallback: DragimationOutcome = BeatEdits.move_beat(a, 2, 0.0)
	TimingPass.apply(a, fallback.value)
	assert_almost_eq(Fixtures.times(a, 0)[2], 0.5 + 1.0 / 30.0, 1e-9, "no step: 1/30 s")


# Beats are each track's own: a pass scoped to one track neither shows nor
# moves another's keys (it showed B's key at A's time and moved it).
func test_beats_after_a_scoped_pass_are_the_scopes_own() -> void:
	var a: Animation = _two_tracks()
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 0.5, 2.0])
	var planned: DragimationOutcome = TimingPass.plan(
		a, m, Fixtures.options({"scope": PackedInt32Array([0])})
	)
	TimingPass.apply(a, planned.value)
	assert_eq(Fixtures.times(a, 0), PackedFloat64Array([0.0, 0.5, 2.0]), "A timed")
	var b_beats: DragimationOutcome = BeatEdits.beats(a, PackedInt32Array([1]))
	assert_eq(b_beats.value.playback, PackedFloat64Array([0.0, 1.0, 2.0]), "B's beats: its keys")
	assert_eq(b_beats.value.map.playback_at(1.0), 1.0, "and B's timing: none")
	var a_beats: DragimationOutcome = BeatEdits.beats(a, PackedInt32Array([0]))
	assert_eq(a_beats.value.playback, PackedFloat64Array([0.0, 0.5, 2.0]))
	assert_almost_eq(a_beats.value.map.playback_at(1.0), 0.5, 1e-12, "A's timing")
	var moved: DragimationOutcome = BeatEdits.move_beat(
		a, 1, 1.2, Fixtures.options({"scope": PackedInt32Array([1])})
	)
	TimingPass.apply(a, moved.value)
	assert_almost_eq(Fixtures.times(a, 1)[1], 1.2, 1e-12, "B's middle key goes where it was put")
	assert_eq(Fixtures.times(a, 0), PackedFloat64Array([0.0, 0.5, 2.0]), "A untouched")
	var reset: DragimationOutcome = BeatEdits.reset_beat(
		a, 1, Fixtures.options({"scope": PackedInt32Array([1])})
	)
	TimingPass.apply(a, reset.value)
	assert_almost_eq(Fixtures.times(a, 1)[1], 1.0, 1e-12, "B's key back where it was authored")
	var all: DragimationOutcome = BeatEdits.beats(a)
	assert_eq(all.value.playback, PackedFloat64Array([0.0, 0.5, 1.0, 2.0]), "both tracks' keys")
	assert_eq(all.value.source, PackedFloat64Array([0.0, 1.0, 1.0, 2.0]), "each its authored time")


func _two_tracks() -> Animation:
	var a: Animation = Animation.new()
	a.length = 2.0
	for path: String in ["A:position", "B:position"]:
		var t: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(t, path)
		for i: int in 3:
			a.track_insert_key(t, float(i), Vector2(i, 0))
	return a


func _five_keys() -> Animation:
	var a: Animation = Animation.new()
	a.length = 2.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Ball:position")
	for i: int in 5:
		a.track_insert_key(t, 0.5 * i, Vector2(i, i * i))
	return a
