extends SceneTree
## Benchmarks of the timing core, run by `tools/dev bench`. Prints a table and
## writes build/bench/results.json. Figures are per event or per retime in
## this process; compare them as ratios, not against fixed numbers.

const SIZES: Array[int] = [1000, 10000, 100000, 1000000]
const KEY_COUNTS: Array[int] = [1000, 10000, 100000]
const DRAG_EVENTS: int = 300
const EVENT_ADVANCE_PX: float = 3.0
const K: float = 0.5
const GdBruteForce := preload("res://tools/bench/gd_bruteforce.gd")


func _initialize() -> void:
	var results: Dictionary = {"projection": [], "retime": []}
	print(
		(
			"projection: ns per drag event through the binding (%d events, %.0f px apart; best of 3)"
			% [DRAG_EVENTS, EVENT_ADVANCE_PX]
		)
	)
	print("%10s %14s %14s" % ["samples", "cpp (bound)", "gdscript"])
	for n: int in SIZES:
		var row: Dictionary = _projection(n)
		results.projection.append(row)
		print("%10d %14.0f %14.0f" % [n, row.cpp_ns_per_event, row.gdscript_ns_per_event])
	print("retime: ms per retime of an Animation (100 tracks)")
	for keys: int in KEY_COUNTS:
		var row: Dictionary = _retime(keys)
		results.retime.append(row)
		print("%10d keys %10.2f ms" % [keys, row.ms])
	var p: Array = results.projection
	var growth: float = p[p.size() - 1].cpp_ns_per_event / p[0].cpp_ns_per_event
	var speedup: float = p[2].gdscript_ns_per_event / p[2].cpp_ns_per_event
	results["ratios"] = {"cpp_1e6_over_1e3": growth, "gdscript_over_cpp_at_1e5": speedup}
	print(
		(
			"projection per drag event through the binding, 1e5 samples: %.0f ns (target <= 300 ns): %s"
			% [p[2].cpp_ns_per_event, _verdict(p[2].cpp_ns_per_event <= 300.0)]
		)
	)
	print(
		(
			"per-event cost through the binding, 1e6 samples / 1e3 samples: %.2fx (target <= 1.5x): %s"
			% [growth, _verdict(growth <= 1.5)]
		)
	)
	print(
		(
			"gdscript brute force / cpp at 1e5 samples: %.0fx (target >= 100x): %s"
			% [speedup, _verdict(speedup >= 100.0)]
		)
	)
	print(
		(
			"1e5 keys retimed in %.2f ms (target <= 10 ms): %s"
			% [results.retime[2].ms, _verdict(results.retime[2].ms <= 10.0)]
		)
	)
	# The core alone (projector against eq. 1's plain scan, smoothing at any
	# sigma): gdextension/bench/core_bench.cpp, run by tools/dev bench.
	var core_file: String = "res://build/bench/core_results.json"
	if FileAccess.file_exists(core_file):
		var core: Dictionary = JSON.parse_string(FileAccess.get_file_as_string(core_file))
		results.merge(core)
		var r: Dictionary = core.core_projection_ratios
		print(
			(
				"core projector / eq. 1's plain scan, worst over 1e3..1e6 samples: %.2fx (target <= 1.5x): %s"
				% [r.projector_over_plain_worst, _verdict(r.projector_over_plain_worst <= 1.5)]
			)
		)
		for row: Dictionary in core.core_smoothing:
			print(
				(
					"core smoothing, sigma %s px: %.1f ms for %d samples"
					% [row.sigma_px, row.ms, row.samples]
				)
			)
	var editor_file: String = "res://build/bench/editor_results.json"
	if FileAccess.file_exists(editor_file):
		var editor: Dictionary = JSON.parse_string(FileAccess.get_file_as_string(editor_file))
		results.merge(editor)
		var e: Dictionary = editor.editor_drag_event
		print(
			(
				(
					"editor drag event on %d samples: %.3f ms input + %.3f ms draw = %.3f ms mean,"
					+ " median %.3f, p99 %.3f, worst %.3f (target: worst <= 1 ms): %s"
				)
				% [
					e.samples,
					e.input_ms_per_event,
					e.draw_ms_per_event,
					e.total_ms_per_event,
					e.median_total_ms,
					e.p99_total_ms,
					e.worst_total_ms,
					_verdict(e.worst_total_ms <= 1.0)
				]
			)
		)
		if editor.has("editor_press"):
			var pr: Dictionary = editor.editor_press
			print(
				(
					(
						"editor frame handling the press on %d samples: %.3f ms (target <= 4 ms): %s;"
						+ " unprepared %.3f ms; made ready between presses in %.3f ms"
						+ " (%.3f ms a frame when nothing changed)"
					)
					% [
						pr.samples,
						pr.press_frame_ms,
						_verdict(pr.press_frame_ms <= 4.0),
						pr.unprepared_press_frame_ms,
						pr.prepare_ms,
						pr.prepare_unchanged_ms
					]
				)
			)
		if editor.has("editor_drag_release"):
			var r: Dictionary = editor.editor_drag_release
			print(
				(
					"editor drag release (%d events): %.3f ms per event projected, finish %.2f ms"
					% [
						r.get("events", 0),
						r.get("motion_ms_per_event", NAN),
						r.get("finish_ms", NAN)
					]
				)
			)
	var asset_file: String = "res://build/bench/asset_results.json"
	if FileAccess.file_exists(asset_file):
		var assets: Dictionary = JSON.parse_string(FileAccess.get_file_as_string(asset_file))
		results.merge(assets)
		for row: Dictionary in assets.real_assets:
			print(
				(
					(
						"Fox %s: %d path samples in %.2f ms (240/s), %d keys retimed in %.2f ms"
						+ " (target <= 0.2 ms): %s"
					)
					% [
						row.clip,
						row.path_samples,
						row.path_sampling_ms,
						row["keys"],
						row.retime_ms,
						_verdict(row.retime_ms <= 0.2)
					]
				)
			)
	DirAccess.make_dir_recursive_absolute(ProjectSettings.globalize_path("res://build/bench"))
	var file: FileAccess = FileAccess.open("res://build/bench/results.json", FileAccess.WRITE)
	file.store_string(JSON.stringify(results, "  ", true))
	file.close()
	print("wrote build/bench/results.json")
	quit(0)


