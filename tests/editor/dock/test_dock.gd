@tool
extends "res://tests/runner/test_case.gd"
## The dock as an animator meets it, in the real (headless) editor: it comes
## forward when the tool is turned on (whose toggle reads plainly on), its
## line says what to do next or what stands in the way right under the
## technique, messages that come and go do not move the controls under the
## pointer (the graph always shows), Keep the loop length is plainly off on a
## clip that does not loop, and Apply this timing to says what it did, keeps
## the clip picked, and refuses a clip without tracks to time with that
## clip's name, the refusal going when its cause does.

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const MessageLine := preload("res://addons/dragimation/editor/dock/message_line.gd")
const DockFixture := preload("res://tests/support/dock_fixture.gd")
const OPTIONS: PackedStringArray = ["time_tracks", "keep_loop_length"]

var _fixture: DockFixture
var _plugin: EditorPlugin
var _tool: RefCounted
var _dock: Control
var _panel: VBoxContainer


# The tool stays off: the tests turn it on as the animator does.
func before_each() -> void:
	_fixture = DockFixture.new()
	_fixture.keep_settings(OPTIONS)
	await _fixture.open(get_tree(), false)
	_plugin = _fixture.plugin
	_tool = _fixture.tool
	_dock = _plugin._dock
	_panel = _fixture.panel


func after_each() -> void:
	_fixture.close(true)


func test_turning_the_tool_on_brings_the_dock_forward() -> void:
	var tabs: TabContainer = _dock.get_parent() as TabContainer
	assert_not_null(tabs, "the dock is a tab of a dock slot")
	if tabs == null:
		return
	assert_gt(tabs.get_tab_count(), 1, "with other docks")
	var other: int = 0 if tabs.get_tab_control(0) != _dock else 1
	tabs.current_tab = other
	await _frames(2)
	assert_false(_dock.is_visible_in_tree(), "behind another dock")
	# Pressed as the animator presses it (the toggle's own signal).
	_plugin._button_2d.button_pressed = true
	await _frames(2)
	assert_true(_tool.enabled, "the tool is on")
	assert_true(_dock.is_visible_in_tree(), "turning the tool on brings it forward")
	assert_true(_plugin._button_3d.button_pressed and _plugin._button_2d.button_pressed)
	assert_eq(
		_plugin._button_3d.theme_type_variation,
		&"FlatButton",
		"drawn as Godot's own toolbar toggles, whose pressed state reads as on"
	)


# On is told from off at a glance: the label in the editor's accent (off:
# the plain text colour) over an accent-tinted background (off: none drawn),
# in both editors' toolbars, hovered or not.
func test_the_toggle_reads_plainly_on_and_off() -> void:
	var theme: Theme = EditorInterface.get_editor_theme()
	var accent: Color = theme.get_color(&"accent_color", &"Editor")
	for button: Button in [_plugin._button_3d, _plugin._button_2d]:
		var off_text: Color = button.get_theme_color(&"font_color")
		for state: StringName in [&"font_pressed_color", &"font_hover_pressed_color"]:
			var on_text: Color = button.get_theme_color(state)
			assert_eq(on_text, accent, "%s: the accent" % state)
			assert_gt(
				_apart(on_text, off_text), 0.25, "%s: %s against %s" % [state, on_text, off_text]
			)
		var off_box: StyleBox = button.get_theme_stylebox(&"normal")
		var off_fill: float = (
			(off_box as StyleBoxFlat).bg_color.a if off_box is StyleBoxFlat else 0.0
		)
		for state: StringName in [&"pressed", &"hover_pressed"]:
			var on_box: StyleBoxFlat = button.get_theme_stylebox(state) as StyleBoxFlat
			assert_not_null(on_box, "%s: a filled background" % state)
			if on_box == null:
				continue
			assert_gt(on_box.bg_color.a, off_fill, "%s: more filled than off" % state)
			var hue: Color = Color(on_box.bg_color, 1.0)
			assert_lt(_apart(hue, accent), 0.01, "%s: tinted with the accent" % state)


