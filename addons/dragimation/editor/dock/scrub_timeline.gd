@tool
extends Control
## The Scrubbing timeline (paper 4.2): the animation's frame range as a bar
## with frame and key ticks and the playhead. Press on the bar and drag to the
## right at the pace you want; release retimes; Escape cancels.

const DragimationTool := preload("res://addons/dragimation/editor/dragimation_tool.gd")
const MARGIN: float = 10.0
const BAR_HEIGHT: float = 22.0

const PathOverlay := preload("res://addons/dragimation/view/path_overlay.gd")
const InputAccumulation := preload("res://addons/dragimation/techniques/input_accumulation.gd")

var _tool: DragimationTool
var _input: InputAccumulation = InputAccumulation.new()


func _init(tool: DragimationTool) -> void:
	_tool = tool
	custom_minimum_size = Vector2(160, 44)
	focus_mode = Control.FOCUS_CLICK
	tooltip_text = "Scrubbing: press on the bar and drag right at the pace you want."


## The bar's left and right ends, in this control's coordinates.
func bar_ends() -> Vector2:
	return Vector2(MARGIN, size.x - MARGIN)


# Input accumulation is off while the pointer is over the bar: the frame
# that handles a press may hold the first motions too, which Godot would
# otherwise merge into one before the press reached the scrub.
func _notification(what: int) -> void:
	if what == NOTIFICATION_MOUSE_ENTER:
		_input.set_held(true)
	elif what in [NOTIFICATION_MOUSE_EXIT, NOTIFICATION_PREDELETE]:
		_input.set_held(false)


func _process(_delta: float) -> void:
	if _tool.techniques.scrub.is_performing() or _tool.is_reviewing():
		queue_redraw()


# The tool routes the events to its Scrubbing controller; this only shows.
func _gui_input(event: InputEvent) -> void:
	var ends: Vector2 = bar_ends()
	if _tool.timeline_input(event, ends.x, ends.y, size.y):
		accept_event()
	if event is InputEventMouseButton or event is InputEventMouseMotion or event is InputEventKey:
		queue_redraw()


func _draw() -> void:
	var animation: Animation = _tool.get_animation()
	var ends: Vector2 = bar_ends()
	var top: float = (size.y - BAR_HEIGHT) / 2.0
	draw_rect(Rect2(ends.x, top, ends.y - ends.x, BAR_HEIGHT), Color(0.16, 0.17, 0.2))
	if animation == null or animation.length <= 0.0:
		return
	var length: float = animation.length
	var step: float = animation.step if animation.step > 0.0 else 1.0 / 30.0
	var frames: int = floori(length / step + 1e-6)
	var ticks: PackedVector2Array = PackedVector2Array()
	for f: int in frames + 1:
		var x: float = lerpf(ends.x, ends.y, f * step / length)
		var tall: float = 6.0 if f % 10 == 0 else 3.0
		ticks.append(Vector2(x, top + BAR_HEIGHT))
		ticks.append(Vector2(x, top + BAR_HEIGHT - tall))
	draw_multiline(ticks, Color(1, 1, 1, 0.35))
	for t: float in PathOverlay.key_times(animation):
		var x: float = lerpf(ends.x, ends.y, t / length)
		draw_rect(Rect2(x - 2.0, top + 2.0, 4.0, 8.0), Color(1.0, 0.55, 0.1))
	var head: float = lerpf(ends.x, ends.y, clampf(_tool.current_time() / length, 0.0, 1.0))
	draw_line(
		Vector2(head, top - 4.0), Vector2(head, top + BAR_HEIGHT + 4.0), Color(1.0, 0.95, 0.4), 2.0
	)
