extends RefCounted
## What every performance shares (Dragimation, Scrubbing): the time map it
## records, the source time it shows, and how it ends.

## Playback speed while acting: 0.5 acts in slow motion, giving a timing twice as fast.
var acting_speed: float = 1.0
## Why the last call failed ("" when it did not).
var error: String = ""

var _time_map: DragimationTimeMap = DragimationTimeMap.new()
var _source_time: float = 0.0
var _active: bool = false


## True while the performance is in progress.
func is_active() -> bool:
	return _active


## The source time the performance shows.
func get_source_time() -> float:
	return _source_time


# Ends the performance: the finalized map over [t0, t1], or null with error
# set to idle (nothing in progress) or still (nothing moved).
func _finish_map(t0: float, t1: float, idle: String, still: String) -> DragimationTimeMap:
	var was_active: bool = _active
	_active = false
	if not was_active:
		error = idle
		return null
	if _time_map.size() < 2:
		error = still
		return null
	if _time_map.finalize(t0, t1, acting_speed) != OK:
		error = _time_map.get_error_message()
		return null
	return _time_map
