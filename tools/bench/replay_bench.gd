extends SceneTree
## Benchmark: drag and sketch trials recorded in the demo game's real window
## (Xvfb, software rendering, about 3-10 frames a second; the pointer moved
## by XTest at 10 ms a step in whole pixels, tests/windowed/game_drag.sh and
## game_sketch.sh), and scrubs of the dock's timeline recorded in the real
## editor beside bursts of load (tests/windowed/scrub_3d.sh, the editor
## drawing at 1.5-3.3 frames a second), replayed event for event through the
## drag's, the sketch's and the scrub's performance: each event as the game
## or the timeline handled it (when, in which frame, where), the keys
## against the target timing the pointer followed. What the windowed checks
## measure, without the window, so a change to the event timing can be
## weighed on the real input in seconds. Each folder's takes were recorded
## one after the other with one mouse, so they are replayed twice: each on
## its own, and in their order through one pointer clock
## (dragimation_pointer_clock.gd), each reading the period within what the
## takes before it showed.
##
## Usage: godot --headless --path . -s res://tools/bench/replay_bench.gd
## (writes build/bench/replay.json: one entry per technique).

const RecordedScrubTake := preload("res://tools/bench/recorded_scrub_take.gd")
const DATA: String = "res://tools/bench/data"
## The mean key error the windowed checks aim for, in frames.
const TARGET_FRAMES: float = 0.25
## The game's drag (demo/game/stage_view.gd).
const PROXIMITY_PX: float = 32.0


func _initialize() -> void:
	var report: Dictionary = {}
	for technique: String in ["drag", "sketch", "scrub"]:
		report[technique] = _replay_all(technique)
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path("res://build/bench"))
	var file: FileAccess = FileAccess.open("res://build/bench/replay.json", FileAccess.WRITE)
	file.store_string(JSON.stringify(report, "\t"))
	file.close()
	# A take that gave no timing is a trial the game could not score.
	var failed: int = 0
	for technique: String in report:
		failed += report[technique].no_timing
	quit(1 if failed > 0 else 0)


# Replays every take of technique's folder (game_<technique>, the scrub's
# editor_scrub): each take's key errors, their means and how many takes gave
# no timing. A take that carries its own target (when the pointer showed each
# key, as the window read it) is held to it, else to the path's.
func _replay_all(technique: String) -> Dictionary:
	var folder: String = DATA.path_join(
		"editor_scrub" if technique == "scrub" else "game_" + technique
	)
	var path: Dictionary = _json(folder.path_join("path.json"))
	var rows: Array = []
	var worst: float = 0.0
	var sum: float = 0.0
	var failed: int = 0
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	var carried_sum: float = 0.0
	var carried_worst: float = 0.0
	for name: String in _trials(folder):
		var trial: Dictionary = _json(folder.path_join(name))
		var map: DragimationTimeMap = _replayed(technique, path, trial, null)
		var carried: float = _mean_error(path, trial, _replayed(technique, path, trial, clock))
		carried_sum += carried
		carried_worst = maxf(carried_worst, carried)
		if map == null:
			print("%s %s, pause %.2f s: gave no timing" % [technique, name, trial.pause])
			rows.append({"trial": name, "pause_s": trial.pause, "mean_frames": null})
			failed += 1
			continue
		var target: Array = trial.get("target", path.get("target", []))
		var errors: PackedFloat64Array = PackedFloat64Array()
		for k: int in path.source_keys.size():
			errors.append((map.playback_at(path.source_keys[k]) - target[k]) * path.fps)
		var mean: float = 0.0
		for e: float in errors:
			mean += absf(e) / errors.size()
		worst = maxf(worst, mean)
		sum += mean
		var row: Dictionary = {
			"trial": name,
			"pause_s": trial.pause,
			"mean_frames": mean,
			"keys": errors,
			"carried_mean_frames": carried
		}
		var shown: PackedStringArray = PackedStringArray()
		for e: float in errors:
			shown.append("%+.2f" % e)
		# A take recorded with the window's own score says how near the
		# replay comes to what the window measured.
		var window: String = ""
		if trial.has("window_frames"):
			row.window_frames = trial.window_frames
			window = "; the window %.3f" % trial.window_frames
		rows.append(row)
		print(
			(
				"%s %s, pause %.2f s: mean %.3f frames (keys %s%s); with the takes before %.3f"
				% [technique, name, trial.pause, mean, " ".join(shown), window, carried]
			)
		)
	var overall: float = sum / maxi(1, rows.size() - failed)
	print(
		(
			"the %s %s trials replayed (%d): mean %.3f frames, worst %.3f%s (target %.2f): %s"
			% [
				"editor's" if technique == "scrub" else "game's",
				technique,
				rows.size(),
				overall,
				worst,
				", %d gave no timing" % failed if failed > 0 else "",
				TARGET_FRAMES,
				"met" if worst <= TARGET_FRAMES and failed == 0 else "missed"
			]
		)
	)
	var carried_mean: float = carried_sum / maxi(1, rows.size())
	print(
		(
			"  through one pointer clock in their order: mean %.3f frames, worst %.3f: %s"
			% [
				carried_mean,
				carried_worst,
				"met" if carried_worst <= TARGET_FRAMES else "missed",
			]
		)
	)
	return {
		"trials": rows,
		"mean_frames": overall,
		"worst_frames": worst,
		"no_timing": failed,
		"carried_mean_frames": carried_mean,
		"carried_worst_frames": carried_worst
	}


