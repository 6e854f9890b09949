class_name DragimationPerformance
extends RefCounted
## What every performance shares (Dragimation, Scrubbing, Sketching): the
## time map it records, the source time it shows, and how it ends.
##
## The clock starts when the feature first moves, not at the press, and a
## rest (a gap with no events) becomes a hold: the stretch before it ends at
## the arrival, the motion after it starts at the departure. Every event is
## timed on its own (event_timing.gd), and input accumulation is off while
## the performance runs (input_accumulation.gd).

# What the interval before a counted event was: as usual, a rest (long, the
# pointer hardly moved), or a stalled frame (long, the pointer went on).
enum Gap { STEADY, REST, STALL }

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const InputAccumulation := preload("res://addons/dragimation/techniques/input_accumulation.gd")
const LoopSeam := preload("res://addons/dragimation/techniques/loop_seam.gd")
## An interval between two events longer than this many event periods holds a rest.
const REST_PERIODS: float = 2.5
## ...unless the pointer moved more than this many usual steps across it.
const STALL_STEPS: float = 4.0
## How far (px) a stretch of a path on screen may wander and still stand
## still: two keys at one pose project to one point, give or take rounding.
const STILL_PIXELS: float = 0.5
## How near (px) the still point the pointer counts as resting at it: the
## path is resampled every pixel and the fit lands within a few of the cursor.
const STILL_REACH: float = 4.0

## Playback speed while acting: 0.5 acts in slow motion, giving a timing twice as fast.
var acting_speed: float = 1.0
## The clip's length when it loops: the performance may then pass the clip's
## end once and go on from its start, at most once round (see loop_seam.gd);
## 0 when the clip does not loop (the performance stops at its end). Set it
## before setup().
var loop_length: float = 0.0

# Why the last call failed (OK when it did not).
var _failure: DragimationOutcome = DragimationOutcome.new()
var _time_map: DragimationTimeMap = DragimationTimeMap.new()
var _source_time: float = 0.0
var _active: bool = false
var _timing: EventTiming = EventTiming.new()
# Per recorded event: the source time it showed, and whether it counts (the
# press, and every event from the first one that moved).
var _sources: PackedFloat64Array = PackedFloat64Array()
var _counts: Array[bool] = []
var _positions: PackedVector2Array = PackedVector2Array()
var _moving: bool = false
var _holding_input: bool = false
# Held poses: when Shift went down and up (pairs of wall-clock
# times; up INF while held), and the source times the last map holds for a
# pause with Shift held.
var _shift_spans: PackedFloat64Array = PackedFloat64Array()
var _held_poses: PackedFloat64Array = PackedFloat64Array()
# Four numbers per still stretch: the first and last source time it stands
# still, and the earliest and latest source time a rest there counts for it.
var _still: PackedFloat64Array = PackedFloat64Array()


func _notification(what: int) -> void:
	# A performance dropped while it ran still gives the setting back.
	if what == NOTIFICATION_PREDELETE and _holding_input:
		_holding_input = false
		InputAccumulation.release()


## True while the performance is in progress.
func is_active() -> bool:
	return _active


## The source time the performance shows (on a loop, the time round it; once
## round, it stays where it started).
func get_source_time() -> float:
	if loop_length > 0.0 and not _sources.is_empty():
		return LoopSeam.once_round(_source_time, _sources[0], loop_length)
	return _source_time


## True once the feature has moved (the performance's clock has started).
func has_moved() -> bool:
	return _moving


## Why the last call that returned false or null failed: an outcome with
## Godot's Error and a message (OK and empty after a call that succeeded).
func failure() -> DragimationOutcome:
	return _failure


# The last call failed with why and text.
func _fail(why: Error, text: String) -> void:
	_failure = DragimationOutcome.failed(why, text)


# The last call succeeded.
func _succeed() -> void:
	_failure = DragimationOutcome.new()


# Starts recording at the press: source shown, when, in which burst and
# where on screen.
func _record_press(source: float, arrival: float, burst: int, at: Vector2) -> void:
	_timing.clear()
	_sources = PackedFloat64Array()
	_counts = []
	_positions = PackedVector2Array()
	_moving = false
	_shift_spans = PackedFloat64Array()
	_held_poses = PackedFloat64Array()
	_record(source, arrival, burst, at)
	_counts[0] = true
	_hold_input()


# The events after the press that count (from the first one away from it).
func _counted_events() -> PackedInt32Array:
	var picked: PackedInt32Array = PackedInt32Array()
	for i: int in range(1, _counts.size()):
		if _counts[i]:
			picked.append(i)
	return picked


# Records one event, the pointer at screen position at; events before the
# first one away from the press are a pause after it and cost nothing.
func _record(source: float, arrival: float, burst: int, at: Vector2) -> void:
	_timing.add(arrival, burst)
	_moving = _moving or (not _positions.is_empty() and at != _positions[0])
	_sources.append(source)
	_counts.append(_moving)
	_positions.append(at)


