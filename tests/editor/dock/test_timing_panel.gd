@tool
extends "res://tests/runner/test_case.gd"
## The dock's timing panel in the real (headless) editor: every performance
## kept as a timing, the graph and its beat edits, Reset timing, the scope and
## loop options, the acted in-betweens and Apply this timing to; each edit
## one undo step whose undo gives back the keys, the length and the kept
## timing exactly, and every refusal leaves the clip untouched.

const Fixtures := preload("res://tests/support/fixtures.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const GraphProbe := preload("res://tests/editor/dock/timing_graph_probe.gd")
const MessageLine := preload("res://addons/dragimation/editor/dock/message_line.gd")
const DockFixture := preload("res://tests/support/dock_fixture.gd")
const META: StringName = &"dragimation_timing"
## The ball's keys: 0, 0.5, 1, 1.5, 2 (track 0); the post's: 0, 2 (track 1).
const BALL: int = 0
const POST: int = 1
const OPTIONS: PackedStringArray = [
	"time_tracks", "keep_loop_length", "keep_inbetweens", "inbetween_tolerance_s", "snap_to_frames"
]

var _fixture: DockFixture
var _tool: RefCounted
var _panel: VBoxContainer


func before_each() -> void:
	_fixture = DockFixture.new()
	_fixture.keep_settings(OPTIONS)
	await _fixture.open(get_tree(), true)
	_tool = _fixture.tool
	_panel = _fixture.panel


func after_each() -> void:
	_fixture.close(false)


func test_no_timing_shows_the_identity_and_every_key_as_a_beat() -> void:
	var animation: Animation = _tool.get_animation()
	assert_false(animation.has_meta(META))
	_panel.refresh()
	assert_true(_panel.graph.visible)
	assert_eq(_panel.graph.beat_count(), 5, "0, 0.5, 1, 1.5 and 2 s")
	var view: Rect2 = GraphProbe.view(_panel.graph)
	assert_almost_eq(view.size.x, 2.0 * 1.06, 1e-6, "the identity over the clip, fitted")
	assert_has(_panel.summary.text, "No timing kept yet")
	assert_true(_panel._reset.disabled, "nothing to reset")
	var settings: EditorSettings = EditorInterface.get_editor_settings()
	for name: String in ["time_tracks", "keep_loop_length", "keep_inbetweens"]:
		assert_true(settings.has_setting("dragimation/" + name), "%s is an Editor Setting" % name)


func test_the_playhead_follows_the_scene() -> void:
	var player: AnimationPlayer = _tool.player
	player.assigned_animation = &"bounce"
	player.seek(0.7, true)
	_panel.show_playhead()
	assert_almost_eq(_panel.graph.playhead, 0.7, 1e-6)
	player.seek(1.25, true)
	_panel.show_playhead()
	assert_almost_eq(_panel.graph.playhead, 1.25, 1e-6)


func test_each_performance_is_kept_and_undo_is_exact() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var version: int = _fixture.history().get_version()
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.5, 2.0]), OK, _tool.message)
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_true(animation.has_meta(META), "the timing is kept in the clip")
	var record: DragimationTiming = DragimationTiming.read(animation).value
	assert_eq(record.passes.size(), 1)
	assert_eq(record.passes[0].technique, "drag")
	assert_eq(record.passes[0].settings.time_tracks, 0)
	assert_almost_eq(animation.track_get_key_time(BALL, 2), 0.5, 1e-6)
	var after_one: Array = Fixtures.dump(animation)
	var meta_one: Variant = animation.get_meta(META).duplicate(true)
	assert_eq(_fixture.perform([0.0, 2.0], [0.0, 1.0], _tool.techniques.scrub), OK, _tool.message)
	record = DragimationTiming.read(animation).value
	assert_eq(record.passes.size(), 2, "the kept timing grows with every performance")
	assert_eq(record.passes[1].technique, "scrub")
	assert_almost_eq(record.map_for().playback_at(1.0), 0.25, 1e-6, "the passes compose")
	assert_eq(_panel.graph.beat_count(), 5)
	assert_has(_panel.summary.text, "2 passes (drag, scrub)")
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), after_one, "undo: the keys and length of one pass")
	assert_eq(animation.get_meta(META), meta_one, "undo: the timing of one pass")
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), before, "undo restores the exact original")
	assert_false(animation.has_meta(META), "and no kept timing")
	assert_true(_fixture.history().redo())
	assert_eq(Fixtures.dump(animation), after_one, "redo")
	assert_eq(animation.get_meta(META), meta_one)
	_fixture.history().undo()


