@tool
extends "res://tests/runner/test_case.gd"
## The dock's checked list of tracks (Time: Checked tracks) in the real
## (headless) editor: the clip's tracks with the feature's checked the first
## time, the list remembered in the clip as one undo step, every retime, beat
## edit and reset over it, the tracks out of it kept key for key, an empty
## list refused, a path the clip no longer has dropped and said.

const Fixtures := preload("res://tests/support/fixtures.gd")
const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")
const Probe := preload("res://tests/editor/dock/track_list_probe.gd")
const DockFixture := preload("res://tests/support/dock_fixture.gd")
## The ball's keys: 0, 0.5, 1, 1.5, 2 (track 0); the post's: 0, 2 (track 1).
const BALL: int = 0
const POST: int = 1

var _fixture: DockFixture
var _tool: RefCounted
var _panel: VBoxContainer
var _list: VBoxContainer


# Every test starts on Checked tracks, picked as the animator picks it.
func before_each() -> void:
	_fixture = DockFixture.new()
	_fixture.keep_settings(["time_tracks"], false)
	await _fixture.open(get_tree(), true)
	_tool = _fixture.tool
	_panel = _fixture.panel
	_list = _panel.tracks
	_panel.options.scope.select(Settings.TimeTracks.CHECKED)
	_panel.options.scope.item_selected.emit(Settings.TimeTracks.CHECKED)


func after_each() -> void:
	_fixture.close(true)


func test_the_list_shows_the_tracks_with_the_features_checked_first() -> void:
	var animation: Animation = _tool.get_animation()
	assert_eq(Settings.value("time_tracks"), Settings.TimeTracks.CHECKED, "an Editor Setting")
	assert_true(_list.visible, "the list shows for Checked tracks")
	assert_false(animation.has_meta(TrackScope.CHECKED_META), "nothing remembered yet")
	assert_eq(Probe.group_for(_list, "Ball").get_child_count(), 1, "grouped by node")
	assert_true(Probe.item_for(_list, "Ball").is_checked(0), "the feature's track is checked")
	assert_false(Probe.item_for(_list, "Post").is_checked(0))
	assert_eq(Probe.checked_paths(_list), PackedStringArray(["Ball"]))
	assert_eq(
		Probe.item_for(_list, "Ball").get_text(1), "position_3d", "its kind, as inspect names it"
	)
	assert_eq(_panel.graph.beat_count(), 5, "the beats of the checked track")
	_panel.options.scope.select(Settings.TimeTracks.ALL)
	_panel.options.scope.item_selected.emit(Settings.TimeTracks.ALL)
	assert_false(_list.visible, "hidden for All tracks")


func test_a_change_is_remembered_in_the_clip_as_one_undo_step() -> void:
	var animation: Animation = _tool.get_animation()
	var version: int = _fixture.history().get_version()
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), _list_of(["Ball", "Post"]))
	Probe.toggle(_list, Probe.group_for(_list, "Ball"))
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), _list_of(["Post"]))
	_list.refresh()
	assert_false(Probe.item_for(_list, "Ball").is_checked(0), "shown as remembered")
	assert_true(Probe.item_for(_list, "Post").is_checked(0))
	# It travels with the clip: saved and loaded as the clip's metadata.
	var file: String = "user://dragimation_track_list_test.tres"
	assert_eq(ResourceSaver.save(animation, file), OK)
	var loaded: Animation = ResourceLoader.load(file, "", ResourceLoader.CACHE_MODE_IGNORE)
	assert_eq(loaded.get_meta(TrackScope.CHECKED_META), _list_of(["Post"]))
	DirAccess.remove_absolute(ProjectSettings.globalize_path(file))
	assert_true(_fixture.history().undo())
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), _list_of(["Ball", "Post"]))
	assert_true(Probe.item_for(_list, "Ball").is_checked(0), "undo shows the list again")
	assert_true(_fixture.history().undo())
	assert_false(animation.has_meta(TrackScope.CHECKED_META), "undo forgets the first choice")


