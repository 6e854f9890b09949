extends RefCounted
## The benchmark's baseline: eq. 1 minimised over every sample ahead of the
## active point, written the plain way in GDScript.

var _points: PackedVector2Array
var _k: float
var _active: int = 0


func _init(points: PackedVector2Array, k: float) -> void:
	_points = points
	_k = k


## Moves the active sample for a cursor at p and returns its index.
func move(p: Vector2) -> int:
	var best: int = _active
	var best_d: float = INF
	var arc: float = 0.0
	for i: int in range(_active, _points.size()):
		if i > _active:
			arc += _points[i].distance_to(_points[i - 1])
		var d: float = sqrt(_points[i].distance_squared_to(p) + _k * _k * arc * arc)
		if d < best_d:
			best_d = d
			best = i
	_active = best
	return best
