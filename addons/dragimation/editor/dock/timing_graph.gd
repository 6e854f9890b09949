@tool
extends Control
## The timing graph: the acted curve of a kept timing, source time (up)
## against playback time (right), with the diagonal of the authored timing
## for reference, a tick per key on both axes, the acted speed as the curve's
## colour (blue slower than authored, orange faster) with its factor written
## on wide spans that are not at the authored pace, the playhead, and zoom
## (wheel; double-click fits). Whatever the zoom, it draws inside its own
## rectangle, the curve inside the plot, and the view stays on the timing:
## no farther out than the whole of it, no closer than MAX_ZOOM times.
##
## A beat (a key time) is a dot on the curve: drag it along playback time to
## move it (it stays at least a frame from its neighbours; where it would go
## is written beside it), right-click it to put it back. The beat under the
## pointer is ringed and the pointer shows it moves sideways; a press takes
## the nearest beat within PICK_RADIUS. The graph only shows and asks: it
## emits what the user did and the owner turns that into an edit (one undo
## step) and calls set_timing again. Runtime-safe: no editor API.

## A beat was dropped at playback (seconds) on release.
signal beat_moved(index: int, playback: float)
## The user asked to put a beat back where the authored timing had it.
signal beat_reset(index: int)

## How near (px) a press must be to a beat to take it: beats a dozen pixels
## apart are each taken by a press nearer it than the other.
const PICK_RADIUS: float = 14.0
## How many times closer than the whole timing the wheel may zoom.
const MAX_ZOOM: float = 64.0
## Room (px) for the axes' ticks and labels, left and bottom.
const AXIS_ROOM: float = 22.0
## A frame (s) at 30 fps, the least gap while the owner says no other.
const DEFAULT_FRAME: float = 1.0 / 30.0
const SLOW_COLOR: Color = Color(0.35, 0.6, 1.0)
const EVEN_COLOR: Color = Color(0.92, 0.92, 0.92)
const FAST_COLOR: Color = Color(1.0, 0.55, 0.15)
const BACKGROUND: Color = Color(0.1, 0.1, 0.12)

## The playback time the playhead shows, or NAN for none.
var playhead: float = NAN
## Why the last set_timing was refused ("" after one that was taken).
var error_message: String = ""
## How near (s) a dragged beat may come to its neighbours: a frame of the
## clip, so two keys never land a hair apart (a pop on playback).
var min_gap: float = DEFAULT_FRAME

var _source: PackedFloat64Array = PackedFloat64Array()
var _playback: PackedFloat64Array = PackedFloat64Array()
var _beat_source: PackedFloat64Array = PackedFloat64Array()
var _beat_now: PackedFloat64Array = PackedFloat64Array()
# Visible range in seconds, kept in doubles (a Rect2 is 32-bit): playback
# from _x0 over _w, source from _y0 over _h.
var _x0: float = 0.0
var _y0: float = 0.0
var _w: float = 1.0
var _h: float = 1.0
var _drag: int = -1
var _drag_to: float = 0.0
var _hover: int = -1


func _init() -> void:
	clip_contents = true


## Shows a timing: the map (source non-decreasing, playback strictly
## increasing, the same count, at least two) and its beats (the keys'
## authored source times and their playback times now, ascending). Returns
## OK, or ERR_INVALID_PARAMETER with error_message set and nothing changed.
func set_timing(
	source: PackedFloat64Array,
	playback: PackedFloat64Array,
	beat_source: PackedFloat64Array,
	beat_now: PackedFloat64Array
) -> Error:
	var problem: String = _check(source, playback, beat_source, beat_now)
	error_message = problem
	if not problem.is_empty():
		return ERR_INVALID_PARAMETER
	var refit: bool = _source.is_empty()
	_source = source.duplicate()
	_playback = playback.duplicate()
	_beat_source = beat_source.duplicate()
	_beat_now = beat_now.duplicate()
	_drag = -1
	_hover = -1
	if refit:
		fit()
	queue_redraw()
	return OK


