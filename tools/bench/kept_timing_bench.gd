extends SceneTree
## The kept timing's size and the command line's time with it, run by
## `tools/dev bench`: how much a 5 s drag at 1000 Hz adds to a scene file,
## ten of them, one of 50,000 events, the size at 120 Hz against 1000 Hz, and
## `retime`'s time on a scene timed once against one timed ten times, and
## `retime` on a one-hour clip (ten tracks keyed every second) with a 240 Hz
## map of 864,000 tuples that no simplification can shorten (its playback
## steps vary by half their size at random), twice in place, and `retime` on
## a minute of 1000 value tracks of 1000 keys each (1e6 keys). Each
## figure is printed with its target and met or missed, and written to
## build/bench/kept_timing.json. The command line is timed only when
## DRAGIMATION_GODOT names the Godot to run it with (tools/dev sets it).

const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const OUT: String = "res://build/bench/kept_timing"
## Wall clock per pass (s) and events per second of the drags.
const DRAG_SECONDS: float = 5.0
const RATE: float = 1000.0
## The hand: tremor (px, correlated over TREMOR_S seconds) and jitter (px,
## Gaussian, per event), as the quality benchmark's human-like performer.
const TREMOR_PX: float = 1.0
const TREMOR_S: float = 0.05
const JITTER_PX: float = 0.5
## The one-hour clip: its length (s), tracks, and its map's rate (tuples a
## second).
const HOUR_SECONDS: int = 3600
const HOUR_TRACKS: int = 10
const HOUR_RATE: int = 240
## The clip of a million keys: its length (s), tracks and keys per track.
const MILLION_SECONDS: int = 60
const MILLION_TRACKS: int = 1000
const MILLION_KEYS_PER_TRACK: int = 1000

var _rng: RandomNumberGenerator = RandomNumberGenerator.new()


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	_rng.seed = 5
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path(OUT))
	var results: Dictionary = {}
	var lines: PackedStringArray = PackedStringArray()
	var scene: Node = _scene()
	root.add_child(scene)
	var empty: int = _saved_size(scene, "empty")
	var maps: Array[DragimationTimeMap] = []
	var one: int = _bytes_added(scene, empty, "one_pass", 1, RATE, DRAG_SECONDS, true, maps)
	var raw: int = (
		var_to_str(maps[0].get_source()).length() + var_to_str(maps[0].get_playback()).length()
	)
	var ten: int = _bytes_added(scene, empty, "ten_passes", 9, RATE)
	results["scene_bytes"] = empty
	results["one_drag_bytes"] = one
	results["one_drag_map_unsimplified_bytes"] = raw
	results["ten_drags_bytes"] = ten
	lines.append(_line("a 5 s drag at 1000 Hz adds", one, 8 * 1024))
	lines.append(
		(
			"  (its unsimplified map alone, as the first format kept each pass: %.1f KB, %.0fx)"
			% [raw / 1024.0, float(raw) / maxf(1.0, one)]
		)
	)
	lines.append(_line("ten such drags add", ten, 40 * 1024))
	scene.queue_free()
	var long: int = _bytes_added_to_new("long_empty", "long", RATE, 50.0)
	results["fifty_thousand_events_bytes"] = long
	lines.append(_line("a 50,000-event pass adds", long, 16 * 1024))
	var rates: Array[int] = []
	for rate: float in [120.0, 1000.0]:
		_rng.seed = 9
		rates.append(_bytes_added_to_new("rate", "rate", rate))
	var smooth: Array[int] = []
	for rate: float in [120.0, 1000.0]:
		smooth.append(_bytes_added_to_new("smooth", "smooth", rate, DRAG_SECONDS, false))
	results["smooth_hand_bytes_120_hz"] = smooth[0]
	results["smooth_hand_bytes_1000_hz"] = smooth[1]
	(
		lines
		. append(
			(
				"  (a smooth hand, no tremor, no jitter, no pixels: %.1f KB at 120 Hz, %.1f KB at 1000 Hz)"
				% [smooth[0] / 1024.0, smooth[1] / 1024.0]
			)
		)
	)
	var growth: float = float(rates[1]) / float(rates[0])
	results["bytes_120_hz"] = rates[0]
	results["bytes_1000_hz"] = rates[1]
	lines.append(
		(
			"the same drag at 1000 Hz against 120 Hz: %d / %d bytes = %.2fx (target <= 1.2x): %s"
			% [rates[1], rates[0], growth, "met" if growth <= 1.2 else "missed"]
		)
	)
	lines.append_array(_command_line(results))
	lines.append_array(_one_hour(results))
	lines.append_array(_million_keys(results))
	for line: String in lines:
		print(line)
	var file: FileAccess = FileAccess.open("res://build/bench/kept_timing.json", FileAccess.WRITE)
	file.store_string(JSON.stringify(results, "  ", true))
	file.close()
	print("wrote build/bench/kept_timing.json")
	quit(0)


