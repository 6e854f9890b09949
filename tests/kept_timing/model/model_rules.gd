extends RefCounted
## The rules of the kept timing (docs/KEPT_TIMING.md), written a second time
## as brute force over the model's clip, sharing no code with the product:
## a timing over a scope, snap, Keep the loop length, acted in-betweens,
## held poses, beats moved and reset, Reset timing, a timing applied to
## another clip. Each returns {"error": Error, "clip": the clip after (a
## copy; the one given is left as it was), "note": what it says}.

const ModelClip := preload("res://tests/kept_timing/model/model_clip.gd")
const ModelMap := preload("res://tests/kept_timing/model/model_map.gd")
## Keys a timing pushes apart keep at least this gap (s), or the gap they had.
const GAP: float = 1e-4
## ... and this much times their time (Godot merges keys closer than 1e-5 t).
const RELATIVE_GAP: float = 1.05e-5
## Godot's shortest clip, and the largest 32-bit float.
const SHORTEST: float = 0.001
const FLOAT32_MAX: float = 3.4028234663852886e38
## How far the kept timing may be from the exact one after each timing.
const TOLERANCE: float = 1e-4


## A timing (map, in the clip's time as it plays now) over the options o:
## {"scope": PackedInt32Array, "snap": float, "keep_length": bool,
## "inbetweens": float or absent, "holds": PackedFloat64Array, "restart":
## bool, "technique": String}.
static func timing(clip: ModelClip, given: ModelMap, o: Dictionary) -> Dictionary:
	var c: ModelClip = clip.copy()
	if c.changed_by_hand() and not o.get("restart", false):
		return _refused(clip, ERR_INVALID_DATA)
	var fresh: bool = c.changed_by_hand() or not c.kept
	var map: ModelMap = given
	if o.get("keep_length", false):
		map = given.keep_length(c.length)
		if map == null:
			return _refused(clip, ERR_INVALID_DATA)
	var scope: PackedInt32Array = o.get("scope", PackedInt32Array())
	for t: int in scope:
		if t < 0 or t >= c.tracks.size():
			return _refused(clip, ERR_INVALID_PARAMETER)
	var in_scope: Array[bool] = []
	for t: int in c.tracks.size():
		in_scope.append(scope.is_empty() or t in scope)
	var snap: float = o.get("snap", 0.0)
	var length: float = c.length
	var end: float = map.playback_at(length)
	if snap > 0.0 and end != length:
		end = maxf(snap, roundf(end / snap) * snap)
	var moved: Array = []
	var left_out: bool = false
	for t: int in c.tracks.size():
		var track: ModelClip.ModelTrack = c.tracks[t]
		if not in_scope[t]:
			left_out = left_out or not track.keys.is_empty()
			moved.append(null)
			continue
		var old: PackedFloat64Array = track.times()
		for k: int in range(1, old.size()):
			if is_equal_approx(old[k - 1], old[k]):
				return _refused(clip, ERR_INVALID_DATA)
		var new: PackedFloat64Array = place(map, old, snap)
		if new.size() != old.size():
			return _refused(clip, ERR_INVALID_DATA)
		for k: int in old.size():
			if old[k] >= 0.0 and new[k] < 0.0:
				return _refused(clip, ERR_INVALID_DATA)
			if old[k] >= 0.0 and old[k] <= length:
				end = maxf(end, new[k])
		moved.append(new)
	if left_out:
		end = maxf(end, length)
	var new_length: float = float32_up(end)
	if not (is_finite(new_length) and new_length >= SHORTEST and new_length <= FLOAT32_MAX):
		return _refused(clip, ERR_INVALID_DATA)
	var before: Animation = c.to_animation()
	var added: Array = []
	if o.has("inbetweens"):
		var frame: float = c.step if c.step > 0.0 else 1.0 / 30.0
		for t: int in c.tracks.size():
			if moved[t] != null and _blends(c.tracks[t], c.length):
				added.append_array(
					_inbetweens(before, t, map, c.tracks[t].times(), moved[t], o.inbetweens, frame)
				)
	var holds: PackedFloat64Array = o.get("holds", PackedFloat64Array())
	if not holds.is_empty():
		var held: Array = []
		for h: float in holds:
			if map.hold_at(h).is_empty():
				return _refused(clip, ERR_INVALID_PARAMETER)
		for t: int in c.tracks.size():
			if moved[t] == null or (moved[t] as PackedFloat64Array).is_empty():
				continue
			if not (_blends(c.tracks[t], c.length) or c.tracks[t].type == Animation.TYPE_BEZIER):
				continue
			var keys: Array = []
			for h: float in holds:
				var span: PackedFloat64Array = map.hold_at(h)
				var pose: Variant = _pose(before, t, h)
				for at: float in span:
					if not _near(moved[t], at) and not _near_added(keys, at):
						keys.append([t, at, pose])
			held.append_array(keys)
		for key: Array in held:
			if not _clashes(added, key):
				added.append(key)
	var moves: bool = new_length != length or not added.is_empty()
	for t: int in c.tracks.size():
		if moved[t] != null and moved[t] != c.tracks[t].times():
			moves = true
		if moved[t] != null and c.tracks[t].type == Animation.TYPE_BEZIER:
			moves = moves or _handles_change(map, c.tracks[t], moved[t])
	if not moves:
		return {"error": OK, "clip": clip.copy(), "note": ""}
	# The record the timing carries on (a fresh one for keys changed by hand).
	if fresh:
		c.kept = false
		c.entries.clear()
		c.passes.clear()
		c.original_length = c.length
		for t: int in c.tracks.size():
			c.entries.append(c.fresh_entry(t))
	var matched: PackedInt32Array = c.matching()
	var next: Array[ModelClip.ModelEntry] = []
	for t: int in c.tracks.size():
		var entry: ModelClip.ModelEntry = (
			c.entries[matched[t]].copy() if matched[t] >= 0 else c.fresh_entry(t)
		)
		entry.path = c.tracks[t].path
		next.append(entry)
	# The keys move, then the added ones go in.
	for t: int in c.tracks.size():
		if moved[t] == null:
			continue
		var track: ModelClip.ModelTrack = c.tracks[t]
		if track.type == Animation.TYPE_BEZIER:
			_scale_handles(map, track, moved[t])
		for k: int in track.keys.size():
			track.keys[k].time = moved[t][k]
		next[t].now = (moved[t] as PackedFloat64Array).duplicate()
		next[t].history.append(map)
		next[t].bound = map.steepest() * next[t].bound + TOLERANCE
	added.sort_custom(
		func(a: Array, b: Array) -> bool: return a[0] < b[0] or (a[0] == b[0] and a[1] < b[1])
	)
	for key: Array in added:
		var track: ModelClip.ModelTrack = c.tracks[key[0]]
		var inserted: ModelClip.ModelKey = ModelClip.ModelKey.new()
		inserted.time = key[1]
		inserted.value = key[2]
		if track.type == Animation.TYPE_BEZIER:
			inserted.value = [float32(key[2]), 0.0, 0.0, 0.0, 0.0]
		var at: int = 0
		while at < track.keys.size() and track.keys[at].time < key[1]:
			at += 1
		track.keys.insert(at, inserted)
		next[key[0]].now.insert(at, key[1])
		next[key[0]].added.insert(at, 1)
	c.entries = next
	c.kept = true
	c.passes.append(o.get("technique", "retime"))
	c.length = new_length
	return {"error": OK, "clip": c, "note": ""}


