extends RefCounted
## One track's part of a retime (DragimationRetimePlan.tracks): which track,
## where its keys are and where they go. A bezier track also carries its keys
## whole before and after (their handles' times scale with the keys'
## spacing), since a bezier key is rewritten whole.

## The track's index in the animation the plan was made on.
var track: int = -1
## Its type (Animation.TrackType) and path then.
var type: int = Animation.TYPE_VALUE
var path: NodePath = NodePath()
## Key times before and after, one per key.
var old_times: PackedFloat64Array = PackedFloat64Array()
var new_times: PackedFloat64Array = PackedFloat64Array()
## A bezier track's key values ([value, in x, in y, out x, out y, mode]) before
## and after; empty for other tracks.
var old_bezier: Array[Array] = []
var new_bezier: Array[Array] = []


## True when the retime moves a key or a handle of the track.
func moves() -> bool:
	return old_times != new_times or old_bezier != new_bezier


## The key times on one side: the old ones when before is true.
func times(before: bool) -> PackedFloat64Array:
	return old_times if before else new_times


## The bezier key values on one side (empty for other tracks).
func bezier(before: bool) -> Array[Array]:
	return old_bezier if before else new_bezier
