@tool
extends RefCounted
## Editor benchmark, run by `tools/dev bench` inside a headless editor, on a
## path of about 10k samples: the frame that handles the press (with what
## the press needs made ready between presses, as the plugin does, and
## without), one drag event of the Dragimation tool (projection, seeking the
## scene, the overlay redraw): from the event's arrival to the scene shown at
## its source time (the input figure) and the draw. Then what the release
## adds with the new timing: the same drag replayed through a
## DragimationDragPerformance (events timed, the whole drag fitted to the
## path, the map built). Writes build/bench/editor_results.json and quits the
## editor.

const DURATION: float = 10000.0 / DragimationPathSampler.DEFAULT_RATE
const EVENTS: int = 300


## Runs the benchmark with the plugin under test.
func run(plugin: EditorPlugin) -> void:
	var tree: SceneTree = plugin.get_tree()
	for i: int in 10:
		await tree.process_frame
	var scene: Node3D = _scene()
	EditorInterface.get_base_control().add_child(scene)
	var ball: Node3D = scene.get_node("Ball")
	var camera: Camera3D = EditorInterface.get_editor_viewport_3d(0).get_camera_3d()
	# The plugin's own view and mapping, as in the editor; its frames would
	# prepare the next press meanwhile, which the benchmark does itself.
	plugin._camera = camera
	plugin.set_process(false)
	var to_screen: Callable = plugin._to_screen_3d
	var view_key: Array = plugin._view_key_3d()
	var tool: RefCounted = plugin.tool
	var now: Array[float] = [0.0]
	tool.clock = func() -> float: return now[0]
	tool.burst = func() -> int: return -1
	tool.enabled = true
	tool.select(scene, ball)
	var t0: int = Time.get_ticks_usec()
	var samples: int = tool.path().points.size()
	var sample_ms: float = (Time.get_ticks_usec() - t0) / 1000.0
	var overlay: Control = Control.new()
	overlay.set_anchors_preset(Control.PRESET_FULL_RECT)
	EditorInterface.get_base_control().add_child(overlay)
	var draw_us: Array[int] = [0]
	overlay.draw.connect(
		func() -> void:
			var d0: int = Time.get_ticks_usec()
			tool.draw(overlay, to_screen, view_key)
			draw_us[0] += Time.get_ticks_usec() - d0
	)
	# The first draw of the path on this view makes and records it.
	overlay.queue_redraw()
	await tree.process_frame
	var first_draw_ms: float = draw_us[0] / 1000.0
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = camera.unproject_position(ball.global_position)
	# A press with nothing made ready (what every press cost before the tool
	# prepared them): it sets the performance up itself.
	var cold: Dictionary = await _press_frame(tool, press, overlay, to_screen, view_key, draw_us)
	tool.cancel()
	await tree.process_frame
	# Between presses the plugin prepares at every frame; the view settles.
	t0 = Time.get_ticks_usec()
	tool.prepare_press(to_screen, view_key)
	tool.prepare_press(to_screen, view_key)
	var prepare_ms: float = (Time.get_ticks_usec() - t0) / 1000.0
	t0 = Time.get_ticks_usec()
	tool.prepare_press(to_screen, view_key)
	var prepared_again_ms: float = (Time.get_ticks_usec() - t0) / 1000.0
	await tree.process_frame
	var warm: Dictionary = await _press_frame(tool, press, overlay, to_screen, view_key, draw_us)
	var started: bool = warm.started
	var input_us: int = 0
	var draw_start: int = draw_us[0]
	var totals: PackedFloat64Array = PackedFloat64Array()
	var data: Dictionary = tool.path()
	var cursors: PackedVector2Array = PackedVector2Array()
	for e: int in EVENTS:
		var index: int = mini(samples - 1, (e + 1) * 4)
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = camera.unproject_position(data.points[index])
		cursors.append(motion.position)
		now[0] += 1.0 / 60.0
		var before_draw: int = draw_us[0]
		var i0: int = Time.get_ticks_usec()
		tool.gui_input(motion, to_screen, view_key)
		var spent: int = Time.get_ticks_usec() - i0
		input_us += spent
		# As the plugin does: a redraw only when the overlay changed.
		if tool.redraw_needed(view_key):
			overlay.queue_redraw()
		await tree.process_frame
		totals.append((spent + draw_us[0] - before_draw) / 1000.0)
	tool.cancel()
	tool.enabled = false
	var release: Dictionary = _release_cost(data, to_screen, press.position, cursors)
	var sorted: PackedFloat64Array = totals.duplicate()
	sorted.sort()
	var drawn_us: int = draw_us[0] - draw_start
	var result: Dictionary = {
		"editor_drag_event":
		{
			"samples": samples,
			"drag_started": started,
			"message": tool.message,
			"path_sampling_ms": sample_ms,
			"first_draw_ms": first_draw_ms,
			"input_ms_per_event": input_us / 1000.0 / EVENTS,
			"draw_ms_per_event": drawn_us / 1000.0 / EVENTS,
			"total_ms_per_event": (input_us + drawn_us) / 1000.0 / EVENTS,
			"median_total_ms": sorted[sorted.size() / 2],
			"p99_total_ms": sorted[int(sorted.size() * 0.99)],
			"worst_total_ms": sorted[sorted.size() - 1],
			"slowest_events": _slowest(totals, 5),
			"event_to_scene_ms": input_us / 1000.0 / EVENTS,
		},
		"editor_press":
		{
			"samples": samples,
			"unprepared_press_frame_ms": cold.frame_ms,
			"unprepared_press_input_ms": cold.input_ms,
			"prepare_ms": prepare_ms,
			"prepare_unchanged_ms": prepared_again_ms,
			"press_frame_ms": warm.frame_ms,
			"press_input_ms": warm.input_ms,
			"press_redrew": warm.redrew,
		},
		"editor_drag_release": release,
	}
	overlay.queue_free()
	scene.queue_free()
	plugin.set_process(true)
	var file: FileAccess = FileAccess.open(
		"res://build/bench/editor_results.json", FileAccess.WRITE
	)
	file.store_string(JSON.stringify(result, "  ", true))
	file.close()
	print(JSON.stringify(result))
	tree.quit(0)


