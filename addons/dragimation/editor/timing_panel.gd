@tool
extends VBoxContainer
## The dock's timing panel: the kept timing of the animation being timed as
## a graph (the identity while none is kept), its beats, the playhead where
## the scene is; dragging a beat moves it, right-click resets it. Below it
## the options of the next timing (which tracks, the loop's length, the
## acted in-betweens; Editor Settings under dragimation/), Reset timing, and
## Apply this timing to another animation of the same player. It shows and
## asks; the tool does the work, each edit one undo step.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TimingGraph := preload("res://addons/dragimation/timing/timing_graph.gd")
const TimingPass := preload("res://addons/dragimation/timing/timing_pass.gd")
const TrackList := preload("res://addons/dragimation/editor/track_list.gd")

## The graph of the kept timing.
var graph: TimingGraph
## What the graph shows, in a line ("No timing kept yet", the passes...).
var summary: Label

var _tool: DragimationTool
var _scope: OptionButton
var _tracks: TrackList
var _keep_length: CheckBox
var _inbetweens: CheckBox
var _tolerance: SpinBox
var _reset: Button
var _targets: OptionButton
var _apply_to: Button
var _watched: Animation
var _shown: Animation
var _extent: float = NAN
var _pending: bool = false


func _init(tool: DragimationTool) -> void:
	_tool = tool
	name = "Timing"
	var title: Label = Label.new()
	title.text = "Timing"
	add_child(title)
	graph = TimingGraph.new()
	graph.custom_minimum_size = Vector2(160, 170)
	graph.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	graph.tooltip_text = (
		"The kept timing: source time (up) against playback time (right). Drag a beat "
		+ "to move it, right-click to reset it; wheel zooms, double-click fits."
	)
	graph.beat_dragging.connect(_on_beat_dragging)
	graph.beat_moved.connect(_on_beat_moved)
	graph.beat_reset.connect(_on_beat_reset)
	add_child(graph)
	summary = Label.new()
	summary.autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
	summary.custom_minimum_size = Vector2(160, 0)
	summary.modulate = Color(1, 1, 1, 0.7)
	add_child(summary)
	_scope = OptionButton.new()
	_scope.add_item("All tracks")
	_scope.add_item("The feature's tracks")
	_scope.add_item("Checked tracks")
	_scope.tooltip_text = (
		"Which tracks a timing moves: every track of the clip (the whole character keeps "
		+ "in step), only the feature's node or bone and what hangs below it, or those "
		+ "checked in the list (remembered with the clip)."
	)
	_scope.item_selected.connect(_on_scope_selected)
	add_child(_row("Time", _scope))
	_tracks = TrackList.new(_tool)
	_tracks.changed.connect(refresh, CONNECT_DEFERRED)
	add_child(_tracks)
	_keep_length = _check("Keep the loop length", "keep_loop_length")
	_keep_length.tooltip_text = (
		"For a looping clip: scale the acted timing " + "so the clip keeps its length."
	)
	add_child(_keep_length)
	var inbetween_row: HBoxContainer = HBoxContainer.new()
	_inbetweens = _check("Keep the acted in-betweens", "keep_inbetweens")
	_inbetweens.tooltip_text = (
		"Add keys where the acted timing departs from the interpolation by more than "
		+ "the tolerance, so every frame follows the performance."
	)
	inbetween_row.add_child(_inbetweens)
	_tolerance = SpinBox.new()
	_tolerance.min_value = 0.0
	_tolerance.max_value = 0.5
	_tolerance.step = 0.005
	_tolerance.suffix = "s"
	_tolerance.tooltip_text = "Tolerance (source seconds) of the acted in-betweens."
	_tolerance.value_changed.connect(_on_tolerance_changed)
	inbetween_row.add_child(_tolerance)
	add_child(inbetween_row)
	_reset = Button.new()
	_reset.text = "Reset timing"
	_reset.tooltip_text = "Put every key back where it was before the first timing (undoable)."
	_reset.pressed.connect(_on_reset_pressed)
	add_child(_reset)
	_targets = OptionButton.new()
	_targets.tooltip_text = "Another animation of the same player."
	_apply_to = Button.new()
	_apply_to.text = "Apply"
	_apply_to.tooltip_text = (
		"Apply this kept timing to the animation picked " + "(scaled to its length; undoable)."
	)
	_apply_to.pressed.connect(_on_apply_to_pressed)
	var reuse_label: Label = Label.new()
	reuse_label.text = "Apply this timing to"
	add_child(reuse_label)
	var reuse: HBoxContainer = HBoxContainer.new()
	_targets.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	reuse.add_child(_targets)
	reuse.add_child(_apply_to)
	add_child(reuse)
	_tool.target_changed.connect(refresh)
	_tool.retimed.connect(_on_retimed)
	refresh()


