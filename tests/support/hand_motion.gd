@tool
extends RefCounted
## How the hostile pointer tests' hand moves: how far along the way it is at
## a wall time, and where the way takes it, both shaped by an options
## dictionary ("rest", "ease", "back", "stops"; "loop", "vee", "curve").


## Where the hand is (0..1 of the way) at wall time w of a performance
## seconds long: evenly, resting over options.rest (x to y), eased
## (options.ease), going back for a while (options.back) or stopping half of
## each of options.stops parts.
static func progress(w: float, options: Dictionary, seconds: float) -> float:
	var u: float = w / seconds
	if options.has("rest"):
		var rest: Vector2 = options.rest
		var moving: float = seconds - (rest.y - rest.x)
		if w < rest.x:
			u = w / moving
		elif w < rest.y:
			u = rest.x / moving
		else:
			u = (w - (rest.y - rest.x)) / moving
	if options.get("ease", false):
		u = u * u * (3.0 - 2.0 * u)
	if options.get("back", false):
		# On to 0.6, back to 0.3, on to the end.
		if u < 0.4:
			u = 1.5 * u
		elif u < 0.6:
			u = 0.6 - 1.5 * (u - 0.4)
		else:
			u = 0.3 + 0.7 * (u - 0.6) / 0.4
	if options.has("stops"):
		var stops: int = options.stops
		var part: float = floorf(u * stops)
		var within: float = u * stops - part
		u = (part + minf(1.0, 2.0 * within)) / stops
	return clampf(u, 0.0, 1.0)


## The point u (0..1) of the way: a circle (options.loop), a vee
## (options.vee), a half circle (options.curve) or a line along x.
static func at(u: float, options: Dictionary) -> Vector2:
	if options.get("loop", false):
		var turn: float = TAU * u
		return Vector2(300.0 - 200.0 * cos(turn), 300.0 - 200.0 * sin(turn))
	if options.get("vee", false):
		# Down to a sharp turn and back up, as a bouncing ball's path.
		return Vector2(100.0 + 400.0 * u, 400.0 - 300.0 * absf(2.0 * u - 1.0))
	if options.get("curve", false):
		var a: float = PI * u
		return Vector2(300.0 - 200.0 * cos(a), 300.0 - 200.0 * sin(a))
	return Vector2(100.0 + 400.0 * u, 200.0)
