extends RefCounted
## Edits the text of a scene or resource file (.tscn, .tres) where it holds
## an Animation, so that a retime changes only what it retimes: in the
## Animation's section, the key times, Bezier handles and length that moved
## are rewritten in the form Godot's text saver writes (var_to_str), every
## token whose value stayed is kept as it was, and every other byte of the
## file stays. Functions return a DragimationOutcome whose value is the
## edited text.

# A property "name = " at the start of its line, spaces and tabs around the
# "=" as Godot's loader allows them (lines inside a quoted string are never
# looked at: _line_starts skips strings, escapes included, so a "[" or
# "name = " inside a multi-line string is neither).
const _PROPERTY_NAME: String = "^([A-Za-z0-9_/]+)[ \t]*=[ \t]*"
const _NAME_LETTERS: String = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_/"
const _HEADER_ID: String = r'\bid="([^"]*)"'
const _HEADER_TYPE: String = r'\btype="([^"]*)"'
# What the number edit answers when a track's key count changed: the track is
# then written whole.
const _COUNT_CHANGED: String = "the key count changed"


## Rewrites the section of the Animation with id section_id ("" for the
## file's own [resource]) to hold animation's key times, Bezier points and
## length, and its metadata whose name begins with "dragimation_".
static func retime_section(
	text: String, section_id: String, animation: Animation
) -> DragimationOutcome:
	var found: DragimationOutcome = section_edits(text, section_id, animation)
	if not found.is_ok():
		return found
	return DragimationOutcome.ok(apply_edits(text, found.value))


## retime_section() as its edits, each [start, end, new text] (character
## positions in text), in order and not overlapping.
static func section_edits(
	text: String, section_id: String, animation: Animation
) -> DragimationOutcome:
	var found: DragimationOutcome = _find_section(text, section_id)
	if not found.is_ok():
		return found
	var section: Dictionary = found.value
	var values: Dictionary = _properties(text, section)
	var edits: Array[Array] = []
	for track: int in animation.get_track_count():
		var name: String = "tracks/%d/keys" % track
		if not values.has(name):
			return DragimationOutcome.failed(
				ERR_PARSE_ERROR, "the text has no %s in %s" % [name, _label(section_id)]
			)
		var span: Vector2i = values[name]
		var problem: String = _edit_keys(text, span, animation.get(name), edits)
		if not problem.is_empty():
			return DragimationOutcome.failed(
				ERR_PARSE_ERROR, "%s of %s: %s" % [name, _label(section_id), problem]
			)
	_edit_length(text, section, values, animation.length, edits)
	for meta: StringName in animation.get_meta_list():
		if String(meta).begins_with("dragimation_"):
			_edit_property(
				text, section, values, "metadata/%s" % meta, animation.get_meta(meta), edits
			)
	# What is written new (a length or metadata line, keys written whole)
	# ends its lines as the section's header line does.
	var body: int = section.body
	if body >= 2 and text[body - 1] == "\n" and text[body - 2] == "\r":
		for edit: Array in edits:
			edit[2] = _crlf_lines(edit[2])
	edits.sort_custom(func(a: Array, b: Array) -> bool: return a[0] < b[0])
	return DragimationOutcome.ok(edits)


## The bytes of a text file whose every character is one byte (ASCII, as
## Godot writes a scene without names outside it) with edits
## (section_edits() of its text) made: the bytes assembled directly, without
## the text's four bytes a character twice over.
static func apply_to_bytes(bytes: PackedByteArray, edits: Array[Array]) -> PackedByteArray:
	var out: PackedByteArray = PackedByteArray()
	var at: int = 0
	for edit: Array in edits:
		out.append_array(bytes.slice(at, edit[0]))
		out.append_array((edit[2] as String).to_utf8_buffer())
		at = edit[1]
	out.append_array(bytes.slice(at))
	return out


## The section id of animation inside the file at path ("" when animation is
## that file's own resource), or null when it is stored in another file.
static func section_of(animation: Animation, path: String) -> Variant:
	var own: String = animation.resource_path
	if own == path:
		return ""
	if own.contains("::") and own.get_slice("::", 0) == path:
		return own.get_slice("::", 1)
	return null


# Value {"start", "body", "end"}: where the section is.
static func _find_section(text: String, section_id: String) -> DragimationOutcome:
	var id_re: RegEx = RegEx.create_from_string(_HEADER_ID)
	var type_re: RegEx = RegEx.create_from_string(_HEADER_TYPE)
	var starts: Array[int] = []
	for at: int in _line_starts(text, 0, text.length()):
		if at < text.length() and text[at] == "[":
			starts.append(at)
	for i: int in starts.size():
		var line_end: int = text.find("\n", starts[i])
		if line_end < 0:
			line_end = text.length()
		var header: String = text.substr(starts[i], line_end - starts[i])
		var is_it: bool = false
		if section_id.is_empty():
			is_it = header.begins_with("[resource]")
		elif header.begins_with("[sub_resource "):
			var id_match: RegExMatch = id_re.search(header)
			is_it = id_match != null and id_match.get_string(1) == section_id
		if not is_it:
			continue
		if not section_id.is_empty():
			var type_match: RegExMatch = type_re.search(header)
			if type_match == null or type_match.get_string(1) != "Animation":
				return DragimationOutcome.failed(
					ERR_PARSE_ERROR, "%s is not an Animation" % _label(section_id)
				)
		var end: int = starts[i + 1] if i + 1 < starts.size() else text.length()
		return DragimationOutcome.ok(
			{"start": starts[i], "body": mini(line_end + 1, end), "end": end}
		)
	return DragimationOutcome.failed(ERR_PARSE_ERROR, "the text has no %s" % _label(section_id))


