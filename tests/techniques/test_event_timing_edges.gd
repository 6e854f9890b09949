extends "res://tests/runner/test_case.gd"
## The ends of today's event-timing rules (the departure bounded by the
## reports at the press pixel, overfull frames a report apart, the ties
## between reports), through the drag, the sketch and the scrub: a press
## with no motion, one motion, motion only within the press pixel, every
## event in the press's frame, events of one time, times and positions that
## are not numbers, a clock far from zero at 1000 Hz and 60 Hz. Each gives a
## map whose times are numbers in order, or none and a reason; none logs an
## engine error. And the departure from the reports at the press pixel
## (RestsAndStalls.moving_since, set_off) stays between the press and the
## first pixel away.

const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
## The feature's path: along x from START over LENGTH px in a second.
const START: Vector2 = Vector2(100, 100)
const LENGTH: float = 300.0


func test_a_drag_at_the_ends_gives_a_map_in_order_or_a_reason() -> void:
	for name: String in _cases():
		var events: Array = _cases()[name]
		var drag: DragimationDragPerformance = DragimationDragPerformance.new()
		drag.proximity_radius = 32.0
		assert_true(drag.setup(_path_times(), _path_points()), "%s: set up" % name)
		if not drag.begin(events[0][0], 0.0, events[0][1], events[0][2]):
			continue
		for e: Array in events.slice(1):
			drag.motion(e[0], e[1], e[2])
		_assert_map_or_reason(drag.finish(0.0, 1.0), drag.failure(), "drag " + name)


func test_a_sketch_at_the_ends_gives_a_map_in_order_or_a_reason() -> void:
	for name: String in _cases():
		var events: Array = _cases()[name]
		var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
		assert_true(sketch.setup(_path_times(), _path_points()), "%s: set up" % name)
		if not sketch.begin(events[0][0], events[0][1], events[0][2]):
			continue
		for e: Array in events.slice(1):
			sketch.motion(e[0], e[1], e[2])
		if not sketch.end_stroke() or not sketch.is_matched():
			continue
		_assert_map_or_reason(sketch.finish(0.0, 1.0), sketch.failure(), "sketch " + name)


func test_a_scrub_at_the_ends_gives_a_map_in_order_or_a_reason() -> void:
	for name: String in _cases():
		var events: Array = _cases()[name]
		var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
		assert_true(scrub.setup(START.x, START.x + LENGTH, 0.0, 1.0), "%s: set up" % name)
		if not scrub.begin(events[0][0].x, events[0][1], events[0][2]):
			continue
		for e: Array in events.slice(1):
			scrub.motion(e[0].x, e[1], e[2])
		_assert_map_or_reason(scrub.finish(), scrub.failure(), "scrub " + name)


func test_moving_since_is_a_report_of_motion_after_the_press() -> void:
	var p: float = 0.01
	# The press, reports at the press pixel from 0.3 s, the first pixel away
	# at index 5.
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 0.3, 0.31, 0.32, 0.33, 0.34])
	assert_almost_eq(RestsAndStalls.moving_since(times, 5, p), 0.3, 1e-12, "the first report")
	assert_true(is_nan(RestsAndStalls.moving_since(times, 1, p)), "no report before the first")
	# A resting pointer's event long before the first pixel away is no report
	# of the hand moving.
	times[4] = 0.2
	times[5] = 0.5
	assert_true(is_nan(RestsAndStalls.moving_since(times, 5, p)), "a gap before the first")
	# The press itself is never the first report: events right after it.
	var quick: PackedFloat64Array = PackedFloat64Array([0.0, 0.005, 0.015, 0.025])
	assert_almost_eq(RestsAndStalls.moving_since(quick, 3, p), 0.005, 1e-12, "after the press")
	var odd: PackedFloat64Array = PackedFloat64Array([0.0, NAN, 0.02, INF])
	for first: int in range(1, odd.size()):
		var since: float = RestsAndStalls.moving_since(odd, first, p)
		assert_true(is_nan(since) or since < odd[first], "not a number, event %d" % first)


