extends "res://tests/runner/test_case.gd"
## Snapping keys to frames keeps every key: where a frame is shorter than
## the gap Godot keeps between two keys (1e-5 of their time), snapped keys
## stay that gap apart instead of merging.

const Fixtures := preload("res://tests/support/fixtures.gd")


# Found by a reader of the change: late in a long clip a millisecond frame
# is shorter than the gap Godot keeps between two keys there (1e-5 of the
# time), so two keys snapped onto frames that close were merged into one
# (400 and 400.0041 s, 4.1 ms apart where Godot needs 4, halved and snapped:
# 200 and 200.002 s). Every key stays, on a frame, and it is undone exactly.
func test_a_fine_snap_late_in_a_long_clip_keeps_every_key() -> void:
	var a: Animation = Animation.new()
	a.length = 500.0
	a.step = 0.001
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "N:x")
	var authored: PackedFloat64Array = PackedFloat64Array([0.0, 400.0, 400.0041, 500.0])
	for i: int in authored.size():
		a.track_insert_key(t, authored[i], float(i))
	assert_eq(Fixtures.times(a, t), authored)
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 500.0], [0.0, 250.0])
	var result: DragimationRetimePlan = DragimationRetimer.retime(a, m, a.step)
	assert_true(result.is_ok(), result.message)
	assert_eq(a.track_get_key_count(t), authored.size(), "no key merged")
	var times: PackedFloat64Array = Fixtures.times(a, t)
	for k: int in range(1, times.size()):
		assert_true(times[k] - times[k - 1] >= 1e-5 * times[k], "key %d apart" % k)
		assert_eq(a.track_get_key_value(t, k), float(k), "key %d kept its value" % k)
	assert_true(DragimationRetimer.revert(a, result).is_ok())
	assert_eq(Fixtures.times(a, t), authored, "undone exactly")
