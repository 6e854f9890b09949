extends RefCounted
## The demo game's sketch takes recorded in its real window
## (tools/bench/data/game_sketch: each event as the game handled it), read
## and replayed through the sketch's performance as the game passed them.

const DATA: String = "res://tools/bench/data/game_sketch"


## The takes' file names (trial_*.json) in DATA.
static func takes() -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	for file: String in DirAccess.get_files_at(DATA):
		if file.begins_with("trial_") and file.ends_with(".json"):
			out.append(file)
	return out


## The JSON object in DATA's file (empty when it is not one).
static func json(file: String) -> Dictionary:
	var parsed: Variant = JSON.parse_string(FileAccess.get_file_as_string(DATA.path_join(file)))
	return parsed if parsed is Dictionary else {}


## Each key's signed error in frames of trial sketched along path (both as
## json gives them), every time moved by reading (where the game's clock
## read at the press); empty when it gave no map.
static func keys(path: Dictionary, trial: Dictionary, reading: float = 0.0) -> PackedFloat64Array:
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
