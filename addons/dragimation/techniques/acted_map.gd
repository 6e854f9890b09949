extends RefCounted
## The time map a drag or a scrub acted, built from its recorded events: the
## clock starts when the feature left the press point; a rest (a gap with no
## events) becomes a hold, the stretch before it ending at the arrival and the
## motion after it starting at the departure (at a still stretch of the path,
## the stretch gets the time rested); a rest with Shift held is a held pose;
## across a stalled frame the pointer went on at its usual speed.

const EventLog := preload("res://addons/dragimation/techniques/event_log.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
const ShiftSpans := preload("res://addons/dragimation/techniques/shift_spans.gd")
const StillStretches := preload("res://addons/dragimation/techniques/still_stretches.gd")

## The map (empty when nothing after the press counts).
var map: DragimationTimeMap = DragimationTimeMap.new()
## The source times at which the map holds a pose for a pause with Shift held.
var held_poses: PackedFloat64Array = PackedFloat64Array()


## Builds the map of events. monotone: fit the sources with the closest
## non-decreasing sequence (least squares) instead of taking them as they
## are, so noise neither ratchets the timing forward nor is lost. shift: when
## Shift was held; still: where the path stands still.
func build(events: EventLog, shift: ShiftSpans, still: StillStretches, monotone: bool) -> void:
	map.clear()
	held_poses = PackedFloat64Array()
	var period: float = events.period()
	var times: PackedFloat64Array = events.times()
	var positions: PackedVector2Array = events.positions()
	var picked: PackedInt32Array = events.counted()
	if picked.is_empty():
		return
	var values: PackedFloat64Array = PackedFloat64Array()
	for i: int in picked:
		values.append(events.source(i))
	if monotone:
		var at: PackedFloat64Array = PackedFloat64Array()
		for i: int in picked:
			at.append(times[i])
		values = map.fit_non_decreasing(values, at)
	var speed: Vector2 = RestsAndStalls.typical_motion(times, positions, picked, period)
	var gaps: Array[int] = RestsAndStalls.gaps(times, positions, picked, period, speed)
	var start: float = events.source(0)
	map.add(start, RestsAndStalls.departure(times, positions, picked[0], period, speed))
	var previous: float = start
	for n: int in picked.size():
		var s: float = maxf(values[n], previous)
		var t: float = times[picked[n]]
		var before: float = times[picked[n - 1]] if n > 0 else t
		if n + 1 < picked.size() and gaps[n + 1] == RestsAndStalls.Gap.REST:
			if not shift.during(t, times[picked[n + 1]]):
				s = still.arrival_at(s, previous)
		if gaps[n] == RestsAndStalls.Gap.REST:
			# A rest: held from the arrival until the departure, which was
			# half a period before the first event after it.
			var held: float = previous
			if shift.during(before, t):
				held_poses.append(previous)
			else:
				held = still.departure_from(previous)
			map.add(held, t - 0.5 * period)
			s = maxf(s, held)
		elif gaps[n] == RestsAndStalls.Gap.STALL and speed.y > 0.0:
			# The pointer went on while the program did not listen (a stalled
			# frame): it set off as long before as the way it went takes at
			# its usual speed.
			var moved: float = positions[picked[n]].distance_to(positions[picked[n - 1]])
			map.add(previous, maxf(before, t - moved / speed.y))
		# Two events with one time carry no timing; the map keeps the first.
		map.add(s, t)
		previous = s
