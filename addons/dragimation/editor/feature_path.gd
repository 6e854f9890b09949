@tool
extends RefCounted
## The timed feature's motion path in the editor: sampled over the animation
## only after the animation or the target changed, projected onto the
## viewport only after the view changed, and what the overlay draws of it:
## the path, its ticks and keys made and recorded once per path and view
## (view/path_canvas_item.gd, one per overlay), the current point at every
## redraw.

const PathOverlay := preload("res://addons/dragimation/view/path_overlay.gd")
const PathCanvasItem := preload("res://addons/dragimation/view/path_canvas_item.gd")
const ScreenPath := preload("res://addons/dragimation/path/screen_path.gd")

## Source times of the samples, their global positions, the keys' times.
var times: PackedFloat64Array = PackedFloat64Array()
var points: PackedVector3Array = PackedVector3Array()
var key_times: PackedFloat64Array = PackedFloat64Array()
## Counts the changes of the samples or of their projection: while it stays
## the same, so do the path on screen and what is drawn of it.
var version: int = 0

var _dirty: bool = true
# How the last sampling went.
var _sampled: DragimationOutcome = DragimationOutcome.ok()
var _world_length: float = 0.0
var _view_key: Variant = null
var _screen: PackedVector2Array = PackedVector2Array()
var _drawables: Dictionary = {}
# One kept drawing per overlay it was drawn on, by the overlay's instance id.
var _drawings: Dictionary = {}


## Samples again on the next use (the animation or the target changed).
func invalidate() -> void:
	_dirty = true


## True once sampled and not invalidated since.
func is_sampled() -> bool:
	return not _dirty


## Samples feature's path (bone: -1 or a Skeleton3D bone) over animation
## animation_name of player when it is stale, and says how the last
## sampling went: refused when the path could not be sampled, OK (and no
## path) when there is nothing to sample.
func update(
	player: AnimationPlayer, animation_name: StringName, feature: Node, bone: int
) -> DragimationOutcome:
	if not _dirty:
		return _sampled
	_dirty = false
	_view_key = null
	_drawables = {}
	version += 1
	times = PackedFloat64Array()
	points = PackedVector3Array()
	key_times = PackedFloat64Array()
	_world_length = 0.0
	_sampled = DragimationOutcome.ok()
	if feature == null or player == null or not player.has_animation(animation_name):
		return _sampled
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		player, animation_name, feature, bone
	)
	if not sampled.is_ok():
		_sampled = sampled
		return _sampled
	times = sampled.times
	points = sampled.points
	key_times = PathOverlay.key_times(player.get_animation(animation_name))
	for i: int in range(1, points.size()):
		_world_length += points[i].distance_to(points[i - 1])
	return _sampled


## The samples on screen; reused while view_key is unchanged (null: always
## projected anew). to_screen maps a global Vector3 (2D: z = 0) to the view.
func screen(to_screen: Callable, view_key: Variant = null) -> PackedVector2Array:
	if view_key != null and view_key == _view_key and _screen.size() == points.size():
		return _screen
	var out: PackedVector2Array = PackedVector2Array()
	out.resize(points.size())
	for i: int in points.size():
		out[i] = to_screen.call(points[i])
	_screen = out
	_view_key = view_key
	_drawables = {}
	version += 1
	return out


## Draws the last projection on overlay (ticks every frame_step, the current
## point at source time current) in color; the path, its ticks and keys are
## made and recorded once per projection, the current point every time.
func draw(overlay: Control, frame_step: float, current: float, color: Color) -> void:
	if _drawables.is_empty():
		_drawables = PathOverlay.build(_screen, times, frame_step, key_times)
	var drawing: PathCanvasItem = _drawings.get(overlay.get_instance_id())
	if drawing == null:
		drawing = PathCanvasItem.new()
		_drawings[overlay.get_instance_id()] = drawing
	drawing.show(overlay, _drawables, version, color)
	PathOverlay.draw_current(overlay, ScreenPath.point_at(_screen, times, current), color)


## Hides the path on every overlay it was drawn on, until it is drawn again.
func hide_drawings() -> void:
	for drawing: PathCanvasItem in _drawings.values():
		drawing.hide()


## The path's length in the world.
func world_length() -> float:
	return _world_length
