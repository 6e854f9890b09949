@tool
extends "res://tests/runner/test_case.gd"
## The timing graph: geometry, picking a beat, dragging it along playback
## (order kept), resetting it, zoom, the speed of a span, refused input, and
## drawing without an error.

const TimingGraph := preload("res://addons/dragimation/editor/dock/timing_graph.gd")
const Probe := preload("res://tests/editor/dock/timing_graph_probe.gd")

var _moved: Array = []
var _reset: Array = []


func _graph() -> Control:
	var graph: Control = TimingGraph.new()
	graph.size = Vector2(400, 300)
	add_child_autofree(graph)
	# Authored keys at 0, 1, 2 s; acted: the first second slow (2 s), the
	# second fast (0.5 s).
	var err: Error = graph.set_timing(
		PackedFloat64Array([0.0, 1.0, 2.0]),
		PackedFloat64Array([0.0, 2.0, 2.5]),
		PackedFloat64Array([0.0, 1.0, 2.0]),
		PackedFloat64Array([0.0, 2.0, 2.5])
	)
	assert_eq(err, OK, graph.error_message)
	_moved = []
	_reset = []
	graph.beat_moved.connect(func(i: int, p: float) -> void: _moved.append([i, p]))
	graph.beat_reset.connect(func(i: int) -> void: _reset.append(i))
	return graph


func _press(graph: Control, at: Vector2, button: MouseButton, pressed: bool) -> void:
	var e: InputEventMouseButton = InputEventMouseButton.new()
	e.button_index = button
	e.pressed = pressed
	e.position = at
	graph._gui_input(e)


func _move(graph: Control, at: Vector2) -> void:
	var e: InputEventMouseMotion = InputEventMouseMotion.new()
	e.position = at
	graph._gui_input(e)


func test_screen_and_time_round_trip() -> void:
	var graph: Control = _graph()
	# Screen points are 32-bit: a round trip is exact to a millionth of the view.
	for p: Array in [[0.0, 0.0], [2.5, 2.0], [1.25, 0.4]]:
		var at: Vector2 = graph.to_screen(p[0], p[1])
		assert_almost_eq(graph.playback_at_x(at.x), p[0], 1e-5)
		assert_almost_eq(graph.source_at_y(at.y), p[1], 1e-5)
	assert_gt(graph.to_screen(1.0, 0.0).x, graph.to_screen(0.0, 0.0).x, "playback grows right")
	assert_lt(graph.to_screen(0.0, 1.0).y, graph.to_screen(0.0, 0.0).y, "source grows up")


func test_speed_of_each_span() -> void:
	var graph: Control = _graph()
	assert_almost_eq(graph.span_speed(0), 0.5, 1e-12, "acted at half speed")
	assert_almost_eq(graph.span_speed(1), 2.0, 1e-12, "acted at double speed")


func test_drag_a_beat_moves_it_between_its_neighbours() -> void:
	var graph: Control = _graph()
	var beat: Vector2 = graph.to_screen(2.0, 1.0)
	assert_eq(graph.beat_at(beat + Vector2(3, -2)), 1, "a press near the beat takes it")
	assert_eq(graph.beat_at(graph.to_screen(1.0, 1.5)), -1, "far from every beat")
	_press(graph, beat, MOUSE_BUTTON_LEFT, true)
	_move(graph, graph.to_screen(1.5, 1.0))
	assert_eq(graph.drag_label(), "2.000 -> 1.500 s", "where it goes, written beside it")
	_press(graph, graph.to_screen(1.5, 1.0), MOUSE_BUTTON_LEFT, false)
	assert_eq(_moved.size(), 1, "one move on release")
	assert_eq(_moved[0][0], 1)
	assert_almost_eq(_moved[0][1], 1.5, 1e-5)
	assert_eq(graph.drag_label(), "", "nothing written once dropped")
	# Past the next beat (2.5 s): stops a frame short of it.
	_press(graph, beat, MOUSE_BUTTON_LEFT, true)
	_move(graph, graph.to_screen(9.0, 1.0))
	_press(graph, graph.to_screen(9.0, 1.0), MOUSE_BUTTON_LEFT, false)
	assert_almost_eq(_moved[1][1], 2.5 - 1.0 / 30.0, 1e-9, "order is kept, a frame apart")
	# The first beat cannot go before 0.
	assert_almost_eq(graph.drag_limit(0, -3.0), 0.0, 0.0)


