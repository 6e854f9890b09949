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

const AnimationJson := preload("res://addons/dragimation/cli/commands/animation_json.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/commands/scene_animations.gd")
const SafeWrite := preload("res://addons/dragimation/cli/files/safe_write.gd")
const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
const RetimeWriter := preload("res://addons/dragimation/cli/files/retime_writer.gd")
const LoadErrors := preload("res://addons/dragimation/cli/files/load_errors.gd")
const PathChart := preload("res://addons/dragimation/view/path_chart.gd")
# Kept timing (issue 15): the `timing` command and retime's --tracks,
# --inbetweens, --keep-length, --restart-timing.
const TimingCommand := preload("res://addons/dragimation/cli/commands/timing_command.gd")
const COMMANDS: PackedStringArray = ["inspect", "retime", "path", "timing"]
const VALUE_FLAGS: PackedStringArray = [
	"--player", "--animation", "--timemap", "--out", "--feature", "--png"
]
const SWITCHES: PackedStringArray = ["--force", "--keep-length", "--restart-timing"]
const TIMING_VALUE_FLAGS: PackedStringArray = ["--tracks", "--inbetweens"]
const TEXT_OR_BINARY: Dictionary = {
	"tscn": ["a scene", ["tscn", "scn"]],
	"scn": ["a scene", ["tscn", "scn"]],
	"tres": ["an animation resource", ["tres", "res"]],
	"res": ["an animation resource", ["tres", "res"]],
}


func _initialize() -> void:
	# The root joins the tree only after _initialize; sampling needs it there.
	_main.call_deferred()


func _main() -> void:
	# Scenes from other projects may name scripts this one lacks; that is not
	# what the command is about.
	ResourceLoader.set_abort_on_missing_resources(false)
	SceneAnimations.errors = LoadErrors.new()
	OS.add_logger(SceneAnimations.errors)
	var result: DragimationOutcome = _parse(OS.get_cmdline_user_args())
	if result.is_ok():
		var args: Dictionary = result.value
		match args.command:
			"inspect":
				result = _inspect(args)
			"retime":
				result = _retime(args)
			"path":
				result = _path(args)
			"timing":
				result = _timing(args)
	if not result.is_ok():
		_fail(result.message)
		return
	print(result.value)
	quit(0)


# Every command gives an outcome whose value is the JSON text to print.
func _inspect(args: Dictionary) -> DragimationOutcome:
	var opened: DragimationOutcome = SceneAnimations.open(args.file, args.get("--player", ""))
	if not opened.is_ok():
		return opened
	var source: Dictionary = opened.value
	var out: Array = []
	for entry: Dictionary in source.animations:
		if args.has("--animation") and entry.qualified != args["--animation"]:
			continue
		out.append(AnimationJson.describe(entry))
	SceneAnimations.close(source)
	if args.has("--animation") and out.is_empty():
		return _no_animation(args)
	return DragimationOutcome.ok(JSON.stringify({"animations": out}, "", true, true))


func _retime(args: Dictionary) -> DragimationOutcome:
	var problem: String = _require(args, ["--animation", "--timemap"])
	if problem.is_empty():
		problem = _check_target(args)
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	var read: DragimationOutcome = _read_map(args["--timemap"])
	if not read.is_ok():
		return read
	var map: DragimationTimeMap = read.value
	var held: DragimationOutcome = SafeWrite.lock(args.target)
	if not held.is_ok():
		return held
	var result: DragimationOutcome = _on_entry(
		args,
		false,
		func(s: Dictionary, e: Dictionary) -> DragimationOutcome:
			return _retime_entry(args, map, s, e)
	)
	SafeWrite.unlock(held)
	return result


func _retime_entry(
	args: Dictionary, map: DragimationTimeMap, source: Dictionary, entry: Dictionary
) -> DragimationOutcome:
	var animation: Animation = entry.animation
	var imported: bool = (
		source.imported or not DragimationRetimer.imported_source(animation).is_empty()
	)
	var section: Variant = null if imported else ResourceText.section_of(animation, source.path)
	var problem: String = _cannot_retime(args, map, entry, imported, section)
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	if imported:
		animation = animation.duplicate(true)
	var result: DragimationOutcome = TimingCommand.retime(animation, map, args)
	if not result.is_ok():
		return DragimationOutcome.failed(
			result.error, "%s, '%s': %s" % [args.file, entry.qualified, result.message]
		)
	var saved: DragimationOutcome = RetimeWriter.write(args, source, entry, animation, section)
	if not saved.is_ok():
		return saved
	var written: Dictionary = saved.value
	var note: Dictionary = {
		"animation": entry.qualified,
		"written": args.get("--out", args.file),
		"keys": result.value.plan.key_count,
		"backup": written.backup,
	}
	if written.unchanged:
		note["note"] = "the retime changes nothing; %s was left as it was" % args.file
	if imported:
		note["note"] = (
			"the import is read-only; the retimed animation was written to %s" % note.written
		)
	if not result.value.note.is_empty():
		note["timing"] = result.value.note
	return DragimationOutcome.ok(JSON.stringify(note, "", true, true))