# The map technique's performance gives from a take (null when it gave
# none), handed clock (null: none, the take on its own).
func _replayed(
	technique: String, path: Dictionary, trial: Dictionary, clock: DragimationPointerClock
) -> DragimationTimeMap:
	if technique == "drag":
		return _dragged(path, trial, clock)
	if technique == "sketch":
		return _sketched(path, trial, clock)
	return _scrubbed(path, trial, clock)


# The mean key error of map against the take's target, in frames (INF when
# the take gave no map).
func _mean_error(path: Dictionary, trial: Dictionary, map: DragimationTimeMap) -> float:
	if map == null:
		return INF
	var target: Array = trial.get("target", path.get("target", []))
	var mean: float = 0.0
	for k: int in path.source_keys.size():
		mean += absf((map.playback_at(path.source_keys[k]) - target[k]) * path.fps)
	return mean / path.source_keys.size()


func _trials(folder: String) -> PackedStringArray:
	var names: PackedStringArray = PackedStringArray()
	for file: String in DirAccess.get_files_at(folder):
		if file.begins_with("trial_") and file.ends_with(".json"):
			names.append(file)
	names.sort()
	return names


# The drag's map from a take (null when it gave none): the press, every
# motion between it and the release, as the game passed them.
func _dragged(
	path: Dictionary, trial: Dictionary, clock: DragimationPointerClock
) -> DragimationTimeMap:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.pointer_clock = clock
	drag.proximity_radius = PROXIMITY_PX
	var events: Array = trial.events
	var press: Array = events[0]
	if not drag.setup(PackedFloat64Array(path.times), _points(path)):
		return null
	if not drag.begin(Vector2(press[3], press[4]), 0.0, press[1], int(press[2])):
		return null
	for e: Array in events.slice(1, events.size() - 1):
		drag.motion(Vector2(e[3], e[4]), e[1], int(e[2]))
	return drag.finish(0.0, path.length)


# The sketch's map from a take (null when it gave none or did not match):
# the stroke from the press to the release, as the game's sketch
# controller passes it, applied as Enter applies it.
func _sketched(
	path: Dictionary, trial: Dictionary, clock: DragimationPointerClock
) -> DragimationTimeMap:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	sketch.pointer_clock = clock
	var events: Array = trial.events
	var press: Array = events[0]
	if not sketch.setup(PackedFloat64Array(path.times), _points(path)):
		return null
	if not sketch.begin(Vector2(press[3], press[4]), press[1], int(press[2])):
		return null
	for e: Array in events.slice(1, events.size() - 1):
		sketch.motion(Vector2(e[3], e[4]), e[1], int(e[2]))
	if not sketch.end_stroke() or not sketch.is_matched():
		return null
	return sketch.finish(0.0, path.length)


# The scrub's map from a take (null when it gave none): the timeline and the
# world path set up as the dock's scrub controller sets them at the press,
# then the press, every motion up to the release, as the timeline passed them.
func _scrubbed(
	path: Dictionary, trial: Dictionary, clock: DragimationPointerClock
) -> DragimationTimeMap:
	var scrub: DragimationScrubPerformance = RecordedScrubTake.set_up(path, clock)
	if scrub == null:
		return null
	var events: Array = trial.events
	var press: Array = events[0]
	if not scrub.begin(press[3], press[1], int(press[2])):
		return null
	for e: Array in events.slice(1, events.size() - 1):
		scrub.motion(e[3], e[1], int(e[2]))
	return scrub.finish()


func _points(path: Dictionary) -> PackedVector2Array:
	var points: PackedVector2Array = PackedVector2Array()
	for p: Array in path.points:
		points.append(Vector2(p[0], p[1]))
	return points


func _json(file: String) -> Dictionary:
	var parsed: Variant = JSON.parse_string(FileAccess.get_file_as_string(file))
	if not parsed is Dictionary:
		push_error("%s is not a JSON object" % file)
		return {}
	return parsed
