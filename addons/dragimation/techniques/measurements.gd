extends RefCounted
## What a list of measured values (seconds, pixels) gives when some of them
## may be missing (not a number) or stray: the ones that are numbers, their
## sum, their middle.


## The finite ones of values, in order.
static func finite(values: PackedFloat64Array) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for v: float in values:
		if is_finite(v):
			out.append(v)
	return out


## The sum of values.
static func total(values: PackedFloat64Array) -> float:
	var sum: float = 0.0
	for v: float in values:
		sum += v
	return sum


## The middle of values (of an even count, the upper of the two middle
## ones); fallback when there are none.
static func median(values: PackedFloat64Array, fallback: float) -> float:
	if values.is_empty():
		return fallback
	var sorted: PackedFloat64Array = values.duplicate()
	sorted.sort()
	return sorted[sorted.size() / 2]