# A beat dragged into a neighbour stops a frame of the clip from it (not a
# hair apart, a pop on playback), on either side.
func test_a_beat_dragged_into_a_neighbour_stays_a_frame_from_it() -> void:
	var graph: Control = _graph()
	graph.min_gap = 1.0 / 24.0
	var beat: Vector2 = graph.to_screen(2.0, 1.0)
	_press(graph, beat, MOUSE_BUTTON_LEFT, true)
	_move(graph, graph.to_screen(2.49, 1.0))
	assert_eq(graph.drag_label(), "2.000 -> 2.458 s", "where it stops, written as dragged")
	_press(graph, graph.to_screen(2.49, 1.0), MOUSE_BUTTON_LEFT, false)
	assert_almost_eq(_moved[0][1], 2.5 - 1.0 / 24.0, 1e-9, "a frame before the next")
	_press(graph, beat, MOUSE_BUTTON_LEFT, true)
	_move(graph, graph.to_screen(-4.0, 1.0))
	_press(graph, graph.to_screen(-4.0, 1.0), MOUSE_BUTTON_LEFT, false)
	assert_almost_eq(_moved[1][1], 1.0 / 24.0, 1e-9, "a frame after the one before")
	assert_almost_eq(graph.drag_limit(2, 1.0), 2.0 + 1.0 / 24.0, 1e-9, "the last one too")


# Beats authored nearer than a frame: a drag may part them, never bring
# them closer, and never swaps them.
func test_beats_nearer_than_a_frame_only_part() -> void:
	var graph: Control = TimingGraph.new()
	graph.size = Vector2(400, 300)
	add_child_autofree(graph)
	graph.set_timing(
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.0, 1.0, 1.01, 2.0]),
		PackedFloat64Array([0.0, 1.0, 1.01, 2.0])
	)
	assert_almost_eq(graph.drag_limit(1, 1.005), 1.0, 1e-12, "no closer to the next")
	assert_almost_eq(graph.drag_limit(1, 0.5), 0.5, 1e-12, "away from it, freely")
	assert_almost_eq(graph.drag_limit(2, 1.0), 1.01, 1e-12, "no closer to the one before")
	assert_almost_eq(graph.drag_limit(2, 1.5), 1.5, 1e-12)
	assert_almost_eq(graph.drag_limit(2, 1.99), 2.0 - 1.0 / 30.0, 1e-12, "a frame from the last")


# The clip's start is the first beat's neighbour (as the beat edit has it),
# unless that beat is at the start.
func test_the_first_beat_stays_a_frame_after_the_start() -> void:
	var graph: Control = TimingGraph.new()
	graph.size = Vector2(400, 300)
	add_child_autofree(graph)
	graph.set_timing(
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.5, 2.0]),
		PackedFloat64Array([0.5, 2.0])
	)
	assert_almost_eq(graph.drag_limit(0, -1.0), 1.0 / 30.0, 1e-12, "a frame after the start")
	assert_almost_eq(graph.drag_limit(0, 0.2), 0.2, 1e-12)
	graph.set_timing(
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.01, 2.0]),
		PackedFloat64Array([0.01, 2.0])
	)
	assert_almost_eq(graph.drag_limit(0, 0.0), 0.01, 1e-12, "nearer than a frame: no closer")


func test_click_without_moving_changes_nothing() -> void:
	var graph: Control = _graph()
	var beat: Vector2 = graph.to_screen(2.0, 1.0)
	_press(graph, beat, MOUSE_BUTTON_LEFT, true)
	_press(graph, beat, MOUSE_BUTTON_LEFT, false)
	assert_eq(_moved.size(), 0, "no edit from a click")


func test_right_click_resets_a_beat() -> void:
	var graph: Control = _graph()
	_press(graph, graph.to_screen(2.5, 2.0), MOUSE_BUTTON_RIGHT, true)
	assert_eq(_reset, [2])
	_press(graph, graph.to_screen(1.0, 1.8), MOUSE_BUTTON_RIGHT, true)
	assert_eq(_reset, [2], "a right-click away from every beat resets nothing")


func test_zoom_keeps_the_point_under_the_cursor() -> void:
	var graph: Control = _graph()
	var at: Vector2 = graph.to_screen(1.0, 1.0)
	var before: Rect2 = Probe.view(graph)
	graph.zoom_at(at, 2.0)
	assert_almost_eq(Probe.view(graph).size.x, before.size.x / 2.0, 1e-9)
	assert_almost_eq(graph.playback_at_x(at.x), 1.0, 1e-5)
	assert_almost_eq(graph.source_at_y(at.y), 1.0, 1e-5)
	assert_true(graph.clip_contents, "a zoomed curve draws inside the graph only")
	graph.fit()
	assert_eq(Probe.view(graph), before, "fit shows it all again")


