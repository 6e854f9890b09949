@tool
extends "res://addons/dragimation/editor/timing_target.gd"
## The Dragimation tool in the editor. On top of the target
## (timing_target.gd: the feature or bone, the player, the animation) it keeps
## the feature's motion path and routes the viewport's and the timeline's
## events to a technique controller (techniques/*/dragimation_*_controller.gd), each with the
## time it arrived; every controller's time map goes through the one retime
## service, and what the tool says and refuses is tool_status.gd's. The
## plugin forwards input and drawing with a function that maps a global
## position to the viewport's screen, so the same code serves the 3D and the
## 2D editor.

signal message_changed(text: String, is_error: bool)
## A problem with something the user just did (a press, a release).
signal action_refused(text: String)
signal retimed(animation: Animation)
## The timed clip's keys changed by any way (a commit, undo, redo, an edit
## by hand): what is drawn of its path is stale.
signal keys_changed

## What a viewport press does: drag the feature along its path
## (Dragimation), or draw a stroke anywhere and match it (Sketching).
enum Technique { DRAG, SKETCH }

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const FeaturePath := preload("res://addons/dragimation/editor/feature_path.gd")
const RetimeService := preload("res://addons/dragimation/editor/retime_service.gd")
const OwnResource := preload("res://addons/dragimation/editor/own_resource.gd")
const Techniques := preload("res://addons/dragimation/editor/techniques.gd")
const ToolStatus := preload("res://addons/dragimation/editor/tool_status.gd")
const InputAccumulation := preload("res://addons/dragimation/techniques/input_accumulation.gd")
const HeldPress := preload("res://addons/dragimation/editor/held_press.gd")

## True while the toolbar toggle is on; turning it off drops what is in
## progress, ends the review loop (the scene's own pose comes back) and no
## longer shows the path. While it is on, input accumulation is off
## (input_accumulation.gd): the frame that handles a press may hold the first
## motions too, and with accumulation on Godot would merge them into one
## before the press reached the tool.
var enabled: bool = false:
	set(value):
		_input.set_held(value)
		enabled = value
		if not value:
			stop()
			_path.hide_drawings()
## Seconds on a monotonic clock, the time every event arrives at; tests replace it.
var clock: Callable = func() -> float: return Time.get_ticks_usec() / 1e6
## The frame an event is handled in: the editor handles a frame's events in
## one burst, and a performance times them across the frame. Tests whose
## events carry their own times make it return -1.
var burst: Callable = func() -> int: return Engine.get_process_frames()
## The last message shown to the user.
var message: String:
	get:
		return _status.text
## The technique viewport presses use.
var technique: Technique = Technique.DRAG
## The three technique controllers the events go to.
var techniques: Techniques = Techniques.new()
## The retime service every timing edit goes through (the timing panel's
## beats, reset and reuse call it with the tool's player and animation); its
## undo_redo is the editor's (null: no undo step, in tests).
var service: RetimeService = RetimeService.new()

var _path: FeaturePath = FeaturePath.new()
var _held: HeldPress = HeldPress.new()
# Input accumulation held off while the tool is on (given back when it is
# turned off, or dropped while on).
var _input: InputAccumulation = InputAccumulation.new()
var _status: ToolStatus = ToolStatus.new(_path)
var _watched: Animation
# What the overlay showed when last drawn: the view, the path's version and
# the current point's source time.
var _drawn: Array = []
# The view prepare_press last saw, and what it last prepared for.
var _settling_view: Variant = null
var _prepared_for: Array = []
# The dock timeline's bar as its last event gave it: [x0, x1, height].
var _bar: Array = []


func _init() -> void:
	_status.said.connect(message_changed.emit)
	_status.refused.connect(action_refused.emit)
	techniques.said.connect(_status.say)
	techniques.refused.connect(_status.refuse)
	techniques.finished.connect(_on_finished)
	service.refused.connect(_status.refuse)
	service.committed.connect(_on_committed)
	service.noted.connect(_status.say.bind(false))


## True when the last message says a problem.
func message_is_error() -> bool:
	return _status.is_error


## Chooses what a viewport press does; drops what is in progress.
func set_technique(value: Technique) -> void:
	cancel()
	technique = value
	target_changed.emit()


## Saves a read-only imported animation to its own .tres in folder (default:
## the edited scene's folder) and times that. Returns the path, or "".
func make_own_resource(folder: String = "") -> String:
	if not needs_own_resource():
		return ""
	var saved: DragimationOutcome = OwnResource.save_copy(
		player, animation_name, folder, service.undo_redo
	)
	if not saved.is_ok():
		_status.refuse(saved.message)
		return ""
	set_animation(animation_name)
	_status.say("Saved the animation to %s; it is yours to time now." % saved.value, false)
	return saved.value


