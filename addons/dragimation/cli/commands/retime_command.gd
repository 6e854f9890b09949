extends RefCounted
## `retime FILE --animation A --timemap MAP.json [--player P] [--out F
## [--force]] [--tracks GLOB] [--keep-length] [--inbetweens SECONDS]
## [--restart-timing]`: applies a saved time map to the animation, in place
## (keeping a backup) or to --out, and records it in the clip's kept timing
## as a retime from the editor is; locked, written through a checked
## temporary file and renamed into place (retime_writer.gd).

const CliArguments := preload("res://addons/dragimation/cli/cli_arguments.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/files/scene_animations.gd")
const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
const RetimeWriter := preload("res://addons/dragimation/cli/files/retime_writer.gd")
const FileNames := preload("res://addons/dragimation/cli/file_names.gd")
const FileLock := preload("res://addons/dragimation/cli/safety/file_lock.gd")
const RunFiles := preload("res://addons/dragimation/cli/safety/run_files.gd")
const WriteTarget := preload("res://addons/dragimation/cli/safety/write_target.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")
## The technique a command-line retime records.
const TECHNIQUE: String = "command line"
## What --out may be for each kind of input: the words for it, the extensions.
const TEXT_OR_BINARY: Dictionary = {
	"tscn": ["a scene", ["tscn", "scn"]],
	"scn": ["a scene", ["tscn", "scn"]],
	"tres": ["an animation resource", ["tres", "res"]],
	"res": ["an animation resource", ["tres", "res"]],
}


## The outcome's value is the JSON text to print: what was written, the keys
## moved, the backup kept and a note on the kept timing.
static func run(args: CliArguments) -> DragimationOutcome:
	var target: DragimationOutcome = _target(args)
	if not target.is_ok():
		return target
	var read: DragimationOutcome = _read_map(args.timemap)
	if not read.is_ok():
		return read
	var map: DragimationTimeMap = read.value
	var held: DragimationOutcome = FileLock.lock(target.value)
	if not held.is_ok():
		return held
	var result: DragimationOutcome = SceneAnimations.with_entry(
		args.file,
		args.player,
		args.animation,
		false,
		func(s: Dictionary, e: Dictionary) -> DragimationOutcome:
			return _retime_entry(args, target.value, map, s, e)
	)
	FileLock.unlock(held)
	return result


