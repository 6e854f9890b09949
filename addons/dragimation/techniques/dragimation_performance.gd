class_name DragimationPerformance
extends RefCounted
## What every performance shares (Dragimation, Scrubbing, Sketching): the
## events it records, the source time it shows, the pauses with Shift held,
## and how it ends with a time map.
##
## The clock starts when the feature first moves, not at the press, and a
## rest (a gap with no events) becomes a hold: the stretch before it ends at
## the arrival, the motion after it starts at the departure (acted_map.gd).
## Every event is timed on its own (event_timing.gd), and input accumulation
## is off while the performance runs (input_accumulation.gd).

const ActedMap := preload("res://addons/dragimation/techniques/acted_map.gd")
const EventLog := preload("res://addons/dragimation/techniques/event_log.gd")
const InputAccumulation := preload("res://addons/dragimation/techniques/input_accumulation.gd")
const LoopSeam := preload("res://addons/dragimation/techniques/loop_seam.gd")
const PointerNoise := preload("res://addons/dragimation/techniques/pointer_noise.gd")
const ShiftSpans := preload("res://addons/dragimation/techniques/shift_spans.gd")
const StillStretches := preload("res://addons/dragimation/techniques/still_stretches.gd")

## Playback speed while acting: 0.5 acts in slow motion, giving a timing twice as fast.
var acting_speed: float = 1.0
## The clip's length when it loops: the performance may then pass the clip's
## end once and go on from its start, at most once round (see loop_seam.gd);
## 0 when the clip does not loop (the performance stops at its end). Set it
## before setup().
var loop_length: float = 0.0
## What earlier performances with this pointer showed of its report period
## (dragimation_pointer_clock.gd; null: this performance reads it from its
## own events alone). Read at the press; this performance's events are added
## to it when it ends, whether it gave a map or was dropped: the mouse
## reported as it did either way.
var pointer_clock: DragimationPointerClock = null

# Why the last call failed (OK when it did not).
var _failure: DragimationOutcome = DragimationOutcome.new()
var _events: EventLog = EventLog.new()
var _shift: ShiftSpans = ShiftSpans.new()
# The source times the last map holds for a pause with Shift held.
var _held_poses: PackedFloat64Array = PackedFloat64Array()
# How far the last acted map's events strayed from its fit (ActedMap.noise).
var _noise: float = 0.0
var _shown: float = 0.0
var _active: bool = false
# Where the path the pointer follows crosses the pixels' edges
# (ActedMap.edges; null: it follows none, as a scrub's bar).
var _edges: ActedMap.PixelEdges = null
# Input accumulation held off while the performance runs (given back when
# it ends, or when it is dropped while it runs).
var _input: InputAccumulation = InputAccumulation.new()


## True while the performance is in progress.
func is_active() -> bool:
	return _active


## The source time the performance shows (on a loop, the time round it; once
## round, it stays where it started).
func get_source_time() -> float:
	if loop_length > 0.0 and _events.size() > 0:
		return LoopSeam.once_round(_shown, _events.source(0), loop_length)
	return _shown


## Why the last call that returned false or null failed: an outcome with
## Godot's Error and a message (OK and empty after a call that succeeded).
func failure() -> DragimationOutcome:
	return _failure


## Tells the performance that Shift went down (or up) at playback_time (the
## wall clock the events use): a pause with Shift down becomes a held pose.
func mark_shift(down: bool, playback_time: float) -> void:
	_shift.mark(down, playback_time)


## The source times at which the last map holds a pose for a pause made with
## Shift held (each a hold of two tuples; see held_poses.gd).
func get_held_poses() -> PackedFloat64Array:
	var held: PackedFloat64Array = _held_poses.duplicate()
	# A pause past once round holds where the performance started, as its
	# map does.
	var start: float = _events.source(0) if _events.size() > 0 else 0.0
	for i: int in held.size():
		held[i] = LoopSeam.once_round(held[i], start, loop_length)
	return held


