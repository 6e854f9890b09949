extends RefCounted
## Operations on finalized time maps that a kept timing needs: composing two
## timings, scaling playback to keep a loop's length, a performance that
## wraps across a loop's seam, and the small playback warps that move or
## reset one beat. Every operation returns a new map and leaves its inputs
## as they were.
##
## Results are DragimationOutcome: its value is the new finalized
## DragimationTimeMap when it is OK. Runtime-safe: no editor API.

## The resolution (s) a simplified map's times are rounded to.
const QUANTUM: float = 1e-5


## The timing of first followed by then: playback_at(s) of the result is
## then.playback_at(first.playback_at(s)). A hold in either map (one source
## time over a playback stretch) stays a hold (DragimationTimeMap
## compose_after).
static func compose(first: DragimationTimeMap, then: DragimationTimeMap) -> DragimationOutcome:
	var problem: String = _check_finalized(first, "the first timing")
	if problem.is_empty():
		problem = _check_finalized(then, "the timing applied after it")
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	var copy: DragimationOutcome = _make(then.get_source(), then.get_playback(), "the timing")
	if not copy.is_ok():
		return copy
	var composed: DragimationTimeMap = copy.value
	if composed.compose_after(first.get_source(), first.get_playback()) != OK:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "the composed timing is not valid: " + composed.get_error_message()
		)
	return DragimationOutcome.ok(composed)


## map with every source and playback time multiplied by factor: a timing
## made for a clip of one length fitted to a clip factor times as long.
static func scale_both(map: DragimationTimeMap, factor: float) -> DragimationOutcome:
	return _scaled(map, factor, true, "the time scale", "the fitted timing")


## map with every playback time multiplied by factor (about playback 0).
static func scale_playback(map: DragimationTimeMap, factor: float) -> DragimationOutcome:
	return _scaled(map, factor, false, "the playback scale", "the scaled timing")


# map's playback times (and its source times too, when both) multiplied by
# factor; what: the factor's name in a refusal, result: the result's.
static func _scaled(
	map: DragimationTimeMap, factor: float, both: bool, what: String, result: String
) -> DragimationOutcome:
	var problem: String = _check_finalized(map, "the timing")
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	if not is_finite(factor) or factor <= 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "%s must be a positive number" % what
		)
	var source: PackedFloat64Array = map.get_source()
	var playback: PackedFloat64Array = map.get_playback()
	if factor != 1.0:
		for i: int in playback.size():
			playback[i] *= factor
			if both:
				source[i] *= factor
	return _make(source, playback, result)


## map changed so that the clip keeps its length (playback_at(length) =
## length) while what was acted comes out as acted where it can: the stretch
## after the acted part, which the map only shifts, absorbs the change (it is
## scaled to end at length). Where there is no such stretch (the acting
## reached the clip's end) or the acted part alone ends at or past length,
## the map from where the acting began (where it stops being the identity) is
## scaled in playback to end at length instead. Either way every time before
## the acting began keeps its playback exactly, and past length the map is
## the identity. Needs playback_at(0) = 0, so that the loop still starts at 0.
static func keep_length(map: DragimationTimeMap, length: float) -> DragimationOutcome:
	var problem: String = _check_finalized(map, "the timing")
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	if not is_finite(length) or length <= 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "the clip length must be a positive number"
		)
	if map.playback_at(0.0) != 0.0:
		return (
			DragimationOutcome
			. failed(
				ERR_INVALID_DATA,
				(
					"the timing does not start at 0 (source 0 plays at %s s), so it cannot keep the length"
					% map.playback_at(0.0)
				)
			)
		)
	var end: float = map.playback_at(length)
	if end == length:
		return DragimationOutcome.ok(map)
	var source: PackedFloat64Array = PackedFloat64Array()
	var playback: PackedFloat64Array = PackedFloat64Array()
	# The map within the clip, with a tuple at its end.
	var s: PackedFloat64Array = map.get_source()
	var p: PackedFloat64Array = map.get_playback()
	for i: int in s.size():
		if s[i] < length:
			source.append(s[i])
			playback.append(p[i])
	source.append(length)
	playback.append(end)
	var n: int = source.size()
	var shift: float = end - length
	var tail: int = n - 1
	while tail > 0 and _same(playback[tail - 1] - source[tail - 1], shift, playback[tail - 1]):
		tail -= 1
	if tail < n - 1 and playback[tail] < length:
		# The stretch after the acted part (from tuple tail) absorbs the change.
		source.resize(tail + 1)
		playback.resize(tail + 1)
		source.append(length)
		playback.append(length)
		return _make(source, playback, "the timing that keeps the length")
	var start: int = 0
	while start + 1 < n and playback[start + 1] == source[start + 1]:
		start += 1
	var from: float = source[start]
	if not is_finite(end) or end <= from:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "the timing gives the clip no length to scale"
		)
	var factor: float = (length - from) / (end - from)
	for i: int in range(start + 1, n):
		playback[i] = from + (playback[i] - from) * factor
	playback[n - 1] = length
	return _make(source, playback, "the timing that keeps the length")


