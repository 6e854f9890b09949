class_name DragimationScrubController
extends DragimationTechniqueController
## Scrubbing's gestures (paper 4.2): a left press on the bar starts (the
## playhead jumps under the pointer), moving right moves the playhead
## forward at sub-frame resolution and the scene follows, the release ends
## with finished(map). Escape or cancel() drops it and puts the scene back.

## The bar in event coordinates: its left and right ends show the start and
## the end of the animation.
var bar: Rect2 = Rect2(0, 0, 1, 1)
## How far outside the bar (px) a press still grabs it.
var grab_margin: float = 0.0
## What a press away from the bar is told ("" says nothing).
var press_hint: String = ""

var _scrub: DragimationScrubPerformance
var _world_times: PackedFloat64Array = PackedFloat64Array()
var _world_points: PackedVector3Array = PackedVector3Array()


func pointer_event(event: InputEvent, now: float, burst: int = -1) -> bool:
	if _rejects(event, now):
		return true
	if is_performing():
		_mark_shift(_scrub, event, now)
	if event is InputEventKey:
		return _on_key(event)
	if event is InputEventMouseButton and event.button_index == MOUSE_BUTTON_LEFT:
		return _on_press(event.position, now, burst) if event.pressed else _on_release()
	if event is InputEventMouseMotion and is_performing():
		_seek(_scrub.motion(event.position.x, now, burst))
		return true
	return false


func get_source_time() -> float:
	return _scrub.get_source_time() if is_performing() else shown_time()


## The feature's path in the world (points at source times), so a rest
## where the feature stands still gives that stretch the time lingered
## (empty: it stands still nowhere). The next press checks it.
func set_world_path(times: PackedFloat64Array, points: PackedVector3Array) -> void:
	_world_times = times
	_world_points = points


## The bar's x at source time t.
func x_at(t: float) -> float:
	return lerpf(bar.position.x, bar.end.x, clampf(t / maxf(_length, 1e-9), 0.0, 1.0))


func cancel() -> void:
	if _scrub != null:
		_scrub.cancel()
	super()


# Escape drops the scrub; Shift during a scrub is the scrub's (a held pose).
func _on_key(event: InputEventKey) -> bool:
	if not is_performing():
		return false
	if event.keycode == KEY_SHIFT:
		return true
	if event.pressed and event.keycode == KEY_ESCAPE:
		cancel()
		said.emit("Scrub cancelled; nothing changed.", false)
		return true
	return false


func _on_press(at: Vector2, now: float, burst: int) -> bool:
	cancel()
	held_poses = PackedFloat64Array()
	if not bar.grow(grab_margin).has_point(at):
		if not press_hint.is_empty():
			said.emit(press_hint, false)
		return false
	var scrub: DragimationScrubPerformance = _take_prepared() as DragimationScrubPerformance
	if scrub == null:
		scrub = _new_scrub()
	scrub.pointer_clock = pointer_clock
	if scrub.failure().is_ok():
		scrub.begin(at.x, now, burst)
	if not scrub.failure().is_ok():
		refused.emit(scrub.failure().message)
		return false
	_scrub = scrub
	_start_performance(scrub.get_source_time())
	said.emit("", false)
	return true


# A scrub set up on the bar and the world path (its failure() says whether
# that went).
func _new_scrub() -> DragimationScrubPerformance:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.acting_speed = acting_speed
	scrub.loop_length = _loop_length()
	if scrub.setup(bar.position.x, bar.end.x, 0.0, _length):
		scrub.set_still_path(_world_times, _world_points)
	return scrub


# What a performance is set up with: the bar, the world path and the settings.
func _setup_key() -> Array:
	return [bar, _length, _world_times, _world_points, acting_speed, _loop_length()]


# The scrub the next press on the bar takes (its failure() says whether
# setting it up went).
func _prepared_performance() -> DragimationPerformance:
	return _new_scrub()


func _on_release() -> bool:
	if not is_performing():
		return false
	var map: DragimationTimeMap = _scrub.finish()
	held_poses = _scrub.get_held_poses() if map != null else PackedFloat64Array()
	_conclude(map, _scrub.failure().message)
	return true
