extends "res://tests/runner/test_case.gd"
## A drag on a 125 Hz whole-pixel mouse handed over at 60 fps where the
## feature starts and ends slowly (the demo's crouches): a quick reaction
## over a stalled press, a perfect hand's departure at the press and its
## arrival at the clip's end after the last whole pixel. The performers are
## the quality benchmark's (demo/game/scripted_performer.gd).

const DemoScene := preload("res://demo/game/demo_scene.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const Trial := preload("res://demo/game/trial.gd")
const RestsAndStalls := preload("res://addons/dragimation/techniques/rests_and_stalls.gd")
const CROUCHES: Array[String] = ["tutorial_jump", "jumping_lamp"]
const QUARTER_FRAME: float = 0.25


func test_a_quick_reaction_over_a_stalled_press_is_timed_from_the_known_events() -> void:
	# The hand sets off 0.05 s after the press while the frame that handles
	# the press stalls 0.15 s: a slow start's first pixels come in that
	# frame, placed at the pace of the motion after them.
	for name: String in CROUCHES + ["head_turn"]:
		var keys: Dictionary = _dragged(name, "reaction_quick")
		if keys.is_empty():
			continue
		assert_lt(keys.error_frames, QUARTER_FRAME, "%s: mean key error in frames" % name)


func test_a_slow_start_leaves_at_the_press() -> void:
	for name: String in CROUCHES:
		var keys: Dictionary = _dragged(name, "slow_start")
		if keys.is_empty():
			continue
		for k: int in range(1, keys.errors.size() - 1):
			assert_lt(absf(keys.errors[k]), QUARTER_FRAME, "%s key %d, in frames" % [name, k])


func test_the_arrival_at_the_end_is_read_past_the_last_pixel() -> void:
	# The path eases into its end: the last whole pixel shows the end 0.8-1.3
	# frames before the hand gets there.
	for name: String in CROUCHES:
		var keys: Dictionary = _dragged(name, "slow_start")
		if keys.is_empty():
			continue
		assert_lt(absf(keys.errors[-1]), QUARTER_FRAME, "%s last key, in frames" % name)


func test_a_shaking_hand_arrives_by_its_last_event() -> void:
	var period: float = 0.008
	# Slowing down into the end: each pixel takes longer than the one before.
	var at: PackedFloat64Array = PackedFloat64Array([0.0, 0.016, 0.04, 0.072, 0.112])
	var values: PackedFloat64Array = PackedFloat64Array([0.0, 0.02, 0.045, 0.075, 0.11])
	var steady: PackedVector2Array = PackedVector2Array(
		[Vector2(0, 0), Vector2(1, 0), Vector2(2, 0), Vector2(3, 0), Vector2(4, 0)]
	)
	var shaking: PackedVector2Array = steady.duplicate()
	shaking[2] = Vector2(1, 0)
	values[4] = 0.125  # the end, a little beyond the last pixel
	var moved_on: float = RestsAndStalls.arrival(at, values, 0, 4, period, steady)
	assert_gt(moved_on, at[4], "a steady hand went on past its last pixel")
	assert_lt(moved_on, at[4] + 0.05, "at its pace, not beyond it")
	var shook: float = RestsAndStalls.arrival(at, values, 0, 4, period, shaking)
	assert_lt(shook, at[4] + 1e-9, "a shaking hand's last pixel is where it stopped")
	assert_gt(shook, at[3], "after the event before")


# The drag of scene name by the benchmark's model: {"error_frames": mean
# key error, "errors": each key's signed error, in frames}; empty (and the
# test failed) when it did not run.
func _dragged(name: String, model: String) -> Dictionary:
	var opened: DragimationOutcome = DemoScene.open(name)
	assert_true(opened.is_ok(), opened.message)
	if not opened.is_ok():
		return {}
	var scene: RefCounted = opened.value
	scene.mount(add_child_autofree(Node.new()))
	var sampled: DragimationOutcome = scene.sample()
	assert_true(sampled.is_ok(), sampled.message)
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 1000
	var events: Array[Dictionary] = Performer.perform(
		scene, scene.screen_path(), Performer.MODELS[model], rng
	)
	var result: DragimationOutcome = Trial.run(scene, "C", events)
	assert_true(result.is_ok(), "%s: %s" % [name, result.message])
	if not result.is_ok():
		return {}
	var errors: PackedFloat64Array = PackedFloat64Array()
	for k: int in scene.target_keys.size():
		errors.append((result.value.achieved[k] - scene.target_keys[k]) * scene.fps)
	return {"error_frames": result.value.error_frames, "errors": errors}
