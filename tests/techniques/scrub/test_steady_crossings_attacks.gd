extends "res://tests/runner/test_case.gd"
## Attacks on the scrub's slow runs placed jointly (steady_crossings.gd,
## BarCrossings.place in bar_crossings.gd): the ends of report_times and place_run
## (no events, too few, windows open, empty or reversed, a period of 0 or
## not a number, events at one pixel), and whole scrubs of a slow hand
## through the pointer model (pointer_model.gd) at 60, 125 and 1000 Hz, with
## the clock read at 0 or 1e6 s, going back a pixel now and then or jumping
## many, on a bar of 1 px or 100,000 px. The times stay numbers, in order,
## each within its frame's window and after the press; the map does not
## change with the clock's reading; a slow scrub of 100,000 events finishes.
## Then the stalled frame at the press (keeping_pace, before_latest): their
## ends, the stall matrix's cases with a stall there at 40 s and 10^6 s, a
## slow run after a jerk in that frame; and the defects found on the way,
## each a test named for it.

const SteadyCrossings := preload("res://addons/dragimation/techniques/steady_crossings.gd")
const PointerModel := preload("res://tests/support/pointer_model.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
const REPORT: float = 0.008
## How long a slow scrub of 100,000 events may take to finish (s): as the
## drag's (test_pixel_edges_attacks.gd); a cost that grew with the square
## of the events would take minutes.
const LONG_FINISH_S: float = 10.0


func test_report_times_at_the_ends_gives_a_time_or_nothing() -> void:
	var cases: Dictionary = {
		"none": [[], [], []],
		"one": [[1], [0.0], [0.05]],
		"three": [[1, 2, 3], [0.0, 0.0, 0.0], [0.05, 0.05, 0.05]],
		"one pixel": [[4, 4, 4, 4, 4], [0.0, 0.0, 0.0, 0.0, 0.0], [0.05, 0.05, 0.05, 0.05, 0.05]],
		"open": [[1, 2, 3, 4, 5], [-INF, 0.0, 0.0, 0.0, 0.0], [0.05, 0.05, INF, 0.05, 0.05]],
		"not numbers":
		[[1, 2, NAN, 4, 5], [0.0, NAN, 0.0, 0.0, 0.0], [0.05, 0.05, 0.05, NAN, 0.05]],
		"reversed": [[1, 2, 3, 4, 5], [0.05, 0.05, 0.05, 0.05, 0.05], [0.0, 0.0, 0.0, 0.0, 0.0]],
		"going back": [[5, 4, 3, 2, 1], [0.0, 0.0, 0.0, 0.0, 0.0], [0.05, 0.05, 0.05, 0.05, 0.05]],
	}
	for name: String in cases:
		var xs: PackedFloat64Array = PackedFloat64Array(cases[name][0])
		var earliest: PackedFloat64Array = PackedFloat64Array(cases[name][1])
		var latest: PackedFloat64Array = PackedFloat64Array(cases[name][2])
		for q: float in [REPORT, 0.0, NAN, -REPORT]:
			var what: String = "%s, period %s" % [name, q]
			var got: PackedFloat64Array = SteadyCrossings.report_times(xs, earliest, latest, 0.0, q)
			assert_eq(got.size(), xs.size(), what + ": one time for each event")
			for i: int in got.size():
				if is_nan(got[i]):
					continue
				assert_true(is_finite(got[i]), what + ": a number or nothing at %d" % i)
				# A time is a report the window holds, or between two of them.
				assert_gt(got[i], earliest[i] - q - 1e-12, what + ": not before its window")
				assert_lt(got[i], latest[i] + q + 1e-12, what + ": not after its window")


# Two defects of SteadyCrossings: _bounds returns the bounds on a line's
# time (the clock's) in a Vector2, rounded to single precision (62 ms at
# 10^6 s); and report_times takes an event where its stretches both ways put
# it a report apart or less (absf(ahead - back) <= q), which two reports
# exactly a report apart meet or miss by the rounding of the clock's
# reading.
func test_report_times_are_the_same_with_the_clock_far_from_zero() -> void:
	# A hand crossing a pixel every 12.3 ms, slowing to 20 ms part way, its
	# events in 30 fps frames (as test_steady_crossings.gd), the clock read
	# at 0 and 40 to 10^6 s: the lines through the windows are the same, so
	# is every report time (the mean over two reports too).
	for phase: float in [0.0, 0.0013, 0.0041, 0.0077]:
		var xs: PackedFloat64Array = PackedFloat64Array()
		var earliest: PackedFloat64Array = PackedFloat64Array()
		var latest: PackedFloat64Array = PackedFloat64Array()
		var crossing: float = 0.02 + phase
		for x: int in 60:
			crossing += 0.0123 if x < 30 else 0.02
			var report: float = REPORT * ceilf(crossing / REPORT)
			var poll: float = ceilf((report - 0.37 / 30.0) * 30.0 + 1e-9) / 30.0 + 0.37 / 30.0
			xs.append(x)
			earliest.append(poll - 1.0 / 30.0)
			latest.append(poll)
		var at_zero: PackedFloat64Array = SteadyCrossings.report_times(
			xs, earliest, latest, 0.0, REPORT
		)
		for reading: float in [40.0, 1e4, 1e6]:
			var shifted_earliest: PackedFloat64Array = PackedFloat64Array()
			var shifted_latest: PackedFloat64Array = PackedFloat64Array()
			for i: int in xs.size():
				shifted_earliest.append(earliest[i] + reading)
				shifted_latest.append(latest[i] + reading)
			var got: PackedFloat64Array = SteadyCrossings.report_times(
				xs, shifted_earliest, shifted_latest, reading, REPORT
			)
			for i: int in xs.size():
				var what: String = "phase %.4f, the clock at %s s, event %d" % [phase, reading, i]
				assert_eq(is_nan(got[i]), is_nan(at_zero[i]), what + ": placed at either")
				if not is_nan(got[i]) and not is_nan(at_zero[i]):
					assert_almost_eq(got[i] - reading, at_zero[i], 1e-7, what)


func test_place_run_keeps_every_event_in_order_within_its_window() -> void:
	# A hand crossing a pixel every 12.3 ms from phase on, the frames of
	# 30 fps, events placed first a report late; then the same with frames
	# that stall, and with every event in one frame.
	for frame: float in [1.0 / 30.0, 0.2, 5.0]:
		for phase: float in [0.0, 0.0013, 0.0077]:
			var xs: PackedFloat64Array = PackedFloat64Array()
			var times: PackedFloat64Array = PackedFloat64Array([0.0])
			var earliest: PackedFloat64Array = PackedFloat64Array([-INF])
			var latest: PackedFloat64Array = PackedFloat64Array([0.0])
			for x: int in 80:
				var report: float = REPORT * ceilf((0.02 + phase + 0.0123 * x) / REPORT)
				var poll: float = frame * ceilf(report / frame + 1e-9)
				xs.append(x)
				times.append(minf(report + REPORT, poll))
				earliest.append(poll - frame)
				latest.append(poll)
			SteadyCrossings.place_run(times, xs, earliest, latest, 1, 0.0, REPORT)
			var what: String = "frame %.3f phase %.4f" % [frame, phase]
			for i: int in range(1, times.size()):
				assert_gt(times[i], times[i - 1], what + ": event %d after the one before" % i)
				assert_true(
					times[i] >= earliest[i] and times[i] <= latest[i],
					what + ": event %d within its window" % i
				)


func test_a_slow_scrub_is_in_order_within_its_windows_at_every_rate() -> void:
	for rate: float in [60.0, 125.0, 1000.0]:
		for fps: float in [5.0, 30.0, 144.0]:
			var events: Array[Dictionary] = _creeping(rate, fps)
			var what: String = "%d Hz, %d fps" % [rate, fps]
			for reading: float in [0.0, 1e6]:
				var got: Array = _scrub(events, reading, Rect2(10, 0, 400, 20), what)
				assert_gt(got[1].size(), 1, what + ": a map at %s s" % reading)


# A defect of EventTiming._pace_beside (before today's changes): it sums the
# gaps between frames until they reach PACE_SPAN (0.4 s), so at 5 fps, frames
# of exactly 0.2 s, two or three bursts are taken as the rounding of the
# clock's reading has it (reading 28 s or more here): the last frame's events
# are spread up to 2.5 ms (125 Hz) and 6 ms (60 Hz) differently.
func test_a_slow_scrub_is_timed_the_same_with_the_clock_far_from_zero() -> void:
	for rate: float in [60.0, 125.0, 1000.0]:
		for fps: float in [5.0, 30.0, 144.0]:
			var events: Array[Dictionary] = _creeping(rate, fps)
			var what: String = "%d Hz, %d fps" % [rate, fps]
			var first: Array = _scrub(events, 0.0, Rect2(10, 0, 400, 20), what)
			for reading: float in [40.0, 1e6]:
				var far: Array = _scrub(events, reading, Rect2(10, 0, 400, 20), what)
				var at: String = what + ", the clock at %s s" % reading
				assert_eq(first[1].size(), far[1].size(), at + ": a map at either reading")
				for i: int in mini(first[1].size(), far[1].size()):
					assert_almost_eq(
						far[1][i] - far[1][0],
						first[1][i] - first[1][0],
						1e-6,
						at + ", tuple %d" % i
					)


func test_a_scrub_jumping_many_pixels_between_slow_runs_keeps_order() -> void:
	var model: PointerModel = PointerModel.new()
	model.fps = 10.0
	# Slow runs of 40 px, each followed by a jump of 60 px in one report.
	var hand: Callable = func(t: float) -> Vector2:
		var run: float = floorf(t / 1.0)
		return Vector2(20.0 + 100.0 * run + 40.0 * minf(1.0, fmod(t, 1.0) / 0.9), 10.0)
	var events: Array[Dictionary] = model.deliver(hand, 3.5)
	_scrub(events, 0.0, Rect2(10, 0, 400, 20), "jumps")


func test_a_scrub_on_a_bar_of_one_pixel_gives_a_map_or_a_reason() -> void:
	var model: PointerModel = PointerModel.new()
	var hand: Callable = func(t: float) -> Vector2: return Vector2(10.0 + 0.3 * t, 10.0)
	_scrub(model.deliver(hand, 4.0), 0.0, Rect2(10, 0, 1, 20), "a bar of 1 px")


func test_a_slow_scrub_of_100000_events_finishes() -> void:
	var model: PointerModel = PointerModel.new()
	model.fps = 60.0
	# 100,000 px at 0.8 px a report of a 125 Hz mouse: 1000 s.
	var hand: Callable = func(t: float) -> Vector2: return Vector2(10.0 + 100.0 * t, 10.0)
	var events: Array[Dictionary] = model.deliver(hand, 1000.0)
	assert_gt(events.size(), 99000, "events made")
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(10.0, 100010.0, 0.0, 100.0))
	var took: float = _finish_timed(scrub, events, "a slow scrub")
	assert_lt(took, LONG_FINISH_S, "finish (s)")


