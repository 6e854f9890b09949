class_name DragimationOutcome
extends RefCounted
## Whether a step of Dragimation succeeded: Godot's [enum Error], a message
## that says what is wrong and what to do when it did not, and what the step
## gave when it did ([member value]). The one result type of the GDScript
## side: a fallible function returns one (or a plain [enum Error] when it
## gives nothing), and the failure is reported once, at the boundary (the
## dock's message, [method @GlobalScope.push_error], the command line's
## stderr line).
## [codeblock]
## var kept: DragimationOutcome = TimeMapOps.keep_length(map, length)
## if not kept.is_ok():
##     return kept  # or report kept.message at the boundary
## map = kept.value
## [/codeblock]

## [constant OK], or why the step was refused.
var error: Error = OK
## What is wrong and what to do; empty when [member error] is [constant OK].
var message: String = ""
## What the step gave (the function that returns the outcome says what it
## is); null when it failed.
var value: Variant = null


## A step that succeeded and gave result.
static func ok(result: Variant = null) -> DragimationOutcome:
	var out: DragimationOutcome = DragimationOutcome.new()
	out.value = result
	return out


## A step refused with why (not [constant OK]) and text.
static func failed(why: Error, text: String) -> DragimationOutcome:
	return DragimationOutcome.new().refuse(why, text)


## True when the step succeeded.
func is_ok() -> bool:
	return error == OK


## Marks this outcome refused with why (not [constant OK]) and text, and
## drops its value; returns it.
func refuse(why: Error, text: String) -> DragimationOutcome:
	assert(why != OK, "an outcome is refused with an error, not OK")
	error = why
	message = text
	value = null
	return self


## This outcome with what it was about put before its message ("context:
## message"), its error kept: the one way a caller adds context to a refusal
## on its way to the boundary. A successful outcome is returned as it is.
func with_context(context: String) -> DragimationOutcome:
	if is_ok():
		return self
	return DragimationOutcome.failed(error, "%s: %s" % [context, message])


## This outcome with what can be done about it put after its message
## ("message; remedy"), its error kept; a successful outcome is returned as
## it is.
func with_remedy(remedy: String) -> DragimationOutcome:
	if is_ok():
		return self
	return DragimationOutcome.failed(error, "%s; %s" % [message, remedy])
