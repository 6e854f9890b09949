extends RefCounted
## Which tracks of an animation a timing retimes: all of them, the feature's
## (the node or bone and what hangs below it), a checked list, or those whose
## path matches a glob. A scope is a sorted PackedInt32Array of track
## indices, good for the plan it is made for (DragimationRetimer.plan takes
## it, and the other tracks keep their keys exactly); the kept timing knows
## tracks by path and type. Runtime-safe: no editor API.
##
## The checked list of a clip is remembered in its metadata (CHECKED_META,
## track by track: each path as `inspect` prints it with the kinds checked),
## so it travels with the clip as its kept timing does.

## The metadata key of a clip's checked list ({path: PackedStringArray of kinds}).
const CHECKED_META: StringName = &"dragimation_checked_tracks"
## The kinds of track by Animation.TrackType, as `inspect` names them.
const TYPES: PackedStringArray = [
	"value",
	"position_3d",
	"rotation_3d",
	"scale_3d",
	"blend_shape",
	"method",
	"bezier",
	"audio",
	"animation"
]


## The tracks whose path, as `inspect` prints it ("Node:property",
## "Skeleton3D:bone"), matches glob (String.match: * and ?, case-sensitive).
static func matching(animation: Animation, glob: String) -> PackedInt32Array:
	var out: PackedInt32Array = PackedInt32Array()
	for t: int in animation.get_track_count():
		if str(animation.track_get_path(t)).match(glob):
			out.append(t)
	return out


## The tracks whose path is one of paths (a checked list): an outcome whose
## value is the PackedInt32Array of them; a path no track has is refused.
static func from_paths(animation: Animation, paths: PackedStringArray) -> DragimationOutcome:
	var out: PackedInt32Array = PackedInt32Array()
	for path: String in paths:
		var found: bool = false
		for t: int in animation.get_track_count():
			if str(animation.track_get_path(t)) == path:
				found = true
				if not t in out:
					out.append(t)
		if not found:
			return DragimationOutcome.failed(
				ERR_DOES_NOT_EXIST, "the animation has no track '%s'" % path
			)
	out.sort()
	return DragimationOutcome.ok(out)


## The track paths of animation, as `inspect` prints them, each once, in
## track order (a node's position, rotation and scale tracks share a path).
static func paths(animation: Animation) -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	for t: int in animation.get_track_count():
		var path: String = str(animation.track_get_path(t))
		if not path in out:
			out.append(path)
	return out


## The kinds (TYPES) of the tracks of animation with path path, each once,
## in track order ("position_3d", "rotation_3d").
static func kinds(animation: Animation, path: String) -> PackedStringArray:
	var names: PackedStringArray = PackedStringArray()
	for t: int in animation.get_track_count():
		if str(animation.track_get_path(t)) == path:
			var kind: String = TYPES[animation.track_get_type(t)]
			if not kind in names:
				names.append(kind)
	return names


## The checked list remembered for animation, track by track: the outcome's
## value is {"remembered" (false before the first choice), "tracks" (the
## checked tracks the clip has, sorted), "dropped" (what the list names that
## the clip no longer has, each once: "path (kind)", or a path of an old
## list)}. The list is a Dictionary {path: PackedStringArray of kinds}, as
## checked_list makes it; a list of paths (as kept before tracks were
## checked one by one) means every track of each path. Refused
## (ERR_INVALID_DATA) when the metadata is neither, e.g. edited by hand.
static func checked(animation: Animation) -> DragimationOutcome:
	var out: Dictionary = {
		"remembered": false, "tracks": PackedInt32Array(), "dropped": PackedStringArray()
	}
	if not animation.has_meta(CHECKED_META):
		return DragimationOutcome.ok(out)
	var kept: Variant = animation.get_meta(CHECKED_META)
	var named: Dictionary = _checked_names(kept)
	if named.is_empty() and not _is_empty_list(kept):
		return DragimationOutcome.failed(
			ERR_INVALID_DATA,
			(
				(
					"The clip's checked tracks (metadata %s) are not a list of tracks; "
					+ "check the tracks to time again."
				)
				% CHECKED_META
			)
		)
	out.remembered = true
	# Each track once: a list edited by hand may name one many times.
	var found: Dictionary = {}
	for t: int in animation.get_track_count():
		var path: String = str(animation.track_get_path(t))
		var kinds_checked: Variant = named.get(path)
		if kinds_checked == null:
			continue
		var kind: String = TYPES[animation.track_get_type(t)]
		if kinds_checked.is_empty() or kind in kinds_checked:
			out.tracks.append(t)
			found[path + " (" + kind + ")"] = true
			found[path] = true
	for path: String in named:
		var kinds_checked: PackedStringArray = named[path]
		if kinds_checked.is_empty():
			if not found.has(path):
				out.dropped.append(path)
			continue
		for kind: String in kinds_checked:
			if not found.has(path + " (" + kind + ")"):
				out.dropped.append(path + " (" + kind + ")")
	return DragimationOutcome.ok(out)


