@tool
extends EditorPlugin
## Wires the Dragimation tool into the editor: toolbar toggles in the 3D and
## 2D editors, the dock, the viewport overlay and input. Holds no logic of its
## own; everything it adds in _enter_tree it removes in _exit_tree.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const Dock := preload("res://addons/dragimation/editor/dock/dock.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const ClickReplay := preload("res://addons/dragimation/editor/click_replay.gd")
const SaveGuard := preload("res://addons/dragimation/editor/save_guard.gd")
const ICON: Texture2D = preload("res://addons/dragimation/icons/dragimation.svg")

## The tool the toolbar toggles drive (tests reach it through the plugin).
var tool: DragimationTool
var _dock: Dock
var _button_3d: Button
var _button_2d: Button
var _camera: Camera3D
var _clicks: ClickReplay = ClickReplay.new()
# Which editor the overlay was last drawn in (what a press would land in).
var _drawn_in_2d: bool = false
var _save_guard: SaveGuard


func _enter_tree() -> void:
	if not ClassDB.class_exists(&"DragimationTimeMap"):
		push_error("Dragimation: the native library is not built; run tools/dev build")
		return
	Settings.register(EditorInterface.get_editor_settings())
	tool = DragimationTool.new()
	tool.service.undo_redo = get_undo_redo()
	tool.target_changed.connect(update_overlays)
	# Undo and redo too: the 2D editor redraws its overlay only when asked.
	tool.keys_changed.connect(update_overlays)
	tool.action_refused.connect(_on_action_refused)
	tool.retimed.connect(_on_retimed)
	_save_guard = SaveGuard.new(tool)
	_dock = Dock.new(tool)
	add_dock(_dock)
	_button_3d = _make_toggle()
	_button_2d = _make_toggle()
	add_control_to_container(CONTAINER_SPATIAL_EDITOR_MENU, _button_3d)
	add_control_to_container(CONTAINER_CANVAS_EDITOR_MENU, _button_2d)
	EditorInterface.get_selection().selection_changed.connect(_on_selection_changed)
	scene_changed.connect(_on_scene_changed)
	get_tree().process_frame.connect(_advance_review)


func _exit_tree() -> void:
	if tool == null:
		return
	# Off: the scene's own pose comes back, as when the toggle goes off.
	tool.enabled = false
	var selection: EditorSelection = EditorInterface.get_selection()
	if selection.selection_changed.is_connected(_on_selection_changed):
		selection.selection_changed.disconnect(_on_selection_changed)
	scene_changed.disconnect(_on_scene_changed)
	get_tree().process_frame.disconnect(_advance_review)
	remove_control_from_container(CONTAINER_SPATIAL_EDITOR_MENU, _button_3d)
	remove_control_from_container(CONTAINER_CANVAS_EDITOR_MENU, _button_2d)
	_button_3d.queue_free()
	_button_2d.queue_free()
	remove_dock(_dock)
	_dock.queue_free()
	tool = null
	_save_guard = null
	_camera = null


# A drag or scrub the editor window loses the pointer to is cancelled, and
# the scene goes back, as with Escape.
func _notification(what: int) -> void:
	if what == NOTIFICATION_APPLICATION_FOCUS_OUT and tool != null and tool.enabled:
		tool.cancel()
		update_overlays()


# Every save asks the plugins first: the scene's own pose is put back.
func _apply_changes() -> void:
	if _save_guard != null:
		_save_guard.before_save()


# The review moves the scene when the frame begins, before the viewports'
# own processing, where the transform gizmo and the selection box follow
# the selected node (later in the frame, they trail it by a frame); the
# current point follows.
func _advance_review() -> void:
	if tool != null and tool.is_reviewing():
		tool.advance_review(get_process_delta_time())
		update_overlays()


# What a press will need is made ready between presses, not in the press's
# frame.
func _process(_delta: float) -> void:
	if tool == null:
		return
	if _drawn_in_2d:
		tool.prepare_press(_to_screen_2d, _view_key_2d())
	elif _camera != null:
		tool.prepare_press(_to_screen_3d, _view_key_3d())


func _get_plugin_name() -> String:
	return "Dragimation"


func _get_plugin_icon() -> Texture2D:
	return ICON


# Always true for spatial nodes, so input reaches the tool the moment the
# toggle goes on; while it is off the tool passes every event through.
func _handles(object: Object) -> bool:
	return tool != null and (object is Node3D or object is Node2D)


func _forward_3d_gui_input(viewport_camera: Camera3D, event: InputEvent) -> int:
	if _clicks.is_replaying():
		return AFTER_GUI_INPUT_PASS
	_camera = viewport_camera
	var armed: bool = tool.is_holding_press()
	var used: bool = tool.gui_input(event, _to_screen_3d, _view_key_3d())
	used = _clicks.pass_on(event, armed, used, viewport_camera.get_viewport()) or used
	# Only when what it shows changed: a redraw is a frame of the whole
	# editor, and one spent on a pointer hovering or pressing is one the
	# next motions wait for.
	if tool.redraw_needed(_view_key_3d()):
		update_overlays()
	return AFTER_GUI_INPUT_STOP if used else AFTER_GUI_INPUT_PASS


