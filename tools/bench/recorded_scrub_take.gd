extends RefCounted
## The editor's scrub takes recorded in its real window
## (tools/bench/data/editor_scrub: the dock's timeline bar, the clip shown
## on it and the animated node's world path, then each event as the dock
## handled it): a scrub performance set up as the dock set it up, for
## replay_bench.gd and the tests that replay those takes.


## A scrub performance set up on path (path.json's object) as the dock's
## timeline showed it, reading its report period through clock (null:
## none); null when path does not set one up.
static func set_up(path: Dictionary, clock: DragimationPointerClock) -> DragimationScrubPerformance:
	var scrub: DragimationScrubPerformance = DragimationScrubPerformance.new()
	scrub.pointer_clock = clock
	scrub.acting_speed = path.acting_speed
	scrub.loop_length = path.loop_length
	if not scrub.setup(path.x0, path.x1, path.t0, path.t1):
		return null
	var world: PackedVector3Array = PackedVector3Array()
	for p: Array in path.world_points:
		world.append(Vector3(p[0], p[1], p[2]))
	if not scrub.set_still_path(PackedFloat64Array(path.world_times), world):
		return null
	return scrub
