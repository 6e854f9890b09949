extends RefCounted
## The paper's review step: after a retime the result plays in a loop until
## the next press. Front ends advance it every frame (the editor does not run
## an AnimationPlayer on its own), so the editor and the demo loop alike.
## What the loop shows is not the scene's own pose: given a way to put that
## back (the performing controller's put_back), the loop puts it back when
## it stops, and around a save (put_back, then show_again).

var _player: AnimationPlayer
var _animation_name: StringName = &""
var _time: float = 0.0
var _put_back: Callable = Callable()


## Starts looping animation_name on player from the start. put_back, when
## valid, puts the scene's own pose back (called when the loop stops).
func start(
	player: AnimationPlayer, animation_name: StringName, put_back: Callable = Callable()
) -> void:
	_player = player
	_animation_name = animation_name
	_time = 0.0
	_put_back = put_back
	show_again()


## Stops the loop and puts the scene's own pose back (when start was given
## the way to); without it the scene stays where it is.
func stop() -> void:
	var running: bool = is_running()
	_player = null
	var restore: Callable = _put_back
	_put_back = Callable()
	if running and restore.is_valid():
		restore.call()


## Puts the scene's own pose back while the loop goes on (the next advance,
## or show_again, shows the loop again).
func put_back() -> void:
	if is_running() and _put_back.is_valid():
		_put_back.call()


## Shows the loop's pose again, where it was.
func show_again() -> void:
	if is_running():
		if StringName(_player.assigned_animation) != _animation_name:
			_player.assigned_animation = _animation_name
		_player.seek(_time, true)


## True while the result plays.
func is_running() -> bool:
	return is_instance_valid(_player) and _player.has_animation(_animation_name)


## The source time the loop shows.
func get_time() -> float:
	return _time


## Moves the playback on by delta seconds, wrapping at the animation's end.
func advance(delta: float) -> void:
	if not is_running():
		return
	var length: float = _player.get_animation(_animation_name).length
	_time = fmod(_time + delta, maxf(length, 1e-3))
	show_again()
