@tool
extends "res://addons/dragimation/plugin.gd"
## Test-only (tests/windowed/overlay_lag.sh, through lag_probe.gd): the
## Dragimation plugin with its 2D editor callbacks timed. Each call of the
## 2D input and draw callbacks and of _process runs the plugin's own code
## (super) between two Time.get_ticks_usec() readings and hands them to the
## probe; nothing else changes.

## The probe told of each call (lag_probe.gd); null: not timed.
var probe: RefCounted


func _forward_canvas_gui_input(event: InputEvent) -> bool:
	var begun: int = Time.get_ticks_usec()
	var used: bool = super(event)
	if probe != null:
		probe.handled(event, begun, Time.get_ticks_usec())
	return used


func _forward_canvas_draw_over_viewport(overlay: Control) -> void:
	var begun: int = Time.get_ticks_usec()
	super(overlay)
	if probe != null:
		probe.drawn(begun, Time.get_ticks_usec())


func _process(delta: float) -> void:
	var begun: int = Time.get_ticks_usec()
	super(delta)
	if probe != null:
		probe.processed(begun, Time.get_ticks_usec())