func test_dragging_a_beat_moves_it_as_one_undo_step() -> void:
	var animation: Animation = _tool.get_animation()
	_fixture.perform([0.0, 2.0], [0.0, 2.0 + 1e-3])
	_panel.refresh()
	var before: Array = Fixtures.dump(animation)
	var meta: Variant = animation.get_meta(META).duplicate(true)
	var version: int = _fixture.history().get_version()
	var graph: Control = _panel.graph
	graph.size = Vector2(240, 170)
	graph.fit()
	var at: Vector2 = graph.to_screen(animation.track_get_key_time(BALL, 2), 1.0)
	assert_eq(graph.beat_at(at), 2, "the beat of the key at 1 s")
	var to: Vector2 = graph.to_screen(0.7, 1.0)
	graph._gui_input(_button(at, MOUSE_BUTTON_LEFT, true))
	var motion: InputEventMouseMotion = InputEventMouseMotion.new()
	motion.position = to
	graph._gui_input(motion)
	assert_has(graph.drag_label(), " -> 0.700 s", "the graph says where the beat would go")
	assert_eq(_fixture.history().get_version(), version, "nothing is committed before the release")
	var view: Rect2 = GraphProbe.view(graph)
	graph._gui_input(_button(to, MOUSE_BUTTON_LEFT, false))
	assert_eq(GraphProbe.view(graph), view, "the zoom stays while the timing keeps its extent")
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_eq(_fixture.history().get_current_action_name(), "Dragimation: move beat")
	var moved_to: float = graph.playback_at_x(to.x)
	assert_almost_eq(animation.track_get_key_time(BALL, 2), moved_to, 1e-4, "the key follows")
	assert_almost_eq(animation.track_get_key_time(BALL, 1), 0.5, 1e-3, "its neighbours stay")
	assert_almost_eq(animation.track_get_key_time(BALL, 3), 1.5, 1e-3)
	var record: DragimationTiming = DragimationTiming.read(animation).value
	assert_eq(record.passes.size(), 2)
	assert_eq(record.passes[1].technique, "move beat")
	var moved: Array = Fixtures.dump(animation)
	var moved_meta: Variant = animation.get_meta(META).duplicate(true)
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), before, "undo: keys and length exactly")
	assert_eq(animation.get_meta(META), meta, "undo: the kept timing exactly")
	assert_true(_fixture.history().redo())
	assert_eq(Fixtures.dump(animation), moved, "redo: the moved beat again")
	assert_eq(animation.get_meta(META), moved_meta)


# Dragged into its neighbour, a beat lands a frame of the clip (its step)
# from it, not a hair apart.
func test_a_beat_dragged_into_its_neighbour_lands_a_frame_from_it() -> void:
	var animation: Animation = _tool.get_animation()
	var step: float = animation.step
	animation.step = 1.0 / 24.0
	_fixture.perform([0.0, 2.0], [0.0, 2.0 + 1e-3])
	_panel.refresh()
	var graph: Control = _panel.graph
	graph.size = Vector2(240, 170)
	graph.fit()
	var at: Vector2 = graph.to_screen(animation.track_get_key_time(BALL, 2), 1.0)
	var past: Vector2 = graph.to_screen(animation.track_get_key_time(BALL, 3) + 0.2, 1.0)
	graph._gui_input(_button(at, MOUSE_BUTTON_LEFT, true))
	var motion: InputEventMouseMotion = InputEventMouseMotion.new()
	motion.position = past
	graph._gui_input(motion)
	graph._gui_input(_button(past, MOUSE_BUTTON_LEFT, false))
	assert_eq(_fixture.history().get_current_action_name(), "Dragimation: move beat")
	var gap: float = animation.track_get_key_time(BALL, 3) - animation.track_get_key_time(BALL, 2)
	assert_almost_eq(gap, 1.0 / 24.0, 1e-4, "a frame of the clip apart")
	animation.step = step


