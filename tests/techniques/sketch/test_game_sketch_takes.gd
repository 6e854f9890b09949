extends "res://tests/runner/test_case.gd"
## The demo game's sketch takes recorded in its real window
## (tools/bench/data/game_sketch: the tutorial jump sketched after pauses of
## 0.02-0.6 s, the mouse reporting every report, also within the pixel it
## was pressed at), replayed as the game passed them, each keep the keys
## within a quarter frame on average: the hand set off within the report
## before its first report at the press pixel, where the stroke's pace,
## read from a press anywhere in that pixel, cannot place it.

const Takes := preload("res://tests/support/recorded_sketch_takes.gd")
## The mean key error the game's sketch trial aims for, in frames.
const QUARTER_FRAME: float = 0.25


func test_every_take_keeps_its_keys_within_a_quarter_frame() -> void:
	var path: Dictionary = Takes.json("path.json")
	var takes: int = 0
	for file: String in Takes.takes():
		takes += 1
		var errors: PackedFloat64Array = Takes.keys(path, Takes.json(file))
		assert_false(errors.is_empty(), "%s gave a map" % file)
		if errors.is_empty():
			continue
		var mean: float = 0.0
		for e: float in errors:
			mean += absf(e) / errors.size()
		assert_lt(mean, QUARTER_FRAME, "%s: mean key error (frames)" % file)
	assert_gt(takes, 5, "the recorded takes were read")
