extends "res://tests/runner/test_case.gd"
## A sketch's end on a whole-pixel mouse that reports every report of a
## moving hand, also within a pixel, and nothing while it rests: where the
## feature eases into its end the hand reaches its last pixel late, and
## where that pixel's first report is the stroke's last event the hand
## stopped before the next report (it would have made one had it moved on),
## so the end is not read on past it at the pace it came in at.

const PressReports := preload("res://tests/support/press_reports.gd")
## The most a key may be off, in frames: the hand is anywhere in its last
## pixel for up to a report.
const HALF_FRAME: float = 0.5


func test_the_last_key_ends_by_the_report_after_the_last_event() -> void:
	for framed: bool in [false, true]:
		for pause: float in [0.05, 0.3]:
			var made: PackedFloat64Array = PackedFloat64Array([0.0])
			var where: PackedVector2Array = PackedVector2Array([PressReports.pen(0.0).round()])
			PressReports.add_acting(made, where, pause, PressReports.pen)
			# The stroke ends where the hand arrived, in a pixel it first
			# reported at its last report.
			assert_ne(where[-1], where[-2], "the last pixel is first reported last")
			var errors: PackedFloat64Array = PressReports.sketched(
				where, PressReports.handed_over(made, framed, PressReports.SKETCH_GAME)
			)
			var what: String = "after a %s s pause%s" % [pause, ", in frames" if framed else ""]
			assert_false(errors.is_empty(), "the sketch gave a map %s" % what)
			if errors.is_empty():
				continue
			assert_lt(absf(errors[-1]), HALF_FRAME, "%s, the last key's error" % what)
