extends "res://tests/runner/test_case.gd"
## A drag whose hand rests after the press holding the mouse, which reports
## within the press pixel every period while it rests (a high-resolution
## mouse under a hand's tremor: Godot on X11 hands over a motion for every
## report, also within a pixel), then sets off slowly as in
## test_slow_frame_press.gd. Reports at the press pixel a period apart read
## as the hand moving (RestsAndStalls.moving_since) put the departure at the
## first of them, at the press, and lost the rest (keys 7-14 frames off).
## Within a pixel a rest cannot be told from a slow start, so reports there
## for longer than a start takes to leave its pixel tell nothing of the
## departure, which is read back from the pace of the first pixels away
## (not within the quarter frame the reports give a slow start after a
## silent rest: docs/PRECISION.md).

const PressReports := preload("res://tests/support/press_reports.gd")
## The most a kept rest's keys are off (frames): a rest lost puts them its
## whole length off (9 and 18 frames here); kept, the departure is read back
## from the pace of the first pixels away, within a frame and a half.
const KEPT: float = 1.5
const QUARTER_FRAME: float = 0.25


func test_a_rest_reported_within_the_press_pixel_is_not_lost() -> void:
	for pause: float in [0.3, 0.6]:
		for exact: bool in [true, false]:
			var errors: PackedFloat64Array = _dragged(pause, exact)
			var what: String = "after a %s s rest (%s)" % [pause, "exact" if exact else "frames"]
			assert_false(errors.is_empty(), what + ": a map")
			assert_lt(PressReports.mean(errors), KEPT, what + ": mean key error")


func test_a_short_rest_reported_within_the_press_pixel_is_not_lost() -> void:
	# Reports at the press pixel for no longer than a slow start stays in
	# it: the first pixels away read back to a set-off a rest's length after
	# the first of them (in slow frames, further than the first frame leaves
	# open), so the hand rested there. Lost, the keys were the rest's whole
	# length off (1.3 to 4.4 frames).
	for rest: Array in [[0.05, true], [0.1, true], [0.15, true], [0.1, false], [0.15, false]]:
		var errors: PackedFloat64Array = _dragged(rest[0], rest[1])
		var what: String = "after a %s s rest (%s)" % [rest[0], "exact" if rest[1] else "frames"]
		assert_false(errors.is_empty(), what + ": a map")
		assert_lt(PressReports.mean(errors), QUARTER_FRAME, what + ": mean key error")


# Each key's signed error in frames of the drag whose hand rested pause s
# after the press, reporting, and went on at the target timing (empty: no
# map); exact: each event handed over on its own when it was made,
# otherwise by the game's frames.
func _dragged(pause: float, exact: bool) -> PackedFloat64Array:
	# The press at 0, the rest (a report every period at the press pixel),
	# then a report every period from the set-off on, the last where the
	# hand arrives at the end.
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([PressReports.START.round()])
	PressReports.add_rest(made, where, pause, PressReports.START.round())
	PressReports.add_acting(made, where, pause, PressReports.at)
	return PressReports.dragged(
		where, PressReports.handed_over(made, not exact, PressReports.DRAG_GAME)
	)