# The last call failed with why and text.
func _fail(why: Error, text: String) -> void:
	_failure = DragimationOutcome.failed(why, text)


# The last call succeeded.
func _succeed() -> void:
	_failure = DragimationOutcome.new()


# The events recorded so far.
func _recorded() -> EventLog:
	return _events


# When Shift was held.
func _shift_spans() -> ShiftSpans:
	return _shift


# Starts recording at the press: the source shown, when, in which burst and
# where on screen. The performance is in progress from here.
func _start_recording(source: float, arrival: float, burst: int, at: Vector2) -> void:
	_events.set_pointer_clock(pointer_clock)
	_events.start(source, arrival, burst, at)
	_shift.clear()
	_held_poses = PackedFloat64Array()
	_noise = 0.0
	_shown = source
	_active = true
	_input.set_held(true)


# Records one event, the pointer at screen position at; events before the
# first one away from the press are a pause after it and cost nothing.
func _record(source: float, arrival: float, burst: int, at: Vector2) -> void:
	_events.add(source, arrival, burst, at)


# The source time to show from now on.
func _show(source: float) -> void:
	_shown = source


# Ends the performance without a map (dropped, or its stroke waits).
func _stop() -> void:
	if _active:
		_events.remember()
	_active = false
	_input.set_held(false)


# The performance is in progress again after a finish that failed (a
# sketch's stroke stays to be fixed); the pen is up, so input stays as is.
func _resume() -> void:
	_active = true


# The time map the recorded events acted (acted_map.gd; cusps: the path's,
# path_cusps.gd), its held poses kept for get_held_poses().
func _acted_map(
	monotone: bool, still: StillStretches, cusps: PackedFloat64Array = PackedFloat64Array()
) -> ActedMap:
	var acted: ActedMap = ActedMap.new()
	acted.seam = loop_length
	acted.edges = _edges
	acted.build(_events, _shift, still, monotone, cusps)
	_held_poses = acted.held_poses
	_noise = acted.noise
	return acted


# The held poses of a map built elsewhere (a sketch's).
func _keep_held_poses(poses: PackedFloat64Array) -> void:
	_held_poses = poses


# Ends the performance with map finalized over [t0, t1], or null with the
# failure idle (nothing in progress) or still (nothing moved).
func _finish_map(
	map: DragimationTimeMap, t0: float, t1: float, idle: String, still: String
) -> DragimationTimeMap:
	var was_active: bool = _active
	_stop()
	if not was_active:
		_fail(ERR_UNCONFIGURED, idle)
		return null
	if map.size() < 2:
		_fail(ERR_INVALID_DATA, still)
		return null
	if loop_length > 0.0:
		return _known(_finish_loop(map, t0, t1))
	var finalized: Error = map.finalize(t0, t1, acting_speed)
	if finalized != OK:
		_fail(finalized, map.get_error_message())
		return null
	_succeed()
	return _known(map)


# map (null after a failure) kept within what the pointer's noise lets it be
# known by (pointer_noise.gd).
func _known(map: DragimationTimeMap) -> DragimationTimeMap:
	if map == null:
		return map
	var kept: DragimationOutcome = PointerNoise.keep_known(map, _noise)
	if not kept.is_ok():
		_fail(kept.error, kept.message)
		return null
	return kept.value


# The map of a performance on a loop, which may have crossed its seam: the
# whole loop [0, loop_length], or null (with error).
func _finish_loop(map: DragimationTimeMap, t0: float, t1: float) -> DragimationTimeMap:
	if t0 != 0.0 or t1 != loop_length:
		_fail(
			ERR_INVALID_PARAMETER,
			"a performance on a looping clip covers the whole loop [0, %s]" % loop_length
		)
		return null
	var result: DragimationOutcome = LoopSeam.finish(
		map.get_source(), map.get_playback(), loop_length, acting_speed
	)
	if not result.is_ok():
		_fail(result.error, result.message)
		return null
	_succeed()
	return result.value
