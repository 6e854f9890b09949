extends RefCounted
## Random sequences for the model-based test: two clips (every track kind,
## bezier handles, loops, steps, keys at 0, at the end, past the end, a pair
## closer than Godot's insert keeps apart) and operations drawn in advance
## (timings of every shape, scoped or not, snapped or not, looped lengths
## kept, in-betweens, held poses, restarts; beats moved, dragged into their
## neighbours and reset; Reset timing; a timing applied to the other clip;
## undo and redo; keys moved, added, removed and edited by hand; tracks
## renamed, reordered, added and removed). shrink() finds the shortest
## sequence that still fails: operations dropped, then tracks and keys.

const ModelRun := preload("res://tests/kept_timing/model/model_run.gd")

const OPS: Dictionary = {
	"pass": 30,
	"beat": 13,
	"reset": 4,
	"reuse": 4,
	"undo": 12,
	"redo": 6,
	"move_key": 4,
	"add_key": 3,
	"remove_key": 2,
	"edit_value": 2,
	"rename": 4,
	"reorder": 4,
	"add_track": 3,
	"remove_track": 3,
}
const STEPS: Array[float] = [0.0, 1.0 / 30.0, 0.1, 1.0 / 24.0]


## A sequence of ops operations on two random clips.
static func sequence(rng: RandomNumberGenerator, ops: int) -> Dictionary:
	var clips: Array = [clip(rng), clip(rng)]
	var list: Array = []
	for i: int in ops:
		list.append(op(rng, clips[0].length))
	return {"clips": clips, "ops": list}


## A random clip spec (see ModelRun.build).
static func clip(rng: RandomNumberGenerator) -> Dictionary:
	var length: float = [1.0, 2.0, 3.0, snappedf(rng.randf_range(0.5, 4.0), 0.01)][rng.randi() % 4]
	var tracks: Array = []
	for t: int in rng.randi_range(1, 5):
		tracks.append(track(rng, length, t))
	return {
		"length": length,
		"step": STEPS[rng.randi() % STEPS.size()],
		"loop":
		[Animation.LOOP_NONE, Animation.LOOP_NONE, Animation.LOOP_LINEAR, Animation.LOOP_PINGPONG][
			rng.randi() % 4
		],
		"tracks": tracks,
	}


## A random track spec of any kind over a clip of length.
static func track(rng: RandomNumberGenerator, length: float, index: int) -> Dictionary:
	var kinds: Array[int] = [
		Animation.TYPE_VALUE,
		Animation.TYPE_VALUE,
		Animation.TYPE_VALUE,
		Animation.TYPE_POSITION_3D,
		Animation.TYPE_ROTATION_3D,
		Animation.TYPE_SCALE_3D,
		Animation.TYPE_BLEND_SHAPE,
		Animation.TYPE_BEZIER,
		Animation.TYPE_BEZIER,
		Animation.TYPE_METHOD,
		Animation.TYPE_AUDIO,
		Animation.TYPE_ANIMATION,
	]
	var type: int = kinds[rng.randi() % kinds.size()]
	var node: String = "Node%d" % (rng.randi() % 4)
	var path: String = node
	match type:
		Animation.TYPE_VALUE:
			path = node + [":position", ":modulate:a", ":visible"][index % 3]
		Animation.TYPE_BLEND_SHAPE:
			path = node + ":smile"
		Animation.TYPE_BEZIER:
			path = node + [":position:x", ":position:y"][index % 2]
	var update: int = Animation.UPDATE_CONTINUOUS
	if type == Animation.TYPE_VALUE and rng.randf() < 0.2:
		update = Animation.UPDATE_DISCRETE
	var interp: int = [
		Animation.INTERPOLATION_LINEAR,
		Animation.INTERPOLATION_LINEAR,
		Animation.INTERPOLATION_CUBIC,
		Animation.INTERPOLATION_NEAREST
	][rng.randi() % 4]
	var times: Array[float] = []
	if rng.randf() < 0.4:
		times.append(0.0)
	if rng.randf() < 0.4:
		times.append(length)
	if rng.randf() < 0.15:
		times.append(length + rng.randf_range(0.0005, 0.5))
	for k: int in rng.randi_range(0, 5):
		var time: float = rng.randf_range(0.0, length)
		if rng.randf() < 0.3:
			time = snappedf(time, 0.1)
		times.append(time)
	times.sort()
	var kept: Array[float] = []
	for time: float in times:
		if kept.is_empty() or time - kept[-1] > 2e-3:
			kept.append(time)
	var raw: bool = type == Animation.TYPE_VALUE and kept.size() >= 2 and rng.randf() < 0.08
	if raw:
		# A pair closer than Godot's insert keeps apart, as a file may hold.
		kept.insert(1, kept[0] + 3e-6)
	var keys: Array = []
	for time: float in kept:
		keys.append([time, _value(rng, type, path), [1.0, 1.0, 0.5, 2.0][rng.randi() % 4]])
	return {
		"type": type, "path": path, "interp": interp, "update": update, "keys": keys, "raw": raw
	}