# A slow hand on a whole-pixel pointer at rate, delivered at fps: 50 px/s
# (0.4 px a report at 125 Hz), creeping back 2 px now and then.
func _creeping(rate: float, fps: float) -> Array[Dictionary]:
	var model: PointerModel = PointerModel.new()
	model.report_rate = rate
	model.fps = fps
	var hand: Callable = func(t: float) -> Vector2:
		return Vector2(20.0 + 50.0 * t - 2.0 * maxf(0.0, sin(7.0 * t)), 10.0)
	return model.deliver(hand, 4.0)


# Scrubs events (pointer_model.gd's) on bar with the clock read at base;
# asserts each event's time is a number in order after the press, within
# its frame's window; returns [the events' times, the map's playback times]
# (empty: no map, and a reason).
func _scrub(events: Array[Dictionary], base: float, bar: Rect2, what: String) -> Array:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(bar.position.x, bar.end.x, 0.0, 2.0), what + ": set up")
	var arrivals: PackedFloat64Array = PackedFloat64Array()
	var bursts: PackedInt32Array = PackedInt32Array()
	for e: Dictionary in StallMatrix.scrubbed(scrub, events, base):
		arrivals.append(base + e.arrival)
		bursts.append(e.burst)
	var times: PackedFloat64Array = scrub._recorded().times()
	assert_eq(times.size(), arrivals.size(), what + ": every event recorded")
	for i: int in range(1, times.size()):
		assert_true(is_finite(times[i]), what + ": a number at %d" % i)
		assert_gt(times[i], times[i - 1], what + ": event %d after the one before" % i)
		assert_lt(times[i], arrivals[i] + 1e-9, what + ": event %d by its handing over" % i)
		# Not before the frame before its own took its events (when it
		# handed over the first of them).
		var k: int = i
		while k > 0 and bursts[k] == bursts[i]:
			k -= 1
		while k > 0 and bursts[k - 1] == bursts[k]:
			k -= 1
		if bursts[k] != bursts[i]:
			assert_gt(times[i], arrivals[k] - 1e-9, what + ": event %d in its window" % i)
	var map: DragimationTimeMap = scrub.finish()
	if map == null:
		assert_false(scrub.failure().message.is_empty(), what + ": no map, and a reason")
		return [times, PackedFloat64Array()]
	return [times, map.get_playback()]


