@tool
extends RefCounted
## The editor's three technique controllers (techniques/*/dragimation_*_controller.gd), set up
## from the editor settings before each performance, with one set of signals
## for the tool: what they say, what they refuse, and each time map with the
## controller that performed it (to put the scene back if the map is refused).

signal said(text: String, is_error: bool)
signal refused(text: String)
signal finished(map: DragimationTimeMap, controller: DragimationTechniqueController)

const Settings := preload("res://addons/dragimation/editor/settings.gd")

## Dragimation: the viewport's events while the technique is DRAG.
var drag: DragimationDragController = DragimationDragController.new()
## Scrubbing: the dock's timeline's events.
var scrub: DragimationScrubController = DragimationScrubController.new()
## Sketching: the viewport's events while the technique is SKETCH.
var sketch: DragimationSketchController = DragimationSketchController.new()


func _init() -> void:
	# One mouse acts all three in an editor session: what one technique's
	# performances show of its report period times the others' too.
	var clock: DragimationPointerClock = DragimationPointerClock.new()
	for controller: DragimationTechniqueController in [drag, scrub, sketch]:
		controller.pointer_clock = clock
		controller.said.connect(said.emit)
		controller.refused.connect(refused.emit)
	drag.finished.connect(_on_drag_finished)
	scrub.finished.connect(_on_scrub_finished)
	sketch.finished.connect(_on_sketch_finished)


## Points every controller at animation_name of player.
func set_target(player: AnimationPlayer, animation_name: StringName) -> void:
	for controller: DragimationTechniqueController in [drag, scrub, sketch]:
		controller.set_target(player, animation_name)


## Reads the editor settings into the controllers.
func configure() -> void:
	drag.k = Settings.value("k")
	drag.smoothing_sigma = Settings.value("smoothing_sigma_px")
	drag.proximity_radius = Settings.value("proximity_radius_px")
	sketch.threshold = Settings.value("sketch_threshold_px")
	sketch.part_reach = Settings.value("proximity_radius_px")
	for controller: DragimationTechniqueController in [drag, scrub, sketch]:
		controller.acting_speed = Settings.value("acting_speed")


## Sets up ahead what the next press of the drag and of the scrub needs
## (their performances on the path they were given, the scene pose's plan).
func prepare() -> void:
	drag.prepare()
	scrub.prepare()


## True while what prepare() made is there for the next press.
func is_prepared() -> bool:
	return drag.is_prepared() and scrub.is_prepared()


## The settings configure() gave the controllers, as one value to compare.
func settings() -> Array:
	return [drag.k, drag.smoothing_sigma, drag.proximity_radius, drag.acting_speed]


## True while a press is held or a performance runs.
func is_busy() -> bool:
	return drag.is_armed_or_dragging() or scrub.is_performing() or sketch.is_performing()


## Drops whatever is in progress; the scene goes back.
func cancel() -> void:
	drag.cancel()
	scrub.cancel()
	sketch.cancel()


## The source time a performance in progress shows, or NAN when none does.
func performed_time() -> float:
	if drag.is_dragging():
		return drag.get_source_time()
	if scrub.is_performing():
		return scrub.get_source_time()
	return NAN


func _on_drag_finished(map: DragimationTimeMap) -> void:
	finished.emit(map, drag)


func _on_scrub_finished(map: DragimationTimeMap) -> void:
	finished.emit(map, scrub)


func _on_sketch_finished(map: DragimationTimeMap) -> void:
	finished.emit(map, sketch)
