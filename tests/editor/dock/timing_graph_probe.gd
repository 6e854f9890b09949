@tool
extends RefCounted
## What the tests read of a timing graph that the dock never needs.


## The visible range of graph: position and size in (playback, source) seconds.
static func view(graph: Control) -> Rect2:
	return Rect2(graph._x0, graph._y0, graph._w, graph._h)