# A ball bouncing on a 2.5 s clip, with the tracks a small character has
# (position, rotation, scale, a bezier curve), each keyed on its beats.
func _scene() -> Node:
	var root_node: Node2D = Node2D.new()
	root_node.name = "Root"
	var ball: Node2D = Node2D.new()
	ball.name = "Ball"
	root_node.add_child(ball)
	ball.owner = root_node
	var player: AnimationPlayer = AnimationPlayer.new()
	player.name = "Player"
	root_node.add_child(player)
	player.owner = root_node
	var a: Animation = Animation.new()
	a.length = 2.5
	var position: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(position, "Ball:position")
	var rotation: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(rotation, "Ball:rotation")
	var scale: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(scale, "Ball:scale")
	var curve: int = a.add_track(Animation.TYPE_BEZIER)
	a.track_set_path(curve, "Ball:modulate:a")
	for i: int in 6:
		var t: float = 0.5 * i
		a.track_insert_key(position, t, Vector2(100 + 100 * i, 400 - 250 * (i % 2)))
		a.track_insert_key(rotation, t, 0.4 * i)
		a.track_insert_key(scale, t, Vector2.ONE * (1.0 + 0.2 * (i % 2)))
		a.bezier_track_insert_key(curve, t, float(i % 2), Vector2(-0.1, 0), Vector2(0.1, 0))
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"bounce", a)
	player.add_animation_library(&"", library)
	return root_node


# A drag of the ball's path lasting seconds, a mouse at rate events per
# second: the hand eases in and out along the path with correlated tremor
# (TREMOR_PX over TREMOR_S) and a little jitter, the pointer reports whole
# pixels and sends nothing until it has moved one; not shaky: exactly on the
# path at every event.
func _drag(scene: Node, seconds: float, rate: float, shaky: bool = true) -> DragimationTimeMap:
	var player: AnimationPlayer = scene.get_node("Player")
	var animation: Animation = player.get_animation(&"bounce")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		player, &"bounce", scene.get_node("Ball")
	)
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in sampled.points:
		screen.append(Vector2(p.x, p.y))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.setup(sampled.times, screen)
	var length: float = animation.length
	drag.begin(screen[0], 0.0, 0.0)
	var events: int = int(seconds * rate)
	var tremor: Vector2 = Vector2.ZERO
	var keep: float = exp(-1.0 / (rate * TREMOR_S))
	var last: Vector2 = screen[0].round()
	for e: int in range(1, events + 1):
		var u: float = float(e) / events
		var s: float = length * (u - sin(TAU * u) / TAU)
		var shake: Vector2 = Vector2(_rng.randfn(0.0, 1.0), _rng.randfn(0.0, 1.0))
		tremor = tremor * keep + shake * TREMOR_PX * sqrt(1.0 - keep * keep)
		var jitter: Vector2 = Vector2(_rng.randfn(0.0, JITTER_PX), _rng.randfn(0.0, JITTER_PX))
		var at: Vector2 = _point_at(sampled.times, screen, s)
		if shaky:
			at = (at + tremor + jitter).round()
		if at != last:
			last = at
			drag.motion(at, u * seconds)
	var map: DragimationTimeMap = drag.finish(0.0, length)
	if map == null:
		push_error("the bench's drag failed: " + drag.failure().message)
	return map


func _point_at(times: PackedFloat64Array, points: PackedVector2Array, s: float) -> Vector2:
	var i: int = clampi(times.bsearch(s), 1, times.size() - 1)
	var u: float = clampf((s - times[i - 1]) / maxf(1e-9, times[i] - times[i - 1]), 0.0, 1.0)
	return points[i - 1].lerp(points[i], u)


func _pass(scene: Node, map: DragimationTimeMap) -> void:
	var animation: Animation = (scene.get_node("Player") as AnimationPlayer).get_animation(
		&"bounce"
	)
	var planned: DragimationOutcome = TimingPass.plan(animation, map)
	if not planned.is_ok():
		push_error("the bench's pass was refused: " + planned.message)
		return
	TimingPass.apply(animation, planned.value)