func test_right_click_resets_a_beat_as_one_undo_step() -> void:
	var animation: Animation = _tool.get_animation()
	_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.4, 2.0])
	_panel.refresh()
	var graph: Control = _panel.graph
	graph.size = Vector2(240, 170)
	graph.fit()
	var before: Array = Fixtures.dump(animation)
	var version: int = _fixture.history().get_version()
	var at: Vector2 = graph.to_screen(animation.track_get_key_time(BALL, 2), 1.0)
	graph._gui_input(_button(at, MOUSE_BUTTON_RIGHT, true))
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_eq(_fixture.history().get_current_action_name(), "Dragimation: reset beat")
	var half: float = animation.track_get_key_time(BALL, 1)
	var three_halves: float = animation.track_get_key_time(BALL, 3)
	assert_almost_eq(
		animation.track_get_key_time(BALL, 2),
		(half + three_halves) / 2.0,
		1e-4,
		"back halfway between its neighbours, as authored"
	)
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), before)


func test_reset_timing_puts_every_key_back_exactly() -> void:
	var animation: Animation = _tool.get_animation()
	var original: Array = Fixtures.dump(animation)
	_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.3, 2.5])
	_fixture.perform([0.0, 2.5], [0.0, 1.7], _tool.techniques.sketch)
	_tool.service.move_beat(_tool.player, _tool.animation_name, 1, 0.2)
	_panel.refresh()
	var edited: Array = Fixtures.dump(animation)
	var meta: Variant = animation.get_meta(META).duplicate(true)
	assert_ne(edited, original)
	assert_false(_panel._reset.disabled)
	var version: int = _fixture.history().get_version()
	_panel._reset.pressed.emit()
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_eq(_fixture.history().get_current_action_name(), "Dragimation: reset timing")
	assert_eq(Fixtures.dump(animation), original, "every key back exactly")
	assert_false(animation.has_meta(META), "the kept timing is gone")
	assert_true(_panel._reset.disabled)
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), edited, "undo: the edited timing again")
	assert_eq(animation.get_meta(META), meta)
	assert_true(_fixture.history().redo())
	assert_eq(Fixtures.dump(animation), original, "redo: reset again")
	assert_false(animation.has_meta(META))


# Each refusal is said beside what it is about (a beat edit's under the
# graph, Reset's under the panel), never as a toast: the toasts pile up over
# the viewport, far from the dock.
func test_refusals_are_said_and_leave_the_clip_untouched() -> void:
	var animation: Animation = _tool.get_animation()
	var version: int = _fixture.history().get_version()
	var untouched: Array = Fixtures.dump(animation)
	var toasts: Array[String] = []
	_tool.action_refused.connect(func(text: String) -> void: toasts.append(text))
	_panel._on_reset_pressed()
	assert_has(_panel.result.text, "no recorded timing")
	assert_eq(_panel.result.kind, MessageLine.Kind.ERROR, "in red")
	assert_eq(Fixtures.dump(animation), untouched)
	_fixture.perform([0.0, 2.0], [0.0, 3.0])
	version = _fixture.history().get_version()
	untouched = Fixtures.dump(animation)
	var meta: Variant = animation.get_meta(META).duplicate(true)
	_panel._on_beat_moved(99, 1.0)
	assert_has(_panel.summary.text, "there is no beat 99", "said under the graph")
	_panel._on_beat_reset(-1)
	assert_has(_panel.summary.text, "there is no beat -1")
	_panel.refresh()
	assert_eq(_panel.summary.kind, MessageLine.Kind.HINT, "until the graph shows again")
	_panel._on_beat_moved(2, NAN)
	assert_eq(_panel.summary.kind, MessageLine.Kind.ERROR, "a beat moved to NaN is refused")
	# A key added by hand since: beat edits and reset are refused, nothing moves.
	animation.track_insert_key(BALL, 2.9, Vector3.ONE)
	var changed: Array = Fixtures.dump(animation)
	_panel._on_beat_moved(1, 0.1)
	assert_has(_panel.summary.text, "refused")
	_panel._on_reset_pressed()
	assert_has(_panel.result.text, "cannot reset")
	assert_eq(toasts, [] as Array[String], "no toast for the dock's refusals")
	assert_eq(Fixtures.dump(animation), changed, "nothing moved")
	assert_eq(animation.get_meta(META), meta, "the kept timing untouched")
	assert_eq(_fixture.history().get_version(), version, "no undo step for a refusal")
	# A performance then starts a new timing from the keys as they are, and says so.
	assert_eq(_fixture.perform([0.0, 3.0], [0.0, 3.3]), OK, _tool.message)
	assert_has(_tool.message, "dropped")
	assert_eq(DragimationTiming.read(animation).value.passes.size(), 1)
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), changed)
	assert_eq(animation.get_meta(META), meta, "undo gives the dropped timing back")
	assert_ne(untouched, changed)
	animation.track_remove_key_at_time(BALL, 2.9)


