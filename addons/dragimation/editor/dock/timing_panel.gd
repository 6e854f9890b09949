@tool
extends VBoxContainer
## The dock's timing panel: the kept timing of the animation being timed as
## a graph (the identity while none is kept), its beats, the playhead where
## the scene is, and a summary line (timing_summary.gd); dragging a beat
## moves it, right-click resets it. Below it the options of the next timing
## (timing_options.gd), Reset timing, and Apply this timing to another
## animation of the same player. It shows and asks; the tool's retime
## service does the work, each edit one undo step.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TimingOptions := preload("res://addons/dragimation/editor/dock/timing_options.gd")
const TimingSummary := preload("res://addons/dragimation/editor/dock/timing_summary.gd")
const TimingGraph := preload("res://addons/dragimation/editor/dock/timing_graph.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const BeatList := preload("res://addons/dragimation/kept_timing/beat_list.gd")
const TrackList := preload("res://addons/dragimation/editor/dock/track_list.gd")

## The graph of the kept timing.
var graph: TimingGraph
## What the graph shows, in a line ("No timing kept yet", the passes...).
var summary: Label
## The options of the next timing.
var options: TimingOptions
## The checked tracks' list, shown when the scope is Checked tracks.
var tracks: TrackList

var _tool: DragimationTool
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
	options = TimingOptions.new()
	options.scope_changed.connect(refresh)
	add_child(options)
	tracks = TrackList.new(_tool)
	tracks.changed.connect(refresh, CONNECT_DEFERRED)
	# Right below the Time row whose choice it belongs to.
	options.add_child(tracks)
	options.move_child(tracks, 1)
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
	options.refresh(animation)
	tracks.visible = options.scope.selected == Settings.TimeTracks.CHECKED
	if tracks.visible:
		tracks.refresh()
	_targets.clear()
	if _tool.player != null and animation != null:
		for n: StringName in _tool.player.get_animation_list():
			if n != _tool.animation_name:
				_targets.add_item(String(n))
	_apply_to.disabled = _targets.item_count == 0
	if _targets.item_count == 0:
		_targets.add_item("(no other animation)")
	_targets.disabled = _apply_to.disabled
	if animation == null:
		graph.visible = false
		_reset.disabled = true
		_apply_to.disabled = true
		summary.text = TimingSummary.NO_ANIMATION
		return
	var read: DragimationOutcome = DragimationTiming.read(animation)
	# A timing that cannot be shown hides the graph (not another clip's).
	graph.visible = false
	_reset.disabled = not read.is_ok() or (read.value as DragimationTiming).is_empty()
	_apply_to.disabled = _apply_to.disabled or _reset.disabled
	if not read.is_ok():
		summary.text = TimingSummary.unreadable(read.message)
		return
	var record: DragimationTiming = read.value
	# The beats are the keys of the tracks in scope: no scope, no beats to show.
	var scoped: DragimationOutcome = _tool.service.choice.scope(_tool.player, animation)
	if not scoped.is_ok():
		summary.text = scoped.message
		return
	var found: DragimationOutcome = BeatEdits.beats(animation, scoped.value)
	if not found.is_ok():
		summary.text = TimingSummary.unreadable(found.message)
		return
	var beats: BeatList = found.value
	var map: DragimationTimeMap = beats.map
	var err: Error = graph.set_timing(
		map.get_source(), map.get_playback(), beats.source, beats.playback
	)
	if err != OK:
		summary.text = TimingSummary.unshown(graph.error_message)
		return
	graph.visible = true
	# Fit again for another clip or a timing of another length (a user's
	# zoom stays while the extent does).
	var extent: float = maxf(map.get_source()[-1], map.get_playback()[-1])
	if animation != _shown or extent != _extent:
		_shown = animation
		_extent = extent
		graph.fit()
	summary.text = TimingSummary.describe(record, animation)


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
		summary.text = TimingSummary.dragging(index, graph.beat_time(index), playback)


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