# Property name -> Vector2i(value start, value end) in the section.
static func _properties(text: String, section: Dictionary) -> Dictionary:
	var names: RegEx = RegEx.create_from_string(_PROPERTY_NAME)
	# [line start, name, value start] of each property in order.
	var found: Array[Array] = []
	var lines: PackedInt64Array = _line_starts(text, section.body, section.end)
	for i: int in lines.size():
		var at: int = lines[i]
		var line_end: int = lines[i + 1] - 1 if i + 1 < lines.size() else section.end
		# A property's line starts with its name; most lines of a section
		# are inside a value and start otherwise.
		if at >= line_end or not _NAME_LETTERS.contains(text[at]):
			continue
		var m: RegExMatch = names.search(text.substr(at, line_end - at))
		if m != null:
			found.append([at, m.get_string(1), at + m.get_end()])
	var out: Dictionary = {}
	for i: int in found.size():
		var stop: int = found[i + 1][0] if i + 1 < found.size() else section.end
		out[found[i][1]] = Vector2i(found[i][2], _trim_end(text, stop))
	return out


# Where the lines between from and to start that are not inside a quoted
# string: from itself when it starts a line, and each place after a newline.
# A ";" outside a string starts a comment to the line's end, as Godot's
# loader reads it (a quote in it opens no string). Found with find() rather
# than one regular expression over the whole text (that took 50 ns a
# character, most of a retime of a long clip).
static func _line_starts(text: String, from: int, to: int) -> PackedInt64Array:
	var out: PackedInt64Array = PackedInt64Array()
	if from == 0 or (from <= text.length() and text[from - 1] == "\n"):
		out.append(from)
	var at: int = from
	var quote: int = -2
	var newline: int = -2
	var comment: int = -2
	while at < to:
		if quote != -1 and quote < at:
			quote = text.find('"', at)
		if newline != -1 and newline < at:
			newline = text.find("\n", at)
		if comment != -1 and comment < at:
			comment = text.find(";", at)
		if newline == -1 or newline >= to:
			break
		if comment != -1 and comment < newline and (quote == -1 or comment < quote):
			at = newline
			continue
		if quote == -1 or newline < quote:
			if newline + 1 < to:
				out.append(newline + 1)
			at = newline + 1
			continue
		at = _string_end(text, quote) + 1
		if at == 0:
			break
	return out


# Where the string opened by the quote at open is closed (a quote after an
# even number of backslashes), or -1 when it is not.
static func _string_end(text: String, open: int) -> int:
	var close: int = text.find('"', open + 1)
	while close != -1:
		var slashes: int = 0
		while text[close - 1 - slashes] == "\\":
			slashes += 1
		if slashes % 2 == 0:
			return close
		close = text.find('"', close + 1)
	return -1


# written with each line end outside its strings a CRLF (the line ends
# inside a string are its characters, kept): found by the scan that finds a
# section's lines.
static func _crlf_lines(written: String) -> String:
	var parts: PackedStringArray = []
	var at: int = 0
	# To one past the end, so a line end at the very end is found too.
	for start: int in _line_starts(written, 0, written.length() + 1):
		if start == 0 or (start >= 2 and written[start - 2] == "\r"):
			continue
		parts.append(written.substr(at, start - 1 - at))
		parts.append("\r\n")
		at = start
	parts.append(written.substr(at))
	return "".join(parts)


static func _trim_end(text: String, stop: int) -> int:
	while stop > 0 and text[stop - 1] in ["\n", "\r", " ", "\t"]:
		stop -= 1
	return stop


# Edits the numbers that moved; a track whose key count changed (acted
# in-betweens added, or removed by a reset) is written whole, as the saver
# writes it, when its keys are plain data.
static func _edit_keys(text: String, span: Vector2i, keys: Variant, edits: Array[Array]) -> String:
	var precise: Array[Array] = []
	var problem: String = _edit_key_numbers(text, span, keys, precise)
	if problem.is_empty():
		edits.append_array(precise)
		return ""
	if problem != _COUNT_CHANGED:
		return problem
	var written: String = var_to_str(keys)
	if written.contains("Object(") or written.contains("Resource("):
		return "its key count changed and its keys hold resources, which cannot be written here"
	edits.append([span.x, span.y, written])
	return ""


