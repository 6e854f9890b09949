extends "res://tests/runner/test_case.gd"
## A quick reaction is not lost: a pointer at a mouse's report rate with
## whole-pixel positions, its events delivered the way X11 and Godot deliver
## them (tests/support/pointer_model.gd) at editor frame rates of 5 to 144
## fps, with stalls of 50 to 400 ms at the press or mid-way and pauses of 0
## to 0.6 s after the press, through the drag's and the sketch's
## controllers: every key lands within a quarter of a 30 fps frame of the
## pointer's own clock. (The scrub does not hold it yet on a 260 px bar:
## docs/PRECISION.md.)

const Fixtures := preload("res://tests/support/fixtures.gd")
const PointerModel := preload("res://tests/support/pointer_model.gd")
const TargetTiming := preload("res://tests/support/target_timing.gd")
const StallMatrix := preload("res://tests/support/stall_matrix.gd")
const SOURCE_KEYS: Array[float] = StallMatrix.SOURCE_KEYS
const TARGET_KEYS: Array[float] = StallMatrix.TARGET_KEYS
const FRAME: float = 1.0 / 30.0
const TOLERANCE_FRAMES: float = 0.25
## Where the scrub's bar is, in the controller's coordinates.
const BAR: Rect2 = Rect2(10, 0, 260, 20)
## A sketch is drawn beside the path at this scale.
const SKETCH_SCALE: float = 0.7
const SKETCH_OFFSET: Vector2 = Vector2(60, 120)

var _root: Node
var _player: AnimationPlayer
var _path: Dictionary
var _maps: Array[DragimationTimeMap] = []


func before_each() -> void:
	_root = add_child_autofree(Fixtures.bouncing_ball_2d())
	_player = _root.get_node("Player")
	var ball: Node2D = _root.get_node("Ball")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(_player, &"bounce", ball)
	_path = {"times": sampled.times, "points": sampled.points}
	_maps.clear()


func test_a_drag_keeps_every_key_at_any_stall_pause_and_frame_rate() -> void:
	_check_all("drag")


func test_a_sketch_keeps_every_key_at_any_stall_pause_and_frame_rate() -> void:
	_check_all("sketch")


# Every case of the matrix for technique; each one that misses says which.
func _check_all(technique: String) -> void:
	var worst: float = 0.0
	var cases: int = 0
	var missed: PackedStringArray = PackedStringArray()
	for case: Dictionary in StallMatrix.cases():
		var error: float = _worst_key_error(technique, case.model, case.pause)
		cases += 1
		worst = maxf(worst, error)
		if not (error <= TOLERANCE_FRAMES):
			missed.append("%s: %.2f" % [case.name, error])
	assert_eq(cases, StallMatrix.count())
	assert_true(
		missed.is_empty(),
		(
			"%s: %d of %d cases miss (frames off, worst key): %s"
			% [technique, missed.size(), cases, "; ".join(missed)]
		)
	)
	print("  %s: worst key %.3f frames over %d cases" % [technique, worst, cases])


# The worst key's error, in 30 fps frames, of one performance of the target
# timing with technique, the pointer delivered by model, pause s after the
# press (INF when the performance gave no map).
func _worst_key_error(technique: String, model: PointerModel, pause: float) -> float:
	var controller: DragimationTechniqueController = _controller(technique)
	var hand: Callable = func(t: float) -> Vector2:
		var s: float = TargetTiming.source_at(maxf(0.0, t - pause), TARGET_KEYS, SOURCE_KEYS)
		return _input_at(technique, s)
	var events: Array[Dictionary] = model.deliver(hand, StallMatrix.acting(pause))
	var now: float = 40.0
	_maps.clear()
	for e: Dictionary in events:
		controller.pointer_event(_event(e), now + e.arrival, e.burst)
	if technique == "sketch":
		(controller as DragimationSketchController).apply()
	if _maps.size() != 1:
		return INF
	var worst: float = 0.0
	var start: float = _maps[0].playback_at(0.0)
	for i: int in SOURCE_KEYS.size():
		var got: float = _maps[0].playback_at(SOURCE_KEYS[i]) - start
		worst = maxf(worst, absf(got - TARGET_KEYS[i]) / FRAME)
	return worst


func _controller(technique: String) -> DragimationTechniqueController:
	var controller: DragimationTechniqueController
	match technique:
		"drag":
			controller = DragimationDragController.new()
		"scrub":
			controller = DragimationScrubController.new()
			(controller as DragimationScrubController).bar = BAR
		_:
			controller = DragimationSketchController.new()
	controller.set_target(_player, &"bounce")
	var screen: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in _path.points:
		screen.append(Vector2(p.x, p.y))
	controller.set_path(_path.times, screen, 2.0)
	controller.finished.connect(func(map: DragimationTimeMap) -> void: _maps.append(map))
	return controller


# Where the hand puts the pointer to show source time s with technique.
func _input_at(technique: String, s: float) -> Vector2:
	match technique:
		"scrub":
			return Vector2(
				lerpf(BAR.position.x, BAR.end.x, s / SOURCE_KEYS[-1]), BAR.get_center().y
			)
		"sketch":
			var start: Vector2 = _on_path(0.0)
			return start + (_on_path(s) - start) * SKETCH_SCALE + SKETCH_OFFSET
	return _on_path(s)


func _on_path(s: float) -> Vector2:
	var p: Vector3 = TargetTiming.world_at(_path, s)
	return Vector2(p.x, p.y)


func _event(e: Dictionary) -> InputEvent:
	if e.kind == "motion":
		var motion: InputEventMouseMotion = InputEventMouseMotion.new()
		motion.position = e.at
		return motion
	var button: InputEventMouseButton = InputEventMouseButton.new()
	button.button_index = MOUSE_BUTTON_LEFT
	button.pressed = e.kind == "press"
	button.position = e.at
	return button
