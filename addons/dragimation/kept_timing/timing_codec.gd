extends RefCounted
## The kept timing as the plain data stored in an animation's metadata, and
## back, with a strict check of that data: a record edited by hand or damaged
## is refused with what is wrong, never half read.
##
## Format 6 (written): {"format": "dragimation-timing", "version": 6,
## "original_length", "tracks": [{"path", "type", "keys", "timing"}],
## "key_sets": [{"count", "bytes", "check", "data"}], "timings": [{"count",
## "check", "data"}], "passes": [{"technique", "scope", "settings"}]}. A
## track's "keys" names the entry of "key_sets" that holds its original key
## times, its key times now, its added keys and a bezier track's handle
## times, coded exactly by key_set_code.gd (tracks keyed alike share one).
## A timing is coded exactly (every time read back bit for
## bit) by DragimationTimeMap.pack_coded: its source times, then its
## playback times, arithmetic coded with adaptive probabilities (each time's
## kind: on the grid of TimeMapOps.QUANTUM or one of four each ten times
## finer, repeated, or raw; then its difference from the time before); in
## base64 ("data"), with its count of tuples and the first 16 hex digits of
## the SHA-256 of "data" ("check"). Format 5 (the same timings; each
## track's entry {"path", "type", "original", "now", "added", "timing"} (+
## "in_x", "out_x" on a bezier track) holding its arrays itself, the times a
## reset must give back exactly as their IEEE-754 bits, PackedInt64Array:
## Godot's text resources do not read most doubles back bit for bit), format
## 4 (format 5 with its timings' entries with "bytes":
## each time as a varint of (zigzag difference from the time before, in the
## units of its grid) * 4 + its grid (0, 1, 2: multiples of 1e-5, 1e-7,
## 1e-9 s), 7 for the time before repeated, or 3 followed by the time's 8
## bytes; that stream "bytes" long, deflated), format 3 (format 4 with
## grids of 1e-7, 1e-9, 1e-11 s), format 2 (each timing as {"source",
## "playback"}, PackedFloat64Arrays) and format 1 (every pass's own map, one
## composed map for all tracks) are still read: in format 1 each track's
## timing is rebuilt from the passes whose scope named it.

const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const TimingData := preload("res://addons/dragimation/kept_timing/timing_data.gd")
const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const PassRecord := preload("res://addons/dragimation/kept_timing/pass_record.gd")
const KeySetCode := preload("res://addons/dragimation/kept_timing/key_set_code.gd")
const DeflatedEntry := preload("res://addons/dragimation/kept_timing/deflated_entry.gd")
## The "format" entry of the stored data.
const FORMAT: String = "dragimation-timing"
## The version written.
const VERSION: int = 6
## The coarsest grid (s) of format 3's packed timings (format 4's and 5's is
## TimeMapOps.QUANTUM, what the simplified map is rounded to).
const FORMAT_3_GRID: float = 1e-7
## The largest finite 32-bit float: lengths and key times are stored as such.
const FLOAT32_MAX: float = 3.4028234663852886e38
## The most bytes one packed time takes (a varint of up to 9 bytes, or the
## raw code and 8 bytes).
const MOST_BYTES: int = 9
## What every refusal starts with.
const NOT_VALID: String = "the recorded timing is not valid"


## record as plain data (format VERSION).
static func encode(record: TimingData) -> Dictionary:
	var track_data: Array = []
	var key_sets: Array = []
	var set_of: Dictionary = {}
	for track: TimedTrack in record.tracks:
		# Tracks keyed at the same times (most rigs key every bone on the
		# same frames) share one coded entry: found by the arrays themselves
		# before any is coded.
		var arrays: Array = [track.original, track.now, track.added, track.in_x, track.out_x]
		arrays.append(track.type == Animation.TYPE_BEZIER)
		if not set_of.has(arrays):
			set_of[arrays] = key_sets.size()
			key_sets.append(KeySetCode.encode(track))
		track_data.append(
			{"path": track.path, "type": track.type, "keys": set_of[arrays], "timing": track.timing}
		)
	var timing_data: Array = []
	for map: DragimationTimeMap in record.timings:
		timing_data.append(_pack(map))
	var pass_data: Array = []
	for entry: PassRecord in record.passes:
		(
			pass_data
			. append(
				{
					"technique": entry.technique,
					"scope": entry.scope.duplicate(),
					"settings": entry.settings.duplicate(true),
				}
			)
		)
	return {
		"format": FORMAT,
		"version": VERSION,
		"original_length": record.original_length,
		"tracks": track_data,
		"key_sets": key_sets,
		"timings": timing_data,
		"passes": pass_data,
	}


