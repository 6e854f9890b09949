@tool
extends RefCounted
## The words of the timing panel's summary line: what the graph shows (no
## timing kept, the passes of the kept one, keys changed since), why it
## shows nothing, and where a dragged beat would go.

const PassRecord := preload("res://addons/dragimation/kept_timing/pass_record.gd")
## Without an animation.
const NO_ANIMATION: String = "Pick an animation to see its timing."
## With no track to time under Time (the tooltip and the tool's line say why).
const NO_SCOPE: String = "No track of this clip is timed under Time, so no beats show."


## The line for record, the kept timing of animation.
static func describe(record: DragimationTiming, animation: Animation) -> String:
	if record.is_empty():
		return (
			"No timing kept yet: the diagonal is the clip as authored (%.2f s)." % animation.length
		)
	var checked: DragimationOutcome = record.check(animation)
	if not checked.is_ok():
		return (
			checked
			. with_context("The keys were changed since this timing")
			. with_remedy("beats cannot be edited; the next performance starts a new timing.")
			. message
		)
	var names: PackedStringArray = PackedStringArray()
	for entry: PassRecord in record.passes:
		names.append(String(entry.technique))
	return (
		"%d %s (%s); %.2f s, authored %.2f s."
		% [
			names.size(),
			"pass" if names.size() == 1 else "passes",
			", ".join(names),
			animation.length,
			record.original_length
		]
	)


## A kept timing that cannot be read (error: why).
static func unreadable(error: String) -> String:
	return "The kept timing cannot be read: " + error


## A kept timing the graph refused (error: the graph's message).
static func unshown(error: String) -> String:
	return "The timing cannot be shown: " + error
