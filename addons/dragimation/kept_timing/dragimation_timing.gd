class_name DragimationTiming
extends "res://addons/dragimation/kept_timing/timing_data.gd"
## The timing kept with an animation: for every track, its keys as authored
## and the timing it plays through now (the composition of every timing
## applied to it since), and the list of those timings, so that the timing
## can be shown, edited, reused or reset exactly. Tracks that were timed
## together share one composed timing; a track no timing covered has none.
##
## The record travels in the animation's metadata under [constant META_KEY]
## as plain data (timing_codec.gd: strings, numbers and packed arrays, no
## script), so it goes wherever the clip goes and a scene still loads without
## the addon. [method read] reads it, [method store_in] writes it. A record is
## bound to the keys it saw: [method check] refuses an animation whose timed
## keys were added, removed or moved since. Tracks are known by path and type
## (track_match.gd).

## The animation metadata key that holds the record.
const META_KEY: StringName = &"dragimation_timing"
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const TrackMatch := preload("res://addons/dragimation/kept_timing/track_match.gd")
const TimingCodec := preload("res://addons/dragimation/kept_timing/timing_codec.gd")
const KeyCopy := preload("res://addons/dragimation/retime/key_copy.gd")
const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")


## The timing recorded in animation (the outcome's value), or, when it has
## none, an empty timing whose original keys are animation's keys as they
## are. A record that does not pass the codec's check is refused with why.
static func read(animation: Animation) -> DragimationOutcome:
	if animation == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation")
	if not animation.has_meta(META_KEY):
		return DragimationOutcome.ok(of_keys(animation))
	return TimingCodec.decode(animation.get_meta(META_KEY), DragimationTiming.new())


## An empty timing whose original keys are animation's keys as they are now,
## whatever its metadata holds.
static func of_keys(animation: Animation) -> DragimationTiming:
	var timing: DragimationTiming = DragimationTiming.new()
	timing.original_length = animation.length
	for t: int in animation.get_track_count():
		timing.tracks.append(TimedTrack.of_track(animation, t))
	return timing


## True while no timing was applied.
func is_empty() -> bool:
	return passes.is_empty()


## Writes the record into animation's metadata (an empty timing removes it).
func store_in(animation: Animation) -> void:
	write_data(animation, null if is_empty() else to_data())


## Puts data (a record's to_data(), or null for none) in animation's
## metadata, removing the entry for null.
static func write_data(animation: Animation, data: Variant) -> void:
	if data == null:
		if animation.has_meta(META_KEY):
			animation.remove_meta(META_KEY)
	else:
		animation.set_meta(META_KEY, data)


## The record as the plain data stored in the metadata.
func to_data() -> Dictionary:
	return TimingCodec.encode(self)


## Which entry each track of animation is (see track_match.gd).
func match_tracks(animation: Animation) -> TrackMatch:
	return TrackMatch.of(animation, tracks)


## The outcome's value is the TrackMatch of animation's tracks when the
## tracks the record knows still have exactly the keys it left (the same
## counts and times; tracks added, removed, renamed or reordered since are
## no change); otherwise refused (ERR_INVALID_DATA) saying what changed.
func check(animation: Animation) -> DragimationOutcome:
	if animation == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation")
	var matched: TrackMatch = match_tracks(animation)
	var unchanged: DragimationOutcome = matched.unchanged(animation, tracks)
	if not unchanged.is_ok():
		return unchanged
	return DragimationOutcome.ok(matched)


## The timing of entries (indices into tracks; empty: all of them): the
## composed timing most of them play through (among equals, the one the
## earliest of them plays through), or the identity when none was timed.
func map_for(entries: PackedInt32Array = PackedInt32Array()) -> DragimationTimeMap:
	var chosen: PackedInt32Array = entries.duplicate()
	if chosen.is_empty():
		for e: int in tracks.size():
			chosen.append(e)
	var counts: Dictionary = {}
	var order: Array[int] = []
	for e: int in chosen:
		var index: int = tracks[e].timing if e >= 0 and e < tracks.size() else -1
		if index < 0:
			continue
		if not counts.has(index):
			counts[index] = 0
			order.append(index)
		counts[index] += 1
	var best: int = -1
	for index: int in order:
		if best < 0 or counts[index] > counts[best]:
			best = index
	return timings[best] if best >= 0 else _identity()