func test_the_departure_lies_between_the_press_and_the_first_pixel_away() -> void:
	# A 100 Hz mouse that reports every period while the hand moves, also
	# within the press pixel, and the first whole pixels at many paces, the
	# hand setting off 0 to 0.3 s after the press at several readings of the
	# clock: the departure is after the press (unless the first pixel comes
	# within a quarter report of it) and a quarter report before the first
	# pixel away, within a report of the first report of motion.
	var p: float = 0.01
	for reading: float in [0.0, 1e6]:
		for pause: float in [0.0, 0.004, 0.05, 0.3]:
			for within: int in [0, 1, 3, 8]:
				for pace: float in [0.3, 1.0, 4.0]:
					var at: PackedFloat64Array = PackedFloat64Array([reading])
					var values: PackedFloat64Array = PackedFloat64Array([0.0])
					for k: int in within:
						at.append(reading + pause + p * (k + 1))
						values.append(0.0)
					var first: int = at.size()
					for k: int in 8:
						at.append(reading + pause + p * (within + k + 1))
						values.append(0.01 * pace * (k + 1))
					var moving: float = RestsAndStalls.moving_since(at, first, p)
					var left: float = RestsAndStalls.set_off(
						0.0, at, values, first, at.size(), at[0], p, [], moving
					)
					var what: String = (
						"reading %s pause %s, %d reports within, pace %s"
						% [reading, pause, within, pace]
					)
					assert_lt(left, at[first] - 0.25 * p + 1e-9, what + ": before the first away")
					if at[first] - 0.25 * p > at[0]:
						assert_gt(left, at[0] - 1e-9, what + ": not before the press")
					if is_finite(moving):
						assert_gt(left, moving - p - 1e-9, what + ": within a report before")
						assert_lt(left, moving + 1e-9, what + ": not after the first report")


# Each case's events: [position, time, frame], the press first.
func _cases() -> Dictionary:
	var out: Dictionary = {}
	out["press only"] = [[START, 1.0, 0]]
	out["one motion"] = [[START, 1.0, 0], [START + Vector2(5, 0), 1.02, 1]]
	out["one motion at the press pixel"] = [[START, 1.0, 0], [START, 1.02, 1]]
	var within: Array = [[START, 1.0, 0]]
	for k: int in 30:
		within.append([START, 1.0 + 0.01 * k, 1 + k / 2])
	out["motion within the press pixel"] = within
	out["all in the press's frame"] = _drag(1.0, 0.008, 60, 0.0, true)
	out["one time"] = _drag(1.0, 0.0, 40, 1.0, false)
	out["one time, exact"] = _drag(1.0, 0.0, 40, 1.0, false, -1)
	var nan_time: Array = _drag(1.0, 0.008, 100, 1.0 / 60.0, false)
	nan_time[40][1] = NAN
	nan_time[60][1] = INF
	out["times not numbers"] = nan_time
	var nan_at: Array = _drag(1.0, 0.008, 100, 1.0 / 60.0, false)
	nan_at[30][0] = Vector2(NAN, NAN)
	nan_at[50][0] = Vector2(INF, 100)
	out["positions not numbers"] = nan_at
	out["1000 Hz at 1e6 s"] = _drag(1e6, 0.001, 900, 1.0 / 60.0, false)
	out["60 Hz at 1e6 s"] = _drag(1e6, 1.0 / 60.0, 55, 1.0 / 60.0, false)
	out["1000 Hz at 1e6 s, frames of 0.3 s"] = _drag(1e6, 0.001, 900, 0.3, false)
	return out


# A drag along the whole path from the press at clock reading base: count
# reports every period (0: all at one time) after the press, each at a whole
# pixel, handed over by frames of frame seconds (0: all in one frame after
# the press's); in_press: every event in the press's frame. burst -1: each
# at its own time.
func _drag(
	base: float, period: float, count: int, frame: float, in_press: bool, burst: int = 0
) -> Array:
	var out: Array = [[START, base, 0 if burst >= 0 else -1]]
	for k: int in range(1, count + 1):
		var t: float = k * period
		var at: Vector2 = (START + Vector2(LENGTH * k / count, 0)).round()
		var handled: float = base + t
		var id: int = 0
		if burst < 0:
			id = -1
		elif not in_press and frame > 0.0:
			id = 1 + floori(t / frame)
			handled = base + id * frame
		elif not in_press:
			id = 1
			handled = base + count * period
		out.append([at, handled, id])
	return out


func _path_times() -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for i: int in 101:
		out.append(i / 100.0)
	return out


func _path_points() -> PackedVector2Array:
	var out: PackedVector2Array = PackedVector2Array()
	for i: int in 101:
		out.append(START + Vector2(LENGTH * i / 100.0, 0))
	return out


# A map is numbers in order; without one, the performance says why.
func _assert_map_or_reason(
	map: DragimationTimeMap, failure: DragimationOutcome, what: String
) -> void:
	if map == null:
		assert_false(failure.message.is_empty(), what + ": no map, and a reason")
		return
	var source: PackedFloat64Array = map.get_source()
	var playback: PackedFloat64Array = map.get_playback()
	assert_gt(source.size(), 1, what + ": a map of two tuples or more")
	for i: int in source.size():
		assert_true(is_finite(source[i]) and is_finite(playback[i]), what + ": numbers")
		if i > 0:
			assert_true(source[i] >= source[i - 1], what + ": source in order at %d" % i)
			assert_true(playback[i] >= playback[i - 1], what + ": playback in order at %d" % i)
