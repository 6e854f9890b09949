extends RefCounted
## The headless demo: a scripted, perfect Dragimation trial on every scene.
## Prints each scene's frame error before (equally spaced keys) and after,
## and writes a before/after timing chart (a tick per frame along the path:
## dense is slow) to build/demo/. Passes only when every error after is
## below 0.05 frames.

const DemoScene := preload("res://demo/game/demo_scene.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const Trial := preload("res://demo/game/trial.gd")
const Score := preload("res://demo/game/timing_score.gd")
const PathChart := preload("res://addons/dragimation/view/path_chart.gd")
const LIMIT_FRAMES: float = 0.05


## Runs every scene under parent; returns the exit code (0: all passed).
static func run(parent: Node, out_dir: String) -> int:
	DirAccess.make_dir_recursive_absolute(out_dir)
	var failures: int = 0
	for name: String in DemoScene.NAMES:
		var opened: DragimationOutcome = DemoScene.open(name)
		if not opened.is_ok():
			print("FAIL %s: %s" % [name, opened.message])
			failures += 1
			continue
		var scene: RefCounted = opened.value
		scene.mount(parent)
		var line: String = _one(scene, out_dir)
		print(line)
		if not line.begins_with("PASS"):
			failures += 1
		scene.unmount()
	print(
		(
			"Dragimation demo: %d of %d scenes timed within %.2f frames"
			% [DemoScene.NAMES.size() - failures, DemoScene.NAMES.size(), LIMIT_FRAMES]
		)
	)
	return 0 if failures == 0 else 1


static func _one(scene: RefCounted, out_dir: String) -> String:
	var sampled: DragimationOutcome = scene.sample()
	if not sampled.is_ok():
		return "FAIL %s: %s" % [scene.name, sampled.message]
	var before: float = Score.frame_error(scene.key_times(), scene.target_keys, scene.fps)
	var screen: PackedVector2Array = scene.screen_path()
	var before_chart: String = _chart(scene, screen, out_dir.path_join(scene.name + "_before.png"))
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	var events: Array[Dictionary] = Performer.perform(scene, screen, Performer.MODELS.perfect, rng)
	var result: DragimationOutcome = Trial.run(scene, "C", events)
	if not result.is_ok():
		return "FAIL %s: %s" % [scene.name, result.message]
	sampled = scene.sample()
	if not sampled.is_ok():
		return "FAIL %s: %s" % [scene.name, sampled.message]
	var after_chart: String = _chart(
		scene, scene.screen_path(), out_dir.path_join(scene.name + "_after.png")
	)
	_side_by_side(before_chart, after_chart, out_dir.path_join(scene.name + ".png"))
	var after: float = result.value.error_frames
	return (
		"%s %-14s before %6.3f frames, after %6.4f frames (%d keys; chart %s)"
		% [
			"PASS" if after < LIMIT_FRAMES else "FAIL",
			scene.name,
			before,
			after,
			scene.target_keys.size(),
			out_dir.path_join(scene.name + ".png"),
		]
	)


static func _chart(scene: RefCounted, screen: PackedVector2Array, path: String) -> String:
	var flat: PackedVector3Array = PackedVector3Array()
	for p: Vector2 in screen:
		flat.append(Vector3(p.x, p.y, 0.0))
	var written: DragimationOutcome = PathChart.write(path, scene.times, flat, 1.0 / scene.fps)
	if not written.is_ok():
		push_error(written.message)
	return path


# Before on the left, after on the right, one image.
static func _side_by_side(left: String, right: String, path: String) -> void:
	var a: Image = Image.load_from_file(left)
	var b: Image = Image.load_from_file(right)
	if a == null or b == null:
		return
	var both: Image = Image.create(
		a.get_width() + b.get_width() + 8, a.get_height(), false, a.get_format()
	)
	both.fill(Color.BLACK)
	both.blit_rect(a, Rect2i(Vector2i.ZERO, a.get_size()), Vector2i.ZERO)
	both.blit_rect(b, Rect2i(Vector2i.ZERO, b.get_size()), Vector2i(a.get_width() + 8, 0))
	both.save_png(path)
