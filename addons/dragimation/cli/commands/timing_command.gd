extends RefCounted
## `timing FILE --animation A [--player P]`: the clip's kept timing as a time
## map file, every timing applied since its keys were authored, composed
## (the identity over the clip when none was). A retime from the command line
## records its timing as one from the editor does (retime_command.gd).

const CliArguments := preload("res://addons/dragimation/cli/cli_arguments.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/files/scene_animations.gd")


## The outcome's value is the JSON text to print.
static func run(args: CliArguments) -> DragimationOutcome:
	return SceneAnimations.with_entry(
		args.file,
		args.player,
		args.animation,
		false,
		func(_s: Dictionary, e: Dictionary) -> DragimationOutcome: return describe(e)
	)


## The composition of every timing applied to the animation of entry (an
## entry of SceneAnimations.open) since its keys were authored, as
## {"format": "dragimation-time-map", "version": 1, "source", "playback"}
## JSON text as the outcome's value.
static func describe(entry: Dictionary) -> DragimationOutcome:
	var animation: Animation = entry.animation
	var read: DragimationOutcome = DragimationTiming.read(animation)
	if read.is_ok() and not (read.value as DragimationTiming).is_empty():
		var checked: DragimationOutcome = (read.value as DragimationTiming).check(animation)
		if not checked.is_ok():
			read = checked
	if not read.is_ok():
		return read.with_context("'%s'" % entry.qualified)
	var timing: DragimationTiming = read.value
	return DragimationOutcome.ok(JSON.stringify(timing.to_time_map_file(), "", true, true))