## Reset timing: every key the timing knows back to its authored time and
## handle times, the keys it added gone, the authored length, no record.
static func reset_all(clip: ModelClip) -> Dictionary:
	if not clip.kept:
		return _refused(clip, ERR_DOES_NOT_EXIST)
	if clip.changed_by_hand():
		return _refused(clip, ERR_INVALID_DATA)
	var c: ModelClip = clip.copy()
	var matched: PackedInt32Array = c.matching()
	for t: int in c.tracks.size():
		if matched[t] < 0:
			continue
		var entry: ModelClip.ModelEntry = c.entries[matched[t]]
		var track: ModelClip.ModelTrack = c.tracks[t]
		var kept: Array[ModelClip.ModelKey] = []
		for k: int in track.keys.size():
			if entry.added[k] == 0:
				kept.append(track.keys[k])
		var moves: bool = false
		for k: int in kept.size():
			moves = moves or kept[k].time != entry.original[k]
			if track.type == Animation.TYPE_BEZIER:
				moves = (
					moves or kept[k].value[1] != entry.in_x[k] or kept[k].value[3] != entry.out_x[k]
				)
		if moves:
			for k: int in range(1, entry.original.size()):
				if is_equal_approx(entry.original[k - 1], entry.original[k]):
					return _refused(clip, ERR_INVALID_DATA)
		for k: int in kept.size():
			kept[k].time = entry.original[k]
			if track.type == Animation.TYPE_BEZIER:
				kept[k].value[1] = entry.in_x[k]
				kept[k].value[3] = entry.out_x[k]
		track.keys = kept
	c.length = c.original_length
	c.kept = false
	c.entries.clear()
	c.passes.clear()
	return {"error": OK, "clip": c, "note": ""}


