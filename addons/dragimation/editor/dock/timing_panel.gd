@tool
extends VBoxContainer
## The dock's timing panel: the kept timing of the animation being timed as
## a graph (the identity while none is kept), its beats, the playhead where
## the scene is, and a summary line (timing_summary.gd); dragging a beat
## moves it, right-click resets it. Below it the options of the next timing
## (timing_options.gd), Reset timing, and Apply this timing to another
## animation of the same player, with a line saying how that went. It shows
## and asks; the tool's retime service does the work, each edit one undo
## step. The graph always shows (a timing it cannot show leaves it empty and
## the summary says why), so nothing below it moves.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TimingOptions := preload("res://addons/dragimation/editor/dock/timing_options.gd")
const TimingSummary := preload("res://addons/dragimation/editor/dock/timing_summary.gd")
const TimingGraph := preload("res://addons/dragimation/editor/dock/timing_graph.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const BeatList := preload("res://addons/dragimation/kept_timing/beat_list.gd")
const TrackList := preload("res://addons/dragimation/editor/dock/track_list.gd")
const MessageLine := preload("res://addons/dragimation/editor/dock/message_line.gd")

## The graph of the kept timing.
var graph: TimingGraph
## What the graph shows, in a line ("No timing kept yet", the passes...),
## or why a beat edit was refused.
var summary: MessageLine
## The options of the next timing.
var options: TimingOptions
## The checked tracks' list, shown when the scope is Checked tracks.
var tracks: TrackList

## How Reset timing or Apply this timing to went.
var result: MessageLine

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
	graph.beat_moved.connect(_on_beat_moved)
	graph.beat_reset.connect(_on_beat_reset)
	add_child(graph)
	summary = MessageLine.new(2)
	add_child(summary)
	options = TimingOptions.new()
	options.scope_changed.connect(_on_scope_changed)
	add_child(options)
	tracks = TrackList.new(_tool)
	tracks.changed.connect(_on_cause_changed, CONNECT_DEFERRED)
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
	_targets.item_selected.connect(_on_target_selected)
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
	result = MessageLine.new(2)
	add_child(result)
	_tool.target_changed.connect(_on_cause_changed)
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
	# The clip picked stays picked while the player has it.
	var picked: String = _targets.get_item_text(_targets.selected) if _targets.selected >= 0 else ""
	_targets.clear()
	if _tool.player != null and animation != null:
		for n: StringName in _tool.player.get_animation_list():
			if n != _tool.animation_name:
				_targets.add_item(String(n))
				if String(n) == picked:
					_targets.select(_targets.item_count - 1)
	_apply_to.disabled = _targets.item_count == 0
	if _targets.item_count == 0:
		_targets.add_item("(no other animation)")
	_targets.disabled = _apply_to.disabled
	if animation == null:
		_reset.disabled = true
		_apply_to.disabled = true
		_show_nothing(TimingSummary.NO_ANIMATION, MessageLine.Kind.HINT)
		return
	var read: DragimationOutcome = DragimationTiming.read(animation)
	_reset.disabled = not read.is_ok() or (read.value as DragimationTiming).is_empty()
	_apply_to.disabled = _apply_to.disabled or _reset.disabled
	if not read.is_ok():
		_show_nothing(TimingSummary.unreadable(read.message), MessageLine.Kind.ERROR)
		return
	var record: DragimationTiming = read.value
	# The beats are the keys of the tracks in scope: no scope, no beats to show.
	var scoped: DragimationOutcome = _tool.service.choice.scope(_tool.player, animation)
	if not scoped.is_ok():
		_show_nothing(TimingSummary.NO_SCOPE, MessageLine.Kind.ERROR, scoped.message)
		return
	var found: DragimationOutcome = BeatEdits.beats(animation, scoped.value)
	if not found.is_ok():
		_show_nothing(TimingSummary.unreadable(found.message), MessageLine.Kind.ERROR)
		return
	var beats: BeatList = found.value
	var map: DragimationTimeMap = beats.map
	# The same frame a beat edit keeps: what the drag shows is what it gets.
	graph.min_gap = BeatEdits.frame_of(animation)
	var err: Error = graph.set_timing(
		map.get_source(), map.get_playback(), beats.source, beats.playback
	)
	if err != OK:
		_show_nothing(TimingSummary.unshown(graph.error_message), MessageLine.Kind.ERROR)
		return
	# Fit again for another clip or a timing of another length (a user's
	# zoom stays while the extent does).
	var extent: float = maxf(map.get_source()[-1], map.get_playback()[-1])
	if animation != _shown or extent != _extent:
		_shown = animation
		_extent = extent
		graph.fit()
	summary.say(TimingSummary.describe(record, animation), MessageLine.Kind.HINT)


# A timing that cannot be shown leaves the graph empty (not another clip's)
# and the summary says why.
func _show_nothing(why: String, kind: MessageLine.Kind, detail: String = "") -> void:
	graph.clear()
	summary.say(why, kind, detail)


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
	_on_cause_changed()


# The clip, the scope, the checked tracks or the kept timing changed: a
# refusal of Reset or Apply to said before may no longer hold.
func _on_cause_changed() -> void:
	result.say("", MessageLine.Kind.HINT)
	refresh()


# All tracks: the clip keeps no checked list (track_list.gd forgets it).
func _on_scope_changed(from: int, to: int) -> void:
	if to == Settings.TimeTracks.ALL and from != to:
		tracks.forget(from)
	_on_cause_changed()


func _on_target_selected(_index: int) -> void:
	result.say("", MessageLine.Kind.HINT)


# A beat edit's refusal is said under the graph, until the next change.
func _on_beat_moved(index: int, playback: float) -> void:
	_tool.cancel()
	_show_beat_edit(_tool.service.move_beat(_tool.player, _tool.animation_name, index, playback))


func _on_beat_reset(index: int) -> void:
	_tool.cancel()
	_show_beat_edit(_tool.service.reset_beat(_tool.player, _tool.animation_name, index))


func _on_reset_pressed() -> void:
	_tool.cancel()
	_show_result(_tool.service.reset_all(_tool.player, _tool.animation_name))


func _on_apply_to_pressed() -> void:
	if _targets.selected >= 0:
		_tool.cancel()
		var other: StringName = StringName(_targets.get_item_text(_targets.selected))
		_show_result(_tool.service.apply_timing_to(_tool.player, _tool.animation_name, other))


func _show_beat_edit(done: DragimationOutcome) -> void:
	refresh()
	if not done.is_ok():
		summary.say(done.message, MessageLine.Kind.ERROR)
	elif not String(done.value).is_empty():
		summary.say(done.value, MessageLine.Kind.NOTE)


func _show_result(done: DragimationOutcome) -> void:
	refresh()
	var kind: MessageLine.Kind = MessageLine.Kind.NOTE if done.is_ok() else MessageLine.Kind.ERROR
	result.say(done.value if done.is_ok() else done.message, kind)
