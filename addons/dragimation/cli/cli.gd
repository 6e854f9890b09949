extends SceneTree
## Dragimation's command line, run headless inside a Godot project that has
## the addon:
##   godot --headless --path PROJECT -s res://addons/dragimation/cli/cli.gd -- COMMAND ...
## (tools/dev inspect|retime|path wrap this). Commands:
##   inspect FILE [--player NODEPATH] [--animation NAME]
##   retime FILE --animation NAME --timemap MAP.json [--player NODEPATH] [--out FILE2]
##          [--tracks GLOB] [--keep-length] [--inbetweens SECONDS] [--restart-timing]
##   timing FILE --animation NAME [--player NODEPATH]
##   path FILE --animation NAME --feature NODEPATH[:bone] [--player NODEPATH] [--png OUT.png]
## JSON goes to stdout with sorted keys and floats that round-trip. On bad
## input the exit code is 1, one line goes to stderr, and no file changes.

const AnimationJson := preload("res://addons/dragimation/cli/animation_json.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/scene_animations.gd")
const SafeWrite := preload("res://addons/dragimation/cli/safe_write.gd")
const PathChart := preload("res://addons/dragimation/cli/path_chart.gd")
# Kept timing (issue 15): the `timing` command and retime's --tracks,
# --inbetweens, --keep-length, --restart-timing.
const TimingCommand := preload("res://addons/dragimation/cli/timing_command.gd")
const COMMANDS: PackedStringArray = ["inspect", "retime", "path", "timing"]
const VALUE_FLAGS: PackedStringArray = [
	"--player", "--animation", "--timemap", "--out", "--feature", "--png"
]
const TIMING_VALUE_FLAGS: PackedStringArray = ["--tracks", "--inbetweens"]
const SWITCHES: PackedStringArray = ["--keep-length", "--restart-timing"]

var _map_error: String = ""


func _initialize() -> void:
	# The root joins the tree only after _initialize; sampling needs it there.
	_main.call_deferred()


func _main() -> void:
	# Scenes from other projects may name scripts this one lacks; that is not
	# what the command is about.
	ResourceLoader.set_abort_on_missing_resources(false)
	var args: Dictionary = _parse(OS.get_cmdline_user_args())
	if args.has("error"):
		_fail(args.error)
		return
	var result: String = ""
	match args.command:
		"inspect":
			result = _inspect(args)
		"retime":
			result = _retime(args)
		"path":
			result = _path(args)
		"timing":
			result = _timing(args)
	if result.begins_with("error: "):
		_fail(result.substr(7))
		return
	print(result)
	quit(0)


func _inspect(args: Dictionary) -> String:
	var source: Dictionary = SceneAnimations.open(args.file, args.get("--player", ""))
	if source.has("error"):
		return "error: " + source.error
	var out: Array = []
	for entry: Dictionary in source.animations:
		if args.has("--animation") and entry.qualified != args["--animation"]:
			continue
		out.append(AnimationJson.describe(entry))
	SceneAnimations.close(source)
	if args.has("--animation") and out.is_empty():
		return "error: no animation named '%s' in %s" % [args["--animation"], args.file]
	return JSON.stringify({"animations": out}, "", true, true)


func _retime(args: Dictionary) -> String:
	var problem: String = _require(args, ["--animation", "--timemap"])
	var map: DragimationTimeMap = null
	if problem.is_empty():
		map = _read_map(args["--timemap"])
		problem = _map_error if map == null else ""
	if not problem.is_empty():
		return "error: " + problem
	return _on_entry(
		args,
		false,
		func(s: Dictionary, e: Dictionary) -> String: return _retime_entry(args, map, s, e)
	)


func _retime_entry(
	args: Dictionary, map: DragimationTimeMap, source: Dictionary, entry: Dictionary
) -> String:
	var animation: Animation = entry.animation
	var imported: bool = (
		source.imported or not DragimationRetimer.imported_source(animation).is_empty()
	)
	var out: String = args.get("--out", "")
	if imported and (out.is_empty() or out.get_extension() != "tres"):
		return (
			(
				"error: '%s' belongs to the imported file %s and is read-only; "
				% [entry.qualified, args.file]
			)
			+ "give --out FILE.tres to write the retimed copy there"
		)
	var own_file: String = animation.resource_path
	if not imported and own_file.get_extension() in ["tres", "res"] and own_file != source.path:
		return "error: '%s' lives in %s; retime that file" % [entry.qualified, own_file]
	if imported:
		animation = animation.duplicate(true)
	var result: Dictionary = TimingCommand.retime(animation, map, args)
	if not result.ok:
		return "error: " + result.error
	var written: String = ""
	if imported:
		written = SafeWrite.save(animation, out, false)
	else:
		var target: String = out if not out.is_empty() else args.file
		written = SafeWrite.save(SceneAnimations.resource_to_save(source), target, out.is_empty())
	if written.begins_with("error: "):
		return written
	var note: Dictionary = {
		"animation": entry.qualified, "written": written, "keys": result.plan.key_count
	}
	if imported:
		note["note"] = "the import is read-only; the retimed animation was written to %s" % written
	if not result.note.is_empty():
		note["timing"] = result.note
	return JSON.stringify(note, "", true, true)