## True from a press on the feature to its release.
func is_dragging() -> bool:
	return techniques.drag.is_armed_or_dragging()


## True from a viewport press the tool keeps from Godot (on the feature, or
## one that missed it, see held_press.gd) to its release.
func is_holding_press() -> bool:
	return is_dragging() or _held.is_held()


## True while the retimed animation plays for review.
func is_reviewing() -> bool:
	return service.review.is_running()


## Moves the review playback on by delta seconds, looping.
func advance_review(delta: float) -> void:
	service.review.advance(delta)


## The sampled path (global positions) and its source times.
func path() -> Dictionary:
	if not _path.is_sampled():
		var sampled: DragimationOutcome = _path.update(player, animation_name, feature, bone)
		if not sampled.is_ok():
			_status.say(sampled.message, true)
		else:
			_update_message()
	return {"times": _path.times, "points": _path.points}


## Handles a viewport event. to_screen maps a global position (Vector3; 2D
## has z = 0) to the viewport; view_key identifies the view while the
## projection holds. Returns true when the tool used the event.
func gui_input(event: InputEvent, to_screen: Callable, view_key: Variant = null) -> bool:
	if not enabled:
		return false
	_status.in_viewport = true
	var used: bool = _viewport_input(event, to_screen, view_key)
	_status.in_viewport = false
	return used


# What gui_input does; refusals meanwhile are the viewport's (toasts).
func _viewport_input(event: InputEvent, to_screen: Callable, view_key: Variant) -> bool:
	# When the event arrived: before whatever a press then sets up.
	var now: float = clock.call()
	var frame: int = burst.call()
	if _held.is_held() and event is InputEventMouse:
		return _held.follow(event)
	var sketching: bool = technique == Technique.SKETCH
	var controller: RefCounted = techniques.sketch if sketching else techniques.drag
	var starts: bool = event is InputEventMouseButton and event.pressed
	starts = starts and event.button_index == MOUSE_BUTTON_LEFT
	if starts and not (sketching and techniques.sketch.has_stroke()):
		service.review.stop()
		if not _can_perform("There is no motion path to drag along."):
			return false
		techniques.configure()
		controller.set_path(_path.times, _path.screen(to_screen, view_key), _length())
	var used: bool = controller.pointer_event(event, now, frame)
	# A press that missed the feature keeps the selection (held_press.gd).
	if starts and not used and not sketching:
		return _held.hold(event)
	return used


## Handles an event of the dock's Scrubbing timeline, whose bar spans x0..x1.
func timeline_input(event: InputEvent, x0: float, x1: float, height: float) -> bool:
	var now: float = clock.call()
	var frame: int = burst.call()
	_bar = [x0, x1, height]
	if event is InputEventMouseButton and event.pressed and event.button_index == MOUSE_BUTTON_LEFT:
		service.review.stop()
		var missing: String = "Select an animated node and pick an animation to scrub."
		if not _may_retime(get_animation(), missing, true):
			return false
		techniques.configure()
		_set_scrub_bar(x0, x1, height)
		# The path only says where the feature stands still (a scrub needs none).
		if _path.update(player, animation_name, feature, bone).is_ok():
			techniques.scrub.set_world_path(_path.times, _path.points)
		else:
			techniques.scrub.set_world_path(PackedFloat64Array(), PackedVector3Array())
	return techniques.scrub.pointer_event(event, now, frame)


## Retimes by the waiting sketch (the dock's Apply).
func apply_sketch() -> bool:
	return techniques.sketch.apply()


## Draws the path overlay; the projected path, its ticks and key markers are
## made and recorded once per path and view_key, so a drag event draws only
## the current point.
func draw(overlay: Control, to_screen: Callable, view_key: Variant = null) -> void:
	if not enabled or feature == null or get_animation() == null:
		_path.hide_drawings()
		return
	path()
	if _path.points.size() < 2:
		_path.hide_drawings()
		return
	var screen: PackedVector2Array = _path.screen(to_screen, view_key)
	var step: float = get_animation().step if get_animation().step > 0.0 else 1.0 / 30.0
	var sketch: RefCounted = techniques.sketch
	var shown: float = current_time()
	_path.draw(overlay, step, shown, sketch.path_color(Settings.value("path_color")))
	_drawn = [view_key, _path.version, shown]
	if technique == Technique.SKETCH:
		sketch.set_path(_path.times, screen, _length())
		sketch.draw(overlay)


## True when the overlay would show something else than it last drew: the
## current point moved, the view (view_key) or the path changed, or a sketch
## is drawn (its stroke follows the pointer). A front end redraws only then:
## a redraw of the viewport is a frame of the whole editor.
func redraw_needed(view_key: Variant = null) -> bool:
	if not enabled:
		return false
	if technique == Technique.SKETCH or not _path.is_sampled():
		return true
	return _drawn != [view_key, _path.version, current_time()]