static func _retime_entry(
	args: CliArguments,
	target: String,
	map: DragimationTimeMap,
	source: Dictionary,
	entry: Dictionary
) -> DragimationOutcome:
	var animation: Animation = entry.animation
	var imported: bool = (
		source.imported or not DragimationRetimer.imported_source(animation).is_empty()
	)
	var section: Variant = null if imported else ResourceText.section_of(animation, source.path)
	var fits: DragimationOutcome = _may_retime(args, map, entry, imported, section)
	if not fits.is_ok():
		return fits
	if imported:
		animation = animation.duplicate(true)
	var result: DragimationOutcome = _retime_and_record(animation, map, args)
	if not result.is_ok():
		return result.with_context("%s, '%s'" % [args.file, entry.qualified])
	var in_place: bool = _in_place(args)
	var saved: DragimationOutcome = RetimeWriter.write(
		args.file, target, in_place, source, entry, animation, section
	)
	if not saved.is_ok():
		return saved
	var written: Dictionary = saved.value
	var note: Dictionary = {
		"animation": entry.qualified,
		"written": args.file if in_place else args.out,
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


# Retimes animation by map as args ask and records it in the animation's
# timing. The outcome's value is the PlannedPass; on failure the animation is untouched.
static func _retime_and_record(
	animation: Animation, map: DragimationTimeMap, args: CliArguments
) -> DragimationOutcome:
	var scope: PackedInt32Array = PackedInt32Array()
	if args.has("--tracks"):
		var glob: String = args.tracks
		scope = TrackScope.matching(animation, glob)
		if scope.is_empty():
			var none: String = (
				"no track of the animation matches --tracks '%s' "
				+ "(paths as `inspect` prints them)"
			)
			return DragimationOutcome.failed(ERR_DOES_NOT_EXIST, none % glob)
	var options: PassOptions = PassOptions.new()
	options.scope = scope
	options.technique = TECHNIQUE
	options.restart = args.restart_timing
	options.restart_how = "give --restart-timing"
	options.keep_length = args.keep_length
	if args.has("--inbetweens"):
		options.inbetweens = true
		options.inbetween_tolerance = args.inbetweens
	options.settings = {
		"timemap": args.timemap.get_file(),
		"tracks": args.tracks if args.has("--tracks") else "*",
		"keep_length": args.keep_length,
		"inbetweens": args.given("--inbetweens"),
	}
	var planned: DragimationOutcome = TimingPass.plan(animation, map, options)
	if not planned.is_ok():
		return planned
	var applied: DragimationOutcome = TimingPass.apply(animation, planned.value)
	if not applied.is_ok():
		return applied
	return planned


# Whether retime writes over FILE itself (no --out, or --out naming FILE).
static func _in_place(args: CliArguments) -> bool:
	return not args.has("--out") or FileNames.absolute(args.out) == FileNames.absolute(args.file)


# Where retime writes: the outcome's value is the absolute path.
static func _target(args: CliArguments) -> DragimationOutcome:
	var openable: DragimationOutcome = SceneAnimations.check_openable(args.file)
	if not openable.is_ok():
		return openable
	var input: String = FileNames.absolute(args.file)
	var kind: String = args.file.get_extension().to_lower()
	if _in_place(args):
		if kind in ["scn", "res"]:
			return (
				DragimationOutcome
				. failed(
					ERR_INVALID_PARAMETER,
					(
						(
							"%s is a binary file; Dragimation retimes only text files (.tscn, .tres) in "
							+ "place, so that nothing else in them changes; give --out NAME.%s for a "
							+ "retimed text copy"
						)
						% [args.file, "tscn" if kind == "scn" else "tres"]
					)
				)
			)
		if RunFiles.is_link(input):
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER,
				"%s is a symbolic link; retime the file it points to, or give --out" % args.file
			)
		return DragimationOutcome.ok(input)
	var allowed: Array = ["tres", "res"]
	var what: String = "an imported animation"
	if TEXT_OR_BINARY.has(kind):
		what = TEXT_OR_BINARY[kind][0]
		allowed = TEXT_OR_BINARY[kind][1]
	var writable: DragimationOutcome = WriteTarget.check(
		"--out", args.out, allowed, what, args.force
	)
	if not writable.is_ok():
		return writable
	return DragimationOutcome.ok(FileNames.absolute(args.out))


# Ok when entry can be retimed as args ask. section: the Animation's section
# in the file (ResourceText.section_of), null when it is stored elsewhere.
static func _may_retime(
	args: CliArguments, map: DragimationTimeMap, entry: Dictionary, imported: bool, section: Variant
) -> DragimationOutcome:
	var animation: Animation = entry.animation
	if imported and (_in_place(args) or args.out.get_extension() != "tres"):
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER,
			(
				(
					"'%s' belongs to the imported file %s and is read-only; "
					% [entry.qualified, args.file]
				)
				+ "give --out FILE.tres to write the retimed copy there"
			)
		)
	if not imported and section == null:
		var holder: String = (
			"the player %s" % entry.player_path if entry.player != null else "the resource"
		)
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER,
			(
				"'%s' of %s is stored in %s, not in %s; retime that file"
				% [entry.qualified, holder, animation.resource_path, args.file]
			)
		)
	var source: PackedFloat64Array = map.get_source()
	if source.is_empty() or source[0] < animation.length:
		return DragimationOutcome.ok()
	return DragimationOutcome.failed(
		ERR_INVALID_PARAMETER,
		(
			(
				"the time map %s starts at %s s of source time, past the end of '%s' in %s "
				+ "(%s s long); use a map recorded on this animation"
			)
			% [args.timemap, source[0], entry.qualified, args.file, animation.length]
		)
	)


# The time map file at path: the outcome's value is the map.
static func _read_map(path: String) -> DragimationOutcome:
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
		return DragimationOutcome.failed(err, map.get_error_message()).with_context(
			"time map %s" % path
		)
	return DragimationOutcome.ok(map)
