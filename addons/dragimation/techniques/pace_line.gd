extends RefCounted
## The pace a hand acted over a few events: the line t = a + b s through
## their (source time, time) by least squares. Near where it set off or at a
## cusp of the path the pace is steady over a few events, so the line tells
## when the hand was at a source time no event shows well.


## [a, b] of the line through events from to to (exclusive) of at (times)
## and values (source times); NAN a with fewer than two events or a pace that
## does not move forward. (Doubles: the times are a clock's, which a Vector2's
## single precision would round by up to a millisecond.)
static func fit(
	at: PackedFloat64Array, values: PackedFloat64Array, from: int, to: int
) -> PackedFloat64Array:
	var count: int = to - from
	if count < 2:
		return PackedFloat64Array([NAN, NAN])
	var mean_s: float = 0.0
	var mean_t: float = 0.0
	for k: int in range(from, to):
		mean_s += values[k] / count
		mean_t += at[k] / count
	var ss: float = 0.0
	var st: float = 0.0
	for k: int in range(from, to):
		ss += (values[k] - mean_s) * (values[k] - mean_s)
		st += (values[k] - mean_s) * (at[k] - mean_t)
	if not (ss > 0.0 and st > 0.0 and is_finite(st / ss)):
		return PackedFloat64Array([NAN, NAN])
	return PackedFloat64Array([mean_t - st / ss * mean_s, st / ss])


## [a, b] of the line through at (times) and values (source times) by least
## squares, each event weighted by 1 / its spacing squared (spacing: how
## closely its time is known; empty: all alike); NAN a as [method fit].
static func fit_weighted(
	at: PackedFloat64Array, values: PackedFloat64Array, spacing: PackedFloat64Array
) -> PackedFloat64Array:
	var count: int = at.size()
	if count < 2:
		return PackedFloat64Array([NAN, NAN])
	var weights: PackedFloat64Array = PackedFloat64Array()
	var total: float = 0.0
	for k: int in count:
		var w: float = 1.0 / (spacing[k] * spacing[k]) if spacing.size() == count else 1.0
		weights.append(w)
		total += w
	var mean_s: float = 0.0
	var mean_t: float = 0.0
	for k: int in count:
		mean_s += weights[k] * values[k] / total
		mean_t += weights[k] * (at[k] - at[0]) / total
	var ss: float = 0.0
	var st: float = 0.0
	for k: int in count:
		ss += weights[k] * (values[k] - mean_s) * (values[k] - mean_s)
		st += weights[k] * (values[k] - mean_s) * (at[k] - at[0] - mean_t)
	if not (ss > 0.0 and st > 0.0 and is_finite(st / ss)):
		return PackedFloat64Array([NAN, NAN])
	return PackedFloat64Array([at[0] + mean_t - st / ss * mean_s, st / ss])