## Makes ready what a press needs, so the press does not spend its frame on
## it: the sampled path, its projection for view_key, the drag's and the
## scrub's performances set up on them with the settings as they are, and
## what remembering the scene's pose will read. Cheap when nothing changed;
## waits for the view to stay the same between two calls (an orbiting view
## changes at every frame). A front end calls it every frame while the tool
## is on; a press that finds something changed since sets up itself.
func prepare_press(to_screen: Callable, view_key: Variant = null) -> void:
	var settled: bool = view_key == _settling_view
	_settling_view = view_key
	if not enabled or not settled or feature == null or get_animation() == null:
		return
	if techniques.is_busy():
		return
	path()
	if _path.points.size() < 2:
		return
	techniques.configure()
	var key: Array = [view_key, _path.version, _bar, techniques.settings()]
	if key == _prepared_for and techniques.is_prepared():
		return
	_prepared_for = key
	techniques.drag.set_path(_path.times, _path.screen(to_screen, view_key), _length())
	if not _bar.is_empty():
		_set_scrub_bar(_bar[0], _bar[1], _bar[2])
		techniques.scrub.set_world_path(_path.times, _path.points)
	techniques.prepare()


## The source time the scene shows.
func current_time() -> float:
	var performed: float = techniques.performed_time()
	if not is_nan(performed):
		return performed
	if is_reviewing():
		return service.review.get_time()
	return techniques.drag.shown_time()


## Drops a performance in progress (and a held press) and puts the scene
## back where it was.
func cancel() -> void:
	_held.drop()
	techniques.cancel()


## Drops what is in progress and ends the review loop: the scene shows its
## own pose again (the tool goes off, another scene, another target).
func stop() -> void:
	cancel()
	service.review.stop()


# Whether a performance may start on the target now; says why not.
func _can_perform(no_path: String) -> bool:
	var animation: Animation = get_animation()
	if feature == null or animation == null or not _may_retime(animation, "", false):
		return false
	path()
	return _status.may_perform(feature, player, animation, animation_name, no_path)


# Whether animation may be retimed over the tracks in scope; says why not
# (missing: what to say when there is no animation), so nobody acts a
# performance that cannot be kept. A viewport press may be a click that
# selects (loud false): an empty scope is then said on the status line, not
# raised as a refusal on every click.
func _may_retime(animation: Animation, missing: String, loud: bool) -> bool:
	if not _status.editable(animation, missing):
		return false
	var scoped: DragimationOutcome = service.choice.scope(player, animation)
	if not scoped.is_ok():
		if loud:
			_status.refuse(scoped.message)
		else:
			_status.say(scoped.message, true)
	return scoped.is_ok()


func _length() -> float:
	return get_animation().length if get_animation() != null else 0.0


# The scrub's bar spans x0..x1 of the timeline, height high.
func _set_scrub_bar(x0: float, x1: float, height: float) -> void:
	techniques.scrub.bar = Rect2(x0, 0.0, x1 - x0, height)
	techniques.scrub.grab_margin = x0
	techniques.scrub.set_path(PackedFloat64Array(), PackedVector2Array(), _length())


func _on_finished(map: DragimationTimeMap, controller: DragimationTechniqueController) -> void:
	var technique_name: String = "sketch" if controller == techniques.sketch else "drag"
	if controller == techniques.scrub:
		technique_name = "scrub"
	service.commit(player, animation_name, map, controller, technique_name)


func _on_committed(animation: Animation) -> void:
	_path.invalidate()
	retimed.emit(animation)


# A performance in progress belongs to the old target, and so does the
# path shown.
func _leave_target() -> void:
	stop()
	_path.hide_drawings()


# The controllers, the commit's scope and the path follow the new target; an
# edit of the animation's keys samples the path again.
func _enter_target() -> void:
	service.choice.feature = feature
	service.choice.bone = bone
	var animation: Animation = get_animation()
	if _watched != null and _watched.changed.is_connected(_on_animation_changed):
		_watched.changed.disconnect(_on_animation_changed)
	_watched = animation
	if animation != null:
		animation.changed.connect(_on_animation_changed)
	techniques.set_target(player, animation_name)
	_path.invalidate()
	_update_message()


# Undo, redo or an edit by hand changed the keys: the path is sampled again,
# and the review of the keys as they were ends (a commit changes the keys
# before its review starts).
func _on_animation_changed() -> void:
	_path.invalidate()
	service.review.stop()
	keys_changed.emit()


func _update_message() -> void:
	_status.show_blocking(feature, player, get_animation(), animation_name)
