class_name DragimationTiming
extends Resource
## The timing kept with an animation: every timing applied to it since its
## keys were authored, composed into one time map, and those authored key
## times, so that the whole timing can be shown, edited, reused or reset
## exactly.
##
## The record travels in the animation's metadata under [constant META_KEY]
## as plain data (a Dictionary of strings, numbers and packed arrays, no
## script), so it goes wherever the clip goes and a scene still loads without
## the addon. [method from_animation] reads it, [method store_in] writes it.
## playback_at of an original key time is that key's time now (up to frame
## snapping and the retimer's minimum key gap). A record is bound to the keys
## it saw: [method check] refuses an animation whose keys were added, removed
## or moved since.

## The animation metadata key that holds the record.
const META_KEY: StringName = &"dragimation_timing"
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
## The "format" entry of the stored data.
const FORMAT: String = "dragimation-timing"
## The stored data's version.
const VERSION: int = 1
## A key counts as where the record left it within this many seconds (the
## text format stores key times in 32 bits).
const TIME_TOLERANCE: float = 1e-6
## The per-track entries kept bit for bit (see [method to_data]).
const EXACT_KEYS: PackedStringArray = ["original", "in_x", "out_x"]

## The animation's length before the first timing.
@export var original_length: float = 0.0
## One entry per track, in track order: {"path": String, "type": int
## (Animation.TrackType), "original": PackedFloat64Array (key times before the
## first timing), "now": PackedFloat64Array (key times after the last one)};
## a bezier track also has "in_x" and "out_x", its handles' original times;
## "inbetween": PackedInt32Array, 1 for each key now that a timing added (an
## acted in-between), 0 for the authored ones.
@export var tracks: Array[Dictionary] = []
## The composed time map, original source time to playback time now (empty
## while no timing was applied).
@export var source: PackedFloat64Array = PackedFloat64Array()
## See [member source].
@export var playback: PackedFloat64Array = PackedFloat64Array()
## Each applied timing, oldest first: {"technique": String, "scope":
## PackedStringArray (the paths of the tracks it retimed), "settings":
## Dictionary, "source", "playback": PackedFloat64Array (its own map, in the
## clip's time as it was before it)}.
@export var passes: Array[Dictionary] = []

var _error: String = ""


## The timing recorded in animation, or, when it has none, an empty timing
## whose original keys are animation's keys as they are. A record that is not
## valid gives an empty timing whose [method get_error] says why.
static func from_animation(animation: Animation) -> DragimationTiming:
	var timing: DragimationTiming = DragimationTiming.new()
	if animation == null:
		timing._error = "there is no animation"
		return timing
	if not animation.has_meta(META_KEY):
		timing._capture(animation)
		return timing
	var err: Error = timing.from_data(animation.get_meta(META_KEY))
	if err != OK:
		var problem: String = timing._error
		timing = DragimationTiming.new()
		timing._error = problem
	return timing


## An empty timing whose original keys are animation's keys as they are now,
## whatever its metadata holds.
static func from_keys(animation: Animation) -> DragimationTiming:
	var timing: DragimationTiming = DragimationTiming.new()
	timing._capture(animation)
	return timing


## Why the last read or check failed, or "".
func get_error() -> String:
	return _error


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


## The composed timing as a finalized map; an empty timing gives the identity
## over [0, original_length].
func get_map() -> DragimationTimeMap:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var s: PackedFloat64Array = source
	var p: PackedFloat64Array = playback
	if is_empty():
		s = PackedFloat64Array([0.0, original_length])
		p = s
	map.from_dictionary(_map_data(s, p))
	return map


## The composed timing as a time-map file's data ({"format":
## "dragimation-time-map", "version": 1, "source", "playback"}).
func to_time_map_file() -> Dictionary:
	var map: DragimationTimeMap = get_map()
	return _map_data(Array(map.get_source()), Array(map.get_playback()))