## Shows no timing (the owner says why elsewhere); the next set_timing fits.
func clear() -> void:
	_source = PackedFloat64Array()
	_playback = PackedFloat64Array()
	_beat_source = PackedFloat64Array()
	_beat_now = PackedFloat64Array()
	_drag = -1
	_hover = -1
	queue_redraw()


## Number of beats shown.
func beat_count() -> int:
	return _beat_now.size()


## The playback time (s) beat index has now.
func beat_time(index: int) -> float:
	return _beat_now[index]


## Shows the whole timing, diagonal included.
func fit() -> void:
	var extent: float = _extent()
	_x0 = -0.03 * extent
	_y0 = -0.03 * extent
	_w = 1.06 * extent
	_h = 1.06 * extent
	queue_redraw()


## Zooms by factor (> 1 closer) about a point on screen, which stays put
## unless the view would leave the whole timing (it is then kept inside) or
## go past MAX_ZOOM or the whole (it stops there).
func zoom_at(at: Vector2, factor: float) -> void:
	if not (factor > 0.0 and is_finite(factor)):
		return
	var whole: float = 1.06 * _extent()
	var start: float = -0.03 * _extent()
	var ax: float = playback_at_x(at.x)
	var ay: float = source_at_y(at.y)
	var w: float = clampf(_w / factor, whole / MAX_ZOOM, whole)
	var h: float = clampf(_h / factor, whole / MAX_ZOOM, whole)
	_x0 = clampf(ax - (ax - _x0) * w / _w, start, start + whole - w)
	_y0 = clampf(ay - (ay - _y0) * h / _h, start, start + whole - h)
	_w = w
	_h = h
	queue_redraw()


## Where (playback, source) in seconds is drawn.
func to_screen(playback: float, source: float) -> Vector2:
	var plot: Rect2 = _plot_rect()
	var u: float = (playback - _x0) / _w
	var v: float = (source - _y0) / _h
	return Vector2(plot.position.x + u * plot.size.x, plot.end.y - v * plot.size.y)


## The playback time (s) drawn at screen x.
func playback_at_x(x: float) -> float:
	var plot: Rect2 = _plot_rect()
	return _x0 + (x - plot.position.x) / plot.size.x * _w


## The source time (s) drawn at screen y.
func source_at_y(y: float) -> float:
	var plot: Rect2 = _plot_rect()
	return _y0 + (plot.end.y - y) / plot.size.y * _h


## The beat drawn nearest to a point within PICK_RADIUS, or -1.
func beat_at(at: Vector2) -> int:
	var best: int = -1
	var best_d: float = PICK_RADIUS
	for i: int in _beat_now.size():
		var d: float = to_screen(_beat_now[i], _beat_source[i]).distance_to(at)
		if d <= best_d:
			best = i
			best_d = d
	return best


## While a beat is dragged, where it goes, as written beside it ("" when
## none is dragged).
func drag_label() -> String:
	if _drag < 0:
		return ""
	return "%.3f -> %.3f s" % [_beat_now[_drag], _drag_to]


## What is written under span i of the map (when it is wide enough): its
## speed against the authored pace, "x0.50"; nothing at the authored pace.
func span_label(i: int) -> String:
	var speed: float = span_speed(i)
	return "" if absf(speed - 1.0) < 0.005 else "x%.2f" % speed


## The acted speed of span i of the map: source seconds per playback second
## (1 is the authored pace, 0 a hold).
func span_speed(i: int) -> float:
	return (_source[i + 1] - _source[i]) / (_playback[i + 1] - _playback[i])


## Where a drag of beat index to playback would leave it: at least min_gap
## from its neighbours (order is kept; the clip's start is the first beat's
## neighbour, unless that beat is at the start). A beat already nearer a
## neighbour than that may move away from it, never closer.
func drag_limit(index: int, playback: float) -> float:
	var now: float = _beat_now[index]
	var low: float = 0.0
	if index > 0:
		low = minf(_beat_now[index - 1] + min_gap, now)
	elif now > 0.0:
		low = minf(min_gap, now)
	var high: float = INF
	if index + 1 < _beat_now.size():
		high = maxf(_beat_now[index + 1] - min_gap, now)
	return clampf(playback, low, high)