# Builds the time map from the recorded events. monotone: fit the sources
# with the closest non-decreasing sequence (least squares) instead of taking
# them as they are, so noise neither ratchets the timing forward nor is lost.
func _build_map(monotone: bool) -> void:
	_time_map.clear()
	var period: float = _timing.period()
	var times: PackedFloat64Array = _timing.times(period)
	var picked: PackedInt32Array = _counted_events()
	if picked.is_empty():
		return
	var values: PackedFloat64Array = PackedFloat64Array()
	for i: int in picked:
		values.append(_sources[i])
	if monotone:
		var at: PackedFloat64Array = PackedFloat64Array()
		for i: int in picked:
			at.append(times[i])
		var fitted: PackedFloat64Array = _time_map.fit_non_decreasing(values, at)
		if fitted.size() == values.size():
			values = fitted
	var speed: Vector2 = _typical_motion(times, picked, period)
	var gaps: Array[Gap] = _gaps(times, picked, period, speed)
	var start: float = _sources[0]
	_time_map.add(start, _departure(times, picked[0], period, speed))
	var previous: float = start
	for n: int in picked.size():
		var s: float = maxf(values[n], previous)
		var t: float = times[picked[n]]
		var before: float = times[picked[n - 1]] if n > 0 else t
		if n + 1 < picked.size() and gaps[n + 1] == Gap.REST:
			if not _shift_during(t, times[picked[n + 1]]):
				s = _arrival_at_still(s, previous)
		if gaps[n] == Gap.REST:
			# A rest: held from the arrival until the departure, which was
			# half a period before the first event after it.
			var held: float = previous
			if _shift_during(before, t):
				_held_poses.append(previous)
			else:
				held = _departure_from_still(previous)
			_time_map.add(held, t - 0.5 * period)
			s = maxf(s, held)
		elif gaps[n] == Gap.STALL and speed.y > 0.0:
			# The pointer went on while the program did not listen (a stalled
			# frame): it set off as long before as the way it went takes at
			# its usual speed.
			var moved: float = _positions[picked[n]].distance_to(_positions[picked[n - 1]])
			_time_map.add(previous, maxf(before, t - moved / speed.y))
		# Two events with one time carry no timing; the map keeps the first.
		_time_map.add(s, t)
		previous = s


## Tells the performance that Shift went down (or up) at playback_time (the
## wall clock the events use): a pause with Shift down becomes a held pose.
func mark_shift(down: bool, playback_time: float) -> void:
	if not is_finite(playback_time):
		return
	var is_down: bool = not _shift_spans.is_empty() and _shift_spans[-1] == INF
	if down and not is_down:
		_shift_spans.append_array([playback_time, INF])
	elif not down and is_down:
		_shift_spans[-1] = playback_time


## The source times at which the last map holds a pose for a pause made with
## Shift held (each a hold of two tuples; see held_poses.gd).
func get_held_poses() -> PackedFloat64Array:
	var held: PackedFloat64Array = _held_poses.duplicate()
	# A pause past once round holds where the performance started, as its
	# map does.
	var start: float = _sources[0] if not _sources.is_empty() else 0.0
	for i: int in held.size():
		held[i] = LoopSeam.once_round(held[i], start, loop_length)
	return held


# True when Shift was down at some time between from and to.
func _shift_during(from: float, to: float) -> bool:
	for i: int in range(0, _shift_spans.size(), 2):
		if _shift_spans[i] < to and _shift_spans[i + 1] > from:
			return true
	return false


# The still stretch of the path around source time source: its first and
# last source time, or empty where the feature does not stand still there.
func _still_stretch(source: float) -> PackedFloat64Array:
	for k: int in range(0, _still.size(), 4):
		if source >= _still[k + 2] and source <= _still[k + 3]:
			return _still.slice(k, k + 2)
	return PackedFloat64Array()


# The stretches of a path (source times, and points: a PackedVector2Array on
# screen or a PackedVector3Array in the world) where it stands still: samples
# within still_distance of the first for some time; and around each the time
# window in which the path stays within reach of it. Four numbers per
# stretch, as _still holds them.
static func _find_still(
	times: PackedFloat64Array, points: Variant, still_distance: float, reach: float
) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var n: int = mini(times.size(), points.size())
	var i: int = 0
	while i < n - 1:
		var j: int = i
		while j + 1 < n and points[j + 1].distance_to(points[i]) <= still_distance:
			j += 1
		if j > i and times[j] > times[i]:
			var lo: int = i
			while lo > 0 and points[lo - 1].distance_to(points[i]) <= reach:
				lo -= 1
			var hi: int = j
			while hi + 1 < n and points[hi + 1].distance_to(points[i]) <= reach:
				hi += 1
			out.append_array([times[i], times[j], times[lo], times[hi]])
		i = j + 1
	return out


