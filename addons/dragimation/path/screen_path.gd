@tool
extends RefCounted
## A feature's motion path as a view shows it: the sampled screen points and
## the source time of each.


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
