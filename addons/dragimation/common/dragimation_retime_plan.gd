class_name DragimationRetimePlan
extends DragimationOutcome
## A retime of one animation, computed by [method DragimationRetimer.plan]
## without touching it: the old and new time of every key (and of every
## bezier key's handles), and the old and new length. [member error] is
## [constant OK] when it can be applied.

## One entry per track: {"track", "type", "path", "old", "new"} (key times as
## PackedFloat64Array), plus {"old_bezier", "new_bezier"} for bezier tracks.
var tracks: Array[Dictionary] = []
## The animation's length before and after.
var old_length: float = 0.0
var new_length: float = 0.0
## Keys over all tracks.
var key_count: int = 0
