extends "res://tests/runner/test_case.gd"
## The ties between reports (EventTiming.SAME_REPORT, RestsAndStalls.SAME_TIME)
## hold at a clock far from zero: the demo game's recorded drag and sketch
## takes (tools/bench/data), replayed with the clock reading 40 to 10^6 s
## at the press (an editor open for days), give the keys they give at 0.

const DATA: String = "res://tools/bench/data"
## Where the game's clock may read at the press, in seconds.
const READINGS: Array[float] = [40.0, 1e4, 1e5, 1e6]
## Keys this close (frames) are the same key: at 10^6 s a time carries
## about 1e-10 s of rounding, the stroke's single-precision points their own.
const SAME_FRAMES: float = 1e-3
const PROXIMITY_PX: float = 32.0
const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
## A clock 12 days on (2^20 s), where a double carries its time to 2^-32 s:
## arrivals on that step are the same readings there as near zero.
const FAR_READING: float = 1048576.0
const READING_STEP: float = 1.0 / 4294967296.0


func test_the_drag_times_the_same_with_the_clock_far_from_zero() -> void:
	_check("game_drag", false)


func test_the_sketch_times_the_same_with_the_clock_far_from_zero() -> void:
	_check("game_sketch", true)


# The scrubs of the stall matrix, each event's arrival on READING_STEP, so
# the clock far from zero reads the same arrivals the one near it does:
# timed from the first event, the events are where they are near zero (to
# the rounding of the times given back), not a report elsewhere where the
# windows' sums lost their last digits.
func test_a_scrub_times_its_events_the_same_far_from_zero() -> void:
	var changed: PackedStringArray = PackedStringArray()
	for case: Dictionary in StallMatrix.cases():
		var events: Array[Dictionary] = StallMatrix.scrub_events(case.model, case.pause)
		var near: PackedFloat64Array = _scrub_times(events, 0.0)
		var far: PackedFloat64Array = _scrub_times(events, FAR_READING)
		var worst: float = 0.0
		for i: int in near.size():
			worst = maxf(worst, absf((far[i] - far[0]) - (near[i] - near[0])))
		if not (worst <= 1e-6):
			changed.append("%s: %.4f s" % [case.name, worst])
	assert_eq(changed.size(), 0, "times that change far from zero: " + "; ".join(changed))


# The times EventTiming gives a scrub's press and motions (the release
# left out, as the performance is given it), each arrival on READING_STEP
# plus reading.
func _scrub_times(events: Array[Dictionary], reading: float) -> PackedFloat64Array:
	var timing: EventTiming = EventTiming.new()
	timing.along_bar = true
	for e: Dictionary in events.slice(0, events.size() - 1):
		var arrival: float = roundf((e.arrival as float) / READING_STEP) * READING_STEP
		timing.add(reading + arrival, e.burst, Vector2(e.at.x, 0.0), e.kind == "motion")
	return timing.times(timing.period())


func _check(folder: String, sketched: bool) -> void:
	var dir: String = DATA.path_join(folder)
	var path: Dictionary = _json(dir.path_join("path.json"))
	var takes: int = 0
	for file: String in DirAccess.get_files_at(dir):
		if not (file.begins_with("trial_") and file.ends_with(".json")):
			continue
		takes += 1
		var trial: Dictionary = _json(dir.path_join(file))
		var first: PackedFloat64Array = _keys(path, trial, 0.0, sketched)
		assert_false(first.is_empty(), "%s %s gave a map with the clock at 0" % [folder, file])
		for reading: float in READINGS:
			var keys: PackedFloat64Array = _keys(path, trial, reading, sketched)
			assert_eq(keys.size(), first.size(), "%s %s at %s s" % [folder, file, reading])
			for k: int in mini(keys.size(), first.size()):
				assert_almost_eq(
					keys[k],
					first[k],
					SAME_FRAMES,
					"%s %s key %d at %s s" % [folder, file, k, reading]
				)
	assert_gt(takes, 5, "the recorded takes were read")


# Each key's signed error in frames of the take replayed with reading added
# to every time (empty: no map).
func _keys(
	path: Dictionary, trial: Dictionary, reading: float, sketched: bool
) -> PackedFloat64Array:
	var points: PackedVector2Array = PackedVector2Array()
	for p: Array in path.points:
		points.append(Vector2(p[0], p[1]))
	var times: PackedFloat64Array = PackedFloat64Array(path.times)
	var map: DragimationTimeMap = (
		_sketched(times, points, trial.events, reading, path.length)
		if sketched
		else _dragged(times, points, trial.events, reading, path.length)
	)
	var out: PackedFloat64Array = PackedFloat64Array()
	if map == null:
		return out
	for k: int in path.source_keys.size():
		out.append((map.playback_at(path.source_keys[k]) - path.target[k]) * path.fps)
	return out


