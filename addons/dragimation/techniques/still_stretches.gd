extends RefCounted
## The stretches of a motion path where the feature stands still (two keys at
## one pose), and around each the source times in which a rest of the hand
## counts for it: a rest there gives the stretch the time rested.

## How far (px) a stretch of a path on screen may wander and still stand
## still: two keys at one pose project to one point, give or take rounding.
const STILL_PIXELS: float = 0.5
## How near (px) the still point the pointer counts as resting at it: the
## path is resampled every pixel and the fit lands within a few of the cursor.
const STILL_REACH: float = 4.0

# Four numbers per stretch: the first and last source time it stands still,
# and the earliest and latest source time a rest there counts for it.
var _spans: PackedFloat64Array = PackedFloat64Array()


## Finds the stretches of a path (source times, and points: a
## PackedVector2Array on screen or a PackedVector3Array in the world) where
## it stands still: samples within still_distance of the first for some
## time; a rest counts for a stretch where the path stays within reach of it.
func find(times: PackedFloat64Array, points: Variant, still_distance: float, reach: float) -> void:
	_spans = PackedFloat64Array()
	var n: int = mini(times.size(), points.size())
	var i: int = 0
	while i < n - 1:
		var j: int = i
		while j + 1 < n and points[j + 1].distance_to(points[i]) <= still_distance:
			j += 1
		if j > i and times[j] > times[i]:
			var lo: int = i
			while lo > 0 and points[lo - 1].distance_to(points[i]) <= reach:
				lo -= 1
			var hi: int = j
			while hi + 1 < n and points[hi + 1].distance_to(points[i]) <= reach:
				hi += 1
			_spans.append_array([times[i], times[j], times[lo], times[hi]])
		i = j + 1


## Forgets every stretch.
func clear() -> void:
	_spans = PackedFloat64Array()


## Widens the source times a rest counts in by reach on each side.
func widen(reach: float) -> void:
	for k: int in range(0, _spans.size(), 4):
		_spans[k + 2] -= reach
		_spans[k + 3] += reach


## How many stretches there are.
func count() -> int:
	return _spans.size() / 4


## Stretch number k: its first and last source time, and the earliest and
## latest source time a rest counts for it.
func stretch(k: int) -> PackedFloat64Array:
	return _spans.slice(4 * k, 4 * k + 4)


## The still stretch a rest at source time source counts for: its first and
## last source time, or empty where the feature does not stand still there.
func around(source: float) -> PackedFloat64Array:
	for k: int in range(0, _spans.size(), 4):
		if source >= _spans[k + 2] and source <= _spans[k + 3]:
			return _spans.slice(k, k + 2)
	return PackedFloat64Array()


## The source an event followed by a rest arrives at: the first pose of the
## still stretch it rests at (not before previous), so the rest is given to
## the stretch; otherwise s as recorded.
func arrival_at(s: float, previous: float) -> float:
	var still: PackedFloat64Array = around(s)
	return s if still.is_empty() else maxf(previous, minf(s, still[0]))


## The source a rest at source leaves from: the last pose of the still
## stretch it rests at, so the stretch plays for as long as the rest;
## otherwise the rest holds source.
func departure_from(source: float) -> float:
	var still: PackedFloat64Array = around(source)
	return source if still.is_empty() else maxf(source, still[1])