# What passes more drags of seconds at rate (shaky: see _drag) add to
# scene: its bytes saved as name after them less empty, its bytes before any
# pass. The maps passed are appended to maps.
func _bytes_added(
	scene: Node,
	empty: int,
	name: String,
	passes: int,
	rate: float,
	seconds: float = DRAG_SECONDS,
	shaky: bool = true,
	maps: Array[DragimationTimeMap] = []
) -> int:
	for i: int in passes:
		var map: DragimationTimeMap = _drag(scene, seconds, rate, shaky)
		maps.append(map)
		_pass(scene, map)
	return _saved_size(scene, name) - empty


# What one drag of seconds at rate adds to a new scene, saved as empty_name
# before it and as name after it.
func _bytes_added_to_new(
	empty_name: String, name: String, rate: float, seconds: float = DRAG_SECONDS, shaky: bool = true
) -> int:
	var scene: Node = _scene()
	root.add_child(scene)
	var added: int = _bytes_added(
		scene, _saved_size(scene, empty_name), name, 1, rate, seconds, shaky
	)
	scene.queue_free()
	return added


# The scene saved as a .tscn at path.
func _save(scene: Node, path: String) -> void:
	var packed: PackedScene = PackedScene.new()
	packed.pack(scene)
	ResourceSaver.save(packed, path)


# The scene saved as a .tscn (its bytes).
func _saved_size(scene: Node, name: String) -> int:
	var path: String = "%s/%s.tscn" % [OUT, name]
	_save(scene, path)
	return FileAccess.get_file_as_bytes(path).size()


func _line(what: String, bytes: int, target: int) -> String:
	return (
		"%s %.1f KB to the scene (target <= %d KB): %s"
		% [what, bytes / 1024.0, target / 1024, "met" if bytes <= target else "missed"]
	)


# What runs `retime` (with this project's Godot) on animation of the scene
# at scene_path with the map at map_path.
func _retime_args(scene_path: String, animation: String, map_path: String) -> PackedStringArray:
	return PackedStringArray(
		[
			"--headless",
			"--path",
			ProjectSettings.globalize_path("res://"),
			"-s",
			"res://addons/dragimation/cli/cli.gd",
			"--",
			"retime",
			scene_path,
			"--animation",
			animation,
			"--timemap",
			map_path,
		]
	)


# `retime` on the scene timed once and the one timed ten times, best of
# three runs each, and their ratio.
func _command_line(results: Dictionary) -> PackedStringArray:
	var godot: String = OS.get_environment("DRAGIMATION_GODOT")
	if godot.is_empty():
		return PackedStringArray(["command line: not timed (DRAGIMATION_GODOT is not set)"])
	var map_path: String = ProjectSettings.globalize_path(OUT + "/retime_map.json")
	var file: FileAccess = FileAccess.open(map_path, FileAccess.WRITE)
	file.store_string(
		JSON.stringify(
			{
				"format": "dragimation-time-map",
				"version": 1,
				"source": [0.0, 10.0],
				"playback": [0.0, 11.0]
			}
		)
	)
	file.close()
	var seconds: Array[float] = []
	for name: String in ["one_pass", "ten_passes"]:
		var best: float = INF
		for i: int in 3:
			var scene_path: String = ProjectSettings.globalize_path("%s/%s.tscn" % [OUT, name])
			var out_path: String = ProjectSettings.globalize_path(
				"%s/%s_retimed.tscn" % [OUT, name]
			)
			var args: PackedStringArray = (
				_retime_args(scene_path, "bounce", map_path)
				+ PackedStringArray(["--out", out_path, "--force"])
			)
			var output: Array = []
			var t0: int = Time.get_ticks_usec()
			var code: int = OS.execute(godot, args, output, true)
			var took: float = (Time.get_ticks_usec() - t0) / 1e6
			if code != 0:
				return PackedStringArray(["command line: retime failed: %s" % [output]])
			best = minf(best, took)
		seconds.append(best)
	var ratio: float = seconds[1] / seconds[0]
	results["retime_one_pass_s"] = seconds[0]
	results["retime_ten_passes_s"] = seconds[1]
	results["retime_ten_over_one"] = ratio
	return PackedStringArray(
		[
			(
				(
					"retime on a scene timed ten times against once: %.2f s / %.2f s = %.2fx "
					+ "(target <= 1.2x, the time does not grow with the passes): %s"
				)
				% [seconds[1], seconds[0], ratio, "met" if ratio <= 1.2 else "missed"]
			)
		]
	)