func test_every_retime_times_only_the_checked_tracks() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	Probe.toggle(_list, Probe.item_for(_list, "Ball"))
	assert_eq(Probe.checked_paths(_list), PackedStringArray(["Post"]))
	var ball: Array = _track(animation, BALL)
	_panel.refresh()
	assert_eq(_panel.graph.beat_count(), 2, "the post's beats")
	for technique: RefCounted in [
		_tool.techniques.drag, _tool.techniques.scrub, _tool.techniques.sketch
	]:
		assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2], technique), OK, _tool.message)
		assert_eq(_track(animation, BALL), ball, "the ball keeps every key exactly")
		assert_almost_eq(animation.track_get_key_time(POST, 1), 2.2, 1e-6, "the post is timed")
		var record: DragimationTiming = DragimationTiming.read(animation).value
		assert_eq(record.passes[0].scope, PackedStringArray(["Post"]), "the scope is kept")
		assert_true(_fixture.history().undo())
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), OK, _tool.message)
	assert_eq(_tool.service.move_beat(_tool.player, _tool.animation_name, 1, 3.0).error, OK)
	assert_almost_eq(animation.track_get_key_time(POST, 1), 3.0, 1e-6, "a beat of the post")
	assert_eq(_track(animation, BALL), ball, "a beat edit keeps the ball too")
	assert_eq(_tool.service.reset_beat(_tool.player, _tool.animation_name, 1).error, OK)
	assert_eq(_track(animation, BALL), ball)
	assert_eq(_tool.service.reset_all(_tool.player, _tool.animation_name).message, "", "done")
	assert_eq(Fixtures.dump(animation), before, "Reset timing puts every key back exactly")


func test_an_empty_list_refuses_the_performance_and_changes_nothing() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 0.6, 2.0]), OK, _tool.message)
	var timed: Array = Fixtures.dump(animation)
	Probe.toggle(_list, Probe.item_for(_list, "Ball"))
	assert_eq(Probe.checked_paths(_list), PackedStringArray())
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), {})
	var version: int = _fixture.history().get_version()
	var timeline: Control = _fixture.plugin._dock.timeline
	timeline.size = Vector2(420, 44)
	var press: InputEventMouseButton = InputEventMouseButton.new()
	press.button_index = MOUSE_BUTTON_LEFT
	press.pressed = true
	press.position = Vector2(timeline.bar_ends().x, 20)
	timeline._gui_input(press)
	assert_false(_tool.techniques.scrub.is_performing(), "no scrub starts")
	assert_has(_tool.message, "No track of 'bounce' is checked", "said at the press, before acting")
	assert_eq(_fixture.perform([0.0, 2.0], [0.0, 3.0]), ERR_DOES_NOT_EXIST)
	assert_has(_tool.message, "No track of 'bounce' is checked")
	assert_eq(Fixtures.dump(animation), timed, "nothing changed")
	assert_eq(_fixture.history().get_version(), version, "no undo step")
	assert_ne(_tool.service.move_beat(_tool.player, _tool.animation_name, 1, 0.8).error, OK)
	assert_eq(Fixtures.dump(animation), timed, "a beat edit is refused too")
	assert_eq(_tool.service.reset_all(_tool.player, _tool.animation_name).message, "", "done")
	assert_eq(Fixtures.dump(animation), before, "Reset timing works whatever is checked")


func test_a_checked_path_the_clip_no_longer_has_is_dropped_and_said() -> void:
	var animation: Animation = _tool.get_animation()
	animation.set_meta(TrackScope.CHECKED_META, PackedStringArray(["Gone:position", "Post"]))
	_panel.refresh()
	assert_true(_list.note.visible)
	assert_has(_list.note.text, "Gone:position")
	assert_eq(Probe.checked_paths(_list), PackedStringArray(["Post"]), "the list shows what exists")
	var ball: Array = _track(animation, BALL)
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), OK, _tool.message)
	assert_has(_tool.message, "Gone:position", "the retime says so")
	assert_has(_tool.message, "left out")
	assert_eq(_track(animation, BALL), ball, "the ball keeps every key")
	assert_almost_eq(animation.track_get_key_time(POST, 1), 2.2, 1e-6)
	Probe.toggle(_list, Probe.item_for(_list, "Ball"))
	assert_eq(
		animation.get_meta(TrackScope.CHECKED_META),
		_list_of(["Ball", "Post"]),
		"the next change forgets it"
	)


