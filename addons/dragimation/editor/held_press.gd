@tool
extends RefCounted
## A left press in the viewport that starts no performance (it misses the
## feature and its path) while the tool has something to time. It is held:
## Godot neither starts a box selection, nor moves the node, nor grabs its
## gizmo, so the selection stays as it was. Its release without a move is a
## click, which the plugin replays to Godot (click_replay.gd): a click on a
## node selects it, as without the plugin, and a click on nothing keeps the
## selection. After a move the release is dropped too: a missed drag does
## nothing.

var _held: bool = false
var _at: Vector2 = Vector2.ZERO
var _moved: bool = false


## True from a held press to its release.
func is_held() -> bool:
	return _held


## Holds press (a left press the tool did not use). Returns true.
func hold(press: InputEventMouseButton) -> bool:
	_held = true
	_at = press.position
	_moved = false
	return true


## Follows a mouse event while a press is held; true when it belongs to the
## held press (the caller keeps it from Godot): every motion, and the
## release after a move. The release of a click returns false, for the
## plugin to replay the click. Other events are not the held press's.
func follow(event: InputEvent) -> bool:
	if event is InputEventMouseMotion:
		_moved = (
			_moved or _at.distance_to(event.position) > DragimationDragController.START_DISTANCE
		)
		return true
	var button: InputEventMouseButton = event as InputEventMouseButton
	if button == null or button.button_index != MOUSE_BUTTON_LEFT or button.pressed:
		return false
	_held = false
	return _moved


## Forgets a held press (Escape, the window losing focus): its release is
## then nobody's, and is not replayed.
func drop() -> void:
	_held = false
