extends RefCounted
## `inspect FILE [--player P] [--animation A]`: the file's animations (or the
## one named) as JSON, keys sorted: each animation's name, library, player,
## length, loop mode, step and tracks (path, type, interpolation, key times
## and transitions).

const CliArguments := preload("res://addons/dragimation/cli/cli_arguments.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/files/scene_animations.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const TYPES: PackedStringArray = TrackScope.TYPES
const INTERPOLATIONS: PackedStringArray = [
	"nearest", "linear", "cubic", "linear_angle", "cubic_angle"
]
const LOOP_MODES: PackedStringArray = ["none", "linear", "pingpong"]


## The outcome's value is the JSON text to print.
static func run(args: CliArguments) -> DragimationOutcome:
	var opened: DragimationOutcome = SceneAnimations.open(args.file, args.player)
	if not opened.is_ok():
		return opened
	var source: Dictionary = opened.value
	var out: Array = []
	for entry: Dictionary in source.animations:
		if args.has("--animation") and entry.qualified != args.animation:
			continue
		out.append(_describe(entry))
	SceneAnimations.close(source)
	if args.has("--animation") and out.is_empty():
		return SceneAnimations.no_animation(args.animation, args.file)
	return DragimationOutcome.ok(JSON.stringify({"animations": out}, "", true, true))


# An animation (an entry of SceneAnimations.open) as the plain data
# `inspect` prints: {"name", "library", "player", "length", "loop_mode",
# "step", "tracks": [...]}.
static func _describe(entry: Dictionary) -> Dictionary:
	var a: Animation = entry.animation
	var tracks: Array = []
	for t: int in a.get_track_count():
		var times: Array = []
		var transitions: Array = []
		for k: int in a.track_get_key_count(t):
			times.append(a.track_get_key_time(t, k))
			transitions.append(a.track_get_key_transition(t, k))
		(
			tracks
			. append(
				{
					"path": str(a.track_get_path(t)),
					"type": TYPES[a.track_get_type(t)],
					"interpolation": INTERPOLATIONS[a.track_get_interpolation_type(t)],
					"times": times,
					"transitions": transitions,
				}
			)
		)
	return {
		"name": entry.qualified,
		"library": entry.library,
		"player": entry.player_path,
		"length": a.length,
		"loop_mode": LOOP_MODES[a.loop_mode],
		"step": a.step,
		"tracks": tracks,
	}
