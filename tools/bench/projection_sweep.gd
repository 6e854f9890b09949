extends SceneTree
## Dragimation's projection settings side by side (`tools/dev bench`, section
## "projection sweep"): each configuration of drag_performance.gd's options
## times every demo scene with the performers whose error the projection
## decides (perfect, 2 px jitter at 120 and 1000 Hz, corner cutting, the
## human-like model), 20 seeds each (as the quality benchmark). Prints
## mean and mean signed frames per scene and writes
## build/bench/projection_sweep.json; the defaults are the configuration
## named "default", and the sweep shows why.
## Optional user argument: a JSON list of configurations to run instead.

const DemoScene := preload("res://demo/game/demo_scene.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const Trial := preload("res://demo/game/trial.gd")
const SEEDS: int = 20
const MODELS: Array[String] = [
	"perfect", "jitter_2px", "jitter_2px_1000hz", "corner_cutting", "human"
]
const CONFIGS: Array[Dictionary] = [
	{"name": "default"},
	{"name": "no fit", "band": 0.0},
	{"name": "no fit, forward only", "band": 0.0, "hysteresis": 0.0},
	{"name": "fit band 48", "band": 48.0},
	{"name": "fit band 160", "band": 160.0},
	{"name": "direction 40", "direction": 40.0},
	{"name": "smoothing 8", "sigma": 8.0},
	{"name": "no fit rounding", "rounding": 0.0},
	{"name": "fit rounding 12", "rounding": 12.0},
	{"name": "fit rounding 20", "rounding": 20.0},
	# The corner_cutting model's own rounding: a near-zero score there is by
	# construction, so the default (16) stays below it.
	{"name": "fit rounding 24", "rounding": 24.0},
]


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	var configs: Array = CONFIGS
	var args: PackedStringArray = OS.get_cmdline_user_args()
	if args.size() > 0:
		configs = JSON.parse_string(args[0])
	var scenes: Array[RefCounted] = []
	for name: String in DemoScene.NAMES:
		var scene: RefCounted = _open(name)
		scene.mount(root)
		var sampled: DragimationOutcome = scene.sample()
		if not sampled.is_ok():
			push_error("%s: %s" % [scene.name, sampled.message])
		scenes.append(scene)
	var report: Array = []
	for config: Dictionary in configs:
		print("== %s %s" % [config.get("name", ""), str(config)])
		var rows: Dictionary = {}
		for model: String in MODELS:
			var line: String = "%-18s" % model
			rows[model] = {}
			for scene: RefCounted in scenes:
				var cell: Dictionary = _cell(scene, Performer.MODELS[model], config)
				rows[model][scene.name] = cell
				line += (
					" %s %.3f/%+.3f" % [scene.name.left(6), cell.mean_frames, cell.signed_frames]
				)
			print(line)
		report.append({"config": config, "results": rows})
	for scene: RefCounted in scenes:
		scene.unmount()
	var out: String = ProjectSettings.globalize_path("res://build/bench/projection_sweep.json")
	DirAccess.make_dir_recursive_absolute(out.get_base_dir())
	var file: FileAccess = FileAccess.open(out, FileAccess.WRITE)
	file.store_string(JSON.stringify(report, "\t", true) + "\n")
	file.close()
	print("wrote %s" % out)
	quit(0)


func _cell(scene: RefCounted, model: Dictionary, options: Dictionary) -> Dictionary:
	var runs: int = SEEDS if Performer.is_noisy(model) else 1
	var total: float = 0.0
	var signed: float = 0.0
	var ok: int = 0
	var screen: PackedVector2Array = scene.screen_path()
	for s: int in runs:
		var rng: RandomNumberGenerator = RandomNumberGenerator.new()
		rng.seed = 1000 + s
		var events: Array[Dictionary] = Performer.perform(scene, screen, model, rng)
		var result: DragimationOutcome = Trial.run(scene, "C", events, options)
		if not result.is_ok():
			continue
		ok += 1
		total += result.value.error_frames
		var achieved: PackedFloat64Array = result.value.achieved
		for i: int in achieved.size():
			signed += (achieved[i] - scene.target_keys[i]) * scene.fps / achieved.size()
		_revert(scene, result)
	return {
		"mean_frames": total / ok if ok > 0 else NAN,
		"signed_frames": signed / ok if ok > 0 else NAN,
		"failed": runs - ok,
	}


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
