extends "res://tests/runner/test_case.gd"
## The native time map through GDScript: the forward-only rule, finalizing,
## lookups and the saved-file form.

const Fixtures := preload("res://tests/support/fixtures.gd")


func test_records_and_finalizes() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	assert_eq(m.add(0.5, 100.0), OK)
	assert_eq(m.add(1.0, 100.25), OK)
	assert_eq(m.add(0.9, 100.5), ERR_INVALID_DATA, "source going back is refused")
	assert_has(m.get_error_message(), "backwards")
	assert_eq(m.add(1.1, 100.25), ERR_INVALID_DATA, "playback must advance")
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
	assert_eq(back.from_dictionary(JSON.parse_string(text)), OK, back.get_error_message())
	assert_eq(back.get_source(), m.get_source())
	assert_eq(back.get_playback(), m.get_playback())
	assert_almost_eq(back.playback_at(0.5), 0.1, 1e-12, "a hold plays when it is reached")


func test_rejects_malformed_files() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	var base: Dictionary = {
		"format": "dragimation-time-map", "version": 1, "source": [0.0, 1.0], "playback": [0.0, 1.0]
	}
	assert_eq(m.from_dictionary(base), OK, m.get_error_message())
	var cases: Dictionary = {
		"format": ["format", "nope"],
		"version": ["version", 2],
		"source": ["source", "text"],
		"playback": ["playback", null],
		'"source" entry 1 is not a number': ["source", [0.0, "1"]],
		'"playback" entry 0 is not a number': ["playback", [null, 1.0]],
		'"source" entry 0 is not a number': ["source", [true, 1.0]],
		'"playback" entry 1 is not a number': ["playback", [0.0, [1.0]]],
		'"source" entry 1 is not a number ': ["source", [0.0, {"t": 1.0}]],
		"room in a 32-bit float": ["playback", [0.0, 1e300]],
		"room in a 32-bit float ": ["source", [0.0, 3.5e38]],
		"negative": ["playback", [-6.0, 1.0]],
		"not strictly increase": ["playback", [0.0, 0.0]],
		"decrease": ["source", [1.0, 0.0]],
		"differ in length": ["source", [0.0, 1.0, 2.0]],
	}
	for expected: String in cases:
		var bad: Dictionary = base.duplicate()
		bad[cases[expected][0]] = cases[expected][1]
		assert_eq(m.from_dictionary(bad), ERR_INVALID_DATA, "rejects bad %s" % expected)
		assert_has(m.get_error_message(), expected.strip_edges())
	for version: Variant in [1.5, true, "1", null, [1]]:
		var bad: Dictionary = base.duplicate()
		bad["version"] = version
		assert_eq(m.from_dictionary(bad), ERR_INVALID_DATA, "rejects version %s" % [version])
		assert_has(m.get_error_message(), "must be the number 1")
	var one_as_float: Dictionary = base.duplicate()
	one_as_float["version"] = 1.0
	assert_eq(m.from_dictionary(one_as_float), OK, "JSON gives 1 as a float")
	var missing: Dictionary = base.duplicate()
	missing.erase("source")
	assert_ne(m.from_dictionary(missing), OK)
	assert_has(m.get_error_message(), "missing")
	assert_eq(m.get_source(), PackedFloat64Array([0.0, 1.0]), "a rejected file keeps the old map")


func test_json_text_with_wrong_types_is_refused() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	var texts: Array[String] = [
		'{"format":"dragimation-time-map","version":1,"source":[0,"1"],"playback":[0,1]}',
		'{"format":"dragimation-time-map","version":true,"source":[0,1],"playback":[0,1]}',
		'{"format":"dragimation-time-map","version":1,"source":[0,1],"playback":[0,true]}',
		'{"format":"dragimation-time-map","version":1,"source":{"a":0},"playback":[0,1]}',
		'{"format":"dragimation-time-map","version":1,"source":[0,1],"playback":[0,3.5e38]}',
	]
	for text: String in texts:
		assert_eq(m.from_dictionary(JSON.parse_string(text)), ERR_INVALID_DATA, text)
		assert_false(m.is_finalized(), "nothing read from " + text)


