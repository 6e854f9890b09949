extends SceneTree
## Benchmark: drag trials recorded in the demo game's real window (Xvfb,
## software rendering, about 5-10 frames a second; the pointer moved by
## XTest at 10 ms a step in whole pixels, tests/windowed/game_drag.sh),
## replayed event for event through the drag's performance: each event as
## the game handled it (when, in which frame, where), the keys against the
## target timing the pointer followed. What the windowed check measures,
## without the window, so a change to the event timing can be weighed on
## the real game's input in seconds.
##
## Usage: godot --headless --path . -s res://tools/bench/replay_bench.gd
## (writes build/bench/replay.json).

const DATA: String = "res://tools/bench/data/game_drag"
## The mean key error the windowed checks aim for, in frames.
const TARGET_FRAMES: float = 0.25
## The game's drag (demo/game/stage_view.gd).
const PROXIMITY_PX: float = 32.0


func _initialize() -> void:
	var path: Dictionary = _json(DATA.path_join("path.json"))
	var rows: Array = []
	var worst: float = 0.0
	var sum: float = 0.0
	for name: String in _trials():
		var trial: Dictionary = _json(DATA.path_join(name))
		var errors: PackedFloat64Array = _replayed(path, trial)
		if errors.is_empty():
			push_error("%s: the replayed drag gave no timing" % name)
			quit(1)
			return
		var mean: float = 0.0
		for e: float in errors:
			mean += absf(e) / errors.size()
		worst = maxf(worst, mean)
		sum += mean
		rows.append({"trial": name, "pause_s": trial.pause, "mean_frames": mean, "keys": errors})
		var shown: PackedStringArray = PackedStringArray()
		for e: float in errors:
			shown.append("%+.2f" % e)
		print(
			(
				"%s, pause %.2f s: mean %.3f frames (keys %s)"
				% [name, trial.pause, mean, " ".join(shown)]
			)
		)
	var overall: float = sum / rows.size()
	print(
		(
			"the game's drag trials replayed (%d): mean %.3f frames, worst %.3f (target %.2f): %s"
			% [
				rows.size(),
				overall,
				worst,
				TARGET_FRAMES,
				"met" if worst <= TARGET_FRAMES else "missed"
			]
		)
	)
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path("res://build/bench"))
	var file: FileAccess = FileAccess.open("res://build/bench/replay.json", FileAccess.WRITE)
	file.store_string(
		JSON.stringify({"trials": rows, "mean_frames": overall, "worst_frames": worst}, "\t")
	)
	file.close()
	quit(0)


func _trials() -> PackedStringArray:
	var names: PackedStringArray = PackedStringArray()
	for file: String in DirAccess.get_files_at(DATA):
		if file.begins_with("trial_") and file.ends_with(".json"):
			names.append(file)
	names.sort()
	return names


# Each key's error against the target, in frames (signed; empty when the
# drag gave no map).
func _replayed(path: Dictionary, trial: Dictionary) -> PackedFloat64Array:
	var points: PackedVector2Array = PackedVector2Array()
	for p: Array in path.points:
		points.append(Vector2(p[0], p[1]))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.proximity_radius = PROXIMITY_PX
	var events: Array = trial.events
	var press: Array = events[0]
	if not drag.setup(PackedFloat64Array(path.times), points):
		return PackedFloat64Array()
	if not drag.begin(Vector2(press[3], press[4]), 0.0, press[1], int(press[2])):
		return PackedFloat64Array()
	# Every motion between the press and the release, as the game passed it.
	for e: Array in events.slice(1, events.size() - 1):
		drag.motion(Vector2(e[3], e[4]), e[1], int(e[2]))
	var map: DragimationTimeMap = drag.finish(0.0, path.length)
	var out: PackedFloat64Array = PackedFloat64Array()
	if map == null:
		return out
	for k: int in path.source_keys.size():
		out.append((map.playback_at(path.source_keys[k]) - path.target[k]) * path.fps)
	return out


func _json(file: String) -> Dictionary:
	var parsed: Variant = JSON.parse_string(FileAccess.get_file_as_string(file))
	if not parsed is Dictionary:
		push_error("%s is not a JSON object" % file)
		return {}
	return parsed
