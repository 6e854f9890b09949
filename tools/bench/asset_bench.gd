extends SceneTree
## Real-asset benchmarks, run by `tools/dev bench` in a throwaway project that
## imported ../shared/data (tools/asset_project.py): path sampling of a Fox
## bone over each clip at 240 samples per second, and retiming each clip
## (and, for the ratio, the GDScript path on another copy of it).
## Writes the JSON file named by DRAGIMATION_BENCH_OUT.

const FOX: String = "res://data/gltf/Fox/Fox.glb"
const BONE: String = "b_Head_05"
const RATE: float = 240.0
const REPEATS: int = 3
const GdRetimer := preload("res://tools/bench/gd_retimer.gd")


func _initialize() -> void:
	_run.call_deferred()


func _run() -> void:
	var root: Node = (load(FOX) as PackedScene).instantiate()
	self.root.add_child(root)
	var player: AnimationPlayer = root.find_children("*", "AnimationPlayer")[0]
	var skeleton: Skeleton3D = root.find_children("*", "Skeleton3D")[0]
	var bone: int = skeleton.find_bone(BONE)
	var rows: Array = []
	for clip: StringName in player.get_animation_list():
		var animation: Animation = player.get_animation(clip)
		var sample_ms: float = INF
		var samples: int = 0
		for r: int in REPEATS:
			var t0: int = Time.get_ticks_usec()
			var sampled: DragimationSampledPath = DragimationPathSampler.sample(
				player, clip, skeleton, bone, RATE
			)
			sample_ms = minf(sample_ms, (Time.get_ticks_usec() - t0) / 1000.0)
			samples = sampled.times.size()
		var retime_ms: float = INF
		var gdscript_ms: float = INF
		var keys: int = 0
		var map: DragimationTimeMap = DragimationTimeMap.new()
		(
			map
			. from_dictionary(
				{
					"format": "dragimation-time-map",
					"version": 1,
					"source": [0.0, animation.length * 0.5, animation.length],
					"playback": [0.0, animation.length * 0.8, animation.length * 1.3],
				}
			)
		)
		for r: int in REPEATS:
			var copy: Animation = animation.duplicate(true)
			var t0: int = Time.get_ticks_usec()
			var result: DragimationRetimePlan = DragimationRetimer.retime(copy, map)
			retime_ms = minf(retime_ms, (Time.get_ticks_usec() - t0) / 1000.0)
			keys = result.key_count if result.is_ok() else -1
			var baseline: Animation = animation.duplicate(true)
			t0 = Time.get_ticks_usec()
			var done: bool = GdRetimer.retime(baseline, map)
			gdscript_ms = minf(gdscript_ms, (Time.get_ticks_usec() - t0) / 1000.0)
			if not done:
				keys = -1
		(
			rows
			. append(
				{
					"clip": str(clip),
					"length_s": animation.length,
					"bone": BONE,
					"path_samples": samples,
					"path_sampling_ms": sample_ms,
					"keys": keys,
					"retime_ms": retime_ms,
					"gdscript_retime_ms": gdscript_ms,
				}
			)
		)
		print(
			(
				(
					"Fox %-7s %5.2f s: %4d path samples in %7.2f ms; %5d keys retimed in %6.3f ms"
					+ " (the GDScript path %6.3f ms)"
				)
				% [clip, animation.length, samples, sample_ms, keys, retime_ms, gdscript_ms]
			)
		)
	root.queue_free()
	var out: String = OS.get_environment("DRAGIMATION_BENCH_OUT")
	var file: FileAccess = FileAccess.open(out, FileAccess.WRITE)
	file.store_string(JSON.stringify({"real_assets": rows}, "  ", true))
	file.close()
	quit(0)
