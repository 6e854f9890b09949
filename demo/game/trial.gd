extends RefCounted
## One timing trial on a demo scene with one of the paper's techniques, coded
## as in its study: A Sketching, B Scrubbing, C Dragimation. Events from a
## player or a scripted performer go through the same performance classes
## the editor uses; the resulting time map retimes the scene's animation.

const Score := preload("res://demo/game/timing_score.gd")

## Technique codes and names, as the study coded them.
const TECHNIQUES: Dictionary = {"A": "Sketching", "B": "Scrubbing", "C": "Dragimation"}
## The timeline scripted scrubs use, in pixels: the dock's bar at the
## editor's default dock width (280 px, the bar 10 px in from each side), so
## a hand's pixel of noise costs the scrubber what it costs in the editor.
const TIMELINE: Vector2 = Vector2(10.0, 270.0)
## Where a scripted sketch is drawn: 70 % of the path's size, beside it.
const SKETCH_SCALE: float = 0.7
const SKETCH_OFFSET: Vector2 = Vector2(40.0, 60.0)


## Performs events ([{"t", "source", "at"}, and "arrival" and "burst" where
## they were handed over in frames]) with technique on scene and
## retimes its animation. options: "sigma" (Dragimation's smoothing, px),
## "hysteresis", "direction" and "band" (its projection, px), "trend" (its
## fit's trend filter, s/px; see
## drag_performance.gd),
## "threshold" (Sketching's salient threshold, px; raised step by step up to
## 60 px when the curves do not match, as a player would fix a match).
## The outcome's value is the trial's score, as [method apply] gives it.
static func run(
	scene: RefCounted, technique: String, events: Array[Dictionary], options: Dictionary = {}
) -> DragimationOutcome:
	var screen: PackedVector2Array = scene.screen_path()
	var map: DragimationTimeMap = null
	var why: DragimationOutcome
	match technique:
		"C":
			var drag: DragimationDragPerformance = DragimationDragPerformance.new()
			drag.smoothing_sigma = options.get("sigma", drag.smoothing_sigma)
			drag.hysteresis = options.get("hysteresis", drag.hysteresis)
			drag.direction_weight = options.get("direction", drag.direction_weight)
			drag.fit_band = options.get("band", drag.fit_band)
			drag.fit_rounding = options.get("rounding", drag.fit_rounding)
			drag.fit_trend = options.get("trend", drag.fit_trend)
			drag.proximity_radius = 48.0
			var at: Vector2 = _pixel(events[0], events[0].at)
			if (
				drag.setup(scene.times, screen)
				and drag.begin(at, 0.0, _arrival(events[0]), _burst(events[0]))
			):
				for e: Dictionary in events.slice(1):
					# A mouse reports nothing until it has moved a whole pixel.
					if _pixel(e, e.at) != at:
						at = _pixel(e, e.at)
						drag.motion(at, _arrival(e), _burst(e))
				map = drag.finish(0.0, scene.animation.length)
			why = drag.failure()
		"B":
			var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
			var ok: bool = scrub.setup(TIMELINE.x, TIMELINE.y, 0.0, scene.animation.length)
			var x: float = _scrub_x(scrub, events[0])
			if ok and scrub.begin(x, _arrival(events[0]), _burst(events[0])):
				for e: Dictionary in events.slice(1):
					if _scrub_x(scrub, e) != x:
						x = _scrub_x(scrub, e)
						scrub.motion(x, _arrival(e), _burst(e))
				map = scrub.finish()
			why = scrub.failure()
		"A":
			var sketch: DragimationSketchPerformance = _sketch(scene, screen, events, options)
			why = sketch.failure()
			if sketch.is_matched():
				map = sketch.finish(0.0, scene.animation.length)
				why = sketch.failure()
			elif why.is_ok():
				why = DragimationOutcome.failed(
					ERR_INVALID_DATA,
					(
						"the sketch did not match (path %d, stroke %d salient points)"
						% [sketch.get_salient(0).size(), sketch.get_salient(1).size()]
					)
				)
		_:
			why = DragimationOutcome.failed(
				ERR_INVALID_PARAMETER, "unknown technique %s" % technique
			)
	if map == null:
		return why
	return apply(scene, map)


## Retimes scene's animation by map and scores it against the target. The
## outcome's value is the score: {"plan" (to revert), "achieved" (the key
## times), "error_frames"}.
static func apply(scene: RefCounted, map: DragimationTimeMap) -> DragimationOutcome:
	var result: DragimationRetimePlan = DragimationRetimer.retime(scene.animation, map, 0.0)
	if not result.is_ok():
		return result
	var achieved: PackedFloat64Array = scene.key_times()
	return (
		DragimationOutcome
		. ok(
			{
				"plan": result,
				"achieved": achieved,
				"error_frames": Score.frame_error(achieved, scene.target_keys, scene.fps),
			}
		)
	)


## Puts the scene back to its equally spaced keys after a trial that
## succeeded (result: what run() or apply() gave); a failed trial changed
## nothing to put back.
static func revert(scene: RefCounted, result: DragimationOutcome) -> DragimationOutcome:
	if not result.is_ok():
		return DragimationOutcome.ok()
	return DragimationRetimer.revert(scene.animation, result.value.plan)


# A scrubbing hand shows the same source time and carries the same jitter
# (along the bar); a straight bar has no corners to cut.
static func _scrub_x(scrub: DragimationScrubPerformance, e: Dictionary) -> float:
	return _pixel(e, Vector2(scrub.x_at(e.source) + e.jitter.x, 0.0)).x


# Where a pointer reporting whole pixels (a mouse: the event's "pixels") shows at.
# When event e was handled: its frame's arrival where it has one
# (scripted_performer.gd frame_s), else its own time.
static func _arrival(e: Dictionary) -> float:
	return e.get("arrival", e.t)


# The frame that handled event e (-1: its time is exact).
static func _burst(e: Dictionary) -> int:
	return e.get("burst", -1)


static func _pixel(e: Dictionary, at: Vector2) -> Vector2:
	return at.round() if e.get("pixels", false) else at


static func _sketch(
	scene: RefCounted, screen: PackedVector2Array, events: Array[Dictionary], options: Dictionary
) -> DragimationSketchPerformance:
	var sketch: DragimationSketchPerformance = DragimationSketchPerformance.new()
	sketch.threshold = options.get("threshold", 10.0)
	if not sketch.setup(scene.times, screen):
		return sketch
	var origin: Vector2 = screen[0]
	for i: int in events.size():
		# The drawing is smaller than the path; the hand's noise is not.
		var drawn: Vector2 = events[i].at - events[i].jitter - origin
		var pen: Vector2 = _pixel(
			events[i], origin + drawn * SKETCH_SCALE + SKETCH_OFFSET + events[i].jitter
		)
		if i == 0:
			sketch.begin(pen, _arrival(events[i]), _burst(events[i]))
		else:
			sketch.motion(pen, _arrival(events[i]), _burst(events[i]))
	if not sketch.end_stroke():
		return sketch
	while not sketch.is_matched() and sketch.threshold < 60.0:
		sketch.threshold += 5.0
		sketch.detect()
	return sketch
