extends RefCounted
## The dock's edits of a kept timing, each a pass of its own over the tracks
## in scope (TimingPass.plan): the beats, moving one beat, resetting one. A
## beat is a time (from 0 on) at which an authored key of a track in scope
## sits now (beat_list.gd), so a scope never shows or moves another track's
## keys.
## Moving a beat warps playback time between its neighbouring beats, which
## stay where they are (the clip's start is the first beat's neighbour; the
## last beat moves the clip's end); a beat moved to or past a neighbour stops
## one frame (the clip's step, or 1/30 s) from it, and the note says so.
## Runtime-safe: no editor API.

const BeatList := preload("res://addons/dragimation/kept_timing/beat_list.gd")
const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")
const PlannedPass := preload("res://addons/dragimation/kept_timing/planned_pass.gd")
const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const TrackMatch := preload("res://addons/dragimation/kept_timing/track_match.gd")
const TimeMapOps := preload("res://addons/dragimation/kept_timing/time_map_ops.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")


## The beats of animation's timing over scope (track indices; empty: all):
## the outcome's value is a BeatList; refused when the record cannot be read
## or scope names a track the animation lacks.
static func beats(
	animation: Animation, scope: PackedInt32Array = PackedInt32Array()
) -> DragimationOutcome:
	if animation == null:
		return DragimationOutcome.failed(ERR_INVALID_PARAMETER, "there is no animation")
	var read: DragimationOutcome = DragimationTiming.read(animation)
	if not read.is_ok():
		return read
	var record: DragimationTiming = read.value
	var matched: TrackMatch = record.match_tracks(animation)
	var tracks: PackedInt32Array = scope
	if tracks.is_empty():
		tracks = PackedInt32Array(range(animation.get_track_count()))
	var at: Dictionary = {}
	var entries: PackedInt32Array = PackedInt32Array()
	for t: int in tracks:
		if t < 0 or t >= animation.get_track_count():
			return DragimationOutcome.failed(
				ERR_INVALID_PARAMETER, "the scope names track %d, which does not exist" % t
			)
		var e: int = matched.entries[t]
		if e < 0:
			for k: int in animation.track_get_key_count(t):
				_add(at, animation.track_get_key_time(t, k), animation.track_get_key_time(t, k))
			continue
		entries.append(e)
		var track: TimedTrack = record.tracks[e]
		var authored: PackedFloat64Array = track.authored_now()
		for k: int in authored.size():
			_add(at, authored[k], track.original[k])
	var out: BeatList = BeatList.new()
	var times: Array = at.keys()
	times.sort()
	for time: float in times:
		out.playback.append(time)
		out.source.append(at[time])
	out.map = record.map_for(entries)
	return DragimationOutcome.ok(out)


## Plans moving beat index (see [method beats], over options.scope) to
## playback time to: the spans to the neighbouring beats stretch, the order is
## kept, beats beyond the neighbours keep their time (the last beat moves the
## clip's end). options (null: every track) also gives the snap step.
static func move_beat(
	animation: Animation, index: int, to: float, options: PassOptions = null
) -> DragimationOutcome:
	var asked: PassOptions = options if options != null else PassOptions.new()
	var found: DragimationOutcome = beats(animation, asked.scope)
	if not found.is_ok():
		return found
	var list: BeatList = found.value
	if index < 0 or index >= list.size():
		return DragimationOutcome.failed(
			ERR_PARAMETER_RANGE_ERROR,
			"there is no beat %d (the timing has %d)" % [index, list.size()]
		)
	return _warp(animation, list, index, to, asked, "move beat")


## Plans resetting beat index: it goes back to its authored place between the
## neighbouring beats (their spacing as authored), which stay where they are.
static func reset_beat(
	animation: Animation, index: int, options: PassOptions = null
) -> DragimationOutcome:
	var asked: PassOptions = options if options != null else PassOptions.new()
	var found: DragimationOutcome = beats(animation, asked.scope)
	if not found.is_ok():
		return found
	var list: BeatList = found.value
	var source: PackedFloat64Array = list.source
	var playback: PackedFloat64Array = list.playback
	var n: int = list.size()
	if index < 0 or index >= n:
		return DragimationOutcome.failed(
			ERR_PARAMETER_RANGE_ERROR, "there is no beat %d (the timing has %d)" % [index, n]
		)
	var to: float = source[index]
	if index > 0 and index < n - 1:
		var u: float = (source[index] - source[index - 1]) / (source[index + 1] - source[index - 1])
		to = playback[index - 1] + u * (playback[index + 1] - playback[index - 1])
	elif index > 0:
		to = playback[index - 1] + (source[index] - source[index - 1])
	elif index < n - 1:
		to = playback[index + 1] - (source[index + 1] - source[index])
	return _warp(animation, list, index, to, asked, "reset beat")


## The frame a beat keeps from its neighbours: the clip's step, or 1/30 s.
static func frame_of(animation: Animation) -> float:
	return animation.step if animation.step > 0.0 else 1.0 / 30.0


# A key before the clip's start never plays: it is no beat.
static func _add(at: Dictionary, playback: float, source: float) -> void:
	if playback >= 0.0 and (not at.has(playback) or source < at[playback]):
		at[playback] = source


static func _warp(
	animation: Animation,
	list: BeatList,
	index: int,
	to: float,
	asked: PassOptions,
	technique: String
) -> DragimationOutcome:
	if not is_finite(to):
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "a beat's time must be a finite number"
		)
	if to < 0.0:
		return DragimationOutcome.failed(
			ERR_INVALID_PARAMETER, "a beat cannot move before the clip's start"
		)
	var n: int = list.size()
	var beat: float = list.playback[index]
	# The clip's start is the first beat's neighbour before it (a timing that
	# moved the time before it would start the clip before 0).
	var before: float = list.playback[index - 1] if index > 0 else (0.0 if beat > 0.0 else NAN)
	var after: float = list.playback[index + 1] if index < n - 1 else NAN
	var frame: float = frame_of(animation)
	var target: float = to
	var note: String = ""
	if not is_nan(before) and target < minf(before + frame, beat):
		target = minf(before + frame, beat)
		var what: String = "the beat before it" if index > 0 else "the clip's start"
		note = "beat %d stopped a frame (%.3f s) after %s" % [index + 1, frame, what]
	if not is_nan(after) and target > maxf(after - frame, beat):
		target = maxf(after - frame, beat)
		note = "beat %d stopped a frame (%.3f s) before the beat after it" % [index + 1, frame]
	var warp: DragimationOutcome = TimeMapOps.move_beat(before, beat, after, target)
	if not warp.is_ok():
		return warp
	var options: PassOptions = PassOptions.new()
	options.scope = asked.scope
	options.snap_step = asked.snap_step
	options.technique = technique
	options.settings = {"beat": index, "to": target}
	var planned: DragimationOutcome = TimingPass.plan(animation, warp.value, options)
	if planned.is_ok() and not note.is_empty():
		var done: PlannedPass = planned.value
		done.note = note if done.note.is_empty() else "%s; %s" % [note, done.note]
	return planned
