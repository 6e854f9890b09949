@tool
extends RefCounted
## What a Sketching performance shows over a view: the stroke, the path's
## colour (green when the salient points match, red when not) and both
## curves' numbered salient points.

const PathOverlay := preload("res://addons/dragimation/view/path_overlay.gd")
## The path when the salient points match, when they do not, and the stroke.
const MATCHED := Color(0.3, 0.9, 0.35)
const UNMATCHED := Color(0.95, 0.25, 0.2)
const STROKE_COLOR := Color(0.55, 0.8, 1.0)


## The path's colour beside sketch: green when its finished stroke
## matches, red when not; fallback while there is no finished stroke.
static func sketch_color(sketch: DragimationSketchPerformance, fallback: Color) -> Color:
	if not sketch.has_stroke():
		return fallback
	return MATCHED if sketch.is_matched() else UNMATCHED


## Draws sketch's stroke and, once the pen is up, the numbered salient
## points of the path (in the path's colour) and of the stroke.
static func draw_sketch(overlay: Control, sketch: DragimationSketchPerformance) -> void:
	var stroke: PackedVector2Array = sketch.get_points(DragimationSketchPerformance.Which.STROKE)
	if stroke.size() >= 2:
		overlay.draw_polyline(stroke, Color(0, 0, 0, 0.45), 4.0, true)
		overlay.draw_polyline(stroke, STROKE_COLOR, 2.0, true)
	if not sketch.has_stroke():
		return
	var path: DragimationSketchPerformance.Which = DragimationSketchPerformance.Which.PATH
	PathOverlay.draw_salient(
		overlay,
		sketch.get_points(path),
		sketch.get_salient(path),
		sketch_color(sketch, STROKE_COLOR)
	)
	PathOverlay.draw_salient(
		overlay, stroke, sketch.get_salient(DragimationSketchPerformance.Which.STROKE), STROKE_COLOR
	)
