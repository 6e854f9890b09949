extends RefCounted
## The salient points of a sketch's two curves (the path and the stroke), as
## indices into each curve's points, and the edits an animator makes to fix
## the match: find one under the pointer, add, remove, move. Each curve's
## points lie strictly between its ends (a curve's ends are always matched).
## A curve is DragimationSketchPerformance.Which's number (PATH 0, STROKE 1).

var _lists: Array[PackedInt32Array] = [PackedInt32Array(), PackedInt32Array()]


## The salient points of curve.
func of(curve: int) -> PackedInt32Array:
	return _lists[curve]


## Replaces the salient points of curve.
func set_points(curve: int, list: PackedInt32Array) -> void:
	_lists[curve] = list


## The salient point of curve (its points: points) within radius of
## position: its number in of(curve), or -1.
func near(curve: int, points: PackedVector2Array, position: Vector2, radius: float) -> int:
	var best: int = -1
	var best_distance: float = radius
	for n: int in _lists[curve].size():
		var d: float = points[_lists[curve][n]].distance_to(position)
		if d <= best_distance:
			best = n
			best_distance = d
	return best


## Adds a salient point on curve at its point nearest to position (within
## radius), strictly between ends (the first and last index it may take).
## Returns its number, or -1 when the curve is not that near, the point is
## an end, or it is already salient.
func add(
	curve: int, points: PackedVector2Array, ends: Vector2i, position: Vector2, radius: float
) -> int:
	var index: int = nearest(points, position, ends.x, ends.y)
	if index < 0 or points[index].distance_to(position) > radius:
		return -1
	var list: PackedInt32Array = _lists[curve]
	if index == ends.x or index == ends.y or list.has(index):
		return -1
	var at: int = list.bsearch(index)
	list.insert(at, index)
	_lists[curve] = list
	return at


## Removes salient point number n of curve. False when there is none.
func remove(curve: int, n: int) -> bool:
	if n < 0 or n >= _lists[curve].size():
		return false
	_lists[curve].remove_at(n)
	return true


## Moves salient point number n of curve to the curve's point nearest to
## position, kept between its neighbours (and inside ends) so the order
## along the curve holds.
func move(
	curve: int, points: PackedVector2Array, ends: Vector2i, n: int, position: Vector2
) -> bool:
	var list: PackedInt32Array = _lists[curve]
	if n < 0 or n >= list.size():
		return false
	var lo: int = (list[n - 1] + 1) if n > 0 else ends.x + 1
	var hi: int = (list[n + 1] - 1) if n + 1 < list.size() else ends.y - 1
	var index: int = nearest(points, position, lo, hi)
	if index < 0:
		return false
	list[n] = index
	_lists[curve] = list
	return true


## The index of the point of points nearest position among lo..hi, or -1.
static func nearest(points: PackedVector2Array, position: Vector2, lo: int, hi: int) -> int:
	var best: int = -1
	var best_distance: float = INF
	for i: int in range(maxi(lo, 0), mini(hi, points.size() - 1) + 1):
		var d: float = points[i].distance_squared_to(position)
		if d < best_distance:
			best = i
			best_distance = d
	return best
