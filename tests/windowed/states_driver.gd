@tool
extends RefCounted
## Walks the real, windowed editor through the states the README shows
## (tests/windowed/dock_states.sh): the toolbar toggle off, then clicked on
## with the dock brought forward; a sketch whose salient points do not match,
## its message beside the sketch controls; in 3D a beat of the timing graph
## dragged into its neighbour; Apply this timing to clicked, with its
## confirmation and the clip still picked; the ball's position and scale
## tracks listed one by one and one unchecked with a click. For each state it
## writes step_N.json (what the pointer does, where to crop the picture) for
## the pointer's process (states_pointer.py), waits for step_N_done, and
## notes what the editor then shows; result.json at the end. Clips and tracks
## it adds stay in memory: nothing is saved. Files go to
## DRAGIMATION_WINDOWED_DIR.

const DefaultSettings := preload("res://tests/support/default_settings.gd")
const DriverFiles := preload("res://tests/windowed/driver_files.gd")
const Fixtures := preload("res://tests/support/fixtures.gd")
const TrackListProbe := preload("res://tests/editor/dock/track_list_probe.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const SCENE_2D: String = "res://tests/editor/scenes/ball_2d.tscn"
const SCENE_3D: String = "res://tests/editor/scenes/ball_3d.tscn"

var _tree: SceneTree
var _plugin: EditorPlugin
var _out: String
var _step: int = 0
# The longest a step is waited for, seconds.
var _patience: float = 60.0


## Drives the editor; quits it when the pointer's process is done.
func run(plugin: EditorPlugin) -> void:
	_plugin = plugin
	_tree = plugin.get_tree()
	_out = OS.get_environment("DRAGIMATION_WINDOWED_DIR")
	var settings: DefaultSettings = DefaultSettings.new()
	settings.apply()
	var saved_scope: Variant = Settings.value("time_tracks")
	EditorInterface.get_base_control().get_window().mode = Window.MODE_MAXIMIZED
	await _frames(30)
	var result: Dictionary = {}
	result.toggle = await _toggle()
	result.sketch = await _sketch()
	result.beat = await _beat()
	result.apply_to = await _apply_to()
	result.tracks = await _tracks()
	Settings.set_value("time_tracks", saved_scope)
	_write("result.json", result)
	await _wait_for("finished")
	settings.restore()
	_tree.quit(0)


# The 2D editor, the coin selected and the tool off, the Dragimation dock
# behind another tab; then a click on the toggle.
func _toggle() -> Dictionary:
	EditorInterface.open_scene_from_path(SCENE_2D)
	EditorInterface.set_main_screen_editor("2D")
	await _frames(30)
	var scene: Node = EditorInterface.get_edited_scene_root()
	_select(scene.get_node("Coin"))
	await _frames(5)
	var dock: Control = _plugin._dock
	var tabs: TabContainer = dock.get_parent() as TabContainer
	if tabs != null:
		tabs.current_tab = 0 if tabs.get_tab_control(0) != dock else 1
	await _frames(10)
	var button: Button = _plugin._button_2d
	# The toggle among Godot's own tools, and the dock's tabs.
	var crop: Rect2 = _screen_rect(button).grow_individual(240.0, 4.0, 0.0, 0.0)
	crop = crop.merge(_screen_rect(tabs if tabs != null else dock))
	crop.size.y = _screen_rect(dock.line).end.y + 6.0 - crop.position.y
	var off: Dictionary = {"enabled": _plugin.tool.enabled, "dock_shown": dock.is_visible_in_tree()}
	await _shoot("toggle_off", crop, [])
	var at: Vector2 = _screen_rect(button).get_center()
	# The pointer leaves the toggle, so it shows as on, not as hovered.
	var away: Vector2 = at + Vector2(0, 200)
	await _shoot(
		"toggle_on",
		crop,
		[["move", at.x, at.y], ["click"], ["move", away.x, away.y], ["wait", 1.5]]
	)
	return {
		"off": off,
		"on":
		{
			"enabled": _plugin.tool.enabled,
			"dock_shown": dock.is_visible_in_tree(),
			"pressed": button.button_pressed,
		},
	}


# Sketching: a stroke with one hump beside the coin's path of two.
func _sketch() -> Dictionary:
	var dock: Control = _plugin._dock
	var tool: RefCounted = _plugin.tool
	dock._technique.select(1)
	dock._technique.item_selected.emit(1)
	await _frames(10)
	var origin: Vector2 = _viewport_origin()
	var points: PackedVector3Array = tool.path().points
	var first: Vector2 = _plugin._to_screen_2d(points[0])
	var last: Vector2 = _plugin._to_screen_2d(points[-1])
	var top: float = first.y
	for p: Vector3 in points:
		top = minf(top, _plugin._to_screen_2d(p).y)
	# Beside the path, 70 % of its size, as the windowed sketch check draws.
	var stroke: Array = []
	for i: int in 81:
		var u: float = i / 80.0
		var hump: Vector2 = Vector2(
			lerpf(first.x, last.x, u), lerpf(first.y, top, 1.0 - absf(2.0 * u - 1.0))
		)
		var p: Vector2 = origin + first + (hump - first) * 0.7 + Vector2(60, 120)
		stroke.append([roundi(p.x), roundi(p.y)])
	var actions: Array = [["move", stroke[0][0], stroke[0][1]], ["down"]]
	for p: Array in stroke:
		actions.append(["move", p[0], p[1]])
		actions.append(["wait", 0.01])
	actions.append_array([["up"], ["wait", 1.5]])
	var rect: Rect2 = _screen_rect(dock)
	var bottom: float = _screen_rect(dock.line).end.y + 6.0
	var crop: Rect2 = Rect2(rect.position, Vector2(rect.size.x, bottom - rect.position.y))
	await _shoot("sketch_mismatch", crop, actions)
	var out: Dictionary = {
		"matched": tool.techniques.sketch.is_matched(),
		"has_stroke": tool.techniques.sketch.has_stroke(),
		"message": dock.line.text,
		"is_error": tool.message_is_error(),
		"apply_disabled": dock.sketch_row.apply.disabled,
		"clear_disabled": dock.sketch_row.clear.disabled,
		"line_below_row":
		dock.line.get_index() == dock.sketch_row.get_index() + 1 and dock.sketch_row.visible,
	}
	tool.cancel()
	dock._technique.select(0)
	dock._technique.item_selected.emit(0)
	await _frames(5)
	return out


# The 3D ball with a squash (a scale track added in memory) timed once;
# its third beat dragged past the second with the pointer, pictured held.
func _beat() -> Dictionary:
	EditorInterface.open_scene_from_path(SCENE_3D)
	EditorInterface.set_main_screen_editor("3D")
	await _frames(30)
	var scene: Node = EditorInterface.get_edited_scene_root()
	_select(scene.get_node("Ball"))
	await _frames(10)
	var tool: RefCounted = _plugin.tool
	var animation: Animation = tool.get_animation()
	var scale: int = animation.add_track(Animation.TYPE_SCALE_3D)
	animation.track_set_path(scale, "Ball")
	for key: Array in [[0.0, Vector3.ONE], [1.0, Vector3(1.25, 0.75, 1.0)], [2.0, Vector3.ONE]]:
		animation.scale_track_insert_key(scale, key[0], key[1])
	# Apply this timing to's clips: the bounce as authored, and one half as slow.
	var library: AnimationLibrary = tool.player.get_animation_library(&"")
	library.add_animation(&"bounce_copy", animation.duplicate(true))
	library.add_animation(&"bounce_slow", _slowed(animation, 1.5))
	var map: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 0.7, 2.3])
	var committed: Error = tool.service.commit(
		tool.player, tool.animation_name, map, tool.techniques.drag, "drag"
	)
	# The review loop would move the playhead through the picture.
	tool.stop()
	var dock: Control = _plugin._dock
	var panel: Control = dock.timing
	var graph: Control = panel.graph
	(dock.get_child(0) as ScrollContainer).ensure_control_visible(panel.summary)
	await _frames(20)
	var beats: DragimationOutcome = BeatEdits.beats(animation)
	var beat: int = 2
	var at: Vector2 = _screen_rect(graph).position
	var from: Vector2 = at + graph.to_screen(beats.value.playback[beat], beats.value.source[beat])
	var neighbour: Vector2 = (
		at + graph.to_screen(beats.value.playback[beat - 1], beats.value.source[beat - 1])
	)
	# Well past the neighbour: the graph stops it a frame short.
	var to: Vector2 = Vector2(neighbour.x - 30.0, from.y)
	var actions: Array = [["move", from.x, from.y], ["wait", 0.3], ["down"]]
	for i: int in range(1, 21):
		var p: Vector2 = from.lerp(to, i / 20.0)
		actions.append_array([["move", roundi(p.x), roundi(p.y)], ["wait", 0.03]])
	actions.append_array([["wait", 1.0], ["shot"], ["up"], ["wait", 1.0]])
	var title: Rect2 = _screen_rect(panel.get_child(0))
	var crop: Rect2 = title.merge(_screen_rect(panel.summary)).grow(4.0)
	var labels: Array = []
	var watch: Callable = func() -> void:
		if graph.drag_label() != "" and not graph.drag_label() in labels:
			labels.append(graph.drag_label())
	_tree.process_frame.connect(watch)
	await _shoot("beat_dragged", crop, actions)
	_tree.process_frame.disconnect(watch)
	var after: DragimationOutcome = BeatEdits.beats(animation)
	return {
		"committed": committed,
		"frame": BeatEdits.frame_of(animation),
		"before": beats.value.playback,
		"after": after.value.playback if after.is_ok() else [],
		"beat": beat,
		"labels": labels,
		"summary": panel.summary.text,
	}