## The timing of every track as a time-map file's data ({"format":
## "dragimation-time-map", "version": 1, "source", "playback"}): see
## [method map_for].
func to_time_map_file() -> Dictionary:
	var map: DragimationTimeMap = map_for()
	return TimingCodec.map_data(Array(map.get_source()), Array(map.get_playback()))


## This timing followed by one more, for animation whose tracks are matched
## (from [method check]): map (finalized, in the clip's time as it plays now)
## applied by retime_plan (a DragimationRetimer plan of animation: its tracks
## are the ones timed), summary its entry in the list of passes, and the
## keys added after it (in-betweens, held poses). Every track timed now plays
## through its own timing composed with map; the others keep theirs; the
## entries follow the tracks as they are now (renamed, reordered, added,
## removed). The outcome's value is the DragimationTiming after it; this
## timing is left as it was.
func with_pass(
	animation: Animation,
	matched: TrackMatch,
	retime_plan: DragimationRetimePlan,
	map: DragimationTimeMap,
	summary: PassRecord,
	added: Array[KeyCopy] = []
) -> DragimationOutcome:
	var next: DragimationTiming = DragimationTiming.new()
	next.original_length = original_length
	next.passes = passes.duplicate()
	next.passes.append(summary)
	var retimed: Dictionary = {}
	for entry: TrackRetime in retime_plan.tracks:
		retimed[entry.track] = entry
	var composed: Dictionary = {}
	var kept: Dictionary = {}
	for t: int in animation.get_track_count():
		var e: int = matched.entries[t] if t < matched.entries.size() else -1
		var track: TimedTrack = tracks[e].copy() if e >= 0 else TimedTrack.of_track(animation, t)
		track.path = str(animation.track_get_path(t))
		if retimed.has(t):
			var entry: TrackRetime = retimed[t]
			if entry.new_times.size() != track.now.size():
				return DragimationOutcome.failed(
					ERR_INVALID_PARAMETER,
					(
						"the retime plan gives track %d (%s) other keys than the timing knows"
						% [t, track.path]
					)
				)
			track.now = entry.new_times.duplicate()
			if not composed.has(track.timing):
				var made: DragimationOutcome = _after(track.timing, map)
				if not made.is_ok():
					return made
				next.timings.append(made.value)
				composed[track.timing] = next.timings.size() - 1
			track.timing = composed[track.timing]
		elif track.timing >= 0:
			if not kept.has(track.timing):
				next.timings.append(timings[track.timing])
				kept[track.timing] = next.timings.size() - 1
			track.timing = kept[track.timing]
		next.tracks.append(track)
	for key: KeyCopy in added:
		if key.track < 0 or key.track >= next.tracks.size():
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER,
				"a key is added to track %d, which does not exist" % key.track
			)
		var track: TimedTrack = next.tracks[key.track]
		var at: int = track.now.bsearch(key.time)
		track.now.insert(at, key.time)
		track.added.insert(at, 1)
	return DragimationOutcome.ok(next)


# The timing index plays through, followed by map, simplified.
func _after(index: int, map: DragimationTimeMap) -> DragimationOutcome:
	var exact: DragimationTimeMap = map
	if index >= 0:
		var result: DragimationOutcome = TimeMapOps.compose(timings[index], map)
		if not result.is_ok():
			return result
		exact = result.value
	return TimeMapOps.simplify(exact, TOLERANCE)


func _identity() -> DragimationTimeMap:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var end: float = original_length if original_length > 0.0 else 1.0
	map.from_dictionary(
		TimingCodec.map_data(PackedFloat64Array([0.0, end]), PackedFloat64Array([0.0, end]))
	)
	return map
