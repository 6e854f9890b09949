@tool
extends RefCounted
## Draws a feature's motion path over a viewport: the path in the path colour,
## a tick across it at every frame (dense ticks read as slow, sparse as fast),
## a marker at each key, and the current point.

const TICK_HALF_LENGTH: float = 5.0
const KEY_RADIUS: float = 4.5
const CURRENT_RADIUS: float = 7.0
const ScreenPath := preload("res://addons/dragimation/path/screen_path.gd")


## Precomputes what draw() needs for a path on screen: screen: the path's
## samples; times: their source times; frame_step: seconds per frame;
## key_times: source times of keys. Returns {"path", "ticks", "keys"}.
static func build(
	screen: PackedVector2Array,
	times: PackedFloat64Array,
	frame_step: float,
	key_times: PackedFloat64Array
) -> Dictionary:
	var ticks: PackedVector2Array = PackedVector2Array()
	var keys: PackedVector2Array = PackedVector2Array()
	if screen.size() >= 2 and frame_step > 0.0:
		var length: float = times[times.size() - 1]
		var frames: int = floori(length / frame_step + 1e-6)
		for f: int in frames + 1:
			_tick(ticks, screen, times, f * frame_step)
	for t: float in key_times:
		keys.append(ScreenPath.point_at(screen, times, t))
	return {"path": _decimate(screen), "ticks": ticks, "keys": keys}


# Samples closer than a pixel to the last one kept add nothing to the drawn
# line but cost as much to draw.
static func _decimate(screen: PackedVector2Array) -> PackedVector2Array:
	var out: PackedVector2Array = PackedVector2Array()
	if screen.is_empty():
		return out
	out.append(screen[0])
	for i: int in range(1, screen.size() - 1):
		if screen[i].distance_squared_to(out[out.size() - 1]) >= 1.0:
			out.append(screen[i])
	out.append(screen[screen.size() - 1])
	return out


## Draws what build() made, with the current point at current.
static func draw(overlay: Control, drawables: Dictionary, current: Vector2, color: Color) -> void:
	if record_path(overlay.get_canvas_item(), drawables, color):
		draw_current(overlay, current, color)


## Records the path, its ticks and its keys (what build() made) in color into
## canvas item item, as draw() draws them; false when there is no path.
static func record_path(item: RID, drawables: Dictionary, color: Color) -> bool:
	var path: PackedVector2Array = drawables.get("path", PackedVector2Array())
	if path.size() < 2:
		return false
	var shadow: Color = Color(0, 0, 0, 0.45)
	RenderingServer.canvas_item_add_polyline(item, path, PackedColorArray([shadow]), 4.0, true)
	RenderingServer.canvas_item_add_polyline(item, path, PackedColorArray([color]), 2.0, true)
	var ticks: PackedVector2Array = drawables.ticks
	if not ticks.is_empty():
		RenderingServer.canvas_item_add_multiline(item, ticks, PackedColorArray([color]), 1.5, true)
	for p: Vector2 in drawables.keys:
		RenderingServer.canvas_item_add_circle(item, p, KEY_RADIUS + 1.5, shadow)
		RenderingServer.canvas_item_add_circle(item, p, KEY_RADIUS, Color.WHITE)
		RenderingServer.canvas_item_add_circle(item, p, KEY_RADIUS - 1.5, color)
	return true


## Draws the current point at current on overlay (inside its draw).
static func draw_current(overlay: Control, current: Vector2, color: Color) -> void:
	overlay.draw_circle(current, CURRENT_RADIUS + 1.5, Color(0, 0, 0, 0.45))
	overlay.draw_circle(current, CURRENT_RADIUS, Color(1.0, 0.95, 0.4))
	overlay.draw_arc(current, CURRENT_RADIUS, 0.0, TAU, 24, color, 2.0, true)


## Draws a Sketching curve's salient points (indices into points), numbered
## from 1 along the curve, so both curves' points can be told apart.
static func draw_salient(
	overlay: Control, points: PackedVector2Array, salient: PackedInt32Array, color: Color
) -> void:
	var font: Font = ThemeDB.fallback_font
	for n: int in salient.size():
		var p: Vector2 = points[salient[n]]
		var label: Vector2 = p + Vector2(8, -8)
		overlay.draw_circle(p, 7.0, Color(0, 0, 0, 0.6))
		overlay.draw_circle(p, 5.5, color)
		overlay.draw_string_outline(
			font, label, str(n + 1), HORIZONTAL_ALIGNMENT_LEFT, -1, 15, 4, Color.BLACK
		)
		overlay.draw_string(font, label, str(n + 1), HORIZONTAL_ALIGNMENT_LEFT, -1, 15, Color.WHITE)


## The distinct source times of every key of animation, sorted.
static func key_times(animation: Animation) -> PackedFloat64Array:
	var seen: Dictionary = {}
	for track: int in animation.get_track_count():
		for key: int in animation.track_get_key_count(track):
			seen[snappedf(animation.track_get_key_time(track, key), 1e-6)] = true
	var out: PackedFloat64Array = PackedFloat64Array(seen.keys())
	out.sort()
	return out


static func _tick(
	ticks: PackedVector2Array, screen: PackedVector2Array, times: PackedFloat64Array, t: float
) -> void:
	var p: Vector2 = ScreenPath.point_at(screen, times, t)
	var direction: Vector2 = (
		ScreenPath.point_at(screen, times, t + 1e-3) - ScreenPath.point_at(screen, times, t - 1e-3)
	)
	if direction.length_squared() < 1e-12:
		return
	var normal: Vector2 = direction.normalized().orthogonal() * TICK_HALF_LENGTH
	ticks.append(p - normal)
	ticks.append(p + normal)
