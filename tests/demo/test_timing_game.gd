extends "res://tests/runner/test_case.gd"
## The in-game timing mode, headless: a Dragimation trial performed in real
## time through the main view's input is scored, listed and written to CSV;
## a click resets to the equally spaced keys.

const TimingGame := preload("res://demo/game/timing_game.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const Score := preload("res://demo/game/timing_score.gd")
const TrialCsv := preload("res://tests/support/trial_csv.gd")
const CSV: String = "user://test_timing_game.csv"


func test_a_dragged_trial_is_scored_and_recorded() -> void:
	var game: Control = await _game()
	var view: Control = game._main
	var scene: RefCounted = view._scene
	assert_not_null(scene, "the first scene is shown")
	var keys_before: PackedFloat64Array = scene.key_times()
	var origin: Vector2 = view.get_global_rect().position
	var finished: Array = []
	view.trial_finished.connect(func(result: Dictionary) -> void: finished.append(result))
	_mouse(view, view.feature_on_screen(0.0) - origin, true)
	var start: float = Time.get_ticks_usec() / 1e6
	var end: float = scene.target_keys[scene.target_keys.size() - 1]
	var p: float = 0.0
	while p < end:
		await get_tree().create_timer(0.01).timeout
		p = minf(end, Time.get_ticks_usec() / 1e6 - start)
		var s: float = Performer.source_at(p, scene.target_keys, scene.source_keys)
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = view.feature_on_screen(s) - origin
		view._gui_input(motion)
	_mouse(view, view.feature_on_screen(scene.source_keys[-1]) - origin, false)
	assert_eq(finished.size(), 1, "the release ends the trial")
	if finished.is_empty():
		return
	var error: float = finished[0].error_frames
	# Real-time events from a timer: a few frames of slack, not a perfect score.
	assert_lt(error, 3.0, "a performer following the target scores near it")
	assert_has(game._results.text, "1/10", "the results table counts the trial")
	var rows: Array[Dictionary] = TrialCsv.read(CSV)
	assert_eq(rows.size(), 1, "one row in the CSV")
	if rows.size() == 1:
		assert_eq(rows[0].technique, "C")
		assert_eq(rows[0].scene, "tutorial_jump")
		assert_almost_eq(rows[0].error_frames, error, 1e-3)
	assert_ne(scene.key_times(), keys_before, "the result is applied and loops")
	# The next click resets to the equally spaced keys (and starts a new trial).
	_mouse(view, Vector2(5, 5), true)
	var reset: PackedFloat64Array = scene.key_times()
	for i: int in reset.size():
		assert_almost_eq(reset[i], keys_before[i], 1e-6, "key %d back" % i)
	_mouse(view, Vector2(5, 5), false)
	DirAccess.remove_absolute(ProjectSettings.globalize_path(CSV))


# The game in a 1280x720 frame, writing to a fresh test CSV.
func _game() -> Control:
	DirAccess.remove_absolute(ProjectSettings.globalize_path(CSV))
	var frame: Control = add_child_autofree(Control.new())
	frame.size = Vector2(1280, 720)
	var game: Control = TimingGame.new()
	game.csv_path = CSV
	frame.add_child(game)
	for i: int in 5:
		await get_tree().process_frame
	return game


func _mouse(view: Control, at: Vector2, pressed: bool) -> void:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	view._gui_input(event)


func test_ten_trials_make_a_set_whose_best_counts() -> void:
	var game: Control = await _game()
	var scores: Array[float] = [5.0, 4.0, 2.5, 3.0, 6.0, 1.25, 2.0, 4.5, 3.5, 7.0]
	for e: float in scores:
		game._on_trial_finished({"error_frames": e, "achieved": PackedFloat64Array([0.0, 1.0])})
	assert_has(game._status.text, "last of 10: your best is 1.25 frames")
	assert_has(game._results.text, "10/10    1.25", "the table shows the set's best")
	assert_eq(TrialCsv.read(CSV).size(), 10, "every trial is a CSV row")
	game._on_trial_finished({"error_frames": 9.0, "achieved": PackedFloat64Array([0.0, 1.0])})
	assert_has(game._results.text, " 1/10    9.00", "an 11th trial starts a new set")
	DirAccess.remove_absolute(ProjectSettings.globalize_path(CSV))