## The beats of scope (empty: all tracks): [playback times, increasing and
## each once; the earliest authored time at each].
static func beats(clip: ModelClip, scope: PackedInt32Array) -> Array:
	var c: ModelClip = clip
	var entries: Array = c.entries if c.kept else []
	var matched: PackedInt32Array = c.matching() if c.kept else PackedInt32Array()
	var at: Dictionary = {}
	for t: int in c.tracks.size():
		if not scope.is_empty() and not t in scope:
			continue
		var e: int = matched[t] if c.kept else -1
		if e < 0:
			for key: ModelClip.ModelKey in c.tracks[t].keys:
				_beat(at, key.time, key.time)
			continue
		var entry: ModelClip.ModelEntry = entries[e]
		var j: int = 0
		for k: int in entry.now.size():
			if entry.added[k] == 0:
				_beat(at, entry.now[k], entry.original[j])
				j += 1
	var times: Array = at.keys()
	times.sort()
	var source: PackedFloat64Array = PackedFloat64Array()
	for time: float in times:
		source.append(at[time])
	return [PackedFloat64Array(times), source]


## Moving beat index of scope to playback time to (reset: to its authored
## place between its neighbours instead).
static func move_beat(
	clip: ModelClip, index: int, to: float, scope: PackedInt32Array, snap: float, reset: bool
) -> Dictionary:
	var found: Array = beats(clip, scope)
	var playback: PackedFloat64Array = found[0]
	var source: PackedFloat64Array = found[1]
	var n: int = playback.size()
	for t: int in scope:
		if t < 0 or t >= clip.tracks.size():
			return _refused(clip, ERR_INVALID_PARAMETER)
	if index < 0 or index >= n:
		return _refused(clip, ERR_PARAMETER_RANGE_ERROR)
	if reset:
		to = source[index]
		if index > 0 and index < n - 1:
			var u: float = (
				(source[index] - source[index - 1]) / (source[index + 1] - source[index - 1])
			)
			to = playback[index - 1] + u * (playback[index + 1] - playback[index - 1])
		elif index > 0:
			to = playback[index - 1] + (source[index] - source[index - 1])
		elif index < n - 1:
			to = playback[index + 1] - (source[index + 1] - source[index])
	if not is_finite(to) or to < 0.0:
		return _refused(clip, ERR_INVALID_PARAMETER)
	var frame: float = clip.step if clip.step > 0.0 else 1.0 / 30.0
	var beat: float = playback[index]
	var s: PackedFloat64Array = PackedFloat64Array()
	var p: PackedFloat64Array = PackedFloat64Array()
	var target: float = to
	# The clip's start is the first beat's neighbour before it.
	if index > 0 or beat > 0.0:
		var before: float = playback[index - 1] if index > 0 else 0.0
		target = maxf(target, minf(before + frame, beat))
		s.append(before)
		p.append(before)
	if index < n - 1:
		target = minf(target, maxf(playback[index + 1] - frame, beat))
	s.append(beat)
	p.append(target)
	if index < n - 1:
		s.append(playback[index + 1])
		p.append(playback[index + 1])
	var o: Dictionary = {
		"scope": scope, "snap": snap, "technique": "reset beat" if reset else "move beat"
	}
	return timing(clip, ModelMap.of(s, p), o)


