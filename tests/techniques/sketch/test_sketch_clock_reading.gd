extends "res://tests/runner/test_case.gd"
## The sketch's timing does not depend on the clock's reading at the press:
## the demo game's sketch takes recorded in its real window
## (tools/bench/data/game_sketch), replayed with every time moved by a
## different reading of the clock, give the same keys. Reports on one
## clock land on ties (an event on the report of the one before, a gap of
## exactly three reports among single ones, the middle of a run halfway
## between two reports) that a rounding error decided either way.

const Takes := preload("res://tests/support/recorded_sketch_takes.gd")
## Where the game's clock may read at the press, in seconds.
const READINGS: Array[float] = [0.0, 0.001, 1.0, 8.0, 40.0, 60.0, 1000.0]
## Keys this close (frames) are the same key: the stroke's points are
## single-precision vectors, so a later clock moves them by a rounding
## error of their own.
const SAME_FRAMES: float = 1e-3


func test_every_take_times_the_same_whatever_the_clock_read() -> void:
	var path: Dictionary = Takes.json("path.json")
	var takes: int = 0
	for file: String in Takes.takes():
		takes += 1
		var trial: Dictionary = Takes.json(file)
		var first: PackedFloat64Array = Takes.keys(path, trial, READINGS[0])
		assert_false(first.is_empty(), "%s gave a map with the clock at 0" % file)
		for reading: float in READINGS.slice(1):
			var keys: PackedFloat64Array = Takes.keys(path, trial, reading)
			assert_eq(keys.size(), first.size(), "%s with the clock at %s s" % [file, reading])
			for k: int in mini(keys.size(), first.size()):
				assert_almost_eq(
					keys[k],
					first[k],
					SAME_FRAMES,
					"%s key %d with the clock at %s s" % [file, k, reading]
				)
	assert_gt(takes, 5, "the recorded takes were read")
