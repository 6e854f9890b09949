@tool
extends RefCounted
## A click the tool held, given back to Godot. The tool keeps a press on the
## feature (else the 2D editor starts moving the node, or the 3D gizmo grabs
## it, while the press may still become a drag) and one that missed it (else
## it starts a box selection, see held_press.gd), so when the release shows
## it was a click without a move, Godot has seen only half of it. Then the
## press and the release are replayed, after the event being handled, into
## the window the viewport is in, and the plugin lets them through untouched:
## Godot's own click selection runs as if the plugin were not there, except
## that a click on nothing keeps the selection (Godot would clear it, and
## the path with it, while the tool is on to time the selected node).

var _press: InputEventMouseButton
var _replaying: bool = false


## True while a replayed press or release passes through the editor: the
## plugin hands it on untouched (it is not the tool's, and replaying it again
## would loop).
func is_replaying() -> bool:
	return _replaying


## Follows one viewport event after the tool handled it. armed: the tool held
## a press before event; used: the tool used event. Returns true when event
## is the release of a click the tool held the press of: the pair is
## replayed into the window of viewport (the editor's 2D or 3D SubViewport),
## and the caller consumes this release.
func pass_on(event: InputEvent, armed: bool, used: bool, viewport: Viewport) -> bool:
	var button: InputEventMouseButton = event as InputEventMouseButton
	if button == null or button.button_index != MOUSE_BUTTON_LEFT:
		return false
	if button.pressed:
		_press = button.duplicate() if used else null
		return false
	var press: InputEventMouseButton = _press
	_press = null
	if not armed or used or press == null or viewport == null:
		return false
	# A press the window did not see over the viewport (one a script made
	# up) would land elsewhere in the editor: it is not replayed.
	var holder: Control = viewport.get_parent() as Control
	if holder == null or not holder.get_global_rect().has_point(press.global_position):
		return false
	# Held weakly: the window may be freed before the deferred call runs (a
	# freed object cannot be passed as a typed argument).
	_replay.call_deferred(press, button.duplicate(), weakref(holder.get_viewport()))
	return true


# The events' global_position is where they were in the window; a Window
# takes events in its own coordinates.
func _replay(press: InputEventMouseButton, release: InputEventMouseButton, held: WeakRef) -> void:
	var window: Viewport = held.get_ref() as Viewport
	if window == null:
		return
	var selection: EditorSelection = EditorInterface.get_selection()
	var selected: Array[Node] = selection.get_selected_nodes()
	_replaying = true
	for event: InputEventMouseButton in [press, release]:
		event.position = event.global_position
		window.push_input(event)
	_replaying = false
	if selection.get_selected_nodes().is_empty():
		for node: Node in selected:
			if is_instance_valid(node) and node.is_inside_tree():
				selection.add_node(node)
