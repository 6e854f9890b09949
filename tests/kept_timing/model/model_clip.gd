extends RefCounted
## The model's clip: its tracks and keys as plain data, and its kept timing
## as the rules describe it (for every track its authored keys and the maps
## that timed it, in order). Built from an Animation once; from then on the
## model changes it by its own rules only.

const ModelClip := preload("res://tests/kept_timing/model/model_clip.gd")
const ModelMap := preload("res://tests/kept_timing/model/model_map.gd")


## One key: time, value (a bezier key's [value, in x, in y, out x, out y]),
## transition.
class ModelKey:
	var time: float = 0.0
	var value: Variant = null
	var transition: float = 1.0

	func copy() -> ModelKey:
		var out: ModelKey = ModelKey.new()
		out.time = time
		out.value = value.duplicate(true) if value is Array or value is Dictionary else value
		out.transition = transition
		return out


## One track as the clip has it.
class ModelTrack:
	var type: int = Animation.TYPE_VALUE
	var path: String = ""
	var interpolation: int = Animation.INTERPOLATION_LINEAR
	var update: int = Animation.UPDATE_CONTINUOUS
	var keys: Array[ModelKey] = []

	func copy() -> ModelTrack:
		var out: ModelTrack = ModelTrack.new()
		out.type = type
		out.path = path
		out.interpolation = interpolation
		out.update = update
		for key: ModelKey in keys:
			out.keys.append(key.copy())
		return out

	func times() -> PackedFloat64Array:
		var out: PackedFloat64Array = PackedFloat64Array()
		for key: ModelKey in keys:
			out.append(key.time)
		return out


## One track as the kept timing knows it.
class ModelEntry:
	var type: int = Animation.TYPE_VALUE
	var path: String = ""
	var original: PackedFloat64Array = PackedFloat64Array()
	var in_x: PackedFloat64Array = PackedFloat64Array()
	var out_x: PackedFloat64Array = PackedFloat64Array()
	var now: PackedFloat64Array = PackedFloat64Array()
	var added: PackedInt32Array = PackedInt32Array()
	## The maps that timed the track, oldest first (its composed timing).
	var history: Array = []
	## The error the product's stored (simplified) timing may have.
	var bound: float = 0.0

	func copy() -> ModelEntry:
		var out: ModelEntry = ModelEntry.new()
		out.type = type
		out.path = path
		out.original = original.duplicate()
		out.in_x = in_x.duplicate()
		out.out_x = out_x.duplicate()
		out.now = now.duplicate()
		out.added = added.duplicate()
		out.history = history.duplicate()
		out.bound = bound
		return out

	## The composed timing at source s.
	func timing_at(s: float) -> float:
		var x: float = s
		for map: ModelMap in history:
			x = map.playback_at(x)
		return x


var length: float = 1.0
var step: float = 0.0
var loop: int = Animation.LOOP_NONE
var tracks: Array[ModelTrack] = []
## The kept timing: null when none is kept.
var original_length: float = 0.0
var entries: Array[ModelEntry] = []
var passes: PackedStringArray = PackedStringArray()
var kept: bool = false


## The model of animation as it is.
static func of(animation: Animation) -> ModelClip:
	var clip: ModelClip = ModelClip.new()
	clip.length = animation.length
	clip.step = animation.step
	clip.loop = animation.loop_mode
	for t: int in animation.get_track_count():
		var track: ModelTrack = ModelTrack.new()
		track.type = animation.track_get_type(t)
		track.path = str(animation.track_get_path(t))
		track.interpolation = animation.track_get_interpolation_type(t)
		if track.type == Animation.TYPE_VALUE:
			track.update = animation.value_track_get_update_mode(t)
		for k: int in animation.track_get_key_count(t):
			var key: ModelKey = ModelKey.new()
			key.time = animation.track_get_key_time(t, k)
			key.value = animation.track_get_key_value(t, k)
			key.transition = animation.track_get_key_transition(t, k)
			track.keys.append(key)
		clip.tracks.append(track)
	return clip


func copy() -> ModelClip:
	var out: ModelClip = ModelClip.new()
	out.length = length
	out.step = step
	out.loop = loop
	for track: ModelTrack in tracks:
		out.tracks.append(track.copy())
	out.original_length = original_length
	for entry: ModelEntry in entries:
		out.entries.append(entry.copy())
	out.passes = passes.duplicate()
	out.kept = kept
	return out


## A scratch Animation with the clip's tracks and keys, to sample poses from
## (Godot's interpolation is the product's as the animator sees it).
func to_animation() -> Animation:
	var a: Animation = Animation.new()
	a.length = length
	a.step = step
	a.loop_mode = loop
	for track: ModelTrack in tracks:
		var t: int = a.add_track(track.type)
		a.track_set_path(t, track.path)
		a.track_set_interpolation_type(t, track.interpolation)
		if track.type == Animation.TYPE_VALUE:
			a.value_track_set_update_mode(t, track.update)
		for key: ModelKey in track.keys:
			a.track_insert_key(t, key.time, key.value, key.transition)
	return a


## The entry of every track of a fresh timing: the keys as they are.
func fresh_entry(t: int) -> ModelEntry:
	var track: ModelTrack = tracks[t]
	var entry: ModelEntry = ModelEntry.new()
	entry.type = track.type
	entry.path = track.path
	entry.original = track.times()
	entry.now = track.times()
	entry.added.resize(track.keys.size())
	entry.added.fill(0)
	if track.type == Animation.TYPE_BEZIER:
		for key: ModelKey in track.keys:
			entry.in_x.append(key.value[1])
			entry.out_x.append(key.value[3])
	return entry


## Each track's entry (index into entries, or -1): by path and type first, in
## order; then a track under a renamed node (same type, same property, same
## key times) takes the first entry left.
func matching() -> PackedInt32Array:
	var out: PackedInt32Array = PackedInt32Array()
	out.resize(tracks.size())
	out.fill(-1)
	var taken: Array[bool] = []
	for e: int in entries.size():
		taken.append(false)
	for t: int in tracks.size():
		for e: int in entries.size():
			if (
				not taken[e]
				and entries[e].path == tracks[t].path
				and entries[e].type == tracks[t].type
			):
				taken[e] = true
				out[t] = e
				break
	for t: int in tracks.size():
		if out[t] >= 0:
			continue
		for e: int in entries.size():
			if taken[e] or entries[e].type != tracks[t].type:
				continue
			var property: String = NodePath(tracks[t].path).get_concatenated_subnames()
			if NodePath(entries[e].path).get_concatenated_subnames() != property:
				continue
			if not _same_times(entries[e].now, tracks[t].times()):
				continue
			taken[e] = true
			out[t] = e
			break
	return out


## True when a track the timing knows has other keys than it left.
func changed_by_hand() -> bool:
	if not kept:
		return false
	var matched: PackedInt32Array = matching()
	for t: int in tracks.size():
		if matched[t] >= 0 and not _same_times(entries[matched[t]].now, tracks[t].times()):
			return true
	return false


static func _same_times(a: PackedFloat64Array, b: PackedFloat64Array) -> bool:
	if a.size() != b.size():
		return false
	for i: int in a.size():
		if absf(a[i] - b[i]) > 1e-6 * maxf(1.0, absf(a[i])):
			return false
	return true
