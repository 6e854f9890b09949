extends "res://tests/runner/test_case.gd"
## A pointer that reports every report of a moving hand, also within a pixel
## (Godot on X11 hands over each of a mouse's reports), is read at its own
## report period over the whole motion: the demo game's drag and sketch takes
## recorded in its real window (tools/bench/data; the XTest driver moved the
## mouse every 10 ms, each move handed over as an event, dozens of them a
## frame) bring every report, slow or fast, so the count of them between the
## frames' arrivals pins the period, which the stretches of fast motion alone
## left a percent or more astray, the events a report or more from when they
## were made by the end of the stroke.

const EventTiming := preload("res://addons/dragimation/techniques/event_timing.gd")
const DATA: String = "res://tools/bench/data"
## The driver's report period, s.
const DRIVER_PERIOD: float = 0.01
## How far from the driver's period the period read may be: a report or
## two's worth over a take's 230 reports (the frames' arrivals give the count
## to within a report at either end, more where a frame read its events
## well before it handled them).
const PERIOD_PART: float = 0.01
## How far the period read may be where one frame read its events well
## before it handled them: the other frames' arrivals still pin the count
## of reports between them to within a report over the take, so that frame
## alone does not tilt the period (drag take 5's last frame read its events
## about 14 ms early and had the period read 0.8 % long).
const LOADED_PART: float = 0.005
## How far a take's events may spread about their lag behind the driver's
## moves (rms, s): a third of a report. Where one frame read its events well
## before it handled them, the grid that passes its windows at the least
## delay they all share turns to meet that frame and puts the run's events
## a few milliseconds astray at its ends (drag take 5 5.1 ms, take 8 4.2).
const SPREAD_S: float = 0.003


func test_the_sketch_takes_are_read_at_the_drivers_period() -> void:
	_check("game_sketch")


func test_the_drag_takes_are_read_at_the_drivers_period() -> void:
	_check("game_drag")


func test_one_loaded_frame_does_not_tilt_the_period() -> void:
	for folder: String in ["game_drag", "game_sketch"]:
		for file: String in _takes(folder):
			var timing: EventTiming = _timing(_json(DATA.path_join(folder).path_join(file)))
			assert_almost_eq(
				timing.period(),
				DRIVER_PERIOD,
				LOADED_PART * DRIVER_PERIOD,
				"%s %s: the period read" % [folder, file]
			)


func test_one_loaded_frame_does_not_turn_a_runs_grid() -> void:
	for folder: String in ["game_drag", "game_sketch"]:
		for file: String in _takes(folder):
			var trial: Dictionary = _json(DATA.path_join(folder).path_join(file))
			var sent: Array = trial.sent
			var timing: EventTiming = _timing(trial)
			var times: PackedFloat64Array = timing.times(timing.period())
			var lags: PackedFloat64Array = PackedFloat64Array()
			for i: int in range(1, mini(times.size(), sent.size() + 1)):
				lags.append(times[i] - float(sent[i - 1]))
			assert_gt(lags.size(), 100, "%s %s: the motions were timed" % [folder, file])
			var mean: float = 0.0
			for lag: float in lags:
				mean += lag / lags.size()
			var sq: float = 0.0
			for lag: float in lags:
				sq += (lag - mean) * (lag - mean)
			assert_lt(
				sqrt(sq / maxi(1, lags.size())),
				SPREAD_S,
				"%s %s: the events' spread about their lag (rms, s)" % [folder, file]
			)


func _check(folder: String) -> void:
	var takes: int = 0
	for file: String in _takes(folder):
		takes += 1
		var trial: Dictionary = _json(DATA.path_join(folder).path_join(file))
		var events: Array = trial.events
		var sent: Array = trial.sent
		var timing: EventTiming = _timing(trial)
		var period: float = timing.period()
		assert_almost_eq(
			period,
			DRIVER_PERIOD,
			PERIOD_PART * DRIVER_PERIOD,
			"%s %s: the period read" % [folder, file]
		)
		var times: PackedFloat64Array = timing.times(period)
		# Each motion is a move the driver sent, in order.
		assert_eq(events.size() - 2, sent.size(), "%s %s: a motion per move sent" % [folder, file])
		var worst: float = 0.0
		for i: int in range(1, mini(events.size() - 1, sent.size() + 1)):
			worst = maxf(worst, absf(times[i] - float(sent[i - 1])))
		assert_lt(
			worst, DRIVER_PERIOD, "%s %s: the farthest event from its move (s)" % [folder, file]
		)
	assert_gt(takes, 5, "the recorded takes were read")


# The recorded takes' file names in folder (under DATA).
func _takes(folder: String) -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	for file: String in DirAccess.get_files_at(DATA.path_join(folder)):
		if file.begins_with("trial_") and file.ends_with(".json"):
			out.append(file)
	return out


# A timing of the take's press, then every motion as the game handled it
# (the release last is left out, as the performances are given it).
func _timing(trial: Dictionary) -> EventTiming:
	var events: Array = trial.events
	var timing: EventTiming = EventTiming.new()
	for i: int in events.size() - 1:
		var e: Array = events[i]
		timing.add(e[1], int(e[2]), Vector2(e[3], e[4]), i > 0)
	return timing


func _json(file: String) -> Dictionary:
	var parsed: Variant = JSON.parse_string(FileAccess.get_file_as_string(file))
	return parsed if parsed is Dictionary else {}