# `retime` on a one-hour clip with a 240 Hz map, twice in place, each timed
# and its peak memory taken (by /usr/bin/time), against 3 s and 300 MB.
func _one_hour(results: Dictionary) -> PackedStringArray:
	var godot: String = OS.get_environment("DRAGIMATION_GODOT")
	if godot.is_empty() or not FileAccess.file_exists("/usr/bin/time"):
		return PackedStringArray(
			["one-hour clip: not timed (no DRAGIMATION_GODOT or /usr/bin/time)"]
		)
	var scene_path: String = ProjectSettings.globalize_path(OUT + "/hour.tscn")
	var map_path: String = ProjectSettings.globalize_path(OUT + "/hour_map.json")
	for old: String in DirAccess.get_files_at(OUT):
		if old.begins_with("hour"):
			DirAccess.remove_absolute(ProjectSettings.globalize_path(OUT + "/" + old))
	var hour: Node = _hour_scene()
	_save(hour, scene_path)
	hour.free()
	var n: int = HOUR_SECONDS * HOUR_RATE + 1
	var source: PackedFloat64Array = PackedFloat64Array()
	var playback: PackedFloat64Array = PackedFloat64Array()
	source.resize(n)
	playback.resize(n)
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 3
	for i: int in n:
		source[i] = float(i) / HOUR_RATE
		if i > 0:
			playback[i] = playback[i - 1] + 1.1 / HOUR_RATE * rng.randf_range(0.5, 1.5)
	_write_map(map_path, Array(source), Array(playback))
	var lines: PackedStringArray = PackedStringArray()
	for pass_name: String in ["first", "second"]:
		var run: Dictionary = _timed(godot, _retime_args(scene_path, "hour", map_path))
		if run.has("failed"):
			return PackedStringArray(["one-hour clip: retime failed: %s" % [run.failed]])
		var seconds: float = run.seconds
		var megabytes: float = run.megabytes
		results["hour_%s_pass_s" % pass_name] = seconds
		results["hour_%s_pass_mb" % pass_name] = megabytes
		results["hour_%s_pass_scene_bytes" % pass_name] = (
			FileAccess.get_file_as_bytes(scene_path).size()
		)
		var met: bool = seconds <= 3.0 and megabytes <= 300.0
		lines.append(
			(
				(
					"a one-hour clip with a 240 Hz map, the %s pass: %.1f s and %.0f MB, "
					+ "the scene %.1f MB (target <= 3 s and <= 300 MB): %s"
				)
				% [
					pass_name,
					seconds,
					megabytes,
					results["hour_%s_pass_scene_bytes" % pass_name] / 1048576.0,
					"met" if met else "missed"
				]
			)
		)
	return lines


# `retime` on the clip of a million keys with a map of 200 tuples whose pace
# varies, timed with its peak memory (by /usr/bin/time), against 2 s and
# 150 MB.
func _million_keys(results: Dictionary) -> PackedStringArray:
	var godot: String = OS.get_environment("DRAGIMATION_GODOT")
	if godot.is_empty() or not FileAccess.file_exists("/usr/bin/time"):
		return PackedStringArray(
			["a million keys: not timed (no DRAGIMATION_GODOT or /usr/bin/time)"]
		)
	var scene_path: String = ProjectSettings.globalize_path(OUT + "/million.tscn")
	var map_path: String = ProjectSettings.globalize_path(OUT + "/million_map.json")
	var out_path: String = ProjectSettings.globalize_path(OUT + "/million_retimed.tscn")
	var scene: Node = _million_scene()
	_save(scene, scene_path)
	scene.free()
	var source: Array = []
	var playback: Array = []
	var p: float = 0.0
	for i: int in 201:
		source.append(MILLION_SECONDS * i / 200.0)
		playback.append(p)
		p += 0.3 + 0.2 * sin(i * 0.1) * sin(i * 0.1)
	_write_map(map_path, source, playback)
	var run: Dictionary = _timed(
		godot,
		(
			_retime_args(scene_path, "million", map_path)
			+ PackedStringArray(["--out", out_path, "--force"])
		)
	)
	if run.has("failed"):
		return PackedStringArray(["a million keys: retime failed: %s" % [run.failed]])
	# The floor: Godot opening the same scene and saving it, nothing else.
	var floor_run: Dictionary = _timed(
		godot,
		PackedStringArray(
			[
				"--headless",
				"--path",
				ProjectSettings.globalize_path("res://"),
				"-s",
				"res://tools/bench/load_and_save.gd",
				"--",
				scene_path,
				ProjectSettings.globalize_path(OUT + "/million_resaved.tscn"),
			]
		)
	)
	if floor_run.has("failed"):
		return PackedStringArray(["a million keys: Godot's load and save failed"])
	var seconds: float = run.seconds
	var megabytes: float = run.megabytes
	results["million_keys_s"] = seconds
	results["million_keys_mb"] = megabytes
	results["million_load_save_s"] = floor_run.seconds
	results["million_load_save_mb"] = floor_run.megabytes
	return PackedStringArray(
		[
			(
				"retime on 1e6 keys over 1000 tracks: %.2f s and %.0f MB (target <= 2 s and <= 150 MB): %s"
				% [seconds, megabytes, "met" if seconds <= 2.0 and megabytes <= 150.0 else "missed"]
			),
			(
				(
					"  Godot alone opening that scene and saving it: %.2f s and %.0f MB"
					+ " (the retime %.1fx its time, %.1fx its memory; the retime also loads"
					+ " what it wrote, to check it)"
				)
				% [
					floor_run.seconds,
					floor_run.megabytes,
					seconds / floor_run.seconds,
					megabytes / floor_run.megabytes
				]
			),
		]
	)


