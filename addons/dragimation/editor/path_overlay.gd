@tool
extends RefCounted
## Draws a feature's motion path over a viewport: the path in the path colour,
## a tick across it at every frame (dense ticks read as slow, sparse as fast),
## a marker at each key, and the current point.

const TICK_HALF_LENGTH: float = 5.0
const KEY_RADIUS: float = 4.5
const CURRENT_RADIUS: float = 7.0


## Draws on overlay. screen: the path's samples on screen; times: their source
## times; frame_step: seconds per frame; key_times: source times of keys;
## current_time: the time the scene shows.
static func draw(
	overlay: Control,
	screen: PackedVector2Array,
	times: PackedFloat64Array,
	frame_step: float,
	key_times: PackedFloat64Array,
	current_time: float,
	color: Color
) -> void:
	if screen.size() < 2:
		return
	var shadow: Color = Color(0, 0, 0, 0.45)
	overlay.draw_polyline(screen, shadow, 4.0, true)
	overlay.draw_polyline(screen, color, 2.0, true)
	var length: float = times[times.size() - 1]
	if frame_step > 0.0:
		var frames: int = floori(length / frame_step + 1e-6)
		for f: int in frames + 1:
			_tick(overlay, screen, times, f * frame_step, color)
	for t: float in key_times:
		var p: Vector2 = point_at(screen, times, t)
		overlay.draw_circle(p, KEY_RADIUS + 1.5, shadow)
		overlay.draw_circle(p, KEY_RADIUS, Color.WHITE)
		overlay.draw_circle(p, KEY_RADIUS - 1.5, color)
	var current: Vector2 = point_at(screen, times, current_time)
	overlay.draw_circle(current, CURRENT_RADIUS + 1.5, shadow)
	overlay.draw_circle(current, CURRENT_RADIUS, Color(1.0, 0.95, 0.4))
	overlay.draw_arc(current, CURRENT_RADIUS, 0.0, TAU, 24, color, 2.0, true)


## The point of a sampled screen path at source time t (linear between samples).
static func point_at(screen: PackedVector2Array, times: PackedFloat64Array, t: float) -> Vector2:
	var i: int = times.bsearch(t)
	if i <= 0:
		return screen[0]
	if i >= times.size():
		return screen[screen.size() - 1]
	var t0: float = times[i - 1]
	var t1: float = times[i]
	var u: float = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
	return screen[i - 1].lerp(screen[i], u)


static func _tick(
	overlay: Control, screen: PackedVector2Array, times: PackedFloat64Array, t: float, color: Color
) -> void:
	var p: Vector2 = point_at(screen, times, t)
	var ahead: Vector2 = point_at(screen, times, t + 1e-3)
	var behind: Vector2 = point_at(screen, times, t - 1e-3)
	var direction: Vector2 = ahead - behind
	if direction.length_squared() < 1e-12:
		return
	var normal: Vector2 = direction.normalized().orthogonal() * TICK_HALF_LENGTH
	overlay.draw_line(p - normal, p + normal, color, 1.5, true)