func _notification(what: int) -> void:
	if what == NOTIFICATION_MOUSE_EXIT:
		_show_hover(-1)


func _gui_input(event: InputEvent) -> void:
	var button: InputEventMouseButton = event as InputEventMouseButton
	if button != null:
		_on_button(button)
	elif event is InputEventMouseMotion and _drag >= 0:
		_drag_to = drag_limit(_drag, playback_at_x(event.position.x))
		queue_redraw()
		accept_event()
	elif event is InputEventMouseMotion:
		_show_hover(beat_at(event.position))


func _on_button(event: InputEventMouseButton) -> void:
	if event.pressed and event.button_index == MOUSE_BUTTON_WHEEL_UP:
		zoom_at(event.position, 1.25)
	elif event.pressed and event.button_index == MOUSE_BUTTON_WHEEL_DOWN:
		zoom_at(event.position, 0.8)
	elif event.button_index == MOUSE_BUTTON_LEFT and event.pressed and event.double_click:
		fit()
	elif event.button_index == MOUSE_BUTTON_LEFT and event.pressed:
		_drag = beat_at(event.position)
		if _drag >= 0:
			_drag_to = _beat_now[_drag]
	elif event.button_index == MOUSE_BUTTON_LEFT and _drag >= 0:
		var index: int = _drag
		_drag = -1
		queue_redraw()
		if _drag_to != _beat_now[index]:
			beat_moved.emit(index, _drag_to)
	elif event.button_index == MOUSE_BUTTON_RIGHT and event.pressed:
		var index: int = beat_at(event.position)
		if index >= 0:
			beat_reset.emit(index)
	else:
		return
	accept_event()


func _draw() -> void:
	var plot: Rect2 = _plot_rect()
	draw_rect(Rect2(Vector2.ZERO, size), BACKGROUND)
	if _source.size() < 2:
		draw_rect(plot, Color(0.3, 0.3, 0.33), false)
		return
	var top: float = maxf(_playback[_playback.size() - 1], _source[_source.size() - 1])
	draw_dashed_line(to_screen(0.0, 0.0), to_screen(top, top), Color(0.5, 0.5, 0.5), 1.0, 4.0)
	var font: Font = get_theme_default_font()
	for i: int in _source.size() - 1:
		var a: Vector2 = to_screen(_playback[i], _source[i])
		var b: Vector2 = to_screen(_playback[i + 1], _source[i + 1])
		draw_line(a, b, _speed_color(span_speed(i)), 2.0, true)
		var label: String = span_label(i)
		if b.x - a.x > 56.0 and font != null and not label.is_empty():
			draw_string(font, (a + b) * 0.5 + Vector2(6, 14), label, 0, -1, 11)
	for i: int in _beat_now.size():
		var at: Vector2 = to_screen(_drag_to if i == _drag else _beat_now[i], _beat_source[i])
		if i == _hover and _drag < 0:
			draw_arc(at, 7.0, 0.0, TAU, 24, Color.WHITE, 1.5, true)
		draw_circle(at, 4.0 if i != _drag else 6.0, Color.WHITE)
	if is_finite(playhead):
		var x: float = to_screen(playhead, 0.0).x
		draw_line(Vector2(x, plot.position.y), Vector2(x, plot.end.y), Color(1.0, 0.3, 0.3), 1.5)
	_draw_margins(plot)
	if _drag >= 0 and font != null:
		var at: Vector2 = to_screen(_drag_to, _beat_source[_drag])
		var text: String = drag_label()
		var width: float = font.get_string_size(text, 0, -1, 11).x
		# Beside the beat, inside the plot.
		var x: float = clampf(at.x + 10.0, plot.position.x + 2.0, plot.end.x - width - 2.0)
		var y: float = clampf(at.y - 10.0, plot.position.y + 12.0, plot.end.y - 4.0)
		draw_string(font, Vector2(x, y), text, 0, -1, 11)
	if font != null:
		var end_p: float = _playback[_playback.size() - 1]
		var end_s: float = _source[_source.size() - 1]
		var x_end: float = to_screen(end_p, 0.0).x
		draw_string(font, Vector2(x_end - 16.0, size.y - 4.0), "%.2f s" % end_p, 0, -1, 10)
		draw_string(font, Vector2(plot.position.x + 2.0, size.y - 4.0), "playback", 0, -1, 11)
		draw_string(font, Vector2(2.0, to_screen(0.0, end_s).y - 4.0), "%.2f" % end_s, 0, -1, 10)
		draw_string(font, plot.position + Vector2(4.0, 12.0), "source", 0, -1, 11)