func test_the_feature_scope_keeps_other_tracks_exactly() -> void:
	var animation: Animation = _tool.get_animation()
	var post: PackedFloat64Array = Fixtures.times(animation, POST)
	_panel.options.scope.select(1)
	_panel.options.scope.item_selected.emit(1)
	assert_eq(Settings.value("time_tracks"), 1, "the option is an Editor Setting")
	assert_eq(_panel.graph.beat_count(), 5, "the ball's beats")
	var before: Array = Fixtures.dump(animation)
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.6, 2.4]), OK, _tool.message)
	assert_almost_eq(animation.track_get_key_time(BALL, 2), 0.6, 1e-6, "the ball is retimed")
	assert_eq(Fixtures.times(animation, POST), post, "the post keeps its keys")
	var record: DragimationTiming = DragimationTiming.read(animation).value
	assert_eq(record.passes[0].scope, PackedStringArray(["Ball"]))
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), before)


func test_a_loop_keeps_its_length() -> void:
	var animation: Animation = _tool.get_animation()
	animation.loop_mode = Animation.LOOP_LINEAR
	var before: Array = Fixtures.dump(animation)
	assert_true(bool(Settings.value("keep_loop_length")), "on by default")
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.5, 3.0]), OK, _tool.message)
	assert_almost_eq(animation.length, 2.0, 1e-6, "the loop keeps its length")
	assert_almost_eq(animation.track_get_key_time(BALL, 2), 1.0 / 3.0, 1e-5, "scaled by 2/3")
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), before)
	_panel.options.keep_length.button_pressed = false
	assert_false(bool(Settings.value("keep_loop_length")), "the check box is the setting")
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.5, 3.0]), OK, _tool.message)
	assert_almost_eq(animation.length, 3.0, 1e-6, "off: the acted length")
	_fixture.history().undo()
	animation.loop_mode = Animation.LOOP_NONE


func test_acted_inbetweens_are_kept_and_undone() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	var keys: int = animation.track_get_key_count(BALL)
	_panel.options.inbetweens.button_pressed = true
	_panel.options.tolerance.value = 0.01
	assert_eq(Settings.value("inbetween_tolerance_s"), 0.01)
	# An ease acted inside the span 0.5..1 s, which the keys alone cannot show.
	var source: Array = [0.0, 0.5, 0.6, 1.0, 2.0]
	var playback: Array = [0.0, 0.5, 0.9, 1.0, 2.0]
	assert_eq(_fixture.perform(source, playback), OK, _tool.message)
	assert_gt(animation.track_get_key_count(BALL), keys, "in-betweens were added")
	var record: DragimationTiming = DragimationTiming.read(animation).value
	assert_almost_eq(record.passes[0].settings.inbetween_tolerance_s, 0.01, 1e-9)
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(animation), before, "undo removes them exactly")
	assert_false(animation.has_meta(META))


