extends "res://tests/runner/test_case.gd"
## Attacks on the drag's set-off read back through where the hand crossed
## pixel edges (pixel_edges.gd, RestsAndStalls.set_off's hand): the eased
## set-off of test_eased_set_off.gd with the clock read far from zero (an
## editor open for hours or days: a time held in a Vector2's single
## precision is rounded to 1 ms at 10^4 s, 62 ms at 10^6 s); a path of one sample, a vertical, a
## diagonal and one that crosses the same pixel edge twice near by, or
## never; the departure between the press and the first event away; and a
## slow drag of 100,000 events that must still finish.

const PressReports := preload("res://tests/support/press_reports.gd")
const PixelEdges := preload("res://addons/dragimation/techniques/pixel_edges.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
## Where the game's clock may read at the press, in seconds.
const READINGS: Array[float] = [40.0, 1e4, 1e5, 1e6]
## Keys this close (frames) are the same key.
const SAME_FRAMES: float = 1e-3
## How long a slow drag of 100,000 events may take to finish (s).
const LONG_FINISH_S: float = 10.0


func test_an_eased_set_off_keeps_its_keys_with_the_clock_far_from_zero() -> void:
	for pause: float in [0.05, 0.3, 0.6]:
		var made: PackedFloat64Array = PackedFloat64Array([0.0])
		var where: PackedVector2Array = PackedVector2Array([PressReports.at(0.0).round()])
		PressReports.add_acting(made, where, pause, PressReports.at, false)
		var handled: Array = PressReports.handed_over(made, false, PressReports.DRAG_GAME)
		var at_zero: PackedFloat64Array = _keys(where, handled, 0.0)
		assert_eq(at_zero.size(), PressReports.SOURCE_KEYS.size(), "a map at 0 s")
		for reading: float in READINGS:
			var got: PackedFloat64Array = _keys(where, handled, reading)
			var what: String = "after a %s s pause, the clock at %s s" % [pause, reading]
			assert_eq(got.size(), at_zero.size(), what + ": a map")
			for k: int in mini(got.size(), at_zero.size()):
				assert_almost_eq(got[k], at_zero[k], SAME_FRAMES, what + ": key %d" % k)


func test_an_eased_set_off_is_timed_where_the_hand_left_on_any_heading() -> void:
	# test_eased_set_off.gd's drag turned to run vertically (either way),
	# diagonally, at 0.3 rad and backwards along x: a slanted path steps on
	# x and y in turn, a vertical one on y only, each crossing read on its
	# own axis. The keys the set-off times (all but the last, the arrival)
	# are within a quarter frame on every heading.
	for angle: float in [PI / 2.0, -PI / 2.0, PI / 4.0, 0.3, PI]:
		var place: Callable = func(s: float) -> Vector2: return _turned(s, angle)
		var times: PackedFloat64Array = PackedFloat64Array()
		var points: PackedVector2Array = PackedVector2Array()
		for i: int in 961:
			times.append(2.0 * i / 960.0)
			points.append(_turned(times[i], angle))
		for pause: float in [0.05, 0.3, 0.6]:
			var made: PackedFloat64Array = PackedFloat64Array([0.0])
			var where: PackedVector2Array = PackedVector2Array([_turned(0.0, angle).round()])
			PressReports.add_acting(made, where, pause, place, false)
			var handled: Array = PressReports.handed_over(made, false, PressReports.DRAG_GAME)
			var drag: DragimationDragPerformance = DragimationDragPerformance.new()
			drag.proximity_radius = 32.0
			assert_true(drag.setup(times, points), "set up")
			assert_true(drag.begin(where[0], 0.0, handled[0][0], handled[1][0]), "began")
			for i: int in range(1, where.size()):
				drag.motion(where[i], handled[0][i], handled[1][i])
			var errors: PackedFloat64Array = PressReports.key_errors(
				drag.finish(0.0, PressReports.SOURCE_KEYS[-1])
			)
			var what: String = "heading %.2f rad, a %s s pause" % [angle, pause]
			assert_eq(errors.size(), PressReports.SOURCE_KEYS.size(), what + ": a map")
			for k: int in mini(errors.size(), PressReports.SOURCE_KEYS.size() - 1):
				assert_lt(absf(errors[k]), 0.25, what + ": key %d" % k)


func test_an_eased_set_off_is_timed_where_the_hand_left_at_every_rate() -> void:
	# test_eased_set_off.gd's drag on a mouse reporting at 60, 125 and
	# 1000 Hz: the keys the set-off times (all but the last, the arrival:
	# -0.39 frames at 60 Hz) within a quarter frame (+1.03..+1.48 before
	# the pixel edges).
	for period: float in [1.0 / 60.0, 0.008, 0.001]:
		for pause: float in [0.05, 0.3, 0.6]:
			var made: PackedFloat64Array = PackedFloat64Array([0.0])
			var where: PackedVector2Array = PackedVector2Array([PressReports.at(0.0).round()])
			PressReports.add_acting(made, where, pause, PressReports.at, false, period)
			var errors: PackedFloat64Array = PressReports.dragged(
				where, PressReports.handed_over(made, false, PressReports.DRAG_GAME)
			)
			var what: String = "%.4f s reports, a %s s pause" % [period, pause]
			assert_eq(errors.size(), PressReports.SOURCE_KEYS.size(), what + ": a map")
			for k: int in mini(errors.size(), PressReports.SOURCE_KEYS.size() - 1):
				assert_lt(absf(errors[k]), 0.25, what + ": key %d" % k)


func test_hand_at_keeps_times_in_doubles_on_odd_paths_near_the_event() -> void:
	# Events one pixel apart along x, then along y, then on both, then two
	# apart, at 100 Hz from 0.3 s on; a source time each.
	var times: PackedFloat64Array = PackedFloat64Array([0.0])
	var positions: PackedVector2Array = PackedVector2Array([Vector2(100, 100)])
	var steps: Array[Vector2] = [
		Vector2(1, 0), Vector2(1, 0), Vector2(0, 1), Vector2(0, -1), Vector2(1, 1), Vector2(2, 0)
	]
	for k: int in steps.size():
		times.append(0.3 + 0.01 * k)
		positions.append(positions[-1] + steps[k])
	var picked: PackedInt32Array = PackedInt32Array()
	var values: PackedFloat64Array = PackedFloat64Array()
	for k: int in range(1, times.size()):
		picked.append(k)
		values.append(0.01 * k)
	var paths: Dictionary = {
		"one sample": _path([Vector2(100, 100)]),
		"two samples at one point": _path([Vector2(100, 100), Vector2(100, 100)]),
		"along x": _path([Vector2(90, 100), Vector2(110, 100)]),
		"vertical": _path([Vector2(100, 90), Vector2(100, 110)]),
		"diagonal": _path([Vector2(90, 90), Vector2(110, 110)]),
		"back and forth over one edge":
		_path([Vector2(99, 100), Vector2(101.2, 100), Vector2(100, 100), Vector2(102, 100)]),
		"far away": _path([Vector2(500, 500), Vector2(600, 500)]),
		"not numbers": _path([Vector2(NAN, 100), Vector2(110, NAN), Vector2(INF, 100)]),
	}
	for name: String in paths:
		var edges: PixelEdges = PixelEdges.new()
		edges.setup(paths[name][0], paths[name][1])
		for period: float in [0.01, 0.0]:
			var what: String = "%s, period %s" % [name, period]
			var hand: Array[PackedFloat64Array] = edges.hand_at(
				times, positions, picked, values, PackedInt32Array([0, 3, 99]), period
			)
			assert_eq(hand.size(), 2, what + ": times and sources")
			assert_eq(hand[0].size(), picked.size(), what + ": one time each")
			assert_eq(hand[1].size(), picked.size(), what + ": one source each")
			for n: int in picked.size():
				if is_nan(hand[0][n]):
					assert_true(is_nan(hand[1][n]), what + ": nothing at %d" % n)
					continue
				# Within a report of its event, and a source on the path.
				assert_lt(hand[0][n], times[picked[n]] + 1e-9, what + ": not after event %d" % n)
				assert_gt(hand[0][n], times[picked[n]] - 0.01, what + ": near event %d" % n)
				assert_true(hand[1][n] >= 0.0 and hand[1][n] <= 1.0, what + ": a source at %d" % n)


func test_the_set_off_with_the_hand_lies_between_the_press_and_the_first_event() -> void:
	# The set-off read through where the hand was (hand: every event's time
	# and source given) stays after the press (earliest) and before the
	# first event, however its line runs: steep, flat, backwards, not a
	# number, at the clock read at 0 and 1e6 s.
	var p: float = 0.01
	for reading: float in [0.0, 1e6]:
		for pause: float in [0.0, 0.004, 0.3]:
			for pace: float in [0.02, 1.0, 50.0, -1.0, 0.0, NAN]:
				var at: PackedFloat64Array = PackedFloat64Array()
				var values: PackedFloat64Array = PackedFloat64Array()
				var hand_t: PackedFloat64Array = PackedFloat64Array()
				var hand_s: PackedFloat64Array = PackedFloat64Array()
				for k: int in 8:
					at.append(reading + pause + p * (k + 1))
					values.append(0.01 * (k + 1))
					hand_t.append(at[k] - 0.5 * p)
					hand_s.append(0.01 * (k + 1) * (pace if k > 0 else 1.0))
				var hand: Array[PackedFloat64Array] = [hand_t, hand_s]
				var left: float = RestsAndStalls.set_off(
					0.0, at, values, 0, at.size(), reading, p, [], NAN, true, hand
				)
				var what: String = "reading %s pause %s pace %s" % [reading, pause, pace]
				assert_true(is_finite(left), what + ": a number")
				assert_lt(left, at[0] - 0.25 * p + 1e-9, what + ": before the first event")
				if at[0] - 0.25 * p > reading:
					assert_gt(left, reading - 1e-9, what + ": not before the press")


func test_a_slow_drag_of_100000_events_finishes() -> void:
	# A whole-pixel mouse at 1000 Hz sending only new pixels, the hand
	# crossing a pixel every 1.5 reports along a path of 10,000 px and back
	# over and over (66,667 px, 100,000 events), resting every 2,000 events.
	var along: Array = _path(
		[Vector2(10, 10), Vector2(10010, 10), Vector2(10, 10), Vector2(10010, 10)]
	)
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.proximity_radius = 32.0
	assert_true(drag.setup(along[0], along[1]))
	assert_true(drag.begin(Vector2(10, 10), 0.0, 0.0, 0))
	var x: float = 10.0
	var going: float = 1.0
	var t: float = 0.0
	for k: int in 100000:
		t += 0.0015 + (0.5 if k % 2000 == 1999 else 0.0)
		x += going
		if x >= 10010.0 or x <= 10.0:
			going = -going
		drag.motion(Vector2(x, 10), t, -1)
	var began: int = Time.get_ticks_usec()
	var map: DragimationTimeMap = drag.finish(0.0, 1.0)
	var took: float = (Time.get_ticks_usec() - began) / 1e6
	print("  a slow drag of 100000 events finished in %.3f s" % took)
	assert_not_null(map, "a map")
	assert_lt(took, LONG_FINISH_S, "finish (s)")


# Each key's error (frames) of the drag of where, handled as handed_over
# gives, with the clock reading reading at the press (empty: no map).
func _keys(where: PackedVector2Array, handled: Array, reading: float) -> PackedFloat64Array:
	var shifted: PackedFloat64Array = PackedFloat64Array()
	for h: float in handled[0]:
		shifted.append(h + reading)
	var along: Array = PressReports.path()
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.proximity_radius = 32.0
	if not drag.setup(along[0], along[1]):
		return PackedFloat64Array()
	if not drag.begin(where[0], 0.0, shifted[0], handled[1][0]):
		return PackedFloat64Array()
	for i: int in range(1, where.size()):
		drag.motion(where[i], shifted[i], handled[1][i])
	var map: DragimationTimeMap = drag.finish(0.0, PressReports.SOURCE_KEYS[-1])
	if map == null:
		return PackedFloat64Array()
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in PressReports.SOURCE_KEYS.size():
		# The map's playback is from the press.
		var key: float = map.playback_at(PressReports.SOURCE_KEYS[k])
		out.append((key - PressReports.TARGET_KEYS[k]) * PressReports.FPS)
	return out


# Where press_reports.gd's feature is at source time s with its way turned
# by angle about its start.
static func _turned(s: float, angle: float) -> Vector2:
	return PressReports.START + (PressReports.at(s) - PressReports.START).rotated(angle)


# A path through points, one source second end to end: [times, points].
func _path(points: Array[Vector2]) -> Array:
	var times: PackedFloat64Array = PackedFloat64Array()
	var out: PackedVector2Array = PackedVector2Array(points)
	for i: int in points.size():
		times.append(float(i) / maxf(1.0, points.size() - 1.0))
	return [times, out]