## Shows the kept timing of the tool's animation and the options as set.
func refresh() -> void:
	_pending = false
	var animation: Animation = _tool.get_animation()
	_watch(animation)
	_scope.select(int(Settings.value("time_tracks")))
	_tracks.visible = _scope.selected == Settings.TimeTracks.CHECKED
	if _tracks.visible:
		_tracks.refresh()
	_keep_length.set_pressed_no_signal(bool(Settings.value("keep_loop_length")))
	_inbetweens.set_pressed_no_signal(bool(Settings.value("keep_inbetweens")))
	_tolerance.set_value_no_signal(float(Settings.value("inbetween_tolerance_s")))
	_targets.clear()
	if _tool.player != null and animation != null:
		for n: StringName in _tool.player.get_animation_list():
			if n != _tool.animation_name:
				_targets.add_item(String(n))
	_apply_to.disabled = _targets.item_count == 0
	if _targets.item_count == 0:
		_targets.add_item("(no other animation)")
	_targets.disabled = _apply_to.disabled
	var loops: bool = animation != null and animation.loop_mode != Animation.LOOP_NONE
	_keep_length.disabled = not loops
	if animation == null:
		graph.visible = false
		_reset.disabled = true
		_apply_to.disabled = true
		summary.text = "Pick an animation to see its timing."
		return
	var record: DragimationTiming = DragimationTiming.from_animation(animation)
	# A timing that cannot be shown hides the graph (not another clip's).
	graph.visible = false
	_reset.disabled = record.is_empty()
	_apply_to.disabled = _apply_to.disabled or record.is_empty()
	if not record.get_error().is_empty():
		summary.text = "The kept timing cannot be read: " + record.get_error()
		return
	var map: DragimationTimeMap = record.get_map()
	var beats: Dictionary = TimingPass.beats(animation, _scope_tracks())
	var err: Error = graph.set_timing(
		map.get_source(), map.get_playback(), beats.source, beats.playback
	)
	if err != OK:
		summary.text = "The timing cannot be shown: " + graph.error_message
		return
	graph.visible = true
	# Fit again for another clip or a timing of another length (a user's
	# zoom stays while the extent does).
	var extent: float = maxf(map.get_source()[-1], map.get_playback()[-1])
	if animation != _shown or extent != _extent:
		_shown = animation
		_extent = extent
		graph.fit()
	summary.text = _describe(record, animation)


func _process(_delta: float) -> void:
	if is_visible_in_tree():
		show_playhead()


## Moves the graph's playhead to where the scene is (each frame while the
## panel shows).
func show_playhead() -> void:
	if _tool.get_animation() == null:
		return
	var now: float = _tool.current_time()
	if now != graph.playhead and not (is_nan(now) and is_nan(graph.playhead)):
		graph.playhead = now
		graph.queue_redraw()


func _describe(record: DragimationTiming, animation: Animation) -> String:
	if record.is_empty():
		return (
			"No timing kept yet: the diagonal is the clip as authored (%.2f s)." % animation.length
		)
	if record.check(animation) != OK:
		return (
			(
				"The keys were changed since this timing (%s): beats cannot be edited; the next "
				+ "performance starts a new timing."
			)
			% record.get_error()
		)
	var names: PackedStringArray = PackedStringArray()
	for entry: Dictionary in record.passes:
		names.append(String(entry.get("technique", "retime")))
	return (
		"%d %s (%s); %.2f s, authored %.2f s."
		% [
			names.size(),
			"pass" if names.size() == 1 else "passes",
			", ".join(names),
			animation.length,
			record.original_length
		]
	)


func _watch(animation: Animation) -> void:
	if _watched == animation:
		return
	if _watched != null and _watched.changed.is_connected(_on_animation_changed):
		_watched.changed.disconnect(_on_animation_changed)
	_watched = animation
	if animation != null:
		animation.changed.connect(_on_animation_changed)


# Undo, redo and edits elsewhere change the keys: show them once, after.
func _on_animation_changed() -> void:
	if not _pending:
		_pending = true
		refresh.call_deferred()


func _on_retimed(_animation: Animation) -> void:
	refresh()


# Says where the dragged beat would go, before the release commits it.
func _on_beat_dragging(index: int, playback: float) -> void:
	if index < graph.beat_count():
		summary.text = (
			"Beat %d: %.3f s -> %.3f s (release to move it)"
			% [index + 1, graph.beat_time(index), playback]
		)


func _scope_tracks() -> PackedInt32Array:
	var found: Dictionary = _tool.service.scope(_tool.player, _tool.get_animation())
	return found.tracks if found.error == OK else PackedInt32Array()


func _on_beat_moved(index: int, playback: float) -> void:
	_tool.cancel()
	_tool.service.move_beat(_tool.player, _tool.animation_name, index, playback)
	refresh()


func _on_beat_reset(index: int) -> void:
	_tool.cancel()
	_tool.service.reset_beat(_tool.player, _tool.animation_name, index)
	refresh()


func _on_reset_pressed() -> void:
	_tool.cancel()
	_tool.service.reset_all(_tool.player, _tool.animation_name)
	refresh()


func _on_apply_to_pressed() -> void:
	if _targets.selected >= 0:
		_tool.cancel()
		var other: StringName = StringName(_targets.get_item_text(_targets.selected))
		_tool.service.apply_timing_to(_tool.player, _tool.animation_name, other)
		refresh()


func _on_scope_selected(index: int) -> void:
	Settings.set_value("time_tracks", index)
	refresh()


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
