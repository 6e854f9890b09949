extends "res://tests/runner/test_case.gd"
## A drag in a game that draws at 9 frames a second, as the demo game does
## under software rendering: a 100 Hz whole-pixel mouse that, as X11 hands
## it over, reports every period while the hand moves, also within a pixel,
## and nothing while it rests; each frame hands over every event since the
## one before, and the frame that handles the press reads its events a while
## before it gets to them. The feature starts slowly (a crouch), so the
## first whole pixel away from the press comes several reports after the
## hand set off.

const PressReports := preload("res://tests/support/press_reports.gd")
const QUARTER_FRAME: float = 0.25


func test_a_slow_start_sets_off_with_the_reports_at_the_press_pixel() -> void:
	# Each event at its exact time: the first whole pixel away comes 50 ms
	# after the hand set off, several reports after the first that showed
	# it moving within the press pixel.
	for pause: float in [0.05, 0.3, 0.6]:
		var errors: PackedFloat64Array = _dragged(pause, true)
		assert_false(errors.is_empty(), "the drag gave a map after a %s s pause" % pause)
		assert_lt(
			PressReports.mean(errors), QUARTER_FRAME, "after a %s s pause, mean key error" % pause
		)


func test_a_quick_reaction_in_the_press_frame_is_timed_where_it_happened() -> void:
	# The press frame reads the first motions well before it handles them,
	# so the next frame brings more motions than its own window holds a
	# report apart: the press frame's events came before them.
	for pause: float in [0.02, 0.05]:
		var errors: PackedFloat64Array = _dragged(pause)
		assert_false(errors.is_empty(), "the drag gave a map after a %s s pause" % pause)
		assert_lt(
			PressReports.mean(errors), QUARTER_FRAME, "after a %s s pause, mean key error" % pause
		)


# Each key's signed error in frames of the drag whose hand set off pause s
# after the press and went on at the target timing (empty: no map); exact:
# each event handed over on its own when it was made, otherwise by the
# game's frames.
func _dragged(pause: float, exact: bool = false) -> PackedFloat64Array:
	# The press at 0, then a report every period from the set-off on, the
	# last where the hand arrives at the end.
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([PressReports.START.round()])
	PressReports.add_acting(made, where, pause, PressReports.at)
	return PressReports.dragged(
		where, PressReports.handed_over(made, not exact, PressReports.DRAG_GAME)
	)