## Where keys at old (increasing) go by map: exactly where it puts them, but
## apart (GAP, or the gap they had; and Godot's relative gap); snapped to
## multiples of snap when it is > 0, a collision going to the next free
## frame, a key the map leaves in place staying unless the key before lands
## within that gap of it. Empty when a double cannot keep them apart.
static func place(map: ModelMap, old: PackedFloat64Array, snap: float) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for i: int in old.size():
		var t: float = map.playback_at(old[i])
		if snap > 0.0:
			var stays: bool = t == old[i]
			if not stays:
				t = roundf(t / snap) * snap
			if i > 0:
				var previous: float = out[i - 1]
				var gap: float = maxf(
					minf(GAP, old[i] - old[i - 1]), RELATIVE_GAP * maxf(absf(previous), absf(t))
				)
				var clash: bool = t - previous < gap if stays else t < previous + snap
				if clash:
					t = roundf((previous + snap) / snap) * snap
		elif i > 0:
			var previous: float = out[i - 1]
			var gap: float = maxf(
				minf(GAP, old[i] - old[i - 1]), RELATIVE_GAP * maxf(absf(previous), absf(t))
			)
			if t - previous < gap:
				t = previous + gap
		if i > 0 and not t > out[i - 1]:
			return PackedFloat64Array()
		out.append(t)
	return out


## x as the nearest 32-bit float.
static func float32(x: float) -> float:
	var bytes: PackedByteArray = PackedByteArray()
	bytes.resize(4)
	bytes.encode_float(0, x)
	return bytes.decode_float(0)


## x rounded up to the next 32-bit float (how Animation keeps a length).
static func float32_up(x: float) -> float:
	if not (is_finite(x) and x > 0.0 and x <= FLOAT32_MAX):
		return x
	var bytes: PackedByteArray = PackedByteArray()
	bytes.resize(4)
	bytes.encode_float(0, x)
	var kept: float = bytes.decode_float(0)
	if kept < x:
		bytes.encode_u32(0, bytes.decode_u32(0) + 1)
		kept = bytes.decode_float(0)
	return kept


static func _refused(clip: ModelClip, error: Error) -> Dictionary:
	return {"error": error, "clip": clip, "note": ""}


static func _beat(at: Dictionary, playback: float, source: float) -> void:
	if playback >= 0.0 and (not at.has(playback) or source < at[playback]):
		at[playback] = source


# A track that blends between its keys. Godot samples no pose of a 3D or
# blend shape track whose keys all lie past the clip's end.
static func _blends(track: ModelClip.ModelTrack, length: float) -> bool:
	if track.interpolation == Animation.INTERPOLATION_NEAREST:
		return false
	if track.type == Animation.TYPE_VALUE:
		return track.update == Animation.UPDATE_CONTINUOUS
	if track.keys.is_empty() or track.keys[0].time > length:
		return false
	return (
		track.type
		in [
			Animation.TYPE_POSITION_3D,
			Animation.TYPE_ROTATION_3D,
			Animation.TYPE_SCALE_3D,
			Animation.TYPE_BLEND_SHAPE
		]
	)


static func _pose(a: Animation, t: int, s: float) -> Variant:
	match a.track_get_type(t):
		Animation.TYPE_POSITION_3D:
			return a.position_track_interpolate(t, s)
		Animation.TYPE_ROTATION_3D:
			return a.rotation_track_interpolate(t, s)
		Animation.TYPE_SCALE_3D:
			return a.scale_track_interpolate(t, s)
		Animation.TYPE_BLEND_SHAPE:
			return a.blend_shape_track_interpolate(t, s)
		Animation.TYPE_BEZIER:
			return a.bezier_track_interpolate(t, s)
	return a.value_track_interpolate(t, s)