func _forward_3d_draw_over_viewport(overlay: Control) -> void:
	if tool == null:
		return
	if _camera == null:
		_camera = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	_drawn_in_2d = false
	tool.draw(overlay, _to_screen_3d, _view_key_3d())


func _forward_canvas_gui_input(event: InputEvent) -> bool:
	if _clicks.is_replaying():
		return false
	var armed: bool = tool.is_holding_press()
	var used: bool = tool.gui_input(event, _to_screen_2d, _view_key_2d())
	var viewport: SubViewport = EditorInterface.get_editor_viewport_2d()
	used = _clicks.pass_on(event, armed, used, viewport) or used
	if (used or tool.is_holding_press()) and tool.redraw_needed(_view_key_2d()):
		update_overlays()
	return used


func _forward_canvas_draw_over_viewport(overlay: Control) -> void:
	if tool != null:
		_drawn_in_2d = true
		tool.draw(overlay, _to_screen_2d, _view_key_2d())


## Maps a global 3D position to the 3D viewport's screen.
func _to_screen_3d(p: Vector3) -> Vector2:
	return _camera.unproject_position(p)


## Maps a global 2D position (z = 0) to the 2D editor's screen (pan and zoom).
func _to_screen_2d(p: Vector3) -> Vector2:
	var viewport: SubViewport = EditorInterface.get_editor_viewport_2d()
	return viewport.global_canvas_transform * Vector2(p.x, p.y)


# What the 3D projection depends on: while it is unchanged the projected
# path is reused.
func _view_key_3d() -> Array:
	if _camera == null:
		return []
	return [
		_camera.get_camera_transform(),
		_camera.projection,
		_camera.fov,
		_camera.size,
		_camera.get_viewport().get_visible_rect().size,
	]


func _view_key_2d() -> Array:
	var viewport: SubViewport = EditorInterface.get_editor_viewport_2d()
	return [viewport.global_canvas_transform, viewport.size]


func _make_toggle() -> Button:
	var button: Button = Button.new()
	button.text = "Dragimation"
	button.icon = ICON
	# As Godot's own toolbar toggles (Select, Move...), and on reads plainly
	# on in the menu's panel too (its grey is the panel's): accent text and
	# an accent-tinted background.
	button.theme_type_variation = &"FlatButton"
	button.toggle_mode = true
	var theme: Theme = EditorInterface.get_editor_theme()
	var accent: Color = theme.get_color(&"accent_color", &"Editor")
	for state: StringName in [&"font_pressed_color", &"font_hover_pressed_color"]:
		button.add_theme_color_override(state, accent)
	var pressed: StyleBox = theme.get_stylebox(&"pressed", &"FlatButton").duplicate()
	if pressed is StyleBoxFlat:
		(pressed as StyleBoxFlat).bg_color = Color(accent, 0.25)
	for state: StringName in [&"pressed", &"hover_pressed"]:
		button.add_theme_stylebox_override(state, pressed)
	button.tooltip_text = "Time the selected node's animation by dragging it along its motion path."
	var shortcut: Shortcut = Shortcut.new()
	var key: InputEventKey = InputEventKey.new()
	key.keycode = KEY_D
	key.shift_pressed = true
	key.alt_pressed = true
	shortcut.events = [key]
	button.shortcut = shortcut
	button.toggled.connect(_on_toggled)
	return button


# On, the dock comes forward (it may be a tab behind others).
func _on_toggled(on: bool) -> void:
	if tool == null:
		return
	tool.enabled = on
	for button: Button in [_button_3d, _button_2d]:
		button.set_pressed_no_signal(on)
	if on:
		_dock.make_visible()
	_on_selection_changed()
	_dock.refresh()


# Another scene's tab: the old scene gets its own pose back.
func _on_scene_changed(_root: Node) -> void:
	if tool != null:
		tool.stop()


func _on_selection_changed() -> void:
	if tool == null:
		return
	var nodes: Array[Node] = EditorInterface.get_selection().get_selected_nodes()
	var node: Node = nodes[0] if nodes.size() == 1 else null
	# The feature selected again (a click on nothing keeps the selection, see
	# click_replay.gd) is no new target: what the tool said stays.
	if node == null or node != tool.feature:
		tool.select(EditorInterface.get_edited_scene_root(), node)
	update_overlays()


func _on_action_refused(text: String) -> void:
	var toaster: EditorToaster = EditorInterface.get_editor_toaster()
	toaster.push_toast("Dragimation: " + text, EditorToaster.SEVERITY_WARNING)


func _on_retimed(_animation: Animation) -> void:
	update_overlays()
