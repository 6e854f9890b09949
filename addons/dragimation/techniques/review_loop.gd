extends RefCounted
## The paper's review step: after a retime the result plays in a loop until
## the next press. Front ends advance it every frame (the editor does not run
## an AnimationPlayer on its own), so the editor and the demo loop alike.

var _player: AnimationPlayer
var _animation_name: StringName = &""
var _time: float = 0.0


## Starts looping animation_name on player from the start.
func start(player: AnimationPlayer, animation_name: StringName) -> void:
	_player = player
	_animation_name = animation_name
	_time = 0.0
	if is_running():
		_player.assigned_animation = animation_name
		_player.seek(0.0, true)


## Stops the loop; the scene stays where it is.
func stop() -> void:
	_player = null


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
	_player.seek(_time, true)
