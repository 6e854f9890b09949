extends RefCounted
## Whether a pointer reports whole pixels. Such a pointer reports a new
## position only once the hand has crossed into another pixel, at the first
## report after the crossing: a hand that moves a pixel or more every report
## is anywhere around the pixel it reports, but a slower one has only just
## crossed its edge, so where the feature moves slowly (a slow start, an ease
## into a key) its arrivals and departures are read from the pace instead.


## True when every one of positions is a whole pixel: a pointer that reports
## whole pixels reports the hand's arrival somewhere up to a report after
## it, one that reports finer positions where it was.
static func are_whole(positions: PackedVector2Array) -> bool:
	for p: Vector2 in positions:
		if p != p.round():
			return false
	return true
