extends RefCounted
## The pointer's report clock through the grids of every run of fast events
## (event_timing.gd): one run pins the period to a part of a frame over its
## length, which a second away adds up to several milliseconds; runs far
## apart pin it far closer.

const PaceLine := preload("res://addons/dragimation/techniques/pace_line.gd")


## The line through the reports of every grid of grids (each [first report,
## period, events]), each grid's first report the whole number of periods
## from the longest grid's that is nearest, where that line's period is
## within search (a part of it) of the longest grid's and it keeps each
## grid's reports within a quarter period of that grid; otherwise the
## longest grid. Returns [a report's time, the period].
static func joint(grids: Array[PackedFloat64Array], search: float) -> PackedFloat64Array:
	var best: PackedFloat64Array = grids[0]
	for grid: PackedFloat64Array in grids:
		if grid[2] > best[2]:
			best = grid
	var fallback: PackedFloat64Array = PackedFloat64Array([best[0], best[1]])
	var offsets: PackedFloat64Array = PackedFloat64Array()
	var ticks: PackedFloat64Array = PackedFloat64Array()
	var at: PackedFloat64Array = PackedFloat64Array()
	for grid: PackedFloat64Array in grids:
		var offset: float = roundf((grid[0] - best[0]) / best[1])
		offsets.append(offset)
		for i: int in int(grid[2]):
			ticks.append(offset + i)
			at.append(grid[0] + grid[1] * i)
	var line: PackedFloat64Array = PaceLine.fit(at, ticks, 0, ticks.size())
	if is_nan(line[0]) or absf(line[1] - best[1]) > search * best[1]:
		return fallback
	for g: int in grids.size():
		var grid: PackedFloat64Array = grids[g]
		for i: float in [0.0, grid[2] - 1.0]:
			var own: float = grid[0] + grid[1] * i
			if absf(line[0] + line[1] * (offsets[g] + i) - own) > 0.25 * best[1]:
				return fallback
	return PackedFloat64Array([line[0], line[1]])