## The record data holds (format 6, or 5, 4, 3, 2 or 1 read into its form), read into
## record (an empty one): the outcome's value is record; anything that does
## not pass the check is refused (ERR_INVALID_DATA) saying what is wrong.
static func decode(data: Variant, record: TimingData) -> DragimationOutcome:
	var problem: String = _check_head(data)
	if problem.is_empty():
		record.original_length = data.original_length
		problem = _read_passes(data.passes, record)
		if problem.is_empty():
			if data.version == 1:
				problem = _read_v1(data, record)
			else:
				problem = _read_v2(data, record)
		if problem.is_empty():
			return DragimationOutcome.ok(record)
	return DragimationOutcome.failed(ERR_INVALID_DATA, "%s: %s" % [NOT_VALID, problem])


## A time-map file's data for source and playback.
static func map_data(source: Variant, playback: Variant) -> Dictionary:
	return {"format": "dragimation-time-map", "version": 1, "source": source, "playback": playback}


static func _check_head(data: Variant) -> String:
	if typeof(data) != TYPE_DICTIONARY:
		return "it is not a Dictionary"
	if not _is_text(data.get("format"), FORMAT):
		return "its format is not '%s'" % FORMAT
	if typeof(data.get("version")) != TYPE_INT or not data.version in [1, 2, 3, 4, 5, VERSION]:
		return "its version is not 1, 2, 3, 4, 5 or %d" % VERSION
	var length: Variant = data.get("original_length")
	if (
		typeof(length) != TYPE_FLOAT
		or not is_finite(length)
		or length <= 0.0
		or length > FLOAT32_MAX
	):
		return "original_length is not a positive number within a 32-bit float"
	if typeof(data.get("tracks")) != TYPE_ARRAY or typeof(data.get("passes")) != TYPE_ARRAY:
		return "tracks and passes must be Arrays"
	if (data.passes as Array).is_empty():
		return "it lists no timing"
	return ""


static func _read_passes(passes: Array, record: TimingData) -> String:
	for i: int in passes.size():
		var entry: Variant = passes[i]
		if (
			typeof(entry) != TYPE_DICTIONARY
			or typeof(entry.get("technique")) != TYPE_STRING
			or typeof(entry.get("scope")) != TYPE_PACKED_STRING_ARRAY
			or typeof(entry.get("settings")) != TYPE_DICTIONARY
		):
			return "timing %d lacks technique, scope or settings" % i
		var summary: PassRecord = PassRecord.new()
		summary.technique = entry.technique
		summary.scope = (entry.scope as PackedStringArray).duplicate()
		summary.settings = (entry.settings as Dictionary).duplicate(true)
		record.passes.append(summary)
	return ""


static func _read_v2(data: Dictionary, record: TimingData) -> String:
	if typeof(data.get("timings")) != TYPE_ARRAY:
		return "timings must be an Array"
	for i: int in (data.timings as Array).size():
		var entry: Variant = data.timings[i]
		if typeof(entry) != TYPE_DICTIONARY:
			return "timing map %d is not a Dictionary" % i
		var read: Variant
		if data.version >= 5:
			read = _decode(entry)
		elif data.version >= 3:
			read = _unpack(entry, FORMAT_3_GRID if data.version == 3 else TimeMapOps.QUANTUM)
		else:
			read = _map(entry.get("source"), entry.get("playback"))
		if read is String:
			return "timing map %d: %s" % [i, read]
		record.timings.append(read)
	if data.version == VERSION:
		return _read_key_sets(data, record)
	for t: int in (data.tracks as Array).size():
		var read: Variant = _track(data.tracks[t], "added", record.timings.size())
		if read is String:
			return "track %d: %s" % [t, read]
		record.tracks.append(read)
	return ""


# Format 6's tracks: each key set decoded and checked once, each track's
# entry naming one.
static func _read_key_sets(data: Dictionary, record: TimingData) -> String:
	if typeof(data.get("key_sets")) != TYPE_ARRAY:
		return "key_sets must be an Array"
	var sets: Array[TimedTrack] = []
	for i: int in (data.key_sets as Array).size():
		var arrays: Variant = KeySetCode.decode(data.key_sets[i])
		if arrays is String:
			return "key set %d: %s" % [i, arrays]
		var keys: TimedTrack = TimedTrack.new()
		keys.type = Animation.TYPE_BEZIER if arrays.handles else Animation.TYPE_VALUE
		var wrong: String = _read_keys(arrays, keys, "added")
		if not wrong.is_empty():
			return "key set %d: %s" % [i, wrong]
		sets.append(keys)
	for t: int in (data.tracks as Array).size():
		var entry: Variant = data.tracks[t]
		var out: Variant = _track_head(entry)
		if out is String:
			return "track %d: %s" % [t, out]
		var k: Variant = entry.get("keys")
		if typeof(k) != TYPE_INT or k < 0 or k >= sets.size():
			return "track %d: keys is not the index of one of its %d key sets" % [t, sets.size()]
		var keys: TimedTrack = sets[k]
		if (keys.type == Animation.TYPE_BEZIER) != (out.type == Animation.TYPE_BEZIER):
			return "track %d: its key set's handle times do not fit its type" % t
		# The arrays are shared, not copied: a packed array held by two
		# objects is one array (a write through one is seen by the other),
		# so nothing changes a read track's arrays in place (with_pass
		# changes a copy of each track).
		out.original = keys.original
		out.in_x = keys.in_x
		out.out_x = keys.out_x
		out.now = keys.now
		out.added = keys.added
		var wrong: String = _read_timing(entry, out, record.timings.size())
		if not wrong.is_empty():
			return "track %d: %s" % [t, wrong]
		record.tracks.append(out)
	return ""