func test_apply_this_timing_to_another_animation() -> void:
	var player: AnimationPlayer = _tool.player
	var bounce: Animation = _tool.get_animation()
	var slow: Animation = bounce.duplicate(true)
	slow.length = 4.0
	for t: int in slow.get_track_count():
		for k: int in range(slow.track_get_key_count(t) - 1, -1, -1):
			slow.track_set_key_time(t, k, slow.track_get_key_time(t, k) * 2.0)
	player.get_animation_library(&"").add_animation(&"slow", slow)
	_tool.set_animation(&"bounce")
	var targets: OptionButton = _panel._targets
	assert_eq(targets.item_count, 1)
	assert_eq(targets.get_item_text(0), "slow")
	assert_true(_panel._apply_to.disabled, "no kept timing to apply yet")
	_panel._on_apply_to_pressed()
	assert_has(_panel.result.text, "no kept timing", "said under Apply")
	var untouched: Array = Fixtures.dump(slow)
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.4, 2.0]), OK, _tool.message)
	assert_false(_panel._apply_to.disabled)
	var version: int = _fixture.history().get_version()
	assert_eq(_panel.result.text, "", "the refusal went with its cause (a kept timing now)")
	targets.select(0)
	_panel._apply_to.pressed.emit()
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_has(_panel.result.text, "Applied the timing of 'bounce' to 'slow'.", "confirmed")
	assert_has(_panel.result.text, "scaled to the length of 'slow'")
	assert_eq(targets.get_item_text(targets.selected), "slow", "the choice stays")
	for k: int in bounce.track_get_key_count(BALL):
		assert_almost_eq(
			slow.track_get_key_time(BALL, k),
			2.0 * bounce.track_get_key_time(BALL, k),
			1e-5,
			"key %d of slow follows the timing, scaled" % k
		)
	var record: DragimationTiming = DragimationTiming.read(slow).value
	assert_eq(record.passes[0].technique, "reuse")
	assert_eq(record.passes[0].settings.from, "bounce")
	var applied: Array = Fixtures.dump(slow)
	var applied_meta: Variant = slow.get_meta(META).duplicate(true)
	assert_eq(DragimationTiming.read(bounce).value.passes.size(), 1, "the source keeps its own")
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(slow), untouched)
	assert_true(_fixture.history().redo())
	assert_eq(Fixtures.dump(slow), applied, "redo")
	assert_eq(slow.get_meta(META), applied_meta)
	assert_true(_fixture.history().undo())
	assert_eq(Fixtures.dump(slow), untouched, "undo: slow exactly as it was")
	assert_false(slow.has_meta(META))
	player.get_animation_library(&"").remove_animation(&"slow")


func test_a_kept_timing_that_cannot_be_read_is_said_and_kept_until_replaced() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	for garbage: Variant in [42, "timing", {"format": "dragimation-timing", "version": 9}]:
		animation.set_meta(META, garbage)
		_panel.refresh()
		assert_has(_panel.summary.text, "cannot be read", "shown for %s" % [garbage])
		assert_true(_panel.graph.visible, "the graph stays where it is")
		assert_eq(_panel.graph.beat_count(), 0, "and shows nothing of it")
		var version: int = _fixture.history().get_version()
		_panel._on_reset_pressed()
		_panel._on_beat_moved(1, 0.2)
		assert_eq(_fixture.history().get_version(), version, "no undo step")
		assert_eq(Fixtures.dump(animation), before, "the keys untouched")
		assert_eq(animation.get_meta(META), garbage, "the metadata untouched")
		# A performance starts a new timing and says the old one was dropped;
		# its undo gives the unreadable data back as it was.
		assert_eq(_fixture.perform([0.0, 2.0], [0.0, 2.5]), OK, _tool.message)
		assert_has(_tool.message, "dropped")
		assert_eq(DragimationTiming.read(animation).value.passes.size(), 1)
		assert_true(_fixture.history().undo())
		assert_eq(Fixtures.dump(animation), before)
		assert_eq(animation.get_meta(META), garbage)
	animation.remove_meta(META)


func test_undo_and_redo_refresh_the_graph() -> void:
	var animation: Animation = _tool.get_animation()
	_fixture.perform([0.0, 2.0], [0.0, 4.0])
	assert_has(_panel.summary.text, "1 pass (drag); 4.00 s")
	_fixture.history().undo()
	await get_tree().process_frame
	assert_has(_panel.summary.text, "No timing kept yet", "undo shows the identity again")
	_fixture.history().redo()
	await get_tree().process_frame
	assert_has(_panel.summary.text, "1 pass (drag)")
	var view: Rect2 = GraphProbe.view(_panel.graph)
	assert_almost_eq(view.size.x, 4.0 * 1.06, 1e-6, "fitted to the new length")
	assert_eq(animation.length, 4.0)


func _button(at: Vector2, button: MouseButton, pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = button
	event.pressed = pressed
	event.position = at
	return event
