extends "res://tests/runner/test_case.gd"
## A scrub's events are timed within the frames that handed them over: a
## 125 Hz whole-pixel mouse on a 260 px timeline bar of a 2 s clip, its
## events delivered as X11 and Godot deliver them
## (tests/support/pointer_model.gd) at 5 to 144 editor frames per second,
## with stalls of 50 to 400 ms at the press or mid-way and pauses of 0 to
## 0.6 s after the press, the hand acting a timing whose pace changes at
## every key. An event happened before the frame that handed it over
## began dispatching, and after the frame before it took its events; the
## mouse's report period is read from the motion to a tenth of a percent on
## average.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const PointerModel := preload("res://tests/support/pointer_model.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
const SOURCE_KEYS: Array[float] = StallMatrix.SOURCE_KEYS
const TARGET_KEYS: Array[float] = StallMatrix.TARGET_KEYS
const BAR: Rect2 = StallMatrix.BAR


func test_a_scrub_times_every_event_within_the_frames_that_handed_it_over() -> void:
	var cases: int = 0
	var missed: PackedStringArray = PackedStringArray()
	for case: Dictionary in StallMatrix.cases():
		var outside: String = _outside_window(case.model, case.pause)
		cases += 1
		if not outside.is_empty():
			missed.append("%s: %s" % [case.name, outside])
	assert_eq(cases, StallMatrix.count())
	assert_true(
		missed.is_empty(),
		(
			"%d of %d cases time an event outside its window: %s"
			% [missed.size(), cases, "; ".join(missed)]
		)
	)


func test_the_report_period_is_read_closely_over_the_matrix() -> void:
	var off: float = 0.0
	var cases: int = 0
	for case: Dictionary in StallMatrix.cases():
		var timing: EventTiming = EventTiming.new()
		for e: Dictionary in StallMatrix.scrub_events(case.model, case.pause):
			if e.kind != "release":
				timing.add(e.arrival, e.burst, e.at, e.kind == "motion")
		off += absf(timing.period() * case.model.report_rate - 1.0)
		cases += 1
	# Over the performance's 290 or so reports a tenth of a percent puts
	# the last a quarter report off the clock.
	assert_lt(off / cases, 0.001, "mean part the period is off")


# The first event of one scrub (the pointer delivered by model, the hand
# setting off pause s after the press) that the scrub times after its frame
# handed it over or before the frame before took its events, with how far;
# "" when there is none.
func _outside_window(model: PointerModel, pause: float) -> String:
	var events: Array[Dictionary] = StallMatrix.scrub_events(model, pause)
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(BAR.position.x, BAR.end.x, 0.0, SOURCE_KEYS[-1]))
	var now: float = StallMatrix.SCRUB_CLOCK
	# The release ends the scrub; it records the press and the motions.
	var recorded: Array[Dictionary] = StallMatrix.scrubbed(scrub, events)
	var times: PackedFloat64Array = scrub._recorded().times()
	# When the frame that handed each event over took its events, and when
	# the frame before it did.
	var taken: float = -INF
	var before: float = -INF
	for i: int in recorded.size():
		if i == 0 or recorded[i].burst != recorded[i - 1].burst:
			before = taken
			taken = now + recorded[i].arrival
		if times[i] > taken + 1e-9:
			return "event %d %.1f ms after its frame" % [i, (times[i] - taken) * 1000.0]
		if times[i] < before - EventTiming.LATENCY:
			return "event %d %.1f ms before the frame before" % [i, (before - times[i]) * 1000.0]
	return ""