# Format 1: the composed map was one for all tracks, and each pass kept its
# own map and the paths it retimed; a track's timing is the composition of
# the maps of the passes that named its path.
static func _read_v1(data: Dictionary, record: TimingData) -> String:
	var maps: Array[DragimationTimeMap] = []
	for i: int in (data.passes as Array).size():
		var read: Variant = _map(data.passes[i].get("source"), data.passes[i].get("playback"))
		if read is String:
			return "timing %d's map: %s" % [i, read]
		maps.append(read)
	var composed: Variant = _map(data.get("source"), data.get("playback"))
	if composed is String:
		return "its composed map: %s" % composed
	var histories: Dictionary = {}
	for t: int in (data.tracks as Array).size():
		var read: Variant = _track(data.tracks[t], "inbetween", -1)
		if read is String:
			return "track %d: %s" % [t, read]
		var track: TimedTrack = read
		var history: PackedInt32Array = PackedInt32Array()
		for i: int in record.passes.size():
			if track.path in record.passes[i].scope:
				history.append(i)
		var key: String = str(history)
		if not histories.has(key):
			histories[key] = _history_map(maps, history)
		var made: Variant = histories[key]
		if made is String:
			return "track %d's timing: %s" % [t, made]
		if made != null:
			if not record.timings.has(made):
				record.timings.append(made)
			track.timing = record.timings.find(made)
		record.tracks.append(track)
	return ""


# The maps of history (pass indices) composed and simplified, null when
# there are none, or why they do not compose.
static func _history_map(maps: Array[DragimationTimeMap], history: PackedInt32Array) -> Variant:
	if history.is_empty():
		return null
	var map: DragimationTimeMap = maps[history[0]]
	for i: int in range(1, history.size()):
		var next: DragimationOutcome = TimeMapOps.compose(map, maps[history[i]])
		if not next.is_ok():
			return next.message
		map = next.value
	var simple: DragimationOutcome = TimeMapOps.simplify(map, TimingData.TOLERANCE)
	return simple.value if simple.is_ok() else simple.message


# A finalized map of source and playback, or why they are not one.
static func _map(source: Variant, playback: Variant) -> Variant:
	for value: Variant in [source, playback]:
		if typeof(value) != TYPE_PACKED_FLOAT64_ARRAY:
			return "source and playback must be PackedFloat64Arrays"
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if map.from_dictionary(map_data(source, playback)) != OK:
		return map.get_error_message()
	return map


# The entry of one track (mask_key: the key of the added-keys mask, "added",
# or "inbetween" in format 1; timings: how many timings an entry may name,
# -1 in format 1, whose entries name none), or why it is not valid.
static func _track(entry: Variant, mask_key: String, timings: int) -> Variant:
	var out: Variant = _track_head(entry)
	if out is String:
		return out
	var wrong: String = _read_keys(entry, out, mask_key)
	if wrong.is_empty() and timings >= 0:
		wrong = _read_timing(entry, out, timings)
	return out if wrong.is_empty() else wrong


# A track with the path and type of entry, or why entry has none.
static func _track_head(entry: Variant) -> Variant:
	if typeof(entry) != TYPE_DICTIONARY:
		return "not a Dictionary"
	if typeof(entry.get("path")) != TYPE_STRING or typeof(entry.get("type")) != TYPE_INT:
		return "path or type missing"
	if entry.type < Animation.TYPE_VALUE or entry.type > Animation.TYPE_ANIMATION:
		return "type %d is not a track type" % entry.type
	var out: TimedTrack = TimedTrack.new()
	out.path = entry.path
	out.type = entry.type
	return out


