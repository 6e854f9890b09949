extends "res://tests/runner/test_case.gd"
## WithinWindows.keep: a burst with an event outside its window (after the
## frame before handed over, by its own handing over) is moved into it,
## spaced as it was where its span reaches into the window, else spread
## evenly; bursts inside theirs, events on their own and frames handed over
## at once are left as they were.

const WithinWindows := preload("res://addons/dragimation/techniques/within_windows.gd")


func test_a_burst_outside_its_window_is_moved_into_it() -> void:
	# Bursts handed over at 0.1, 0.2, 0.3 and 0.4 s; the second's first
	# event placed before 0.1 s, the fourth wholly before 0.3 s.
	var times: PackedFloat64Array = PackedFloat64Array(
		[0.05, 0.09, 0.095, 0.15, 0.25, 0.28, 0.285, 0.29]
	)
	var arrivals: PackedFloat64Array = PackedFloat64Array([0.1, 0.1, 0.2, 0.2, 0.3, 0.3, 0.4, 0.4])
	var bursts: PackedInt64Array = PackedInt64Array([1, 1, 2, 2, 3, 3, 4, 4])
	var starts: PackedInt32Array = PackedInt32Array([0, 2, 4, 6, 8])
	assert_eq(WithinWindows.keep(times, arrivals, bursts, starts, 0.008), 2, "two bursts moved")
	assert_almost_eq(times[2], 0.125, 1e-12, "a quarter of its window in")
	assert_almost_eq(times[3], 0.15, 1e-12, "where it was, in its window")
	assert_almost_eq(times[6], 0.325, 1e-12, "none left in it: spread over it")
	assert_almost_eq(times[7], 0.375, 1e-12, "none left in it: spread over it")
	assert_eq(times[0], 0.05, "the first burst, inside its window, as it was")
	assert_eq(times[4], 0.25, "the last burst as it was")


func test_the_first_burst_ends_at_its_arrival() -> void:
	var times: PackedFloat64Array = PackedFloat64Array([0.09, 0.12])
	var arrivals: PackedFloat64Array = PackedFloat64Array([0.1, 0.1])
	var bursts: PackedInt64Array = PackedInt64Array([1, 1])
	var starts: PackedInt32Array = PackedInt32Array([0, 2])
	assert_eq(WithinWindows.keep(times, arrivals, bursts, starts, 0.01), 1, "moved")
	assert_almost_eq(times[0], 0.09, 1e-12, "where it was")
	assert_almost_eq(times[1], 0.1, 1e-12, "by its arrival")


func test_events_on_their_own_and_empty_windows_are_left() -> void:
	var times: PackedFloat64Array = PackedFloat64Array([0.3, 0.05, 0.5])
	var arrivals: PackedFloat64Array = PackedFloat64Array([0.1, 0.2, 0.2])
	var bursts: PackedInt64Array = PackedInt64Array([-1, 4, 5])
	var starts: PackedInt32Array = PackedInt32Array([0, 1, 2, 3])
	assert_eq(WithinWindows.keep(times, arrivals, bursts, starts, 0.01), 1, "one burst moved")
	assert_eq(times[0], 0.3, "an event on its own is where it happened")
	assert_almost_eq(times[1], 0.15, 1e-12, "spread over its window")
	assert_eq(times[2], 0.5, "a frame handed over with the one before has no room")
