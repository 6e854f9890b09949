extends "res://tests/runner/test_case.gd"
## A sketch's slow start on a 100 Hz whole-pixel mouse that, as X11 hands it
## over, reports every period while the hand moves, also within the pixel it
## was pressed at, and nothing while it rests: the hand set off a report
## before the first of those reports, as the drag reads it. The feature
## starts slowly (a crouch), so the first whole pixel away from the press
## comes several reports after the hand set off. In a game that draws at 5
## frames a second, as the demo game does under software rendering, each
## frame hands over every event since the one before, and the frame that
## handles the press reads its events a while before it gets to them.

const PressReports := preload("res://tests/support/press_reports.gd")
const QUARTER_FRAME: float = 0.25


func test_a_slow_start_sets_off_with_the_reports_at_the_press_pixel() -> void:
	for pause: float in [0.05, 0.3, 0.6]:
		var errors: PackedFloat64Array = _sketched(pause)
		assert_false(errors.is_empty(), "the sketch gave a map after a %s s pause" % pause)
		assert_lt(
			PressReports.mean(errors), QUARTER_FRAME, "after a %s s pause, mean key error" % pause
		)


func test_a_reaction_inside_the_press_frame_is_timed_where_it_happened() -> void:
	# The hand sets off after the press frame read its events and before it
	# handled them: the next frame brings a frame's worth of motions, a
	# report apart, in a window shorter than they need in the middle of
	# their reports.
	for pause: float in [0.036, 0.04, 0.044]:
		var errors: PackedFloat64Array = _sketched(pause, true)
		assert_false(errors.is_empty(), "the sketch gave a map after a %s s pause" % pause)
		assert_lt(
			PressReports.mean(errors), QUARTER_FRAME, "after a %s s pause, mean key error" % pause
		)


func test_an_eased_end_arrives_by_the_last_report() -> void:
	# The path eases into its end, so the hand crosses its last whole pixel
	# well before it arrives; on a mouse that reports within a pixel while
	# the hand moves, and nothing once it stops, the arrival is by the last
	# report, not read on past it from the pace.
	for framed: bool in [false, true]:
		for pause: float in [0.05, 0.3]:
			var errors: PackedFloat64Array = _sketched(pause, framed)
			assert_false(errors.is_empty(), "the sketch gave a map after a %s s pause" % pause)
			if errors.is_empty():
				continue
			assert_lt(
				absf(errors[-1]),
				QUARTER_FRAME,
				"after a %s s pause (framed: %s), the last key's error" % [pause, framed]
			)


# Each key's signed error in frames of the sketch whose hand set off pause s
# after the press and drew the path's shape at the target timing, each
# report an event at its own time, or handed over in the game's frames
# (framed; empty: no map).
func _sketched(pause: float, framed: bool = false) -> PackedFloat64Array:
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([PressReports.pen(0.0).round()])
	PressReports.add_acting(made, where, pause, PressReports.pen)
	return PressReports.sketched(
		where, PressReports.handed_over(made, framed, PressReports.SKETCH_GAME)
	)
