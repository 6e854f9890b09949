extends "res://tests/runner/test_case.gd"
## Attacks on the sketch's arrival bounded by its last report where the
## pointer reported the hand within a pixel on the way (sketch_stroke.gd's
## _time_ends, the log's positions): the eased end of
## test_sketch_press_pixel_reports.gd with the clock read far from zero, at
## report rates of 60 to 1000 Hz, a stroke that ends with the press pixel's
## reports only, and a slow stroke of 100,000 events (a moving mouse
## reporting every report, within a pixel too) that must still finish.

const PressReports := preload("res://tests/support/press_reports.gd")
const QUARTER_FRAME: float = 0.25
## Where the game's clock may read at the press, in seconds.
const READINGS: Array[float] = [40.0, 1e4, 1e6]
## Keys this close (frames) are the same key: the stroke's points are
## single precision, its times doubles.
const SAME_FRAMES: float = 1e-3
## How long a slow sketch of 100,000 events may take to finish (s): as the
## drag's and the scrub's (test_pixel_edges_attacks.gd).
const LONG_FINISH_S: float = 10.0


func test_an_eased_end_arrives_the_same_with_the_clock_far_from_zero() -> void:
	for framed: bool in [false, true]:
		for pause: float in [0.05, 0.3]:
			var made: PackedFloat64Array = PackedFloat64Array([0.0])
			var where: PackedVector2Array = PackedVector2Array([PressReports.pen(0.0).round()])
			PressReports.add_acting(made, where, pause, PressReports.pen)
			var handled: Array = PressReports.handed_over(made, framed, PressReports.SKETCH_GAME)
			var at_zero: PackedFloat64Array = PressReports.sketched(where, handled)
			var what: String = "after a %s s pause (framed: %s)" % [pause, framed]
			assert_eq(at_zero.size(), PressReports.SOURCE_KEYS.size(), what + ": a map at 0 s")
			for reading: float in READINGS:
				var shifted: PackedFloat64Array = PackedFloat64Array()
				for h: float in handled[0]:
					shifted.append(h + reading)
				var got: PackedFloat64Array = PressReports.sketched(where, [shifted, handled[1]])
				var at: String = what + ", the clock at %s s" % reading
				assert_eq(got.size(), at_zero.size(), at + ": a map")
				for k: int in mini(got.size(), at_zero.size()):
					assert_almost_eq(got[k], at_zero[k], SAME_FRAMES, at + ": key %d" % k)


func test_an_eased_end_reported_again_within_its_pixel_arrives_by_the_last_report() -> void:
	# The mouse reports every period while the hand moves (also within a
	# pixel) at 60, 125 and 1000 Hz: the last key is within a quarter frame
	# of when the hand arrived. At 125 Hz the hand arrives between two
	# reports, so the pointer reports its last pixel again (11 times) while
	# the hand eases into it; those reports were taken as a still hand's,
	# and the arrival read from the pace of the points before (an ease,
	# early): 0.68 frames early, where the drag of the same reports is 0.24.
	for period: float in [1.0 / 60.0, 0.008, 0.001]:
		for pause: float in [0.05, 0.3]:
			var made: PackedFloat64Array = PackedFloat64Array([0.0])
			var where: PackedVector2Array = PackedVector2Array([PressReports.pen(0.0).round()])
			PressReports.add_acting(made, where, pause, PressReports.pen, true, period)
			var errors: PackedFloat64Array = PressReports.sketched(
				where, PressReports.handed_over(made, false, PressReports.SKETCH_GAME)
			)
			var what: String = "%.4f s reports, a %s s pause" % [period, pause]
			assert_eq(errors.size(), PressReports.SOURCE_KEYS.size(), what + ": a map")
			# Every key is measured from the set-off, which the reports at the
			# press pixel leave within a report and the sketch puts in its
			# middle (this hand set off at the start of it): half a report.
			var set_off: float = 0.5 * period * PressReports.FPS
			if errors.size() == PressReports.SOURCE_KEYS.size():
				assert_lt(
					absf(errors[-1]), QUARTER_FRAME + set_off, what + ": the last key's error"
				)


func test_a_slow_sketch_of_100000_events_finishes() -> void:
	# 100 s of a 1000 Hz mouse reporting every report (within a pixel too)
	# along the pen's 250 px: 100,001 events.
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([PressReports.pen(0.0).round()])
	for k: int in range(1, 100001):
		made.append(0.001 * k)
		where.append(PressReports.pen(PressReports.SOURCE_KEYS[-1] * k / 100000.0).round())
	var along: Array = PressReports.path()
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(along[0], along[1]), "set up")
	assert_true(sketch.begin(where[0], made[0], -1), "began")
	for i: int in range(1, where.size()):
		sketch.motion(where[i], made[i], -1)
	var began: int = Time.get_ticks_usec()
	assert_true(sketch.end_stroke() and sketch.is_matched(), "matched")
	var map: DragimationTimeMap = sketch.finish(0.0, PressReports.SOURCE_KEYS[-1])
	var took: float = (Time.get_ticks_usec() - began) / 1e6
	print("  a slow sketch of %d events ended and finished in %.3f s" % [made.size(), took])
	assert_not_null(map, "a map")
	assert_lt(took, LONG_FINISH_S, "end and finish (s)")