## The checked list of animation's tracks (indices) as checked() reads it
## and the clip keeps it: {path: PackedStringArray of the kinds checked}.
static func checked_list(animation: Animation, tracks: PackedInt32Array) -> Dictionary:
	var out: Dictionary = {}
	for t: int in tracks:
		var path: String = str(animation.track_get_path(t))
		var kind: String = TYPES[animation.track_get_type(t)]
		var checked_kinds: PackedStringArray = out.get(path, PackedStringArray())
		if not kind in checked_kinds:
			checked_kinds.append(kind)
		out[path] = checked_kinds
	return out


## The feature's tracks: those animating feature or a node below it, and,
## when bone >= 0 on a Skeleton3D, only that bone and the bones below it.
## root is the node the animation's paths start from (the player's root
## node).
static func for_feature(
	animation: Animation, root: Node, feature: Node, bone: int = -1
) -> PackedInt32Array:
	var out: PackedInt32Array = PackedInt32Array()
	if animation == null or root == null or feature == null:
		return out
	var skeleton: Skeleton3D = feature as Skeleton3D if bone >= 0 else null
	for t: int in animation.get_track_count():
		var path: NodePath = animation.track_get_path(t)
		var target: Node = root.get_node_or_null(NodePath(path.get_concatenated_names()))
		if target == null:
			continue
		if skeleton != null:
			if target != skeleton or path.get_subname_count() == 0:
				continue
			var track_bone: int = skeleton.find_bone(path.get_subname(0))
			if track_bone >= 0 and _bone_below(skeleton, track_bone, bone):
				out.append(t)
		elif target == feature or feature.is_ancestor_of(target):
			out.append(t)
	return out


# What a kept list names: {path: PackedStringArray of kinds (empty: every
# kind, as an old list of paths meant)}, each path once; {} when it is not a
# list (or names nothing).
static func _checked_names(kept: Variant) -> Dictionary:
	var out: Dictionary = {}
	if kept is PackedStringArray:
		for path: String in kept as PackedStringArray:
			out[path] = PackedStringArray()
		return out
	if not kept is Dictionary:
		return {}
	for path: Variant in kept:
		var named: Variant = (kept as Dictionary)[path]
		if not path is String or not named is PackedStringArray:
			return {}
		var kinds_named: PackedStringArray = PackedStringArray()
		for kind: String in named as PackedStringArray:
			if not kind in TYPES:
				return {}
			if not kind in kinds_named:
				kinds_named.append(kind)
		if kinds_named.is_empty():
			return {}
		out[path] = kinds_named
	return out


# An empty list is a choice too (nothing checked), of either form.
static func _is_empty_list(kept: Variant) -> bool:
	return (
		(kept is PackedStringArray and (kept as PackedStringArray).is_empty())
		or (kept is Dictionary and (kept as Dictionary).is_empty())
	)


static func _bone_below(skeleton: Skeleton3D, bone: int, ancestor: int) -> bool:
	var b: int = bone
	while b >= 0:
		if b == ancestor:
			return true
		b = skeleton.get_bone_parent(b)
	return false