## map simplified: as few of its tuples as keep playback_at within tolerance
## seconds of map's at every source time, their times rounded to QUANTUM
## seconds (which the text format writes in a few digits) where that still
## keeps within it (DragimationTimeMap.simplify). A hold stays a hold. A map
## recorded at any pointer rate so keeps only the bends its timing has.
static func simplify(map: DragimationTimeMap, tolerance: float) -> DragimationOutcome:
	var problem: String = _check_finalized(map, "the timing")
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	var copy: DragimationOutcome = _make(map.get_source(), map.get_playback(), "the timing")
	if not copy.is_ok():
		return copy
	var simple: DragimationTimeMap = copy.value
	var err: Error = simple.simplify(tolerance, QUANTUM)
	if err != OK:
		return DragimationOutcome.failed(err, simple.get_error_message())
	return DragimationOutcome.ok(simple)


## Finalizes the tuples of a performance over a loop of length that may have
## crossed the seam once (its source time drops from near length to near 0).
## The result covers [0, length]: the part acted after the seam starts at
## playback 0, the part before it ends the clip, the stretch not acted
## between them keeps its duration, and the seam plays where the performance
## crossed it. Without a drop this is DragimationTimeMap.finalize.
static func wrap_seam(
	source: PackedFloat64Array, playback: PackedFloat64Array, length: float, acting_speed: float
) -> DragimationOutcome:
	if source.size() != playback.size():
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "source and playback differ in length"
		)
	if source.size() < 2:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "nothing was performed (fewer than two tuples)"
		)
	if not is_finite(length) or length <= 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "the loop length must be a positive number"
		)
	if not is_finite(acting_speed) or acting_speed <= 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "the acting speed must be a positive number"
		)
	var seam: int = -1
	for i: int in source.size():
		if not is_finite(source[i]) or not is_finite(playback[i]):
			return DragimationOutcome.failed(
				ERR_INVALID_DATA, "tuple %d is not a finite number" % i
			)
		if source[i] < 0.0 or source[i] > length:
			return DragimationOutcome.failed(
				ERR_INVALID_DATA, "tuple %d lies outside the loop [0, %s]" % [i, length]
			)
		if i > 0 and not playback[i] > playback[i - 1]:
			return DragimationOutcome.failed(
				ERR_INVALID_DATA, "playback times do not increase at tuple %d" % i
			)
		if i > 0 and source[i] < source[i - 1]:
			if seam >= 0:
				return DragimationOutcome.failed(
					ERR_INVALID_DATA, "the performance crossed the loop's seam twice"
				)
			seam = i
	if seam < 0:
		var plain: DragimationTimeMap = DragimationTimeMap.new()
		for i: int in source.size():
			plain.add(source[i], playback[i])
		var finalized: Error = plain.finalize(0.0, length, acting_speed)
		if finalized != OK:
			return DragimationOutcome.failed(finalized, plain.get_error_message())
		return DragimationOutcome.ok(plain)
	if source[source.size() - 1] > source[0]:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "the performance went round the loop more than once"
		)
	var before_end: float = length - source[seam - 1]
	var after_start: float = source[seam]
	var gap: float = playback[seam] - playback[seam - 1]
	var crossed: float = (
		playback[seam - 1] + gap * 0.5
		if before_end + after_start == 0.0
		else playback[seam - 1] + gap * before_end / (before_end + after_start)
	)
	var out_source: PackedFloat64Array = PackedFloat64Array([0.0])
	var out_playback: PackedFloat64Array = PackedFloat64Array([0.0])
	for i: int in range(seam, source.size()):
		_append_new(out_source, out_playback, source[i], (playback[i] - crossed) * acting_speed)
	# Not acted: from the last acted source after the seam to the first before it.
	var resume: float = (
		out_playback[out_playback.size() - 1] + (source[0] - source[source.size() - 1])
	)
	_append_new(out_source, out_playback, source[0], resume)
	for i: int in range(1, seam):
		_append_new(
			out_source, out_playback, source[i], resume + (playback[i] - playback[0]) * acting_speed
		)
	_append_new(out_source, out_playback, length, resume + (crossed - playback[0]) * acting_speed)
	return _make(out_source, out_playback, "the wrapped timing")