# The second of the player's other clips picked, Apply clicked.
func _apply_to() -> Dictionary:
	var tool: RefCounted = _plugin.tool
	var library: AnimationLibrary = tool.player.get_animation_library(&"")
	var panel: Control = _plugin._dock.timing
	panel.refresh()
	await _frames(5)
	var targets: OptionButton = panel._targets
	var picked: int = -1
	for i: int in targets.item_count:
		if targets.get_item_text(i) == "bounce_slow":
			picked = i
	targets.select(picked)
	targets.item_selected.emit(picked)
	(_plugin._dock.get_child(0) as ScrollContainer).ensure_control_visible(panel.result)
	await _frames(20)
	var slow: Animation = library.get_animation(&"bounce_slow")
	var keys: PackedFloat64Array = DriverFiles.first_track_times(slow)
	var button: Vector2 = _screen_rect(panel._apply_to).get_center()
	var label: Control = panel._apply_to.get_parent().get_parent().get_child(
		panel._apply_to.get_parent().get_index() - 1
	)
	var scroll: ScrollContainer = _plugin._dock.get_child(0) as ScrollContainer
	await _shoot("", Rect2(), [["move", button.x, button.y], ["click"], ["wait", 1.0]])
	# Where the dock then shows it (it scrolls to a confirmation longer than
	# its room).
	var crop: Rect2 = _screen_rect(label).merge(_screen_rect(panel.result)).grow(4.0)
	crop.position.x = _screen_rect(panel).position.x
	crop.size.x = _screen_rect(panel).size.x
	await _shoot("apply_to", crop, [])
	return {
		"result": panel.result.text,
		"result_in_view": _screen_rect(scroll).encloses(_screen_rect(panel.result)),
		"is_note": panel.result.kind == panel.result.Kind.NOTE,
		"picked": targets.get_item_text(targets.selected),
		"keys_before": keys,
		"keys_after": DriverFiles.first_track_times(slow),
	}