# Reads the key arrays of entry (format 5's form) into out (whose type says
# whether handle times are in it), or says why they are not valid.
static func _read_keys(entry: Dictionary, out: TimedTrack, mask_key: String) -> String:
	var bits: Array[String] = ["original"]
	if out.type == Animation.TYPE_BEZIER:
		bits.append_array(["in_x", "out_x"])
	for key: String in bits:
		if typeof(entry.get(key)) != TYPE_PACKED_INT64_ARRAY:
			return "%s is not a PackedInt64Array (of the times' bits)" % key
		var times: PackedFloat64Array = (
			(entry[key] as PackedInt64Array).to_byte_array().to_float64_array()
		)
		var wrong: String = _not_times(times, key == "original")
		if not wrong.is_empty():
			return "%s %s" % [key, wrong]
		out.set(key, times)
	var count: int = out.original.size()
	for key: String in bits:
		if (out.get(key) as PackedFloat64Array).size() != count:
			return "%s has %d times, original %d" % [key, out.get(key).size(), count]
	if typeof(entry.get("now")) != TYPE_PACKED_FLOAT64_ARRAY:
		return "now is not a PackedFloat64Array"
	out.now = (entry.now as PackedFloat64Array).duplicate()
	var wrong_now: String = _not_times(out.now, true)
	if not wrong_now.is_empty():
		return "now " + wrong_now
	var mask: Variant = entry.get(mask_key)
	if (
		typeof(mask) != TYPE_PACKED_INT32_ARRAY
		or (mask as PackedInt32Array).size() != out.now.size()
	):
		return "%s is not a PackedInt32Array as long as now" % mask_key
	if (
		(mask as PackedInt32Array).count(0) != count
		or (mask as PackedInt32Array).count(1) + count != out.now.size()
	):
		return "%s marks other than the keys added to the original ones" % mask_key
	out.added = (mask as PackedInt32Array).duplicate()
	return ""


# Reads which timing entry plays through into out, or says why it is not
# -1 or the index of one of timings.
static func _read_timing(entry: Dictionary, out: TimedTrack, timings: int) -> String:
	if typeof(entry.get("timing")) != TYPE_INT or entry.timing < -1 or entry.timing >= timings:
		return "timing is not -1 or the index of one of its %d timings" % timings
	out.timing = entry.timing
	return ""


# Why times (key times when ordered, else handle offsets) are not valid, or
# "": every one finite with room in a 32-bit float, key times strictly
# increasing (a track never holds two keys at one time).
static func _not_times(times: PackedFloat64Array, ordered: bool) -> String:
	for i: int in times.size():
		if not is_finite(times[i]) or absf(times[i]) > FLOAT32_MAX:
			return "holds a number that is not finite within a 32-bit float"
		if ordered and i > 0 and not times[i] > times[i - 1]:
			return "is not strictly increasing (at %d: %s after %s)" % [i, times[i], times[i - 1]]
	return ""


# map coded (the timing entry of formats 5 and 6; DragimationTimeMap.pack_coded writes
# the stream).
static func _pack(map: DragimationTimeMap) -> Dictionary:
	var data: String = map.pack_coded(TimeMapOps.QUANTUM)
	return {"count": map.size(), "check": DeflatedEntry.check_of(data), "data": data}


# The finalized map a coded timing entry (formats 5 and 6) holds, or why it is not
# one.
static func _decode(entry: Dictionary) -> Variant:
	var count: Variant = entry.get("count")
	var data: Variant = entry.get("data")
	if typeof(count) != TYPE_INT or typeof(data) != TYPE_STRING:
		return "count must be an integer and data a String"
	if not DeflatedEntry.checks(entry, data):
		return DeflatedEntry.NOT_CHECKED
	if not DeflatedEntry.is_base64(data):
		return "data is not base64"
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if map.unpack_coded(data, count, TimeMapOps.QUANTUM) != OK:
		return map.get_error_message()
	return _map(map.get_source(), map.get_playback())


# The finalized map a packed timing entry of format 4 or 3 holds (its grids
# from grid, in seconds, on), or why it is not one.
static func _unpack(entry: Dictionary, grid: float) -> Variant:
	var stream: Variant = DeflatedEntry.inflate(entry, _room_for_tuples)
	if stream is String:
		return stream
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if map.unpack(Marshalls.raw_to_base64(stream), entry.count, grid) != OK:
		return map.get_error_message()
	return _map(map.get_source(), map.get_playback())


# The most bytes count packed tuples take, or why size bytes cannot hold
# them.
static func _room_for_tuples(count: int, size: int) -> Variant:
	var most: int = 2 * count * MOST_BYTES
	if count < 1 or size < 2 * count or size > most:
		return "%d bytes cannot hold %d tuples" % [size, count]
	return most


# Whether value is the String text: a value of another type (a record
# edited by hand) is not, where != between the two would be a script error.
static func _is_text(value: Variant, text: String) -> bool:
	return typeof(value) == TYPE_STRING and value == text
