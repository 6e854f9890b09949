extends RefCounted
## `path FILE --animation A --feature NODE[:bone] [--player P] [--png OUT.png
## [--force]]`: the feature's motion path over the animation, sampled as the
## editor samples it, as JSON; with --png also its timing chart, written with
## the same safety as a retime (locked, through a checked temporary file).

const CliArguments := preload("res://addons/dragimation/cli/cli_arguments.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/files/scene_animations.gd")
const FileNames := preload("res://addons/dragimation/cli/file_names.gd")
const FileLock := preload("res://addons/dragimation/cli/safety/file_lock.gd")
const AtomicReplace := preload("res://addons/dragimation/cli/safety/atomic_replace.gd")
const WriteTarget := preload("res://addons/dragimation/cli/safety/write_target.gd")
const PathChart := preload("res://addons/dragimation/view/path_chart.gd")


## The outcome's value is the JSON text to print.
static func run(args: CliArguments) -> DragimationOutcome:
	if args.has("--png"):
		var writable: DragimationOutcome = WriteTarget.check(
			"--png", args.png, ["png"], "a chart", args.force
		)
		if not writable.is_ok():
			return writable
	return SceneAnimations.with_entry(
		args.file,
		args.player,
		args.animation,
		true,
		func(s: Dictionary, e: Dictionary) -> DragimationOutcome: return _sampled(args, s, e)
	)


static func _sampled(
	args: CliArguments, source: Dictionary, entry: Dictionary
) -> DragimationOutcome:
	var spec: String = args.feature
	var feature: Node = source.root.get_node_or_null(NodePath(spec.get_slice(":", 0)))
	if feature == null:
		return DragimationOutcome.failed(
			ERR_DOES_NOT_EXIST, "no node '%s' in %s" % [spec.get_slice(":", 0), args.file]
		)
	var bone: int = -1
	if spec.contains(":"):
		bone = (
			(feature as Skeleton3D).find_bone(spec.get_slice(":", 1))
			if feature is Skeleton3D
			else -1
		)
		if bone < 0:
			return DragimationOutcome.failed(
				ERR_DOES_NOT_EXIST,
				"no bone '%s' on %s" % [spec.get_slice(":", 1), spec.get_slice(":", 0)]
			)
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		entry.player, entry.name, feature, bone
	)
	if not sampled.is_ok():
		return sampled
	var animation: Animation = entry.animation
	var step: float = animation.step if animation.step > 0.0 else 1.0 / 30.0
	var points: Array = []
	for p: Vector3 in sampled.points:
		points.append([p.x, p.y, p.z])
	var out: Dictionary = {
		"animation": entry.qualified,
		"feature": spec,
		"times": Array(sampled.times),
		"points": points,
		"frame_step": step,
		"samples_per_second": DragimationPathSampler.DEFAULT_RATE,
	}
	if args.has("--png"):
		var chart: DragimationOutcome = _write_png(
			FileNames.absolute(args.png), PathChart.draw(sampled.times, sampled.points, step)
		)
		if not chart.is_ok():
			return chart
		out["png"] = args.png
	return DragimationOutcome.ok(JSON.stringify(out, "", true, true))


# Writes the chart to target with the same safety as a retime.
static func _write_png(target: String, image: Image) -> DragimationOutcome:
	var data: PackedByteArray = image.save_png_to_buffer()
	var held: DragimationOutcome = FileLock.lock(target)
	if not held.is_ok():
		return held
	var written: DragimationOutcome = AtomicReplace.write_file(
		target, data, PackedByteArray(), false, Callable()
	)
	FileLock.unlock(held)
	return written
