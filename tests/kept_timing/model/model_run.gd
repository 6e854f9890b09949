extends RefCounted
## Runs one random sequence of operations on two clips, through the product
## (TimingPass, BeatEdits, TimingReuse, the Animation API for hand edits) and
## through the model (model_rules.gd), and compares every track's keys,
## handles, the length and the kept timing after every step. A sequence is
## plain data (clip specs and operations, each fully drawn in advance, tracks
## and keys picked by numbers taken modulo what the clip has when it runs),
## so a failing one replays exactly and shrinks.

const ModelClip := preload("res://tests/kept_timing/model/model_clip.gd")
const ModelMap := preload("res://tests/kept_timing/model/model_map.gd")
const ModelRules := preload("res://tests/kept_timing/model/model_rules.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const TimingReuse := preload("res://addons/dragimation/kept_timing/timing_reuse.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")
const PlannedPass := preload("res://addons/dragimation/kept_timing/planned_pass.gd")
const TrackMatch := preload("res://addons/dragimation/kept_timing/track_match.gd")
const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")

## How many operations ran, were refused (by both), and what failed.
var steps: int = 0
var refused: int = 0
var failure: String = ""
## The step that failed (index into the operations), or -1.
var failed_at: int = -1
## Print both clips after every step (to read a failure).
var trace: bool = false

var _animations: Array[Animation] = []
var _models: Array[ModelClip] = []
var _history: Array[Dictionary] = []
var _redo: Array[Dictionary] = []
var _stream: AudioStreamWAV = AudioStreamWAV.new()


## Runs sequence ({"clips": [spec, spec], "ops": [op...]}); failure says what
## differed first ("" when nothing did).
func run(sequence: Dictionary) -> void:
	_animations.clear()
	_models.clear()
	_history.clear()
	_redo.clear()
	for spec: Dictionary in sequence.clips:
		var animation: Animation = build(spec)
		_animations.append(animation)
		_models.append(ModelClip.of(animation))
	for i: int in (sequence.ops as Array).size():
		var op: Dictionary = sequence.ops[i]
		failure = _step(op)
		steps += 1
		if trace:
			for c: int in _animations.size():
				print("after %d %s, clip %d: length %s" % [i, op.op, c, _animations[c].length])
				for t: int in _animations[c].get_track_count():
					print(
						(
							"  %s product %s model %s"
							% [
								_animations[c].track_get_path(t),
								_times(_animations[c], t),
								(
									_models[c].tracks[t].times()
									if t < _models[c].tracks.size()
									else "-"
								)
							]
						)
					)
		if failure.is_empty():
			failure = _compare_all()
		if not failure.is_empty():
			failed_at = i
			failure = "step %d (%s): %s" % [i, op.op, failure]
			return


## An Animation from a clip spec.
func build(spec: Dictionary) -> Animation:
	var a: Animation = Animation.new()
	a.length = spec.length
	a.step = spec.step
	a.loop_mode = spec.loop
	for track: Dictionary in spec.tracks:
		_add_track(a, a.get_track_count(), track)
	return a


func _add_track(a: Animation, at: int, track: Dictionary) -> void:
	var t: int = a.add_track(track.type, at)
	a.track_set_path(t, track.path)
	a.track_set_interpolation_type(t, track.interp)
	if track.type == Animation.TYPE_VALUE:
		a.value_track_set_update_mode(t, track.update)
	if track.get("raw", false):
		# As a file loads them: keys closer than Godot's insert would keep.
		var times: PackedFloat32Array = PackedFloat32Array()
		var transitions: PackedFloat32Array = PackedFloat32Array()
		var values: Array = []
		for key: Array in track.keys:
			times.append(key[0])
			transitions.append(key[2])
			values.append(key[1])
		a.set(
			"tracks/%d/keys" % t,
			{"times": times, "transitions": transitions, "values": values, "update": track.update}
		)
		return
	for key: Array in track.keys:
		var k: int = -1
		match track.type:
			Animation.TYPE_BEZIER:
				k = a.bezier_track_insert_key(
					t,
					key[0],
					key[1][0],
					Vector2(key[1][1], key[1][2]),
					Vector2(key[1][3], key[1][4])
				)
			Animation.TYPE_AUDIO:
				k = a.audio_track_insert_key(t, key[0], _stream, key[1][0], key[1][1])
			Animation.TYPE_POSITION_3D:
				k = a.position_track_insert_key(t, key[0], key[1])
			Animation.TYPE_ROTATION_3D:
				k = a.rotation_track_insert_key(t, key[0], key[1])
			Animation.TYPE_SCALE_3D:
				k = a.scale_track_insert_key(t, key[0], key[1])
			Animation.TYPE_BLEND_SHAPE:
				k = a.blend_shape_track_insert_key(t, key[0], key[1])
			Animation.TYPE_ANIMATION:
				k = a.animation_track_insert_key(t, key[0], key[1])
			_:
				k = a.track_insert_key(t, key[0], key[1])
		if k >= 0:
			a.track_set_key_transition(t, k, key[2])


# One operation on both; "" or why they disagree.
func _step(op: Dictionary) -> String:
	var ops: Dictionary = {
		"pass": _timing_op,
		"beat": _beat_op,
		"reset": _reset_op,
		"reuse": _reuse_op,
		"undo": func(_op: Dictionary) -> String: return _undo(),
		"redo": func(_op: Dictionary) -> String: return _redo_op(),
	}
	var action: Callable = ops.get(op.op, _edit_op)
	return action.call(op)


func _timing_op(op: Dictionary) -> String:
	var c: int = op.clip
	var a: Animation = _animations[c]
	var scope: PackedInt32Array = _scope(op, a)
	var map: DragimationTimeMap = _native(op.s, op.p)
	if map == null:
		return ""
	var options: PassOptions = PassOptions.new()
	options.scope = scope
	options.technique = "drag"
	options.snap_step = op.snap
	options.keep_length = op.keep
	options.restart = op.restart
	options.holds = PackedFloat64Array(op.holds)
	if op.inb >= 0.0:
		options.inbetweens = true
		options.inbetween_tolerance = op.inb
	var o: Dictionary = {
		"scope": scope,
		"snap": op.snap,
		"keep_length": op.keep,
		"restart": op.restart,
		"holds": PackedFloat64Array(op.holds),
		"technique": "drag",
	}
	if op.inb >= 0.0:
		o["inbetweens"] = op.inb
	var planned: DragimationOutcome = TimingPass.plan(a, map, options)
	var model: Dictionary = ModelRules.timing(
		_models[c], ModelMap.of(PackedFloat64Array(op.s), PackedFloat64Array(op.p)), o
	)
	return _commit(c, planned, model)


func _beat_op(op: Dictionary) -> String:
	var c: int = op.clip
	var a: Animation = _animations[c]
	var scope: PackedInt32Array = _scope(op, a)
	var beats: Array = ModelRules.beats(_models[c], scope)
	var playback: PackedFloat64Array = beats[0]
	var n: int = playback.size()
	var index: int = op.index % (n + 1) if op.index >= 0 else op.index
	var to: float = 0.0
	if index >= 0 and index < n:
		to = playback[index] + op.delta
		if op.into == 1 and index > 0:
			to = playback[index - 1] + op.delta * 0.01
		elif op.into == 2 and index < n - 1:
			to = playback[index + 1] - op.delta * 0.01
		to = maxf(to, 0.0) if op.clamp_zero else to
	var options: PassOptions = PassOptions.new()
	options.scope = scope
	options.snap_step = op.snap
	if trace:
		print("beat %d of %s to %s, model beats %s" % [index, n, to, beats])
	var planned: DragimationOutcome = (
		BeatEdits.reset_beat(a, index, options)
		if op.reset
		else BeatEdits.move_beat(a, index, to, options)
	)
	var model: Dictionary = ModelRules.move_beat(_models[c], index, to, scope, op.snap, op.reset)
	return _commit(c, planned, model)


func _reset_op(op: Dictionary) -> String:
	var c: int = op.clip
	var planned: DragimationOutcome = TimingPass.reset_all(_animations[c])
	return _commit(c, planned, ModelRules.reset_all(_models[c]))


func _reuse_op(op: Dictionary) -> String:
	var from: int = op.clip
	var to: int = 1 - from
	var found: DragimationOutcome = TimingReuse.of(_animations[from], _animations[to])
	var source: ModelClip = _models[from]
	if not source.kept:
		if found.error != ERR_DOES_NOT_EXIST:
			return "reuse of a clip with no timing: product %s" % error_string(found.error)
		refused += 1
		return ""
	if not found.is_ok():
		return "reuse refused by the product: " + found.message
	var reuse: TimingReuse = found.value
	var kept: String = _compare_main_timing(from)
	if not kept.is_empty():
		return kept
	var factor: float = _models[to].length / source.original_length
	if absf(reuse.factor - factor) > 1e-12 * factor:
		return "reuse factor %s, model %s" % [reuse.factor, factor]
	var scope: PackedInt32Array = _scope(op, _animations[to])
	var options: PassOptions = PassOptions.new()
	options.scope = scope
	options.technique = "reuse"
	options.snap_step = op.snap
	options.keep_length = op.keep
	var planned: DragimationOutcome = TimingPass.plan(_animations[to], reuse.map, options)
	var model: Dictionary = ModelRules.timing(
		_models[to],
		ModelMap.of(reuse.map.get_source(), reuse.map.get_playback()),
		{"scope": scope, "snap": op.snap, "keep_length": op.keep, "technique": "reuse"}
	)
	return _commit(to, planned, model)


# A planned pass and the model's result: both refused alike, or both done
# (the pass applied and kept for undo).
func _commit(c: int, planned: DragimationOutcome, model: Dictionary) -> String:
	if planned.error != model.error:
		return (
			"product %s (%s), model %s"
			% [error_string(planned.error), planned.message, error_string(model.error)]
		)
	if not planned.is_ok():
		refused += 1
		return ""
	var done: PlannedPass = planned.value
	if trace:
		for entry: RefCounted in done.plan.tracks:
			print("  planned %d: %s -> %s" % [entry.track, entry.old_times, entry.new_times])
		for key: RefCounted in done.added:
			print("  added %d at %s" % [key.track, key.time])
	var before: ModelClip = _models[c]
	var applied: DragimationOutcome = TimingPass.apply(_animations[c], done)
	if not applied.is_ok():
		return "the planned pass did not apply: " + applied.message
	_models[c] = model.clip
	if done.moves:
		_remember({"clip": c, "pass": done, "before": before, "after": model.clip})
	return ""


func _remember(entry: Dictionary) -> void:
	_history.append(entry)
	_redo.clear()


func _undo() -> String:
	if _history.is_empty():
		return ""
	var entry: Dictionary = _history.pop_back()
	var c: int = entry.clip
	if entry.has("pass"):
		var reverted: DragimationOutcome = TimingPass.revert(_animations[c], entry.pass)
		if not reverted.is_ok():
			return "undo refused: " + reverted.message
	else:
		_undo_edit(_animations[c], entry.edit)
	_models[c] = entry.before
	_redo.append(entry)
	return ""


func _redo_op() -> String:
	if _redo.is_empty():
		return ""
	var entry: Dictionary = _redo.pop_back()
	var c: int = entry.clip
	if entry.has("pass"):
		var applied: DragimationOutcome = TimingPass.apply(_animations[c], entry.pass)
		if not applied.is_ok():
			return "redo refused: " + applied.message
	else:
		_do_edit(_animations[c], entry.edit)
	_models[c] = entry.after
	_history.append(entry)
	return ""


# Hand edits, done to both the same way (the model holds plain data), and
# remembered for undo.
func _edit_op(op: Dictionary) -> String:
	var c: int = op.clip
	var a: Animation = _animations[c]
	var edit: Dictionary = _resolve_edit(op, a)
	if edit.is_empty():
		return ""
	var before: ModelClip = _models[c]
	_do_edit(a, edit)
	var after: ModelClip = before.copy()
	_model_edit(after, edit)
	_models[c] = after
	_remember({"clip": c, "edit": edit, "before": before, "after": after})
	return ""


# The edit op names, made concrete on animation as it is now ({} when it
# does not apply: no such track or key).
func _resolve_edit(op: Dictionary, a: Animation) -> Dictionary:
	var count: int = a.get_track_count()
	if op.op == "add_track":
		return {"kind": "add_track", "at": op.track % (count + 1), "spec": op.spec}
	if count == 0:
		return {}
	var t: int = op.track % count
	var edit: Dictionary = {}
	match op.op:
		"move_key", "add_key", "remove_key", "edit_value":
			edit = _resolve_key_edit(op, a, t)
		"rename":
			var path: NodePath = a.track_get_path(t)
			var renamed: String = op.name
			if path.get_subname_count() > 0:
				renamed += ":" + path.get_concatenated_subnames()
			edit = {"kind": "rename", "track": t, "from": str(path), "to": renamed}
		"reorder":
			# Animation.track_move_to's to is a place between tracks (0 to
			# count); the track lands at "at".
			var to: int = op.to % (count + 1)
			if to != t and to != t + 1:
				edit = {"kind": "reorder", "from": t, "to": to, "at": to - 1 if to > t else to}
		"remove_track":
			if _plain(a, t):
				edit = {"kind": "remove_track", "track": t, "spec": _spec_of(a, t)}
	return edit


# A key edit on track t ({} when the track has no such key, or keys that
# the Animation API could not put back exactly).
func _resolve_key_edit(op: Dictionary, a: Animation, t: int) -> Dictionary:
	var keys: int = a.track_get_key_count(t)
	var value_track: bool = a.track_get_type(t) == Animation.TYPE_VALUE
	if not _plain(a, t) or (op.op != "move_key" and not value_track):
		return {}
	if op.op == "add_key":
		if _near_a_key(a, t, op.time, -1):
			return {}
		return {
			"kind": "add_key",
			"track": t,
			"time": op.time,
			"value": a.value_track_interpolate(t, op.time)
		}
	if keys == 0:
		return {}
	var k: int = op.key % keys
	var edit: Dictionary = {"kind": op.op, "track": t}
	if op.op == "move_key":
		edit.from = a.track_get_key_time(t, k)
		edit.to = edit.from + op.delta
		if _near_a_key(a, t, edit.to, k):
			return {}
	elif op.op == "remove_key":
		edit.time = a.track_get_key_time(t, k)
		edit.value = a.track_get_key_value(t, k)
		edit.transition = a.track_get_key_transition(t, k)
	else:
		edit.key = k
		edit.from = a.track_get_key_value(t, k)
		edit.to = op.value
	return edit


func _near_a_key(a: Animation, t: int, time: float, but: int) -> bool:
	for j: int in a.track_get_key_count(t):
		if j != but and absf(a.track_get_key_time(t, j) - time) < 1e-3:
			return true
	return false


func _do_edit(a: Animation, edit: Dictionary) -> void:
	match edit.kind:
		"move_key":
			a.track_set_key_time(
				edit.track,
				a.track_find_key(edit.track, edit.from, Animation.FIND_MODE_EXACT),
				edit.to
			)
		"add_key":
			a.track_insert_key(edit.track, edit.time, edit.value)
		"remove_key":
			a.track_remove_key(
				edit.track, a.track_find_key(edit.track, edit.time, Animation.FIND_MODE_EXACT)
			)
		"edit_value":
			a.track_set_key_value(edit.track, edit.key, edit.to)
		"rename":
			a.track_set_path(edit.track, edit.to)
		"reorder":
			a.track_move_to(edit.from, edit.to)
		"add_track":
			_add_track(a, edit.at, edit.spec)
		"remove_track":
			a.remove_track(edit.track)


func _undo_edit(a: Animation, edit: Dictionary) -> void:
	match edit.kind:
		"move_key":
			a.track_set_key_time(
				edit.track,
				a.track_find_key(edit.track, edit.to, Animation.FIND_MODE_EXACT),
				edit.from
			)
		"add_key":
			a.track_remove_key(
				edit.track, a.track_find_key(edit.track, edit.time, Animation.FIND_MODE_EXACT)
			)
		"remove_key":
			a.track_insert_key(edit.track, edit.time, edit.value, edit.transition)
		"edit_value":
			a.track_set_key_value(edit.track, edit.key, edit.from)
		"rename":
			a.track_set_path(edit.track, edit.from)
		"reorder":
			a.track_move_to(edit.at, edit.from + 1 if edit.from > edit.at else edit.from)
		"add_track":
			a.remove_track(edit.at)
		"remove_track":
			_add_track(a, edit.track, edit.spec)


# The same edit on the model's plain data.
func _model_edit(m: ModelClip, edit: Dictionary) -> void:
	match edit.kind:
		"move_key":
			var track: ModelClip.ModelTrack = m.tracks[edit.track]
			var key: ModelClip.ModelKey = null
			for k: ModelClip.ModelKey in track.keys:
				if k.time == edit.from:
					key = k
			track.keys.erase(key)
			key.time = edit.to
			_insert_key(track, key)
		"add_key":
			var key: ModelClip.ModelKey = ModelClip.ModelKey.new()
			key.time = edit.time
			key.value = edit.value
			_insert_key(m.tracks[edit.track], key)
		"remove_key":
			var track: ModelClip.ModelTrack = m.tracks[edit.track]
			for k: int in track.keys.size():
				if track.keys[k].time == edit.time:
					track.keys.remove_at(k)
					break
		"edit_value":
			m.tracks[edit.track].keys[edit.key].value = edit.to
		"rename":
			m.tracks[edit.track].path = edit.to
		"reorder":
			var track: ModelClip.ModelTrack = m.tracks[edit.from]
			m.tracks.remove_at(edit.from)
			m.tracks.insert(edit.at, track)
		"add_track":
			var scratch: Animation = Animation.new()
			scratch.length = m.length
			_add_track(scratch, 0, edit.spec)
			m.tracks.insert(edit.at, ModelClip.of(scratch).tracks[0])
		"remove_track":
			m.tracks.remove_at(edit.track)


func _insert_key(track: ModelClip.ModelTrack, key: ModelClip.ModelKey) -> void:
	var at: int = 0
	while at < track.keys.size() and track.keys[at].time < key.time:
		at += 1
	track.keys.insert(at, key)


# True when track t's keys can be edited and put back exactly through the
# Animation API (no two closer than Godot's insert keeps apart).
func _plain(a: Animation, t: int) -> bool:
	for k: int in range(1, a.track_get_key_count(t)):
		if is_equal_approx(a.track_get_key_time(t, k - 1), a.track_get_key_time(t, k)):
			return false
	return true


func _spec_of(a: Animation, t: int) -> Dictionary:
	var keys: Array = []
	for k: int in a.track_get_key_count(t):
		var value: Variant = a.track_get_key_value(t, k)
		if a.track_get_type(t) == Animation.TYPE_AUDIO:
			value = [
				a.audio_track_get_key_start_offset(t, k), a.audio_track_get_key_end_offset(t, k)
			]
		keys.append([a.track_get_key_time(t, k), value, a.track_get_key_transition(t, k)])
	return {
		"type": a.track_get_type(t),
		"path": str(a.track_get_path(t)),
		"interp": a.track_get_interpolation_type(t),
		"update":
		a.value_track_get_update_mode(t) if a.track_get_type(t) == Animation.TYPE_VALUE else 0,
		"keys": keys,
	}


func _scope(op: Dictionary, a: Animation) -> PackedInt32Array:
	var out: PackedInt32Array = PackedInt32Array()
	var count: int = a.get_track_count()
	if op.all or count == 0:
		return out
	for pick: int in op.scope:
		if not pick % count in out:
			out.append(pick % count)
	out.sort()
	return out


func _native(s: Array, p: Array) -> DragimationTimeMap:
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var data: Dictionary = {
		"format": "dragimation-time-map",
		"version": 1,
		"source": PackedFloat64Array(s),
		"playback": PackedFloat64Array(p),
	}
	return map if map.from_dictionary(data) == OK else null


func _compare_all() -> String:
	for c: int in _animations.size():
		var problem: String = _compare(_animations[c], _models[c])
		if not problem.is_empty():
			return "clip %d: %s" % [c, problem]
	return ""


# Every track's keys, values, handles, the length and the kept timing.
func _compare(a: Animation, m: ModelClip) -> String:
	if not _close(a.length, m.length, 1e-6):
		return "length %s, model %s" % [a.length, m.length]
	if a.get_track_count() != m.tracks.size():
		return "%d tracks, model %d" % [a.get_track_count(), m.tracks.size()]
	for t: int in m.tracks.size():
		var problem: String = _compare_track(a, t, m.tracks[t])
		if not problem.is_empty():
			return problem
	return _compare_record(a, m)


func _compare_track(a: Animation, t: int, track: ModelClip.ModelTrack) -> String:
	if a.track_get_type(t) != track.type or str(a.track_get_path(t)) != track.path:
		return (
			"track %d is %s %s, model %s %s"
			% [t, a.track_get_type(t), a.track_get_path(t), track.type, track.path]
		)
	if a.track_get_key_count(t) != track.keys.size():
		return (
			"track %d (%s) has %d keys %s, model %d %s"
			% [
				t,
				track.path,
				a.track_get_key_count(t),
				_times(a, t),
				track.keys.size(),
				track.times()
			]
		)
	for k: int in track.keys.size():
		var key: ModelClip.ModelKey = track.keys[k]
		var problem: String = ""
		if not _close(a.track_get_key_time(t, k), key.time, 1e-9):
			problem = "at %s, model %s" % [a.track_get_key_time(t, k), key.time]
		elif not _close(a.track_get_key_transition(t, k), key.transition, 1e-6):
			problem = "transition %s, model %s" % [a.track_get_key_transition(t, k), key.transition]
		elif not _same_value(a.track_get_key_value(t, k), key.value):
			problem = "value %s, model %s" % [a.track_get_key_value(t, k), key.value]
		if not problem.is_empty():
			return (
				"track %d (%s) key %d %s (keys %s, model %s)"
				% [t, track.path, k, problem, _times(a, t), track.times()]
			)
	return ""


func _compare_record(a: Animation, m: ModelClip) -> String:
	if a.has_meta(DragimationTiming.META_KEY) != m.kept:
		return "a kept timing: %s, model %s" % [a.has_meta(DragimationTiming.META_KEY), m.kept]
	var read: DragimationOutcome = DragimationTiming.read(a)
	if not read.is_ok():
		return "the record does not read: " + read.message
	var problem: String = _compare_kept(a, read.value, m) if m.kept else ""
	if not problem.is_empty():
		return problem
	var beats: DragimationOutcome = BeatEdits.beats(a)
	var model_beats: Array = ModelRules.beats(m, PackedInt32Array())
	if not beats.is_ok():
		return "beats refused: " + beats.message
	if (
		not _close_arrays(beats.value.playback, model_beats[0])
		or not _close_arrays(beats.value.source, model_beats[1])
	):
		return (
			"beats %s / %s, model %s / %s"
			% [beats.value.playback, beats.value.source, model_beats[0], model_beats[1]]
		)
	return ""


# The record of a clip the model keeps a timing of: its passes, whether it
# matches the keys, and every track's entry.
func _compare_kept(a: Animation, record: DragimationTiming, m: ModelClip) -> String:
	var techniques: PackedStringArray = PackedStringArray()
	for entry: RefCounted in record.passes:
		techniques.append(entry.technique)
	if techniques != m.passes:
		return "passes %s, model %s" % [techniques, m.passes]
	if record.check(a).is_ok() == m.changed_by_hand():
		return "check %s, model changed by hand %s" % [record.check(a).message, m.changed_by_hand()]
	if record.tracks.size() != m.entries.size():
		return "record of %d tracks, model %d" % [record.tracks.size(), m.entries.size()]
	if record.original_length != m.original_length:
		return "original length %s, model %s" % [record.original_length, m.original_length]
	for e: int in m.entries.size():
		var problem: String = _compare_entry(record, e, m.entries[e])
		if not problem.is_empty():
			return "record track %d: %s" % [e, problem]
	return ""


func _compare_entry(record: DragimationTiming, e: int, want: ModelClip.ModelEntry) -> String:
	var got: TimedTrack = record.tracks[e]
	if got.path != want.path or got.type != want.type:
		return "%s %s, model %s %s" % [got.type, got.path, want.type, want.path]
	if got.original != want.original:
		return "%s: original %s, model %s" % [got.path, got.original, want.original]
	if not _close_arrays(got.now, want.now) or got.added != want.added:
		return "%s: now %s %s, model %s %s" % [got.path, got.now, got.added, want.now, want.added]
	if not _close_arrays(got.in_x, want.in_x) or not _close_arrays(got.out_x, want.out_x):
		return (
			"%s: handles %s %s, model %s %s"
			% [got.path, got.in_x, got.out_x, want.in_x, want.out_x]
		)
	if want.history.is_empty() != (got.timing < 0):
		return "%s: timed %s, model %d maps" % [got.path, got.timing >= 0, want.history.size()]
	return _compare_timing(
		record.map_for(PackedInt32Array([e])),
		want,
		record.original_length,
		"%s's timing" % got.path
	)


# A kept (simplified) timing against the model's exact one, within the error
# the simplification may have built up; where a later map holds, an error
# that small can cross the hold, so samples next to one are left out.
func _compare_timing(
	kept: DragimationTimeMap, want: ModelClip.ModelEntry, length: float, what: String
) -> String:
	var samples: PackedFloat64Array = want.original.duplicate()
	for i: int in 9:
		samples.append(length * i / 8.0)
	for s: float in samples:
		var x: float = s
		var skip: bool = false
		var bound: float = 0.0
		for map: ModelMap in want.history:
			for h: int in range(map.source.size() - 1):
				if map.source[h] == map.source[h + 1] and absf(x - map.source[h]) <= bound + 1e-9:
					skip = true
			x = map.playback_at(x)
			bound = map.steepest() * bound + ModelRules.TOLERANCE
		if skip:
			continue
		if absf(kept.playback_at(s) - x) > want.bound + 1e-9 * maxf(1.0, absf(x)):
			return (
				"%s at %s: %s, model %s (within %s)" % [what, s, kept.playback_at(s), x, want.bound]
			)
	return ""


# The timing reuse takes (the one most tracks of the clip play through)
# against the model's.
func _compare_main_timing(c: int) -> String:
	var m: ModelClip = _models[c]
	var record: DragimationTiming = DragimationTiming.read(_animations[c]).value
	var groups: Array = []
	var counts: Array[int] = []
	for entry: ModelClip.ModelEntry in m.entries:
		if entry.history.is_empty():
			continue
		var found: int = -1
		for g: int in groups.size():
			if groups[g].history == entry.history:
				found = g
		if found < 0:
			groups.append(entry)
			counts.append(0)
			found = groups.size() - 1
		counts[found] += 1
	var best: int = -1
	for g: int in groups.size():
		if best < 0 or counts[g] > counts[best]:
			best = g
	var kept: DragimationTimeMap = record.map_for()
	if best < 0:
		return "" if kept.playback_at(1.0) == 1.0 else "the main timing is not the identity"
	return _compare_timing(kept, groups[best], m.original_length, "the main timing")


func _same_value(got: Variant, want: Variant) -> bool:
	if want is Array and got is Array:
		for i: int in mini(5, (want as Array).size()):
			if not _same_value(got[i], want[i]):
				return false
		return (got as Array).size() >= mini(5, (want as Array).size())
	if typeof(want) == TYPE_FLOAT or typeof(want) == TYPE_INT:
		return typeof(got) in [TYPE_FLOAT, TYPE_INT] and _close(got, want, 1e-5)
	if want is Vector2 or want is Vector3 or want is Quaternion:
		return (
			typeof(got) == typeof(want) and (got - want).length() <= 1e-4 * maxf(1.0, want.length())
		)
	return got == want


func _close(a: float, b: float, relative: float) -> bool:
	return a == b or absf(a - b) <= relative * maxf(1.0, maxf(absf(a), absf(b)))


func _close_arrays(a: PackedFloat64Array, b: PackedFloat64Array) -> bool:
	if a.size() != b.size():
		return false
	for i: int in a.size():
		if not _close(a[i], b[i], 1e-9):
			return false
	return true


func _times(a: Animation, t: int) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in a.track_get_key_count(t):
		out.append(a.track_get_key_time(t, k))
	return out