func _timing(args: Dictionary) -> String:
	var problem: String = _require(args, ["--animation"])
	if not problem.is_empty():
		return "error: " + problem
	return _on_entry(
		args, false, func(_s: Dictionary, e: Dictionary) -> String: return TimingCommand.describe(e)
	)


func _path(args: Dictionary) -> String:
	var problem: String = _require(args, ["--animation", "--feature"])
	if not problem.is_empty():
		return "error: " + problem
	return _on_entry(
		args, true, func(s: Dictionary, e: Dictionary) -> String: return _path_entry(args, s, e)
	)


func _path_entry(args: Dictionary, source: Dictionary, entry: Dictionary) -> String:
	var spec: String = args["--feature"]
	var feature: Node = source.root.get_node_or_null(NodePath(spec.get_slice(":", 0)))
	if feature == null:
		return "error: no node '%s' in %s" % [spec.get_slice(":", 0), args.file]
	var bone: int = -1
	if spec.contains(":"):
		bone = (
			(feature as Skeleton3D).find_bone(spec.get_slice(":", 1))
			if feature is Skeleton3D
			else -1
		)
		if bone < 0:
			return "error: no bone '%s' on %s" % [spec.get_slice(":", 1), spec.get_slice(":", 0)]
	var sampled: Dictionary = DragimationPathSampler.sample(entry.player, entry.name, feature, bone)
	if not sampled.ok:
		return "error: " + sampled.error
	var animation: Animation = entry.animation
	var step: float = animation.step if animation.step > 0.0 else 1.0 / 30.0
	var points: Array = []
	for p: Vector3 in sampled.points:
		points.append([p.x, p.y, p.z])
	var out: Dictionary = {
		"animation": entry.qualified,
		"feature": spec,
		"times": Array(sampled.times),
		"points": points,
		"frame_step": step,
		"samples_per_second": DragimationPathSampler.DEFAULT_RATE,
	}
	if args.has("--png"):
		var chart: String = PathChart.write(args["--png"], sampled.times, sampled.points, step)
		if not chart.is_empty():
			return "error: " + chart
		out["png"] = args["--png"]
	return JSON.stringify(out, "", true, true)


# Opens FILE, finds --animation in it, runs action(source, entry) and closes.
func _on_entry(args: Dictionary, in_tree: bool, action: Callable) -> String:
	var source: Dictionary = SceneAnimations.open(args.file, args.get("--player", ""), in_tree)
	if source.has("error"):
		return "error: " + source.error
	var entry: Dictionary = SceneAnimations.find(source, args["--animation"])
	var result: String = ""
	if entry.is_empty():
		result = "error: no animation named '%s' in %s" % [args["--animation"], args.file]
	else:
		result = action.call(source, entry)
	SceneAnimations.close(source)
	return result


func _require(args: Dictionary, flags: Array) -> String:
	for flag: String in flags:
		if not args.has(flag):
			return "%s needs %s" % [args.command, flag]
	return ""


func _read_map(path: String) -> DragimationTimeMap:
	if not FileAccess.file_exists(path):
		_map_error = "time map file %s does not exist" % path
		return null
	var json: JSON = JSON.new()
	if json.parse(FileAccess.get_file_as_string(path)) != OK:
		_map_error = (
			"time map %s is not valid JSON (line %d: %s)"
			% [path, json.get_error_line(), json.get_error_message()]
		)
		return null
	if typeof(json.data) != TYPE_DICTIONARY:
		_map_error = "time map %s is not a JSON object" % path
		return null
	var map: DragimationTimeMap = DragimationTimeMap.new()
	if map.from_dictionary(json.data) != OK:
		_map_error = "time map %s: %s" % [path, map.get_error()]
		return null
	return map


func _parse(argv: PackedStringArray) -> Dictionary:
	if argv.is_empty() or not argv[0] in COMMANDS:
		return {"error": "usage: inspect|retime|path|timing FILE [options] (see tools/dev help)"}
	var out: Dictionary = {"command": argv[0]}
	var i: int = 1
	while i < argv.size():
		var a: String = argv[i]
		if a in VALUE_FLAGS or a in TIMING_VALUE_FLAGS:
			if i + 1 >= argv.size():
				return {"error": "%s needs a value" % a}
			out[a] = argv[i + 1]
			i += 2
		elif a in SWITCHES:
			out[a] = true
			i += 1
		elif a.begins_with("--"):
			return {"error": "unknown option %s" % a}
		elif not out.has("file"):
			out["file"] = a
			i += 1
		else:
			return {"error": "unexpected argument %s" % a}
	if not out.has("file"):
		return {"error": "%s needs a FILE" % argv[0]}
	return out


func _fail(message: String) -> void:
	printerr("dragimation: " + message)
	quit(1)
