extends RefCounted
## How finely an acted map is known, and the map kept within it: the events'
## sources stray from the timing fitted through them by the pointer's noise
## (its jitter, its whole pixels, a hand's tremor), so a bend of the map
## finer than that noise is the pointer's, not the animator's. Keeping such
## bends grows the kept timing with the pointer's rate and times no key
## better; a pointer that moves exactly keeps its map as it is.

const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const TimingCodec := preload("res://addons/dragimation/kept_timing/timing_codec.gd")
## The most a map kept within the noise moves a key by (s of playback): a
## thirtieth of a frame at 30 fps, finer than any timing an animator sees.
const MOST: float = 0.001
## The share of the noise (in playback) a map is kept within: half, so the
## map stays well inside the spread of the events it was acted with.
const SHARE: float = 0.5
## The least noise (s of source) jitter() reads as the pointer's: a fit
## that strays from what the events showed by less, from one event to the
## next, does so by its own rounding (its band, the path's samples, a hand
## that cuts the path's corners), finer than any key could show (MOST).
const LEAST: float = MOST
## The events a run of spread() holds: enough to show the noise, few
## enough that going back once leaves most runs as they were.
const BLOCK: int = 32


## How far values strayed from fitted: the root mean square over each run
## of BLOCK events, the median of those (0 when they are the same or
## empty). The median, because a hand that goes back along the path on
## purpose strays from the fit over the stretch it went back, which is the
## animator's doing, not the pointer's noise; noise is in every run.
static func spread(values: PackedFloat64Array, fitted: PackedFloat64Array) -> float:
	if values.is_empty():
		return 0.0
	var runs: PackedFloat64Array = PackedFloat64Array()
	var count: int = maxi(1, values.size() / BLOCK)
	for r: int in count:
		var from: int = r * values.size() / count
		var to: int = (r + 1) * values.size() / count
		var sum: float = 0.0
		for i: int in range(from, to):
			sum += (values[i] - fitted[i]) * (values[i] - fitted[i])
		runs.append(sqrt(sum / (to - from)))
	runs.sort()
	return runs[runs.size() / 2]


## How far shown (what each event showed) strayed from fitted (a fit of
## the whole performance made of them) from one event to the next: the
## root mean square of the change of shown minus fitted from each event to
## the next, over each run of BLOCK events, divided by the square root of
## two (a jitter of its own at each event changes by that much more), the
## median of those runs (0 when they are the same, fewer than two or the
## median is below LEAST). From
## one event to the next, because a hand that strays from the fit on
## purpose (going back along the path, cutting a corner) strays smoothly,
## which a pointer's noise does not.
static func jitter(shown: PackedFloat64Array, fitted: PackedFloat64Array) -> float:
	if shown.size() < 2:
		return 0.0
	var steps: PackedFloat64Array = PackedFloat64Array()
	var zero: PackedFloat64Array = PackedFloat64Array()
	for i: int in range(1, shown.size()):
		steps.append(((shown[i] - fitted[i]) - (shown[i - 1] - fitted[i - 1])) / sqrt(2.0))
		zero.append(0.0)
	var strayed: float = spread(steps, zero)
	return strayed if strayed >= LEAST else 0.0


## The playback tolerance (s) map (finalized) is known within when its
## events' sources strayed by noise (s of source, spread()): SHARE of that
## noise in playback at the map's mean pace, at most MOST.
static func tolerance(map: DragimationTimeMap, noise: float) -> float:
	var source: PackedFloat64Array = map.get_source()
	var playback: PackedFloat64Array = map.get_playback()
	if source.size() < 2 or not source[-1] > source[0] or not noise > 0.0:
		return 0.0
	var pace: float = (playback[-1] - playback[0]) / (source[-1] - source[0])
	return minf(MOST, SHARE * noise * pace)


## map (finalized) kept within tolerance(map, noise) of itself (its fewest
## tuples that stay within it, TimeMapOps.simplify), its first and last
## tuples exactly as they were (the clip's ends); map itself when there is
## no noise. The outcome's value is the map.
static func keep_known(map: DragimationTimeMap, noise: float) -> DragimationOutcome:
	var within: float = tolerance(map, noise)
	if within <= 0.0:
		return DragimationOutcome.ok(map)
	var kept: DragimationOutcome = TimeMapOps.simplify(map, within)
	if not kept.is_ok():
		return kept
	var simple: DragimationTimeMap = kept.value
	var source: PackedFloat64Array = simple.get_source()
	var playback: PackedFloat64Array = simple.get_playback()
	var acted_source: PackedFloat64Array = map.get_source()
	var acted_playback: PackedFloat64Array = map.get_playback()
	source[0] = acted_source[0]
	playback[0] = acted_playback[0]
	source[-1] = acted_source[-1]
	playback[-1] = acted_playback[-1]
	var exact: DragimationTimeMap = DragimationTimeMap.new()
	var err: Error = exact.from_dictionary(TimingCodec.map_data(source, playback))
	if err == OK and _ends_within(exact, map, within):
		return DragimationOutcome.ok(exact)
	# The ends put back bent a chord beside them out of the tolerance (or out
	# of order): the map's own tuples, none rounded, keep within it.
	var own: DragimationTimeMap = DragimationTimeMap.new()
	err = own.from_dictionary(map.to_dictionary())
	if err == OK:
		err = own.simplify(within, 0.0)
	if err != OK:
		return DragimationOutcome.failed(err, own.get_error_message())
	return DragimationOutcome.ok(own)


# Whether simple stays within tolerance of map over its first and last chords
# (the ones its ends, put back, moved), at every tuple of either there (a
# hold plays its start in both).
static func _ends_within(
	simple: DragimationTimeMap, map: DragimationTimeMap, within: float
) -> bool:
	var kept: PackedFloat64Array = simple.get_source()
	var source: PackedFloat64Array = map.get_source()
	var at: PackedFloat64Array = PackedFloat64Array([kept[0], kept[1], kept[-2], kept[-1]])
	var i: int = 0
	while i < source.size() and source[i] <= kept[1]:
		at.append(source[i])
		i += 1
	var j: int = source.size() - 1
	while j >= i and source[j] >= kept[-2]:
		at.append(source[j])
		j -= 1
	for x: float in at:
		if not absf(simple.playback_at(x) - map.playback_at(x)) <= within:
			return false
	return true
