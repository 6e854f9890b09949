extends RefCounted
## Input accumulation off while a performance runs. With
## Input.use_accumulated_input on, Godot merges the motion events of a frame
## into one, so at a slow editor frame a performance would see one event per
## frame; off, every pointer event arrives and counts at its own time.
## Performances hold it from their start and release it when they end
## (finish, cancel or error); the setting the user had comes back when the
## last one ends. An instance is one holder's share: set_held holds once
## however often it is called, and a holder freed while holding releases.

static var _holds: int = 0
static var _saved: bool = true
var _held: bool = false


## Turns accumulation off (the first hold remembers the setting).
static func hold() -> void:
	if _holds == 0:
		_saved = Input.use_accumulated_input
		Input.use_accumulated_input = false
	_holds += 1


## Ends one hold; the last restores the setting.
static func release() -> void:
	if _holds <= 0:
		return
	_holds -= 1
	if _holds == 0:
		Input.use_accumulated_input = _saved


## How many performances hold it now.
static func holds() -> int:
	return _holds


## Holds (on) or releases (off) this holder's share, once either way.
func set_held(on: bool) -> void:
	if on and not _held:
		_held = true
		hold()
	elif _held and not on:
		_held = false
		release()


func _notification(what: int) -> void:
	if what == NOTIFICATION_PREDELETE and _held:
		_held = false
		release()
