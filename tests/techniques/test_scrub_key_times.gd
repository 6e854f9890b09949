extends "res://tests/runner/test_case.gd"
## A scrub's keys and its slow events over the stall matrix
## (tests/support/stall_matrix.gd: a 125 Hz whole-pixel mouse on a 260 px
## timeline bar of a 2 s clip at 5 to 144 editor frames per second, stalls
## of 50 to 400 ms at the press or mid-way, pauses of 0 to 0.6 s after the
## press, a pace that changes at every key). Where the hand moves less than
## a pixel a report its events, a pixel each, are timed together on the
## reports a steady pace through their frames' windows shows
## (steady_crossings.gd), not one by one: closer to the pointer's clock, and
## fewer cases put a key more than a quarter of a 30 fps frame off. (Not
## yet every case: docs/PRECISION.md.)

const PointerModel := preload("res://tests/support/pointer_model.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
const SOURCE_KEYS: Array[float] = StallMatrix.SOURCE_KEYS
const TARGET_KEYS: Array[float] = StallMatrix.TARGET_KEYS
const BAR: Rect2 = StallMatrix.BAR
const FRAME: float = 1.0 / 30.0
const TOLERANCE_FRAMES: float = 0.25
# Bounds below what the events timed one by one gave (each spread over its
# window and put on the nearest report): docs/PRECISION.md. The worst key
# is a quick reaction in a stalled frame at the press, whose first slow
# events come a report apart (SteadyCrossings.before_placed); the frame's
# fast run ends a report per event before the first event the lines place
# (SteadyCrossings.before_latest).
const MOST_MISSES: int = 14
const WORST_FRAMES: float = 0.42
const SLOW_RMS_S: float = 0.0028
# The fast events of a frame stalled mid-way for 0.15 or 0.4 s (3.57 ms off
# before that frame's fast run ended as late as the first event the lines
# place after it allows; BarCrossings._before_placed_in_stall).
const STALLED_FAST_RMS_S: float = 0.003

var _slow_sq: float = 0.0
var _slow_count: int = 0


func test_a_scrub_times_slow_events_closer_and_misses_fewer_keys() -> void:
	_slow_sq = 0.0
	_slow_count = 0
	var missed: PackedStringArray = PackedStringArray()
	var worst: float = 0.0
	var cases: int = 0
	for case: Dictionary in StallMatrix.cases():
		var error: float = _worst_key_error(case.model, case.pause)
		worst = maxf(worst, error)
		cases += 1
		if not (error <= TOLERANCE_FRAMES):
			missed.append("%s: %.2f" % [case.name, error])
	assert_eq(cases, StallMatrix.count())
	var rms: float = sqrt(_slow_sq / _slow_count) if _slow_count > 0 else INF
	print(
		(
			"  scrub: %d of %d cases miss, worst key %.3f frames, slow events %.2f ms off (rms)"
			% [missed.size(), cases, worst, rms * 1000.0]
		)
	)
	assert_lt(
		missed.size(),
		MOST_MISSES + 1,
		"%d cases miss (frames off, worst key): %s" % [missed.size(), "; ".join(missed)]
	)
	assert_lt(worst, WORST_FRAMES, "the worst key of every case (frames)")
	assert_lt(rms, SLOW_RMS_S, "slow events' error against the pointer's clock (rms, s)")


func test_a_frame_stalled_mid_way_keeps_its_fast_run_on_the_reports() -> void:
	var sq: float = 0.0
	var count: int = 0
	for case: Dictionary in StallMatrix.cases():
		if not (case.model.stall_mid > 0.1):
			continue
		var events: Array[Dictionary] = StallMatrix.scrub_events(case.model, case.pause)
		var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
		assert_true(scrub.setup(BAR.position.x, BAR.end.x, 0.0, SOURCE_KEYS[-1]))
		var recorded: Array[Dictionary] = StallMatrix.scrubbed(scrub, events)
		var times: PackedFloat64Array = scrub._recorded().times()
		# The stalled frame: the longest window between two bursts.
		var longest: float = 0.0
		var stalled: int = -1
		for i: int in range(2, recorded.size()):
			var window: float = recorded[i].arrival - recorded[i - 1].arrival
			if recorded[i].burst != recorded[i - 1].burst and window > longest:
				longest = window
				stalled = recorded[i].burst
		for i: int in range(1, recorded.size()):
			if recorded[i].burst == stalled and absf(recorded[i].at.x - recorded[i - 1].at.x) > 1.0:
				var off: float = times[i] - StallMatrix.SCRUB_CLOCK - recorded[i].t
				sq += off * off
				count += 1
	assert_gt(count, 0, "the stalled frames brought fast events")
	var rms: float = sqrt(sq / count) if count > 0 else INF
	print("  a stalled frame's fast events %.2f ms off (rms, %d events)" % [rms * 1000.0, count])
	assert_lt(rms, STALLED_FAST_RMS_S, "fast events in a frame stalled mid-way (rms, s)")


# The worst key's error, in 30 fps frames, of one scrub (the pointer
# delivered by model, the hand setting off pause s after the press); adds
# each one-pixel event's error against when the pointer sent it to the
# slow events' sums.
func _worst_key_error(model: PointerModel, pause: float) -> float:
	var events: Array[Dictionary] = StallMatrix.scrub_events(model, pause)
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	assert_true(scrub.setup(BAR.position.x, BAR.end.x, 0.0, SOURCE_KEYS[-1]))
	var now: float = StallMatrix.SCRUB_CLOCK
	var recorded: Array[Dictionary] = StallMatrix.scrubbed(scrub, events)
	var times: PackedFloat64Array = scrub._recorded().times()
	for i: int in range(1, recorded.size()):
		if absf(recorded[i].at.x - recorded[i - 1].at.x) <= 1.0:
			var off: float = times[i] - now - recorded[i].t
			_slow_sq += off * off
			_slow_count += 1
	var map: DragimationTimeMap = scrub.finish()
	if map == null:
		return INF
	var start: float = map.playback_at(0.0)
	var worst: float = 0.0
	for k: int in SOURCE_KEYS.size():
		var got: float = map.playback_at(SOURCE_KEYS[k]) - start
		worst = maxf(worst, absf(got - TARGET_KEYS[k]) / FRAME)
	return worst
