extends RefCounted
## Which part of the path a stroke times. A stroke that begins and ends near
## the path re-acts only the part between; one drawn away from it times the
## whole path.

const SalientPoints := preload("res://addons/dragimation/techniques/sketch/salient_points.gd")

## The first and last sample of the path the stroke times.
var samples: Vector2i = Vector2i(0, 0)

# The path's arc length at each sample.
var _arcs: PackedFloat64Array = PackedFloat64Array()


## Measures the path (its points on screen) along its arc.
func measure(points: PackedVector2Array) -> void:
	_arcs = PackedFloat64Array([0.0])
	for i: int in range(1, points.size()):
		_arcs.append(_arcs[i - 1] + points[i].distance_to(points[i - 1]))


## The whole path of sample_count samples.
func whole(sample_count: int) -> void:
	samples = Vector2i(0, maxi(0, sample_count - 1))


## Chooses the part for a stroke (its points, its salient points) that
## begins and ends within reach of the path (its points, all its salient
## points): it starts at the path's point nearest the stroke's first one
## (where the path passes there more than once, the pass that fits best),
## takes the path's next salient points, as many as the stroke has, and ends
## at the path's point nearest the stroke's last one before the salient point
## after those; within reach along the path of the path's start or end, it
## starts or ends there. Of the candidates, the one whose ends and salient
## points lie nearest the stroke's wins. Returns the path's salient points
## for the part (samples set), or all of them when no part fits (the whole
## path, as for a stroke drawn away from it).
func choose(
	path: PackedVector2Array,
	path_salient: PackedInt32Array,
	stroke: PackedVector2Array,
	stroke_salient: PackedInt32Array,
	reach: float
) -> PackedInt32Array:
	var n: int = path.size()
	whole(n)
	var chosen: PackedInt32Array = path_salient.duplicate()
	if n < 2 or stroke.size() < 2:
		return chosen
	var first: Vector2 = stroke[0]
	var last: Vector2 = stroke[stroke.size() - 1]
	var m: int = stroke_salient.size()
	var best_fit: float = INF
	for start: int in _passes_near(path, first, reach):
		var a: int = 0 if _arcs[start] <= reach else start
		var after: PackedInt32Array = PackedInt32Array()
		for k: int in path_salient:
			if k > a:
				after.append(k)
		if after.size() < m:
			continue
		var lo: int = (after[m - 1] + 1) if m > 0 else a + 1
		var hi: int = (after[m] - 1) if after.size() > m else n - 1
		var b: int = SalientPoints.nearest(path, last, lo, hi)
		if b < 0 or path[b].distance_to(last) > reach:
			continue
		if _arcs[n - 1] - _arcs[b] <= reach:
			b = n - 1
		var fit: float = first.distance_squared_to(path[a]) + last.distance_squared_to(path[b])
		for j: int in m:
			fit += stroke[stroke_salient[j]].distance_squared_to(path[after[j]])
		if fit < best_fit:
			best_fit = fit
			samples = Vector2i(a, b)
			chosen = after.slice(0, m)
	return chosen


# For each pass of the path within reach of at, the sample nearest it.
static func _passes_near(path: PackedVector2Array, at: Vector2, reach: float) -> PackedInt32Array:
	var found: PackedInt32Array = PackedInt32Array()
	var nearest: int = -1
	for i: int in path.size():
		var d: float = path[i].distance_to(at)
		if d <= reach:
			if nearest < 0 or d < path[nearest].distance_to(at):
				nearest = i
		elif nearest >= 0:
			found.append(nearest)
			nearest = -1
	if nearest >= 0:
		found.append(nearest)
	return found