func test_a_list_that_cannot_be_read_is_said_and_refused_until_checked_again() -> void:
	var animation: Animation = _tool.get_animation()
	var before: Array = Fixtures.dump(animation)
	animation.set_meta(TrackScope.CHECKED_META, ["Post"])
	_panel.refresh()
	assert_true(_list.note.visible)
	assert_has(_list.note.text, "not a list of tracks")
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), ERR_INVALID_DATA)
	assert_has(_tool.message, "check the tracks to time again")
	assert_eq(Fixtures.dump(animation), before, "nothing changed")
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), _list_of(["Post"]))
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), OK, _tool.message)


func test_a_clip_that_cannot_be_retimed_keeps_no_list() -> void:
	var library: AnimationLibrary = _tool.player.get_animation_library(&"")
	var packed: Animation = _tool.get_animation().duplicate(true)
	packed.compress()
	assert_eq(library.add_animation(&"packed", packed), OK)
	_tool.set_animation(&"packed")
	_panel.refresh()
	var version: int = _fixture.history().get_version()
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	for i: int in 2:
		await get_tree().process_frame
	assert_false(packed.has_meta(TrackScope.CHECKED_META), "nothing remembered")
	assert_eq(_fixture.history().get_version(), version, "no undo step")
	assert_false(Probe.item_for(_list, "Post").is_checked(0), "the box goes back")
	assert_true(_list.note.visible)
	assert_has(_list.note.text, "compressed")
	_tool.set_animation(&"bounce")
	library.remove_animation(&"packed")


func test_the_list_is_remembered_per_animation() -> void:
	var library: AnimationLibrary = _tool.player.get_animation_library(&"")
	var other: Animation = _tool.get_animation().duplicate(true)
	if other.has_meta(TrackScope.CHECKED_META):
		other.remove_meta(TrackScope.CHECKED_META)
	assert_eq(library.add_animation(&"other", other), OK)
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	_tool.set_animation(&"other")
	_panel.refresh()
	assert_eq(
		Probe.checked_paths(_list), PackedStringArray(["Ball"]), "the other clip: the feature's"
	)
	_tool.set_animation(&"bounce")
	_panel.refresh()
	assert_eq(Probe.checked_paths(_list), PackedStringArray(["Ball", "Post"]), "this clip's own")
	library.remove_animation(&"other")


# Hostile: metadata that is not a list, replaced by a check and undone: the
# garbage comes back as it was, and every key is byte-identical after each
# undo and redo.
func test_garbage_metadata_checked_over_then_undone_and_redone_exactly() -> void:
	var animation: Animation = _tool.get_animation()
	var before: PackedByteArray = var_to_bytes(Fixtures.dump(animation))
	animation.set_meta(TrackScope.CHECKED_META, 5)
	_panel.refresh()
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), ERR_INVALID_DATA, "refused")
	assert_eq(var_to_bytes(Fixtures.dump(animation)), before, "refused: nothing changed")
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), _list_of(["Post"]))
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), OK, _tool.message)
	var timed: PackedByteArray = var_to_bytes(Fixtures.dump(animation))
	assert_ne(timed, before, "the post was timed")
	assert_true(_fixture.history().undo())
	assert_eq(var_to_bytes(Fixtures.dump(animation)), before, "undo: every key exactly")
	assert_true(_fixture.history().undo())
	assert_eq(typeof(animation.get_meta(TrackScope.CHECKED_META)), TYPE_INT, "the garbage back")
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), 5)
	assert_true(_fixture.history().redo())
	assert_true(_fixture.history().redo())
	assert_eq(var_to_bytes(Fixtures.dump(animation)), timed, "redo: the same keys")
	# The list turned to garbage again after the timing: Reset still works.
	animation.set_meta(TrackScope.CHECKED_META, {"Post": 1})
	assert_eq(_tool.service.reset_all(_tool.player, _tool.animation_name).message, "", "done")
	assert_eq(var_to_bytes(Fixtures.dump(animation)), before, "Reset timing: exactly")
	assert_true(_fixture.history().undo())
	assert_eq(var_to_bytes(Fixtures.dump(animation)), timed, "undo the reset: the timing")
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), {"Post": 1}, "the list untouched")