static func _value(rng: RandomNumberGenerator, type: int, path: String) -> Variant:
	match type:
		Animation.TYPE_POSITION_3D, Animation.TYPE_SCALE_3D:
			return Vector3(rng.randf_range(-5, 5), rng.randf_range(-5, 5), rng.randf_range(-5, 5))
		Animation.TYPE_ROTATION_3D:
			return Quaternion(Vector3.UP, rng.randf_range(-3, 3))
		Animation.TYPE_BLEND_SHAPE:
			return rng.randf()
		Animation.TYPE_BEZIER:
			return [
				rng.randf_range(-10, 10),
				-rng.randf_range(0.01, 0.4),
				rng.randf_range(-3, 3),
				rng.randf_range(0.01, 0.4),
				rng.randf_range(-3, 3)
			]
		Animation.TYPE_METHOD:
			return {"method": &"jump", "args": [rng.randi() % 10]}
		Animation.TYPE_AUDIO:
			return [0.0, rng.randf_range(0.0, 0.2)]
		Animation.TYPE_ANIMATION:
			return &"wave"
	if path.ends_with(":visible"):
		return rng.randf() < 0.5
	if path.ends_with(":a"):
		return rng.randf()
	return Vector2(rng.randf_range(-100, 100), rng.randf_range(-100, 100))


## One random operation (its numbers drawn now; tracks and keys are picked
## modulo what the clip has when it runs).
static func op(rng: RandomNumberGenerator, length: float) -> Dictionary:
	var total: int = 0
	for weight: int in OPS.values():
		total += weight
	var roll: int = rng.randi() % total
	var name: String = ""
	for key: String in OPS:
		roll -= OPS[key]
		if roll < 0:
			name = key
			break
	var out: Dictionary = {
		"op": name,
		"clip": 0 if rng.randf() < 0.75 else 1,
		"all": rng.randf() < 0.5,
		"scope":
		[rng.randi() % 8, rng.randi() % 8, rng.randi() % 8].slice(0, rng.randi_range(1, 3)),
		"snap": [0.0, 0.0, 1.0 / 30.0, 0.1][rng.randi() % 4],
		"keep": rng.randf() < 0.4,
		"restart": rng.randf() < 0.3,
		"track": rng.randi() % 8,
		"key": rng.randi() % 8,
	}
	match name:
		"pass":
			_map(rng, length, out)
			out["inb"] = rng.randf_range(0.0, 0.05) if rng.randf() < 0.2 else -1.0
		"beat":
			out["index"] = rng.randi() % 9 if rng.randf() < 0.95 else -1
			out["delta"] = rng.randf_range(-0.5, 0.5) * length
			out["into"] = [0, 0, 1, 2][rng.randi() % 4]
			out["clamp_zero"] = rng.randf() < 0.9
			out["reset"] = rng.randf() < 0.3
		"move_key":
			out["delta"] = rng.randf_range(-0.3, 0.3)
		"add_key":
			out["time"] = rng.randf_range(0.0, length)
		"edit_value":
			out["value"] = Vector2(rng.randf_range(-9, 9), 1.0)
		"rename":
			out["name"] = "Renamed%d" % (rng.randi() % 3)
		"reorder":
			out["to"] = rng.randi() % 8
		"add_track":
			out["spec"] = track(rng, length, rng.randi() % 3)
	return out


