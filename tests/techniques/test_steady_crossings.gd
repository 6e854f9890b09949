extends "res://tests/runner/test_case.gd"
## The reports a slow hand's events came at, chosen for a run of them
## together (steady_crossings.gd): a whole-pixel pointer reporting every
## 8 ms, a hand crossing a pixel every 12.3 ms (steady, or slowing to 20 ms
## a pixel part way), its events handed over in 30 fps frames. Where the
## lines through the windows pin an event's report, it is the report the
## pointer sent it at; where they leave two, the time lies between the two
## reports around it; most are pinned.

const SteadyCrossings := preload("res://addons/dragimation/techniques/steady_crossings.gd")
const PERIOD: float = 0.008
const FRAME: float = 1.0 / 30.0


func test_a_steady_pace_pins_most_events_to_the_reports_they_came_at() -> void:
	for phase: float in [0.0, 0.0013, 0.0041, 0.0077]:
		_check(phase, 0.0123, 0.0123)


func test_a_pace_that_changes_part_way_still_pins_them() -> void:
	for phase: float in [0.0, 0.0013, 0.0041, 0.0077]:
		_check(phase, 0.0123, 0.02)


func test_no_report_in_a_window_leaves_the_event_unplaced() -> void:
	var xs: PackedFloat64Array = PackedFloat64Array([1, 2, 3, 4, 5])
	var earliest: PackedFloat64Array = PackedFloat64Array([0.001, 0.001, 0.001, 0.001, 0.0161])
	var latest: PackedFloat64Array = PackedFloat64Array([0.05, 0.05, 0.05, 0.05, 0.0239])
	var got: PackedFloat64Array = SteadyCrossings.report_times(xs, earliest, latest, 0.0, PERIOD)
	assert_true(is_nan(got[4]), "the fifth window holds no report")


# Sixty pixels crossed from phase on, d1 s a pixel for the first thirty and
# d2 after, each event at the report after its crossing, in the window of
# the frame that handed it over.
func _check(phase: float, d1: float, d2: float) -> void:
	var xs: PackedFloat64Array = PackedFloat64Array()
	var truth: PackedFloat64Array = PackedFloat64Array()
	var earliest: PackedFloat64Array = PackedFloat64Array()
	var latest: PackedFloat64Array = PackedFloat64Array()
	var crossing: float = 0.02 + phase
	for x: int in 60:
		crossing += d1 if x < 30 else d2
		var report: float = PERIOD * ceilf(crossing / PERIOD)
		# The frame that took it: the first poll after it, polls at 0.37 of
		# a frame and every frame after.
		var poll: float = FRAME * (ceilf((report - 0.37 * FRAME) / FRAME + 1e-9) + 0.37)
		xs.append(x)
		truth.append(report)
		earliest.append(poll - FRAME)
		latest.append(poll)
	var got: PackedFloat64Array = SteadyCrossings.report_times(xs, earliest, latest, 0.0, PERIOD)
	var pinned: int = 0
	for i: int in got.size():
		if is_nan(got[i]):
			continue
		var on_report: bool = absf(got[i] - PERIOD * roundf(got[i] / PERIOD)) < 1e-9
		if on_report:
			pinned += 1
			assert_almost_eq(got[i], truth[i], 1e-9, "event %d (phase %.4f)" % [i, phase])
		else:
			assert_lt(absf(got[i] - truth[i]), PERIOD, "event %d (phase %.4f)" % [i, phase])
	assert_gt(pinned, got.size() / 2, "events pinned (phase %.4f, %.4f s a pixel)" % [phase, d2])


# A fast hand at 1.7 px a report for 20 reports: the events after it that
# keep that pace are counted, one where the hand slowed is not.
func test_the_events_that_keep_a_fast_pace_are_told_from_slow_ones() -> void:
	for phase: float in [0.0, 0.2, 0.45]:
		var fast: PackedFloat64Array = PackedFloat64Array()
		for j: int in 20:
			fast.append(roundf(10.0 + phase + 1.7 * j))
		var going_on: PackedFloat64Array = PackedFloat64Array()
		for j: int in range(20, 25):
			going_on.append(roundf(10.0 + phase + 1.7 * j))
		assert_eq(SteadyCrossings.keeping_pace(fast, going_on), 5, "phase %.2f" % phase)
		# The next report a pixel on from the last fast one where the fast
		# pace would have put it two or more on: the hand slowed.
		var at_fast: float = roundf(10.0 + phase + 1.7 * 20)
		if at_fast - fast[-1] >= 2.0:
			var slowed: PackedFloat64Array = PackedFloat64Array([fast[-1] + 1.0, fast[-1] + 2.0])
			assert_eq(SteadyCrossings.keeping_pace(fast, slowed), 0, "phase %.2f" % phase)
	var few: PackedFloat64Array = PackedFloat64Array([1, 3, 5])
	assert_eq(SteadyCrossings.keeping_pace(few, PackedFloat64Array([7])), 0, "too few fast events")


# Events that come later than a report each before the latest report the
# lines allow the one after them move earlier together; earlier ones stay.
func test_events_before_a_placed_one_end_a_report_each_before_its_latest() -> void:
	var late: PackedFloat64Array = PackedFloat64Array([0.010, 0.018, 0.026, 0.0205])
	SteadyCrossings.before_latest(late, 0, 3, 0.0205, 0.0, PERIOD)
	for i: int in 3:
		assert_almost_eq(late[i], 0.008 * i, 1e-12, "event %d moved earlier" % i)
	assert_almost_eq(late[3], 0.0205, 1e-12, "the placed event stays")
	var early: PackedFloat64Array = PackedFloat64Array([0.0, 0.004, 0.012, 0.024])
	SteadyCrossings.before_latest(early, 0, 3, 0.024, 0.0, PERIOD)
	assert_eq(early, PackedFloat64Array([0.0, 0.004, 0.012, 0.024]), "events early enough stay")