# Hostile: a huge list of duplicate and removed paths times the tracks it
# names once each, says each removed path once, and resets exactly.
func test_a_huge_list_of_duplicate_and_removed_paths() -> void:
	var animation: Animation = _tool.get_animation()
	var before: PackedByteArray = var_to_bytes(Fixtures.dump(animation))
	var paths: PackedStringArray = PackedStringArray()
	for i: int in 5000:
		paths.append_array(["Post", "Gone:position", "Post", "Ball"])
	animation.set_meta(TrackScope.CHECKED_META, paths)
	_panel.refresh()
	assert_eq(Probe.checked_paths(_list), PackedStringArray(["Ball", "Post"]))
	assert_eq(_list.note.text.count("Gone:position"), 1, "a removed path is said once")
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), OK, _tool.message)
	assert_eq(_tool.message.count("Gone:position"), 1, "and once in the retime's message")
	assert_eq(animation.track_get_key_count(BALL), 5, "no key doubled by a duplicate path")
	var record: DragimationTiming = DragimationTiming.read(animation).value
	assert_true(record.passes[-1].scope.is_empty(), "both tracks: every track, once")
	assert_almost_eq(animation.track_get_key_time(POST, 1), 2.2, 1e-6)
	var timed: PackedByteArray = var_to_bytes(Fixtures.dump(animation))
	assert_eq(_tool.service.reset_all(_tool.player, _tool.animation_name).message, "", "done")
	assert_eq(var_to_bytes(Fixtures.dump(animation)), before, "Reset timing: exactly")
	assert_true(_fixture.history().undo())
	assert_eq(var_to_bytes(Fixtures.dump(animation)), timed, "undo the reset: the timing")
	assert_true(_fixture.history().undo())
	assert_eq(var_to_bytes(Fixtures.dump(animation)), before, "undo the retime: exactly")


# A node's position and scale are checked apart: one row per track under
# the node, the clip's list kept by path and kind.
func test_tracks_are_checked_one_by_one_under_their_node() -> void:
	var animation: Animation = _tool.get_animation()
	var scale: int = animation.add_track(Animation.TYPE_SCALE_3D)
	animation.track_set_path(scale, "Ball")
	animation.scale_track_insert_key(scale, 0.0, Vector3.ONE)
	animation.scale_track_insert_key(scale, 1.0, Vector3(1.2, 0.8, 1.0))
	animation.scale_track_insert_key(scale, 2.0, Vector3.ONE)
	_panel.refresh()
	var group: TreeItem = Probe.group_for(_list, "Ball")
	assert_eq(group.get_child_count(), 2, "the ball's position and scale, each a row")
	var squash: TreeItem = Probe.item_for(_list, "Ball", "scale_3d")
	assert_not_null(squash, "the scale track's row")
	assert_true(squash.is_checked(0), "the feature's tracks, all checked first")
	Probe.toggle(_list, squash)
	assert_eq(
		animation.get_meta(TrackScope.CHECKED_META),
		{"Ball": PackedStringArray(["position_3d"])},
		"kept by path and kind"
	)
	assert_true(group.is_indeterminate(0), "the node's box shows some checked")
	var squash_keys: Array = _track(animation, scale)
	assert_eq(_fixture.perform([0.0, 1.0, 2.0], [0.0, 1.2, 2.2]), OK, _tool.message)
	assert_almost_eq(animation.track_get_key_time(BALL, 2), 1.2, 1e-6, "the move is timed")
	assert_eq(_track(animation, scale), squash_keys, "the squash keeps every key")
	assert_true(_fixture.history().undo())
	assert_true(_fixture.history().undo())
	animation.remove_track(scale)


