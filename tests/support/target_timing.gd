@tool
extends RefCounted
## What the tests' scripted performers share: the source time a target timing
## shows at a playback instant, and where a sampled path is at a source time.


## The source time shown at playback time p when keys at source times
## source_keys play at target_keys (linear between keys).
static func source_at(p: float, target_keys: Array[float], source_keys: Array[float]) -> float:
	for i: int in range(1, target_keys.size()):
		if p <= target_keys[i]:
			var u: float = (p - target_keys[i - 1]) / (target_keys[i] - target_keys[i - 1])
			return lerpf(source_keys[i - 1], source_keys[i], u)
	return source_keys[-1]


## The point of a sampled path (anything with "times" and "points") at
## source time t.
static func world_at(path: Variant, t: float) -> Vector3:
	var times: PackedFloat64Array = path.times
	var points: PackedVector3Array = path.points
	var i: int = clampi(times.bsearch(t), 1, times.size() - 1)
	var u: float = clampf((t - times[i - 1]) / (times[i] - times[i - 1]), 0.0, 1.0)
	return points[i - 1].lerp(points[i], u)