# MILLION_TRACKS value tracks of MILLION_KEYS_PER_TRACK keys over
# MILLION_SECONDS.
func _million_scene() -> Node:
	var a: Animation = Animation.new()
	a.length = MILLION_SECONDS
	var times: PackedFloat32Array = PackedFloat32Array()
	var transitions: PackedFloat32Array = PackedFloat32Array()
	var values: Array = []
	for k: int in MILLION_KEYS_PER_TRACK:
		times.append(MILLION_SECONDS * (k + 0.5) / MILLION_KEYS_PER_TRACK)
		transitions.append(1.0)
		values.append(float(k % 7))
	for t: int in MILLION_TRACKS:
		var track: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(track, NodePath("Root:meta_%d" % t))
		a.set(
			"tracks/%d/keys" % track,
			{"times": times, "transitions": transitions, "values": values, "update": 0}
		)
	return _clip_scene(a, &"million")


# A one-hour clip of HOUR_TRACKS value tracks keyed every second.
func _hour_scene() -> Node:
	var a: Animation = Animation.new()
	a.length = HOUR_SECONDS
	var times: PackedFloat32Array = PackedFloat32Array()
	var transitions: PackedFloat32Array = PackedFloat32Array()
	for k: int in HOUR_SECONDS + 1:
		times.append(k)
		transitions.append(1.0)
	for t: int in HOUR_TRACKS:
		var track: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(track, NodePath("Root:position:x" if t == 0 else "Root:meta_%d" % t))
		var values: Array = []
		for k: int in HOUR_SECONDS + 1:
			values.append(float((k * (t + 1)) % 7))
		a.set(
			"tracks/%d/keys" % track,
			{"times": times, "transitions": transitions, "values": values, "update": 0}
		)
	return _clip_scene(a, &"hour")


# A scene of a Root with a Player whose library holds animation a as name.
func _clip_scene(a: Animation, name: StringName) -> Node:
	var root_node: Node2D = Node2D.new()
	root_node.name = "Root"
	var player: AnimationPlayer = AnimationPlayer.new()
	player.name = "Player"
	root_node.add_child(player)
	player.owner = root_node
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(name, a)
	player.add_animation_library(&"", library)
	return root_node


# A time map file for the command line (every number at full precision).
func _write_map(path: String, source: Array, playback: Array) -> void:
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	file.store_string(
		JSON.stringify(
			{
				"format": "dragimation-time-map",
				"version": 1,
				"source": source,
				"playback": playback
			},
			"",
			false,
			true
		)
	)
	file.close()


# Runs godot with args under /usr/bin/time: {"seconds", "megabytes" (peak
# resident)}, or {"failed": its output} when it fails.
func _timed(godot: String, args: PackedStringArray) -> Dictionary:
	var output: Array = []
	var code: int = OS.execute(
		"/usr/bin/time", PackedStringArray(["-f", "%e %M", godot]) + args, output, true
	)
	var last: PackedStringArray = (str(output[0]) if output.size() > 0 else "").strip_edges().split(
		"\n"
	)
	var figures: PackedStringArray = last[last.size() - 1].split(" ")
	if code != 0 or figures.size() != 2:
		return {"failed": output}
	return {"seconds": figures[0].to_float(), "megabytes": figures[1].to_float() / 1024.0}
