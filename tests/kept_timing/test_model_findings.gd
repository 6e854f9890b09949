extends "res://tests/runner/test_case.gd"
## What the model-based test (test_kept_timing_model.gd) found, one named
## test each, from the shortest sequence it printed.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")


# The first beat moved earlier gave its track a timing that starts the clip
# before 0, which the record could not keep: the move was refused. The
# clip's start is the first beat's neighbour now.
func test_the_first_beat_moved_earlier_stretches_from_the_clip_start() -> void:
	var a: Animation = _clip([0.5, 1.0, 2.0])
	a.step = 0.1
	for to: float in [0.2, 0.0]:
		var moved: DragimationOutcome = BeatEdits.move_beat(a, 0, to)
		assert_eq(moved.error, OK, moved.message)
		TimingPass.apply(a, moved.value)
		assert_almost_eq(Fixtures.times(a, 0)[0], maxf(to, 0.1), 1e-6, "to %s" % to)
		assert_eq(Fixtures.times(a, 0)[1], 1.0, "its neighbour after stays")
		var timing: DragimationTiming = DragimationTiming.read(a).value
		assert_eq(timing.map_for().playback_at(0.0), 0.0, "the clip still starts at 0")
		TimingPass.revert(a, moved.value)
	assert_has(BeatEdits.move_beat(a, 0, 0.0).value.note, "after the clip's start")


# A key moved by hand before the clip's start made the beat after it warp
# from a negative time, which no map may hold: the move was refused. A key
# before 0 never plays and is no beat.
func test_a_key_before_the_clip_start_is_no_beat() -> void:
	var a: Animation = _clip([0.2, 1.0, 2.0])
	a.track_set_key_time(0, 0, -0.1)
	var beats: DragimationOutcome = BeatEdits.beats(a)
	assert_eq(beats.value.playback, PackedFloat64Array([1.0, 2.0]))
	var moved: DragimationOutcome = BeatEdits.move_beat(a, 0, 0.6)
	assert_eq(moved.error, OK, moved.message)
	TimingPass.apply(a, moved.value)
	assert_eq(Fixtures.times(a, 0), PackedFloat64Array([-0.1, 0.6, 2.0]), "the key before 0 stays")


# With snap on, a key the map left in place stayed an ulp after the key
# before it, snapped onto the same frame; Godot merged the two when the
# retime inserted them, and a key was lost.
func test_a_snapped_key_landing_on_a_key_left_in_place_keeps_both() -> void:
	# The double just after 7 * 0.1, the frame 0.69 snaps to.
	var bits: PackedByteArray = PackedFloat64Array([7 * 0.1]).to_byte_array()
	bits.encode_s64(0, bits.decode_s64(0) + 1)
	var kept: float = bits.to_float64_array()[0]
	var a: Animation = _clip([0.2, 0.6])
	a.track_set_key_time(0, 1, kept)
	# A beat warp that leaves that key in place and puts 0.2 on its frame.
	var warp: DragimationTimeMap = Fixtures.time_map([0.0, 0.2, kept], [0.0, 0.69, kept])
	var planned: DragimationOutcome = TimingPass.plan(a, warp, Fixtures.options({"snap_step": 0.1}))
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	assert_eq(a.track_get_key_count(0), 2, "no key lost")
	assert_almost_eq(Fixtures.times(a, 0)[0], 0.7, 1e-9)
	assert_almost_eq(Fixtures.times(a, 0)[1], 0.8, 1e-9, "the next free frame")


# Apply this timing to took the timing of the group that reached the most
# tracks first, not the one most tracks play through with the earliest
# track's among equals.
func test_the_timing_reused_is_the_one_of_the_earliest_track_among_equals() -> void:
	var a: Animation = _clip([0.0, 1.0, 2.0])
	for path: String in ["B:position", "C:position", "D:position"]:
		var t: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(t, path)
		a.track_insert_key(t, 1.0, Vector2.ONE)
	var slow: DragimationTimeMap = Fixtures.time_map([0.0, 2.0], [0.0, 3.0])
	TimingPass.apply(
		a, TimingPass.plan(a, slow, Fixtures.options({"scope": PackedInt32Array([1, 2])})).value
	)
	TimingPass.apply(a, TimingPass.plan(a, Fixtures.time_map([0.0, 3.0], [0.0, 1.5])).value)
	# A and D play through the second pass only, B and C through both.
	var timing: DragimationTiming = DragimationTiming.read(a).value
	assert_almost_eq(timing.map_for().playback_at(1.0), 0.5, 1e-9, "A's (and D's)")


# A held pose (or an in-between) on a 3D track keyed only past the clip's
# end asked Godot for a pose it does not have (an engine error): such a
# track shows no pose, so it gets no held keys.
func test_a_held_pose_leaves_a_3d_track_keyed_only_past_the_end() -> void:
	var a: Animation = _clip([0.0, 1.0, 2.0])
	var late: int = a.add_track(Animation.TYPE_ROTATION_3D)
	a.track_set_path(late, "Late")
	a.rotation_track_insert_key(late, 2.5, Quaternion.IDENTITY)
	var map: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 1.5, 2.5])
	var planned: DragimationOutcome = TimingPass.plan(
		a, map, Fixtures.options({"holds": PackedFloat64Array([1.0]), "inbetweens": 0.0})
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	assert_eq(a.track_get_key_count(late), 1, "no key added to it")
	assert_gt(a.track_get_key_count(0), 3, "the other track holds")


# Composing a kept timing with one that holds, where a break of the first
# lies a rounding error past the hold, gave two tuples at one playback time:
# the composed timing was not valid and the pass (a reuse) was refused.
func test_composing_next_to_a_hold_keeps_a_valid_timing() -> void:
	var bits: PackedByteArray = PackedFloat64Array([0.5]).to_byte_array()
	bits.encode_s64(0, bits.decode_s64(0) + 1)
	var past: float = bits.to_float64_array()[0]
	var first: DragimationTimeMap = Fixtures.time_map([0.0, 1.0], [0.0, past])
	var then: DragimationTimeMap = Fixtures.time_map([0.0, 0.5, 0.5, 2.0], [0.0, 0.5, 1.0, 2.5])
	var composed: DragimationOutcome = TimeMapOps.compose(first, then)
	assert_eq(composed.error, OK, composed.message)
	var map: DragimationTimeMap = composed.value
	assert_almost_eq(map.playback_at(0.5), 0.25, 1e-9)
	assert_almost_eq(map.source_at(0.75), 1.0, 1e-9, "the hold is kept")
	var a: Animation = _clip([0.0, 1.0, 2.0])
	TimingPass.apply(a, TimingPass.plan(a, first).value)
	var again: DragimationOutcome = TimingPass.plan(a, then)
	assert_eq(again.error, OK, again.message)


func _clip(times: Array) -> Animation:
	var a: Animation = Animation.new()
	a.length = 2.0
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "A:position")
	for time: float in times:
		a.track_insert_key(t, time, Vector2(time, time))
	return a
