extends "res://tests/runner/test_case.gd"
## The timing you act is the timing you get: a scripted pointer
## on a known clock, with a pause after the press and one mid-way, its
## events handed over in bursts at slow editor frame rates, must give the
## time map it acted within a quarter of a 30 fps frame, with every technique.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const InputAccumulation := preload("res://addons/dragimation/techniques/input_accumulation.gd")
const PointerModel := preload("res://tests/support/pointer_model.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
## The pointer's own clock: a 125 Hz mouse, integer pixel positions.
const POINTER_RATE: float = 125.0
const START_PAUSE: float = 0.3
const MID_PAUSE: float = 0.5
## The pause comes where the acted timing reaches the key at 1.0 s.
const MID_AT: float = 1.1
const TOLERANCE: float = 0.25 / 30.0
## The path: a line, 200 px per source second, from (100, 300).
const ORIGIN: Vector2 = Vector2(100, 300)
const PX_PER_SECOND: float = 200.0


func test_exact_event_times_come_back_unchanged() -> void:
	var timing: EventTiming = EventTiming.new()
	var expected: PackedFloat64Array = PackedFloat64Array([5.0, 5.01, 5.02, 5.5, 5.51, 5.52])
	for t: float in expected:
		timing.add(t)
	var got: PackedFloat64Array = timing.times(timing.period())
	for i: int in expected.size():
		assert_almost_eq(got[i], expected[i], 1e-9, "event %d" % i)
	assert_almost_eq(timing.period(), 0.01, 1e-9)


func test_a_full_burst_is_spread_over_its_frame() -> void:
	var timing: EventTiming = EventTiming.new()
	# Frames 0.1 s apart, 10 events each: a 100 Hz pointer, whose events lie
	# in the middle of their report periods on average.
	for frame: int in 4:
		for i: int in 10:
			timing.add(1.0 + 0.1 * frame, frame)
	var got: PackedFloat64Array = timing.times(timing.period())
	assert_almost_eq(timing.period(), 0.01, 1e-9)
	for i: int in 40:
		assert_almost_eq(got[i], 0.905 + 0.01 * i, 1e-6, "event %d at its own time" % i)


func test_a_burst_after_a_rest_ends_half_a_period_before_it_arrived() -> void:
	var timing: EventTiming = EventTiming.new()
	for frame: int in 3:
		for i: int in 10:
			timing.add(1.0 + 0.1 * frame, frame)
	# Still for 0.6 s, then 3 events in the last 30 ms before frame 9.
	for i: int in 3:
		timing.add(1.9, 9)
	var got: PackedFloat64Array = timing.times(timing.period())
	assert_almost_eq(got[30], 1.875, 1e-6)
	assert_almost_eq(got[32], 1.895, 1e-6)


func test_drag_pauses_and_bursts_at_10_fps() -> void:
	_check_drag(10.0)


func test_drag_pauses_and_bursts_at_30_fps() -> void:
	_check_drag(30.0)


func test_scrub_pauses_and_bursts_at_10_and_30_fps() -> void:
	for fps: float in [10.0, 30.0]:
		var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
		assert_true(
			scrub.setup(ORIGIN.x, ORIGIN.x + 2.0 * PX_PER_SECOND, 0.0, 2.0), scrub.failure().message
		)
		var bursts: Array[Dictionary] = _bursts(fps)
		assert_true(
			scrub.begin(ORIGIN.x, bursts[0].arrival, bursts[0].frame), scrub.failure().message
		)
		for b: Dictionary in bursts.slice(1):
			scrub.motion(b.at.x, b.arrival, b.frame)
		var map: DragimationTimeMap = scrub.finish()
		assert_not_null(map, scrub.failure().message)
		_assert_map(map, "scrub at %d fps" % fps)


func test_sketch_pauses_and_bursts_at_10_and_30_fps() -> void:
	for fps: float in [10.0, 30.0]:
		# A path with one turn (a salient point at 1.0 s), sketched beside it.
		var times: PackedFloat64Array = PackedFloat64Array()
		var path: PackedVector2Array = PackedVector2Array()
		for i: int in 201:
			times.append(i / 100.0)
			path.append(_on_v(i / 100.0))
		var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
		assert_true(sketch.setup(times, path), sketch.failure().message)
		var bursts: Array[Dictionary] = _bursts(fps, Vector2(0, 200))
		assert_true(sketch.begin(bursts[0].at, bursts[0].arrival, bursts[0].frame))
		for b: Dictionary in bursts.slice(1):
			sketch.motion(b.at, b.arrival, b.frame)
		assert_true(sketch.end_stroke(), sketch.failure().message)
		assert_true(sketch.is_matched(), "path and stroke turn once each")
		var map: DragimationTimeMap = sketch.finish(0.0, 2.0)
		assert_not_null(map, sketch.failure().message)
		# A sketch times its salient points (and the ends) exactly; between
		# them it spreads time along the stroke, which a pause bends, so only
		# those are checked.
		var start: float = map.playback_at(0.0)
		assert_almost_eq(map.playback_at(1.0) - start, MID_AT, TOLERANCE, "turn at %d fps" % fps)
		assert_almost_eq(
			map.playback_at(2.0) - start, TARGET_KEYS[-1] + MID_PAUSE, TOLERANCE, "end"
		)


func test_input_accumulation_is_off_while_performing_and_restored() -> void:
	var saved: bool = Input.use_accumulated_input
	for setting: bool in [true, false]:
		Input.use_accumulated_input = setting
		var drag: DragimationDragPerformance = _line_drag()
		assert_true(drag.begin(ORIGIN, 0.0, 1.0))
		assert_false(Input.use_accumulated_input, "off during the drag")
		drag.motion(ORIGIN + Vector2(50, 0), 1.1)
		assert_not_null(drag.finish(0.0, 2.0))
		assert_eq(Input.use_accumulated_input, setting, "restored on finish")
		assert_true(drag.begin(ORIGIN, 0.0, 2.0))
		drag.cancel()
		assert_eq(Input.use_accumulated_input, setting, "restored on cancel")
		assert_true(drag.begin(ORIGIN, 0.0, 3.0))
		assert_null(drag.finish(0.0, 2.0), "nothing moved: an error")
		assert_eq(Input.use_accumulated_input, setting, "restored on error")
		assert_false(drag.begin(ORIGIN + Vector2(0, 200), 0.0, 4.0), "far from the feature")
		assert_eq(Input.use_accumulated_input, setting, "a refused press changes nothing")
		var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
		assert_true(scrub.setup(0.0, 100.0, 0.0, 2.0) and scrub.begin(10.0, 1.0))
		var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
		assert_true(
			sketch.setup(
				PackedFloat64Array([0.0, 1.0]), PackedVector2Array([ORIGIN, Vector2(9, 9)])
			)
		)
		assert_true(sketch.begin(ORIGIN, 1.0))
		assert_false(Input.use_accumulated_input, "off while any performance runs")
		scrub.cancel()
		assert_false(Input.use_accumulated_input, "the sketch still runs")
		sketch = null
		assert_eq(Input.use_accumulated_input, setting, "a dropped performance gives it back")
		assert_eq(InputAccumulation.holds(), 0)
	Input.use_accumulated_input = saved


func _check_drag(fps: float) -> void:
	var drag: DragimationDragPerformance = _line_drag()
	var bursts: Array[Dictionary] = _bursts(fps)
	assert_true(
		drag.begin(bursts[0].at, 0.0, bursts[0].arrival, bursts[0].frame), drag.failure().message
	)
	for b: Dictionary in bursts.slice(1):
		drag.motion(b.at, b.arrival, b.frame)
	var map: DragimationTimeMap = drag.finish(0.0, 2.0)
	assert_not_null(map, drag.failure().message)
	_assert_map(map, "drag at %d fps" % fps)


func _line_drag() -> DragimationDragPerformance:
	var times: PackedFloat64Array = PackedFloat64Array([0.0, 2.0])
	var points: PackedVector2Array = PackedVector2Array(
		[ORIGIN, ORIGIN + Vector2(2.0 * PX_PER_SECOND, 0)]
	)
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	assert_true(drag.setup(times, points), drag.failure().message)
	return drag


# Keys of the acted timing: the target, the keys after the mid-way pause
# later by it; the pause after the press costs nothing.
func _assert_map(map: DragimationTimeMap, what: String) -> void:
	var start: float = map.playback_at(0.0)
	for i: int in SOURCE_KEYS.size():
		var expected: float = TARGET_KEYS[i] + (MID_PAUSE if TARGET_KEYS[i] > MID_AT else 0.0)
		var got: float = map.playback_at(SOURCE_KEYS[i]) - start
		assert_almost_eq(got, expected, TOLERANCE, "%s: key %d" % [what, i])
	# Just after the pause's key the motion starts at the departure.
	var after: float = map.playback_at(1.0 + 1e-3) - start
	assert_almost_eq(after, MID_AT + MID_PAUSE, TOLERANCE + 0.01, "%s: departure" % what)


# The sketch's path at source time s: a V turning at 1.0 s.
func _on_v(s: float) -> Vector2:
	return ORIGIN + Vector2(PX_PER_SECOND * s, -100.0 * (1.0 - absf(s - 1.0)))


# The pointer's events (on its own 125 Hz clock, only when the integer
# position changes: a still pointer sends nothing) handed over in the bursts
# of editor frames at fps: [{"at", "arrival", "frame"}], the press first.
func _bursts(fps: float, sketch_offset: Vector2 = Vector2.INF) -> Array[Dictionary]:
	var press_time: float = 50.0
	var frame_phase: float = 0.37 / fps
	var events: Array[Dictionary] = []
	var last: Vector2 = Vector2.INF
	var end: float = START_PAUSE + TARGET_KEYS[-1] + MID_PAUSE
	for k: int in ceili(end * POINTER_RATE) + 2:
		var t: float = k / POINTER_RATE
		var acted: float = clampf(t - START_PAUSE, 0.0, INF)
		if acted > MID_AT:
			acted = maxf(MID_AT, acted - MID_PAUSE)
		var s: float = TargetTiming.source_at(acted, TARGET_KEYS, SOURCE_KEYS)
		var at: Vector2 = (
			_on_v(s) + sketch_offset
			if sketch_offset != Vector2.INF
			else ORIGIN + Vector2(PX_PER_SECOND * s, 0.0)
		)
		at = at.round()
		if k > 0 and at == last:
			continue
		last = at
		events.append({"at": at, "t": press_time + t})
	var out: Array[Dictionary] = []
	var frame: int = -1
	var handled: int = 0
	for e: Dictionary in events:
		# An event is handled at the first frame after it happened, each one
		# of a burst a little after the one before.
		var f: int = ceili((e.t - press_time - frame_phase) * fps)
		handled = handled + 1 if f == frame else 0
		frame = f
		var arrival: float = press_time + frame_phase + f / fps + 2e-4 * handled
		out.append({"at": e.at, "arrival": arrival, "frame": f})
	return out


func test_a_hand_turning_short_of_a_hairpin_is_timed_where_it_turned() -> void:
	# Out along y = 0 to x = 100 in 1 s, back along y = 4 in the next second.
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 201:
		times.append(i / 100.0)
		points.append(ORIGIN + (Vector2(i, 0) if i <= 100 else Vector2(200 - i, 4)))
	for band: float in [96.0, 0.0]:
		var drag: DragimationDragPerformance = DragimationDragPerformance.new()
		drag.fit_band = band
		assert_true(drag.setup(times, points), drag.failure().message)
		assert_true(drag.begin(ORIGIN, 0.0, 10.0))
		# The hand turns 12 px short, at the turn's time, 100 events a second.
		for e: int in range(1, 201):
			var t: float = e / 100.0
			var x: float = 88.0 * (t if t <= 1.0 else 2.0 - t)
			drag.motion(ORIGIN + Vector2(x, 0.0 if t <= 1.0 else 4.0), 10.0 + t)
		var map: DragimationTimeMap = drag.finish(0.0, 2.0)
		assert_not_null(map, drag.failure().message)
		var turn: float = map.playback_at(1.0) - map.playback_at(0.0)
		if band > 0.0:
			assert_almost_eq(turn, 1.0, 1.0 / 30.0, "fitted: the turn where the hand turned")
		else:
			assert_gt(turn, 1.0 + 2.0 / 30.0, "live only: the turn comes late")


func test_a_stalled_frame_is_not_a_rest() -> void:
	# One merged event per 30 fps frame (as with accumulated input), no pause,
	# and the program deaf from 0.4 s to 0.7 s of the performance while the
	# pointer goes on at its steady pace: the motion across the stall is no
	# hold (taken for a rest, 0.55 s would come out at about 0.68 s).
	var drag: DragimationDragPerformance = _line_drag()
	assert_true(drag.begin(ORIGIN, 0.0, 50.0, 0))
	for f: int in range(1, 80):
		var t: float = f / 30.0
		if t > 0.4 and t < 0.7:
			continue
		var s: float = TargetTiming.source_at(t, TARGET_KEYS, SOURCE_KEYS)
		drag.motion((ORIGIN + Vector2(PX_PER_SECOND * s, 0.0)).round(), 50.0 + t, f)
	var map: DragimationTimeMap = drag.finish(0.0, 2.0)
	assert_not_null(map, drag.failure().message)
	var start: float = map.playback_at(0.0)
	var inside: float = TargetTiming.source_at(0.55, TARGET_KEYS, SOURCE_KEYS)
	assert_almost_eq(map.playback_at(inside) - start, 0.55, 1.0 / 30.0, "inside the stall")
	for i: int in SOURCE_KEYS.size():
		var got: float = map.playback_at(SOURCE_KEYS[i]) - start
		assert_almost_eq(got, TARGET_KEYS[i], 1.0 / 30.0, "key %d" % i)


func test_the_trend_filter_times_a_shaky_hand_closer() -> void:
	# A straight path, 100 px per second of source time; the hand acts half
	# speed for 1 s, then 1.5 times, with 2 px of jitter at 120 Hz.
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 201:
		times.append(i / 100.0)
		points.append(ORIGIN + Vector2(i, 0))
	var keys: PackedFloat64Array = PackedFloat64Array([0.25, 0.5, 1.25, 1.75])
	var targets: PackedFloat64Array = PackedFloat64Array([0.5, 1.0, 1.5, 1.8333])
	var errors: Array[float] = []
	for trend: float in [0.0, 2.0]:
		var total: float = 0.0
		for run: int in 10:
			var rng: RandomNumberGenerator = RandomNumberGenerator.new()
			rng.seed = 100 + run
			var drag: DragimationDragPerformance = DragimationDragPerformance.new()
			drag.fit_trend = trend
			assert_true(drag.setup(times, points), drag.failure().message)
			assert_true(drag.begin(ORIGIN, 0.0, 10.0))
			for e: int in range(1, 241):
				var t: float = e / 120.0
				var s: float = 0.5 * t if t <= 1.0 else 0.5 + 1.5 * (t - 1.0)
				var jitter: Vector2 = Vector2(rng.randfn(0.0, 2.0), rng.randfn(0.0, 2.0))
				drag.motion(ORIGIN + Vector2(100.0 * s, 0.0) + jitter, 10.0 + t)
			var map: DragimationTimeMap = drag.finish(0.0, 2.0)
			assert_not_null(map, drag.failure().message)
			for k: int in keys.size():
				total += absf(map.playback_at(keys[k]) - targets[k]) * 30.0 / (10 * keys.size())
		errors.append(total)
	assert_lt(errors[1], 0.8 * errors[0], "filtered %.3f vs %.3f frames" % [errors[1], errors[0]])
	assert_lt(errors[1], 0.25, "filtered %.3f frames" % errors[1])


func test_a_slow_hand_after_a_stall_keeps_the_pace_the_bursts_after_it_show() -> void:
	# The press stalls its frame for 0.4 s while a slow hand sets off (a
	# pixel every 2.1 reports), at 144 fps after it: each later event comes
	# on its own after frames with none, and the time since the burst before
	# is the hand's. The stalled burst's events take that pace, not a report
	# period or a frame each: the time from its first event to its last
	# within a quarter frame of the truth, at every frame phase.
	for phase: int in 5:
		var model: PointerModel = PointerModel.new()
		model.fps = 144.0
		model.stall_at_press = 0.4
		model.frame_phase = phase / 5.0
		var hand: Callable = func(t: float) -> Vector2: return Vector2(100.0 + 60.0 * t, 50.0)
		var events: Array[Dictionary] = model.deliver(hand, 1.2)
		var timing: EventTiming = EventTiming.new()
		var stalled: PackedInt32Array = PackedInt32Array()
		for e: Dictionary in events:
			var i: int = timing.add(10.0 + e.arrival, e.burst, e.at, e.kind == "motion")
			if e.kind == "motion" and e.arrival > 0.3 and e.arrival < 0.41:
				stalled.append(i)
		var got: PackedFloat64Array = timing.times(timing.period())
		assert_true(
			stalled.size() >= 10,
			"phase %d: %d events in the stalled frame" % [phase, stalled.size()]
		)
		if stalled.size() < 10:
			return
		var first: int = stalled[0]
		var last: int = stalled[-1]
		var truth: float = events[last].t - events[first].t
		assert_almost_eq(
			got[last] - got[first], truth, TOLERANCE, "phase %d: the stalled burst's span" % phase
		)


func test_events_handed_over_a_frame_late_are_timed_where_they_happened() -> void:
	# A fast hand (an event every 10 ms report) at 10 fps on a busy machine:
	# one 0.385 s frame hands over only the first 20 of its 38 events, the
	# next 0.175 s frame the other 18 with its own 18. Each event lies where
	# it happened, within a quarter frame, not squeezed into the frame that
	# brought it.
	var timing: EventTiming = EventTiming.new()
	var truth: PackedFloat64Array = PackedFloat64Array()
	var arrivals: PackedFloat64Array = PackedFloat64Array([0.1, 0.2, 0.3, 0.685, 0.86, 0.96, 1.06])
	var counts: PackedInt32Array = PackedInt32Array([10, 10, 10, 20, 36, 10, 10])
	var t: float = 0.005
	for frame: int in arrivals.size():
		for i: int in counts[frame]:
			timing.add(5.0 + arrivals[frame], frame, Vector2(100.0 + 3.0 * truth.size(), 50.0))
			truth.append(t)
			t += 0.01
	var got: PackedFloat64Array = timing.times(timing.period())
	var worst: float = 0.0
	for i: int in truth.size():
		worst = maxf(worst, absf(got[i] - 5.0 - truth[i]))
	assert_eq(truth.size(), 106)
	assert_true(worst <= TOLERANCE, "%.1f ms off at worst" % (worst * 1000.0))


func test_a_frame_the_hand_rested_in_is_not_spread_over() -> void:
	# A fast hand moves for 0.08 s of a 0.385 s frame and rests the rest of
	# it; the frame hands over only 3 of its 8 events, the next 0.1 s frame
	# the other 5 with the 10 the hand made after the rest. The next frame is
	# overfull, but the two frames' events cannot fill both windows, so they
	# are no stretch of steady motion: the next frame's events stay in its
	# own window, not spread back over the rest.
	var timing: EventTiming = EventTiming.new()
	var arrivals: PackedFloat64Array = PackedFloat64Array([0.1, 0.2, 0.3, 0.685, 0.785, 0.885])
	var counts: PackedInt32Array = PackedInt32Array([10, 10, 10, 3, 15, 10])
	var x: float = 100.0
	for frame: int in arrivals.size():
		for i: int in counts[frame]:
			timing.add(5.0 + arrivals[frame], frame, Vector2(x, 50.0))
			x += 3.0
	var got: PackedFloat64Array = timing.times(timing.period())
	assert_eq(got.size(), 58)
	# Events 33 to 47 came in the frame handed over at 0.785 s (each may be
	# put up to EventTiming.LATENCY before it, on the report grid).
	var window_start: float = 0.685 - EventTiming.LATENCY
	assert_true(got[33] - 5.0 >= window_start, "its first event at %.3f s" % (got[33] - 5.0))
	assert_true(got[47] - 5.0 <= 0.785 + 1e-9, "its last event at %.3f s" % (got[47] - 5.0))


func test_a_hand_slowing_and_speeding_up_keeps_the_report_clock() -> void:
	# A hand on a whole-pixel 125 Hz mouse at 144 fps, fast (1.7 px a
	# report) then slow (0.65 px: it skips reports) and fast and slow again,
	# as on a short timeline: each event comes on its own, within a frame
	# after it happened, so its report is known. The fast stretches are a
	# second apart, and the slow step into the second one skipped a report:
	# every event stays on its own report, within a quarter of one, at every
	# frame phase.
	var worst: float = 0.0
	var count: int = 0
	for phase: int in 5:
		var model: PointerModel = PointerModel.new()
		model.fps = 144.0
		model.frame_phase = phase / 5.0
		var hand: Callable = func(t: float) -> Vector2:
			var s: float = TargetTiming.source_at(t, TARGET_KEYS, SOURCE_KEYS)
			return Vector2(10.0 + 130.0 * s, 10.0)
		var events: Array[Dictionary] = model.deliver(hand, TARGET_KEYS[-1] + 0.08)
		var timing: EventTiming = EventTiming.new()
		for e: Dictionary in events:
			timing.add(10.0 + e.arrival, e.burst, e.at, e.kind == "motion")
		var got: PackedFloat64Array = timing.times(timing.period())
		for i: int in events.size():
			if events[i].kind == "motion":
				worst = maxf(worst, absf(got[i] - 10.0 - events[i].t))
				count += 1
	assert_true(count > 800, "%d motions" % count)
	assert_true(worst <= 0.25 / 125.0, "%.2f ms off at worst" % (worst * 1000.0))
