extends "res://tests/runner/test_case.gd"
## The sketch's side of test_press_pixel_rest.gd: the pen rests 0.3 / 0.6 s
## after the press while the mouse reports within the press pixel every
## period (a high-resolution mouse under a held hand's tremor), then the
## stroke sets off slowly as in test_sketch_press_pixel_reports.gd. Those
## reports lost the rest when read as the hand moving
## (RestsAndStalls.moving_since); the keys must come out as from a mouse
## that reports only a new pixel.

const PressReports := preload("res://tests/support/press_reports.gd")
## How much worse (frames) than a mouse that shows nothing within a pixel
## the reports of a resting hand may make the keys: none beyond rounding.
const SAME_ERROR: float = 0.02


func test_a_rest_reported_within_the_press_pixel_is_not_lost() -> void:
	for pause: float in [0.3, 0.6]:
		for framed: bool in [false, true]:
			var errors: PackedFloat64Array = _sketched(pause, framed, true)
			var unseen: PackedFloat64Array = _sketched(pause, framed, false)
			var what: String = "after a %s s rest (%s)" % [pause, "frames" if framed else "exact"]
			assert_false(errors.is_empty() or unseen.is_empty(), what + ": a map")
			assert_lt(
				PressReports.mean(errors),
				PressReports.mean(unseen) + SAME_ERROR,
				what + ": mean key error against a mouse that reports only a new pixel"
			)


# Each key's signed error in frames of the sketch whose hand rested pause s
# after the press, reporting, and drew the path's shape at the target timing, each
# report an event at its own time, or handed over in the game's frames
# (framed; empty: no map); within: the mouse reports every period, also
# within a pixel, otherwise only a new pixel.
func _sketched(pause: float, framed: bool, within: bool) -> PackedFloat64Array:
	var made: PackedFloat64Array = PackedFloat64Array([0.0])
	var where: PackedVector2Array = PackedVector2Array([PressReports.pen(0.0).round()])
	# The rest: a report every period at the press pixel (none from a
	# mouse that reports only a new pixel).
	if within:
		PressReports.add_rest(made, where, pause, PressReports.pen(0.0).round())
	PressReports.add_acting(made, where, pause, PressReports.pen, within)
	return PressReports.sketched(
		where, PressReports.handed_over(made, framed, PressReports.SKETCH_GAME)
	)
