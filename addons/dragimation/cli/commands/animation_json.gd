extends RefCounted
## An animation as the plain data `inspect` prints.

const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const TYPES: PackedStringArray = TrackScope.TYPES
const INTERPOLATIONS: PackedStringArray = [
	"nearest", "linear", "cubic", "linear_angle", "cubic_angle"
]
const LOOP_MODES: PackedStringArray = ["none", "linear", "pingpong"]


## {"name", "library", "player", "length", "loop_mode", "step", "tracks": [...]}.
static func describe(entry: Dictionary) -> Dictionary:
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
