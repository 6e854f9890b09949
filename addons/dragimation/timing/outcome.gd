class_name DragimationOutcome
extends RefCounted
## Whether a step of Dragimation succeeded: Godot's [enum Error] and, when it
## did not, a message that says what is wrong and what to do. Reported once,
## at the boundary (the dock's message, [method @GlobalScope.push_error], the
## command line's stderr line).

## [constant OK], or why the step was refused.
var error: Error = OK
## What is wrong and what to do; empty when [member error] is [constant OK].
var message: String = ""


## True when the step succeeded.
func is_ok() -> bool:
	return error == OK


## Marks this outcome refused with error and message; returns it.
func refuse(why: Error, text: String) -> DragimationOutcome:
	error = why
	message = text
	return self
