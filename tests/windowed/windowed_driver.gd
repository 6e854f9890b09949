@tool
extends RefCounted
## Sets up the real, windowed editor for an xdotool drag (tests/windowed/*.sh):
## opens the test scene, selects the feature, turns the tool on, and writes
## the screen points of the performance: along the path (modes 3d, 2d), along
## the dock's timeline (scrub), or a stroke beside the path (sketch). Then
## waits for the animation to be retimed and writes the outcome. Mode graph
## is a 3D drag, then the dock's timing graph: it writes where a beat is and
## where to drag it (graph.json), waits for the shell's drag and reports the
## beat edit; then shows Time: Checked tracks, writes where the Post track's
## box is (tracks.json) and reports what the shell's click checked. Mode lag
## is the 2D drag with the plugin timed apart from the renderer
## (lag_probe.gd, written to lag.json). Files go to DRAGIMATION_WINDOWED_DIR.

const DefaultSettings := preload("res://tests/support/default_settings.gd")
const DriverFiles := preload("res://tests/windowed/driver_files.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const TrackListProbe := preload("res://tests/editor/dock/track_list_probe.gd")
const LagProbe := preload("res://tests/windowed/lag_probe.gd")
const SCENE_3D: String = "res://tests/editor/scenes/ball_3d.tscn"
const SCENE_2D: String = "res://tests/editor/scenes/ball_2d.tscn"
## Source time the performer should show at each tenth of a second of a 2.2 s drag.
const TARGET_KEYS: Array[float] = [0.0, 0.3, 1.1, 1.4, 2.2]
const SOURCE_KEYS: Array[float] = [0.0, 0.5, 1.0, 1.5, 2.0]


## Drives the editor; quits it when the shell script says it is done.
func run(plugin: EditorPlugin) -> void:
	var tree: SceneTree = plugin.get_tree()
	var settings: DefaultSettings = DefaultSettings.new()
	settings.apply()
	var out_dir: String = OS.get_environment("DRAGIMATION_WINDOWED_DIR")
	var mode: String = OS.get_environment("DRAGIMATION_WINDOWED_MODE")
	var is_2d: bool = mode in ["2d", "coin", "lag"]
	var is_scrub: bool = mode == "scrub"
	var is_sketch: bool = mode == "sketch"
	var is_asset: bool = mode in ["coin", "fox"]
	var scenes: Dictionary = {
		"coin": "res://level/coin.tscn",
		"fox": "res://fox_stage.tscn",
		"demo": "res://demo/scenes/bouncing_ball.tscn",
	}
	var scene_path: String = scenes.get(mode, SCENE_2D if is_2d else SCENE_3D)
	# The editor keeps its own window size; fit it to the screen.
	var window: Window = EditorInterface.get_base_control().get_window()
	window.mode = Window.MODE_MAXIMIZED
	for i: int in 30:
		await tree.process_frame
	EditorInterface.open_scene_from_path(scene_path)
	EditorInterface.set_main_screen_editor("2D" if is_2d else "3D")
	for i: int in 30:
		await tree.process_frame
	var scene: Node = EditorInterface.get_edited_scene_root()
	var feature: Node = _feature(scene, mode)
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(feature)
	await tree.process_frame
	plugin._button_2d.button_pressed = true
	for i: int in 30:
		await tree.process_frame
	var tool: RefCounted = plugin.tool
	var framing: Node3D = null
	if mode == "fox":
		# The editor centres the view on a selection with F: a box around the
		# paw's path (not saved, freed once the view is set).
		plugin._on_selection_changed()
		await _pick(plugin, mode)
		framing = _framing_box(tool.path().points)
		scene.add_child(framing)
		selection.clear()
		selection.add_node(framing)
		await tree.process_frame
	# The shell script sets the view (front view, framing) with keys first.
	var origin: Vector2 = _viewport_origin(is_2d)
	var rect: Rect2 = Rect2(origin, _viewport_size(is_2d))
	if is_scrub or is_sketch:
		plugin._dock.make_visible()
		for i: int in 10:
			await tree.process_frame
	if is_sketch:
		plugin._dock._on_technique_selected(1)
	DriverFiles.write_json(
		out_dir.path_join("ready.json"),
		{"x": rect.position.x, "y": rect.position.y, "w": rect.size.x, "h": rect.size.y}
	)
	var waited: float = 0.0
	while not FileAccess.file_exists(out_dir.path_join("view_set")) and waited < 120.0:
		await tree.create_timer(0.2).timeout
		waited += 0.2
	for i: int in 10:
		await tree.process_frame
	var imported_message: String = ""
	if framing != null:
		framing.free()
	if is_asset:
		selection.clear()
		selection.add_node(feature)
		await tree.process_frame
		plugin._on_selection_changed()
		await _pick(plugin, mode)
		if mode == "fox":
			await _pick_bone_by_hand(plugin, out_dir)
		imported_message = tool.message
		if tool.needs_own_resource():
			# The dock's button: save the imported clip to its own file.
			plugin._dock._on_make_own_pressed()
		for i: int in 10:
			await tree.process_frame
	var animation: Animation = tool.get_animation()
	var before: PackedFloat64Array = DriverFiles.first_track_times(animation)
	var to_screen: Callable = plugin._to_screen_2d if is_2d else plugin._to_screen_3d
	if not is_2d:
		plugin._camera = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	var plan: Array = []
	# The source time each point of the plan shows.
	var sources: PackedFloat64Array = PackedFloat64Array()
	var start: Vector2 = to_screen.call(tool.path().points[0])
	var timeline: Control = plugin._dock.timeline
	var bar: Vector2 = timeline.bar_ends()
	var bar_origin: Vector2 = (
		Vector2(DisplayServer.window_get_position()) + timeline.get_global_rect().position
	)
	for i: int in 221:
		var p: float = i / 100.0
		# The ball's target timing, stretched over whatever clip is timed.
		var source: float = (
			TargetTiming.source_at(p, TARGET_KEYS, SOURCE_KEYS) * animation.length / SOURCE_KEYS[-1]
		)
		var s: Vector2 = to_screen.call(TargetTiming.world_at(tool.path(), source))
		if is_scrub:
			var u: float = source / animation.length
			s = bar_origin + Vector2(lerpf(bar.x, bar.y, u), timeline.size.y / 2.0) - origin
		elif is_sketch:
			# Drawn beside the path, 70 % of its size, as animators often do.
			s = start + (s - start) * 0.7 + Vector2(60, 120)
		s += origin
		plan.append([roundi(s.x), roundi(s.y)])
		sources.append(source)
	var camera: Camera3D = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	var debug: Dictionary = {
		"origin": [origin.x, origin.y],
		"camera": str(camera.global_transform) if camera != null else "",
		"projection": camera.projection if camera != null else -1,
		"size": camera.size if camera != null else 0.0,
		"viewport": str(EditorInterface.get_editor_viewport_3d(0).size),
		"feature": str(feature.get("global_position")),
	}
	DriverFiles.write_json(
		out_dir.path_join("plan.json"),
		{"points": plan, "sources": sources, "keys_before": before, "debug": debug}
	)
	var probe: RefCounted = LagProbe.install(plugin, origin) if mode == "lag" else null
	plugin.update_overlays()
	var matched_message: String = ""
	# The shell performs the plan once per pause; each retime is undone
	# before the next one, so every performance times the same keys.
	var performances: int = (
		OS.get_environment("DRAGIMATION_WINDOWED_PAUSES").split(" ", false).size()
	)
	var targets: PackedFloat64Array = PackedFloat64Array()
	for k: float in before:
		targets.append(_target_playback(k, animation.length))
	var result: Dictionary = {}
	for n: int in range(1, maxi(1, performances) + 1):
		var arrivals: Array = []
		# Where the clip's playhead is (every technique reads it alike).
		var shown_at_start: float = tool.techniques.drag.shown_time()
		# The acted map as the performance gave it, for a take that misses to
		# show where it parted from the pointer (thinned to about 80 tuples).
		var acted: Array = []
		var keep_map: Callable = func(map: DragimationTimeMap) -> void:
			var source: PackedFloat64Array = map.get_source()
			var playback: PackedFloat64Array = map.get_playback()
			var every: int = maxi(1, source.size() / 80)
			for i: int in mini(8, source.size()):
				acted.append([source[i], playback[i]])
			for i: int in range(8, source.size(), every):
				acted.append([source[i], playback[i]])
			acted.append([source[-1], playback[-1]])
		for controller: Variant in [
			tool.techniques.drag, tool.techniques.scrub, tool.techniques.sketch
		]:
			(controller.finished as Signal).connect(keep_map)
		tool.clock = func() -> float:
			var t: float = Time.get_ticks_usec() / 1e6
			arrivals.append([t, Engine.get_process_frames(), Time.get_unix_time_from_system()])
			return t
		while DriverFiles.first_track_times(animation) == before and waited < 120.0:
			await tree.create_timer(0.2).timeout
			waited += 0.2
			if is_sketch and tool.techniques.sketch.has_stroke():
				matched_message = tool.message
		result = {
			"keys_before": before,
			"target_keys": targets,
			"keys_after": DriverFiles.first_track_times(animation),
			"message": tool.message,
			"matched_message": matched_message,
			"imported_message": imported_message,
			"animation": str(tool.animation_name),
			"bone": tool.bone,
			"bone_name":
			(
				(feature as Skeleton3D).get_bone_name(tool.bone)
				if feature is Skeleton3D and tool.bone >= 0
				else ""
			),
			"arrivals": arrivals,
			"acted": acted,
			"shown_at_start": shown_at_start,
		}
		for controller: Variant in [
			tool.techniques.drag, tool.techniques.scrub, tool.techniques.sketch
		]:
			(controller.finished as Signal).disconnect(keep_map)
		DriverFiles.write_json(out_dir.path_join("result_%d.json" % n), result)
		if n < performances:
			await _undo_retime(plugin, animation, before)
			DriverFiles.write_json(out_dir.path_join("ready_%d" % (n + 1)), {})
	tool.clock = func() -> float: return Time.get_ticks_usec() / 1e6
	var graph_step: Dictionary = {}
	if mode == "graph":
		graph_step = await _drag_a_beat(plugin, out_dir, animation)
		graph_step.tracks = await _check_a_track(plugin, out_dir, animation)
	result.graph = graph_step
	result.keys_after = DriverFiles.first_track_times(animation)
	result.erase("arrivals")
	result.erase("acted")
	if probe != null:
		probe.write(out_dir.path_join("lag.json"))
	DriverFiles.write_json(out_dir.path_join("result.json"), result)
	while not FileAccess.file_exists(out_dir.path_join("done")) and waited < 240.0:
		await tree.create_timer(0.2).timeout
		waited += 0.2
	settings.restore()
	tree.quit(0)


# Undoes the last retime as the editor's Undo does, and waits until the keys
# are back at before.
func _undo_retime(plugin: EditorPlugin, animation: Animation, before: PackedFloat64Array) -> void:
	var manager: EditorUndoRedoManager = plugin.get_undo_redo()
	var history: UndoRedo = manager.get_history_undo_redo(
		manager.get_object_history_id(plugin.tool.player)
	)
	history.undo()
	for i: int in 30:
		await plugin.get_tree().process_frame
		if DriverFiles.first_track_times(animation) == before:
			break


# The playback time the plan shows source time source at: the inverse of
# the target timing, stretched over a clip of length.
func _target_playback(source: float, length: float) -> float:
	var s: float = source / length * SOURCE_KEYS[-1]
	for i: int in range(1, SOURCE_KEYS.size()):
		if s <= SOURCE_KEYS[i]:
			var u: float = (s - SOURCE_KEYS[i - 1]) / (SOURCE_KEYS[i] - SOURCE_KEYS[i - 1])
			return lerpf(TARGET_KEYS[i - 1], TARGET_KEYS[i], u)
	return TARGET_KEYS[-1] + (s - SOURCE_KEYS[-1])


# Shows the dock's timing graph after the drag, writes where beat 2 is on
# screen and where to drag it (halfway to beat 1), and the dock's rectangle
# for the screenshot; waits for the shell's drag; returns what it did.
func _drag_a_beat(plugin: EditorPlugin, out_dir: String, animation: Animation) -> Dictionary:
	var tree: SceneTree = plugin.get_tree()
	var dock: Control = plugin._dock
	dock.make_visible()
	var graph: Control = dock.timing.graph
	for i: int in 10:
		await tree.process_frame
	(dock.get_child(0) as ScrollContainer).ensure_control_visible(dock.timing)
	for i: int in 20:
		await tree.process_frame
	var beats: DragimationOutcome = BeatEdits.beats(animation)
	var beat: int = 2
	var to: float = (beats.value.playback[beat - 1] + beats.value.playback[beat]) / 2.0
	var window: Vector2 = Vector2(DisplayServer.window_get_position())
	var at: Vector2 = window + graph.get_global_rect().position
	var from: Vector2 = at + graph.to_screen(beats.value.playback[beat], beats.value.source[beat])
	var target: Vector2 = at + graph.to_screen(to, beats.value.source[beat])
	target = Vector2(roundf(target.x), roundf(target.y))
	var rect: Rect2 = dock.get_global_rect()
	var keys: PackedFloat64Array = DriverFiles.first_track_times(animation)
	(
		DriverFiles
		. write_json(
			out_dir.path_join("graph.json"),
			{
				"from": [roundi(from.x), roundi(from.y)],
				"to": [target.x, target.y],
				"dock":
				[rect.position.x + window.x, rect.position.y + window.y, rect.size.x, rect.size.y],
				"beats": beats.value.source.size(),
			}
		)
	)
	var waited: float = 0.0
	while not FileAccess.file_exists(out_dir.path_join("graph_dragged")) and waited < 60.0:
		await tree.create_timer(0.2).timeout
		waited += 0.2
	for i: int in 10:
		await tree.process_frame
	var manager: EditorUndoRedoManager = plugin.get_undo_redo()
	var history: UndoRedo = manager.get_history_undo_redo(
		manager.get_object_history_id(plugin.tool.player)
	)
	var record: DragimationTiming = DragimationTiming.read(animation).value
	var techniques: PackedStringArray = PackedStringArray()
	for entry: RefCounted in record.passes:
		techniques.append(entry.technique)
	return {
		"keys_retimed": keys,
		"keys_edited": DriverFiles.first_track_times(animation),
		"beat": beat,
		"moved_to": graph.playback_at_x(target.x - at.x),
		"action": history.get_current_action_name(),
		"passes": techniques,
		"beats": graph.beat_count(),
		"message": plugin.tool.message,
	}


# Shows Time: Checked tracks (the Editor Setting is put back after), writes
# where the Post track's row is on screen and the dock's rectangle, waits
# for the shell's click; returns the list the clip remembers and the undo
# step's name.
func _check_a_track(plugin: EditorPlugin, out_dir: String, animation: Animation) -> Dictionary:
	var tree: SceneTree = plugin.get_tree()
	var dock: Control = plugin._dock
	var panel: Control = dock.timing
	var saved: Variant = Settings.value("time_tracks")
	panel.options.scope.select(Settings.TimeTracks.CHECKED)
	panel.options.scope.item_selected.emit(Settings.TimeTracks.CHECKED)
	for i: int in 10:
		await tree.process_frame
	(dock.get_child(0) as ScrollContainer).ensure_control_visible(panel.tracks)
	for i: int in 20:
		await tree.process_frame
	var list: Tree = panel.tracks.tree
	var row: Rect2 = list.get_item_area_rect(TrackListProbe.item_for(panel.tracks, "Post"), 0)
	var window: Vector2 = Vector2(DisplayServer.window_get_position())
	var at: Vector2 = window + list.get_global_rect().position + row.get_center()
	var rect: Rect2 = dock.get_global_rect()
	(
		DriverFiles
		. write_json(
			out_dir.path_join("tracks.json"),
			{
				"post": [roundi(at.x), roundi(at.y)],
				"dock":
				[rect.position.x + window.x, rect.position.y + window.y, rect.size.x, rect.size.y],
			}
		)
	)
	var waited: float = 0.0
	while not FileAccess.file_exists(out_dir.path_join("tracks_clicked")) and waited < 60.0:
		await tree.create_timer(0.2).timeout
		waited += 0.2
	for i: int in 10:
		await tree.process_frame
	var manager: EditorUndoRedoManager = plugin.get_undo_redo()
	var history: UndoRedo = manager.get_history_undo_redo(
		manager.get_object_history_id(plugin.tool.player)
	)
	var kept: Variant = animation.get_meta(TrackScope.CHECKED_META, {})
	var paths: Array = (kept as Dictionary).keys() if kept is Dictionary else []
	paths.sort()
	var out: Dictionary = {
		"checked": paths,
		"action": history.get_current_action_name(),
	}
	Settings.set_value("time_tracks", saved)
	return out


func _feature(scene: Node, mode: String) -> Node:
	match mode:
		"coin":
			return scene.get_node("Sprite2D")
		"fox":
			return scene.find_children("*", "Skeleton3D", true, false)[0]
		"2d", "lag":
			return scene.get_node("Coin")
	return scene.get_node("Ball")


func _framing_box(points: PackedVector3Array) -> Node3D:
	var box: AABB = AABB(points[0], Vector3.ZERO)
	for p: Vector3 in points:
		box = box.expand(p)
	var shape: BoxMesh = BoxMesh.new()
	shape.size = box.size.max(Vector3.ONE * 0.05) * 1.3
	var node: MeshInstance3D = MeshInstance3D.new()
	node.name = "FramingBox"
	node.mesh = shape
	node.position = box.get_center()
	return node


# Picks the clip, and for the Fox a front paw, through the dock as a user
# would: the options the dock lists.
func _pick(plugin: EditorPlugin, mode: String) -> void:
	var dock: Node = plugin._dock
	var wanted: String = "picked" if mode == "coin" else "Walk"
	for i: int in dock._animations.item_count:
		if dock._animations.get_item_text(i) == wanted:
			dock._animations.select(i)
			dock._on_animation_selected(i)
	if mode == "fox":
		for i: int in dock._bones.item_count:
			if dock._bones.get_item_text(i) == "b_RightHand_08":
				dock._bones.select(i)
				dock._on_bone_selected(i)
	await plugin.get_tree().process_frame


# The shell script picks the paw in the dock's Bone list with the pointer
# and keys: this puts the list at its first bone and says where it is.
func _pick_bone_by_hand(plugin: EditorPlugin, out_dir: String) -> void:
	var dock: Node = plugin._dock
	dock.make_visible()
	dock._bones.select(0)
	dock._on_bone_selected(0)
	for i: int in 10:
		await plugin.get_tree().process_frame
	var wanted: int = -1
	for i: int in dock._bones.item_count:
		if dock._bones.get_item_text(i) == "b_RightHand_08":
			wanted = i
	var at: Vector2 = (
		Vector2(DisplayServer.window_get_position()) + dock._bones.get_global_rect().get_center()
	)
	DriverFiles.write_json(
		out_dir.path_join("bone_picker.json"), {"x": at.x, "y": at.y, "down": wanted}
	)
	var waited: float = 0.0
	while not FileAccess.file_exists(out_dir.path_join("bone_picked")) and waited < 60.0:
		await plugin.get_tree().create_timer(0.2).timeout
		waited += 0.2
	for i: int in 10:
		await plugin.get_tree().process_frame


func _viewport_origin(is_2d: bool) -> Vector2:
	var viewport: SubViewport = (
		EditorInterface.get_editor_viewport_2d()
		if is_2d
		else EditorInterface.get_editor_viewport_3d(0)
	)
	var container: Control = viewport.get_parent() as Control
	var window: Vector2 = Vector2(DisplayServer.window_get_position())
	return window + container.get_global_rect().position


func _viewport_size(is_2d: bool) -> Vector2:
	var viewport: SubViewport = (
		EditorInterface.get_editor_viewport_2d()
		if is_2d
		else EditorInterface.get_editor_viewport_3d(0)
	)
	return (viewport.get_parent() as Control).get_global_rect().size
