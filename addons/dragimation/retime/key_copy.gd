extends RefCounted
## A key held by value, to insert into a track (an acted in-between or a
## held pose a timing adds) or to put back (one a reset removed): its track,
## time, value and transition. A bezier key's value is its height alone; it
## is inserted with flat handles, so it holds its value.

## The track's index in the animation it was made for.
var track: int = -1
## Playback time, in the clip as it is when the key is inserted.
var time: float = 0.0
## The key's value (a bezier key's height).
var value: Variant = null
## Its transition (easing) as Animation keeps it.
var transition: float = 1.0


func _init(
	track_index: int = -1, at: float = 0.0, key_value: Variant = null, easing: float = 1.0
) -> void:
	track = track_index
	time = at
	value = key_value
	transition = easing


## Inserts the key into animation (a bezier key with flat handles).
func insert_into(animation: Animation) -> void:
	if animation.track_get_type(track) == Animation.TYPE_BEZIER and not value is Array:
		var at: int = animation.bezier_track_insert_key(track, time, value)
		animation.track_set_key_transition(track, at, transition)
	else:
		animation.track_insert_key(track, time, value, transition)


## Removes the key at exactly its time from animation; false when there is
## none.
func remove_from(animation: Animation) -> bool:
	var index: int = animation.track_find_key(track, time, Animation.FIND_MODE_EXACT)
	if index < 0:
		return false
	animation.track_remove_key(track, index)
	return true
