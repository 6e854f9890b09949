class_name DragimationRetimePlan
extends DragimationOutcome
## A retime of one animation, computed by [method DragimationRetimer.plan]
## without touching it: the old and new time of every key of the tracks it
## retimes (and of every bezier key's handles), and the old and new length.
## [member error] is [constant OK] when it can be applied.

const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")

## One entry per track retimed, in track order; tracks left out of the
## retime's scope have none (their keys stay exactly).
var tracks: Array[TrackRetime] = []
## How many tracks the animation had when planned (a plan applies only to it).
var track_count: int = 0
## The animation's length before and after.
var old_length: float = 0.0
var new_length: float = 0.0
## Keys over all tracks.
var key_count: int = 0


## True when applying the plan changes a key, a handle or the length.
func moves() -> bool:
	if new_length != old_length:
		return true
	for entry: TrackRetime in tracks:
		if entry.moves():
			return true
	return false