# What a zoom carries past the plot is covered by the margins, where the
# axes' ticks and labels go.
func _draw_margins(plot: Rect2) -> void:
	draw_rect(Rect2(0.0, 0.0, plot.position.x, size.y), BACKGROUND)
	draw_rect(Rect2(0.0, plot.end.y, size.x, size.y - plot.end.y), BACKGROUND)
	draw_rect(Rect2(0.0, 0.0, size.x, plot.position.y), BACKGROUND)
	draw_rect(Rect2(plot.end.x, 0.0, size.x - plot.end.x, size.y), BACKGROUND)
	draw_rect(plot, Color(0.3, 0.3, 0.33), false)
	for i: int in _beat_now.size():
		var at: Vector2 = to_screen(_drag_to if i == _drag else _beat_now[i], _beat_source[i])
		if at.x >= plot.position.x and at.x <= plot.end.x:
			draw_line(Vector2(at.x, plot.end.y), Vector2(at.x, plot.end.y + 5.0), EVEN_COLOR)
		if at.y >= plot.position.y and at.y <= plot.end.y:
			draw_line(
				Vector2(plot.position.x - 5.0, at.y), Vector2(plot.position.x, at.y), EVEN_COLOR
			)


func _show_hover(index: int) -> void:
	if index == _hover:
		return
	_hover = index
	mouse_default_cursor_shape = CURSOR_HSIZE if index >= 0 else CURSOR_ARROW
	queue_redraw()


# How far (s) the timing reaches, playback or source; the fitted view shows
# it with a margin of 3 % on each side.
func _extent() -> float:
	var top_p: float = _playback[_playback.size() - 1] if not _playback.is_empty() else 1.0
	var top_s: float = _source[_source.size() - 1] if not _source.is_empty() else 1.0
	return maxf(maxf(top_p, top_s), 1e-3)


func _plot_rect() -> Rect2:
	var room: Vector2 = Vector2(AXIS_ROOM, AXIS_ROOM)
	var inner: Vector2 = (size - room - Vector2(6.0, 6.0)).max(Vector2(1.0, 1.0))
	return Rect2(Vector2(AXIS_ROOM, 6.0), inner)


static func _speed_color(speed: float) -> Color:
	if speed < 1.0:
		return EVEN_COLOR.lerp(SLOW_COLOR, clampf(1.0 - speed, 0.0, 1.0))
	return EVEN_COLOR.lerp(FAST_COLOR, clampf((speed - 1.0) / 2.0, 0.0, 1.0))


static func _check(
	source: PackedFloat64Array,
	playback: PackedFloat64Array,
	beat_source: PackedFloat64Array,
	beat_now: PackedFloat64Array
) -> String:
	if source.size() < 2 or source.size() != playback.size():
		return (
			"a timing needs at least two (source, playback) pairs of the same count (got %d and %d)"
			% [source.size(), playback.size()]
		)
	if beat_source.size() != beat_now.size():
		return (
			"every beat needs a source and a playback time (got %d and %d)"
			% [beat_source.size(), beat_now.size()]
		)
	for i: int in source.size():
		if not (is_finite(source[i]) and is_finite(playback[i])):
			return "the timing has a value that is not a finite number at pair %d" % i
		if i > 0 and (source[i] < source[i - 1] or playback[i] <= playback[i - 1]):
			return "the timing goes back at pair %d" % i
	for i: int in beat_now.size():
		if not (is_finite(beat_source[i]) and is_finite(beat_now[i])):
			return "beat %d is not a finite number" % i
		if i > 0 and beat_now[i] <= beat_now[i - 1]:
			return "beat %d is not after beat %d" % [i, i - 1]
	return ""
