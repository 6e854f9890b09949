extends "res://tests/runner/test_case.gd"
## The one result type of the GDScript side: what ok() and failed() make,
## and that a refusal drops the value it carried.


func test_ok_carries_its_value() -> void:
	var plain: DragimationOutcome = DragimationOutcome.ok()
	assert_true(plain.is_ok())
	assert_eq(plain.error, OK)
	assert_eq(plain.message, "")
	assert_null(plain.value)
	var map: DragimationTimeMap = DragimationTimeMap.new()
	var given: DragimationOutcome = DragimationOutcome.ok(map)
	assert_true(given.is_ok())
	assert_eq(given.value, map, "the very object given")


func test_failed_carries_error_and_message_and_no_value() -> void:
	var refused: DragimationOutcome = DragimationOutcome.failed(ERR_INVALID_DATA, "bad keys")
	assert_false(refused.is_ok())
	assert_eq(refused.error, ERR_INVALID_DATA)
	assert_eq(refused.message, "bad keys")
	assert_null(refused.value)
	var was_ok: DragimationOutcome = DragimationOutcome.ok(PackedInt32Array([1, 2]))
	assert_eq(was_ok.refuse(ERR_DOES_NOT_EXIST, "gone"), was_ok, "refuse returns the outcome")
	assert_false(was_ok.is_ok())
	assert_null(was_ok.value, "a refused outcome gives nothing")


func test_a_subclass_is_an_outcome() -> void:
	var planned: DragimationRetimePlan = DragimationRetimer.plan(null, null)
	assert_true(planned is DragimationOutcome)
	assert_false(planned.is_ok())
	assert_ne(planned.message, "")


func test_with_context_puts_what_it_was_about_first_and_keeps_the_error() -> void:
	var refused: DragimationOutcome = DragimationOutcome.failed(ERR_FILE_CANT_WRITE, "disk full")
	var said: DragimationOutcome = refused.with_context("cannot write scene.tscn")
	assert_eq(said.error, ERR_FILE_CANT_WRITE, "the cause's error is kept")
	assert_eq(said.message, "cannot write scene.tscn: disk full")
	assert_eq(refused.message, "disk full", "the original is left as it was")
	var fine: DragimationOutcome = DragimationOutcome.ok(3)
	assert_eq(fine.with_context("anything"), fine, "a success passes through")
	assert_eq(fine.value, 3)