# A long wave at about 1 px per sample, as the projector resamples a path at
# the input's resolution: more samples means a longer path on screen.
func _path(n: int) -> Dictionary:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	times.resize(n)
	points.resize(n)
	for i: int in n:
		times[i] = float(i) / 240.0
		points[i] = Vector2(i * 0.7, 300.0 + 120.0 * sin(i * 0.02))
	return {"times": times, "points": points}


func _projection(n: int) -> Dictionary:
	var path: Dictionary = _path(n)
	var projector: DragimationDragProjector = DragimationDragProjector.new()
	projector.set_k(K)
	projector.set_path_2d(path.times, path.points, 1.0, 0.0)
	var resampled: PackedVector2Array = projector.get_points_2d()
	var cursors: PackedVector2Array = PackedVector2Array()
	for e: int in DRAG_EVENTS:
		var index: int = mini(resampled.size() - 1, roundi((e + 1) * EVENT_ADVANCE_PX))
		cursors.append(resampled[index] + Vector2(0.8, -0.6))
	var start: Vector2 = resampled[0]
	var cpp: float = _time_drag(projector, start, cursors)
	# The GDScript baseline is slow by design; fewer events keep it short.
	var gd_events: int = clampi(int(3e6 / n), 3, DRAG_EVENTS)
	var gd: GdBruteForce = GdBruteForce.new(resampled, K)
	var t0: int = Time.get_ticks_usec()
	for e: int in gd_events:
		gd.move(cursors[e])
	var gd_ns: float = (Time.get_ticks_usec() - t0) * 1000.0 / gd_events
	return {
		"samples": n,
		"cpp_ns_per_event": cpp,
		"gdscript_ns_per_event": gd_ns,
	}


# Through the bound class, one call per event as a drag makes them
# (DragimationDragPerformance.motion).
func _time_drag(
	projector: DragimationDragProjector, start: Vector2, cursors: PackedVector2Array
) -> float:
	var best: float = INF
	for repeat: int in 3:
		if projector.begin(start, 24.0, 0.0) != OK:
			push_error(projector.get_error_message())
			return NAN
		var t0: int = Time.get_ticks_usec()
		for cursor: Vector2 in cursors:
			projector.move(cursor)
		best = minf(best, (Time.get_ticks_usec() - t0) * 1000.0 / cursors.size())
	return best


func _verdict(met: bool) -> String:
	return "met" if met else "missed"


func _retime(keys: int) -> Dictionary:
	var animation: Animation = Animation.new()
	var length: float = 60.0
	animation.length = length
	var per_track: int = keys / 100
	for t: int in 100:
		var track: int = animation.add_track(Animation.TYPE_VALUE)
		animation.track_set_path(track, "Node%d:position:x" % t)
		for k: int in per_track:
			animation.track_insert_key(track, length * (k + 0.5) / per_track, float(k))
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var p: float = 0.0
	for i: int in 200:
		map.add(length * i / 200.0, p)
		p += 0.3 + 0.2 * sin(i * 0.1) * sin(i * 0.1)
	map.finalize(0.0, length, 1.0)
	var t0: int = Time.get_ticks_usec()
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	var ms: float = (Time.get_ticks_usec() - t0) / 1000.0
	if not result.is_ok():
		push_error(result.message)
	return {"keys": keys, "ms": ms}
