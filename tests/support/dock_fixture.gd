@tool
extends RefCounted
## What the dock's tests stand on in the real (headless) editor: the plugin,
## its tool and the dock's timing panel, ball_3d.tscn opened afresh with its
## Ball selected, the settings a test changes remembered, and after the test
## every edit since undone and the settings put back. The reloaded scene
## shares the cached clip, so close() leaves the clip as the scene has it.

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const Fixtures := preload("res://tests/support/fixtures.gd")
## The scene every dock test opens: a ball with five keys, a post with two.
const SCENE: String = "res://tests/editor/scenes/ball_3d.tscn"

## The running Dragimation plugin, its tool and the dock's timing panel.
var plugin: EditorPlugin
var tool: RefCounted
var panel: VBoxContainer
## The edited scene's root once open() returns.
var scene: Node

var _saved: Dictionary = {}
var _start_version: int = 0


## Remembers the settings named, for close() to put back; at_defaults sets
## them to their defaults too, so that the test starts from them.
func keep_settings(names: PackedStringArray, at_defaults: bool = true) -> void:
	for name: String in names:
		_saved[name] = Settings.value(name)
		if at_defaults:
			Settings.set_value(name, Settings.DEFINITIONS[name][0])


## Opens SCENE afresh (awaited: it takes frames of tree), turns the tool on
## first when tool_on, and selects the Ball.
func open(tree: SceneTree, tool_on: bool) -> void:
	plugin = Engine.get_meta(&"dragimation_plugin")
	tool = plugin.tool
	panel = plugin._dock.timing
	EditorInterface.open_scene_from_path(SCENE)
	EditorInterface.reload_scene_from_path(SCENE)
	for i: int in 3:
		await tree.process_frame
	scene = EditorInterface.get_edited_scene_root()
	if tool_on:
		plugin._on_toggled(true)
	var selection: EditorSelection = EditorInterface.get_selection()
	selection.clear()
	selection.add_node(scene.get_node("Ball"))
	await tree.process_frame
	plugin._on_selection_changed()
	_start_version = history().get_version()


## Undoes every edit since open(), drops the clip's checked list of tracks
## when forget_checked (a test that checked tracks), turns the tool off and
## puts the kept settings back.
func close(forget_checked: bool) -> void:
	while history().get_version() > _start_version and history().undo():
		pass
	if forget_checked:
		var animation: Animation = tool.get_animation()
		if animation != null and animation.has_meta(TrackScope.CHECKED_META):
			animation.remove_meta(TrackScope.CHECKED_META)
	plugin._on_toggled(false)
	for name: String in _saved:
		Settings.set_value(name, _saved[name])


## The undo history the tool's edits of the clip go to.
func history() -> UndoRedo:
	var manager: EditorUndoRedoManager = plugin.get_undo_redo()
	return manager.get_history_undo_redo(manager.get_object_history_id(tool.player))


## Commits the time map through source and playback as controller's
## performance would (the drag's when null); the commit's error.
func perform(source: Array, playback: Array, controller: RefCounted = null) -> Error:
	var by: RefCounted = controller if controller != null else tool.techniques.drag
	var technique: String = "drag"
	if by == tool.techniques.scrub:
		technique = "scrub"
	elif by == tool.techniques.sketch:
		technique = "sketch"
	var map: DragimationTimeMap = Fixtures.time_map(source, playback)
	return tool.service.commit(tool.player, tool.animation_name, map, by, technique)
