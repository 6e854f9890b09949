extends "res://tests/runner/test_case.gd"
## The demo game's sketch takes recorded in its real window
## (tools/bench/data/game_sketch: the tutorial jump sketched after pauses of
## 0.02-0.6 s, the mouse reporting every report, also within the pixel it
## was pressed at), replayed as the game passed them, each keep the keys
## within a quarter frame on average: the hand set off within the report
## before its first report at the press pixel, where the stroke's pace,
## read from a press anywhere in that pixel, cannot place it.

const DATA: String = "res://tools/bench/data/game_sketch"
## The mean key error the game's sketch trial aims for, in frames.
const QUARTER_FRAME: float = 0.25


func test_every_take_keeps_its_keys_within_a_quarter_frame() -> void:
	var path: Dictionary = _json(DATA.path_join("path.json"))
	var takes: int = 0
	for file: String in DirAccess.get_files_at(DATA):
		if not (file.begins_with("trial_") and file.ends_with(".json")):
			continue
		takes += 1
		var errors: PackedFloat64Array = _keys(path, _json(DATA.path_join(file)))
		assert_false(errors.is_empty(), "%s gave a map" % file)
		if errors.is_empty():
			continue
		var mean: float = 0.0
		for e: float in errors:
			mean += absf(e) / errors.size()
		assert_lt(mean, QUARTER_FRAME, "%s: mean key error (frames)" % file)
	assert_gt(takes, 5, "the recorded takes were read")


# Each key's signed error in frames of the take as the game passed it
# (empty: no map).
func _keys(path: Dictionary, trial: Dictionary) -> PackedFloat64Array:
	var points: PackedVector2Array = PackedVector2Array()
	for p: Array in path.points:
		points.append(Vector2(p[0], p[1]))
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	var events: Array = trial.events
	var out: PackedFloat64Array = PackedFloat64Array()
	if not sketch.setup(PackedFloat64Array(path.times), points):
		return out
	var press: Array = events[0]
	if not sketch.begin(Vector2(press[3], press[4]), press[1], int(press[2])):
		return out
	for e: Array in events.slice(1, events.size() - 1):
		sketch.motion(Vector2(e[3], e[4]), e[1], int(e[2]))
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