# An old list (paths only, as kept before tracks were checked one by one)
# means every track of each path.
func test_an_old_list_of_paths_means_every_track_of_each_path() -> void:
	var animation: Animation = _tool.get_animation()
	var scale: int = animation.add_track(Animation.TYPE_SCALE_3D)
	animation.track_set_path(scale, "Ball")
	animation.scale_track_insert_key(scale, 1.0, Vector3(1.2, 0.8, 1.0))
	animation.set_meta(TrackScope.CHECKED_META, PackedStringArray(["Ball"]))
	_panel.refresh()
	assert_true(Probe.item_for(_list, "Ball", "position_3d").is_checked(0))
	assert_true(Probe.item_for(_list, "Ball", "scale_3d").is_checked(0), "every track of the path")
	assert_false(Probe.item_for(_list, "Post").is_checked(0))
	var scoped: DragimationOutcome = _tool.service.choice.scope(_tool.player, animation)
	assert_eq(scoped.value, PackedInt32Array([BALL, scale]), "both in scope")
	# The next change keeps it the new way; undo gives the old list back exactly.
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), _list_of(["Ball", "Post", "Ball:s"]))
	assert_true(_fixture.history().undo())
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), PackedStringArray(["Ball"]))
	animation.remove_track(scale)


# Back to All tracks: the clip forgets its list, as one undo step.
func test_all_tracks_forgets_the_clips_list_as_one_undo_step() -> void:
	var animation: Animation = _tool.get_animation()
	Probe.toggle(_list, Probe.item_for(_list, "Post"))
	var kept: Variant = animation.get_meta(TrackScope.CHECKED_META)
	var version: int = _fixture.history().get_version()
	_panel.options.scope.select(Settings.TimeTracks.ALL)
	_panel.options.scope.item_selected.emit(Settings.TimeTracks.ALL)
	assert_false(animation.has_meta(TrackScope.CHECKED_META), "the clip keeps no list")
	assert_eq(_fixture.history().get_version(), version + 1, "one undo step")
	assert_eq(_fixture.history().get_current_action_name(), "Dragimation: time all tracks")
	assert_true(_fixture.history().undo())
	assert_eq(animation.get_meta(TrackScope.CHECKED_META), kept, "undo: the list back")
	assert_eq(Settings.value("time_tracks"), Settings.TimeTracks.CHECKED, "and the choice")
	await get_tree().process_frame
	assert_eq(_panel.options.scope.selected, Settings.TimeTracks.CHECKED, "shown")
	assert_true(_fixture.history().redo())
	assert_false(animation.has_meta(TrackScope.CHECKED_META), "redo: forgotten again")
	assert_eq(Settings.value("time_tracks"), Settings.TimeTracks.ALL)
	# Without a list, All tracks is only the choice: no undo step.
	version = _fixture.history().get_version()
	_panel.options.scope.item_selected.emit(Settings.TimeTracks.CHECKED)
	_panel.options.scope.item_selected.emit(Settings.TimeTracks.ALL)
	assert_eq(_fixture.history().get_version(), version, "nothing of the clip changed")


# Nothing checked: no beats, but the graph stays where it is.
func test_unchecking_everything_keeps_the_graph() -> void:
	Probe.toggle(_list, Probe.group_for(_list, "Ball"))
	assert_eq(Probe.checked_paths(_list), PackedStringArray())
	await get_tree().process_frame
	assert_true(_panel.graph.visible, "the graph stays")
	assert_eq(_panel.graph.beat_count(), 0, "without beats")
	assert_has(_panel.summary.text, "no beats show")
	assert_has(_panel.summary.tooltip_text, "No track of 'bounce' is checked", "why, in full")


# The checked list that names paths' position tracks (and "Ball:s", the
# ball's scale), as the list keeps it.
func _list_of(paths: Array) -> Dictionary:
	var out: Dictionary = {}
	for path: String in paths:
		if path == "Ball:s":
			out["Ball"] = PackedStringArray(["position_3d", "scale_3d"])
		else:
			out[path] = PackedStringArray(["position_3d"])
	return out


# Every key of track t as bytes: time, value and transition.
func _track(animation: Animation, t: int) -> Array:
	var out: Array = []
	for k: int in animation.track_get_key_count(t):
		var key: Array = [
			animation.track_get_key_time(t, k),
			animation.track_get_key_value(t, k),
			animation.track_get_key_transition(t, k)
		]
		out.append(var_to_bytes(key))
	return out