## OK when animation has exactly the keys this record left (same tracks and
## track types, same key counts, same times; a track's path may have changed,
## as renaming a node does); otherwise ERR_INVALID_DATA and get_error() says
## what changed.
func check(animation: Animation) -> Error:
	_error = ""
	if animation == null:
		return _fail("there is no animation")
	if animation.get_track_count() != tracks.size():
		return _fail(
			(
				"tracks were added or removed since the timing was recorded (it knew %d, now %d)"
				% [tracks.size(), animation.get_track_count()]
			)
		)
	for t: int in tracks.size():
		var entry: Dictionary = tracks[t]
		var path: String = str(animation.track_get_path(t))
		# A renamed node renames its tracks' paths: that is the same track.
		if animation.track_get_type(t) != entry.type:
			return _fail(
				(
					"track %d (%s) is of another type than the one the timing was recorded on (%s)"
					% [t, path, entry.path]
				)
			)
		var now: PackedFloat64Array = entry.now
		if animation.track_get_key_count(t) != now.size():
			return _fail(
				(
					"keys were added or removed on track %d (%s) since the timing was recorded (%d then, %d now)"
					% [t, path, now.size(), animation.track_get_key_count(t)]
				)
			)
		for k: int in now.size():
			var time: float = animation.track_get_key_time(t, k)
			if absf(time - now[k]) > TIME_TOLERANCE * maxf(1.0, absf(time)):
				return _fail(
					(
						"key %d of track %d (%s) moved since the timing was recorded (%s s then, %s s now)"
						% [k, t, path, now[k], time]
					)
				)
	return OK


## Takes the track paths as animation has them now (after a node was
## renamed); call after [method check] passed.
func follow_paths(animation: Animation) -> void:
	for t: int in mini(tracks.size(), animation.get_track_count()):
		tracks[t].path = str(animation.track_get_path(t))


## This timing followed by one more: map (finalized, in the clip's time as it
## plays now) applied by retime_plan (a DragimationRetimer plan of the same
## animation; its tracks are the ones retimed) and the in-betweens added
## after it (see InbetweenKeys: {"track", "time"}). The outcome's value is
## the DragimationTiming after it; this timing is left as it was.
func with_pass(
	map: DragimationTimeMap,
	retime_plan: DragimationRetimePlan,
	technique: String,
	settings: Dictionary = {},
	added: Array = []
) -> DragimationOutcome:
	var composed: DragimationTimeMap = map
	if not is_empty():
		var result: DragimationOutcome = TimeMapOps.compose(get_map(), map)
		if not result.is_ok():
			return result
		composed = result.value
	var next: DragimationTiming = duplicate_timing()
	next.source = composed.get_source()
	next.playback = composed.get_playback()
	var scope: PackedStringArray = PackedStringArray()
	for entry: Dictionary in retime_plan.tracks:
		var track: int = entry.track
		if track < 0 or track >= next.tracks.size():
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER,
				"the retime plan names track %d, which the timing does not know" % track
			)
		if not entry.get("in_scope", true):
			continue
		var new_times: PackedFloat64Array = entry.new
		next.tracks[track]["now"] = new_times.duplicate()
		scope.append(next.tracks[track].path)
	for key: Dictionary in added:
		var entry: Dictionary = next.tracks[key.track]
		var now: PackedFloat64Array = entry.now
		var mask: PackedInt32Array = entry.inbetween
		var at: int = now.bsearch(key.time)
		now.insert(at, key.time)
		mask.insert(at, 1)
		entry.now = now
		entry.inbetween = mask
	(
		next
		. passes
		. append(
			{
				"technique": technique,
				"scope": scope,
				"settings": settings.duplicate(true),
				"source": map.get_source(),
				"playback": map.get_playback(),
			}
		)
	)
	return DragimationOutcome.ok(next)


