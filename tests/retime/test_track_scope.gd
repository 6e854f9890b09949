extends "res://tests/runner/test_case.gd"
## Which tracks a timing retimes: all, the feature's (node or bone and what
## hangs below it), a checked list, a glob; plans narrowed to a scope.

const Fixtures := preload("res://tests/support/fixtures.gd")
const TrackScope := preload("res://addons/dragimation/retime/track_scope.gd")


func test_glob_over_paths_as_inspect_prints_them() -> void:
	var a: Animation = Fixtures.every_track_kind()
	assert_eq(TrackScope.matching(a, "Node3D"), PackedInt32Array([1, 2, 3]))
	assert_eq(TrackScope.matching(a, "Node:*"), PackedInt32Array([0, 5, 9]))
	assert_eq(TrackScope.matching(a, "*"), PackedInt32Array(range(a.get_track_count())))
	assert_eq(TrackScope.matching(a, "nothing*"), PackedInt32Array())
	assert_eq(TrackScope.matching(a, "node3d"), PackedInt32Array(), "case-sensitive, as paths are")


func test_checked_list() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var found: DragimationOutcome = TrackScope.from_paths(
		a, PackedStringArray(["Mesh:smile", "Node3D"])
	)
	assert_eq(found.error, OK, found.message)
	assert_eq(found.value, PackedInt32Array([1, 2, 3, 4]))
	var missing: DragimationOutcome = TrackScope.from_paths(a, PackedStringArray(["Ghost:x"]))
	assert_eq(missing.error, ERR_DOES_NOT_EXIST)
	assert_has(missing.message, "Ghost:x")


func test_paths_and_the_remembered_checked_list() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var paths: PackedStringArray = TrackScope.paths(a)
	assert_eq(paths[0], "Node:modulate")
	assert_eq(paths[1], "Node3D", "the position, rotation and scale tracks: one path")
	assert_eq(paths.size(), a.get_track_count() - 2)
	var none: DragimationOutcome = TrackScope.checked(a)
	assert_eq(none.error, OK)
	assert_false(none.value.remembered, "nothing remembered yet")
	var wrongs: Array = [
		["Node3D"],
		"Node3D",
		7,
		PackedInt32Array([1]),
		{"Node3D": "position_3d"},
		{"Node3D": PackedStringArray(["sideways_3d"])},
		{"Node3D": PackedStringArray()},
		{3: PackedStringArray(["value"])},
	]
	for wrong: Variant in wrongs:
		a.set_meta(TrackScope.CHECKED_META, wrong)
		var read: DragimationOutcome = TrackScope.checked(a)
		assert_eq(read.error, ERR_INVALID_DATA, "not a list of tracks: %s" % [wrong])
		assert_null(read.value)
	# A list of paths (as kept before): every track of each path.
	a.set_meta(TrackScope.CHECKED_META, PackedStringArray(["Ghost:x", "Node3D", "Mesh:smile"]))
	var kept: DragimationOutcome = TrackScope.checked(a)
	assert_eq(kept.error, OK)
	assert_true(kept.value.remembered)
	assert_eq(kept.value.tracks, PackedInt32Array([1, 2, 3, 4]))
	assert_eq(kept.value.dropped, PackedStringArray(["Ghost:x"]))
	a.set_meta(TrackScope.CHECKED_META, PackedStringArray())
	assert_true(TrackScope.checked(a).value.remembered, "an empty list is a choice too")
	assert_eq(TrackScope.checked(a).value.tracks, PackedInt32Array())
	a.set_meta(TrackScope.CHECKED_META, {})
	assert_true(TrackScope.checked(a).value.remembered, "of either kind")


# Tracks checked one by one: by path and kind, so a node's position and
# scale are apart; what the list names that the clip lacks is said once.
func test_the_checked_list_by_path_and_kind() -> void:
	var a: Animation = Fixtures.every_track_kind()
	var list: Dictionary = TrackScope.checked_list(a, PackedInt32Array([1, 3, 4]))
	assert_eq(
		list,
		{
			"Node3D": PackedStringArray(["position_3d", "scale_3d"]),
			"Mesh:smile": PackedStringArray(["blend_shape"]),
		}
	)
	a.set_meta(TrackScope.CHECKED_META, list)
	var kept: DragimationOutcome = TrackScope.checked(a)
	assert_eq(kept.error, OK, kept.message)
	assert_eq(kept.value.tracks, PackedInt32Array([1, 3, 4]), "not the rotation between them")
	var named: Dictionary = {
		"Node3D": PackedStringArray(["rotation_3d", "rotation_3d", "value"]),
		"Ghost": PackedStringArray(["position_3d"]),
	}
	a.set_meta(TrackScope.CHECKED_META, named)
	kept = TrackScope.checked(a)
	assert_eq(kept.value.tracks, PackedInt32Array([2]), "the rotation, once")
	assert_eq(kept.value.dropped, PackedStringArray(["Node3D (value)", "Ghost (position_3d)"]))


func test_feature_tracks_are_the_node_and_below() -> void:
	var root: Node3D = add_child_autofree(Node3D.new())
	var arm: Node3D = Node3D.new()
	arm.name = "Arm"
	root.add_child(arm)
	var hand: Node3D = Node3D.new()
	hand.name = "Hand"
	arm.add_child(hand)
	var other: Node3D = Node3D.new()
	other.name = "Other"
	root.add_child(other)
	var skeleton: Skeleton3D = Skeleton3D.new()
	skeleton.name = "Skeleton"
	root.add_child(skeleton)
	for bone: String in ["hips", "spine", "head", "leg"]:
		skeleton.add_bone(bone)
	skeleton.set_bone_parent(1, 0)
	skeleton.set_bone_parent(2, 1)
	skeleton.set_bone_parent(3, 0)
	var a: Animation = Animation.new()
	for path: String in [
		"Arm",
		"Arm/Hand:position",
		"Other:position",
		"Skeleton:spine",
		"Skeleton:head",
		"Skeleton:leg",
		"Gone"
	]:
		var t: int = a.add_track(Animation.TYPE_VALUE)
		a.track_set_path(t, path)
	assert_eq(TrackScope.for_feature(a, root, arm), PackedInt32Array([0, 1]))
	assert_eq(TrackScope.for_feature(a, root, hand), PackedInt32Array([1]))
	assert_eq(
		TrackScope.for_feature(a, root, skeleton, 1), PackedInt32Array([3, 4]), "spine and head"
	)
	assert_eq(TrackScope.for_feature(a, root, skeleton, 2), PackedInt32Array([4]))
	assert_eq(TrackScope.for_feature(a, root, skeleton), PackedInt32Array([3, 4, 5]), "the node")
	assert_eq(TrackScope.for_feature(a, root, null), PackedInt32Array())