# Acted in-betweens of track t: between each two keys, the frame where the
# pose shown departs most (over tolerance) from the acted one, recursively.
static func _inbetweens(
	before: Animation,
	t: int,
	map: ModelMap,
	old: PackedFloat64Array,
	new: PackedFloat64Array,
	tolerance: float,
	frame: float
) -> Array:
	var out: Array = []
	for k: int in range(1, new.size()):
		var found: Array = []
		_split(map, frame, tolerance, new[k - 1], old[k - 1], new[k], old[k], found)
		found.sort_custom(func(a: Array, b: Array) -> bool: return a[0] < b[0])
		for key: Array in found:
			out.append([t, key[0], _pose(before, t, key[1])])
	return out


static func _split(
	map: ModelMap,
	frame: float,
	tolerance: float,
	t0: float,
	s0: float,
	t1: float,
	s1: float,
	found: Array
) -> void:
	var worst: float = maxf(tolerance, 1e-6)
	var best: float = NAN
	var acted_best: float = NAN
	var f_index: int = floori(t0 / frame) + 1
	while f_index * frame < t1 - 0.25 * frame:
		var f: float = f_index * frame
		f_index += 1
		if f <= t0 + 0.25 * frame:
			continue
		var shown: float = s0 + (f - t0) / (t1 - t0) * (s1 - s0)
		var acted: float = clampf(map.source_at(f), s0, s1)
		if absf(acted - shown) > worst:
			worst = absf(acted - shown)
			best = f
			acted_best = acted
	if is_nan(best):
		return
	found.append([best, acted_best])
	_split(map, frame, tolerance, t0, s0, best, acted_best, found)
	_split(map, frame, tolerance, best, acted_best, t1, s1, found)


static func _near(times: PackedFloat64Array, at: float) -> bool:
	for time: float in times:
		if absf(time - at) <= 1e-6:
			return true
	return false


static func _near_added(keys: Array, at: float) -> bool:
	for key: Array in keys:
		if absf(key[1] - at) <= 1e-6:
			return true
	return false


static func _clashes(added: Array, key: Array) -> bool:
	for have: Array in added:
		if have[0] == key[0] and absf(have[1] - key[1]) <= 1e-6:
			return true
	return false


# The handles' new times: each in-handle scaled by how the spacing to the key
# before changed, each out-handle by the spacing to the key after; a key
# with no such neighbour by the map's slope there.
static func _scaled_handles(
	map: ModelMap, track: ModelClip.ModelTrack, new: PackedFloat64Array
) -> Array:
	var old: PackedFloat64Array = track.times()
	var n: int = old.size()
	var out: Array = []
	for k: int in n:
		var in_ratio: float = (
			(new[k] - new[k - 1]) / (old[k] - old[k - 1]) if k > 0 else map.rate_at(old[k])
		)
		var out_ratio: float = (
			(new[k + 1] - new[k]) / (old[k + 1] - old[k]) if k + 1 < n else map.rate_at(old[k])
		)
		out.append([track.keys[k].value[1] * in_ratio, track.keys[k].value[3] * out_ratio])
	return out


static func _handles_change(
	map: ModelMap, track: ModelClip.ModelTrack, new: PackedFloat64Array
) -> bool:
	var scaled: Array = _scaled_handles(map, track, new)
	for k: int in scaled.size():
		if scaled[k][0] != track.keys[k].value[1] or scaled[k][1] != track.keys[k].value[3]:
			return true
	return false


static func _scale_handles(
	map: ModelMap, track: ModelClip.ModelTrack, new: PackedFloat64Array
) -> void:
	var scaled: Array = _scaled_handles(map, track, new)
	# A bezier key keeps its handles as 32-bit floats.
	for k: int in scaled.size():
		track.keys[k].value[1] = float32(scaled[k][0])
		track.keys[k].value[3] = float32(scaled[k][1])
