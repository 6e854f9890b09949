extends RefCounted
## One track as the kept timing knows it (DragimationTiming.tracks): its path
## and type (how it is found again), its key times and bezier handle times as
## authored (what Reset puts back, exactly), its key times now (how a change
## by hand is seen), which of its keys a timing added, and which of the
## record's timings it plays through.

const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")

## The track's path ("Node:property", as Animation has it) and its
## Animation.TrackType.
var path: String = ""
var type: int = Animation.TYPE_VALUE
## The key times before the first timing.
var original: PackedFloat64Array = PackedFloat64Array()
## A bezier track's handle times (in x, out x) before the first timing, one
## per original key; empty for other tracks.
var in_x: PackedFloat64Array = PackedFloat64Array()
var out_x: PackedFloat64Array = PackedFloat64Array()
## The key times after the last timing, every key (authored and added).
var now: PackedFloat64Array = PackedFloat64Array()
## One per key now: 1 for a key a timing added (an acted in-between, a held
## pose), 0 for an authored one.
var added: PackedInt32Array = PackedInt32Array()
## The index of the timing in DragimationTiming.timings this track plays
## through, or -1 when no timing moved it (it plays as authored).
var timing: int = -1


## The entry of track t of animation as it is now, untimed.
static func of_track(animation: Animation, t: int) -> TimedTrack:
	var entry: TimedTrack = TimedTrack.new()
	entry.path = str(animation.track_get_path(t))
	entry.type = animation.track_get_type(t)
	for k: int in animation.track_get_key_count(t):
		entry.original.append(animation.track_get_key_time(t, k))
	entry.now = entry.original.duplicate()
	entry.added.resize(entry.now.size())
	entry.added.fill(0)
	if entry.type == Animation.TYPE_BEZIER:
		for k: int in entry.original.size():
			var key: Array = animation.track_get_key_value(t, k)
			entry.in_x.append(key[1])
			entry.out_x.append(key[3])
	return entry


## A copy with its own arrays.
func copy() -> TimedTrack:
	var out: TimedTrack = TimedTrack.new()
	out.path = path
	out.type = type
	out.original = original.duplicate()
	out.in_x = in_x.duplicate()
	out.out_x = out_x.duplicate()
	out.now = now.duplicate()
	out.added = added.duplicate()
	out.timing = timing
	return out


## The times now of the authored keys (those no timing added), in order.
func authored_now() -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in now.size():
		if added[k] == 0:
			out.append(now[k])
	return out
