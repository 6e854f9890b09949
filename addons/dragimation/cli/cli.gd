extends SceneTree
## Dragimation's command line, run headless inside a Godot project that has
## the addon:
##   godot --headless --path PROJECT -s res://addons/dragimation/cli/cli.gd -- COMMAND ...
## (tools/dev inspect|retime|path|timing wrap this). Commands (one file each
## in commands/, their arguments in cli_arguments.gd):
##   inspect FILE [--player NODEPATH] [--animation NAME]
##   retime FILE --animation NAME --timemap MAP.json [--player NODEPATH] [--out FILE2 [--force]]
##          [--tracks GLOB] [--keep-length] [--inbetweens SECONDS] [--restart-timing]
##   timing FILE --animation NAME [--player NODEPATH]
##   path FILE --animation NAME --feature NODEPATH[:bone] [--player NODEPATH]
##        [--png OUT.png [--force]]
## JSON goes to stdout with sorted keys and floats that round-trip. On bad
## input the exit code is 1, one line goes to stderr, and no file changes.

const CliArguments := preload("res://addons/dragimation/cli/cli_arguments.gd")
const InspectCommand := preload("res://addons/dragimation/cli/commands/inspect_command.gd")
const RetimeCommand := preload("res://addons/dragimation/cli/commands/retime_command.gd")
const PathCommand := preload("res://addons/dragimation/cli/commands/path_command.gd")
const TimingCommand := preload("res://addons/dragimation/cli/commands/timing_command.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/files/scene_animations.gd")
const LoadErrors := preload("res://addons/dragimation/cli/files/load_errors.gd")


func _initialize() -> void:
	# The root joins the tree only after _initialize; sampling needs it there.
	_main.call_deferred()


func _main() -> void:
	# Scenes from other projects may name scripts this one lacks; that is not
	# what the command is about.
	ResourceLoader.set_abort_on_missing_resources(false)
	SceneAnimations.errors = LoadErrors.new()
	OS.add_logger(SceneAnimations.errors)
	var result: DragimationOutcome = CliArguments.parse(OS.get_cmdline_user_args())
	if result.is_ok():
		var args: CliArguments = result.value
		match args.command:
			"inspect":
				result = InspectCommand.run(args)
			"retime":
				result = RetimeCommand.run(args)
			"path":
				result = PathCommand.run(args)
			"timing":
				result = TimingCommand.run(args)
	if not result.is_ok():
		_fail(result.message)
		return
	print(result.value)
	quit(0)


# The one line on stderr that says why nothing was done.
func _fail(message: String) -> void:
	printerr("dragimation: " + " ".join(message.split("\n", false)))
	quit(1)