# The source an event followed by a rest arrives at: the first pose of the
# still stretch it rests at (not before the previous one), so the rest is
# given to the stretch; otherwise s as recorded.
func _arrival_at_still(s: float, previous: float) -> float:
	var still: PackedFloat64Array = _still_stretch(s)
	return s if still.is_empty() else maxf(previous, minf(s, still[0]))


# The source a rest at source leaves from: the last pose of the still stretch
# it rests at, so the stretch plays for as long as the rest; otherwise the
# rest holds source.
func _departure_from_still(source: float) -> float:
	var still: PackedFloat64Array = _still_stretch(source)
	return source if still.is_empty() else maxf(source, still[1])


# What the interval before each picked event was (the first: STEADY): a
# rest when long and the pointer hardly moved across it, a stalled frame
# when long and it went on.
func _gaps(
	times: PackedFloat64Array, picked: PackedInt32Array, period: float, speed: Vector2
) -> Array[Gap]:
	var out: Array[Gap] = [Gap.STEADY]
	for n: int in range(1, picked.size()):
		if times[picked[n]] - times[picked[n - 1]] <= REST_PERIODS * period:
			out.append(Gap.STEADY)
		elif _positions[picked[n]].distance_to(_positions[picked[n - 1]]) <= STALL_STEPS * speed.x:
			out.append(Gap.REST)
		else:
			out.append(Gap.STALL)
	return out


# When the feature left the press point; first: the first event that moved.
# Moving on from the press (that event within a period and a half of it): at
# the press. After a pause: between the poll before that event (which saw no
# motion) and the event, so half a period before it; unless that event is
# many steps away (the program did not listen for a while): then as long
# before as the way takes at the usual speed (not before the press).
func _departure(times: PackedFloat64Array, first: int, period: float, speed: Vector2) -> float:
	if times[first] - times[0] <= 1.5 * period:
		return times[0]
	var moved: float = _positions[first].distance_to(_positions[0])
	if moved > STALL_STEPS * speed.x and speed.y > 0.0:
		return maxf(times[0], times[first] - moved / speed.y)
	return times[first] - 0.5 * period


# The pointer's usual motion between events that follow each other within a
# rest's interval: Vector2(median step in pixels, median speed in pixels per
# second); a step is at least a pixel.
func _typical_motion(times: PackedFloat64Array, picked: PackedInt32Array, period: float) -> Vector2:
	var steps: PackedFloat64Array = PackedFloat64Array()
	var speeds: PackedFloat64Array = PackedFloat64Array()
	for n: int in range(1, picked.size()):
		var dt: float = times[picked[n]] - times[picked[n - 1]]
		var d: float = _positions[picked[n]].distance_to(_positions[picked[n - 1]])
		if dt > 0.0 and dt <= REST_PERIODS * period and d > 0.0:
			steps.append(d)
			speeds.append(d / dt)
	if steps.is_empty():
		return Vector2(1.0, 0.0)
	steps.sort()
	speeds.sort()
	return Vector2(maxf(1.0, steps[steps.size() / 2]), speeds[speeds.size() / 2])


# Ends the performance: the finalized map over [t0, t1], or null with the
# failure idle (nothing in progress) or still (nothing moved).
func _finish_map(t0: float, t1: float, idle: String, still: String) -> DragimationTimeMap:
	var was_active: bool = _active
	_active = false
	_release_input()
	if not was_active:
		_fail(ERR_UNCONFIGURED, idle)
		return null
	if _time_map.size() < 2:
		_fail(ERR_INVALID_DATA, still)
		return null
	if loop_length > 0.0:
		return _finish_loop(t0, t1)
	var finalized: Error = _time_map.finalize(t0, t1, acting_speed)
	if finalized != OK:
		_fail(finalized, _time_map.get_error_message())
		return null
	_succeed()
	return _time_map


# The map of a performance on a loop, which may have crossed its seam: the
# whole loop [0, loop_length], or null (with error).
func _finish_loop(t0: float, t1: float) -> DragimationTimeMap:
	if t0 != 0.0 or t1 != loop_length:
		_fail(
			ERR_INVALID_PARAMETER,
			"a performance on a looping clip covers the whole loop [0, %s]" % loop_length
		)
		return null
	var result: DragimationOutcome = LoopSeam.finish(
		_time_map.get_source(), _time_map.get_playback(), loop_length, acting_speed
	)
	if not result.is_ok():
		_fail(result.error, result.message)
		return null
	_time_map = result.value
	_succeed()
	return _time_map


func _hold_input() -> void:
	if not _holding_input:
		_holding_input = true
		InputAccumulation.hold()


func _release_input() -> void:
	if _holding_input:
		_holding_input = false
		InputAccumulation.release()
