extends RefCounted
## Synthetic performers for the demo's scripted trials and the quality
## benchmark. A performer acts the scene's target timing: at playback time p
## it shows the source time the target timing reaches at p and puts the
## cursor (or pen) where the feature is then on screen. Every technique gets
## the same motor model in its own input space, in pixels (trial.gd maps
## the same hand onto the path, the scrub bar or the sketch). The models:
##
## - rate: input events per second (a mouse ~1000 Hz here, a pen 120 Hz).
## - jitter_px: Gaussian noise on each event's position, sigma in pixels,
##   independent per event.
## - speed_noise: signal-dependent noise: sigma grows by this many pixels per
##   pixel/second of hand speed (Harris & Wolpert), correlated over noise_s.
## - noise_s: correlation time of the noise (0: white, new at every event).
## - lag_s: reaction pause: the hand rests on the feature this long after
##   the press before it moves (a resting mouse sends no events).
## - corner_px: corner cutting: the hand follows the path lazily, on a copy
##   of it smoothed by a Gaussian of this many pixels of arc length, so cusps
##   are rounded off (the timing along it stays right).
## - min_jerk: between keys the hand moves as a minimum-jerk movement
##   (Flash & Hogan), still reaching each key at its target time.
## - pixels: the pointer reports whole pixels, and nothing until it has moved
##   one (a mouse); trial.gd rounds in each technique's own space.
## - tempo_sd: tempo drift: the performer's clock runs fast or slow by a
##   Gaussian factor of this sigma (3 %: a person's timing error grows with
##   the length of what they act, as the paper's study found).
## - frame_s: the events are handed over as an editor hands them over, once
##   a frame of this many seconds (each gets the "arrival" and "burst" of
##   the frame that handled it; 0: each at its own time).
## - stall_at_press_s: the frame that handles the press takes this long (an
##   editor that stalls when the press arrives).

const ScreenPath := preload("res://addons/dragimation/path/screen_path.gd")

## The documented models, by name.
const MODELS: Dictionary = {
	"perfect": {"rate": 1000.0},
	"jitter_2px": {"rate": 120.0, "jitter_px": 2.0},
	"jitter_2px_1000hz": {"rate": 1000.0, "jitter_px": 2.0},
	"lag_80ms": {"rate": 1000.0, "lag_s": 0.08},
	"corner_cutting": {"rate": 1000.0, "corner_px": 24.0},
	"pen_120hz": {"rate": 120.0},
	"mouse_pixels": {"rate": 1000.0, "pixels": true},
	# A quick reaction: the hand sets off 0.05 s after the press, while the
	# frame that handles the press stalls for 0.15 s.
	"reaction_quick":
	# A perfect hand on a 125 Hz whole-pixel mouse: where a feature starts
	{"rate": 125.0, "pixels": true, "lag_s": 0.05, "frame_s": 1.0 / 60.0, "stall_at_press_s": 0.15},
	# slowly (a crouch) its first pixel comes several reports after it left.
	"slow_start": {"rate": 125.0, "pixels": true, "frame_s": 1.0 / 60.0},
	"human":
	{
		"rate": 125.0,
		"jitter_px": 0.5,
		"speed_noise": 0.004,
		"noise_s": 0.05,
		"lag_s": 0.2,
		"corner_px": 8.0,
		"min_jerk": true,
		"pixels": true,
		"tempo_sd": 0.03,
	},
}


## A model's parameter, 0 (or off) when it does not set it.
static func param(model: Dictionary, name: String) -> Variant:
	return model.get(name, false if name in ["min_jerk", "pixels"] else 0.0)


## True when the model draws random numbers (runs need several seeds).
static func is_noisy(model: Dictionary) -> bool:
	return (
		float(param(model, "jitter_px")) > 0.0
		or float(param(model, "speed_noise")) > 0.0
		or float(param(model, "tempo_sd")) > 0.0
	)


