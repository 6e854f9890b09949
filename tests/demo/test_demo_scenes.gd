extends "res://tests/runner/test_case.gd"
## The demo's scenes, score and trials: every scene loads with its target
## timing, perfect performers of all three techniques reach it, the score
## formula matches hand-computed cases, and the CSV round-trips.

const DemoScene := preload("res://demo/game/demo_scene.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const Trial := preload("res://demo/game/trial.gd")
const Score := preload("res://demo/game/timing_score.gd")
const TrialCsv := preload("res://tests/support/trial_csv.gd")
const CSV: String = "user://test_demo_trials.csv"


func test_every_scene_loads_with_equal_spacing_and_a_target() -> void:
	assert_eq(DemoScene.NAMES.size(), 4)
	for name: String in DemoScene.NAMES:
		var opened: DragimationOutcome = DemoScene.open(name)
		assert_true(opened.is_ok(), opened.message)
		if not opened.is_ok():
			continue
		var scene: RefCounted = opened.value
		var keys: PackedFloat64Array = scene.key_times()
		_assert_same_keys(keys, scene.source_keys, "%s: the keys the target names" % name)
		var gap: float = keys[1] - keys[0]
		for i: int in range(1, keys.size()):
			assert_almost_eq(keys[i] - keys[i - 1], gap, 1e-5, "%s: equally spaced" % name)
		for track: int in scene.animation.get_track_count():
			for k: int in scene.animation.track_get_key_count(track):
				assert_almost_eq(scene.animation.track_get_key_time(track, k), keys[k], 1e-6)
		var target: PackedFloat64Array = scene.target_keys
		for i: int in range(1, target.size()):
			assert_gt(target[i], target[i - 1], "%s: target in order" % name)
		assert_gt(Score.frame_error(keys, target, scene.fps), 1.0, "%s: the target differs" % name)
		scene.root.free()


func test_a_missing_scene_is_refused_with_its_name() -> void:
	# The loader and the JSON parser each say it failed: three engine errors.
	expect_engine_errors(3)
	var opened: DragimationOutcome = DemoScene.open("no_such_scene")
	assert_false(opened.is_ok())
	assert_eq(opened.error, ERR_FILE_NOT_FOUND)
	assert_has(opened.message, "demo scene no_such_scene: missing")
	assert_null(opened.value)


func test_committed_scenes_are_what_their_builders_make() -> void:
	for name: String in DemoScene.NAMES:
		var builder: GDScript = load("res://demo/scenes/build/%s.gd" % name)
		var made: Dictionary = builder.build()
		var scene: RefCounted = DemoScene.open(name).value
		var fresh: Animation = (made.root.get_node("Player") as AnimationPlayer).get_animation(
			&"act"
		)
		assert_eq(fresh.get_track_count(), scene.animation.get_track_count(), name)
		for track: int in fresh.get_track_count():
			for k: int in fresh.track_get_key_count(track):
				assert_almost_eq(
					scene.animation.track_get_key_value(track, k),
					fresh.track_get_key_value(track, k),
					1e-4,
					(
						"%s track %d key %d (run tools/dev demo-scenes after a change)"
						% [name, track, k]
					)
				)
		_assert_same_keys(scene.target_keys, PackedFloat64Array(made.target_keys), name + " target")
		assert_eq(str(made.feature), str(scene.root.get_path_to(scene.feature)), name)
		made.root.free()
		scene.root.free()


func test_perfect_performers_reach_every_target() -> void:
	for name: String in DemoScene.NAMES:
		var scene: RefCounted = _scene_in_tree(name)
		for technique: String in ["A", "B", "C"]:
			var rng: RandomNumberGenerator = RandomNumberGenerator.new()
			var events: Array[Dictionary] = Performer.perform(
				scene, scene.screen_path(), Performer.MODELS.perfect, rng
			)
			var result: DragimationOutcome = Trial.run(scene, technique, events)
			assert_true(result.is_ok(), "%s %s: %s" % [name, technique, result.message])
			if result.is_ok():
				assert_lt(
					result.value.error_frames, 0.05, "%s %s within 0.05 frames" % [name, technique]
				)
				var reverted: DragimationOutcome = Trial.revert(scene, result)
				assert_true(reverted.is_ok(), reverted.message)
				_assert_same_keys(scene.key_times(), scene.source_keys, "revert restores the keys")


func test_the_reference_map_plays_the_target() -> void:
	var scene: RefCounted = DemoScene.open("bouncing_ball").value
	var result: DragimationOutcome = Trial.apply(scene, scene.target_map())
	assert_true(result.is_ok())
	assert_lt(result.value.error_frames, 1e-3, "the reference is the target")
	scene.root.free()


func test_score_formula_by_hand() -> void:
	var target: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 2.0])
	# Offsets 0, +0.1 s, -0.2 s at 30 fps: (0 + 3 + 6) / 3 = 3 frames.
	var achieved: PackedFloat64Array = PackedFloat64Array([0.0, 1.1, 1.8])
	assert_almost_eq(Score.frame_error(achieved, target, 30.0), 3.0, 1e-9)
	assert_almost_eq(Score.frame_error(target, target, 30.0), 0.0, 1e-12)
	# At 24 fps one key 0.5 s late of four: 12 / 4 = 3 frames.
	var four: PackedFloat64Array = PackedFloat64Array([0.0, 0.5, 1.0, 1.5])
	var late: PackedFloat64Array = PackedFloat64Array([0.0, 0.5, 1.5, 1.5])
	assert_almost_eq(Score.frame_error(late, four, 24.0), 3.0, 1e-9)
	assert_true(is_nan(Score.frame_error(target, four, 30.0)), "different key counts")
	assert_almost_eq(Score.best([4.0, NAN, 2.5, 3.0]), 2.5, 1e-12, "the best trial counts")
	assert_true(is_nan(Score.best([])))


func test_csv_round_trips() -> void:
	DirAccess.remove_absolute(ProjectSettings.globalize_path(CSV))
	var rows: Array = [
		["2026-12-13T10:00:00", "head_turn", "C", 1, "1.2500", 9],
		["2026-12-13T10:00:30", "head_turn", "C", 2, "0.7500", 9],
	]
	assert_eq(Score.append_csv(CSV, rows.slice(0, 1)), OK)
	assert_eq(Score.append_csv(CSV, rows.slice(1)), OK, "appends to an existing file")
	var back: Array[Dictionary] = TrialCsv.read(CSV)
	assert_eq(back.size(), 2)
	assert_eq(back[0].scene, "head_turn")
	assert_eq(back[1].trial, 2)
	assert_almost_eq(back[1].error_frames, 0.75, 1e-9)
	assert_eq(back[0].technique, "C")
	var lines: PackedStringArray = FileAccess.get_file_as_string(CSV).strip_edges().split("\n")
	assert_eq(lines.size(), 3, "one header, two rows")
	DirAccess.remove_absolute(ProjectSettings.globalize_path(CSV))


func _scene_in_tree(name: String) -> RefCounted:
	var scene: RefCounted = DemoScene.open(name).value
	var holder: Node = add_child_autofree(Node.new())
	scene.mount(holder)
	var sampled: DragimationOutcome = scene.sample()
	assert_true(sampled.is_ok(), sampled.message)
	return scene


# Key times are stored as 32-bit floats in a scene, as doubles in JSON.
func _assert_same_keys(got: PackedFloat64Array, expected: PackedFloat64Array, text: String) -> void:
	assert_eq(got.size(), expected.size(), text)
	for i: int in mini(got.size(), expected.size()):
		assert_almost_eq(got[i], expected[i], 1e-6, "%s (key %d)" % [text, i])