# The indices of the count slowest events, slowest first, with their ms.
func _slowest(totals: PackedFloat64Array, count: int) -> Array:
	var order: Array = range(totals.size())
	order.sort_custom(func(a: int, b: int) -> bool: return totals[a] > totals[b])
	var out: Array = []
	for i: int in mini(count, order.size()):
		out.append([order[i], totals[order[i]]])
	return out


# The editor frame that handles press: the tool's handling of it, and the
# overlay's redraw when the tool asks for one (as the plugin does).
func _press_frame(
	tool: RefCounted,
	press: InputEventMouseButton,
	overlay: Control,
	to_screen: Callable,
	view_key: Array,
	draw_us: Array[int]
) -> Dictionary:
	var before_draw: int = draw_us[0]
	var t0: int = Time.get_ticks_usec()
	var started: bool = tool.gui_input(press, to_screen, view_key)
	var input_us: int = Time.get_ticks_usec() - t0
	var redrew: bool = tool.redraw_needed(view_key)
	if redrew:
		overlay.queue_redraw()
	await overlay.get_tree().process_frame
	return {
		"started": started,
		"input_ms": input_us / 1000.0,
		"frame_ms": (input_us + draw_us[0] - before_draw) / 1000.0,
		"redrew": redrew,
	}


# The release's share with the new timing: the drag's events replayed
# through a performance (projection per event, then finish: event times, the
# fit, the map), in ms.
func _release_cost(
	data: Dictionary, to_screen: Callable, press: Vector2, cursors: PackedVector2Array
) -> Dictionary:
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in data.points:
		screen.append(to_screen.call(p))
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	if not drag.setup(data.times, screen) or not drag.begin(press, 0.0, 0.0):
		return {"error": drag.failure().message}
	var t0: int = Time.get_ticks_usec()
	for e: int in cursors.size():
		drag.motion(cursors[e], (e + 1) / 60.0)
	var motion_us: int = Time.get_ticks_usec() - t0
	t0 = Time.get_ticks_usec()
	var map: DragimationTimeMap = drag.finish(0.0, DURATION)
	var finish_us: int = Time.get_ticks_usec() - t0
	return {
		"events": cursors.size(),
		"motion_ms_per_event": motion_us / 1000.0 / maxi(cursors.size(), 1),
		"finish_ms": finish_us / 1000.0,
		"map_ok": map != null,
	}


# A ball bouncing along x for DURATION seconds, a key every half second.
func _scene() -> Node3D:
	var root: Node3D = Node3D.new()
	root.name = "BenchStage"
	var ball: Node3D = Node3D.new()
	ball.name = "Ball"
	ball.position = Vector3(-3.0, 0.0, 0.0)
	root.add_child(ball)
	var player: AnimationPlayer = AnimationPlayer.new()
	player.name = "Player"
	root.add_child(player)
	var animation: Animation = Animation.new()
	animation.length = DURATION
	var track: int = animation.add_track(Animation.TYPE_POSITION_3D)
	animation.track_set_path(track, "Ball")
	var keys: int = int(DURATION * 2.0)
	for k: int in keys + 1:
		var x: float = -3.0 + 6.0 * k / keys
		animation.position_track_insert_key(
			track, k * 0.5, Vector3(x, 1.5 if k % 2 == 1 else 0.0, 0.0)
		)
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"long_bounce", animation)
	player.add_animation_library(&"", library)
	return root
