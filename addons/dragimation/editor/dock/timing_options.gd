@tool
extends VBoxContainer
## The timing panel's options of the next timing, each an Editor Setting
## under dragimation/: which tracks a timing moves, keep a loop's length,
## keep the acted in-betweens and their tolerance. It reads and writes the
## settings only; the retime service reads them at the commit.

## The choice of tracks in scope changed from one Settings.TimeTracks to
## another (the beats shown depend on it).
signal scope_changed(from: int, to: int)

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const KEEP_LENGTH: String = "Keep the loop length"

## All tracks, the feature's, or those checked in the list (Settings.TimeTracks).
var scope: OptionButton
var keep_length: CheckBox
var inbetweens: CheckBox
## The in-betweens' tolerance, source seconds.
var tolerance: SpinBox


func _init() -> void:
	scope = OptionButton.new()
	scope.add_item("All tracks")
	scope.add_item("The feature's tracks")
	scope.add_item("Checked tracks")
	scope.tooltip_text = (
		"Which tracks a timing moves: every track of the clip (the whole character keeps "
		+ "in step), only the feature's node or bone and what hangs below it, or those "
		+ "checked in the list (remembered with the clip)."
	)
	scope.item_selected.connect(_on_scope_selected)
	add_child(_row("Time", scope))
	keep_length = _check(KEEP_LENGTH, "keep_loop_length")
	keep_length.tooltip_text = (
		"For a looping clip: scale the acted timing " + "so the clip keeps its length."
	)
	add_child(keep_length)
	var inbetween_row: HBoxContainer = HBoxContainer.new()
	inbetweens = _check("Keep the acted in-betweens", "keep_inbetweens")
	inbetweens.tooltip_text = (
		"Add keys where the acted timing departs from the interpolation by more than "
		+ "the tolerance, so every frame follows the performance."
	)
	inbetween_row.add_child(inbetweens)
	tolerance = SpinBox.new()
	tolerance.min_value = 0.0
	tolerance.max_value = 0.5
	tolerance.step = 0.005
	tolerance.suffix = "s"
	tolerance.tooltip_text = "Tolerance (source seconds) of the acted in-betweens."
	tolerance.value_changed.connect(_on_tolerance_changed)
	inbetween_row.add_child(tolerance)
	add_child(inbetween_row)


## Shows the options as set. Keep the loop length is for a looping clip:
## on one that does not loop it shows plainly off, and says why (the setting
## stays as it was for the next looping clip).
func refresh(animation: Animation) -> void:
	scope.select(int(Settings.value("time_tracks")))
	var loops: bool = animation != null and animation.loop_mode != Animation.LOOP_NONE
	keep_length.set_pressed_no_signal(loops and bool(Settings.value("keep_loop_length")))
	keep_length.disabled = not loops
	keep_length.text = KEEP_LENGTH if loops else KEEP_LENGTH + " (the clip does not loop)"
	inbetweens.set_pressed_no_signal(bool(Settings.value("keep_inbetweens")))
	tolerance.set_value_no_signal(float(Settings.value("inbetween_tolerance_s")))


func _on_scope_selected(index: int) -> void:
	var before: int = int(Settings.value("time_tracks"))
	Settings.set_value("time_tracks", index)
	scope_changed.emit(before, index)


func _on_tolerance_changed(value: float) -> void:
	Settings.set_value("inbetween_tolerance_s", value)


func _check(text: String, setting: String) -> CheckBox:
	var box: CheckBox = CheckBox.new()
	box.text = text
	box.toggled.connect(func(on: bool) -> void: Settings.set_value(setting, on))
	return box


func _row(text: String, control: Control) -> HBoxContainer:
	var row: HBoxContainer = HBoxContainer.new()
	var label: Label = Label.new()
	label.text = text
	row.add_child(label)
	control.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	row.add_child(control)
	return row
