extends RefCounted
## Held poses: a pause with Shift held during a performance holds the pose
## of that source time for as long as the pause. The time map already holds
## the source time there (two tuples with one source time); this adds, on
## every track in scope that shows a pose between its keys (the blending
## tracks and bezier tracks, whose keys get flat handles), a key pair with
## that pose at the hold's start and end, so the whole character stays at
## the pose instead of interpolating through the pause. The keys are added after the retime,
## as acted in-betweens are (inbetween_keys.gd), so the kept timing knows
## them: undo and Reset timing remove them.
## Runtime-safe: no editor API.

const InbetweenKeys := preload("res://addons/dragimation/retime/inbetween_keys.gd")
const KeyCopy := preload("res://addons/dragimation/retime/key_copy.gd")
const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")
## A retimed key this near (s) a hold's end already is the pose there: no key
## is added on top of it (one would replace it).
const KEY_NEAR: float = 1e-6


## The keys to add for the holds of map at source times sources, from
## animation before the retime and retime_plan (a DragimationRetimer plan of
## map over it: its tracks are those in scope). The outcome's value is an
## Array[KeyCopy] (time: playback) in track order and, per track, time order,
## as InbetweenKeys.plan gives; a source time where map holds nothing is
## refused.
static func plan(
	animation: Animation,
	map: DragimationTimeMap,
	retime_plan: DragimationRetimePlan,
	sources: PackedFloat64Array
) -> DragimationOutcome:
	if map == null or not map.is_finalized():
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "the timing is not finished (the time map is not finalized)"
		)
	var spans: PackedFloat64Array = PackedFloat64Array()
	for s: float in sources:
		var span: PackedFloat64Array = hold_at(map, s)
		if span.is_empty():
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER, "the timing holds no pose at source time %s" % s
			)
		spans.append_array([s, span[0], span[1]])
	var added: Array[KeyCopy] = []
	for entry: TrackRetime in retime_plan.tracks:
		var track: int = entry.track
		var new_times: PackedFloat64Array = entry.new_times
		if new_times.is_empty() or not InbetweenKeys.holds(animation, track):
			continue
		var keys: Array[KeyCopy] = []
		for i: int in range(0, spans.size(), 3):
			var value: Variant = InbetweenKeys.pose(animation, track, spans[i])
			for at: float in [spans[i + 1], spans[i + 2]]:
				if not _has_key_near(new_times, at) and not _has(keys, at):
					keys.append(KeyCopy.new(track, at, value))
		keys.sort_custom(func(a: KeyCopy, b: KeyCopy) -> bool: return a.time < b.time)
		added.append_array(keys)
	return DragimationOutcome.ok(added)


## Where map holds source time s: [first, last playback time] of the run of
## tuples with that source time (at least two), or empty.
static func hold_at(map: DragimationTimeMap, s: float) -> PackedFloat64Array:
	var source: PackedFloat64Array = map.get_source()
	var playback: PackedFloat64Array = map.get_playback()
	if not is_finite(s):
		return PackedFloat64Array()
	for i: int in range(0, source.size() - 1):
		if source[i] == s and source[i + 1] == s:
			var j: int = i + 1
			while j + 1 < source.size() and source[j + 1] == s:
				j += 1
			return PackedFloat64Array([playback[i], playback[j]])
	return PackedFloat64Array()


## Merges two key plans (each in track order, per track in time order) into
## one in that order; a key of extra at a time first already has is dropped.
static func merge(first: Array[KeyCopy], extra: Array[KeyCopy]) -> Array[KeyCopy]:
	var out: Array[KeyCopy] = first.duplicate()
	for key: KeyCopy in extra:
		var clash: bool = false
		for have: KeyCopy in first:
			if have.track == key.track and absf(have.time - key.time) <= KEY_NEAR:
				clash = true
				break
		if not clash:
			out.append(key)
	out.sort_custom(
		func(a: KeyCopy, b: KeyCopy) -> bool:
			return a.track < b.track or (a.track == b.track and a.time < b.time)
	)
	return out


static func _has_key_near(times: PackedFloat64Array, at: float) -> bool:
	for t: float in times:
		if absf(t - at) <= KEY_NEAR:
			return true
	return false


static func _has(keys: Array[KeyCopy], at: float) -> bool:
	for key: KeyCopy in keys:
		if absf(key.time - at) <= KEY_NEAR:
			return true
	return false