# The sketch's map of the take's events (null: none).
func _sketched(
	times: PackedFloat64Array,
	points: PackedVector2Array,
	events: Array,
	reading: float,
	length: float
) -> DragimationTimeMap:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	var press: Array = events[0]
	if not sketch.setup(times, points):
		return null
	if not sketch.begin(Vector2(press[3], press[4]), press[1] + reading, int(press[2])):
		return null
	for e: Array in events.slice(1, events.size() - 1):
		sketch.motion(Vector2(e[3], e[4]), e[1] + reading, int(e[2]))
	if not sketch.end_stroke() or not sketch.is_matched():
		return null
	return sketch.finish(0.0, length)


# The drag's map of the take's events (null: none).
func _dragged(
	times: PackedFloat64Array,
	points: PackedVector2Array,
	events: Array,
	reading: float,
	length: float
) -> DragimationTimeMap:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.proximity_radius = PROXIMITY_PX
	var press: Array = events[0]
	if not drag.setup(times, points):
		return null
	if not drag.begin(Vector2(press[3], press[4]), 0.0, press[1] + reading, int(press[2])):
		return null
	for e: Array in events.slice(1, events.size() - 1):
		drag.motion(Vector2(e[3], e[4]), e[1] + reading, int(e[2]))
	return drag.finish(0.0, length)


func _json(file: String) -> Dictionary:
	var parsed: Variant = JSON.parse_string(FileAccess.get_file_as_string(file))
	return parsed if parsed is Dictionary else {}


func test_a_drag_and_a_sketch_at_1000_and_60_hz_time_the_same_far_from_zero() -> void:
	# A whole-pixel pointer easing along x, handed over by 60 fps frames
	# (the press frame late): the clock at 1e6 s gives the keys of 0 s.
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 201:
		times.append(i / 200.0)
		points.append(_eased(i / 200.0))
	for rate: float in [1000.0, 125.0, 60.0]:
		for sketched: bool in [false, true]:
			var first: PackedFloat64Array = _synthetic(times, points, rate, 0.0, sketched)
			var what: String = "%s at %s Hz" % ["sketch" if sketched else "drag", rate]
			assert_false(first.is_empty(), what + ": a map with the clock at 0")
			for reading: float in [1e5, 1e6]:
				var keys: PackedFloat64Array = _synthetic(times, points, rate, reading, sketched)
				assert_eq(keys.size(), first.size(), "%s at %s s" % [what, reading])
				for k: int in mini(keys.size(), first.size()):
					assert_almost_eq(
						keys[k], first[k], SAME_FRAMES, "%s key %d at %s s" % [what, k, reading]
					)


# The playback of source keys 0, 0.25 .. 1 of a drag or sketch along the
# eased path at report rate rate, the clock reading reading at the press,
# the hand setting off 0.1 s after it and taking 1.5 s (empty: no map).
func _synthetic(
	times: PackedFloat64Array,
	points: PackedVector2Array,
	rate: float,
	reading: float,
	sketched: bool
) -> PackedFloat64Array:
	var events: Array = [[1, 0.0, 0, points[0].x, points[0].y]]
	var frame: float = 1.0 / 60.0
	for k: int in range(1, roundi(1.5 * rate) + 1):
		var made: float = 0.1 + k / rate
		var at: Vector2 = _eased(minf(k / (1.5 * rate), 1.0)).round()
		var id: int = ceili(made / frame + 0.3)
		events.append([0, id * frame + 0.002, id, at.x, at.y])
	events.append([1, events[-1][1], events[-1][2], events[-1][3], events[-1][4]])
	var map: DragimationTimeMap = (
		_sketched(times, points, events, reading, 1.0)
		if sketched
		else _dragged(times, points, events, reading, 1.0)
	)
	var out: PackedFloat64Array = PackedFloat64Array()
	if map == null:
		return out
	for k: int in 5:
		out.append(map.playback_at(k / 4.0) * 30.0)
	return out


# Where the eased feature is at source s (0..1): smoothstep along x.
func _eased(s: float) -> Vector2:
	return Vector2(100.0 + 300.0 * s * s * (3.0 - 2.0 * s), 200.0)
