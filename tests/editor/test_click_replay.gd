@tool
extends "res://tests/runner/test_case.gd"
## The click replay (editor/click_replay.gd) as a hostile editor drives it:
## the viewport gone at the release, or freed between the release and the
## deferred replay. Built in a SubViewport of its own, so a replayed click
## lands there and not on the editor's own controls.

const ClickReplay := preload("res://addons/dragimation/editor/click_replay.gd")

var _outer: SubViewport
var _holder: SubViewportContainer
var _inner: SubViewport
var _seen: Array[InputEventMouseButton] = []


func before_each() -> void:
	_outer = SubViewport.new()
	_outer.size = Vector2i(200, 200)
	_holder = SubViewportContainer.new()
	_holder.size = Vector2(100, 100)
	_inner = SubViewport.new()
	_inner.size = Vector2i(100, 100)
	_holder.add_child(_inner)
	_outer.add_child(_holder)
	add_child_autofree(_outer)
	_seen.clear()
	# What the window hands the viewport's holder: what Godot's editor sees.
	_holder.gui_input.connect(
		func(event: InputEvent) -> void:
			if event is InputEventMouseButton:
				_seen.append(event)
	)


func test_a_click_is_replayed_into_the_window_once() -> void:
	var replay: ClickReplay = ClickReplay.new()
	assert_false(replay.pass_on(_button(true), false, true, _inner), "the press is held")
	assert_true(replay.pass_on(_button(false), true, false, _inner), "the release replays")
	await get_tree().process_frame
	assert_false(replay.is_replaying())
	assert_eq(_seen.size(), 2, "the press and the release, once")


func test_the_viewport_gone_at_the_release_replays_nothing() -> void:
	var replay: ClickReplay = ClickReplay.new()
	replay.pass_on(_button(true), false, true, _inner)
	_holder.free()
	assert_false(replay.pass_on(_button(false), true, false, null), "no viewport: not replayed")
	await get_tree().process_frame
	assert_eq(_seen.size(), 0, "nothing reached the window")


func test_the_window_freed_before_the_replay_runs() -> void:
	var replay: ClickReplay = ClickReplay.new()
	replay.pass_on(_button(true), false, true, _inner)
	assert_true(replay.pass_on(_button(false), true, false, _inner))
	_outer.free()
	await get_tree().process_frame
	assert_false(replay.is_replaying(), "the deferred replay found its window gone")
	assert_eq(_seen.size(), 0)


func test_a_press_outside_the_viewport_is_not_replayed() -> void:
	var replay: ClickReplay = ClickReplay.new()
	var far: InputEventMouseButton = _button(true)
	far.global_position = Vector2(150, 150)
	replay.pass_on(far, false, true, _inner)
	assert_false(replay.pass_on(_button(false), true, false, _inner))
	await get_tree().process_frame
	assert_eq(_seen.size(), 0)


func _button(pressed: bool) -> InputEventMouseButton:
	var event: InputEventMouseButton = InputEventMouseButton.new()
	event.button_index = MOUSE_BUTTON_LEFT
	event.pressed = pressed
	event.position = Vector2(50, 50)
	event.global_position = Vector2(50, 50)
	return event
