extends "res://tests/runner/test_case.gd"
## Attacks on the event clock's rule for a frame with more motions than its
## window holds a report apart (EventTiming._before_overfull): such motions
## are laid a report apart back from their arrival, and the frame before
## moves back to end a report before them. The events must stay in the order
## they came and a pointer's reports at least most of a report apart (it
## reports no faster than its period, the rule's own premise), also where the
## motions laid back reach past more than the one frame before them.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
## The mouse's report period.
const REPORT: float = 0.008
## The game's frame.
const FRAME: float = 1.0 / 60.0
## Reports this close are closer than a pointer sends them.
const CLOSEST: float = 0.5 * REPORT


func test_an_overfull_frame_after_slow_frames_keeps_its_reports_apart() -> void:
	# The press, five frames of a slow hand (one motion each), then a frame
	# that hands over ten motions at once: laid a report apart they reach
	# back past the four frames before the one before them.
	var timing: EventTiming = EventTiming.new()
	var x: float = 100.0
	timing.add(0.0, 0, Vector2(x, 100), false)
	for f: int in range(1, 6):
		x += 1.0
		timing.add(f * FRAME, f, Vector2(x, 100))
	for i: int in 10:
		x += 3.0
		timing.add(6 * FRAME + 1e-5 * i, 6, Vector2(x, 100))
	_assert_reports_apart(timing, "after slow frames")


func test_an_overfull_frame_after_the_press_alone_keeps_the_press_first() -> void:
	# A slow game (9 fps) whose frame with the press read it at once and
	# handled it 0.1 s later, the hand moving from the press on: the next
	# frame brings eleven motions, more than its 13 ms window holds, so they
	# began before the press was handled, after the press.
	var timing: EventTiming = EventTiming.new()
	timing.add(0.1, 0, Vector2(100, 100), false)
	for i: int in 11:
		timing.add(0.113 + 1e-5 * i, 1, Vector2(103 + 3 * i, 100))
	_assert_reports_apart(timing, "after the press alone")


# The events' times are in the order they came, the motions (every event
# but the press, the first) at least CLOSEST apart.
func _assert_reports_apart(timing: EventTiming, what: String) -> void:
	var times: PackedFloat64Array = timing.times(timing.period())
	var closest: float = INF
	for i: int in range(1, times.size()):
		assert_gt(times[i], times[i - 1], "%s: event %d after the one before" % [what, i])
		if i >= 2:
			closest = minf(closest, times[i] - times[i - 1])
	assert_gt(closest, CLOSEST, "%s: the closest two motions (s)" % what)
