extends RefCounted
## The sketch performance inside a Sketching controller (its curves, salient
## points and part), for the tests; the controller ships no such accessor.


## controller's performance.
static func performance(controller: DragimationSketchController) -> DragimationSketchPerformance:
	return controller._sketch
