extends RefCounted
## What puts every key a kept timing knows back where it was before the first
## timing: the keys a timing added (in-betweens, held poses) to remove first,
## then a DragimationRetimer plan of the authored keys back to their authored
## times, bezier handle times and the clip's authored length, exactly. A
## track added since the timing keeps its keys.

const ResetPlan := preload("res://addons/dragimation/kept_timing/reset_plan.gd")
const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const TrackMatch := preload("res://addons/dragimation/kept_timing/track_match.gd")
const KeyCopy := preload("res://addons/dragimation/retime/key_copy.gd")
const TrackRetime := preload("res://addons/dragimation/common/track_retime.gd")

## The keys to remove before the plan (each with its value, to put back).
var removed: Array[KeyCopy] = []
## The authored keys back to their authored times and handles.
var plan: DragimationRetimePlan


## The reset of record on animation, whose tracks it matched (see
## DragimationTiming.check: the keys must be those the record left). The
## outcome's value is the ResetPlan; refused when a track's authored times
## are too close together to put back without Godot merging two keys.
static func of(
	record: DragimationTiming, animation: Animation, matched: TrackMatch
) -> DragimationOutcome:
	var out: ResetPlan = ResetPlan.new()
	out.plan = DragimationRetimePlan.new()
	for t: int in animation.get_track_count():
		var e: int = matched.entries[t]
		if e < 0:
			continue
		var track: TimedTrack = record.tracks[e]
		var entry: TrackRetime = TrackRetime.new()
		entry.track = t
		entry.type = animation.track_get_type(t)
		entry.path = animation.track_get_path(t)
		var authored: Array[int] = []
		for k: int in track.added.size():
			var time: float = animation.track_get_key_time(t, k)
			if track.added[k] == 0:
				authored.append(k)
				entry.old_times.append(time)
			else:
				out.removed.append(
					KeyCopy.new(
						t,
						time,
						animation.track_get_key_value(t, k),
						animation.track_get_key_transition(t, k)
					)
				)
		entry.new_times = track.original.duplicate()
		if track.type == Animation.TYPE_BEZIER:
			for i: int in authored.size():
				var data: Array = animation.track_get_key_value(t, authored[i])
				entry.old_bezier.append(data)
				var back: Array = data.duplicate()
				back[1] = track.in_x[i]
				back[3] = track.out_x[i]
				entry.new_bezier.append(back)
		if entry.moves():
			for k: int in range(1, entry.new_times.size()):
				if is_equal_approx(entry.new_times[k - 1], entry.new_times[k]):
					return (
						DragimationOutcome
						. failed(
							ERR_INVALID_DATA,
							(
								"track %d (%s) was authored with two keys too close together to put back (at %s s)"
								% [t, entry.path, entry.new_times[k]]
							)
						)
					)
		out.plan.tracks.append(entry)
	out.plan.track_count = animation.get_track_count()
	out.plan.old_length = animation.length
	out.plan.new_length = record.original_length
	for t: int in animation.get_track_count():
		out.plan.key_count += animation.track_get_key_count(t)
	out.plan.key_count -= out.removed.size()
	return DragimationOutcome.ok(out)
