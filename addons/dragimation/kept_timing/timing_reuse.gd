extends RefCounted
## A kept timing reused on another clip (the dock's Apply this timing to, the
## family of a walk and a run): the timing of one clip, fitted to the other's
## length, as a map to apply to it as a pass of its own. Runtime-safe.

const TimingReuse := preload("res://addons/dragimation/kept_timing/timing_reuse.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")

## The map to apply to the other clip.
var map: DragimationTimeMap
## How much longer the other clip is than the timed one was authored
## (source and playback times were multiplied by it).
var factor: float = 1.0
## The timed clip's length as authored.
var from_length: float = 0.0


## The kept timing of from (DragimationTiming.map_for: the timing most of its
## tracks play through) as a map for to: the outcome's value is a
## TimingReuse; refused when from's timing cannot be read or there is none.
static func of(from: Animation, to: Animation) -> DragimationOutcome:
	if from == null or to == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation")
	var read: DragimationOutcome = DragimationTiming.read(from)
	if not read.is_ok():
		return read.with_context("the kept timing cannot be read")
	var record: DragimationTiming = read.value
	if record.is_empty():
		return DragimationOutcome.failed(ERR_DOES_NOT_EXIST, "there is no kept timing to apply yet")
	var out: TimingReuse = TimingReuse.new()
	out.map = record.map_for()
	out.from_length = record.original_length
	out.factor = to.length / record.original_length
	if out.factor != 1.0:
		var fitted: DragimationOutcome = TimeMapOps.scale_both(out.map, out.factor)
		if not fitted.is_ok():
			return fitted
		out.map = fitted.value
	return DragimationOutcome.ok(out)
