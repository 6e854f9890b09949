@tool
extends RefCounted
## Test-only (tests/windowed/overlay_lag.sh): times the Dragimation plugin
## apart from the renderer in the real, windowed 2D editor. install() gives
## the running plugin timed_plugin.gd (its members carried over), whose 2D
## input and draw callbacks and _process report each call here; the probe
## notes when each editor frame began (the tree's process_frame) and when
## the renderer was done with it (RenderingServer.frame_post_draw). write()
## saves it all as JSON, ticks in microseconds, with the wall clock's offset
## so that the pointer's log (xtest_pointer.py, wall seconds) can be laid
## beside it.

const TIMED_PLUGIN: String = "res://tests/windowed/timed_plugin.gd"

## Per frame id: [began, post_draw] in ticks (-1 until seen).
var frames: Dictionary = {}
## Each event the 2D input callback got: [frame, kind, x, y, began, ended];
## kind "motion", "press", "release" or "other"; x, y on the screen.
var events: Array = []
## Each call of the draw callback: [frame, began, ended, source time shown].
var draws: Array = []
## Each call of _process: [frame, began, ended].
var processes: Array = []

var _origin: Vector2
var _plugin: EditorPlugin
var _offset: float = 0.0


## Times plugin from now on; origin: the 2D viewport's top left on the screen.
static func install(plugin: EditorPlugin, origin: Vector2) -> RefCounted:
	var state: Dictionary = {}
	for property: Dictionary in plugin.get_property_list():
		if property.usage & PROPERTY_USAGE_SCRIPT_VARIABLE:
			state[property.name] = plugin.get(property.name)
	plugin.set_script(load(TIMED_PLUGIN))
	for name: String in state:
		plugin.set(name, state[name])
	var probe: RefCounted = load("res://tests/windowed/lag_probe.gd").new()
	probe._origin = origin
	probe._plugin = plugin
	probe._offset = Time.get_unix_time_from_system() - Time.get_ticks_usec() / 1e6
	plugin.probe = probe
	plugin.set_process(true)
	plugin.get_tree().process_frame.connect(probe._on_frame)
	RenderingServer.frame_post_draw.connect(probe._on_post_draw)
	return probe


## The plugin's 2D input callback handled event between began and ended.
func handled(event: InputEvent, began: int, ended: int) -> void:
	var kind: String = "other"
	var at: Vector2 = Vector2(-1, -1)
	if event is InputEventMouseMotion:
		kind = "motion"
	elif event is InputEventMouseButton and event.button_index == MOUSE_BUTTON_LEFT:
		kind = "press" if event.pressed else "release"
	if event is InputEventMouse:
		at = _origin + (event as InputEventMouse).position
	events.append([Engine.get_process_frames(), kind, at.x, at.y, began, ended])


## The plugin's 2D draw callback ran between began and ended.
func drawn(began: int, ended: int) -> void:
	draws.append([Engine.get_process_frames(), began, ended, _plugin.tool.current_time()])


## The plugin's _process ran between began and ended.
func processed(began: int, ended: int) -> void:
	processes.append([Engine.get_process_frames(), began, ended])


## Stops timing and writes what was logged to path.
func write(path: String) -> void:
	var tree: SceneTree = _plugin.get_tree()
	if tree.process_frame.is_connected(_on_frame):
		tree.process_frame.disconnect(_on_frame)
	if RenderingServer.frame_post_draw.is_connected(_on_post_draw):
		RenderingServer.frame_post_draw.disconnect(_on_post_draw)
	_plugin.probe = null
	var ids: Array = frames.keys()
	ids.sort()
	var rows: Array = []
	for id: int in ids:
		rows.append([id, frames[id][0], frames[id][1]])
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	(
		file
		. store_string(
			(
				JSON
				. stringify(
					{
						"wall_minus_ticks": _offset,
						"frames": rows,
						"events": events,
						"draws": draws,
						"processes": processes,
					}
				)
			)
		)
	)
	file.close()


func _on_frame() -> void:
	_frame(Engine.get_process_frames())[0] = Time.get_ticks_usec()


func _on_post_draw() -> void:
	_frame(Engine.get_process_frames())[1] = Time.get_ticks_usec()


func _frame(id: int) -> Array:
	if not frames.has(id):
		frames[id] = [-1, -1]
	return frames[id]
