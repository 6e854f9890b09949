extends RefCounted
## Edits the text of a scene or resource file (.tscn, .tres) where it holds
## an Animation, so that a retime changes only what it retimes: in the
## Animation's section, the key times, Bezier handles and length that moved
## are rewritten in the form Godot's text saver writes (var_to_str), every
## token whose value stayed is kept as it was, and every other byte of the
## file stays. Functions return a DragimationOutcome whose value is the
## edited text.

# A quoted string (escapes included) or a section header at a line start:
# strings go first so a "[" inside a multi-line string is never a header.
const _HEADERS: String = r'(?m)"(?:[^"\\]|\\.)*"|^\['
# A property "name = " at a line start, strings skipped the same way.
const _PROPERTIES: String = r'(?m)"(?:[^"\\]|\\.)*"|^([A-Za-z0-9_/]+) = '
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
	return DragimationOutcome.ok(_apply(text, edits))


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
	var headers: RegEx = RegEx.create_from_string(_HEADERS)
	var id_re: RegEx = RegEx.create_from_string(_HEADER_ID)
	var type_re: RegEx = RegEx.create_from_string(_HEADER_TYPE)
	var starts: Array[int] = []
	for m: RegExMatch in headers.search_all(text):
		if m.get_string() == "[":
			starts.append(m.get_start())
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
	var re: RegEx = RegEx.create_from_string(_PROPERTIES)
	var found: Array[RegExMatch] = []
	for m: RegExMatch in re.search_all(text, section.body, section.end):
		if not m.get_string(1).is_empty():
			found.append(m)
	var out: Dictionary = {}
	for i: int in found.size():
		var stop: int = found[i + 1].get_start() if i + 1 < found.size() else section.end
		out[found[i].get_string(1)] = Vector2i(found[i].get_end(), _trim_end(text, stop))
	return out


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
		var m: RegExMatch = RegEx.create_from_string(r"^PackedFloat32Array\(([^)]*)\)$").search(old)
		if m == null:
			return "not a PackedFloat32Array"
		return _edit_floats(span.x + m.get_start(1), m.get_string(1), keys, edits)
	if not keys is Dictionary:
		return "keys of an unknown kind"
	for entry: Variant in keys:
		var value: Variant = keys[entry]
		if not value is PackedFloat32Array:
			continue
		var pattern: String = '(?m)^"%s": PackedFloat32Array\\(([^)]*)\\)' % entry
		var m: RegExMatch = RegEx.create_from_string(pattern).search(old)
		if m == null:
			return 'no "%s" entry' % entry
		var problem: String = _edit_floats(span.x + m.get_start(1), m.get_string(1), value, edits)
		if problem == _COUNT_CHANGED:
			return problem
		if not problem.is_empty():
			return '"%s": %s' % [entry, problem]
	return ""


# Replaces only the tokens of "a, b, c" whose float32 value is not in values.
static func _edit_floats(
	at: int, inner: String, values: PackedFloat32Array, edits: Array[Array]
) -> String:
	var tokens: PackedStringArray = inner.split(",") if not inner.strip_edges().is_empty() else []
	if tokens.size() != values.size():
		return _COUNT_CHANGED
	var old: PackedFloat32Array = PackedFloat32Array()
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


static func _apply(text: String, edits: Array[Array]) -> String:
	if edits.is_empty():
		return text
	edits.sort_custom(func(a: Array, b: Array) -> bool: return a[0] < b[0])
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
