extends "res://tests/runner/test_case.gd"
## A scrub's pause with Shift held whose set-off the events after it read
## no later than its arrival: the held pose the scrub reports must still be
## a hold of its map (TimingPass refuses a held pose its map does not hold).

const Fixtures := preload("res://tests/support/fixtures.gd")
const HeldPoses := preload("res://addons/dragimation/retime/held_poses.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")


# A hand jittering 2 px at 1000 Hz over a 400 px bar for 2 s of source,
# resting from 0.8 to 1.2 s of the wall clock (no events) with Shift held
# from 0.85 to 1.15 s; seed 18 draws a jitter whose last event before the
# rest is at 0.799 s (the one at 0.8 s fell on the same pixel) and whose
# first ones after it read the set-off no later than that.
func test_a_held_pose_whose_set_off_is_read_at_its_arrival_is_still_held() -> void:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(100.0, 500.0, 0.0, 2.0), scrub.failure().message)
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 18
	assert_true(scrub.begin(100.0, 0.0), scrub.failure().message)
	var last: float = 100.0
	for e: int in range(1, 2001):
		var w: float = e / 1000.0
		if is_equal_approx(w, 0.85):
			scrub.mark_shift(true, w)
		if is_equal_approx(w, 1.15):
			scrub.mark_shift(false, w)
		if w > 0.8 and w < 1.2:
			continue
		var u: float = w / 1.6 if w < 0.8 else (0.5 if w < 1.2 else (w - 0.4) / 1.6)
		var x: float = roundf(100.0 + 400.0 * u + rng.randf_range(-2.0, 2.0))
		if x != last:
			last = x
			scrub.motion(x, w)
	var map: DragimationTimeMap = scrub.finish()
	assert_not_null(map, scrub.failure().message)
	if map == null:
		return
	var held: PackedFloat64Array = scrub.get_held_poses()
	assert_eq(held.size(), 1, "one pause with Shift held")
	if held.size() != 1:
		return
	var span: PackedFloat64Array = HeldPoses.hold_at(map, held[0])
	assert_eq(span.size(), 2, "the held pose at %s is a hold of the map" % held[0])
	if span.size() == 2:
		assert_gt(span[1] - span[0], 0.3, "held through most of the 0.4 s pause")
	var animation: Animation = Animation.new()
	animation.length = 2.0
	var track: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(track, "Ball:x")
	for i: int in 5:
		animation.track_insert_key(track, 0.5 * i, 5.0 * i)
	var planned: DragimationOutcome = TimingPass.plan(
		animation, map, Fixtures.options({"holds": held})
	)
	assert_eq(planned.error, OK, planned.message)
