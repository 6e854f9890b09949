@tool
extends RefCounted
## Scrubbing in the editor (paper 4.2): drives a DragimationScrubPerformance
## from the dock's timeline, seeks the scene live, and hands the time map to
## the tool, so it retimes, undoes and reviews like Dragimation.

var _tool: RefCounted
var _scrub: DragimationScrubPerformance
var _start_time: float = 0.0


func _init(tool: RefCounted) -> void:
	_tool = tool
	_tool.scrubber = weakref(self)


## Starts at screen x on a timeline whose x0..x1 show the whole animation.
## False (with the tool's message set) when there is nothing to scrub.
func begin(x: float, x0: float, x1: float) -> bool:
	_tool._stop_review()
	var animation: Animation = _tool.get_animation()
	if animation == null:
		_tool._refuse_action("Select an animated node and pick an animation to scrub.")
		return false
	var problem: String = DragimationRetimer.check_editable(animation)
	if not problem.is_empty():
		_tool._refuse_action(problem)
		return false
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.acting_speed = _tool.Settings.value("acting_speed")
	if (
		not scrub.setup(x0, x1, 0.0, animation.length)
		or not scrub.begin(x, _tool.clock.call(), _tool.burst.call())
	):
		_tool._refuse_action(scrub.error)
		return false
	_start_time = _tool.current_time()
	_scrub = scrub
	_tool.player.assigned_animation = _tool.animation_name
	_tool.player.seek(scrub.get_source_time(), true)
	return true


## Moves the playhead to screen x (forward only); the scene follows.
func move(x: float) -> void:
	if is_scrubbing():
		_tool.player.seek(_scrub.motion(x, _tool.clock.call(), _tool.burst.call()), true)


## Ends and retimes by the scrub.
func end() -> void:
	if not is_scrubbing():
		return
	var map: DragimationTimeMap = _scrub.finish()
	if map == null:
		_tool._say("Nothing was retimed: %s" % _scrub.error, false)
		_tool.player.seek(_start_time, true)
		return
	_tool.apply_map(map, _start_time)


## Drops the scrub; the scene goes back to where it was.
func cancel() -> void:
	if is_scrubbing():
		_scrub.cancel()
		_tool.player.seek(_start_time, true)
		_tool._say("Scrub cancelled; nothing changed.", false)


## True while the playhead is being dragged.
func is_scrubbing() -> bool:
	return _scrub != null and _scrub.is_active()


## The source time the playhead shows.
func get_source_time() -> float:
	return _scrub.get_source_time() if _scrub != null else 0.0
