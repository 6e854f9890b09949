extends "res://addons/dragimation/timing/technique_controller.gd"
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


func pointer_event(event: InputEvent, now: float, burst: int = -1) -> bool:
	if _rejects(event, now):
		return true
	if event is InputEventKey:
		if event.pressed and event.keycode == KEY_ESCAPE and is_performing():
			cancel()
			said.emit("Scrub cancelled; nothing changed.", false)
			return true
		return false
	if event is InputEventMouseButton and event.button_index == MOUSE_BUTTON_LEFT:
		return _on_press(event.position, now, burst) if event.pressed else _on_release()
	if event is InputEventMouseMotion and is_performing():
		_seek(_scrub.motion(event.position.x, now, burst))
		return true
	return false


func get_source_time() -> float:
	return _scrub.get_source_time() if is_performing() else shown_time()


## The bar's x at source time t.
func x_at(t: float) -> float:
	return lerpf(bar.position.x, bar.end.x, clampf(t / maxf(_length, 1e-9), 0.0, 1.0))


func cancel() -> void:
	if _scrub != null:
		_scrub.cancel()
	super()


func _on_press(at: Vector2, now: float, burst: int) -> bool:
	cancel()
	if not bar.grow(grab_margin).has_point(at):
		if not press_hint.is_empty():
			said.emit(press_hint, false)
		return false
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.acting_speed = acting_speed
	scrub.loop_length = _loop_length()
	if (
		not scrub.setup(bar.position.x, bar.end.x, 0.0, _length)
		or not scrub.begin(at.x, now, burst)
	):
		refused.emit(scrub.failure().message)
		return false
	_scrub = scrub
	_start_performance(scrub.get_source_time())
	said.emit("", false)
	return true


func _on_release() -> bool:
	if not is_performing():
		return false
	_conclude(_scrub.finish(), _scrub.failure().message)
	return true
