extends RefCounted
## Tells whether two animations hold the same tracks and keys, to check that
## what was written loads back as the retime made it.


## Ok when got matches expected track for track and key for key (times,
## values, transitions, Bezier handles), in length and in the add-on's
## metadata (names beginning with "dragimation_"); else refused
## (ERR_INVALID_DATA) with the first difference. Key times and float values
## are compared as the 32-bit floats that the file formats store them in.
static func compare(expected: Animation, got: Animation) -> DragimationOutcome:
	var difference: String = _difference(expected, got)
	if difference.is_empty():
		return DragimationOutcome.ok()
	return DragimationOutcome.failed(ERR_INVALID_DATA, difference)


# "" or the first difference of b from a.
static func _difference(a: Animation, b: Animation) -> String:
	if a == null or b == null:
		return "the animation is missing"
	if a.length != b.length:
		return "length %s, expected %s" % [b.length, a.length]
	if a.get_track_count() != b.get_track_count():
		return "%d tracks, expected %d" % [b.get_track_count(), a.get_track_count()]
	# The add-on's own metadata (the kept timing, the checked tracks) is
	# written with the keys and must load back as written too.
	for meta: StringName in _own_meta(a, b):
		if a.has_meta(meta) != b.has_meta(meta):
			return "its %s is %s" % [meta, "missing" if a.has_meta(meta) else "not expected"]
		if not _same(a.get_meta(meta), b.get_meta(meta)):
			return "its %s is not what was written" % meta
	for t: int in a.get_track_count():
		var where: String = "track %d (%s)" % [t, a.track_get_path(t)]
		if a.track_get_type(t) != b.track_get_type(t) or a.track_get_path(t) != b.track_get_path(t):
			return "%s is another track" % where
		var count: int = a.track_get_key_count(t)
		if count != b.track_get_key_count(t):
			return "%s has %d keys, expected %d" % [where, b.track_get_key_count(t), count]
		# The keys as plain data hold times as 32-bit floats, as the files do:
		# when they are equal the keys are (key by key only where they are
		# not, to say the first difference or to allow what _same allows).
		var keys: String = "tracks/%d/keys" % t
		if a.get(keys) == b.get(keys):
			continue
		for k: int in count:
			if _f32(a.track_get_key_time(t, k)) != _f32(b.track_get_key_time(t, k)):
				return (
					"%s key %d at %s s, expected %s s"
					% [where, k, b.track_get_key_time(t, k), a.track_get_key_time(t, k)]
				)
			if a.track_get_key_transition(t, k) != b.track_get_key_transition(t, k):
				return "%s key %d has another transition" % [where, k]
			if not _same(a.track_get_key_value(t, k), b.track_get_key_value(t, k)):
				return "%s key %d has another value" % [where, k]
	return ""


# The names of a's and b's metadata that belong to the add-on.
static func _own_meta(a: Animation, b: Animation) -> Array[StringName]:
	var out: Array[StringName] = []
	for meta: StringName in a.get_meta_list() + b.get_meta_list():
		if String(meta).begins_with("dragimation_") and not out.has(meta):
			out.append(meta)
	return out


# Values loaded twice hold different objects for one resource: compare those
# by where they come from.
static func _same(x: Variant, y: Variant) -> bool:
	if typeof(x) != typeof(y):
		return false
	if x is Object:
		return x == y or (x is Resource and y is Resource and _same_resource(x, y))
	if x is Dictionary:
		if (x as Dictionary).size() != (y as Dictionary).size():
			return false
		for key: Variant in x:
			if not (y as Dictionary).has(key) or not _same(x[key], y[key]):
				return false
		return true
	if x is Array:
		if (x as Array).size() != (y as Array).size():
			return false
		for i: int in (x as Array).size():
			if not _same(x[i], y[i]):
				return false
		return true
	if typeof(x) == TYPE_FLOAT:
		return _f32(x) == _f32(y) or (is_nan(x) and is_nan(y))
	return x == y


# One file's resource, or the same built-in one (same id) of two files.
static func _same_resource(x: Resource, y: Resource) -> bool:
	if not x.resource_path.contains("::") or not y.resource_path.contains("::"):
		return x.resource_path == y.resource_path and not x.resource_path.is_empty()
	return (
		x.get_class() == y.get_class()
		and x.resource_path.get_slice("::", 1) == y.resource_path.get_slice("::", 1)
	)


static func _f32(x: float) -> float:
	return PackedFloat32Array([x])[0]