func test_nan_lookups_give_nan() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 2.0], [0.0, 0.5, 3.0])
	assert_true(is_nan(m.source_at(NAN)))
	assert_true(is_nan(m.playback_at(NAN)))
	var path: DragimationMotionPath = DragimationMotionPath.new()
	assert_eq(path.build_2d([0.0, 1.0], [Vector2.ZERO, Vector2(100, 0)], 1.0, 0.0), OK)
	assert_true(is_nan(path.arc_at_time(NAN)))


func test_error_message_describes_the_last_call_only() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	assert_eq(m.finalize(0.0, 1.0, 1.0), ERR_INVALID_DATA)
	assert_has(m.get_error_message(), "empty")
	assert_eq(m.get_error_message(), m.get_error_message(), "reading the message keeps it")
	assert_eq(m.add(0.0, 0.0), OK)
	assert_eq(m.get_error_message(), "", "a call that succeeds clears the message")
	assert_eq(m.add(1.0, 1.0), OK)
	assert_eq(m.finalize(0.0, 1.0, 1e308), ERR_INVALID_PARAMETER, "acting speed 1e308")
	assert_has(m.get_error_message(), "acting speed")
	assert_eq(m.finalize(0.0, 1.0, INF), ERR_INVALID_PARAMETER)
	assert_false(m.is_finalized())
	m.playback_at(0.5)
	assert_eq(m.get_error_message(), "", "any other call clears it")


func test_handle_scaling_refuses_mismatched_sizes() -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0], [0.0, 2.0])
	var old_times: PackedFloat64Array = PackedFloat64Array([0.0, 1.0])
	var new_times: PackedFloat64Array = PackedFloat64Array([0.0, 2.0])
	var scaled: PackedFloat64Array = m.scale_in_handles(
		old_times, new_times, PackedFloat64Array([-0.1, -0.2, -0.3])
	)
	assert_true(scaled.is_empty(), "no offsets returned for a mismatch")
	assert_has(m.get_error_message(), "one entry per key")
	assert_true(m.scale_out_handles(old_times, PackedFloat64Array([0.0]), old_times).is_empty())
	assert_has(m.get_error_message(), "one entry per key")
	scaled = m.scale_in_handles(old_times, new_times, PackedFloat64Array([-0.1, -0.2]))
	assert_eq(m.get_error_message(), "")
	assert_almost_eq(scaled[1], -0.4, 1e-12)


func test_the_non_decreasing_fit_pools_a_step_back_and_refuses_bad_lists() -> void:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	var at: PackedFloat64Array = PackedFloat64Array([0.0, 1.0, 2.0, 3.0, 4.0])
	var fitted: PackedFloat64Array = m.fit_non_decreasing(
		PackedFloat64Array([0.0, 1.0, 3.0, 1.0, 4.0]), at
	)
	assert_eq(m.get_error_message(), "")
	assert_eq(fitted.size(), 5)
	for i: int in range(1, fitted.size()):
		assert_true(fitted[i] >= fitted[i - 1], "never goes back (%d)" % i)
	assert_almost_eq(fitted[2], 1.0 + 1.0 / 1.5, 1e-12, "pooled: on the line between the centres")
	assert_eq(m.size(), 0, "the map itself is not used")
	assert_true(m.fit_non_decreasing(PackedFloat64Array([1.0]), at).is_empty())
	assert_has(m.get_error_message(), "differ in number")
	assert_true(
		m.fit_non_decreasing(PackedFloat64Array([NAN]), PackedFloat64Array([0.0])).is_empty()
	)
	assert_has(m.get_error_message(), "not a finite number")
