extends "res://tests/runner/test_case.gd"
## The native time map through GDScript: the forward-only rule, finalizing,
## lookups and the saved-file form.

const Fixtures := preload("res://tests/timing/fixtures.gd")


func test_records_and_finalizes() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	assert_true(m.add(0.5, 100.0))
	assert_true(m.add(1.0, 100.25))
	assert_false(m.add(0.9, 100.5), "source going back is refused")
	assert_has(m.get_error(), "backwards")
	assert_false(m.add(1.1, 100.25), "playback must advance")
	assert_eq(m.finalize(0.0, 2.0, 1.0), OK)
	assert_eq(m.get_source(), PackedFloat64Array([0.0, 0.5, 1.0, 2.0]))
	assert_eq(m.get_playback(), PackedFloat64Array([0.0, 0.5, 0.75, 1.75]))
	assert_almost_eq(m.playback_at(0.75), 0.625, 1e-12)
	assert_almost_eq(m.source_at(0.625), 0.75, 1e-12)


func test_dictionary_round_trip_through_json() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 0.5, 0.5, 2.0], [0.0, 0.1, 0.7, 3.0])
	assert_true(m.is_finalized())
	var text: String = JSON.stringify(m.to_dictionary())
	var back: DragimationTimeMap = DragimationTimeMap.new()
	assert_eq(back.from_dictionary(JSON.parse_string(text)), OK, back.get_error())
	assert_eq(back.get_source(), m.get_source())
	assert_eq(back.get_playback(), m.get_playback())
	assert_almost_eq(back.playback_at(0.5), 0.1, 1e-12, "a hold plays when it is reached")


func test_rejects_malformed_files() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	var base: Dictionary = {
		"format": "dragimation-time-map", "version": 1, "source": [0.0, 1.0], "playback": [0.0, 1.0]
	}
	assert_eq(m.from_dictionary(base), OK, m.get_error())
	var cases: Dictionary = {
		"format": ["format", "nope"],
		"version": ["version", 2],
		"source": ["source", "text"],
		"playback": ["playback", null],
		"not strictly increase": ["playback", [0.0, 0.0]],
		"decrease": ["source", [1.0, 0.0]],
		"differ in length": ["source", [0.0, 1.0, 2.0]],
	}
	for expected: String in cases:
		var bad: Dictionary = base.duplicate()
		bad[cases[expected][0]] = cases[expected][1]
		assert_ne(m.from_dictionary(bad), OK, "rejects bad %s" % expected)
		assert_has(m.get_error(), expected)
	var missing: Dictionary = base.duplicate()
	missing.erase("source")
	assert_ne(m.from_dictionary(missing), OK)
	assert_has(m.get_error(), "missing")
	assert_eq(m.get_source(), PackedFloat64Array([0.0, 1.0]), "a rejected file keeps the old map")
