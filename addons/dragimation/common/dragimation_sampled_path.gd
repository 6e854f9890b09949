class_name DragimationSampledPath
extends DragimationOutcome
## A feature's motion path as [method DragimationPathSampler.sample] gives it:
## the source times sampled and the feature's global position at each (2D
## points have z = 0). Empty, with [member error] and [member message] set,
## when the path could not be sampled.

## Source times, ascending from 0 to the animation's length.
var times: PackedFloat64Array = PackedFloat64Array()
## The feature's global position at each time.
var points: PackedVector3Array = PackedVector3Array()
