extends RefCounted
## Where the hand was at each event, from a pointer that reports whole
## pixels. The pointer reports a new position only once the hand has crossed
## into another pixel, at the first report after the crossing: a hand that
## moves a pixel or more every report is anywhere around the pixel it
## reports, but a slower one has only just crossed its edge. Taken as they
## are, a slow hand's positions run ahead of it by up to half a pixel, and
## where the feature moves slowly (a slow start, an ease into a key) half a
## pixel is a lot of time.


## True when every one of positions is a whole pixel: a pointer that reports
## whole pixels reports the hand's arrival somewhere up to a report after
## it, one that reports finer positions where it was.
static func are_whole(positions: PackedVector2Array) -> bool:
	for p: Vector2 in positions:
		if p != p.round():
			return false
	return true


## Each event's position (positions, whole pixels, at times; the pointer's
## report period) where the hand most likely was: along each axis that
## stepped one pixel, half a pixel back towards the edge crossed, less the
## part of a report the hand covers at its speed along that axis. The first
## event (the press) and events from before first_counted stay as reported.
static func hand_positions(
	positions: PackedVector2Array, times: PackedFloat64Array, first_counted: int, period: float
) -> PackedVector2Array:
	var out: PackedVector2Array = positions.duplicate()
	var n: int = positions.size()
	for axis: int in 2:
		# Indices of the events where this axis changed, in order.
		var changes: PackedInt32Array = PackedInt32Array()
		for i: int in range(maxi(1, first_counted), n):
			if positions[i][axis] != positions[i - 1][axis]:
				changes.append(i)
		for c: int in changes.size():
			var i: int = changes[c]
			var step: float = positions[i][axis] - positions[i - 1][axis]
			if absf(step) != 1.0:
				continue
			# The time the hand took for this pixel along the axis: since the
			# axis last changed, or for the first change, until the next one.
			var took: float = INF
			if c > 0:
				took = times[i] - times[changes[c - 1]]
			elif c + 1 < changes.size():
				took = times[changes[c + 1]] - times[i]
			var per_report: float = clampf(period / took, 0.0, 1.0) if took > 0.0 else 1.0
			out[i][axis] = positions[i][axis] - step * 0.5 * (1.0 - per_report)
	return out