# SteadyCrossings.keeping_pace at the ends: no events, too few fast ones,
# no run, a pixel that is not a number or not finite, a hand going back.
# It counts at most the run's events, and none where no line in pixels per
# report passes through the fast ones.
func test_keeping_pace_at_the_ends_counts_no_more_than_the_run() -> void:
	var cases: Dictionary = {
		"none": [[], [], 0],
		"no run": [[1, 3, 5, 7, 9], [], 0],
		"three fast": [[1, 3, 5], [7, 9], 0],
		"not steady": [[1, 3, 9, 10, 20], [21, 22], 0],
		"going back": [[9, 7, 5, 3, 1], [-1, -3], 0],
		"not finite": [[1, 3, 5, 7, INF], [11, 13], 0],
	}
	for name: String in cases:
		var fast: PackedFloat64Array = PackedFloat64Array(cases[name][0])
		var run: PackedFloat64Array = PackedFloat64Array(cases[name][1])
		assert_eq(SteadyCrossings.keeping_pace(fast, run), cases[name][2], name)
	# A steady fast pace the whole run keeps: every event counted, no more.
	var steady: PackedFloat64Array = PackedFloat64Array([1, 3, 5, 7, 9, 11])
	assert_eq(SteadyCrossings.keeping_pace(steady, PackedFloat64Array([13, 15, 17])), 3, "all")
	var with_nan: int = SteadyCrossings.keeping_pace(
		PackedFloat64Array([1, 3, NAN, 7, 9]), PackedFloat64Array([11, 13])
	)
	assert_true(with_nan >= 0 and with_nan <= 2, "a pixel not a number: within the run")


