extends SceneTree
## Timing quality (`tools/dev bench`, section "quality"): synthetic performers
## (demo/game/scripted_performer.gd, models documented there; every technique
## gets the same motor model in its own input space) time every demo scene
## with every technique; each cell is the mean frame error over 20 seeded
## runs with its 95 % interval and the mean signed error (late > 0). Writes
## build/bench/quality.json, quality.png (mean error per performer and
## technique over the scenes) and quality_human.png (the human-like model per
## scene and technique with 95 % intervals, as the paper's Fig. 7). Checks
## the targets: a perfect performer within 0.05 frames everywhere (the exit
## code), and reports Dragimation's: perfect <= 0.01, corner cutting <= 0.5,
## 2 px jitter at 120 and 1000 Hz <= 0.25, mean signed within +-0.05, a quick
## reaction over a stalled press and a slow start on a whole-pixel mouse
## <= 0.25.

const DemoScene := preload("res://demo/game/demo_scene.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const Trial := preload("res://demo/game/trial.gd")
const PixelText := preload("res://tools/bench/pixel_text.gd")
const SEEDS: int = 20
## Student's t at 97.5 % for SEEDS - 1 degrees of freedom.
const T_95: float = 2.093
const TECHNIQUES: Array[String] = ["A", "B", "C"]
const COLORS: Array[Color] = [
	Color(0.35, 0.65, 0.95), Color(0.95, 0.6, 0.25), Color(0.4, 0.85, 0.45)
]
const SMOOTHING_PX: Array[float] = [0.0, 4.0, 8.0, 16.0]
## The fit's trend filter (drag_performance.gd fit_trend) tried on the
## scene and performer it was chosen on.
const TREND: Array[float] = [0.0, 1.0, 2.0, 4.0]
const PERFECT_LIMIT: float = 0.05


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	var out_dir: String = ProjectSettings.globalize_path("res://build/bench")
	DirAccess.make_dir_recursive_absolute(out_dir)
	var results: Dictionary = {}
	var worst_perfect: float = 0.0
	for name: String in DemoScene.NAMES:
		var scene: RefCounted = _open(name)
		scene.mount(root)
		var sampled: DragimationOutcome = scene.sample()
		if not sampled.is_ok():
			push_error("%s: %s" % [scene.name, sampled.message])
		results[name] = {}
		for technique: String in TECHNIQUES:
			results[name][technique] = {}
			for model: String in Performer.MODELS:
				var cell: Dictionary = _cell(scene, technique, Performer.MODELS[model], {})
				results[name][technique][model] = cell
				if model == "perfect":
					worst_perfect = maxf(
						worst_perfect, cell.mean_frames if cell.failed == 0 else INF
					)
		scene.unmount()
	var smoothing: Dictionary = _smoothing()
	var trend: Dictionary = _trend_sweep()
	var helps: bool = smoothing.error_frames.min() < smoothing.error_frames[0]
	var dragimation: Dictionary = _dragimation_targets(results)
	var report: Dictionary = {
		"seeds": SEEDS,
		"models": Performer.MODELS,
		"techniques": Trial.TECHNIQUES,
		"results": results,
		"ranking_human": _ranking(results, "human"),
		"smoothing_on_bouncing_ball_corner_cutting": smoothing,
		"fit_trend_sweep": trend,
		"targets":
		{
			"perfect_worst_frames": worst_perfect,
			"perfect_within_0.05_frames": worst_perfect <= PERFECT_LIMIT,
			"smoothing_lowers_corner_cutting_error": helps,
			"dragimation": dragimation,
		},
	}
	var file: FileAccess = FileAccess.open(out_dir.path_join("quality.json"), FileAccess.WRITE)
	file.store_string(JSON.stringify(report, "\t", true) + "\n")
	file.close()
	_print_table(results)
	print(
		(
			"smoothing sigma px %s -> Dragimation error %s frames (ball, corner cutting, no fit rounding)"
			% [str(smoothing.sigma_px), _list(smoothing.error_frames)]
		)
	)
	print(
		(
			"fit trend %s -> Dragimation error %s frames (%s, %s)"
			% [str(trend.trend), _list(trend.error_frames), trend.scene, trend.model]
		)
	)
	print(
		(
			"perfect performer worst error %.4f frames (target <= %.2f): %s"
			% [worst_perfect, PERFECT_LIMIT, "met" if worst_perfect <= PERFECT_LIMIT else "MISSED"]
		)
	)
	print("cusp smoothing helps under corner cutting: %s" % ("yes" if helps else "NO"))
	for name: String in dragimation:
		var row: Dictionary = dragimation[name]
		print(
			(
				"Dragimation %s: worst %.3f frames (target %s): %s"
				% [name, row.worst, row.target, "met" if row.met else "MISSED"]
			)
		)
	var cost: float = 0.0
	for name: String in results:
		cost = maxf(cost, results[name]["C"]["human"].trial_us_per_event)
	print(
		"Dragimation trial, human-like model: worst %.1f us per event (timing, fit, retime)" % cost
	)
	print(
		(
			"ranking by the human-like model (mean frames over the scenes): %s"
			% str(report.ranking_human)
		)
	)
	_chart(results, out_dir.path_join("quality.png"))
	_human_chart(results, out_dir.path_join("quality_human.png"))
	print("wrote %s and quality.png" % out_dir.path_join("quality.json"))
	quit(0 if worst_perfect <= PERFECT_LIMIT and helps else 1)


# Mean frame error of one technique and performer on scene over the seeds
# (one run when the model has no noise), its 95 % interval and the mean
# signed error.
func _cell(
	scene: RefCounted, technique: String, model: Dictionary, options: Dictionary
) -> Dictionary:
	var runs: int = SEEDS if Performer.is_noisy(model) else 1
	var errors: Array[float] = []
	var signed: float = 0.0
	var failed: int = 0
	var spent_us: int = 0
	var event_count: int = 0
	var screen: PackedVector2Array = scene.screen_path()
	for s: int in runs:
		var rng: RandomNumberGenerator = RandomNumberGenerator.new()
		rng.seed = 1000 + s
		var events: Array[Dictionary] = Performer.perform(scene, screen, model, rng)
		var t0: int = Time.get_ticks_usec()
		var result: DragimationOutcome = Trial.run(scene, technique, events, options)
		spent_us += Time.get_ticks_usec() - t0
		event_count += events.size()
		if result.is_ok():
			errors.append(result.value.error_frames)
			var achieved: PackedFloat64Array = result.value.achieved
			var total: float = 0.0
			for i: int in achieved.size():
				total += achieved[i] - scene.target_keys[i]
			signed += total / achieved.size() * scene.fps
			_revert(scene, result)
		else:
			failed += 1
	var ok: int = errors.size()
	var mean: float = NAN
	var half: float = 0.0
	if ok > 0:
		mean = 0.0
		for e: float in errors:
			mean += e / ok
		if ok > 1:
			var variance: float = 0.0
			for e: float in errors:
				variance += (e - mean) * (e - mean) / (ok - 1)
			half = T_95 * sqrt(variance / ok)
	return {
		"mean_frames": mean,
		"ci95_frames": [mean - half, mean + half],
		"mean_signed_frames": signed / ok if ok > 0 else NAN,
		"runs": runs,
		"failed": failed,
		# The whole trial (events, timing, fit, retime) per event.
		"trial_us_per_event": float(spent_us) / maxi(event_count, 1),
	}


# Dragimation's targets over the scenes: worst cell per check.
func _dragimation_targets(results: Dictionary) -> Dictionary:
	var checks: Dictionary = {
		"perfect": ["perfect", "mean_frames", 0.01],
		"corner_cutting": ["corner_cutting", "mean_frames", 0.5],
		"jitter_2px_120hz": ["jitter_2px", "mean_frames", 0.25],
		"jitter_2px_1000hz": ["jitter_2px_1000hz", "mean_frames", 0.25],
		"signed_jitter_120hz": ["jitter_2px", "mean_signed_frames", 0.05],
		"signed_jitter_1000hz": ["jitter_2px_1000hz", "mean_signed_frames", 0.05],
		"signed_perfect": ["perfect", "mean_signed_frames", 0.05],
		"reaction_quick": ["reaction_quick", "mean_frames", 0.25],
		"slow_start": ["slow_start", "mean_frames", 0.25],
	}
	var out: Dictionary = {}
	for check: String in checks:
		var model: String = checks[check][0]
		var field: String = checks[check][1]
		var worst: float = 0.0
		for name: String in results:
			var v: float = results[name]["C"][model][field]
			worst = maxf(worst, absf(v) if not is_nan(v) else INF)
		out[check] = {"worst": worst, "target": checks[check][2], "met": worst <= checks[check][2]}
	return out


# Techniques by their mean error over the scenes under model, best first.
func _ranking(results: Dictionary, model: String) -> Array:
	var rows: Array = []
	for technique: String in TECHNIQUES:
		var total: float = 0.0
		for name: String in results:
			total += results[name][technique][model].mean_frames / results.size()
		rows.append({"technique": Trial.TECHNIQUES[technique], "mean_frames": total})
	rows.sort_custom(
		func(a: Dictionary, b: Dictionary) -> bool: return a.mean_frames < b.mean_frames
	)
	return rows


# As the paper's Fig. 7: per scene, the human-like model's mean error of A,
# B and C with its 95 % interval.
func _human_chart(results: Dictionary, path: String) -> void:
	var size: Vector2i = Vector2i(1000, 520)
	var image: Image = Image.create(size.x, size.y, false, Image.FORMAT_RGBA8)
	image.fill(Color(0.13, 0.14, 0.17))
	var top: float = 0.1
	for name: String in results:
		for technique: String in TECHNIQUES:
			top = maxf(top, results[name][technique].human.ci95_frames[1])
	var plot: Rect2i = Rect2i(70, 60, size.x - 100, size.y - 140)
	image.fill_rect(Rect2i(plot.position.x, plot.end.y, plot.size.x, 2), Color(0.7, 0.7, 0.7))
	image.fill_rect(Rect2i(plot.position.x, plot.position.y, 2, plot.size.y), Color(0.7, 0.7, 0.7))
	PixelText.draw(
		image,
		Vector2i(70, 16),
		"HUMAN-LIKE PERFORMER: MEAN FRAME ERROR AND 95 PCT INTERVAL",
		3,
		Color.WHITE
	)
	PixelText.draw(image, Vector2i(6, plot.position.y - 4), "%.2f" % top, 2, Color.WHITE)
	PixelText.draw(image, Vector2i(6, plot.end.y - 10), "0", 2, Color.WHITE)
	var names: Array = results.keys()
	var group: int = plot.size.x / names.size()
	for g: int in names.size():
		var x0: int = plot.position.x + g * group + 14
		for b: int in TECHNIQUES.size():
			var cell: Dictionary = results[names[g]][TECHNIQUES[b]].human
			var h: int = _bar_height(cell.mean_frames, top, plot.size.y)
			var bar: Rect2i = Rect2i(x0 + b * 44, plot.end.y - h, 38, h)
			image.fill_rect(bar, COLORS[b])
			var lo: int = plot.end.y - _bar_height(cell.ci95_frames[0], top, plot.size.y)
			var hi: int = plot.end.y - _bar_height(cell.ci95_frames[1], top, plot.size.y)
			image.fill_rect(Rect2i(bar.position.x + 18, hi, 2, maxi(1, lo - hi)), Color.WHITE)
			image.fill_rect(Rect2i(bar.position.x + 12, hi, 14, 2), Color.WHITE)
			image.fill_rect(Rect2i(bar.position.x + 12, lo, 14, 2), Color.WHITE)
			PixelText.draw(
				image, Vector2i(bar.position.x + 12, plot.end.y + 8), TECHNIQUES[b], 3, COLORS[b]
			)
		PixelText.draw(
			image, Vector2i(x0, plot.end.y + 34), str(names[g]).replace("_", " "), 2, Color.WHITE
		)
	var legend: String = "A SKETCHING   B SCRUBBING   C DRAGIMATION"
	PixelText.draw(image, Vector2i(70, size.y - 30), legend, 3, Color(0.8, 0.8, 0.8))
	image.save_png(path)


func _bar_height(value: float, top: float, height: int) -> int:
	return roundi(height * clampf(value / top, 0.0, 1.0)) if not is_nan(value) else 0


# The projection's own smoothing on the ball under corner cutting, with the
# fit's rounding off (with it on, the fit already times the cut corners and
# smoothing the path has nothing left to win; the sweep shows both).
func _smoothing() -> Dictionary:
	var scene: RefCounted = _open("bouncing_ball")
	scene.mount(root)
	var sampled: DragimationOutcome = scene.sample()
	if not sampled.is_ok():
		push_error("%s: %s" % [scene.name, sampled.message])
	var errors: Array[float] = []
	for sigma: float in SMOOTHING_PX:
		var cell: Dictionary = _cell(
			scene, "C", Performer.MODELS.corner_cutting, {"sigma": sigma, "rounding": 0.0}
		)
		errors.append(cell.mean_frames)
	scene.unmount()
	return {"sigma_px": SMOOTHING_PX, "error_frames": errors}


# Dragimation with each TREND on head_turn under 2 px jitter at 120 Hz (the
# row the filter was chosen for; every other row is in the main table).
func _trend_sweep() -> Dictionary:
	var scene: RefCounted = _open("head_turn")
	scene.mount(root)
	scene.sample()
	var errors: Array[float] = []
	var signed: Array[float] = []
	for trend: float in TREND:
		var cell: Dictionary = _cell(scene, "C", Performer.MODELS.jitter_2px, {"trend": trend})
		errors.append(cell.mean_frames)
		signed.append(cell.mean_signed_frames)
	scene.unmount()
	return {
		"scene": "head_turn",
		"model": "jitter_2px",
		"trend": TREND,
		"error_frames": errors,
		"mean_signed_frames": signed,
	}


func _print_table(results: Dictionary) -> void:
	var models: Array = Performer.MODELS.keys()
	var header: String = "%-14s %-3s" % ["scene", "t"]
	for m: String in models:
		header += " %14s" % m
	print("quality: mean frame error (lower is better)")
	print(header)
	for name: String in results:
		for technique: String in TECHNIQUES:
			var line: String = "%-14s %-3s" % [name, technique]
			for m: String in models:
				var cell: Dictionary = results[name][technique][m]
				var shown: String = (
					"%.3f" % cell.mean_frames if cell.failed == 0 else "%d failed" % cell.failed
				)
				line += " %14s" % shown
			print(line)


# Grouped bars: per performer, the mean error over scenes of A, B and C.
func _chart(results: Dictionary, path: String) -> void:
	var models: Array = Performer.MODELS.keys()
	var size: Vector2i = Vector2i(1000, 520)
	var image: Image = Image.create(size.x, size.y, false, Image.FORMAT_RGBA8)
	image.fill(Color(0.13, 0.14, 0.17))
	var means: Array = []
	var top: float = 0.0
	for m: String in models:
		var row: Array[float] = []
		for technique: String in TECHNIQUES:
			var total: float = 0.0
			for name: String in results:
				total += results[name][technique][m].mean_frames
			row.append(total / results.size())
			top = maxf(top, row[-1])
		means.append(row)
	top = maxf(top, 0.1)
	var plot: Rect2i = Rect2i(70, 60, size.x - 100, size.y - 140)
	image.fill_rect(Rect2i(plot.position.x, plot.end.y, plot.size.x, 2), Color(0.7, 0.7, 0.7))
	image.fill_rect(Rect2i(plot.position.x, plot.position.y, 2, plot.size.y), Color(0.7, 0.7, 0.7))
	PixelText.draw(
		image, Vector2i(70, 16), "MEAN FRAME ERROR BY PERFORMER (LOWER IS BETTER)", 3, Color.WHITE
	)
	PixelText.draw(image, Vector2i(6, plot.position.y - 4), "%.2f" % top, 2, Color.WHITE)
	PixelText.draw(image, Vector2i(6, plot.end.y - 10), "0", 2, Color.WHITE)
	var group: int = plot.size.x / models.size()
	for g: int in models.size():
		var x0: int = plot.position.x + g * group + 14
		for b: int in TECHNIQUES.size():
			var value: float = means[g][b]
			var h: int = (
				roundi(plot.size.y * clampf(value / top, 0.0, 1.0)) if not is_nan(value) else 0
			)
			var bar: Rect2i = Rect2i(x0 + b * 44, plot.end.y - h, 38, h)
			image.fill_rect(bar, COLORS[b])
			PixelText.draw(
				image, Vector2i(bar.position.x + 12, plot.end.y + 8), TECHNIQUES[b], 3, COLORS[b]
			)
		PixelText.draw(
			image, Vector2i(x0, plot.end.y + 34), str(models[g]).replace("_", " "), 2, Color.WHITE
		)
	var legend: String = "A SKETCHING   B SCRUBBING   C DRAGIMATION"
	PixelText.draw(image, Vector2i(70, size.y - 30), legend, 3, Color(0.8, 0.8, 0.8))
	image.save_png(path)


func _list(values: Array) -> String:
	var parts: PackedStringArray = []
	for v: float in values:
		parts.append("%.3f" % v)
	return "[%s]" % ", ".join(parts)


# A demo scene; one that does not open is said here and stops the run.
func _open(scene_name: String) -> RefCounted:
	var opened: DragimationOutcome = DemoScene.open(scene_name)
	if not opened.is_ok():
		push_error(opened.message)
		quit(1)
	return opened.value


func _revert(scene: RefCounted, result: DragimationOutcome) -> void:
	var reverted: DragimationOutcome = Trial.revert(scene, result)
	if not reverted.is_ok():
		push_error(reverted.message)
