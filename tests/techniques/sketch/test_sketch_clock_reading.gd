extends "res://tests/runner/test_case.gd"
## The sketch's timing does not depend on the clock's reading at the press:
## the demo game's sketch takes recorded in its real window
## (tools/bench/data/game_sketch), replayed with every time moved by a
## different reading of the clock, give the same keys. Reports on one
## clock land on ties (an event on the report of the one before, a gap of
## exactly three reports among single ones, the middle of a run halfway
## between two reports) that a rounding error decided either way.

const DATA: String = "res://tools/bench/data/game_sketch"
## Where the game's clock may read at the press, in seconds.
const READINGS: Array[float] = [0.0, 0.001, 1.0, 8.0, 40.0, 60.0, 1000.0]
## Keys this close (frames) are the same key: the stroke's points are
## single-precision vectors, so a later clock moves them by a rounding
## error of their own.
const SAME_FRAMES: float = 1e-3


func test_every_take_times_the_same_whatever_the_clock_read() -> void:
	var path: Dictionary = _json(DATA.path_join("path.json"))
	var takes: int = 0
	for file: String in DirAccess.get_files_at(DATA):
		if not (file.begins_with("trial_") and file.ends_with(".json")):
			continue
		takes += 1
		var trial: Dictionary = _json(DATA.path_join(file))
		var first: PackedFloat64Array = _keys(path, trial, READINGS[0])
		assert_false(first.is_empty(), "%s gave a map with the clock at 0" % file)
		for reading: float in READINGS.slice(1):
			var keys: PackedFloat64Array = _keys(path, trial, reading)
			assert_eq(keys.size(), first.size(), "%s with the clock at %s s" % [file, reading])
			for k: int in mini(keys.size(), first.size()):
				assert_almost_eq(
					keys[k],
					first[k],
					SAME_FRAMES,
					"%s key %d with the clock at %s s" % [file, k, reading]
				)
	assert_gt(takes, 5, "the recorded takes were read")


# Each key's signed error in frames of the take replayed with reading added
# to every time (empty: no map).
func _keys(path: Dictionary, trial: Dictionary, reading: float) -> PackedFloat64Array:
	var points: PackedVector2Array = PackedVector2Array()
	for p: Array in path.points:
		points.append(Vector2(p[0], p[1]))
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	var events: Array = trial.events
	var out: PackedFloat64Array = PackedFloat64Array()
	if not sketch.setup(PackedFloat64Array(path.times), points):
		return out
	var press: Array = events[0]
	if not sketch.begin(Vector2(press[3], press[4]), press[1] + reading, int(press[2])):
		return out
	for e: Array in events.slice(1, events.size() - 1):
		sketch.motion(Vector2(e[3], e[4]), e[1] + reading, int(e[2]))
	if not sketch.end_stroke() or not sketch.is_matched():
		return out
	var map: DragimationTimeMap = sketch.finish(0.0, path.length)
	if map == null:
		return out
	for k: int in path.source_keys.size():
		out.append((map.playback_at(path.source_keys[k]) - path.target[k]) * path.fps)
	return out


func _json(file: String) -> Dictionary:
	var parsed: Variant = JSON.parse_string(FileAccess.get_file_as_string(file))
	return parsed if parsed is Dictionary else {}
