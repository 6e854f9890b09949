extends RefCounted
## The check every test of a damaged or hand-edited kept timing makes: the
## record of a clip is refused when read, planned over, reset and its beats
## moved or reset, each saying that it is not valid, and neither the keys
## nor the record change.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const BeatEdits := preload("res://addons/dragimation/kept_timing/beat_edits.gd")
const TestCase := preload("res://tests/runner/test_case.gd")


## t asserts that the record of a (timed by m before) is refused everywhere;
## the read's message holds wanted too ("" for nothing more).
static func assert_refused(
	t: TestCase, a: Animation, m: DragimationTimeMap, label: String, wanted: String = ""
) -> void:
	var before: Array = Fixtures.dump(a)
	var record: Variant = (a.get_meta(DragimationTiming.META_KEY) as Dictionary).duplicate(true)
	var read: DragimationOutcome = DragimationTiming.read(a)
	t.assert_eq(read.error, ERR_INVALID_DATA, label + ": read")
	t.assert_has(read.message, "not valid", label)
	if not wanted.is_empty():
		t.assert_has(read.message, wanted, label)
	t.assert_eq(TimingPass.plan(a, m).error, ERR_INVALID_DATA, label + ": plan")
	t.assert_ne(TimingPass.reset_all(a).error, OK, label + ": Reset")
	t.assert_ne(BeatEdits.move_beat(a, 1, 0.4).error, OK, label + ": move a beat")
	t.assert_ne(BeatEdits.reset_beat(a, 1).error, OK, label + ": reset a beat")
	t.assert_eq(Fixtures.dump(a), before, label + ": nothing moved")
	t.assert_eq(a.get_meta(DragimationTiming.META_KEY), record, label + ": the record as it was")
