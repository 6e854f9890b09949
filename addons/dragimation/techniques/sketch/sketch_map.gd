extends RefCounted
## The time map of a sketch: the match (each path sample at the pen time the
## matcher gives it) with the stroke's rests. A rest at (or within
## StillStretches.STILL_REACH px of) a stretch the feature stands still in
## gives that stretch the time rested, by the drag's rule (the match alone
## spreads a rest over the stretch only when the pen rests right on its
## point); a rest with Shift held holds the pose there (a held pose); any
## other rest is as matched. Elsewhere the map is the match.

const EventLog := preload("res://addons/dragimation/techniques/event_log.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
const ShiftSpans := preload("res://addons/dragimation/techniques/shift_spans.gd")
const SketchStroke := preload("res://addons/dragimation/techniques/sketch/sketch_stroke.gd")
const StillStretches := preload("res://addons/dragimation/techniques/still_stretches.gd")

## The map.
var map: DragimationTimeMap = DragimationTimeMap.new()
## The source times it holds a pose for a pause with Shift held.
var held_poses: PackedFloat64Array = PackedFloat64Array()


## Builds the map from the match (path_times: the part's source times;
## playback: the pen time of each) and the rests of stroke (its events in
## log; shift: when Shift was held; still: where the path stands still).
func build(
	path_times: PackedFloat64Array,
	playback: PackedFloat64Array,
	stroke: SketchStroke,
	log: EventLog,
	shift: ShiftSpans,
	still: StillStretches
) -> void:
	map.clear()
	var holds: PackedFloat64Array = _rest_holds(path_times, playback, stroke, log, shift, still)
	# The map's tuples: source times and pen times, both non-decreasing.
	var sources: PackedFloat64Array = PackedFloat64Array()
	var times: PackedFloat64Array = PackedFloat64Array()
	var k: int = 0
	for j: int in playback.size() + 1:
		while k < holds.size() and (j == playback.size() or playback[j] >= holds[k]):
			# The samples of the still stretch arrived at before the rest are its.
			while not sources.is_empty() and sources[-1] > holds[k + 2]:
				sources.resize(sources.size() - 1)
				times.resize(times.size() - 1)
			_append_rising(sources, times, holds[k + 2], holds[k])
			_append_rising(sources, times, holds[k + 3], holds[k + 1])
			k += 4
		if j == playback.size():
			break
		if k > 0 and (playback[j] <= holds[k - 3] or path_times[j] < holds[k - 1]):
			continue  # inside the last hold
		_append_rising(sources, times, path_times[j], playback[j])
	for i: int in sources.size():
		# A stretch the feature stands still in and is not rested at takes no
		# pen time; the map keeps the first point of it.
		map.add(sources[i], times[i])


# The holds the stroke's rests make: four numbers each (arrival and departure
# pen times, the source held from and to); the source times of those with
# Shift held go to held_poses.
func _rest_holds(
	path_times: PackedFloat64Array,
	playback: PackedFloat64Array,
	stroke: SketchStroke,
	log: EventLog,
	shift: ShiftSpans,
	still: StillStretches
) -> PackedFloat64Array:
	held_poses = PackedFloat64Array()
	var out: PackedFloat64Array = PackedFloat64Array()
	var rests: PackedFloat64Array = _stroke_rests(stroke, log)
	for r: int in range(0, rests.size(), 2):
		var at: float = _matched_source(path_times, playback, rests[r])
		if shift.during(rests[r], rests[r + 1]):
			held_poses.append(at)
			out.append_array([rests[r], rests[r + 1], at, at])
			continue
		var stretch: PackedFloat64Array = still.around(at)
		if not stretch.is_empty():
			out.append_array([rests[r], rests[r + 1], minf(at, stretch[0]), maxf(at, stretch[1])])
	return out


# The rests of the stroke after its first motion: [arrival, departure] pen
# times (flat), where the pen stayed put longer than a rest's interval, as
# for the drag (the departure half a period before the first event after).
static func _stroke_rests(stroke: SketchStroke, log: EventLog) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	var period: float = log.period()
	var times: PackedFloat64Array = log.times()
	var positions: PackedVector2Array = log.positions()
	var speed: Vector2 = RestsAndStalls.typical_motion(times, positions, log.counted(), period)
	var gaps: Array[int] = RestsAndStalls.gaps(times, positions, stroke.events, period, speed)
	for n: int in range(2, stroke.events.size()):
		if gaps[n] == RestsAndStalls.Gap.REST:
			out.append_array([stroke.times[n - 1], stroke.times[n] - 0.5 * period])
	return out


# The source time the match gives pen time t (the path samples' playback
# times, non-decreasing): the first sample's at or after t, interpolated.
static func _matched_source(
	path_times: PackedFloat64Array, playback: PackedFloat64Array, t: float
) -> float:
	var i: int = playback.bsearch(t)
	if i <= 0:
		return path_times[0]
	if i >= playback.size():
		return path_times[-1]
	var span: float = playback[i] - playback[i - 1]
	var u: float = (t - playback[i - 1]) / span if span > 0.0 else 1.0
	return lerpf(path_times[i - 1], path_times[i], u)


# Appends tuple (s, t) unless it would take the map back in either time.
static func _append_rising(
	sources: PackedFloat64Array, times: PackedFloat64Array, s: float, t: float
) -> void:
	if sources.is_empty() or (s >= sources[-1] and t >= times[-1]):
		sources.append(s)
		times.append(t)
