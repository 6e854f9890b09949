extends RefCounted
## Acting across a looping clip's seam. A performance on a loop of length L
## records "unrolled" source times in [0, 2L]: where it passes the clip's end
## it goes on from the start as source L + s, so the forward-only rule of the
## projector and of the time map holds all the way and needs no exception.
## At the end the unrolled tuples are wrapped back into [0, L] (the drop at
## the seam is the one jump back allowed) and finalized by
## TimeMapOps.wrap_seam. A performance goes round at most once: past the
## point where it started it stays there. Runtime-safe: no editor API.

const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")


## The path of one loop (times from 0 to length, screen points at each)
## followed by the same path again, its times shifted by length: the way a
## drag goes on past the end. Returns [times, points], or [] when the path
## does not cover the loop (its times do not run from 0 to length).
static func unroll(times: PackedFloat64Array, points: PackedVector2Array, length: float) -> Array:
	var n: int = times.size()
	if (
		n < 2
		or points.size() != n
		or not (length > 0.0)
		or times[0] != 0.0
		or not is_equal_approx(times[n - 1], length)
	):
		return []
	var out_times: PackedFloat64Array = times.duplicate()
	var out_points: PackedVector2Array = points.duplicate()
	out_times[n - 1] = length
	# A closed path's end is its start: one sample for both. An open one
	# (the clip jumps at its seam) keeps the jump, which takes no time.
	var from: int = 1 if points[0] == points[n - 1] else 0
	for i: int in range(from, n):
		out_times.append(length + times[i] if i < n - 1 else 2.0 * length)
		out_points.append(points[i])
	return [out_times, out_points]


## An unrolled source time back on the loop: in (length, 2 length] it is
## the next time round, s - length. A time of length exactly stays the end.
static func on_loop(source: float, length: float) -> float:
	return source - length if length > 0.0 and source > length else source


## The finalized map over [0, length] of a performance's unrolled tuples
## (source non-decreasing, from the start source[0], playback strictly
## increasing, not yet scaled by the acting speed): sources past one loop
## from the start stay at the start's point, the rest wrap, and
## TimeMapOps.wrap_seam makes the map (an outcome whose value is the map).
static func finish(
	source: PackedFloat64Array, playback: PackedFloat64Array, length: float, acting_speed: float
) -> DragimationOutcome:
	if source.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "nothing was performed")
	var wrapped: PackedFloat64Array = PackedFloat64Array()
	for s: float in source:
		if not is_finite(s):
			return DragimationOutcome.failed(
				ERR_INVALID_DATA, "the performance has a source time that is not a finite number"
			)
		wrapped.append(once_round(s, source[0], length))
	return TimeMapOps.wrap_seam(wrapped, playback, length, acting_speed)


## Unrolled source time s of a performance that started at start, on the
## loop: past once round it stays at the start. Exactly the start: (start +
## length) - length need not be start in floating point, and a hair off it
## the wrapped map would hold one pose twice at one playback time. A start
## at 0 comes round to the loop's end.
static func once_round(s: float, start: float, length: float) -> float:
	if length > 0.0 and s >= start + length:
		return start if start > 0.0 else length
	return on_loop(s, length)