## A playback warp that moves the beat at playback time beat to moved_to,
## stretching the spans to the neighbouring beats before and after (NAN when
## there is none: the warp then shifts everything on that side). Applied to
## the animation as it plays now, it is the edit "move this beat".
static func move_beat(
	before: float, beat: float, after: float, moved_to: float
) -> DragimationOutcome:
	for value: float in [beat, moved_to]:
		if not is_finite(value):
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER, "a beat's time must be a finite number"
			)
	if is_inf(before) or is_inf(after):
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "a neighbouring beat's time must be finite"
		)
	if moved_to < 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "a beat cannot move before the clip's start"
		)
	if not is_nan(before) and not moved_to > before:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER,
			"a beat cannot move to or past the beat before it (at %s s); the order is kept" % before
		)
	if not is_nan(after) and not moved_to < after:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER,
			"a beat cannot move to or past the beat after it (at %s s); the order is kept" % after
		)
	var source: PackedFloat64Array = PackedFloat64Array()
	var playback: PackedFloat64Array = PackedFloat64Array()
	if not is_nan(before):
		source.append(before)
		playback.append(before)
	source.append(beat)
	playback.append(moved_to)
	if not is_nan(after):
		source.append(after)
		playback.append(after)
	return _make(source, playback, "the moved beat")


# True when two shifts are one up to the rounding of times near at (a
# performance's end shift is computed once per tuple).
static func _same(a: float, b: float, at: float) -> bool:
	return absf(a - b) <= 1e-12 * maxf(1.0, absf(at))


static func _append_new(
	source: PackedFloat64Array, playback: PackedFloat64Array, s: float, p: float
) -> void:
	var n: int = source.size()
	if n > 0 and source[n - 1] == s and playback[n - 1] == p:
		return
	source.append(s)
	playback.append(p)


static func _make(
	source: PackedFloat64Array, playback: PackedFloat64Array, what: String
) -> DragimationOutcome:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var err: Error = (
		map
		. from_dictionary(
			{
				"format": "dragimation-time-map",
				"version": 1,
				"source": source,
				"playback": playback,
			}
		)
	)
	if err != OK:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "%s is not valid: %s" % [what, map.get_error_message()]
		)
	return DragimationOutcome.ok(map)


static func _check_finalized(map: DragimationTimeMap, what: String) -> String:
	if map == null:
		return "%s is missing" % what
	if not map.is_finalized():
		return "%s is not finished (not finalized)" % what
	return ""