## The source time the target timing shows at playback time p (keys at
## source[i] play at target[i]; linear between, or a minimum-jerk profile
## with min_jerk; clamped at the ends).
static func source_at(
	p: float, target: PackedFloat64Array, source: PackedFloat64Array, min_jerk: bool = false
) -> float:
	if p <= target[0]:
		return source[0]
	for i: int in range(1, target.size()):
		if p <= target[i]:
			var u: float = (p - target[i - 1]) / (target[i] - target[i - 1])
			if min_jerk:
				u = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u)
			return lerpf(source[i - 1], source[i], u)
	return source[source.size() - 1]


## The events of one performance of scene by model: [{"t": playback
## seconds, "source": source time shown, "at": screen position, "jitter":
## the noise in it}], first at t = 0 (the press). rng makes the noise repeatable.
static func perform(
	scene: RefCounted, screen: PackedVector2Array, model: Dictionary, rng: RandomNumberGenerator
) -> Array[Dictionary]:
	var guide_times: PackedFloat64Array = scene.times
	var guide: PackedVector2Array = screen
	var corner: float = param(model, "corner_px")
	if corner > 0.0:
		var rounded: DragimationMotionPath = DragimationMotionPath.new()
		if rounded.build_2d(scene.times, screen, 1.0, corner) == OK:
			guide_times = rounded.get_times()
			guide = PackedVector2Array()
			for p: Vector3 in rounded.get_projection_points():
				guide.append(Vector2(p.x, p.y))
	var rate: float = model.rate
	var lag: float = param(model, "lag_s")
	var jitter_px: float = param(model, "jitter_px")
	var speed_noise: float = param(model, "speed_noise")
	var noise_s: float = param(model, "noise_s")
	var min_jerk: bool = param(model, "min_jerk")
	var pixels: bool = param(model, "pixels")
	var tempo: float = 1.0 + rng.randfn(0.0, param(model, "tempo_sd")) if is_noisy(model) else 1.0
	# The performer's clock runs at tempo: what it means to show at target
	# time p it shows at p * tempo.
	var acted_end: float = scene.target_keys[scene.target_keys.size() - 1] * tempo
	var end: float = acted_end + lag
	var count: int = ceili(end * rate)
	var keep: float = exp(-1.0 / (rate * noise_s)) if noise_s > 0.0 else 0.0
	var noise: Vector2 = Vector2.ZERO
	var previous: Vector2 = ScreenPath.point_at(guide, guide_times, scene.source_keys[0])
	var events: Array[Dictionary] = []
	for e: int in count + 1:
		var t: float = minf(end, e / rate)
		# The press, then nothing while the hand rests after it.
		if e > 0 and t <= lag:
			continue
		var s: float = source_at(
			maxf(0.0, t - lag) / tempo, scene.target_keys, scene.source_keys, min_jerk
		)
		var on_path: Vector2 = ScreenPath.point_at(guide, guide_times, s)
		var sigma: float = jitter_px + speed_noise * on_path.distance_to(previous) * rate
		previous = on_path
		var fresh: Vector2 = (
			Vector2(rng.randfn(0.0, 1.0), rng.randfn(0.0, 1.0)) if sigma > 0.0 else Vector2.ZERO
		)
		# Correlated noise keeps its sigma: the fresh part is scaled down.
		noise = noise * keep + fresh * sqrt(1.0 - keep * keep)
		var jitter: Vector2 = noise * sigma if e > 0 else Vector2.ZERO
		events.append(
			{"t": t, "source": s, "at": on_path + jitter, "jitter": jitter, "pixels": pixels}
		)
	var frame: float = param(model, "frame_s")
	if frame > 0.0:
		_hand_over(events, frame, param(model, "stall_at_press_s"))
	return events


# Gives each event the "arrival" and "burst" of the frame that handles it:
# frames of frame seconds, the first after the press a third of a frame in,
# the one that handles the press lasting stall (when longer).
static func _hand_over(events: Array[Dictionary], frame: float, stall: float) -> void:
	var poll: float = events[0].t + 0.37 * frame
	var length: float = maxf(frame, stall)
	var burst: int = 0
	for e: Dictionary in events:
		while e.t >= poll:
			poll += length
			length = frame
			burst += 1
		e["arrival"] = poll
		e["burst"] = burst
