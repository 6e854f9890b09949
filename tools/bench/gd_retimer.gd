extends RefCounted
## The benchmark's GDScript baseline for retiming: the key loops the retimer
## ran before DragimationTrackKeys, one engine call per key per step (read
## each key time, check it for a key too close, read it back as the plan's
## fingerprint, read each value and transition unless the track gives them
## whole, remove every key from the last and insert each again), with the
## same time map call in between. Its time against DragimationRetimer.retime
## on a copy of the same animation is the benchmark's ratio; it refuses
## nothing the benchmark's clips would make it refuse.

const WHOLE_READ: Array[int] = [Animation.TYPE_VALUE, Animation.TYPE_METHOD]


## Retimes every track of animation by time_map in place; false when a track
## has keys too close or the map refuses its keys.
static func retime(animation: Animation, time_map: DragimationTimeMap) -> bool:
	var planned: Array[PackedFloat64Array] = []
	for track: int in animation.get_track_count():
		var count: int = animation.track_get_key_count(track)
		var old_times: PackedFloat64Array = PackedFloat64Array()
		old_times.resize(count)
		for key: int in count:
			old_times[key] = animation.track_get_key_time(track, key)
			if key > 0 and is_equal_approx(old_times[key - 1], old_times[key]):
				return false
		var new_times: PackedFloat64Array = time_map.retime_keys(
			old_times,
			DragimationRetimer.MIN_SEPARATION,
			DragimationRetimer.RELATIVE_SEPARATION,
			0.0
		)
		if not time_map.get_error_message().is_empty():
			return false
		planned.append(old_times)
		planned.append(new_times)
	for track: int in animation.get_track_count():
		var old_times: PackedFloat64Array = planned[2 * track]
		for key: int in old_times.size():
			if animation.track_get_key_time(track, key) != old_times[key]:
				return false
	for track: int in animation.get_track_count():
		var dst: PackedFloat64Array = planned[2 * track + 1]
		var count: int = dst.size()
		var values: Array = []
		var transitions: PackedFloat32Array = PackedFloat32Array()
		if animation.track_get_type(track) in WHOLE_READ:
			var keys: Dictionary = animation.get("tracks/%d/keys" % track)
			values = keys.values
			transitions = keys.transitions
		else:
			values.resize(count)
			transitions.resize(count)
			for key: int in count:
				values[key] = animation.track_get_key_value(track, key)
				transitions[key] = animation.track_get_key_transition(track, key)
		for i: int in count:
			animation.track_remove_key(track, count - 1 - i)
		for key: int in count:
			animation.track_insert_key(track, dst[key], values[key], transitions[key])
	return true