func test_the_line_says_what_to_do_next() -> void:
	_plugin._on_toggled(false)
	assert_eq(_dock.line.text, _dock.HINT_OFF, "off: how to turn it on")
	assert_eq(_dock.line.kind, MessageLine.Kind.HINT)
	_plugin._on_toggled(true)
	assert_eq(_dock.line.text, _dock.HINT_DRAG, "on: how to drag")
	_dock._on_technique_selected(1)
	assert_eq(_dock.line.text, _dock.HINT_SKETCH, "sketching: how to sketch")
	_dock._on_technique_selected(0)
	var below: int = _dock.line.get_index()
	assert_eq(_dock.line.get_parent().get_child(below - 1), _dock.sketch_row, "under the technique")


# Messages come and go, the graph's timing and the scope change: the
# controls an animator points at stay where they are.
func test_the_controls_stay_put() -> void:
	_plugin._on_toggled(true)
	await _frames(3)
	var first: Dictionary = _where()
	var animation: Animation = _tool.get_animation()
	_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.4, 2.6])
	await _frames(3)
	assert_eq(_where(), first, "after a timing (the summary says its passes)")
	# A long refusal on the tool's line (the scrub bar pressed with nothing
	# to time) and an empty graph (Time: the feature's, which Post lacks).
	Settings.set_value("time_tracks", Settings.TimeTracks.FEATURE)
	_tool.service.choice.feature = _fixture.scene.get_node("Loose")
	_panel.refresh()
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = Vector2(_dock.timeline.bar_ends().x, 20)
	var toasts: Array[String] = []
	_tool.action_refused.connect(func(text: String) -> void: toasts.append(text))
	_dock.timeline._gui_input(press)
	await _frames(3)
	assert_has(_tool.message, "no tracks of its own", "refused with the feature's words")
	assert_eq(toasts, [] as Array[String], "on the dock's line, not as a toast over the viewport")
	assert_eq(_panel.graph.beat_count(), 0, "the graph shows nothing")
	assert_true(_panel.graph.visible, "but stays")
	assert_eq(_where(), first, "after a long refusal and an empty graph")
	_tool.service.choice.feature = _tool.feature
	Settings.set_value("time_tracks", Settings.TimeTracks.ALL)
	_panel.refresh()
	# A beat dragged on the graph writes where it goes inside the graph.
	var graph: Control = _panel.graph
	var at: Vector2 = graph.to_screen(animation.track_get_key_time(0, 2), 1.0)
	graph._gui_input(_button(at, true))
	var motion: InputEventMouseMotion = InputEventMouseMotion.new()
	motion.position = at + Vector2(-20, 0)
	graph._gui_input(motion)
	await _frames(3)
	assert_ne(graph.drag_label(), "")
	assert_eq(_where(), first, "while a beat is dragged")
	graph._gui_input(_button(motion.position, false))


func test_keep_the_loop_length_is_plainly_off_on_a_clip_that_does_not_loop() -> void:
	var animation: Animation = _tool.get_animation()
	var box: CheckBox = _panel.options.keep_length
	assert_eq(animation.loop_mode, Animation.LOOP_NONE)
	assert_true(bool(Settings.value("keep_loop_length")), "the setting is on")
	_panel.refresh()
	assert_true(box.disabled, "disabled")
	assert_false(box.button_pressed, "and shown off")
	assert_has(box.text, "does not loop", "saying why")
	animation.loop_mode = Animation.LOOP_LINEAR
	_panel.refresh()
	assert_false(box.disabled)
	assert_true(box.button_pressed, "a loop shows the setting")
	assert_eq(box.text, "Keep the loop length")
	animation.loop_mode = Animation.LOOP_NONE


