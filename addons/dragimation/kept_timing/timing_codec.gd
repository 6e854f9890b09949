extends RefCounted
## The kept timing as the plain data stored in an animation's metadata, and
## back, with a strict check of that data: a record edited by hand or damaged
## is refused with what is wrong, never half read.
##
## Format 4 (written): {"format": "dragimation-timing", "version": 4,
## "original_length", "tracks": [{"path", "type", "original", "now",
## "added", "timing"} (+ "in_x", "out_x" on a bezier track)], "timings":
## [{"count", "bytes", "check", "data"}], "passes": [{"technique", "scope",
## "settings"}]}. Times a reset must give back exactly (original key times,
## bezier handle times) are stored as their IEEE-754 bit patterns
## (PackedInt64Array): Godot's text resources do not read most doubles back
## bit for bit. A timing is packed, exactly (every time read back bit for
## bit): its count of tuples; then its source times and its playback times,
## each as a varint of (zigzag difference from the time before, in the units
## of its grid) * 4 + its grid (0, 1, 2: multiples of 1e-5, 1e-7, 1e-9 s,
## as the simplified map rounds them), 7 for the time before repeated (a
## hold's), or 3 followed by the time's 8 bytes;
## that stream ("bytes" long) deflated, in base64 ("data"), with the first
## 16 hex digits of the SHA-256 of "data" ("check"). Format 3 (the same with
## grids of 1e-7, 1e-9, 1e-11 s), format 2 (each timing
## as {"source", "playback"}, PackedFloat64Arrays) and format 1 (every
## pass's own map, one composed map for all tracks) are still read: in
## format 1 each track's timing is rebuilt from the passes whose scope named
## it.

const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const TimingData := preload("res://addons/dragimation/kept_timing/timing_data.gd")
const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const PassRecord := preload("res://addons/dragimation/kept_timing/pass_record.gd")
## The "format" entry of the stored data.
const FORMAT: String = "dragimation-timing"
## The version written.
const VERSION: int = 4
## The coarsest grid (s) of format 3's packed timings (format 4's is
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
	for track: TimedTrack in record.tracks:
		var entry: Dictionary = {
			"path": track.path,
			"type": track.type,
			"original": _bits(track.original),
			"now": track.now.duplicate(),
			"added": track.added.duplicate(),
			"timing": track.timing,
		}
		if track.type == Animation.TYPE_BEZIER:
			entry["in_x"] = _bits(track.in_x)
			entry["out_x"] = _bits(track.out_x)
		track_data.append(entry)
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
		"timings": timing_data,
		"passes": pass_data,
	}


## The record data holds (format 4, or 3, 2 or 1 read into its form), read into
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
	if data.get("format") != FORMAT:
		return "its format is not '%s'" % FORMAT
	if typeof(data.get("version")) != TYPE_INT or not data.version in [1, 2, 3, VERSION]:
		return "its version is not 1, 2, 3 or %d" % VERSION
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
		var read: Variant = (
			_unpack(entry, FORMAT_3_GRID if data.version == 3 else TimeMapOps.QUANTUM)
			if data.version >= 3
			else _map(entry.get("source"), entry.get("playback"))
		)
		if read is String:
			return "timing map %d: %s" % [i, read]
		record.timings.append(read)
	for t: int in (data.tracks as Array).size():
		var read: Variant = _track(data.tracks[t], "added", record.timings.size())
		if read is String:
			return "track %d: %s" % [t, read]
		record.tracks.append(read)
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
	if typeof(entry) != TYPE_DICTIONARY:
		return "not a Dictionary"
	if typeof(entry.get("path")) != TYPE_STRING or typeof(entry.get("type")) != TYPE_INT:
		return "path or type missing"
	if entry.type < Animation.TYPE_VALUE or entry.type > Animation.TYPE_ANIMATION:
		return "type %d is not a track type" % entry.type
	var out: TimedTrack = TimedTrack.new()
	out.path = entry.path
	out.type = entry.type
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
	if timings >= 0:
		if typeof(entry.get("timing")) != TYPE_INT or entry.timing < -1 or entry.timing >= timings:
			return "timing is not -1 or the index of one of its %d timings" % timings
		out.timing = entry.timing
	return out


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


# map packed (format 4's timing entry; DragimationTimeMap.pack writes the
# stream).
static func _pack(map: DragimationTimeMap) -> Dictionary:
	var stream: PackedByteArray = Marshalls.base64_to_raw(map.pack(TimeMapOps.QUANTUM))
	var data: String = Marshalls.raw_to_base64(stream.compress(FileAccess.COMPRESSION_DEFLATE))
	return {
		"count": map.size(),
		"bytes": stream.size(),
		"check": data.sha256_text().left(16),
		"data": data,
	}


# The finalized map a packed timing entry holds (its grids from grid, in
# seconds, on), or why it is not one.
static func _unpack(entry: Dictionary, grid: float) -> Variant:
	var count: Variant = entry.get("count")
	var size: Variant = entry.get("bytes")
	var data: Variant = entry.get("data")
	if typeof(count) != TYPE_INT or typeof(size) != TYPE_INT or typeof(data) != TYPE_STRING:
		return "count and bytes must be integers and data a String"
	if entry.get("check") != (data as String).sha256_text().left(16):
		return "its data does not match its check (damaged or cut short)"
	if count < 1 or size < 2 * count or size > 2 * count * MOST_BYTES:
		return "%d bytes cannot hold %d tuples" % [size, count]
	if (data as String).length() % 4 != 0 or _base64_letters().search(data) == null:
		return "data is not base64"
	var packed: PackedByteArray = Marshalls.base64_to_raw(data)
	if packed.is_empty() or Marshalls.raw_to_base64(packed) != data:
		return "data is not base64"
	var stream: PackedByteArray = packed.decompress(size, FileAccess.COMPRESSION_DEFLATE)
	if stream.size() != size:
		return "data does not inflate to %d bytes" % size
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if map.unpack(Marshalls.raw_to_base64(stream), count, grid) != OK:
		return map.get_error_message()
	return _map(map.get_source(), map.get_playback())


static func _base64_letters() -> RegEx:
	return RegEx.create_from_string("^[A-Za-z0-9+/]*={0,2}$")


static func _bits(times: PackedFloat64Array) -> PackedInt64Array:
	return times.to_byte_array().to_int64_array()
