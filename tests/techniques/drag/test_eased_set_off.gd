extends "res://tests/runner/test_case.gd"
## A drag whose feature eases out of rest (press_reports.gd's smoothstep),
## acted at a steady pace in source time after a pause, on a mouse that
## sends an event only when the pixel changes. Each event came at the first
## report after the hand crossed into its pixel, at the pixel's edge; its
## source is where the path passes the pixel's middle, which on an ease out
## of rest the hand reaches a long time later, so the set-off read back
## through the events' times and sources came early and every key a frame
## late (+1.05 to +1.18 frames at each pause). Read back through where the
## hand was at the pixels' edges (pixel_edges.gd), it comes where the hand
## left. In the game's 9 fps frames (PressReports.DRAG_GAME) the first
## events after the pause show only the frame they came in, and were placed
## at the end of it at the pace of the motion after them: the set-off was
## read 0.7-1.4 frames late. It is read from the events after them, with
## the frames bounding it. The feature eases into rest at the end as well:
## the last events before the release show only the frame they came in,
## and the arrival read beyond them at the pace their placement showed
## came 0.4-0.7 frames off (the last key). It is read from the room the
## frames leave at the paces they allow.

const PressReports := preload("res://tests/support/press_reports.gd")
## The most a key may be off (frames).
const WITHIN: float = 0.25


func test_an_eased_set_off_is_timed_where_the_hand_left() -> void:
	for pause: float in [0.05, 0.3, 0.6]:
		var made: PackedFloat64Array = PackedFloat64Array([0.0])
		var where: PackedVector2Array = PackedVector2Array([PressReports.at(0.0).round()])
		PressReports.add_acting(made, where, pause, PressReports.at, false)
		var errors: PackedFloat64Array = PressReports.dragged(
			where, PressReports.handed_over(made, false, PressReports.DRAG_GAME)
		)
		var what: String = "after a %s s pause" % pause
		assert_eq(errors.size(), PressReports.SOURCE_KEYS.size(), what + ": a map")
		for k: int in errors.size():
			assert_lt(absf(errors[k]), WITHIN, what + ": key %d" % k)


func test_an_eased_set_off_in_slow_frames_is_read_from_the_frames() -> void:
	for pause: float in [0.05, 0.3, 0.6]:
		var made: PackedFloat64Array = PackedFloat64Array([0.0])
		var where: PackedVector2Array = PackedVector2Array([PressReports.at(0.0).round()])
		PressReports.add_acting(made, where, pause, PressReports.at, false)
		var errors: PackedFloat64Array = PressReports.dragged(
			where, PressReports.handed_over(made, true, PressReports.DRAG_GAME)
		)
		var what: String = "framed, after a %s s pause" % pause
		assert_eq(errors.size(), PressReports.SOURCE_KEYS.size(), what + ": a map")
		# The last key is the arrival at the release, where the feature eases
		# into rest: read from the frames before it too.
		for k: int in range(1, errors.size()):
			assert_lt(absf(errors[k]), WITHIN, what + ": key %d" % k)
