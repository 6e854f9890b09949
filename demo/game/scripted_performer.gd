extends RefCounted
## Synthetic performers for the demo's scripted trials and the quality
## benchmark. A performer acts the scene's target timing: at playback time p
## it shows the source time the target timing reaches at p and puts the
## cursor (or pen) where the feature is then on screen. The noise models:
##
## - rate: input events per second (a mouse ~1000 Hz here, a pen 120 Hz).
## - jitter_px: Gaussian noise on each event's position, sigma in pixels
##   (independent per event, so it is modelled at a pen's 120 Hz: a hand's
##   tremor is not new at every event of a 1000 Hz mouse).
## - lag_s: reaction lag: the performer shows what the target timing showed
##   lag_s seconds earlier (and goes on that long after its end).
## - corner_px: corner cutting: the hand follows the path lazily, on a copy
##   of it smoothed by a Gaussian of this many pixels of arc length, so cusps
##   are rounded off (the timing along it stays right).

const PathOverlay := preload("res://addons/dragimation/timing/path_overlay.gd")

## The documented models, by name.
const MODELS: Dictionary = {
	"perfect": {"rate": 1000.0, "jitter_px": 0.0, "lag_s": 0.0, "corner_px": 0.0},
	"jitter_2px": {"rate": 120.0, "jitter_px": 2.0, "lag_s": 0.0, "corner_px": 0.0},
	"lag_80ms": {"rate": 1000.0, "jitter_px": 0.0, "lag_s": 0.08, "corner_px": 0.0},
	"corner_cutting": {"rate": 1000.0, "jitter_px": 0.0, "lag_s": 0.0, "corner_px": 24.0},
	"pen_120hz": {"rate": 120.0, "jitter_px": 0.0, "lag_s": 0.0, "corner_px": 0.0},
}


## The source time the target timing shows at playback time p (keys at
## source[i] play at target[i]; linear between, clamped at the ends).
static func source_at(p: float, target: PackedFloat64Array, source: PackedFloat64Array) -> float:
	if p <= target[0]:
		return source[0]
	for i: int in range(1, target.size()):
		if p <= target[i]:
			var u: float = (p - target[i - 1]) / (target[i] - target[i - 1])
			return lerpf(source[i - 1], source[i], u)
	return source[source.size() - 1]


## The events of one performance of scene by model: [{"t": playback
## seconds, "source": source time shown, "at": screen position, "jitter":
## the noise in it}], first at t = 0. rng makes the noise repeatable.
static func perform(
	scene: RefCounted, screen: PackedVector2Array, model: Dictionary, rng: RandomNumberGenerator
) -> Array[Dictionary]:
	var guide_times: PackedFloat64Array = scene.times
	var guide: PackedVector2Array = screen
	if model.corner_px > 0.0:
		var rounded: DragimationMotionPath = DragimationMotionPath.new()
		if rounded.build_2d(scene.times, screen, 1.0, model.corner_px) == OK:
			guide_times = rounded.get_times()
			guide = PackedVector2Array()
			for p: Vector3 in rounded.get_projection_points():
				guide.append(Vector2(p.x, p.y))
	var end: float = scene.target_keys[scene.target_keys.size() - 1] + model.lag_s
	var count: int = ceili(end * model.rate)
	var events: Array[Dictionary] = []
	for e: int in count + 1:
		var t: float = minf(end, e / model.rate)
		var s: float = source_at(t - model.lag_s, scene.target_keys, scene.source_keys)
		var jitter: Vector2 = Vector2.ZERO
		if model.jitter_px > 0.0:
			jitter = Vector2(rng.randfn(0.0, model.jitter_px), rng.randfn(0.0, model.jitter_px))
		var at: Vector2 = PathOverlay.point_at(guide, guide_times, s) + jitter
		events.append({"t": t, "source": s, "at": at, "jitter": jitter})
	return events