# SteadyCrossings.before_latest with no events before the placed one (or
# placed before first), and with the clock read at 10^6 s: the same moves
# as at 0, to a part of a microsecond.
func test_before_latest_moves_the_same_with_the_clock_far_from_zero() -> void:
	var none: PackedFloat64Array = PackedFloat64Array([0.010, 0.018, 0.026, 0.0205])
	SteadyCrossings.before_latest(none, 3, 3, 0.0205, 0.0, REPORT)
	SteadyCrossings.before_latest(none, 3, 1, 0.0205, 0.0, REPORT)
	assert_eq(none, PackedFloat64Array([0.010, 0.018, 0.026, 0.0205]), "nothing to move")
	for at: float in [0.0205, 0.024]:
		var near: PackedFloat64Array = PackedFloat64Array([0.010, 0.018, 0.026, at])
		SteadyCrossings.before_latest(near, 0, 3, at, 0.0, REPORT)
		for reading: float in [40.0, 1e6]:
			var far: PackedFloat64Array = PackedFloat64Array()
			for t: float in [0.010, 0.018, 0.026, at]:
				far.append(reading + t)
			SteadyCrossings.before_latest(far, 0, 3, reading + at, reading, REPORT)
			for i: int in 4:
				assert_almost_eq(
					far[i] - reading,
					near[i],
					1e-7,
					"at %s, clock %s s, event %d" % [at, reading, i]
				)


# Every case of the stall matrix with a stall at the press (where
# keeping_pace and before_latest act), the clock read at 40 s and at 10^6
# s: the times stay numbers, in order, each within its frame's window and
# after the press, and there is a map.
func test_a_scrub_stalled_at_the_press_is_in_order_within_its_windows() -> void:
	var acted: int = 0
	for case: Dictionary in StallMatrix.cases():
		if case.model.stall_at_press <= 0.0:
			continue
		acted += 1
		var events: Array[Dictionary] = StallMatrix.scrub_events(case.model, case.pause)
		for reading: float in [StallMatrix.SCRUB_CLOCK, 1e6]:
			var got: Array = _scrub(events, reading, StallMatrix.BAR, case.name)
			assert_gt(got[1].size(), 1, case.name + ": a map at %s s" % reading)
	assert_eq(acted, StallMatrix.FPS.size() * StallMatrix.PAUSES.size() * StallMatrix.STALLS.size())


# A defect of SteadyCrossings.before_latest: where its bound is not a
# number (a period of 0, not a number or infinite, the placed event's time
# not a number, or -INF) it writes NAN or -INF into every event before the
# placed one; before_placed leaves them as they were. (Its caller passes a
# finite time and the report clock's period, so no scrub found reaches it.)
func test_before_latest_with_no_bound_leaves_the_events_as_they_were() -> void:
	var given: PackedFloat64Array = PackedFloat64Array([0.010, 0.018, 0.026, 0.0205])
	# [the placed event's time, the period]
	var cases: Array[PackedFloat64Array] = [
		PackedFloat64Array([0.0205, 0.0]),
		PackedFloat64Array([0.0205, NAN]),
		PackedFloat64Array([0.0205, INF]),
		PackedFloat64Array([NAN, REPORT]),
		PackedFloat64Array([-INF, REPORT]),
		PackedFloat64Array([INF, REPORT]),
	]
	for c: PackedFloat64Array in cases:
		var times: PackedFloat64Array = given.duplicate()
		SteadyCrossings.before_latest(times, 0, 3, c[0], 0.0, c[1])
		assert_eq(times, given, "placed at %s, period %s" % [c[0], c[1]])


