extends "res://tests/runner/test_case.gd"
## A hostile reader's attacks on the pointer clock (dragimation_pointer_clock.gd):
## what one performance remembers of the pointer's report period lives on
## into every later one, so a session of performances in any order
## (cancelled part-way, a press with no motion, one whose press time is not
## a number, one read at a clock of 10^6 s, a sketch whose apply fails and is
## retried, the pointer's period drifting a percent either way) must leave
## no memory that times a later take worse than it is timed on its own by
## more than a twentieth of a frame; a pointer changed mid-session (125 Hz,
## 1000 Hz, a 60 Hz tablet, and back) is timed as on its own and the memory
## starts again from it; the same events remembered again change nothing.
## The takes are those recorded with one mouse in the real editor and the
## demo game (tools/bench/data), the other pointers the pointer model's
## (tests/support/pointer_model.gd). A pointer 3-4 % off the one remembered
## reads its period at the memory's edge (SAME_POINTER is measured from that
## edge, and a misread stroke strays as far): its first two takes are timed
## there, but the memory starts again from it once it pulled two in a row
## the same way, where it kept them there for good.

## How one performance of a session is acted.
enum Act { PLAIN, SLOWER, FASTER, HUGE_CLOCK, CANCELLED, PRESS_ONLY, NAN_PRESS, RETRIED }