# Why entry cannot be retimed as args ask, or "". section: the
# Animation's section in the file (ResourceText.section_of), null when it is
# stored elsewhere.
func _cannot_retime(
	args: Dictionary, map: DragimationTimeMap, entry: Dictionary, imported: bool, section: Variant
) -> String:
	var animation: Animation = entry.animation
	if imported and (not args.has("--out") or args["--out"].get_extension() != "tres"):
		return (
			"'%s' belongs to the imported file %s and is read-only; " % [entry.qualified, args.file]
			+ "give --out FILE.tres to write the retimed copy there"
		)
	if not imported and section == null:
		return (
			"'%s' of %s is stored in %s, not in %s; retime that file"
			% [entry.qualified, _player_label(entry), animation.resource_path, args.file]
		)
	return _map_fits(args, map, entry)


func _timing(args: Dictionary) -> DragimationOutcome:
	var problem: String = _require(args, ["--animation"])
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	return _on_entry(
		args,
		false,
		func(_s: Dictionary, e: Dictionary) -> DragimationOutcome: return TimingCommand.describe(e)
	)


func _path(args: Dictionary) -> DragimationOutcome:
	var problem: String = _require(args, ["--animation", "--feature"])
	if problem.is_empty() and args.has("--png"):
		problem = _check_new_file(args, "--png", ["png"], "a chart")
	if not problem.is_empty():
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, problem)
	return _on_entry(
		args,
		true,
		func(s: Dictionary, e: Dictionary) -> DragimationOutcome: return _path_entry(args, s, e)
	)


func _path_entry(args: Dictionary, source: Dictionary, entry: Dictionary) -> DragimationOutcome:
	var spec: String = args["--feature"]
	var feature: Node = source.root.get_node_or_null(NodePath(spec.get_slice(":", 0)))
	if feature == null:
		return DragimationOutcome.failed(
			ERR_DOES_NOT_EXIST, "no node '%s' in %s" % [spec.get_slice(":", 0), args.file]
		)
	var bone: int = -1
	if spec.contains(":"):
		bone = (
			(feature as Skeleton3D).find_bone(spec.get_slice(":", 1))
			if feature is Skeleton3D
			else -1
		)
		if bone < 0:
			return DragimationOutcome.failed(
				ERR_DOES_NOT_EXIST,
				"no bone '%s' on %s" % [spec.get_slice(":", 1), spec.get_slice(":", 0)]
			)
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		entry.player, entry.name, feature, bone
	)
	if not sampled.is_ok():
		return sampled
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
		var chart: DragimationOutcome = _write_png(
			args, PathChart.draw(sampled.times, sampled.points, step)
		)
		if not chart.is_ok():
			return chart
		out["png"] = args["--png"]
	return DragimationOutcome.ok(JSON.stringify(out, "", true, true))


# Opens FILE, finds --animation in it, runs action(source, entry) (which
# gives the command's outcome) and closes.
func _on_entry(args: Dictionary, in_tree: bool, action: Callable) -> DragimationOutcome:
	var opened: DragimationOutcome = SceneAnimations.open(
		args.file, args.get("--player", ""), in_tree
	)
	if not opened.is_ok():
		return opened
	var source: Dictionary = opened.value
	var result: DragimationOutcome = SceneAnimations.find(source, args["--animation"])
	if result.is_ok():
		result = (
			_no_animation(args) if result.value.is_empty() else action.call(source, result.value)
		)
	SceneAnimations.close(source)
	return result


func _no_animation(args: Dictionary) -> DragimationOutcome:
	return DragimationOutcome.failed(
		ERR_DOES_NOT_EXIST, "no animation named '%s' in %s" % [args["--animation"], args.file]
	)


# Where retime writes (args.target, absolute) and whether in place
# (args.in_place); "" or what is wrong with it.
func _check_target(args: Dictionary) -> String:
	var unopenable: String = SceneAnimations.unopenable(args.file)
	if not unopenable.is_empty():
		return unopenable
	var input: String = _absolute(args.file)
	var kind: String = args.file.get_extension().to_lower()
	if args.has("--out") and _absolute(args["--out"]) == input:
		args.erase("--out")
	args["in_place"] = not args.has("--out")
	args["target"] = input
	if args.in_place:
		if kind in ["scn", "res"]:
			return (
				(
					"%s is a binary file; Dragimation retimes only text files (.tscn, .tres) in "
					+ "place, so that nothing else in them changes; give --out NAME.%s for a "
					+ "retimed text copy"
				)
				% [args.file, "tscn" if kind == "scn" else "tres"]
			)
		if SafeWrite.is_link(input):
			return "%s is a symbolic link; retime the file it points to, or give --out" % args.file
		return ""
	var allowed: Array = ["tres", "res"]
	var what: String = "an imported animation"
	if TEXT_OR_BINARY.has(kind):
		what = TEXT_OR_BINARY[kind][0]
		allowed = TEXT_OR_BINARY[kind][1]
	var problem: String = _check_new_file(args, "--out", allowed, what)
	args["target"] = _absolute(args["--out"]) if problem.is_empty() else ""
	return problem