# The wheel keeps the view on the timing: out no farther than all of it, in
# no closer than MAX_ZOOM times, and zoomed near an edge or out again the
# view never leaves it (nothing but the timing to draw in the graph).
func test_the_zoom_stays_on_the_timing() -> void:
	var graph: Control = _graph()
	var whole: Rect2 = Probe.view(graph)
	var middle: Vector2 = graph.to_screen(1.25, 1.0)
	_press(graph, middle, MOUSE_BUTTON_WHEEL_DOWN, true)
	assert_eq(Probe.view(graph), whole, "no farther out than the whole timing")
	for i: int in 40:
		_press(graph, middle, MOUSE_BUTTON_WHEEL_UP, true)
	var closest: float = whole.size.x / TimingGraph.MAX_ZOOM
	assert_almost_eq(Probe.view(graph).size.x, closest, 1e-6, "no closer than MAX_ZOOM")
	assert_almost_eq(Probe.view(graph).size.y, closest, 1e-6)
	graph.fit()
	var corner: Vector2 = graph.to_screen(2.5, 2.0)
	for i: int in 4:
		_press(graph, corner, MOUSE_BUTTON_WHEEL_UP, true)
	var edge: Vector2 = graph.to_screen(0.0, 0.0)
	for i: int in 12:
		_press(graph, edge, MOUSE_BUTTON_WHEEL_DOWN, true)
		var view: Rect2 = Probe.view(graph)
		assert_true(whole.grow(1e-6).encloses(view), "step %d: %s inside %s" % [i, view, whole])
	assert_eq(Probe.view(graph), whole, "out again: the whole timing")


# Beats a dozen pixels apart are easy to grab: a press takes the nearest
# within 14 px, the beat under the pointer is ringed and the pointer says it
# moves sideways.
func test_beats_are_easy_to_grab() -> void:
	var graph: Control = _graph()
	var beat: Vector2 = graph.to_screen(2.0, 1.0)
	assert_eq(graph.beat_at(beat + Vector2(9, 9)), 1, "12.7 px off still takes it")
	assert_eq(graph.beat_at(beat + Vector2(0, 15)), -1, "15 px off does not")
	_move(graph, beat + Vector2(4, 0))
	assert_eq(graph.mouse_default_cursor_shape, Control.CURSOR_HSIZE, "over a beat")
	_move(graph, graph.to_screen(1.0, 1.8))
	assert_eq(graph.mouse_default_cursor_shape, Control.CURSOR_ARROW, "away from every beat")
	# Two beats 12 px apart: each is taken by a press nearer it.
	var close: Control = TimingGraph.new()
	close.size = Vector2(400, 300)
	add_child_autofree(close)
	close.set_timing(
		PackedFloat64Array([0.0, 1.0, 2.0]),
		PackedFloat64Array([0.0, 1.0, 2.0]),
		PackedFloat64Array([1.0, 1.05]),
		PackedFloat64Array([1.0, 1.05])
	)
	var a: Vector2 = close.to_screen(1.0, 1.0)
	var b: Vector2 = close.to_screen(1.05, 1.05)
	assert_lt(a.distance_to(b), 16.0, "the beats are close on screen")
	assert_eq(close.beat_at(a.lerp(b, 0.3)), 0, "nearer the first")
	assert_eq(close.beat_at(a.lerp(b, 0.7)), 1, "nearer the second")


func test_the_authored_pace_is_not_written() -> void:
	var graph: Control = _graph()
	assert_eq(graph.span_label(0), "x0.50")
	assert_eq(graph.span_label(1), "x2.00")
	var even: Control = TimingGraph.new()
	add_child_autofree(even)
	even.set_timing(
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array([0.0, 2.0]),
		PackedFloat64Array(),
		PackedFloat64Array()
	)
	assert_eq(even.span_label(0), "", "no x1.00 over the diagonal")


func test_clear_shows_nothing_and_the_next_timing_fits() -> void:
	var graph: Control = _graph()
	graph.zoom_at(graph.to_screen(1.0, 1.0), 3.0)
	graph.clear()
	assert_eq(graph.beat_count(), 0)
	graph.set_timing(
		PackedFloat64Array([0.0, 4.0]),
		PackedFloat64Array([0.0, 4.0]),
		PackedFloat64Array(),
		PackedFloat64Array()
	)
	assert_almost_eq(Probe.view(graph).size.x, 4.0 * 1.06, 1e-6, "fitted to the new timing")


func test_bad_timings_are_refused_and_keep_the_shown_one() -> void:
	var graph: Control = _graph()
	var cases: Array = [
		[[0.0], [0.0], [], []],
		[[0.0, 1.0], [0.0, 0.0], [], []],
		[[0.0, NAN], [0.0, 1.0], [], []],
		[[1.0, 0.0], [0.0, 1.0], [], []],
		[[0.0, 1.0], [0.0, 1.0], [0.0], []],
		[[0.0, 1.0], [0.0, 1.0], [0.0, 1.0], [1.0, 1.0]],
	]
	for c: Array in cases:
		var err: Error = graph.set_timing(
			PackedFloat64Array(c[0]),
			PackedFloat64Array(c[1]),
			PackedFloat64Array(c[2]),
			PackedFloat64Array(c[3])
		)
		assert_eq(err, ERR_INVALID_PARAMETER, str(c))
		assert_ne(graph.error_message, "", "says why: %s" % str(c))
	assert_eq(graph.beat_count(), 3, "the shown timing stays")


func test_draws_without_an_error() -> void:
	var graph: Control = _graph()
	graph.playhead = 1.0
	graph.queue_redraw()
	await get_tree().process_frame
	await get_tree().process_frame
	assert_eq(graph.beat_count(), 3)
