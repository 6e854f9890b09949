@tool
extends EditorDock
## The Dragimation dock: which player, animation and feature (or bone) the
## tool times, the technique, the tool's line (what to do next, or what
## stands in the way), the Scrubbing timeline and the timing panel. It shows
## and asks; the tool does the work.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const MessageLine := preload("res://addons/dragimation/editor/dock/message_line.gd")
const ScrubTimeline := preload("res://addons/dragimation/editor/dock/scrub_timeline.gd")
const SketchRow := preload("res://addons/dragimation/editor/dock/sketch_row.gd")
const TimingPanel := preload("res://addons/dragimation/editor/dock/timing_panel.gd")
## What the line says when the tool has nothing to say, by state.
const HINT_OFF: String = (
	"Dragimation is off: turn it on in the 3D or 2D toolbar (Alt+Shift+D) to time the "
	+ "selected node's animation."
)
const HINT_DRAG: String = (
	"Press on the highlighted point and drag it along the orange path at the pace you "
	+ "want; release to retime. Escape cancels; Ctrl+Z undoes."
)
const HINT_SKETCH: String = (
	"Draw the path's shape anywhere in the viewport at the pace you want, then fix the "
	+ "numbered points until the path is green (drag moves, Ctrl+click adds, right-click "
	+ "removes) and Apply."
)

## The Scrubbing timeline (it shows the tool's Scrubbing controller).
var timeline: ScrubTimeline
## The kept timing's graph and its edits.
var timing: TimingPanel
## The tool's line, right under the technique it is mostly about.
var line: MessageLine
## Apply sketch and Clear.
var sketch_row: SketchRow

var _tool: DragimationTool
var _players: OptionButton
var _animations: OptionButton
var _feature: Label
var _bones: OptionButton
var _make_own: Button
var _technique: OptionButton
var _updating: bool = false


func _init(tool: DragimationTool) -> void:
	_tool = tool
	name = "Dragimation"
	set_title("Dragimation")
	set_default_slot(EditorDock.DOCK_SLOT_RIGHT_UL)
	# A scroll container, so the dock's text never sets a minimum size on the
	# editor window (a wrapped label's minimum height is tall when narrow).
	var scroll: ScrollContainer = ScrollContainer.new()
	scroll.horizontal_scroll_mode = ScrollContainer.SCROLL_MODE_DISABLED
	add_child(scroll)
	var box: VBoxContainer = VBoxContainer.new()
	box.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	scroll.add_child(box)
	_feature = Label.new()
	box.add_child(_feature)
	box.add_child(_labelled("Player", _make_option("_on_player_selected")))
	_players = box.get_child(box.get_child_count() - 1).get_child(1)
	box.add_child(_labelled("Animation", _make_option("_on_animation_selected")))
	_animations = box.get_child(box.get_child_count() - 1).get_child(1)
	box.add_child(_labelled("Bone", _make_option("_on_bone_selected")))
	_bones = box.get_child(box.get_child_count() - 1).get_child(1)
	box.add_child(_labelled("Technique", _make_option("_on_technique_selected")))
	_technique = box.get_child(box.get_child_count() - 1).get_child(1)
	_technique.add_item("Drag the feature (Dragimation)")
	_technique.add_item("Sketch the path (Sketching)")
	_technique.tooltip_text = "What a press in the viewport does."
	sketch_row = SketchRow.new(tool)
	box.add_child(sketch_row)
	# Four lines of room: the longest refusals fit a narrow dock unmoved.
	line = MessageLine.new(4)
	box.add_child(line)
	_make_own = Button.new()
	_make_own.text = "Save to its own file and time that"
	_make_own.tooltip_text = (
		"Saves a copy of this imported animation as a .tres beside the scene and "
		+ "uses it in the player's library in place of the import (undoable)."
	)
	_make_own.pressed.connect(_on_make_own_pressed)
	box.add_child(_make_own)
	var scrub_label: Label = Label.new()
	scrub_label.text = "Scrub"
	scrub_label.tooltip_text = "Press on the bar and drag right at the pace you want."
	scrub_label.mouse_filter = Control.MOUSE_FILTER_PASS
	box.add_child(scrub_label)
	timeline = ScrubTimeline.new(tool)
	box.add_child(timeline)
	timing = TimingPanel.new(tool)
	box.add_child(timing)
	_tool.target_changed.connect(refresh)
	_tool.message_changed.connect(_on_message)
	_tool.retimed.connect(_on_retimed)
	refresh()


## Shows the tool's current target.
func refresh() -> void:
	_updating = true
	var feature: Node = _tool.feature
	_feature.text = "Feature: %s" % (feature.name if feature != null else "(select a node)")
	_players.clear()
	for p: AnimationPlayer in _tool.players:
		_players.add_item(str(p.name))
		if p == _tool.player:
			_players.select(_players.item_count - 1)
	_players.disabled = _tool.players.size() < 2
	_animations.clear()
	for n: String in _tool.available_animations():
		_animations.add_item(n)
		if StringName(n) == _tool.animation_name:
			_animations.select(_animations.item_count - 1)
	_bones.clear()
	var bones: PackedStringArray = _tool.animated_bones()
	_bones.get_parent().visible = not bones.is_empty()
	for b: String in bones:
		_bones.add_item(b)
		if feature is Skeleton3D and (feature as Skeleton3D).find_bone(b) == _tool.bone:
			_bones.select(_bones.item_count - 1)
	_make_own.visible = _tool.needs_own_resource()
	_technique.select(_tool.technique)
	sketch_row.visible = _tool.technique == _tool.Technique.SKETCH
	timeline.queue_redraw()
	_updating = false
	_on_message(_tool.message, _tool.message_is_error())


func _labelled(text: String, control: Control) -> HBoxContainer:
	var row: HBoxContainer = HBoxContainer.new()
	var label: Label = Label.new()
	label.text = text
	label.custom_minimum_size = Vector2(72, 0)
	row.add_child(label)
	control.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	row.add_child(control)
	return row


func _make_option(handler: String) -> OptionButton:
	var option: OptionButton = OptionButton.new()
	option.item_selected.connect(Callable(self, handler))
	return option


func _on_player_selected(index: int) -> void:
	if not _updating:
		_tool.set_player(_tool.players[index])


func _on_animation_selected(index: int) -> void:
	if not _updating:
		_tool.set_animation(StringName(_animations.get_item_text(index)))


func _on_bone_selected(index: int) -> void:
	if not _updating and _tool.feature is Skeleton3D:
		_tool.set_bone((_tool.feature as Skeleton3D).find_bone(_bones.get_item_text(index)))


func _on_technique_selected(index: int) -> void:
	if not _updating:
		_tool.set_technique(index)


func _on_make_own_pressed() -> void:
	_tool.make_own_resource()
	refresh()


# An applied stroke is spent.
func _on_retimed(_animation: Animation) -> void:
	sketch_row.refresh()


# The tool's line, or what to do next when it has nothing to say; the
# sketch's buttons follow what the sketch says.
func _on_message(text: String, is_error: bool) -> void:
	sketch_row.refresh()
	if not text.is_empty():
		line.say(text, MessageLine.Kind.ERROR if is_error else MessageLine.Kind.NOTE)
	elif not _tool.enabled:
		line.say(HINT_OFF, MessageLine.Kind.HINT)
	else:
		var sketching: bool = _tool.technique == _tool.Technique.SKETCH
		line.say(HINT_SKETCH if sketching else HINT_DRAG, MessageLine.Kind.HINT)
