@tool
extends RefCounted
## Test-only look into the tool's feature path (editor/feature_path.gd): what
## it made to draw, its version, and whether its kept drawing on an overlay
## is shown.


## The tool's feature path's version.
static func version(tool: RefCounted) -> int:
	return tool.get("_path").version


## What the tool's feature path made to draw (PathOverlay.build).
static func drawables(tool: RefCounted) -> Dictionary:
	return tool.get("_path").get("_drawables")


## True while the path's kept drawing on overlay is shown.
static func is_shown(tool: RefCounted, overlay: Control) -> bool:
	var drawings: Dictionary = tool.get("_path").get("_drawings")
	var drawing: RefCounted = drawings.get(overlay.get_instance_id())
	return drawing != null and drawing.get("_visible")
