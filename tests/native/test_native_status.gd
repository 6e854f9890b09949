extends "res://tests/runner/test_case.gd"
## The native classes' refusals come from the core's status: each call
## returns the Godot Error its status maps to and get_error_message() the
## core's sentence, and a refused setting keeps the previous value.

const LINE_TIMES: PackedFloat64Array = [0.0, 1.0]
const LINE_POINTS: PackedVector2Array = [Vector2.ZERO, Vector2(100, 0)]


func test_a_drag_refused_says_why() -> void:
	var projector: DragimationDragProjector = DragimationDragProjector.new()
	assert_eq(projector.begin(Vector2.ZERO, 24.0, 0.0), ERR_UNCONFIGURED)
	assert_eq(projector.get_error_message(), "no motion path to drag along")
	assert_eq(projector.set_path_2d(LINE_TIMES, LINE_POINTS, 1.0, 0.0), OK)
	for start: float in [INF, -INF, NAN]:
		assert_eq(projector.begin(Vector2(100, 0), 24.0, start), ERR_INVALID_PARAMETER)
		assert_eq(projector.get_error_message(), "the start time is not a finite number")
	assert_eq(projector.begin(Vector2(NAN, 0), 24.0, NAN), ERR_INVALID_PARAMETER)
	assert_eq(projector.get_error_message(), "the press is not a finite point")
	assert_eq(projector.begin(Vector2.ZERO, -1.0, 0.0), ERR_INVALID_PARAMETER)
	assert_has(projector.get_error_message(), "proximity radius")
	assert_eq(projector.begin(Vector2(50, 3), 24.0, 0.5), OK)
	assert_true(projector.is_active())
	assert_eq(projector.begin(Vector2.ZERO, 24.0, 0.5), FAILED)
	assert_eq(projector.get_error_message(), "the press was not near the feature")
	assert_false(projector.is_active(), "a refused press ends the drag before it")


func test_a_fit_rounding_out_of_range_is_refused_and_kept() -> void:
	var projector: DragimationDragProjector = DragimationDragProjector.new()
	assert_eq(projector.set_fit_rounding(16.0), OK)
	for pixels: float in [NAN, -INF, INF, -1.0, 1e6 + 1.0]:
		assert_eq(projector.set_fit_rounding(pixels), ERR_INVALID_PARAMETER, "%s refused" % pixels)
		assert_eq(projector.get_error_message(), "the fit rounding must be a length from 0 to 1e6")
		assert_eq(projector.get_fit_rounding(), 16.0, "a refused rounding keeps the previous one")
	assert_eq(projector.set_fit_rounding(0.0), OK)
	assert_eq(projector.get_error_message(), "")


func test_a_sketch_refused_says_why() -> void:
	var matcher: DragimationSketchMatcher = DragimationSketchMatcher.new()
	var bump: PackedVector2Array = [Vector2.ZERO, Vector2(10, 10), Vector2(20, 0)]
	for threshold: float in [NAN, -1.0, INF]:
		assert_eq(matcher.find_salient_points(bump, threshold), PackedInt32Array())
		assert_has(matcher.get_error_message(), "threshold must be a finite number, 0 or more")
	assert_eq(matcher.find_salient_points(bump, 0.0), PackedInt32Array([1]))
	assert_eq(matcher.get_error_message(), "")
	var times: PackedFloat64Array = [0.0, 1.0, 2.0]
	var playback: PackedFloat64Array = matcher.match(
		times, bump, PackedInt32Array([-1]), times, bump, PackedInt32Array([1])
	)
	assert_eq(playback, PackedFloat64Array())
	assert_eq(matcher.get_error_message(), "a salient point index is negative")
	playback = matcher.match(times, bump, PackedInt32Array([1]), times, bump, PackedInt32Array([1]))
	assert_eq(playback, times, "the same curve and pace give the same times")
	assert_eq(matcher.get_error_message(), "")
