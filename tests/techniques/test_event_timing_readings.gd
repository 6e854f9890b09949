extends "res://tests/runner/test_case.gd"
## EventTiming keeps what it read from its events (the bursts' placement at
## each period, the period's own reading and its bounds) until they change:
## read part way, then with more events, then with the bar switched on, a
## performance's period and times are exactly those of one that had every
## event and the bar from the start.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")


func test_readings_follow_new_events_and_the_bar() -> void:
	var checked: int = 0
	for case: Dictionary in StallMatrix.cases():
		var events: Array[Dictionary] = StallMatrix.scrub_events(case.model, case.pause)
		var fresh: EventTiming = EventTiming.new()
		fresh.along_bar = true
		var read: EventTiming = EventTiming.new()
		var half: int = events.size() / 2
		for i: int in events.size():
			if i == half:
				# Read everything once part way, without the bar.
				read.times(read.period())
				read.period_bounds()
				read.loose(read.period())
			_add(fresh, events[i])
			_add(read, events[i])
		read.times(read.period())
		read.windows(read.period())
		read.along_bar = true
		var p: float = fresh.period()
		assert_eq(read.period(), p, case.name)
		assert_eq(read.own_period(), fresh.own_period(), case.name)
		assert_eq(read.period_bounds(), fresh.period_bounds(), case.name)
		assert_eq(read.times(p), fresh.times(p), case.name)
		assert_eq(read.loose(p), fresh.loose(p), case.name)
		checked += 1
	assert_eq(checked, StallMatrix.count())


func test_a_cleared_timing_reads_its_new_events_alone() -> void:
	var cases: Array[Dictionary] = StallMatrix.cases()
	var first: Array[Dictionary] = StallMatrix.scrub_events(cases[0].model, cases[0].pause)
	var second: Array[Dictionary] = StallMatrix.scrub_events(cases[-1].model, cases[-1].pause)
	var reused: EventTiming = EventTiming.new()
	for e: Dictionary in first:
		_add(reused, e)
	reused.times(reused.period())
	reused.clear()
	var fresh: EventTiming = EventTiming.new()
	for e: Dictionary in second:
		_add(reused, e)
		_add(fresh, e)
	var p: float = fresh.period()
	assert_eq(reused.period(), p)
	assert_eq(reused.times(p), fresh.times(p))
	assert_true(p > 0.0, "a period was read")


# Adds the model's press or motion e (its release ends the events).
func _add(timing: EventTiming, e: Dictionary) -> void:
	if e.kind == "press" or e.kind == "motion":
		timing.add(e.arrival, e.burst, e.at, e.kind == "motion")
