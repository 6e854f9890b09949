@tool
extends VBoxContainer
## The dock's checked list of tracks (Time: Checked tracks): the clip's
## tracks one by one, grouped under their node, each with a check box, its
## path as `inspect` prints it and its kind (a Tree, as Godot's own docks
## list checkable things), so a node's position and scale are checked apart.
## The feature's tracks show checked until a list is remembered; each change
## is remembered in the clip (TrackScope.CHECKED_META, by path and kind) as
## one undo step, and every retime, beat edit and reuse then times only the
## checked tracks. Checked tracks the clip no longer has are said below the
## list, and forgotten at the next change. Time: All tracks forgets the
## clip's list (one undo step, which brings the list and the choice back).

## The checked list changed (the timing panel shows the beats again).
signal changed

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")

## The tracks, under one item per node; a track item's metadata is its
## index in the clip (the node items': -1).
var tree: Tree
## What the list has to say (checked tracks the clip no longer has).
var note: Label

var _tool: DragimationTool
var _animation: Animation


func _init(tool: DragimationTool) -> void:
	_tool = tool
	tree = Tree.new()
	tree.hide_root = true
	tree.columns = 2
	tree.set_column_expand_ratio(0, 3)
	tree.set_column_expand_ratio(1, 2)
	tree.custom_minimum_size = Vector2(160, 120)
	tree.size_flags_horizontal = Control.SIZE_EXPAND_FILL
	tree.tooltip_text = "The tracks a timing retimes; the others keep every key."
	tree.item_edited.connect(_on_item_edited)
	add_child(tree)
	note = Label.new()
	note.autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
	note.custom_minimum_size = Vector2(160, 0)
	note.visible = false
	add_child(note)


## Shows the tracks of the tool's animation, checked as remembered.
func refresh() -> void:
	tree.clear()
	_animation = _tool.get_animation()
	note.visible = false
	if _animation == null:
		return
	var found: DragimationOutcome = _tool.service.choice.checked(_tool.player, _animation)
	var listed: Dictionary = found.value if found.is_ok() else {}
	var checked: PackedInt32Array = listed.get("tracks", PackedInt32Array())
	var root: TreeItem = tree.create_item()
	var groups: Dictionary = {}
	for t: int in _animation.get_track_count():
		var path: NodePath = _animation.track_get_path(t)
		var node: String = str(NodePath(path.get_concatenated_names()))
		if not groups.has(node):
			var group: TreeItem = tree.create_item(root)
			group.set_cell_mode(0, TreeItem.CELL_MODE_CHECK)
			group.set_editable(0, true)
			group.set_text(0, node)
			group.set_metadata(0, -1)
			groups[node] = group
		var item: TreeItem = tree.create_item(groups[node])
		item.set_cell_mode(0, TreeItem.CELL_MODE_CHECK)
		item.set_editable(0, true)
		item.set_text(0, str(path))
		item.set_text(1, TrackScope.TYPES[_animation.track_get_type(t)])
		item.set_custom_color(1, Color(1, 1, 1, 0.6))
		item.set_metadata(0, t)
		item.set_checked(0, t in checked)
	for group: TreeItem in groups.values():
		_show_group(group)
	# What cannot be read, or was left out, is said below the list.
	note.text = found.message if not found.is_ok() else listed.get("note", "")
	note.visible = not note.text.is_empty()


## The tracks checked in the list, in track order.
func checked_tracks() -> PackedInt32Array:
	var out: PackedInt32Array = PackedInt32Array()
	var root: TreeItem = tree.get_root()
	if root == null:
		return out
	for group: TreeItem in root.get_children():
		for item: TreeItem in group.get_children():
			if item.is_checked(0):
				out.append(int(item.get_metadata(0)))
	out.sort()
	return out


## Time went from Checked tracks (or another choice, mode_before) to All
## tracks: the clip forgets its list, as one undo step that brings back the
## list and the choice. A clip without a list has nothing to forget.
func forget(mode_before: int) -> void:
	var animation: Animation = _tool.get_animation()
	if animation == null or not animation.has_meta(TrackScope.CHECKED_META):
		return
	var before: Variant = animation.get_meta(TrackScope.CHECKED_META)
	var undo_redo: EditorUndoRedoManager = _tool.service.undo_redo
	if undo_redo == null:
		animation.remove_meta(TrackScope.CHECKED_META)
		return
	undo_redo.create_action("Dragimation: time all tracks", UndoRedo.MERGE_DISABLE, _tool.player)
	undo_redo.add_do_method(animation, &"remove_meta", TrackScope.CHECKED_META)
	undo_redo.add_do_method(self, &"_show_choice", Settings.TimeTracks.ALL)
	undo_redo.add_undo_method(animation, &"set_meta", TrackScope.CHECKED_META, before)
	undo_redo.add_undo_method(self, &"_show_choice", mode_before)
	undo_redo.commit_action(true)


func _on_item_edited() -> void:
	var item: TreeItem = tree.get_edited()
	if item != null:
		_apply(item)


# A group's box checks or unchecks its tracks; a track's updates its group.
# A clip that cannot be retimed (read-only, compressed) keeps no list: the
# boxes go back and the note says why.
func _apply(item: TreeItem) -> void:
	var editable: DragimationOutcome = DragimationRetimer.check_editable(_animation)
	if not editable.is_ok():
		refresh.call_deferred()
		_say.call_deferred(editable.message)
		return
	if int(item.get_metadata(0)) < 0:
		for child: TreeItem in item.get_children():
			child.set_checked(0, item.is_checked(0))
	else:
		_show_group(item.get_parent())
	_remember(TrackScope.checked_list(_animation, checked_tracks()))


# One undo step: the clip remembers list as its checked list.
func _remember(list: Dictionary) -> void:
	var animation: Animation = _animation
	if animation == null:
		return
	var meta: StringName = TrackScope.CHECKED_META
	var before: Variant = animation.get_meta(meta) if animation.has_meta(meta) else null
	var undo_redo: EditorUndoRedoManager = _tool.service.undo_redo
	if undo_redo == null:
		animation.set_meta(TrackScope.CHECKED_META, list)
	else:
		undo_redo.create_action("Dragimation: tracks to time", UndoRedo.MERGE_DISABLE, _tool.player)
		undo_redo.add_do_method(animation, &"set_meta", TrackScope.CHECKED_META, list)
		if before == null:
			undo_redo.add_undo_method(animation, &"remove_meta", TrackScope.CHECKED_META)
		else:
			undo_redo.add_undo_method(animation, &"set_meta", TrackScope.CHECKED_META, before)
		undo_redo.add_do_method(self, &"_after_change")
		undo_redo.add_undo_method(self, &"_after_change")
		undo_redo.commit_action(false)
		animation.set_meta(TrackScope.CHECKED_META, list)
	note.visible = false
	changed.emit()


func _say(text: String) -> void:
	note.text = text
	note.visible = not text.is_empty()


# Undo and redo change the list: show it again.
func _after_change() -> void:
	if is_inside_tree():
		refresh()
		changed.emit()


# The choice of Time as forget's step has it (its do and its undo).
func _show_choice(mode: int) -> void:
	Settings.set_value("time_tracks", mode)
	changed.emit()


# A group is checked when all its tracks are, indeterminate when some are.
func _show_group(group: TreeItem) -> void:
	var on: int = 0
	for child: TreeItem in group.get_children():
		on += 1 if child.is_checked(0) else 0
	group.set_checked(0, on > 0 and on == group.get_child_count())
	group.set_indeterminate(0, on > 0 and on < group.get_child_count())
