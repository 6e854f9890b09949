extends RefCounted
## The command line's side of a kept timing: `timing` prints an animation's
## timing as a time-map file, and `retime` goes through here so that a retime
## from the command line is recorded like one from the editor, optionally
## over some tracks (--tracks GLOB), keeping a loop's length (--keep-length)
## and adding acted in-betweens (--inbetweens TOLERANCE, in seconds).

const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
## The technique a command-line retime records.
const TECHNIQUE: String = "command line"


## `timing FILE --animation A`: the composition of every timing applied to
## the animation since its keys were authored, as {"format":
## "dragimation-time-map", "version": 1, "source", "playback"} JSON text as
## the outcome's value (the identity over the clip when none was).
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


## Retimes animation by map as `retime` asks (args: the parsed command line)
## and records it in the animation's timing. The outcome's value is the
## PlannedPass; on failure the animation is untouched.
static func retime(
	animation: Animation, map: DragimationTimeMap, args: Dictionary
) -> DragimationOutcome:
	var scope: PackedInt32Array = PackedInt32Array()
	if args.has("--tracks"):
		var glob: String = args["--tracks"]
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
	options.restart = args.has("--restart-timing")
	options.restart_how = "give --restart-timing"
	options.keep_length = args.has("--keep-length")
	if args.has("--inbetweens"):
		var text: String = args["--inbetweens"]
		if not text.is_valid_float() or not is_finite(text.to_float()) or text.to_float() < 0.0:
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER,
				(
					"--inbetweens needs a tolerance of 0 or more seconds of source time, not '%s'"
					% text
				)
			)
		options.inbetweens = true
		options.inbetween_tolerance = text.to_float()
	options.settings = {
		"timemap": String(args.get("--timemap", "")).get_file(),
		"tracks": args.get("--tracks", "*"),
		"keep_length": args.has("--keep-length"),
		"inbetweens": args.get("--inbetweens", ""),
	}
	var planned: DragimationOutcome = TimingPass.plan(animation, map, options)
	if not planned.is_ok():
		return planned
	var applied: DragimationOutcome = TimingPass.apply(animation, planned.value)
	if not applied.is_ok():
		return applied
	return planned
