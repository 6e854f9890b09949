extends "res://tests/runner/test_case.gd"
## Hostile input to the native drag projector and motion path: NaN, infinities
## and out-of-range settings are refused with an Error and a message (or
## answered with NaN), never clamped, turned into 0 or read out of bounds.


func test_path_lookups_answer_nan_with_nan() -> void:
	var path: DragimationMotionPath = DragimationMotionPath.new()
	assert_eq(path.build_2d([0.0, 1.0], [Vector2.ZERO, Vector2(100, 0)], 1.0, 0.0), OK)
	assert_true(is_nan(path.arc_at_time(NAN)))
	assert_true(is_nan(path.time_at(NAN)))
	assert_eq(path.arc_at_time(INF), 100.0)
	assert_eq(
		path.build_2d([0.0, 1.0], [Vector2.ZERO, Vector2(100, 0)], NAN, 0.0), ERR_INVALID_PARAMETER
	)
	assert_has(path.get_error_message(), "spacing")
	assert_eq(
		path.build_2d([0.0, 1.0], [Vector2.ZERO, Vector2(100, 0)], 1.0, INF), ERR_INVALID_PARAMETER
	)
	assert_has(path.get_error_message(), "sigma")


func test_huge_smoothing_builds_a_path() -> void:
	var times: PackedFloat64Array = PackedFloat64Array()
	var points: PackedVector2Array = PackedVector2Array()
	for i: int in 2001:
		times.append(i / 100.0)
		points.append(Vector2(i, 100.0 * absf(sin(i * 0.01))))
	var path: DragimationMotionPath = DragimationMotionPath.new()
	assert_eq(path.build_2d(times, points, 1.0, 1e9), OK, path.get_error_message())
	var smoothed: PackedVector3Array = path.get_projection_points()
	assert_eq(smoothed.size(), path.get_sample_count())
	assert_eq(Vector2(smoothed[0].x, smoothed[0].y), points[0], "the ends stay")
	for p: Vector3 in smoothed:
		assert_true(p.is_finite())


func test_projector_refuses_bad_k_and_radius() -> void:
	var projector: DragimationDragProjector = DragimationDragProjector.new()
	assert_eq(
		projector.set_path_2d(
			PackedFloat64Array([0.0, 1.0]),
			PackedVector2Array([Vector2.ZERO, Vector2(100, 0)]),
			1.0,
			0.0
		),
		OK
	)
	assert_eq(projector.set_k(0.7), OK)
	for k: float in [INF, -INF, NAN, -1.0, 1e308]:
		assert_eq(projector.set_k(k), ERR_INVALID_PARAMETER, "k %s refused" % k)
		assert_has(projector.get_error_message(), "k must be")
		assert_almost_eq(projector.get_k(), 0.7, 0.0, "a refused k keeps the previous one")
	assert_eq(projector.begin(Vector2(500, 500), NAN, 0.0), ERR_INVALID_PARAMETER)
	assert_false(projector.is_active(), "a NaN radius starts no drag")
	assert_eq(projector.begin(Vector2.ZERO, 24.0, NAN), ERR_INVALID_PARAMETER)
	assert_eq(projector.begin(Vector2(NAN, 0), 24.0, 0.0), ERR_INVALID_PARAMETER)
	assert_eq(projector.begin(Vector2(0, 300), 24.0, 0.0), FAILED)
	assert_has(projector.get_error_message(), "not near")
	assert_eq(projector.begin(Vector2.ZERO, 24.0, 0.0), OK)
	assert_eq(projector.get_error_message(), "")
	assert_true(projector.is_active())
