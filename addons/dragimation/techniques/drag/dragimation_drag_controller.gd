class_name DragimationDragController
extends DragimationTechniqueController
## Dragimation's gestures (paper 4.3), a small state machine as in Godot's
## animation track editor: a left press near the feature, or near any point
## of its path (to act that part again), arms; a move past
## START_DISTANCE starts the drag (the scene follows the feature along its
## path); the release ends it with finished(map). A release without that
## move is a click: it is not the drag's (pointer_event returns false), and
## nothing changed. Escape or cancel() drops an armed press or a drag and
## puts the scene back.

## How far (px) the pointer must move from the press before a drag starts.
const START_DISTANCE: float = 4.0

## Arc-length weight of eq. 1 (the paper's k).
var k: float = 0.5
## Gaussian smoothing of the projected path, in pixels of arc length.
var smoothing_sigma: float = 0.0
## How close to the feature or its path (px) a press must be.
var proximity_radius: float = 24.0
## What a press away from the feature is told.
var press_hint: String = (
	"Press on the highlighted point (the feature), or on its path to act a part again,"
	+ " to start a drag."
)

var _drag: DragimationDragPerformance
var _press: Vector2 = Vector2.ZERO


func pointer_event(event: InputEvent, now: float, burst: int = -1) -> bool:
	if _rejects(event, now):
		return true
	_mark_shift(_drag, event, now)
	if event is InputEventKey:
		return _on_key(event)
	if event is InputEventMouseButton and event.button_index == MOUSE_BUTTON_LEFT:
		return _on_press(event.position, now, burst) if event.pressed else _on_release()
	if event is InputEventMouseMotion and _drag != null:
		_on_motion(event.position, now, burst)
		return true
	return false


## True between a press near the feature and its release.
func is_armed_or_dragging() -> bool:
	return _drag != null


## True once the pointer moved past START_DISTANCE (a drag, not a click).
func is_dragging() -> bool:
	return _drag != null and is_performing()


func get_source_time() -> float:
	return _drag.get_source_time() if _drag != null else shown_time()


func cancel() -> void:
	if _drag != null:
		_drag.cancel()
		_drag = null
	super()


func _busy() -> bool:
	return _drag != null


# Escape drops the drag; Shift during a drag is the drag's (a held pose).
func _on_key(event: InputEventKey) -> bool:
	if _drag != null and event.keycode == KEY_SHIFT:
		return true
	if event.pressed and event.keycode == KEY_ESCAPE and is_armed_or_dragging():
		cancel()
		said.emit("Drag cancelled; nothing changed.", false)
		return true
	return false


func _on_press(at: Vector2, now: float, burst: int) -> bool:
	cancel()
	held_poses = PackedFloat64Array()
	var drag: DragimationDragPerformance = _take_prepared() as DragimationDragPerformance
	if drag == null:
		drag = _new_drag()
		if not drag.setup(_times, _screen):
			refused.emit(drag.failure().with_context("Cannot drag this path").message)
			return false
	drag.pointer_clock = pointer_clock
	if not drag.begin(at, shown_time(), now, burst):
		# Not near the feature (FAILED): the press belongs to the front end.
		if drag.failure().error == FAILED:
			said.emit(press_hint, false)
		else:
			refused.emit(drag.failure().with_context("Cannot drag this path").message)
		return false
	_drag = drag
	_press = at
	said.emit("", false)
	return true


func _new_drag() -> DragimationDragPerformance:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.k = k
	drag.smoothing_sigma = smoothing_sigma
	drag.proximity_radius = proximity_radius
	drag.acting_speed = acting_speed
	drag.loop_length = _loop_length()
	return drag


# What a performance is set up with: the path and the settings.
func _setup_key() -> Array:
	return [_times, _screen, k, smoothing_sigma, proximity_radius, acting_speed, _loop_length()]


# A drag on the path set_path gave, with the settings as they are (null when
# the path cannot be dragged: the press says why).
func _prepared_performance() -> DragimationPerformance:
	var drag: DragimationDragPerformance = _new_drag()
	return drag if drag.setup(_times, _screen) else null


# Every motion goes to the performance, also those before the drag passes
# START_DISTANCE: its clock starts where the motion starts, not where the
# drag became a drag. The scene follows from START_DISTANCE on.
func _on_motion(at: Vector2, now: float, burst: int) -> void:
	var source: float = _drag.motion(at, now, burst)
	if not is_performing():
		if at.distance_to(_press) <= START_DISTANCE:
			return
		_start_performance(source)
	_seek(source)


func _on_release() -> bool:
	if _drag == null:
		return false
	var drag: DragimationDragPerformance = _drag
	_drag = null
	if not is_performing():
		# A click: Godot's own selection gets it.
		drag.cancel()
		return false
	var map: DragimationTimeMap = drag.finish(0.0, _length)
	held_poses = drag.get_held_poses() if map != null else PackedFloat64Array()
	_conclude(map, drag.failure().message)
	return true
