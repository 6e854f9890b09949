@tool
extends RefCounted
## Editor benchmark, run by `tools/dev bench` inside a headless editor: one
## drag event of the Dragimation tool (projection, seeking the scene, the
## overlay redraw) on a path of about 10k samples: from the event's arrival
## to the scene shown at its source time (the input figure). Then what the
## release adds with the new timing: the same drag replayed through a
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
	var to_screen: Callable = func(p: Vector3) -> Vector2: return camera.unproject_position(p)
	var view_key: Array = [
		camera.get_camera_transform(), camera.get_viewport().get_visible_rect().size
	]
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
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = camera.unproject_position(ball.global_position)
	var started: bool = tool.gui_input(press, to_screen, view_key)
	var input_us: int = 0
	var worst_us: int = 0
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
		overlay.queue_redraw()
		await tree.process_frame
		worst_us = maxi(worst_us, spent + draw_us[0] - before_draw)
	tool.cancel()
	tool.enabled = false
	var release: Dictionary = _release_cost(data, to_screen, press.position, cursors)
	var result: Dictionary = {
		"editor_drag_event":
		{
			"samples": samples,
			"drag_started": started,
			"message": tool.message,
			"path_sampling_ms": sample_ms,
			"input_ms_per_event": input_us / 1000.0 / EVENTS,
			"draw_ms_per_event": draw_us[0] / 1000.0 / EVENTS,
			"total_ms_per_event": (input_us + draw_us[0]) / 1000.0 / EVENTS,
			"worst_total_ms": worst_us / 1000.0,
			"event_to_scene_ms": input_us / 1000.0 / EVENTS,
		},
		"editor_drag_release": release,
	}
	overlay.queue_free()
	scene.queue_free()
	var file: FileAccess = FileAccess.open(
		"res://build/bench/editor_results.json", FileAccess.WRITE
	)
	file.store_string(JSON.stringify(result, "  ", true))
	file.close()
	print(JSON.stringify(result))
	tree.quit(0)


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