# A defect of SteadyCrossings.keeping_pace (611dbe0): a run's pixels are
# one on from the one before, so where a line of about a pixel a report
# passes through the events before it (a slow hand's in the stalled frame
# at the press, one step of 2 px among them) it passes through the whole
# run, and keeping_pace tries one event more at a time, each try over
# every event so far: a slow hand at 0.5 px a report (125 Hz, 30 fps, a
# 0.15 s stall at the press, a 1.6 px jerk at 0.1 s) counted 617, 1242
# and 2492 events, finishing 659, 1284 and 2534 events in 0.24, 0.85 and
# 2.27 s (100,000 would take about an hour), 10,034 in 27.8 s. Allowed
# here: the 100,000-event slow scrub's whole budget, which that cost
# passes nearly three times over while a loaded machine's 1 s stays far
# within it (a tenth of it, for a tenth of the events, failed under load).
func test_a_slow_run_after_a_jerk_in_the_stalled_frame_finishes() -> void:
	var model: PointerModel = PointerModel.new()
	model.fps = 30.0
	model.stall_at_press = 0.15
	var acting: float = 160.0
	# A fast stretch at the end gives the report clock.
	var hand: Callable = func(t: float) -> Vector2:
		var x: float = 62.5 * t + (1.6 if t > 0.1 else 0.0)
		return Vector2(10.0 + x + 300.0 * clampf(t - acting, 0.0, 0.2), 10.0)
	var events: Array[Dictionary] = model.deliver(hand, acting + 0.3)
	assert_gt(events.size(), 9900, "events made")
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(10.0, 100010.0, 0.0, 100.0))
	var took: float = _finish_timed(scrub, events, "a slow run after a jerk")
	assert_lt(took, LONG_FINISH_S, "finish (s)")


# The hostile reader's two scrubs whose period was misread (3.85 ms at
# 1000 Hz with a hand fast for one frame, 19.4 ms at 60 Hz after a stalled
# press) put events up to 30 ms before the frame before theirs handed over:
# each event now stays in its window whatever the period read, and the
# 60 Hz one reads its period (a run no longer starts with a step the hand
# sped up across). The 1000 Hz period is still misread.
func test_a_misread_period_keeps_events_in_their_frames_windows() -> void:
	var fast_start: Callable = func(t: float) -> Vector2:
		return Vector2(10.0 + 3000.0 * minf(t, 0.03) + 250.0 * maxf(0.0, t - 0.03), 10.0)
	var jerk: Callable = func(t: float) -> Vector2:
		var x: float = 18.0 * t + (1.6 if t > 0.06 else 0.0) + 120.0 * clampf(t - 1.2, 0.0, 0.2)
		return Vector2(10.0 + x, 10.0)
	# [report rate, stall at the press, the hand, how long it acts]
	var cases: Array = [[1000.0, 0.0, fast_start, 1.5], [60.0, 0.15, jerk, 2.0]]
	for c: Array in cases:
		var model: PointerModel = PointerModel.new()
		model.report_rate = c[0]
		model.fps = 30.0
		model.stall_at_press = c[1]
		var events: Array[Dictionary] = model.deliver(c[2], c[3])
		_scrub(events, 0.0, Rect2(10, 0, 100000, 20), "%d Hz" % c[0])
	var model: PointerModel = PointerModel.new()
	model.report_rate = 60.0
	model.fps = 30.0
	model.stall_at_press = 0.15
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(10.0, 100010.0, 0.0, 2.0))
	StallMatrix.scrubbed(scrub, model.deliver(jerk, 2.0), 0.0)
	assert_almost_eq(scrub._recorded().period(), 1.0 / 60.0, 0.03 / 60.0, "60 Hz: the period read")


# Scrubs events on scrub (set up), then finishes it; asserts a map came and
# returns how long the finish took (s), printed with what.
func _finish_timed(
	scrub: DragimationScrubPerformance, events: Array[Dictionary], what: String
) -> float:
	StallMatrix.scrubbed(scrub, events, 0.0)
	var began: int = Time.get_ticks_usec()
	var map: DragimationTimeMap = scrub.finish()
	var took: float = (Time.get_ticks_usec() - began) / 1e6
	print("  %s of %d events finished in %.3f s" % [what, events.size(), took])
	assert_not_null(map, what + ": a map")
	return took
