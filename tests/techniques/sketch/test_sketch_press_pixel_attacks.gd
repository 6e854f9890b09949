extends "res://tests/runner/test_case.gd"
## Attacks on the sketch's reading of when the hand set off and where in its
## press pixel the pen was (sketch_stroke.gd: _moving_since, _pressed_at, and
## the arrival _time_ends bounds), on the quick reaction of
## test_sketch_press_pixel_edge.gd: a line drawn at the target timing on a
## whole-pixel mouse that reports every report while the hand moves, also
## within a pixel, and nothing while it rests; the frame that handles the
## press stalls. Drawn the other ways (the pen leaves its pixel by the other
## edges), at 60 to 1000 Hz, from a mouse that sends only a new pixel and
## a pen tablet, after a creep within the press pixel that the hand rested
## after, with the first event exactly 1.5 reports after the press, with the
## clock far from zero or not a number, as two or three events, out of a
## fast start, with Shift held over the pause, retried after a failed
## finish, with a pointer clock carried from another pointer, and over the
## stall matrix's frame rates and stalls.

const Edge := preload("res://tests/techniques/sketch/test_sketch_press_pixel_edge.gd")
const PointerModel := preload("res://tests/support/pointer_model.gd")
const PressReports := preload("res://tests/support/press_reports.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const QUARTER_FRAME: float = 0.25
## Keys this close (frames) are the same key: the stroke's points are single
## precision, its times doubles.
const SAME_FRAMES: float = 1e-3
## How much worse (frames) than the same hand whose mouse sent nothing from
## inside the press pixel the reports of a creep it rested after may make a
## key: none beyond rounding.
const SAME_ERROR: float = 0.02
## The ways the line is drawn: as the edge test's (right and down), and
## mirrored (the pen leaves its pixel by the left or the top edge).
const WAYS: Array[Vector2] = [
	Vector2(40.0, 25.0), Vector2(-40.0, -25.0), Vector2(-40.0, 25.0), Vector2(40.0, -25.0)
]


func test_a_set_off_after_a_creep_in_the_press_pixel_is_where_the_reports_leave_it() -> void:
	# The hand creeps within its press pixel just after the press (the mouse
	# reports each report of it), rests, and sets off pressed near the edge
	# it leaves by: its first event is already a pixel on, more than a report
	# after the last from inside the press pixel. The mouse sent nothing in
	# between, so the hand set off within the report before that event, as
	# where no creep came before it (sketch_stroke.gd _moving_since); read
	# back along the pace from the press pixel's middle instead, the set-off
	# was 0.86 frames early and every key late by up to 0.79 frames. Framed,
	# the set-off comes after the stalled press frame (which brings the
	# creep): in it, the creep's reports and the first ones away come in one
	# burst that shows only that they came in it, a report apart as a slow
	# start's.
	for way: Vector2 in WAYS:
		for near: float in [0.45, 0.3]:
			var pressed: Vector2 = Vector2(signf(way.x), signf(way.y)) * near
			for pause: float in [0.1, 0.2, 0.3]:
				for framed: bool in [true, false]:
					if framed and pause <= Edge.STALL:
						continue
					var case: Dictionary = {
						"way": way, "pressed": pressed, "pause": pause, "framed": framed
					}
					var plain: PackedFloat64Array = _errors(case)
					case.creep = Vector2(0.01, 0.06)
					var crept: PackedFloat64Array = _errors(case)
					var what: String = _name(case)
					assert_eq(crept.size(), Edge.SOURCE_KEYS.size(), what + ": a map")
					assert_eq(plain.size(), Edge.SOURCE_KEYS.size(), what + ": a map without it")
					if crept.size() != plain.size() or crept.is_empty():
						continue
					for k: int in crept.size():
						assert_lt(
							absf(crept[k]),
							absf(plain[k]) + SAME_ERROR,
							"%s: key %d against %s without the creep" % [what, k, plain]
						)
					assert_lt(
						PressReports.mean(crept),
						QUARTER_FRAME + _half_report(125.0),
						"%s: mean key error of %s" % [what, crept]
					)


func test_a_quick_reaction_drawn_each_way_is_timed_wherever_in_its_pixel() -> void:
	# The edge test's line drawn the other ways: the pen leaves its press
	# pixel by the left or the top edge, pressed anywhere in it, the corners
	# included. After a 0.2 s pause the hand sets off right at a report: the
	# reports leave the set-off anywhere in the report after it, and the
	# sketch takes its middle, half a report late.
	for way: Vector2 in WAYS:
		for i: int in 3:
			for j: int in 3:
				var pressed: Vector2 = Vector2(i - 1, j - 1) * 0.45
				for pause: float in [0.05, 0.2, 0.3]:
					var case: Dictionary = {"way": way, "pressed": pressed, "pause": pause}
					_assert_within_reports(case, false)


func test_a_quick_reaction_at_60_to_1000_hz_is_timed_within_its_reports() -> void:
	# The reports pin the set-off and the arrival each to within a report,
	# which the sketch takes in its middle: half a report each way beyond a
	# quarter frame.
	for rate: float in [60.0, 240.0, 1000.0]:
		var slack: float = _half_report(rate)
		for near: float in [0.45, 0.0, -0.45]:
			for pause: float in [0.05, 0.3]:
				var case: Dictionary = {
					"rate": rate, "pressed": Vector2(near, near), "pause": pause
				}
				var errors: PackedFloat64Array = _errors(case)
				var what: String = _name(case)
				assert_eq(errors.size(), Edge.SOURCE_KEYS.size(), what + ": a map")
				if errors.is_empty():
					continue
				assert_lt(
					PressReports.mean(errors), QUARTER_FRAME + slack, "%s: %s" % [what, errors]
				)
				assert_lt(
					absf(errors[-1]),
					QUARTER_FRAME + 2.0 * slack,
					"%s: the last key of %s" % [what, errors]
				)


func test_a_mouse_that_sends_only_a_new_pixel_or_a_pen_keeps_the_press_where_reported() -> void:
	# Only a mouse that shows it reports every report (a report at the pixel
	# of the one before) shows where in its press pixel the pen was: one
	# that sends only a new pixel (as X11 does by default) leaves it
	# anywhere in it (its middle), and a pen tablet's sub-pixel positions
	# are where the pen was, at 120 and 240 Hz timed within a quarter frame
	# and half a report.
	for rate: float in [60.0, 120.0, 240.0, 1000.0]:
		for near: float in [0.45, -0.45]:
			for pause: float in [0.05, 0.3]:
				for framed: bool in [true, false]:
					var case: Dictionary = {
						"rate": rate,
						"pressed": Vector2(near, near),
						"pause": pause,
						"framed": framed,
						"each": false
					}
					var sketch: DragimationSketchPerformance = _drawn(case)
					var what: String = _name(case)
					assert_not_null(sketch, what + ": the stroke ended")
					if sketch != null:
						assert_eq(
							sketch._stroke.hand[0], sketch._stroke.points[0], what + ": the press"
						)
					if rate != 120.0 and rate != 240.0:
						continue
					case.erase("each")
					case.tablet = true
					sketch = _drawn(case)
					what = _name(case)
					assert_not_null(sketch, what + ": the stroke ended")
					if sketch == null:
						continue
					assert_eq(
						sketch._stroke.hand, sketch._stroke.points, what + ": where the pen was"
					)
					var errors: PackedFloat64Array = PressReports.key_errors(
						sketch.finish(0.0, Edge.SOURCE_KEYS[-1])
					)
					assert_eq(errors.size(), Edge.SOURCE_KEYS.size(), what + ": a map")
					if not errors.is_empty():
						assert_lt(
							PressReports.mean(errors),
							QUARTER_FRAME + _half_report(rate),
							"%s: %s" % [what, errors]
						)


func test_the_first_event_1_5_reports_after_the_press_is_timed_as_its_neighbours() -> void:
	# Events at their own times: the report before the first one away comes
	# 0.49, 0.5 and 0.51 reports after the press, so the first one away comes
	# just within, exactly at and just past the 1.5 reports within which the
	# hand may have moved on from the press.
	for phase: float in [0.51, 0.5, 0.49]:
		for near: float in [0.45, 0.0, -0.35]:
			var case: Dictionary = {
				"phase": phase, "pressed": Vector2(near, near), "pause": 0.01, "framed": false
			}
			var errors: PackedFloat64Array = _errors(case)
			var what: String = _name(case)
			assert_eq(errors.size(), Edge.SOURCE_KEYS.size(), what + ": a map")
			if not errors.is_empty():
				assert_lt(PressReports.mean(errors), QUARTER_FRAME, "%s: %s" % [what, errors])


func test_the_clock_far_from_zero_or_not_a_number() -> void:
	var pressed: Vector2 = Vector2(0.45, 0.45)
	var at_zero: PackedFloat64Array = _errors({"pressed": pressed})
	assert_eq(at_zero.size(), Edge.SOURCE_KEYS.size(), "a map at 0 s")
	for reading: float in [1e4, 1e6]:
		var got: PackedFloat64Array = _errors({"pressed": pressed, "clock": reading})
		assert_eq(got.size(), at_zero.size(), "the clock at %s s: a map" % reading)
		for k: int in mini(got.size(), at_zero.size()):
			assert_almost_eq(
				got[k], at_zero[k], SAME_FRAMES, "the clock at %s s: key %d" % [reading, k]
			)
	# Motions whose clock reads NaN or infinity are not recorded at all.
	var spoiled: PackedFloat64Array = _errors({"pressed": pressed, "spoil": true})
	assert_eq(spoiled.size(), at_zero.size(), "with unreadable motions: a map")
	for k: int in mini(spoiled.size(), at_zero.size()):
		assert_almost_eq(spoiled[k], at_zero[k], SAME_FRAMES, "with unreadable motions: key %d" % k)
	# A press whose clock is not a number is refused, and says why.
	var sketch: DragimationSketchPerformance = _set_up(Edge.WAY)
	assert_false(sketch.begin(Vector2(340, 260), NAN, 0), "a NaN press is refused")
	assert_false(sketch.failure().message.is_empty(), "and says why")
	assert_false(sketch.is_drawing(), "nothing is drawn")


func test_a_clock_that_jumps_far_keeps_the_stroke_finite_and_in_order() -> void:
	# Pressed at 10^6 s, the clock then reads from 0 (it went back: nothing
	# new) or jumps 10^6 s on mid-stroke: whatever the sketch makes of it,
	# each point's time is a number, in order, and a map is finite and in
	# order.
	for jump: float in [-1e6, 1e6]:
		var sketch: DragimationSketchPerformance = _set_up(Edge.WAY)
		var pen: Vector2 = Vector2(340, 260)
		assert_true(sketch.begin(pen, 1e6, -1), "began at 10^6 s")
		for r: int in range(1, 200):
			var t: float = 1e6 + 0.05 + r * Edge.REPORT
			if r > 100:
				t += jump
			sketch.motion(pen + Vector2(floorf(r / 3.0), floorf(r / 5.0)), t, -1)
		var what: String = "a clock jump of %s s" % jump
		if sketch.end_stroke():
			_assert_in_order(sketch, what)
			_assert_finite_map(sketch, what)


func test_a_stroke_of_two_or_three_events() -> void:
	# The press and one event a pixel on, more than 1.5 reports after it;
	# and with a report at that pixel again (the mouse reports every report).
	for repeated: bool in [false, true]:
		for gap: float in [0.02, 0.3]:
			var sketch: DragimationSketchPerformance = _set_up(Edge.WAY)
			var what: String = (
				"two events %s s apart%s" % [gap, ", then one again" if repeated else ""]
			)
			assert_true(sketch.begin(Vector2(340, 260), 5.0, -1), what + ": began")
			sketch.motion(Vector2(341, 261), 5.0 + gap, -1)
			if repeated:
				sketch.motion(Vector2(341, 261), 5.0 + gap + Edge.REPORT, -1)
			if sketch.end_stroke():
				_assert_in_order(sketch, what)
				_assert_finite_map(sketch, what)
			else:
				assert_false(sketch.failure().message.is_empty(), what + ": refused, and says why")


func test_shift_over_the_pause_a_retried_finish_and_another_pointers_clock() -> void:
	for near: float in [0.45, -0.35]:
		var pressed: Vector2 = Vector2(near, near)
		var plain: PackedFloat64Array = _errors({"pressed": pressed})
		assert_eq(plain.size(), Edge.SOURCE_KEYS.size(), "pressed at %s: a map" % near)
		# Shift held from the press until the hand set off: a held pose that
		# ends where the stroke begins changes nothing.
		var shifted: PackedFloat64Array = _errors({"pressed": pressed, "shift": true})
		# A finish that fails (a loop's finish asked for part of it) keeps
		# the stroke; the one after reads it again as if for the first time.
		var retried: PackedFloat64Array = _errors({"pressed": pressed, "retry": true})
		# A pointer clock carried from a 1000 Hz mouse says nothing of this
		# 125 Hz one.
		var clock: DragimationPointerClock = DragimationPointerClock.new()
		var other: PackedFloat64Array = _errors(
			{"pressed": pressed, "rate": 1000.0, "pointer_clock": clock}
		)
		assert_eq(other.size(), plain.size(), "the 1000 Hz stroke gave a map")
		assert_eq(clock.bounds().size(), 2, "the 1000 Hz stroke was remembered")
		var carried: PackedFloat64Array = _errors({"pressed": pressed, "pointer_clock": clock})
		var each: Dictionary = {
			"with Shift over the pause": shifted,
			"retried": retried,
			"with a 1000 Hz clock carried": carried
		}
		for what: String in each:
			var got: PackedFloat64Array = each[what]
			var at: String = "pressed at %s, %s" % [near, what]
			assert_eq(got.size(), plain.size(), at + ": a map")
			for k: int in mini(got.size(), plain.size()):
				assert_almost_eq(got[k], plain[k], SAME_FRAMES, at + ": key %d" % k)


func test_the_stall_matrix_keeps_every_time_finite_in_order_and_a_map() -> void:
	# The stall matrix's frame rates (5 to 144 fps), stalls (at the press and
	# mid-way) and pauses, on the mouse that reports every report.
	var cases: Array[Dictionary] = StallMatrix.cases()
	for case: Dictionary in cases:
		var what: String = case.name as String
		var sketch: DragimationSketchPerformance = _drawn(
			{"model": case.model, "pause": case.pause, "pressed": Vector2(0.45, 0.45)}
		)
		assert_true(sketch != null and sketch.is_matched(), what + ": the stroke matched")
		if sketch == null:
			continue
		_assert_in_order(sketch, what)
		_assert_finite_map(sketch, what)


func test_a_fast_start_leaves_the_press_at_its_pixels_middle() -> void:
	# The line eases out of a fast start (6 to 7.5 px a report at 125 Hz)
	# into a stop, the pen pressed in its pixel's middle: the first event
	# after the press is already 3 to 7 px on, and the events show nothing
	# of where in the press pixel the pen was (the hand crossed the rest of
	# it and more within the report), so the press stays at the middle.
	# Read back from the far pixel's edge it was put at the press pixel's
	# edge it leaves by, half a pixel off.
	for way: Vector2 in [Vector2(800, 500), Vector2(-1000, 625), Vector2(900, 0)]:
		for pause: float in [0.02, 0.05, 0.2, 0.3]:
			for framed: bool in [true, false]:
				var case: Dictionary = {"way": way, "pause": pause, "framed": framed, "eased": true}
				var sketch: DragimationSketchPerformance = _drawn(case)
				var what: String = _name(case)
				assert_not_null(sketch, what + ": the stroke ended")
				if sketch == null:
					continue
				var points: PackedVector2Array = sketch._stroke.points
				var hand: PackedVector2Array = sketch._stroke.hand
				assert_gt(absf(points[1].x - points[0].x), 2.0, what + ": a first step of pixels")
				for axis: int in 2:
					if absf(points[1][axis] - points[0][axis]) > 1.0:
						assert_eq(
							hand[0][axis], points[0][axis], what + ": the press, axis %d" % axis
						)
				_assert_within_reports(case, true)


# Checks that the sketch case draws (_drawn, on a 125 Hz mouse) gives a map
# whose mean key and last key (every key: each of them) are within a
# quarter frame and half a report.
func _assert_within_reports(case: Dictionary, every_key: bool) -> void:
	var errors: PackedFloat64Array = _errors(case)
	var what: String = _name(case)
	assert_eq(errors.size(), Edge.SOURCE_KEYS.size(), what + ": a map")
	if errors.is_empty():
		return
	var slack: float = _half_report(125.0)
	assert_lt(PressReports.mean(errors), QUARTER_FRAME + slack, "%s: %s" % [what, errors])
	for k: int in range(0 if every_key else errors.size() - 1, errors.size()):
		assert_lt(absf(errors[k]), QUARTER_FRAME + slack, "%s: key %d of %s" % [what, k, errors])


# Each key's signed error in frames of the sketch case draws (_drawn; empty:
# no map).
func _errors(case: Dictionary) -> PackedFloat64Array:
	var sketch: DragimationSketchPerformance = _drawn(case)
	if sketch == null or not sketch.is_matched():
		return PackedFloat64Array()
	if case.get("retry", false):
		sketch.loop_length = Edge.SOURCE_KEYS[-1] / 2.0
		assert_null(sketch.finish(0.0, Edge.SOURCE_KEYS[-1]), "the first finish failed")
		sketch.loop_length = 0.0
	return PressReports.key_errors(sketch.finish(0.0, Edge.SOURCE_KEYS[-1]))


# The sketch, its stroke ended (null: it did not end), of the edge test's line
# drawn along way (case.way; the edge test's WAY unless given; case.eased:
# eased along it, as _along) at its target timing, set off pause s
# (case.pause, 0.05 unless given) after the press, the pen pressed at
# case.pressed from its pixel's middle. The mouse reports at
# case.rate (125 Hz unless given) at case.phase of a report before each
# whole report, every report while the hand moves (also within a pixel;
# case.each false: only a new pixel) and nothing while it rests, up to a
# report at the arrival, each a whole pixel (case.tablet: where the pen
# was, sub-pixel, as a pen tablet reports it); with case.creep
# (Vector2(from, to), s) the hand creeps within the press pixel over it
# before it rests. Handed over by case.model (a PointerModel; unless given,
# at 60 fps, the press frame stalled the edge test's STALL), or each event
# at its own time (case.framed false), each at case.clock plus its time;
# case.spoil adds motions whose clock reads NaN or infinity; case.shift holds
# Shift from the press until the hand sets off; case.pointer_clock is the
# performance's pointer clock.
func _drawn(case: Dictionary) -> DragimationSketchPerformance:
	var way: Vector2 = case.get("way", Edge.WAY)
	var pause: float = case.get("pause", 0.05)
	var pressed: Vector2 = case.get("pressed", Vector2.ZERO)
	var period: float = 1.0 / float(case.get("rate", 125.0))
	var phase: float = case.get("phase", 0.0)
	var creep: Vector2 = case.get("creep", Vector2.ZERO)
	var origin: Vector2 = (Edge.START + Edge.OFFSET).round() + pressed
	var end: float = pause + Edge.TARGET_KEYS[-1]
	var tablet: bool = case.get("tablet", false)
	var eased: bool = case.get("eased", false)
	var sent: Array[Dictionary] = [
		{"kind": "press", "at": origin if tablet else origin.round(), "t": 0.0}
	]
	for r: int in range(1, ceili(end / period + phase) + 1):
		var t: float = minf(end, (r - phase) * period)
		if t <= 0.0:
			continue
		if t <= pause:
			if t >= creep.x and t <= creep.y:
				var crept: Vector2 = (
					Vector2(0.03, 0.03) * sin(PI * (t - creep.x) / (creep.y - creep.x))
				)
				sent.append({"kind": "motion", "at": (origin + crept).round(), "t": t})
			continue
		var s: float = TargetTiming.source_at(t - pause, Edge.TARGET_KEYS, Edge.SOURCE_KEYS)
		var pen: Vector2 = origin + way * _along(s, eased) * Edge.SCALE
		if tablet:
			sent.append({"kind": "motion", "at": pen, "t": t})
			continue
		pen = pen.round()
		if case.get("each", true) or pen != sent[-1].at:
			sent.append({"kind": "motion", "at": pen, "t": t})
	var model: PointerModel = case.get("model", null)
	if model == null:
		model = PointerModel.new()
		model.fps = 1.0 / Edge.FRAME
		model.stall_at_press = Edge.STALL
	var framed: bool = case.get("framed", true)
	var given: Array[Dictionary] = model.dispatch(sent) if framed else sent
	var clock: float = case.get("clock", 0.0)
	var sketch: DragimationSketchPerformance = _set_up(way, eased)
	sketch.pointer_clock = case.get("pointer_clock", null)
	for e: Dictionary in given:
		var at: float = clock + (e.arrival as float if framed else e.t as float)
		var burst: int = e.burst if framed else -1
		if e.kind == "press":
			assert_true(sketch.begin(e.at, at, burst), sketch.failure().message)
			if case.get("shift", false):
				sketch.mark_shift(true, at)
		else:
			if case.get("shift", false) and e.t > pause and sketch.is_drawing():
				sketch.mark_shift(false, at)
				case.shift = false
			sketch.motion(e.at, at, burst)
			if case.get("spoil", false):
				sketch.motion(e.at + Vector2.ONE, NAN, burst)
				sketch.motion(e.at - Vector2.ONE, INF, burst)
	if not sketch.end_stroke():
		return null
	return sketch


# A sketch set up on the edge test's line drawn along way, its times and
# points at 801 samples.
func _set_up(way: Vector2, eased: bool = false) -> DragimationSketchPerformance:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 801:
		var s: float = Edge.SOURCE_KEYS[-1] * i / 800.0
		times.append(s)
		points.append(Edge.START + way * _along(s, eased))
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	assert_true(sketch.setup(times, points), sketch.failure().message)
	return sketch


# How far along the line (in source seconds of its steady pace) the feature
# is at source time s: at that steady pace, or eased (at twice it from the
# start, slowing to a stop at the end).
func _along(s: float, eased: bool) -> float:
	if not eased:
		return s
	var u: float = s / Edge.SOURCE_KEYS[-1]
	return Edge.SOURCE_KEYS[-1] * u * (2.0 - u)


# Checks that the ended stroke's points have finite times, in order.
func _assert_in_order(sketch: DragimationSketchPerformance, what: String) -> void:
	var times: PackedFloat64Array = sketch._stroke.times
	for n: int in times.size():
		assert_true(is_finite(times[n]), "%s: point %d's time %s is a number" % [what, n, times[n]])
		if n > 0:
			assert_true(
				times[n] >= times[n - 1],
				"%s: point %d at %s after %s" % [what, n, times[n], times[n - 1]]
			)


# Checks that the ended stroke gives a map (when it matched) whose playback
# is finite and in order at every tenth of the clip.
func _assert_finite_map(sketch: DragimationSketchPerformance, what: String) -> void:
	if not sketch.is_matched():
		return
	var map: DragimationTimeMap = sketch.finish(0.0, Edge.SOURCE_KEYS[-1])
	assert_not_null(map, what + ": a map (%s)" % sketch.failure().message)
	if map == null:
		return
	var before: float = -INF
	for i: int in 11:
		var p: float = map.playback_at(Edge.SOURCE_KEYS[-1] * i / 10.0)
		assert_true(is_finite(p) and p >= before, "%s: playback %s after %s" % [what, p, before])
		before = p


# Half a report of a mouse at rate Hz, in frames: how far within the report
# the reports leave it in the sketch may take an end.
func _half_report(rate: float) -> float:
	return 0.5 / rate * PressReports.FPS


# What case is, for a message.
func _name(case: Dictionary) -> String:
	var parts: PackedStringArray = PackedStringArray()
	for key: String in case:
		if key != "model" and key != "pointer_clock":
			parts.append("%s %s" % [key, case[key]])
	return ", ".join(parts)
