extends Control
## The in-game timing mode: pick a scene and a technique (A Sketching, B
## Scrubbing, C Dragimation, coded as in the paper's study) and time the main
## view to the reference looping in the inset. Each trial's score is the mean
## key offset from the target in frames; the best of 10 counts. Results show
## on screen and are appended to user://dragimation_trials.csv.

const DemoScene := preload("res://demo/game/demo_scene.gd")
const Trial := preload("res://demo/game/trial.gd")
const Score := preload("res://demo/game/timing_score.gd")
const StageView := preload("res://demo/game/stage_view.gd")
const Performer := preload("res://demo/game/scripted_performer.gd")
const TRIALS: int = 10
const CODES: Array[String] = ["A", "B", "C"]

## Where trial rows are appended (tests point it elsewhere).
var csv_path: String = "user://dragimation_trials.csv"

var _scenes: OptionButton
var _techniques: OptionButton
var _status: Label
var _results: Label
var _apply: Button
var _main: StageView
var _reference: StageView
var _errors: Dictionary = {}


func _ready() -> void:
	set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	var column: VBoxContainer = VBoxContainer.new()
	column.set_anchors_and_offsets_preset(Control.PRESET_FULL_RECT)
	add_child(column)
	var bar: HBoxContainer = HBoxContainer.new()
	column.add_child(bar)
	_scenes = OptionButton.new()
	for name: String in DemoScene.NAMES:
		_scenes.add_item(name.replace("_", " "))
	_scenes.item_selected.connect(_on_scene_selected)
	bar.add_child(_scenes)
	_techniques = OptionButton.new()
	for code: String in CODES:
		_techniques.add_item("%s  %s" % [code, Trial.TECHNIQUES[code]])
	_techniques.select(2)
	_techniques.item_selected.connect(_on_technique_selected)
	bar.add_child(_techniques)
	_apply = Button.new()
	_apply.text = "Apply"
	_apply.pressed.connect(_on_apply)
	bar.add_child(_apply)
	_status = Label.new()
	_status.autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
	column.add_child(_status)
	var body: HBoxContainer = HBoxContainer.new()
	body.size_flags_vertical = Control.SIZE_EXPAND_FILL
	column.add_child(body)
	_main = StageView.new(true)
	_main.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	_main.trial_finished.connect(_on_trial_finished)
	_main.said.connect(_say)
	body.add_child(_main)
	var side: VBoxContainer = VBoxContainer.new()
	side.custom_minimum_size = Vector2(340, 0)
	body.add_child(side)
	var reference_label: Label = Label.new()
	reference_label.text = "Reference (the target timing)"
	side.add_child(reference_label)
	_reference = StageView.new(false)
	_reference.custom_minimum_size = Vector2(340, 220)
	side.add_child(_reference)
	_results = Label.new()
	_results.add_theme_font_override("font", SystemFont.new())
	_results.autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
	_results.custom_minimum_size = Vector2(340, 0)
	side.add_child(_results)
	var checks: String = OS.get_environment("DRAGIMATION_DEMO_CHECK_DIR")
	if not checks.is_empty():
		csv_path = checks.path_join("trials.csv")
		var code: int = CODES.find(OS.get_environment("DRAGIMATION_DEMO_CHECK_TECHNIQUE"))
		_techniques.select(code if code >= 0 else 2)
		_write_check_plan.call_deferred(checks)
	_on_scene_selected(0)


func _unhandled_key_input(event: InputEvent) -> void:
	if event is InputEventKey and event.pressed and event.keycode in [KEY_ENTER, KEY_KP_ENTER]:
		_on_apply()


