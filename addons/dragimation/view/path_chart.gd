extends RefCounted
## Draws a motion path as a PNG timing chart: the path, a tick at every frame
## (dense ticks read as slow), and the ends marked. A 3D path is seen along
## the axis it spans least.

const SIZE: Vector2i = Vector2i(800, 600)
const MARGIN: float = 40.0
const PATH_COLOR: Color = Color(1.0, 0.55, 0.1)


## Writes the chart to path as a PNG; refused with the write's error.
static func write(
	path: String, times: PackedFloat64Array, points: PackedVector3Array, frame_step: float
) -> DragimationOutcome:
	var err: Error = draw(times, points, frame_step).save_png(path)
	if err != OK:
		return DragimationOutcome.failed(err, "could not write %s (%s)" % [path, error_string(err)])
	return DragimationOutcome.ok()


## Draws the chart (the command line writes it with safe_write.gd).
static func draw(times: PackedFloat64Array, points: PackedVector3Array, frame_step: float) -> Image:
	var flat: PackedVector2Array = _flatten(points)
	var image: Image = Image.create(SIZE.x, SIZE.y, false, Image.FORMAT_RGBA8)
	image.fill(Color(0.13, 0.14, 0.17))
	var screen: PackedVector2Array = _fit(flat)
	for i: int in range(1, screen.size()):
		_line(image, screen[i - 1], screen[i], PATH_COLOR)
	if frame_step > 0.0 and times.size() > 1:
		var frames: int = floori(times[times.size() - 1] / frame_step + 1e-6)
		for f: int in frames + 1:
			var t: float = f * frame_step
			var p: Vector2 = _at(screen, times, t)
			var d: Vector2 = _at(screen, times, t + 1e-3) - _at(screen, times, t - 1e-3)
			if d.length_squared() > 1e-12:
				var n: Vector2 = d.normalized().orthogonal() * 6.0
				_line(image, p - n, p + n, Color.WHITE)
	_dot(image, screen[0], Color(0.4, 0.9, 0.4))
	_dot(image, screen[screen.size() - 1], Color(0.9, 0.4, 0.4))
	return image


static func _flatten(points: PackedVector3Array) -> PackedVector2Array:
	var lo: Vector3 = points[0]
	var hi: Vector3 = points[0]
	for p: Vector3 in points:
		lo = lo.min(p)
		hi = hi.max(p)
	var span: Vector3 = hi - lo
	var drop: int = 2
	if span.x <= span.y and span.x <= span.z:
		drop = 0
	elif span.y <= span.x and span.y <= span.z:
		drop = 1
	var out: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in points:
		match drop:
			0:
				out.append(Vector2(p.z, -p.y))
			1:
				out.append(Vector2(p.x, p.z))
			_:
				# 2D paths are in screen coordinates (y down); 3D has y up.
				out.append(Vector2(p.x, p.y if span.z == 0.0 else -p.y))
	return out


static func _fit(flat: PackedVector2Array) -> PackedVector2Array:
	var lo: Vector2 = flat[0]
	var hi: Vector2 = flat[0]
	for p: Vector2 in flat:
		lo = lo.min(p)
		hi = hi.max(p)
	var span: Vector2 = (hi - lo).max(Vector2(1e-6, 1e-6))
	var room: Vector2 = Vector2(SIZE) - Vector2(MARGIN, MARGIN) * 2.0
	var scale: float = minf(room.x / span.x, room.y / span.y)
	var offset: Vector2 = (Vector2(SIZE) - span * scale) / 2.0
	var out: PackedVector2Array = PackedVector2Array()
	for p: Vector2 in flat:
		out.append(offset + (p - lo) * scale)
	return out


static func _at(screen: PackedVector2Array, times: PackedFloat64Array, t: float) -> Vector2:
	var i: int = clampi(times.bsearch(t), 1, times.size() - 1)
	var span: float = times[i] - times[i - 1]
	var u: float = 0.0 if span <= 0.0 else clampf((t - times[i - 1]) / span, 0.0, 1.0)
	return screen[i - 1].lerp(screen[i], u)


static func _line(image: Image, a: Vector2, b: Vector2, color: Color) -> void:
	var steps: int = maxi(1, ceili(a.distance_to(b)))
	for s: int in steps + 1:
		var p: Vector2 = a.lerp(b, float(s) / steps)
		var x: int = roundi(p.x)
		var y: int = roundi(p.y)
		if x >= 0 and y >= 0 and x < SIZE.x and y < SIZE.y:
			image.set_pixel(x, y, color)


static func _dot(image: Image, c: Vector2, color: Color) -> void:
	for dy: int in range(-4, 5):
		for dx: int in range(-4, 5):
			if dx * dx + dy * dy <= 16:
				_line(image, c + Vector2(dx, dy), c + Vector2(dx, dy), color)