const PointerModel := preload("res://tests/support/pointer_model.gd")
const RecordedScrubTake := preload("res://tools/bench/recorded_scrub_take.gd")
const PressReports := preload("res://tests/support/press_reports.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const DATA: String = "res://tools/bench/data"
const FOLDERS: Array[String] = ["editor_scrub", "game_drag", "game_sketch"]
## How much worse than on its own a take may be timed after others, in
## frames of its mean key error: a fifth of the quarter frame the windowed
## checks aim for.
const MARGIN_FRAMES: float = 0.05
## How many performances one session acts.
const SESSION: int = 300

# How much slower a SLOWER act's pointer reports than the recorded mouse.
var _slower: float = 1.01
var _paths: Dictionary = {}
# [folder, trial] of every recorded take.
var _takes: Array = []


func before_each() -> void:
	super()
	if not _takes.is_empty():
		return
	for folder: String in FOLDERS:
		_paths[folder] = _json(folder, "path.json")
		var names: PackedStringArray = PackedStringArray()
		for file: String in DirAccess.get_files_at(DATA.path_join(folder)):
			if file.begins_with("trial_") and file.ends_with(".json"):
				names.append(file)
		names.sort()
		for file: String in names:
			_takes.append([folder, _json(folder, file), file.get_basename()])


func test_no_take_is_timed_worse_after_a_random_session_than_on_its_own() -> void:
	assert_eq(_takes.size(), 22)
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 12
	var session: Array[Vector2i] = []
	for i: int in SESSION:
		session.append(Vector2i(rng.randi() % _takes.size(), rng.randi() % Act.size()))
	var alone: Dictionary = {}
	var bad: int = _first_worse(session, alone)
	var kinds: Dictionary = {}
	for step: Vector2i in session:
		kinds[step.y] = true
	assert_eq(kinds.size(), Act.size(), "the session acts every kind of performance")
	if bad < 0:
		assert_true(true, "no take timed worse than alone")
		return
	var shortest: Array[Vector2i] = _shrunk(session.slice(0, bad + 1), alone)
	fail_test("a take timed worse after %s than alone" % [_named(shortest)])


func test_a_pointer_changed_mid_session_is_timed_as_on_its_own() -> void:
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	for take: Array in _takes:
		_acted(take, Act.PLAIN, clock)
	assert_eq(clock.bounds().size(), 2, "the recorded mouse is remembered")
	# A 125 Hz mouse, a 1000 Hz one, a 60 Hz tablet, and back, each twice.
	for rate: float in [125.0, 1000.0, 60.0, 125.0, 1000.0, 125.0]:
		for fps: float in [10.0, 30.0]:
			var model: PointerModel = PointerModel.new()
			model.report_rate = rate
			model.fps = fps
			var before: PackedFloat64Array = clock.bounds()
			var events: Array[Dictionary] = model.deliver(
				_drag_hand(), PressReports.TARGET_KEYS[-1]
			)
			var own: PackedFloat64Array = _model_drag(events, null)
			var with: PackedFloat64Array = _model_drag(events, clock)
			assert_eq(own.size(), PressReports.SOURCE_KEYS.size(), "%d Hz gives a map" % rate)
			assert_eq(with, own, "%d Hz at %d fps: its keys as on its own" % [rate, fps])
			var kept: PackedFloat64Array = clock.bounds()
			if rate > 500.0:
				# Its whole-pixel reports pin no period: nothing learned.
				assert_eq(kept, before, "%d Hz: the memory as it was" % rate)
			else:
				assert_true(
					kept.size() == 2 and kept[0] <= 1.0 / rate and 1.0 / rate <= kept[1],
					"%d Hz at %d fps: the memory is its own (%s)" % [rate, fps, kept]
				)
	# Back to the recorded mouse: each take as on its own or better.
	for take: Array in _takes:
		var own: float = _acted(take, Act.PLAIN, null)
		var with: float = _acted(take, Act.PLAIN, clock)
		assert_lt(with, own + MARGIN_FRAMES, "%s back on the first mouse (frames)" % take[0])


func test_a_remembered_performance_repeated_changes_nothing() -> void:
	# A sketch whose apply fails is remembered, resumed and remembered again
	# when it is retried: the same events, the same memory.
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	_acted(_takes[0], Act.PLAIN, clock)
	var before: DragimationPointerClock = DragimationPointerClock.new()
	before.remember(clock.bounds(), (clock.bounds()[0] + clock.bounds()[1]) / 2.0)
	for take: Array in _takes:
		if take[0] == "game_sketch":
			_acted(take, Act.PLAIN, before)
			_acted(take, Act.RETRIED, clock)
	assert_eq(clock.bounds(), before.bounds(), "a retried sketch leaves what one apply leaves")


# The index of the first plain-timed step of session (take, act) whose take
# is timed worse through the session's clock than alone by more than
# MARGIN_FRAMES (-1: none). alone caches each (take, act)'s error alone.
func _first_worse(session: Array[Vector2i], alone: Dictionary) -> int:
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	for i: int in session.size():
		var step: Vector2i = session[i]
		var with: float = _acted(_takes[step.x], step.y, clock)
		var kept: PackedFloat64Array = clock.bounds()
		if kept.size() == 2 and not (is_finite(kept[0]) and is_finite(kept[1])):
			return i
		if is_nan(with):
			continue
		if not alone.has(step):
			alone[step] = _acted(_takes[step.x], step.y, null)
		if with > alone[step] + MARGIN_FRAMES:
			return i
	return -1


# The shortest sequence found ending in session's last step that still
# times it worse than alone: each earlier step dropped where that keeps it.
func _shrunk(session: Array[Vector2i], alone: Dictionary) -> Array[Vector2i]:
	var out: Array[Vector2i] = session.duplicate()
	var i: int = 0
	while i < out.size() - 1:
		var fewer: Array[Vector2i] = out.duplicate()
		fewer.remove_at(i)
		if _first_worse(fewer, alone) == fewer.size() - 1:
			out = fewer
		else:
			i += 1
	return out


func _named(session: Array[Vector2i]) -> String:
	var parts: PackedStringArray = PackedStringArray()
	for step: Vector2i in session:
		parts.append("%s %s %s" % [_takes[step.x][0], _takes[step.x][2], Act.keys()[step.y]])
	return ", ".join(parts)


# Acts take (as act says) through clock (null: none): the mean key error,
# in frames, of the map it gives (INF: none; NAN: the act gives no map to
# weigh, as a cancelled one).
func _acted(take: Array, act: int, clock: DragimationPointerClock) -> float:
	var folder: String = take[0]
	var trial: Dictionary = take[1]
	var path: Dictionary = _paths[folder]
	var scale: float = 1.0
	if act == Act.SLOWER:
		scale = _slower
	elif act == Act.FASTER:
		scale = 0.99
	var shift: float = 1e6 if act == Act.HUGE_CLOCK else 0.0
	var events: Array = []
	var t0: float = trial.events[0][1]
	for e: Array in trial.events.slice(0, trial.events.size() - 1):
		var c: Array = e.duplicate()
		c[1] = t0 + shift + (e[1] - t0) * scale
		events.append(c)
	if act == Act.NAN_PRESS:
		events[0][1] = NAN
	if act == Act.CANCELLED:
		events = events.slice(0, events.size() / 2)
	elif act == Act.PRESS_ONLY:
		events = events.slice(0, 1)
	var map: DragimationTimeMap = null
	if folder == "editor_scrub":
		map = _scrubbed(path, events, clock, act)
	elif folder == "game_drag":
		map = _dragged(path, events, clock, act)
	else:
		map = _sketched(path, events, clock, act)
	if act in [Act.CANCELLED, Act.PRESS_ONLY, Act.NAN_PRESS]:
		return NAN
	if map == null:
		return INF
	var target: Array = trial.get("target", path.get("target", []))
	var mean: float = 0.0
	for k: int in path.source_keys.size():
		var got: float = map.playback_at(path.source_keys[k])
		mean += absf((got - target[k] * scale) * path.fps) / path.source_keys.size()
	return mean


func _scrubbed(
	path: Dictionary, events: Array, clock: DragimationPointerClock, act: int
) -> DragimationTimeMap:
	var scrub: DragimationScrubPerformance = RecordedScrubTake.set_up(path, clock)
	assert_not_null(scrub, "the take's scrub set up")
	if scrub == null:
		return null
	scrub.begin(events[0][3], events[0][1], int(events[0][2]))
	for e: Array in events.slice(1):
		scrub.motion(e[3], e[1], int(e[2]))
	if act == Act.CANCELLED:
		scrub.cancel()
		return null
	return scrub.finish()


func _dragged(
	path: Dictionary, events: Array, clock: DragimationPointerClock, act: int
) -> DragimationTimeMap:
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.pointer_clock = clock
	drag.proximity_radius = 32.0
	assert_true(drag.setup(PackedFloat64Array(path.times), _points(path)))
	drag.begin(Vector2(events[0][3], events[0][4]), 0.0, events[0][1], int(events[0][2]))
	for e: Array in events.slice(1):
		drag.motion(Vector2(e[3], e[4]), e[1], int(e[2]))
	if act == Act.CANCELLED:
		drag.cancel()
		return null
	return drag.finish(0.0, path.length)


func _sketched(
	path: Dictionary, events: Array, clock: DragimationPointerClock, act: int
) -> DragimationTimeMap:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	sketch.pointer_clock = clock
	assert_true(sketch.setup(PackedFloat64Array(path.times), _points(path)))
	sketch.begin(Vector2(events[0][3], events[0][4]), events[0][1], int(events[0][2]))
	for e: Array in events.slice(1):
		sketch.motion(Vector2(e[3], e[4]), e[1], int(e[2]))
	if act == Act.CANCELLED:
		sketch.cancel()
		return null
	if not (sketch.end_stroke() and sketch.is_matched()):
		sketch.cancel()
		return null
	if act == Act.RETRIED:
		# Applied over an empty range: the map cannot be finalized, the
		# stroke stays, and is applied again.
		assert_null(sketch.finish(path.length, 0.0), "the first apply fails")
		assert_true(sketch.has_stroke(), "the stroke stays to be applied again")
	return sketch.finish(0.0, path.length)


func _drag_hand() -> Callable:
	return func(t: float) -> Vector2:
		return PressReports.at(
			TargetTiming.source_at(t, PressReports.TARGET_KEYS, PressReports.SOURCE_KEYS)
		)


# Where a drag of the press-reports path by events (pointer_model.gd's) puts
# each key, through clock (null: none; empty: no map).
func _model_drag(events: Array[Dictionary], clock: DragimationPointerClock) -> PackedFloat64Array:
	var along: Array = PressReports.path()
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.pointer_clock = clock
	drag.proximity_radius = 32.0
	assert_true(drag.setup(along[0], along[1]))
	for e: Dictionary in events:
		if e.kind == "press":
			assert_true(drag.begin(e.at, 0.0, 40.0 + e.arrival, e.burst))
		elif e.kind == "motion":
			drag.motion(e.at, 40.0 + e.arrival, e.burst)
	var map: DragimationTimeMap = drag.finish(0.0, PressReports.SOURCE_KEYS[-1])
	var out: PackedFloat64Array = PackedFloat64Array()
	if map != null:
		for s: float in PressReports.SOURCE_KEYS:
			out.append(map.playback_at(s))
	return out


func _points(path: Dictionary) -> PackedVector2Array:
	var points: PackedVector2Array = PackedVector2Array()
	for p: Array in path.points:
		points.append(Vector2(p[0], p[1]))
	return points


func _json(folder: String, file: String) -> Dictionary:
	var text: String = FileAccess.get_file_as_string(DATA.path_join(folder).path_join(file))
	var parsed: Variant = JSON.parse_string(text)
	return parsed if parsed is Dictionary else {}


func test_a_pointer_four_percent_slower_is_timed_as_on_its_own_from_its_third_take() -> void:
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	for take: Array in _takes:
		_acted(take, Act.PLAIN, clock)
	# Another pointer, 4 % slower than the recorded mouse (96 Hz against
	# 100), acts the sketch takes: its own reading lies within SAME_POINTER
	# of the memory's edge, so the first takes are read at that edge; the
	# memory must not keep them there.
	_slower = 1.04
	var n: int = 0
	for take: Array in _takes:
		if take[0] != "game_sketch":
			continue
		var with: float = _acted(take, Act.SLOWER, clock)
		var own: float = _acted(take, Act.SLOWER, null)
		n += 1
		if n >= 3:
			assert_lt(
				with,
				own + MARGIN_FRAMES,
				"%s, the pointer's take %d: as on its own (frames)" % [take[2], n]
			)
	assert_eq(n, 8)


func test_the_memory_starts_again_when_it_pulls_two_readings_the_same_way() -> void:
	var mouse: PackedFloat64Array = PackedFloat64Array([0.0098, 0.0102])
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	clock.remember(mouse, 0.01)
	# Read 2 % above the memory's longest period, then 2.4 % below its
	# shortest: misread strokes, either way; the memory keeps narrowing.
	clock.remember(PackedFloat64Array([0.0099, 0.0106]), 0.0104)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0099, 0.0102]))
	clock.remember(PackedFloat64Array([0.0094, 0.0101]), 0.00966)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0099, 0.0101]))
	# Above it twice in a row: another pointer, remembered from its own.
	clock.remember(PackedFloat64Array([0.0100, 0.0107]), 0.0103)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0100, 0.0101]))
	clock.remember(PackedFloat64Array([0.0099, 0.0108]), 0.0104)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0099, 0.0108]))
	# Then read within it: kept where they overlap, as before.
	clock.remember(PackedFloat64Array([0.0101, 0.0110]), 0.0104)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0101, 0.0108]))
	clock.forget()
	clock.remember(mouse, 0.01)
	clock.remember(PackedFloat64Array([0.0099, 0.0106]), 0.0104)
	assert_eq(clock.bounds(), PackedFloat64Array([0.0099, 0.0102]), "forget() forgets the pull")