# For the windowed checks (tests/windowed/game_*.sh): where a perfect
# performer's cursor goes with the current technique (on the feature, along
# the bar, or a stroke beside the path), 100 points a second, on screen.
func _write_check_plan(dir: String) -> void:
	for i: int in 30:
		await get_tree().process_frame
	var scene: RefCounted = _main.get_scene()
	var points: Array = []
	var end: float = scene.target_keys[scene.target_keys.size() - 1]
	var window: Vector2 = Vector2(DisplayServer.window_get_position())
	for i: int in ceili(end * 100.0) + 1:
		var s: float = Performer.source_at(i / 100.0, scene.target_keys, scene.source_keys)
		var at: Vector2 = _main.feature_on_screen(s)
		if _main.technique == "B":
			at = _main.bar_point(s / scene.animation.length)
		elif _main.technique == "A":
			var start: Vector2 = _main.feature_on_screen(0.0)
			at = start + (at - start) * Trial.SKETCH_SCALE + Trial.SKETCH_OFFSET
		at += window
		points.append([roundi(at.x), roundi(at.y)])
	var file: FileAccess = FileAccess.open(dir.path_join("plan.json"), FileAccess.WRITE)
	file.store_string(JSON.stringify({"points": points}))
	file.close()


func _on_scene_selected(index: int) -> void:
	var name: String = DemoScene.NAMES[index]
	var opened: DragimationOutcome = DemoScene.open(name)
	_main.show_scene(opened.value)
	var reference: DragimationOutcome = DemoScene.open(name)
	_reference.show_scene(reference.value)
	if reference.is_ok():
		_reference.show_result(Trial.apply(reference.value, reference.value.target_map()))
	_on_technique_selected(_techniques.selected)
	if not opened.is_ok():
		_say(opened.message)


func _on_technique_selected(index: int) -> void:
	_main.technique = CODES[index]
	_apply.visible = CODES[index] == "A"
	_main.reset()
	_say(_help())
	_show_results()


func _on_apply() -> void:
	_main.apply_sketch()


func _on_trial_finished(result: Dictionary) -> void:
	var key: String = _key()
	var errors: Array = _errors.get(key, [])
	if errors.size() >= TRIALS:
		errors = []
	errors.append(result.error_frames)
	_errors[key] = errors
	var scene: String = DemoScene.NAMES[_scenes.selected]
	var row: Array = [
		Time.get_datetime_string_from_system(),
		scene,
		_main.technique,
		errors.size(),
		"%.4f" % result.error_frames,
		result.achieved.size()
	]
	var written: Error = Score.append_csv(csv_path, [row])
	var done: String = "Click to reset and try again."
	if errors.size() == TRIALS:
		done = (
			(
				"That was the last of %d: your best is %.2f frames. Pick another technique or "
				+ "scene, or click to start a new set."
			)
			% [TRIALS, Score.best(errors)]
		)
	_say(
		(
			"Trial %d of %d: %.2f frames off the target. %s%s"
			% [
				errors.size(),
				TRIALS,
				result.error_frames,
				done,
				"" if written == OK else " (could not write %s)" % csv_path
			]
		)
	)
	_show_results()


func _show_results() -> void:
	var lines: PackedStringArray = ["technique      trials   best (frames)"]
	for code: String in CODES:
		var errors: Array = _errors.get(_key(code), [])
		var best: float = Score.best(errors)
		lines.append(
			(
				"%s %-12s %2d/%d    %s"
				% [
					code,
					Trial.TECHNIQUES[code],
					errors.size(),
					TRIALS,
					"-" if is_nan(best) else "%.2f" % best
				]
			)
		)
	lines.append("")
	lines.append("Results are appended to %s." % ProjectSettings.globalize_path(csv_path))
	_results.text = "\n".join(lines)


func _key(code: String = "") -> String:
	return "%d/%s" % [_scenes.selected, code if not code.is_empty() else _main.technique]


func _help() -> String:
	match _main.technique:
		"A":
			return (
				"Sketching: draw the path's shape anywhere at the reference's pace, fix the "
				+ "numbered points until the path is green (drag moves, Ctrl+click adds, "
				+ "right-click removes), then Apply."
			)
		"B":
			return "Scrubbing: drag along the bar below, left to right, at the reference's pace."
	return "Dragimation: press on the yellow point and drag it along the path at the reference's pace."


func _say(text: String) -> void:
	_status.text = text
