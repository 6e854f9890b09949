extends RefCounted
## Test-only look into a technique controller: the performance its
## prepare() set up for the next press (null when there is none).


## The performance controller holds for its next press, or null.
static func prepared(controller: RefCounted) -> RefCounted:
	return controller.get("_prepared")