func test_apply_to_says_what_it_did_keeps_the_choice_and_refuses_with_the_clips_name() -> void:
	var player: AnimationPlayer = _tool.player
	var bounce: Animation = _tool.get_animation()
	# Two more clips: one that moves only the post (no track of the ball's).
	var post_only: Animation = bounce.duplicate(true)
	post_only.remove_track(0)
	var copy: Animation = bounce.duplicate(true)
	player.get_animation_library(&"").add_animation(&"post_only", post_only)
	player.get_animation_library(&"").add_animation(&"copy", copy)
	_tool.set_animation(&"bounce")
	_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.4, 2.0])
	var targets: OptionButton = _panel._targets
	_pick(targets, "post_only")
	Settings.set_value("time_tracks", Settings.TimeTracks.CHECKED)
	_panel.options.refresh(bounce)
	_panel.refresh()
	var version: int = _fixture.history().get_version()
	_panel._on_apply_to_pressed()
	assert_has(_panel.result.text, "No track of 'post_only' is checked", "the clip refused, named")
	assert_eq(_panel.result.kind, MessageLine.Kind.ERROR)
	assert_eq(_fixture.history().get_version(), version, "nothing changed")
	# Its cause goes (all tracks are timed): so does the refusal.
	_panel.options.scope.select(Settings.TimeTracks.ALL)
	_panel.options.scope.item_selected.emit(Settings.TimeTracks.ALL)
	assert_eq(_panel.result.text, "", "the red line went with its cause")
	assert_eq(targets.get_item_text(targets.selected), "post_only", "the clip picked stays")
	_pick(targets, "copy")
	_panel._on_apply_to_pressed()
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_eq(_panel.result.text, "Applied the timing of 'bounce' to 'copy'.", "confirmed")
	assert_eq(_panel.result.kind, MessageLine.Kind.NOTE)
	assert_eq(targets.get_item_text(targets.selected), "copy", "still picked, not the first")
	assert_almost_eq(copy.track_get_key_time(0, 2), 0.4, 1e-5, "copy got the timing")
	assert_true(_fixture.history().undo())
	player.get_animation_library(&"").remove_animation(&"post_only")
	player.get_animation_library(&"").remove_animation(&"copy")


# A clip with no tracks at all has nothing to check nor time: said so, by
# whatever Time is set to, and nothing changes.
func test_apply_to_a_clip_without_tracks_says_it_has_none() -> void:
	var player: AnimationPlayer = _tool.player
	var empty: Animation = Animation.new()
	empty.length = 1.0
	player.get_animation_library(&"").add_animation(&"empty", empty)
	_tool.set_animation(&"bounce")
	_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.4, 2.0])
	var version: int = _fixture.history().get_version()
	for scope: int in [
		Settings.TimeTracks.ALL, Settings.TimeTracks.FEATURE, Settings.TimeTracks.CHECKED
	]:
		Settings.set_value("time_tracks", scope)
		_panel.refresh()
		_pick(_panel._targets, "empty")
		_panel._on_apply_to_pressed()
		assert_eq(_panel.result.text, "'empty' has no tracks to retime.", "Time: %d" % scope)
		assert_eq(_panel.result.kind, MessageLine.Kind.ERROR)
		assert_eq(_fixture.history().get_version(), version, "nothing changed")
		assert_eq(empty.get_track_count(), 0)
		assert_false(empty.has_meta(&"dragimation_timing"))
	player.get_animation_library(&"").remove_animation(&"empty")


# How far apart two colours are (RGB, 0 to about 1.7).
func _apart(a: Color, b: Color) -> float:
	return Vector3(a.r - b.r, a.g - b.g, a.b - b.b).length()


# Where the controls an animator points at are, in the window.
func _where() -> Dictionary:
	return {
		"technique": _dock._technique.get_global_rect().position,
		"scrub": _dock.timeline.get_global_rect().position,
		"graph": _panel.graph.get_global_rect().position,
		"time": _panel.options.scope.get_global_rect().position,
		"apply": _panel._apply_to.get_global_rect().position,
	}


func _pick(targets: OptionButton, name: String) -> void:
	for i: int in targets.item_count:
		if targets.get_item_text(i) == name:
			targets.select(i)
			targets.item_selected.emit(i)


func _button(at: Vector2, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = at
	return event


func _frames(count: int) -> void:
	for i: int in count:
		await get_tree().process_frame