## What puts every key of animation back where it was before the first
## timing (times, bezier handles and length, exactly): the acted in-betweens
## to remove first ("removed": {"track", "time", "value", "transition"}),
## then a DragimationRetimer plan of the authored keys ("plan"): the
## outcome's value is {"plan", "removed"}; refused when the keys changed.
func reset_plan(animation: Animation) -> DragimationOutcome:
	if check(animation) != OK:
		return DragimationOutcome.failed(ERR_INVALID_DATA, _error)
	var plan_tracks: Array[Dictionary] = []
	var removed: Array[Dictionary] = []
	for t: int in tracks.size():
		var entry: Dictionary = tracks[t]
		var original: PackedFloat64Array = entry.original
		var old_times: PackedFloat64Array = PackedFloat64Array()
		var mask: PackedInt32Array = entry.inbetween
		for k: int in mask.size():
			var time: float = animation.track_get_key_time(t, k)
			if mask[k] == 0:
				old_times.append(time)
			else:
				(
					removed
					. append(
						{
							"track": t,
							"time": time,
							"value": animation.track_get_key_value(t, k),
							"transition": animation.track_get_key_transition(t, k),
						}
					)
				)
		var step: Dictionary = {
			"track": t,
			"type": animation.track_get_type(t),
			"path": animation.track_get_path(t),
			"old": old_times,
			"new": original.duplicate(),
		}
		if entry.has("in_x"):
			var old_keys: Array[Array] = []
			var new_keys: Array[Array] = []
			for k: int in original.size():
				var data: Array = animation.track_get_key_value(t, k)
				old_keys.append(data)
				var back: Array = data.duplicate()
				back[1] = entry.in_x[k]
				back[3] = entry.out_x[k]
				new_keys.append(back)
			step["old_bezier"] = old_keys
			step["new_bezier"] = new_keys
		plan_tracks.append(step)
	var back: DragimationRetimePlan = DragimationRetimePlan.new()
	back.tracks = plan_tracks
	back.old_length = animation.length
	back.new_length = original_length
	for step: Dictionary in plan_tracks:
		back.key_count += (step.new as PackedFloat64Array).size()
	return DragimationOutcome.ok({"removed": removed, "plan": back})


## A deep copy (its own arrays and dictionaries).
func duplicate_timing() -> DragimationTiming:
	var copy: DragimationTiming = DragimationTiming.new()
	copy.from_data(to_data())
	return copy


## The record as the plain data stored in the metadata. Times that a reset
## must give back exactly (original key times and bezier handle times) are
## stored as their IEEE-754 bit patterns (PackedInt64Array): Godot's text
## resources do not read most doubles back bit for bit.
func to_data() -> Dictionary:
	var track_data: Array = []
	for entry: Dictionary in tracks:
		var stored: Dictionary = entry.duplicate(true)
		for key: String in EXACT_KEYS:
			if stored.has(key):
				stored[key] = (stored[key] as PackedFloat64Array).to_byte_array().to_int64_array()
		track_data.append(stored)
	var pass_data: Array = []
	for entry: Dictionary in passes:
		pass_data.append(entry.duplicate(true))
	return {
		"format": FORMAT,
		"version": VERSION,
		"original_length": original_length,
		"source": source.duplicate(),
		"playback": playback.duplicate(),
		"tracks": track_data,
		"passes": pass_data,
	}


## Reads data written by [method to_data]; anything else is refused
## (ERR_INVALID_DATA, get_error() says why) and this timing is left as it was.
func from_data(data: Variant) -> Error:
	_error = ""
	var problem: String = _validate(data)
	var decoded: Array[Dictionary] = []
	if problem.is_empty():
		for t: int in (data.tracks as Array).size():
			var entry: Variant = _decode_track(data.tracks[t])
			if entry is String:
				problem = "track %d: %s" % [t, entry]
				break
			decoded.append(entry)
	if not problem.is_empty():
		return _fail("the recorded timing is not valid: " + problem)
	original_length = data.original_length
	source = (data.source as PackedFloat64Array).duplicate()
	playback = (data.playback as PackedFloat64Array).duplicate()
	tracks = decoded
	passes.clear()
	for entry: Dictionary in data.passes:
		passes.append(entry.duplicate(true))
	return OK


func _capture(animation: Animation) -> void:
	original_length = animation.length
	tracks.clear()
	for t: int in animation.get_track_count():
		var times: PackedFloat64Array = PackedFloat64Array()
		for k: int in animation.track_get_key_count(t):
			times.append(animation.track_get_key_time(t, k))
		var entry: Dictionary = {
			"path": str(animation.track_get_path(t)),
			"type": animation.track_get_type(t),
			"original": times,
			"now": times.duplicate(),
			"inbetween": _zeros(times.size()),
		}
		if animation.track_get_type(t) == Animation.TYPE_BEZIER:
			var in_x: PackedFloat64Array = PackedFloat64Array()
			var out_x: PackedFloat64Array = PackedFloat64Array()
			for k: int in times.size():
				var key: Array = animation.track_get_key_value(t, k)
				in_x.append(key[1])
				out_x.append(key[3])
			entry["in_x"] = in_x
			entry["out_x"] = out_x
		tracks.append(entry)


