@tool
extends RefCounted
## Which tracks of a clip a timing works on, by the Editor Setting
## time_tracks: all of them, the feature's (its node or bone and what hangs
## below it), or the clip's checked list (kept in its metadata, see
## TrackScope.checked). The retime service scopes every change by it; the
## dock's track list shows it.

const Settings := preload("res://addons/dragimation/editor/settings.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")

# What an empty scope says, by Settings.TimeTracks, of the clip named %s
# (the list the dock shows may be another clip's).
const NO_TRACK: Dictionary = {
	Settings.TimeTracks.FEATURE:
	(
		"The feature has no tracks of its own in '%s'; time all tracks "
		+ "(Time: All tracks) or select the animated node."
	),
	Settings.TimeTracks.CHECKED:
	(
		"No track of '%s' is checked, so nothing would be retimed: check its tracks "
		+ "in the dock's list (pick it in Animation), or time all tracks (Time: All tracks)."
	),
}

## The feature (and its bone, or -1) "the feature's tracks" means.
var feature: Node
var bone: int = -1
## What the last scope has to say although it went through (checked tracks
## the clip no longer has); told once the change is committed.
var note: String = ""


## The tracks of animation the timing works on: the outcome's value is a
## PackedInt32Array (empty: all of them). A scope with no track (the feature
## has none of its own, nothing is checked) or a checked list that cannot be
## read is refused.
func scope(player: AnimationPlayer, animation: Animation) -> DragimationOutcome:
	note = ""
	var mode: int = int(Settings.value("time_tracks"))
	if mode == Settings.TimeTracks.ALL:
		return DragimationOutcome.ok(PackedInt32Array())
	var tracks: PackedInt32Array = PackedInt32Array()
	if mode == Settings.TimeTracks.FEATURE:
		tracks = _feature_tracks(player, animation)
	elif mode == Settings.TimeTracks.CHECKED:
		var found: DragimationOutcome = checked(player, animation)
		if not found.is_ok():
			return found
		tracks = found.value.tracks
		note = found.value.note
	else:
		return DragimationOutcome.failed(
			ERR_INVALID_DATA,
			(
				(
					"The Editor Setting dragimation/time_tracks is %d, not one of the choices; "
					+ "pick one in the dock."
				)
				% mode
			)
		)
	if tracks.is_empty():
		note = ""
		var clip: String = String(player.find_animation(animation)) if player != null else ""
		return DragimationOutcome.failed(ERR_DOES_NOT_EXIST, NO_TRACK[mode] % clip)
	return DragimationOutcome.ok(tracks)


## The checked tracks of animation (the feature's until a list is
## remembered), maybe none: the outcome's value is {"tracks", "note"}, the
## note naming the checked tracks the clip no longer has (left out). Refused
## when the remembered list cannot be read.
func checked(player: AnimationPlayer, animation: Animation) -> DragimationOutcome:
	var kept: DragimationOutcome = TrackScope.checked(animation)
	if not kept.is_ok():
		return kept
	var out: Dictionary = {"tracks": PackedInt32Array(), "note": ""}
	if kept.value.remembered:
		out.tracks = kept.value.tracks
	else:
		out.tracks = _feature_tracks(player, animation)
	if not kept.value.dropped.is_empty():
		out.note = (
			"The clip has no track %s any more: left out of the checked tracks."
			% ", ".join(kept.value.dropped)
		)
	return DragimationOutcome.ok(out)


func _feature_tracks(player: AnimationPlayer, animation: Animation) -> PackedInt32Array:
	var root: Node = player.get_node_or_null(player.root_node)
	return TrackScope.for_feature(animation, root, feature, bone)