# A finalized map's tuples (op.s, op.p) of one of several shapes, and the
# source times where it holds (op.holds, sometimes with one it does not).
static func _map(rng: RandomNumberGenerator, length: float, out: Dictionary) -> void:
	var s: Array[float] = [0.0]
	var p: Array[float] = [0.0]
	var holds: Array[float] = []
	match rng.randi() % 4:
		0:
			s.append(length)
			p.append(length * rng.randf_range(0.3, 2.5))
		1:
			var a: float = rng.randf_range(0.05, 0.8) * length
			var b: float = rng.randf_range(a + 0.01, length)
			s.append(a)
			p.append(a)
			var pb: float = a + (b - a) * rng.randf_range(0.4, 2.5)
			if rng.randf() < 0.4:
				var h: float = (a + b) * 0.5
				var ph: float = a + (h - a) * (pb - a) / (b - a)
				s.append_array([h, h])
				p.append_array([ph, ph + rng.randf_range(0.05, 0.5)])
				pb += p[-1] - ph
				holds.append(h)
			s.append(b)
			p.append(pb)
			if b < length:
				s.append(length)
				p.append(pb + length - b)
		_:
			for i: int in rng.randi_range(1, 6):
				var ds: float = rng.randf_range(0.0, length / 2.0) if rng.randf() > 0.2 else 0.0
				if ds == 0.0:
					holds.append(s[-1])
				s.append(minf(length * 1.2, s[-1] + ds))
				p.append(p[-1] + rng.randf_range(0.02, length / 2.0))
	if rng.randf() < 0.05:
		holds.append(rng.randf_range(0.0, length))
	var distinct: Array[float] = []
	for h: float in holds:
		if not h in distinct:
			distinct.append(h)
	out["s"] = s
	out["p"] = p
	out["holds"] = distinct if rng.randf() < 0.6 else []


## The shortest sequence found that still fails (operations after the first
## failure dropped, then each operation, track and key tried away).
static func shrink(sequence: Dictionary, failed_at: int) -> Dictionary:
	var best: Dictionary = sequence.duplicate(true)
	best.ops = (best.ops as Array).slice(0, failed_at + 1)
	var changed: bool = true
	while changed:
		changed = false
		for i: int in range((best.ops as Array).size() - 1, -1, -1):
			var candidate: Dictionary = best.duplicate(true)
			(candidate.ops as Array).remove_at(i)
			if _fails(candidate):
				best = _cut(candidate)
				changed = true
		for c: int in 2:
			for t: int in range((best.clips[c].tracks as Array).size() - 1, -1, -1):
				var candidate: Dictionary = best.duplicate(true)
				(candidate.clips[c].tracks as Array).remove_at(t)
				if _fails(candidate):
					best = _cut(candidate)
					changed = true
			for t: int in (best.clips[c].tracks as Array).size():
				for k: int in range((best.clips[c].tracks[t].keys as Array).size() - 1, -1, -1):
					var candidate: Dictionary = best.duplicate(true)
					(candidate.clips[c].tracks[t].keys as Array).remove_at(k)
					if _fails(candidate):
						best = _cut(candidate)
						changed = true
	return best


## The sequence as lines a person can read and replay.
static func describe(sequence: Dictionary) -> String:
	var lines: PackedStringArray = PackedStringArray()
	for c: int in 2:
		var spec: Dictionary = sequence.clips[c]
		lines.append(
			"clip %d: length %s, step %s, loop %s" % [c, spec.length, spec.step, spec.loop]
		)
		for track: Dictionary in spec.tracks:
			lines.append(
				(
					"  track %s %s interp %s update %s raw %s: %s"
					% [track.type, track.path, track.interp, track.update, track.raw, track.keys]
				)
			)
	for i: int in (sequence.ops as Array).size():
		lines.append("  %d: %s" % [i, _op_text(sequence.ops[i])])
	return "\n".join(lines)


static func _op_text(op: Dictionary) -> String:
	var shown: Dictionary = {}
	for key: String in op:
		if key in ["op", "clip"]:
			continue
		shown[key] = op[key]
	return "%s clip %d %s" % [op.op, op.clip, JSON.stringify(shown)]


static func _fails(sequence: Dictionary) -> bool:
	var run: ModelRun = ModelRun.new()
	run.run(sequence)
	if not run.failure.is_empty():
		sequence["failed_at"] = run.failed_at
	return not run.failure.is_empty()


static func _cut(sequence: Dictionary) -> Dictionary:
	var out: Dictionary = sequence.duplicate(true)
	out.ops = (out.ops as Array).slice(0, int(sequence.get("failed_at", out.ops.size())) + 1)
	out.erase("failed_at")
	return out
