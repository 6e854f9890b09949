extends RefCounted
## The events one performance recorded, in order: when each arrived and in
## which frame (timed by event_timing.gd), where the pointer was, the source
## time it showed, and whether it counts. The press counts, then every event
## from the first one away from the press: those before are the pause after
## the press, which costs nothing.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")

var _timing: EventTiming = EventTiming.new()
# What earlier performances with this pointer showed of its report period
# (null: nothing carried from one performance to the next).
var _clock: DragimationPointerClock = null
# Whether these events were added to the clock (remember).
var _remembered: bool = false
var _sources: PackedFloat64Array = PackedFloat64Array()
# The source each event showed before a fit replaced it (empty: none did).
var _shown: PackedFloat64Array = PackedFloat64Array()
var _counts: Array[bool] = []
var _positions: PackedVector2Array = PackedVector2Array()
var _moving: bool = false
# What the events' timing gives, worked out once for the events as they are
# (a finish asks for the period and the times several times over; each is
# a pass over every burst): NAN and empty until asked, forgotten when an
# event comes.
var _period: float = NAN
var _times: PackedFloat64Array = PackedFloat64Array()


## Whether the pointer moves along a straight bar whose source is linear in x
## (a scrub's timeline; event_timing.gd along_bar). Kept across start().
func set_along_bar(along: bool) -> void:
	_timing.along_bar = along
	_forget_timing()


## Hands over what earlier performances with this pointer showed of its
## report period (null: none); the next start() reads it, and
## [method remember] adds these events to it. Kept across start().
func set_pointer_clock(clock: DragimationPointerClock) -> void:
	_clock = clock


## Adds what these events show of the pointer's report period to the clock
## set_pointer_clock handed over (nothing without one), once between two
## start()s: a sketch whose apply failed ends again when it is retried, with
## the same events, and the clock counts each performance once.
func remember() -> void:
	if _clock != null and not _remembered:
		_remembered = true
		# Its own reading, not the one within what was carried: the clock
		# tells from it whether this was its pointer, and which way what it
		# carried pulled it.
		_clock.remember(_timing.period_bounds(), _timing.own_period())


## Forgets every event and starts with the press: the source it showed, when
## it arrived, in which frame burst (-1: its time is exact) and where.
func start(source: float, arrival: float, burst: int, at: Vector2) -> void:
	_timing.clear()
	# What the pointer showed before this performance; this one's own events
	# are added when it ends.
	_timing.carried = _clock.bounds() if _clock != null else PackedFloat64Array()
	_remembered = false
	_sources = PackedFloat64Array()
	_shown = PackedFloat64Array()
	_counts = []
	_positions = PackedVector2Array()
	_moving = false
	add(source, arrival, burst, at)
	_counts[0] = true


## Records one event after the press, the pointer at screen position at.
func add(source: float, arrival: float, burst: int, at: Vector2) -> void:
	_timing.add(arrival, burst, at, not _positions.is_empty())
	_forget_timing()
	_moving = _moving or (not _positions.is_empty() and at != _positions[0])
	_sources.append(source)
	_counts.append(_moving)
	_positions.append(at)


## How many events (the press included) were recorded.
func size() -> int:
	return _sources.size()


## The source time each event showed.
func sources() -> PackedFloat64Array:
	return _sources


## The source time event i showed.
func source(i: int) -> float:
	return _sources[i]


## Replaces every event's source time (values: one per event), as a fit of
## the whole performance gives them; shown: what each event showed itself,
## unfitted (one per event; empty: no fit, shown() is then empty).
func set_sources(
	values: PackedFloat64Array, shown: PackedFloat64Array = PackedFloat64Array()
) -> void:
	_shown = shown if shown.size() == values.size() else PackedFloat64Array()
	_sources = values


## The source time each event showed itself, before a fit of the whole
## performance (set_sources) replaced it: how far the fit is from these is
## the pointer's noise. Empty when no fit replaced them.
func shown() -> PackedFloat64Array:
	return _shown if _shown.size() == _sources.size() else PackedFloat64Array()


## Replaces event i's source time.
func set_source(i: int, value: float) -> void:
	_sources[i] = value


## Where the pointer was at each event.
func positions() -> PackedVector2Array:
	return _positions


## True when event i counts (the press, or an event from the first motion on).
func counts(i: int) -> bool:
	return _counts[i]


## The events after the press that count (from the first one away from it).
func counted() -> PackedInt32Array:
	var picked: PackedInt32Array = PackedInt32Array()
	for i: int in range(1, _counts.size()):
		if _counts[i]:
			picked.append(i)
	return picked


## The first event that counts after the press (size() when none does).
func first_counted() -> int:
	for i: int in range(1, _counts.size()):
		if _counts[i]:
			return i
	return _counts.size()


## The pointer's event period, in seconds (event_timing.gd).
func period() -> float:
	if is_nan(_period):
		_period = _timing.period()
	return _period


## True when the pointer reports every report of a moving hand, also within
## a pixel (event_timing.gd).
func each_report() -> bool:
	return _timing.each_report()


## Which events' times are known only loosely (event_timing.gd).
func loose() -> Array[bool]:
	return _timing.loose(period())


## The window each event's burst happened in, as far as the frames show
## (event_timing.gd windows): [after, by, spacing] by event: after the
## burst before's arrival (after frames with no event, a frame before its
## own), by its own, and that window over its events (at least the period:
## a slow hand's events are placed over it to about that). NAN (spacing the
## period) for events with their own exact times (no window).
func burst_windows() -> Array[PackedFloat64Array]:
	var p: float = period()
	var bounds: Array[PackedFloat64Array] = _timing.windows(p)
	var after: PackedFloat64Array = PackedFloat64Array()
	var by: PackedFloat64Array = PackedFloat64Array()
	var spacing: PackedFloat64Array = PackedFloat64Array()
	var first: int = 0
	for i: int in bounds[1].size():
		if i > 0 and bounds[1][i] != bounds[1][i - 1]:
			first = i
		var timed: bool = bounds[0][i] < bounds[1][i]
		after.append(bounds[1][i] - bounds[2][i] if timed else NAN)
		by.append(bounds[1][i] if timed else NAN)
		spacing.append(p)
		if timed:
			# The events of one burst share its arrival.
			var n: int = first
			while n < bounds[1].size() and bounds[1][n] == bounds[1][first]:
				n += 1
			spacing[i] = maxf(p, bounds[2][i] / (n - first))
	return [after, by, spacing]


## Each event's estimated time at the pointer's event period.
func times() -> PackedFloat64Array:
	if _times.size() != _sources.size():
		_times = _timing.times(period())
	return _times


# The events changed: their timing is worked out again when asked.
func _forget_timing() -> void:
	_period = NAN
	_times = PackedFloat64Array()
