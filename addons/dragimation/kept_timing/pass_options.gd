extends RefCounted
## What a timing pass is asked to do (TimingPass.plan): which tracks, what to
## record, and the options every front end shares (snap, the loop's length,
## acted in-betweens, held poses, restarting a timing changed by hand).

## The tracks timed (indices in the animation planned on; empty: all).
var scope: PackedInt32Array = PackedInt32Array()
## How the timing was made, and its settings, as the pass list shows them.
var technique: String = "retime"
var settings: Dictionary = {}
## Snap the keys the timing moves (and the length) to this step (s; 0: off).
var snap_step: float = 0.0
## Keep the clip's length (TimeMapOps.keep_length: what follows the acted
## part absorbs the change).
var keep_length: bool = false
## Add acted in-betweens (InbetweenKeys) where the acting departs from the
## interpolation by more than inbetween_tolerance (s of source time),
## checked at frames of inbetween_step (s; 0: the clip's step, or 1/30 s).
var inbetweens: bool = false
var inbetween_tolerance: float = 0.0
var inbetween_step: float = 0.0
## Source times where the map holds a pose to key as held poses (HeldPoses).
var holds: PackedFloat64Array = PackedFloat64Array()
## When the keys were changed by hand since the kept timing: drop that
## timing and start a new one from the keys as they are (otherwise that is
## refused, so that a reset stays exact). restart_how: how the refusal says
## to ask for the restart.
var restart: bool = false
var restart_how: String = "restart the timing"


## Ok when these options can be used (numbers finite and in range); else
## ERR_INVALID_PARAMETER and what is wrong.
func check() -> DragimationOutcome:
	if not is_finite(snap_step) or snap_step < 0.0:
		return _refused("the snap step must be 0 (off) or a positive number of seconds")
	if inbetweens and (not is_finite(inbetween_tolerance) or inbetween_tolerance < 0.0):
		return _refused("the in-between tolerance must be 0 or more seconds")
	if not is_finite(inbetween_step) or inbetween_step < 0.0:
		return _refused("the frame step for in-betweens must be a positive number of seconds")
	return DragimationOutcome.ok()


static func _refused(why: String) -> DragimationOutcome:
	return DragimationOutcome.failed(ERR_INVALID_PARAMETER, why)
