extends "res://tests/runner/test_case.gd"
## The retimer and the animation's "changed" signal.

const Fixtures := preload("res://tests/support/fixtures.gd")


# Animation emits "changed" at every key it inserts or removes; the retimer
# holds its signals while it writes, so a listener hears of a retime (and of
# its revert) once, and an animation whose signals were held stays held.
func test_a_retime_is_announced_once() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var heard: Array[int] = [0]
	a.changed.connect(func() -> void: heard[0] += 1)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 3.5])
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m)
	assert_true(result.is_ok(), result.message)
	assert_eq(heard[0], 1, "one changed for the retime")
	assert_false(a.is_blocking_signals())
	assert_true(DragimationRetimer.revert(a, result).is_ok())
	assert_eq(heard[0], 2, "one for the revert")
	a.set_block_signals(true)
	assert_true(DragimationRetimer.apply(a, result).is_ok())
	assert_true(a.is_blocking_signals(), "held signals stay held")
	assert_eq(heard[0], 2, "nothing heard while held")
