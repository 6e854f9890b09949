extends RefCounted
## Reads a time map file ({"format": "dragimation-time-map", "version": 1,
## "source": [...], "playback": [...]}) into a DragimationTimeMap. A file
## whose two lists are plain JSON numbers is read without holding the whole
## file as text (four bytes a character) beside all its numbers as Variants:
## JSON reads the lists a piece at a time, and the rest of the file with the
## lists left empty. Any other file goes through JSON.parse whole,
## so what is read, what is refused and how is the same either way.

## The list keys read a piece at a time.
const LISTS: PackedStringArray = ["source", "playback"]
## About this many bytes of a list are read at a time.
const PIECE_BYTES: int = 1 << 20
const QUOTE: int = 34
const BACKSLASH: int = 92
const COMMA: int = 44
const OPEN: int = 91
const CLOSE: int = 93
# Letters of the values a list may hold other than numbers (true, false,
# null), and the start of an object.
const NOT_NUMBERS: PackedByteArray = [116, 102, 110, 123]


## The map the file at path holds: the outcome's value is the map.
static func read(path: String) -> DragimationOutcome:
	if not FileAccess.file_exists(path):
		return DragimationOutcome.failed(
			ERR_FILE_NOT_FOUND, "time map file %s does not exist" % path
		)
	var bytes: PackedByteArray = FileAccess.get_file_as_bytes(path)
	var data: Variant = data_of(bytes)
	if data == null:
		var json: JSON = JSON.new()
		var parsed: Error = json.parse(bytes.get_string_from_utf8())
		if parsed != OK:
			return DragimationOutcome.failed(
				parsed,
				(
					"time map %s is not valid JSON (line %d: %s)"
					% [path, json.get_error_line(), json.get_error_message()]
				)
			)
		data = json.data
	if typeof(data) != TYPE_DICTIONARY:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "time map %s is not a JSON object" % path
		)
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var err: Error = map.from_dictionary(data)
	if err != OK:
		return DragimationOutcome.failed(err, map.get_error_message()).with_context(
			"time map %s" % path
		)
	return DragimationOutcome.ok(map)


## What JSON.parse gives for bytes, its lists as PackedFloat64Arrays, when
## its "source" and "playback" lists are plain JSON numbers (each key once,
## no string inside them) and the rest is valid JSON; null for any other
## bytes (they are for JSON.parse whole).
static func data_of(bytes: PackedByteArray) -> Variant:
	var strings: Array[Vector2i] = _strings(bytes)
	if strings.is_empty():
		return null
	var spans: Dictionary = {}
	for span: Vector2i in strings:
		var name: String = bytes.slice(span.x + 1, span.y).get_string_from_utf8()
		if name in LISTS:
			if spans.has(name):
				return null
			var list: Vector2i = _list_after(bytes, span.y + 1, strings)
			if list.x < 0:
				return null
			spans[name] = list
	if spans.size() != LISTS.size():
		return null
	var lists: Dictionary = {}
	var skeleton: PackedByteArray = PackedByteArray()
	var at: int = 0
	var ordered: Array = spans.keys()
	ordered.sort_custom(func(a: String, b: String) -> bool: return spans[a].x < spans[b].x)
	for name: String in ordered:
		var list: Vector2i = spans[name]
		var numbers: Variant = _numbers(bytes, list.x + 1, list.y)
		if numbers == null:
			return null
		lists[name] = numbers
		skeleton.append_array(bytes.slice(at, list.x + 1))
		at = list.y
	skeleton.append_array(bytes.slice(at))
	var json: JSON = JSON.new()
	if json.parse(skeleton.get_string_from_utf8()) != OK or typeof(json.data) != TYPE_DICTIONARY:
		return null
	var data: Dictionary = json.data
	for name: String in LISTS:
		if data.get(name) != []:
			return null
		data[name] = lists[name]
	return data


# The spans of bytes' JSON strings (Vector2i(opening quote, closing quote)),
# or none when a string does not end.
static func _strings(bytes: PackedByteArray) -> Array[Vector2i]:
	var out: Array[Vector2i] = []
	var at: int = bytes.find(QUOTE)
	while at >= 0:
		var end: int = bytes.find(QUOTE, at + 1)
		while end > 0 and _escaped(bytes, end):
			end = bytes.find(QUOTE, end + 1)
		if end < 0:
			return []
		out.append(Vector2i(at, end))
		at = bytes.find(QUOTE, end + 1)
	return out


# Whether the quote at bytes[at] is escaped (an odd run of backslashes
# before it).
static func _escaped(bytes: PackedByteArray, at: int) -> bool:
	var run: int = 0
	while at - run - 1 >= 0 and bytes[at - run - 1] == BACKSLASH:
		run += 1
	return run % 2 == 1


# The list right after a key's closing quote (from: the byte after it):
# Vector2i(its "[", its "]") when only whitespace and ":" come before it and
# it holds no list and no string; (-1, -1) otherwise.
static func _list_after(bytes: PackedByteArray, from: int, strings: Array[Vector2i]) -> Vector2i:
	var none: Vector2i = Vector2i(-1, -1)
	var open: int = bytes.find(OPEN, from)
	if open < 0:
		return none
	var between: String = bytes.slice(from, open).get_string_from_ascii()
	if between.strip_edges() != ":":
		return none
	var close: int = bytes.find(CLOSE, open + 1)
	var inner: int = bytes.find(OPEN, open + 1)
	if close < 0 or (inner >= 0 and inner < close):
		return none
	for span: Vector2i in strings:
		if span.x > open and span.x < close:
			return none
	return Vector2i(open, close)


# The numbers of bytes[from, to) (a list's inside, holding no string and no
# list), each piece read by JSON itself; null when they are anything but
# numbers or do not parse.
static func _numbers(bytes: PackedByteArray, from: int, to: int) -> Variant:
	for letter: int in NOT_NUMBERS:
		var found: int = bytes.find(letter, from)
		if found >= 0 and found < to:
			return null
	var out: PackedFloat64Array = PackedFloat64Array()
	var json: JSON = JSON.new()
	var at: int = from
	while at < to:
		var end: int = bytes.find(COMMA, mini(at + PIECE_BYTES, to))
		if end < 0 or end > to:
			end = to
		var text: String = bytes.slice(at, end).get_string_from_ascii()
		if json.parse("[%s]" % text) != OK:
			return null
		# Pieces joined at a comma are one list only when each but the last
		# holds a number and does not end in a comma (JSON allows one
		# trailing comma, not two commas in a row).
		if end < to and ((json.data as Array).is_empty() or text.strip_edges().ends_with(",")):
			return null
		out.append_array(PackedFloat64Array(json.data))
		at = end + 1
	return out
