extends "res://tests/runner/test_case.gd"
## One mouse acts take after take, and its report period does not change
## between them: what earlier performances showed of it
## (dragimation_pointer_clock.gd) times the next one. The takes are those
## recorded one after the other in the real editor beside bursts of load and
## in the demo game's window (tools/bench/data; the XTest driver moved the
## mouse every 10 ms): each take's range of periods holds the driver's, and
## a take read within what an earlier one showed lands where on its own it
## missed. A take with another pointer is timed as on its own.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const PointerModel := preload("res://tests/support/pointer_model.gd")
const RecordedScrubTake := preload("res://tools/bench/recorded_scrub_take.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
const DATA: String = "res://tools/bench/data"
## The driver's report period, s.
const DRIVER_PERIOD: float = 0.01
## The mean key error the windowed checks aim for, in frames.
const TARGET_FRAMES: float = 0.25


func test_every_recorded_take_allows_the_drivers_period() -> void:
	var takes: int = 0
	for folder: String in ["editor_scrub", "game_drag", "game_sketch"]:
		for name: String in _takes(folder):
			var trial: Dictionary = _json(folder, name)
			var timing: EventTiming = EventTiming.new()
			timing.along_bar = folder == "editor_scrub"
			var events: Array = trial.events
			for i: int in events.size() - 1:
				var e: Array = events[i]
				var at: Vector2 = Vector2(e[3], 0.0 if timing.along_bar else e[4])
				timing.add(e[1], int(e[2]), at, i > 0)
			var bounds: PackedFloat64Array = timing.period_bounds()
			takes += 1
			assert_eq(bounds.size(), 2, "%s %s pins a range of periods" % [folder, name])
			if bounds.size() == 2:
				assert_true(
					bounds[0] <= DRIVER_PERIOD and DRIVER_PERIOD <= bounds[1],
					(
						"%s %s allows %.4f-%.4f ms, the driver's 10 ms among them"
						% [folder, name, bounds[0] * 1000.0, bounds[1] * 1000.0]
					)
				)
	assert_eq(takes, 22)


func test_a_scrub_after_another_lands_within_a_quarter_frame_only_with_its_memory() -> void:
	var path: Dictionary = _json("editor_scrub", "path.json")
	var first: Dictionary = _json("editor_scrub", "trial_1.json")
	var later: Dictionary = _json("editor_scrub", "trial_6.json")
	var alone: float = _scrub_error(path, later, null)
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	_scrub_error(path, first, clock)
	assert_eq(clock.bounds().size(), 2, "the first take is remembered")
	var carried: float = _scrub_error(path, later, clock)
	assert_gt(alone, TARGET_FRAMES, "on its own the later take misses (frames)")
	assert_lt(carried, TARGET_FRAMES, "after the first take it lands (frames)")


func test_a_scrub_with_another_pointer_is_timed_as_on_its_own() -> void:
	var path: Dictionary = _json("editor_scrub", "path.json")
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	_scrub_error(path, _json("editor_scrub", "trial_1.json"), clock)
	var mouse: PackedFloat64Array = clock.bounds()
	assert_true(mouse.size() == 2 and mouse[0] <= DRIVER_PERIOD and DRIVER_PERIOD <= mouse[1])
	# A 125 Hz mouse then, its frames stalled once mid-way.
	var model: PointerModel = PointerModel.new()
	model.fps = 10.0
	model.stall_mid = 0.15
	model.stall_at = 1.05
	var events: Array[Dictionary] = StallMatrix.scrub_events(model, 0.05)
	var alone: PackedFloat64Array = _matrix_keys(events, null)
	var after: PackedFloat64Array = _matrix_keys(events, clock)
	assert_eq(alone.size(), StallMatrix.SOURCE_KEYS.size(), "the scrub gives a map")
	assert_eq(after, alone, "the keys come out as on its own")
	var other: PackedFloat64Array = clock.bounds()
	assert_true(
		other.size() == 2 and other[0] <= 1.0 / 125.0 and 1.0 / 125.0 <= other[1],
		"the memory starts again from the other pointer"
	)
	# Its range still reaches the first's (a few loaded frames pin it loosely),
	# but where it allows less than the first did it is kept: the two are not
	# overlapped.
	assert_lt(other[0], mouse[0], "and forgets the first")


func test_the_memory_keeps_what_every_performance_allows() -> void:
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	assert_true(clock.bounds().is_empty())
	clock.remember(PackedFloat64Array([0.0096, 0.0102]), 0.0099)
	clock.remember(PackedFloat64Array([0.0098, 0.0105]), 0.0101)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0098, 0.0102]))
	# Nothing pinned: nothing learned.
	clock.remember(PackedFloat64Array(), 0.01)
	clock.remember(PackedFloat64Array([NAN, 0.01]), 0.01)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0098, 0.0102]))
	# A range that overlaps, but far from what its own events read: another
	# pointer, pinned loosely.
	clock.remember(PackedFloat64Array([0.0075, 0.0099]), 0.008)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0075, 0.0099]))
	# One that does not overlap: from it alone.
	clock.remember(PackedFloat64Array([0.0102, 0.0104]), 0.0103)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0102, 0.0104]))
	assert_true(
		(
			DragimationPointerClock
			. overlap(clock.bounds(), PackedFloat64Array([0.0082, 0.009]))
			. is_empty()
		)
	)
	clock.forget()
	assert_true(clock.bounds().is_empty())


# The mean key error, in frames, of a take scrubbed along path as the dock's
# timeline passed it, through clock (null: none).
func _scrub_error(path: Dictionary, trial: Dictionary, clock: DragimationPointerClock) -> float:
	var scrub: DragimationScrubPerformance = RecordedScrubTake.set_up(path, clock)
	assert_not_null(scrub, "the take's scrub set up")
	if scrub == null:
		return INF
	var events: Array = trial.events
	var press: Array = events[0]
	assert_true(scrub.begin(press[3], press[1], int(press[2])))
	for e: Array in events.slice(1, events.size() - 1):
		scrub.motion(e[3], e[1], int(e[2]))
	var map: DragimationTimeMap = scrub.finish()
	if map == null:
		return INF
	var target: Array = trial.target
	var mean: float = 0.0
	for k: int in path.source_keys.size():
		mean += absf(map.playback_at(path.source_keys[k]) - target[k]) * path.fps
	return mean / path.source_keys.size()


# Where a scrub of the stall matrix's bar puts each key (empty: no map), the
# scrub handed clock (null: none).
func _matrix_keys(events: Array[Dictionary], clock: DragimationPointerClock) -> PackedFloat64Array:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.pointer_clock = clock
	assert_true(
		scrub.setup(
			StallMatrix.BAR.position.x, StallMatrix.BAR.end.x, 0.0, StallMatrix.SOURCE_KEYS[-1]
		)
	)
	StallMatrix.scrubbed(scrub, events)
	var map: DragimationTimeMap = scrub.finish()
	var out: PackedFloat64Array = PackedFloat64Array()
	if map != null:
		for s: float in StallMatrix.SOURCE_KEYS:
			out.append(map.playback_at(s))
	return out


func _takes(folder: String) -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	for file: String in DirAccess.get_files_at(DATA.path_join(folder)):
		if file.begins_with("trial_") and file.ends_with(".json"):
			out.append(file)
	out.sort()
	return out


func _json(folder: String, file: String) -> Dictionary:
	var text: String = FileAccess.get_file_as_string(DATA.path_join(folder).path_join(file))
	var parsed: Variant = JSON.parse_string(text)
	return parsed if parsed is Dictionary else {}
