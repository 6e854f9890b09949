extends RefCounted
## A pointer as the X server and Godot's X11 display server deliver it, for
## the headless timing tests, so they can replay any stall and frame rate:
##
## - the device reports at report_rate; the server sends a motion event only
##   when the pointer's whole-pixel position changed (a resting or creeping
##   hand sends nothing); button events are sent when they happen;
## - an events thread of Godot reads every event as it arrives, in order;
##   each iteration of the main loop takes all events received before it
##   begins (none merged: the backend merges adjacent motion events only,
##   and the raw-motion events it listens to lie between every two), and
##   with input accumulation off (as during a performance) dispatches each
##   one right away, handle_s after the one before it;
## - an iteration lasts a frame (1 / fps), except the stalls: the iteration
##   that dispatches the press lasts stall_at_press, and the first one that
##   begins at or after stall_at (playback seconds after the press) lasts
##   stall_mid.
##
## An event's arrival is when it is dispatched (the front end's clock), its
## burst the number of the iteration that dispatched it.

## Device reports per second (a mouse: 125 Hz; a gaming mouse: 1000 Hz).
var report_rate: float = 125.0
## Editor frames per second while nothing stalls.
var fps: float = 30.0
## How long the iteration that handles the press takes, in seconds (0: a frame).
var stall_at_press: float = 0.0
## A stall of stall_mid seconds in the first iteration at or after stall_at.
var stall_mid: float = 0.0
var stall_at: float = INF
## When the first iteration begins relative to the press, as a part of a frame.
var frame_phase: float = 0.37
## How long dispatching one event takes.
var handle_s: float = 2e-4


## The events a hand makes, delivered. hand: Callable(t) -> Vector2, where
## the pointer is at playback time t (seconds after the press; the press is
## at hand(0)); release_at: when the button is let go (at hand(release_at)).
## Returns [{"kind": "press" | "motion" | "release", "at": whole-pixel
## position, "t": when it happened, "arrival", "burst"}], in order.
func deliver(hand: Callable, release_at: float) -> Array[Dictionary]:
	var sent: Array[Dictionary] = []
	var last: Vector2 = (hand.call(0.0) as Vector2).round()
	sent.append({"kind": "press", "at": last, "t": 0.0})
	var period: float = 1.0 / report_rate
	# The device's clock has its own phase.
	var k: int = 1
	while k * period - 0.3 * period < release_at:
		var t: float = k * period - 0.3 * period
		k += 1
		if t <= 0.0:
			continue
		var at: Vector2 = (hand.call(t) as Vector2).round()
		if at != last:
			sent.append({"kind": "motion", "at": at, "t": t})
			last = at
	sent.append({"kind": "release", "at": last, "t": release_at})
	return dispatch(sent)


## Events that happened (sent: [{"kind", "at", "t"}], in order, the press
## first at t 0) as Godot hands them over: each with its "arrival" and
## "burst" added.
func dispatch(sent: Array[Dictionary]) -> Array[Dictionary]:
	var out: Array[Dictionary] = []
	var frame: float = 1.0 / fps
	# Iterations begin at polls; the first after the press takes it.
	var poll: float = (frame_phase - 1.0) * frame
	var burst: int = 0
	var next: int = 0
	var mid_done: bool = false
	while next < sent.size():
		var taken: Array[Dictionary] = []
		while next < sent.size() and sent[next].t < poll:
			taken.append(sent[next])
			next += 1
		var arrival: float = poll
		var length: float = frame
		for e: Dictionary in taken:
			var d: Dictionary = e.duplicate()
			d.arrival = arrival
			d.burst = burst
			out.append(d)
			arrival += handle_s
			if e.kind == "press" and stall_at_press > 0.0:
				length = maxf(length, stall_at_press)
		if not mid_done and poll >= stall_at:
			length = maxf(length, stall_mid)
			mid_done = true
		poll += maxf(length, arrival - poll)
		burst += 1
	return out