# "" when flag names a file that may be written: a name with an allowed
# extension, in a folder that exists, not an existing file unless --force.
func _check_new_file(args: Dictionary, flag: String, allowed: Array, what: String) -> String:
	var file: String = args[flag]
	if file.strip_edges().is_empty():
		return "%s needs a file name (it was given empty)" % flag
	var extension: String = file.get_extension().to_lower()
	if not extension in allowed:
		return (
			"%s must go to %s, not .%s (%s %s)"
			% [
				what,
				"/".join(allowed.map(func(e: String) -> String: return "." + e)),
				extension,
				flag,
				file
			]
		)
	var absolute: String = _absolute(file)
	if not DirAccess.dir_exists_absolute(absolute.get_base_dir()):
		return (
			"the folder %s of %s %s does not exist; create it first"
			% [absolute.get_base_dir(), flag, file]
		)
	if DirAccess.dir_exists_absolute(absolute):
		return "%s %s is a folder; give a file name" % [flag, file]
	if (
		(FileAccess.file_exists(absolute) or SafeWrite.is_link(absolute))
		and not args.has("--force")
	):
		return "%s %s already exists; give --force to replace it, or another name" % [flag, file]
	return ""


# Writes the chart with the same safety as a retime (lock, temp, check).
func _write_png(args: Dictionary, image: Image) -> DragimationOutcome:
	var target: String = _absolute(args["--png"])
	var data: PackedByteArray = image.save_png_to_buffer()
	var held: DragimationOutcome = SafeWrite.lock(target)
	if not held.is_ok():
		return held
	var written: DragimationOutcome = SafeWrite.write_file(
		target, data, PackedByteArray(), false, Callable()
	)
	SafeWrite.unlock(held)
	return written


# "" when map reaches into animation at all, or what is wrong.
func _map_fits(args: Dictionary, map: DragimationTimeMap, entry: Dictionary) -> String:
	var source: PackedFloat64Array = map.get_source()
	var length: float = (entry.animation as Animation).length
	if source.is_empty() or source[0] < length:
		return ""
	return (
		(
			"the time map %s starts at %s s of source time, past the end of '%s' in %s "
			+ "(%s s long); use a map recorded on this animation"
		)
		% [args["--timemap"], source[0], entry.qualified, args.file, length]
	)


func _player_label(entry: Dictionary) -> String:
	return "the player %s" % entry.player_path if entry.player != null else "the resource"


func _absolute(file: String) -> String:
	return ProjectSettings.globalize_path(SceneAnimations.localize(file)).simplify_path()


func _require(args: Dictionary, flags: Array) -> String:
	for flag: String in flags:
		if not args.has(flag):
			return "%s needs %s" % [args.command, flag]
	return ""


# The time map file at path: the outcome's value is the map.
func _read_map(path: String) -> DragimationOutcome:
	if not FileAccess.file_exists(path):
		return DragimationOutcome.failed(
			ERR_FILE_NOT_FOUND, "time map file %s does not exist" % path
		)
	var json: JSON = JSON.new()
	var parsed: Error = json.parse(FileAccess.get_file_as_string(path))
	if parsed != OK:
		return DragimationOutcome.failed(
			parsed,
			(
				"time map %s is not valid JSON (line %d: %s)"
				% [path, json.get_error_line(), json.get_error_message()]
			)
		)
	if typeof(json.data) != TYPE_DICTIONARY:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA, "time map %s is not a JSON object" % path
		)
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var err: Error = map.from_dictionary(json.data)
	if err != OK:
		return DragimationOutcome.failed(err, "time map %s: %s" % [path, map.get_error_message()])
	return DragimationOutcome.ok(map)


# The command line as {"command", "file", flag: value or true}.
func _parse(argv: PackedStringArray) -> DragimationOutcome:
	if argv.is_empty() or not argv[0] in COMMANDS:
		return _usage("usage: inspect|retime|path|timing FILE [options] (see tools/dev help)")
	var out: Dictionary = {"command": argv[0]}
	var i: int = 1
	while i < argv.size():
		var a: String = argv[i]
		if a in VALUE_FLAGS or a in TIMING_VALUE_FLAGS:
			if i + 1 >= argv.size():
				return _usage("%s needs a value" % a)
			out[a] = argv[i + 1]
			i += 2
		elif a in SWITCHES:
			out[a] = true
			i += 1
		elif a.begins_with("--"):
			return _usage("unknown option %s" % a)
		elif not out.has("file"):
			out["file"] = a
			i += 1
		else:
			return _usage("unexpected argument %s" % a)
	if not out.has("file"):
		return _usage("%s needs a FILE" % argv[0])
	return DragimationOutcome.ok(out)


func _usage(message: String) -> DragimationOutcome:
	return DragimationOutcome.failed(ERR_INVALID_PARAMETER, message)


func _fail(message: String) -> void:
	printerr("dragimation: " + " ".join(message.split("\n", false)))
	quit(1)