# Time: Checked tracks; a click unchecks the ball's scale track.
func _tracks() -> Dictionary:
	var tool: RefCounted = _plugin.tool
	var panel: Control = _plugin._dock.timing
	panel.options.scope.select(Settings.TimeTracks.CHECKED)
	panel.options.scope.item_selected.emit(Settings.TimeTracks.CHECKED)
	await _frames(10)
	(_plugin._dock.get_child(0) as ScrollContainer).ensure_control_visible(panel.tracks)
	await _frames(20)
	var list: Tree = panel.tracks.tree
	var squash: TreeItem = TrackListProbe.item_for(panel.tracks, "Ball", "scale_3d")
	var row: Rect2 = list.get_item_area_rect(squash, 0)
	var at: Vector2 = _screen_rect(list).position + row.get_center()
	var time_row: Control = panel.options.scope.get_parent()
	var crop: Rect2 = _screen_rect(time_row).merge(_screen_rect(panel.tracks)).grow(4.0)
	await _shoot("tracks_checked", crop, [["move", at.x, at.y], ["click"], ["wait", 1.5]])
	var animation: Animation = tool.get_animation()
	var kept: Variant = animation.get_meta(TrackScope.CHECKED_META, {})
	var checked: Dictionary = {}
	if kept is Dictionary:
		for path: Variant in kept:
			checked[str(path)] = Array(kept[path])
	var rows: Array = []
	var root: TreeItem = list.get_root()
	for group: TreeItem in root.get_children():
		for item: TreeItem in group.get_children():
			rows.append([group.get_text(0), item.get_text(0), item.get_text(1), item.is_checked(0)])
	return {"checked": checked, "rows": rows}


# Asks the pointer's process for actions (a "shot" among them says when to
# take the picture; at their end when none does), then a picture of crop
# (screen pixels) named name (none when name is ""); waits until it is done.
func _shoot(name: String, crop: Rect2, actions: Array) -> void:
	_step += 1
	var box: Rect2i = Rect2i(crop.position.floor(), crop.size.ceil())
	_write(
		"step_%d.json" % _step,
		{
			"name": name,
			"crop": [box.position.x, box.position.y, box.size.x, box.size.y],
			"actions": actions
		}
	)
	await _wait_for("step_%d_done" % _step)
	await _frames(5)


func _wait_for(file: String) -> void:
	await DriverFiles.wait_for(_tree, _out.path_join(file), _patience, 0.1)


# A copy of animation whose keys and length are factor times later.
func _slowed(animation: Animation, factor: float) -> Animation:
	var slow: Animation = animation.duplicate(true)
	slow.length = animation.length * factor
	for t: int in slow.get_track_count():
		for k: int in range(slow.track_get_key_count(t) - 1, -1, -1):
			slow.track_set_key_time(t, k, animation.track_get_key_time(t, k) * factor)
	return slow


func _select(node: Node) -> void:
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(node)


func _frames(n: int) -> void:
	for i: int in n:
		await _tree.process_frame


# control's rectangle on the screen.
func _screen_rect(control: Control) -> Rect2:
	var rect: Rect2 = control.get_global_rect()
	rect.position += Vector2(DisplayServer.window_get_position())
	return rect


func _viewport_origin() -> Vector2:
	var viewport: SubViewport = EditorInterface.get_editor_viewport_2d()
	return _screen_rect(viewport.get_parent() as Control).position


func _write(file: String, data: Dictionary) -> void:
	DriverFiles.write_json(_out.path_join(file), data)