static func _edit_key_numbers(
	text: String, span: Vector2i, keys: Variant, edits: Array[Array]
) -> String:
	var old: String = text.substr(span.x, span.y - span.x)
	if keys is PackedFloat32Array:
		var numbers: Vector2i = _entry_numbers(old, "")
		if numbers.x < 0:
			return "not a PackedFloat32Array"
		return _edit_floats(
			span.x + numbers.x, old.substr(numbers.x, numbers.y - numbers.x), keys, edits
		)
	if not keys is Dictionary:
		return "keys of an unknown kind"
	for entry: Variant in keys:
		var value: Variant = keys[entry]
		if not value is PackedFloat32Array:
			continue
		var numbers: Vector2i = _entry_numbers(old, entry)
		if numbers.x < 0:
			return 'no "%s" entry' % entry
		var problem: String = _edit_floats(
			span.x + numbers.x, old.substr(numbers.x, numbers.y - numbers.x), value, edits
		)
		if problem == _COUNT_CHANGED:
			return problem
		if not problem.is_empty():
			return '"%s": %s' % [entry, problem]
	return ""


# Where the numbers of the "name": PackedFloat32Array(...) entry at a line
# start of a track's keys text are (name "": the text is that array alone),
# as Vector2i(start, end), or (-1, -1).
static func _entry_numbers(keys_text: String, name: String) -> Vector2i:
	var prefix: String = ('"%s": ' % name if not name.is_empty() else "") + "PackedFloat32Array("
	var at: int = 0
	if not keys_text.begins_with(prefix):
		at = -1 if name.is_empty() else keys_text.find("\n" + prefix)
		if at < 0:
			return Vector2i(-1, -1)
		at += 1
	var start: int = at + prefix.length()
	var close: int = keys_text.find(")", start)
	if close < 0 or (name.is_empty() and close != keys_text.length() - 1):
		return Vector2i(-1, -1)
	return Vector2i(start, close)


# Replaces only the tokens of "a, b, c" whose float32 value is not in values.
static func _edit_floats(
	at: int, inner: String, values: PackedFloat32Array, edits: Array[Array]
) -> String:
	var tokens: PackedStringArray = inner.split(",") if not inner.strip_edges().is_empty() else []
	if tokens.size() != values.size():
		return _COUNT_CHANGED
	# Godot's own parser reads the numbers as its loader does, in one call (a
	# clip of a million keys has a million of them); token by token only
	# where it does not read them as that many floats.
	var parsed: Variant = str_to_var("PackedFloat32Array(%s)" % inner)
	var old: PackedFloat32Array = PackedFloat32Array()
	if parsed is PackedFloat32Array and (parsed as PackedFloat32Array).size() == tokens.size():
		old = parsed
	else:
		old.resize(tokens.size())
		for i: int in tokens.size():
			old[i] = tokens[i].to_float()
	if old == values:
		return ""
	var fresh: String = var_to_str(values)
	var written: PackedStringArray = fresh.substr(19, fresh.length() - 20).split(", ")
	for i: int in tokens.size():
		if old[i] != values[i] or is_nan(values[i]):
			tokens[i] = (" " if i > 0 else "") + written[i]
	edits.append([at, at + inner.length(), ",".join(tokens)])
	return ""


static func _edit_length(
	text: String, section: Dictionary, values: Dictionary, length: float, edits: Array[Array]
) -> void:
	if values.has("length"):
		var span: Vector2i = values.length
		# Animation keeps its length as a 32-bit float.
		var old: float = text.substr(span.x, span.y - span.x).to_float()
		if PackedFloat32Array([old])[0] != PackedFloat32Array([length])[0]:
			edits.append([span.x, span.y, var_to_str(length)])
	elif length != 1.0:
		# 1.0 is the default, which the saver leaves out; it writes length
		# right after resource_name.
		var at: int = section.body
		if values.has("resource_name"):
			at = text.find("\n", (values.resource_name as Vector2i).y) + 1
		edits.append([at, at, "length = %s\n" % var_to_str(length)])


static func _edit_property(
	text: String,
	section: Dictionary,
	values: Dictionary,
	name: String,
	value: Variant,
	edits: Array[Array]
) -> void:
	var written: String = var_to_str(value)
	if values.has(name):
		var span: Vector2i = values[name]
		if text.substr(span.x, span.y - span.x) != written:
			edits.append([span.x, span.y, written])
		return
	var at: int = _trim_end(text, section.end)
	if at < section.body:
		at = section.body
		edits.append([at, at, "%s = %s\n" % [name, written]])
	else:
		edits.append([at, at, "\n%s = %s" % [name, written]])


## text with edits (section_edits() of it) made.
static func apply_edits(text: String, edits: Array[Array]) -> String:
	if edits.is_empty():
		return text
	var parts: PackedStringArray = []
	var at: int = 0
	for edit: Array in edits:
		parts.append(text.substr(at, edit[0] - at))
		parts.append(edit[2])
		at = edit[1]
	parts.append(text.substr(at))
	return "".join(parts)


static func _label(section_id: String) -> String:
	return "[resource]" if section_id.is_empty() else 'the Animation id="%s"' % section_id