static func _validate(data: Variant) -> String:
	if typeof(data) != TYPE_DICTIONARY:
		return "it is not a Dictionary"
	if data.get("format") != FORMAT:
		return "its format is not '%s'" % FORMAT
	if typeof(data.get("version")) != TYPE_INT or data.version != VERSION:
		return "its version is not %d" % VERSION
	if typeof(data.get("original_length")) != TYPE_FLOAT or not is_finite(data.original_length):
		return "original_length is not a finite number"
	for key: String in ["source", "playback"]:
		if typeof(data.get(key)) != TYPE_PACKED_FLOAT64_ARRAY:
			return "%s is not a PackedFloat64Array" % key
	if typeof(data.get("tracks")) != TYPE_ARRAY or typeof(data.get("passes")) != TYPE_ARRAY:
		return "tracks and passes must be Arrays"
	var has_map: bool = not (data.source as PackedFloat64Array).is_empty()
	if has_map != not(data.passes as Array).is_empty():
		return "its composed map and its list of timings disagree"
	if has_map:
		var map: DragimationTimeMap = DragimationTimeMap.new()
		if map.from_dictionary(_map_data(data.source, data.playback)) != OK:
			return "its composed map: " + map.get_error_message()
	for i: int in (data.passes as Array).size():
		var entry: Variant = data.passes[i]
		if (
			typeof(entry) != TYPE_DICTIONARY
			or typeof(entry.get("technique")) != TYPE_STRING
			or typeof(entry.get("scope")) != TYPE_PACKED_STRING_ARRAY
			or typeof(entry.get("settings")) != TYPE_DICTIONARY
			or typeof(entry.get("source")) != TYPE_PACKED_FLOAT64_ARRAY
			or typeof(entry.get("playback")) != TYPE_PACKED_FLOAT64_ARRAY
		):
			return "timing %d lacks technique, scope, settings, source or playback" % i
	return ""


# The track entry with its exact times decoded, or why it is not valid.
static func _decode_track(entry: Variant) -> Variant:
	if typeof(entry) != TYPE_DICTIONARY:
		return "not a Dictionary"
	if typeof(entry.get("path")) != TYPE_STRING or typeof(entry.get("type")) != TYPE_INT:
		return "path or type missing"
	var out: Dictionary = {"path": entry.path, "type": entry.type}
	var keys: Array[String] = ["original", "now"]
	if entry.type == Animation.TYPE_BEZIER:
		keys.append_array(["in_x", "out_x"])
	for key: String in keys:
		var times: PackedFloat64Array = PackedFloat64Array()
		if key in EXACT_KEYS:
			if typeof(entry.get(key)) != TYPE_PACKED_INT64_ARRAY:
				return "%s is not a PackedInt64Array (of the times' bits)" % key
			times = (entry[key] as PackedInt64Array).to_byte_array().to_float64_array()
		else:
			if typeof(entry.get(key)) != TYPE_PACKED_FLOAT64_ARRAY:
				return "%s is not a PackedFloat64Array" % key
			times = (entry[key] as PackedFloat64Array).duplicate()
		for value: float in times:
			if not is_finite(value):
				return "%s holds a number that is not finite" % key
		out[key] = times
	var count: int = (out.original as PackedFloat64Array).size()
	for key: String in keys:
		if key != "now" and (out[key] as PackedFloat64Array).size() != count:
			return "%s has %d times, original %d" % [key, out[key].size(), count]
	var mask: Variant = entry.get("inbetween")
	if (
		typeof(mask) != TYPE_PACKED_INT32_ARRAY
		or (mask as PackedInt32Array).size() != out.now.size()
	):
		return "inbetween is not a PackedInt32Array as long as now"
	if (
		(mask as PackedInt32Array).count(0) != count
		or (mask as PackedInt32Array).count(1) + count != out.now.size()
	):
		return "inbetween marks other than the keys added to the original ones"
	out["inbetween"] = (mask as PackedInt32Array).duplicate()
	return out


static func _zeros(count: int) -> PackedInt32Array:
	var out: PackedInt32Array = PackedInt32Array()
	out.resize(count)
	out.fill(0)
	return out


static func _map_data(s: Variant, p: Variant) -> Dictionary:
	return {"format": "dragimation-time-map", "version": 1, "source": s, "playback": p}


func _fail(message: String) -> Error:
	_error = message
	return ERR_INVALID_DATA
