extends RefCounted
## Which entry of a kept timing each track of an animation is: tracks are
## known by path and type, never by index, so a reordered track keeps its own
## timing and its Reset. First each track takes the first entry not yet taken
## with its path and type (in the record's order, so tracks that share both
## pair in order). A track left over whose node was renamed (another node
## path, the same property, type and key times) takes the first entry left
## over that fits it. A track still left over is new to the record (added
## since: it plays as authored, its keys as they are); an entry left over is
## a track removed since (forgotten at the next write).

const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const TrackMatch := preload("res://addons/dragimation/kept_timing/track_match.gd")
## A key counts as where the record left it within this many seconds (times
## its size above 1 s): the text format stores key times in 32 bits.
const TIME_TOLERANCE: float = 1e-6

## For each track of the animation, in track order, the index of its entry in
## the record, or -1 for a track the record does not know.
var entries: PackedInt32Array = PackedInt32Array()
## The record's entries no track has any more.
var gone: PackedInt32Array = PackedInt32Array()


## The match of animation's tracks to the entries of a record.
static func of(animation: Animation, record_tracks: Array[TimedTrack]) -> TrackMatch:
	var out: TrackMatch = TrackMatch.new()
	var count: int = animation.get_track_count()
	out.entries.resize(count)
	out.entries.fill(-1)
	var taken: PackedByteArray = PackedByteArray()
	taken.resize(record_tracks.size())
	taken.fill(0)
	var by_key: Dictionary = {}
	for e: int in record_tracks.size():
		var key: String = _key(record_tracks[e].path, record_tracks[e].type)
		if not by_key.has(key):
			by_key[key] = []
		(by_key[key] as Array).append(e)
	for t: int in count:
		var key: String = _key(str(animation.track_get_path(t)), animation.track_get_type(t))
		if not by_key.has(key):
			continue
		for e: int in by_key[key]:
			if taken[e] == 0:
				taken[e] = 1
				out.entries[t] = e
				break
	for t: int in count:
		if out.entries[t] >= 0:
			continue
		for e: int in record_tracks.size():
			if taken[e] == 0 and _renamed(animation, t, record_tracks[e]):
				taken[e] = 1
				out.entries[t] = e
				break
	for e: int in record_tracks.size():
		if taken[e] == 0:
			out.gone.append(e)
	return out


## Ok when nothing changed by hand on the tracks the record knows; else
## ERR_INVALID_DATA saying which keys were added, removed or moved since the
## record was written.
func unchanged(animation: Animation, record_tracks: Array[TimedTrack]) -> DragimationOutcome:
	for t: int in entries.size():
		var e: int = entries[t]
		if e < 0:
			continue
		var now: PackedFloat64Array = record_tracks[e].now
		var path: String = str(animation.track_get_path(t))
		if animation.track_get_key_count(t) != now.size():
			return (
				DragimationOutcome
				. failed(
					ERR_INVALID_DATA,
					(
						"keys were added or removed on track %d (%s) since the timing was recorded (%d then, %d now)"
						% [t, path, now.size(), animation.track_get_key_count(t)]
					)
				)
			)
		for k: int in now.size():
			var time: float = animation.track_get_key_time(t, k)
			if not same_time(time, now[k]):
				return (
					DragimationOutcome
					. failed(
						ERR_INVALID_DATA,
						(
							"key %d of track %d (%s) moved since the timing was recorded (%s s then, %s s now)"
							% [k, t, path, now[k], time]
						)
					)
				)
	return DragimationOutcome.ok()


## True when two key times are one as the text format keeps them.
static func same_time(a: float, b: float) -> bool:
	return absf(a - b) <= TIME_TOLERANCE * maxf(1.0, absf(a))


static func _key(path: String, type: int) -> String:
	return "%d %s" % [type, path]


# True when track t looks like entry under another node path: the same type,
# the same property (the path's subnames) and the same key times.
static func _renamed(animation: Animation, t: int, entry: TimedTrack) -> bool:
	if animation.track_get_type(t) != entry.type:
		return false
	var path: NodePath = animation.track_get_path(t)
	if path.get_concatenated_subnames() != NodePath(entry.path).get_concatenated_subnames():
		return false
	if animation.track_get_key_count(t) != entry.now.size():
		return false
	for k: int in entry.now.size():
		if not same_time(animation.track_get_key_time(t, k), entry.now[k]):
			return false
	return true
