@tool
extends "res://tests/runner/test_case.gd"
## The retimer and the drag on every animation of every real asset (glTF
## samples, the Fox, Godot demo scenes), in a throwaway project that imported
## them. Run by tools/dev test through tools/asset_project.py.

const Fixtures := preload("res://tests/support/fixtures.gd")
const Assets := preload("res://tests/assets/asset_scenes.gd")
## Path samples per second for the Fox drag.
const SAMPLE_RATE: float = DragimationPathSampler.DEFAULT_RATE


func test_assets_are_there() -> void:
	var files: PackedStringArray = Assets.files()
	assert_gt(files.size(), 5, "the shared assets were copied and imported")
	for file: String in files:
		var root: Node = Assets.instantiate(file)
		assert_not_null(root, "%s loads" % file)
		if root != null:
			assert_gt(Assets.players(root).size(), 0, "%s has an AnimationPlayer" % file)
			root.free()


func test_identity_map_leaves_every_animation_unchanged() -> void:
	_each_animation(
		func(file: String, name: String, animation: Animation) -> void:
			var copy: Animation = animation.duplicate(true)
			var before: Array = Fixtures.dump(copy)
			var map: DragimationTimeMap = Fixtures.time_map([0.0, copy.length], [0.0, copy.length])
			var result: DragimationRetimePlan = DragimationRetimer.retime(copy, map)
			assert_true(result.is_ok(), "%s %s: %s" % [file, name, result.message])
			assert_eq(Fixtures.dump(copy), before, "%s %s unchanged key by key" % [file, name])
	)


func test_random_monotonic_map() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 20121
	_each_animation(
		func(file: String, name: String, animation: Animation) -> void:
			var copy: Animation = animation.duplicate(true)
			var before: Array = Fixtures.dump(copy)
			var map: DragimationTimeMap = _random_map(rng, copy.length)
			var result: DragimationRetimePlan = DragimationRetimer.retime(copy, map)
			assert_true(result.is_ok(), "%s %s: %s" % [file, name, result.message])
			var after: Array = Fixtures.dump(copy)
			assert_almost_eq(
				copy.length, map.playback_at(animation.length), 1e-5, "%s %s length" % [file, name]
			)
			var bad: int = 0
			for t: int in copy.get_track_count():
				var old_keys: Array = before[3 + t][before[3 + t].size() - 1]
				var new_keys: Array = after[3 + t][after[3 + t].size() - 1]
				assert_eq(
					new_keys.size(), old_keys.size(), "%s %s track %d key count" % [file, name, t]
				)
				for k: int in mini(old_keys.size(), new_keys.size()):
					var expected: float = map.playback_at(old_keys[k][0])
					if (
						absf(new_keys[k][0] - expected) > 1e-6
						or not _same_value(new_keys[k][2], old_keys[k][2])
					):
						bad += 1
					if k > 0 and not new_keys[k][0] > new_keys[k - 1][0]:
						bad += 1
			assert_eq(
				bad, 0, "%s %s: every key at the inverse map, in order, value kept" % [file, name]
			)
	)


func test_undo_restores_every_animation_exactly() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 7
	_each_animation(
		func(file: String, name: String, animation: Animation) -> void:
			var copy: Animation = animation.duplicate(true)
			var before: Array = Fixtures.dump(copy)
			var planned: DragimationRetimePlan = DragimationRetimer.plan(
				copy, _random_map(rng, copy.length)
			)
			assert_true(planned.is_ok(), "%s %s: %s" % [file, name, planned.message])
			DragimationRetimer.apply(copy, planned)
			DragimationRetimer.revert(copy, planned)
			assert_eq(Fixtures.dump(copy), before, "%s %s restored exactly" % [file, name])
	)


func test_imported_animations_are_refused_untouched() -> void:
	var refused: int = 0
	for file: String in Assets.files():
		if file.get_extension() == "tscn":
			continue
		var root: Node = Assets.instantiate(file)
		for player: AnimationPlayer in Assets.players(root):
			for name: StringName in player.get_animation_list():
				var animation: Animation = player.get_animation(name)
				var before: Array = Fixtures.dump(animation)
				var map: DragimationTimeMap = Fixtures.time_map(
					[0.0, animation.length], [0.0, animation.length * 2.0]
				)
				var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
				assert_false(result.is_ok(), "%s %s must be refused" % [file, name])
				assert_has(result.message, "read-only")
				assert_eq(Fixtures.dump(animation), before, "%s %s untouched" % [file, name])
				refused += 1
		root.free()
	assert_gt(refused, 10, "every imported clip was tried")


func test_fox_bone_drag_reaches_target_timing() -> void:
	var root: Node = Assets.instantiate("res://data/gltf/Fox/Fox.glb")
	add_child_autofree(root)
	var player: AnimationPlayer = Assets.players(root)[0]
	var clip: StringName = &"Survey"
	var animation: Animation = player.get_animation(clip).duplicate(true)
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(clip, animation)
	player.add_animation_library(&"editable", library)
	var qualified: StringName = &"editable/Survey"
	var skeleton: Skeleton3D = root.find_children("*", "Skeleton3D")[0]
	var bone: int = skeleton.find_bone("b_Head_05")
	assert_gt(bone, -1, "the Fox has a head bone")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		player, qualified, skeleton, bone, SAMPLE_RATE
	)
	assert_true(sampled.is_ok(), sampled.message)
	var view: Dictionary = _front_view(sampled.points)
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	assert_true(drag.setup(sampled.times, _project(view, sampled.points)), drag.failure().message)
	var old_times: PackedFloat64Array = _all_key_times(animation)
	var length: float = animation.length
	player.assigned_animation = qualified
	player.seek(0.0, true)
	var here: Vector3 = DragimationPathSampler.feature_position(skeleton, bone)
	assert_true(
		drag.begin(_project(view, PackedVector3Array([here]))[0], 0.0, 50.0), drag.failure().message
	)
	# The target: slow in, fast out (playback = source^1.3 scaled to 1.2x length).
	var total: float = length * 1.2
	var events: int = ceili(total * 1000.0)
	for e: int in range(1, events + 1):
		var p: float = total * e / events
		player.seek(_target_source(p, length, total), true)
		var cursor: Vector3 = DragimationPathSampler.feature_position(skeleton, bone)
		drag.motion(_project(view, PackedVector3Array([cursor]))[0], 50.0 + p)
	var map: DragimationTimeMap = drag.finish(0.0, length)
	assert_not_null(map, drag.failure().message)
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	var new_times: PackedFloat64Array = _all_key_times(animation)
	assert_eq(new_times.size(), old_times.size(), "every bone key kept")
	var worst: float = 0.0
	for i: int in old_times.size():
		worst = maxf(worst, absf(new_times[i] - _target_playback(old_times[i], length, total)))
	assert_lt(worst, 0.001, "every bone track's keys within 1 ms of the target")


# The Fox's Walk made to loop, its front paw dragged from mid-way over the
# seam to 0.3 of the next time round at a slow-in pace.
func test_fox_walk_drag_across_the_seam() -> void:
	var root: Node = Assets.instantiate("res://data/gltf/Fox/Fox.glb")
	add_child_autofree(root)
	var player: AnimationPlayer = Assets.players(root)[0]
	var animation: Animation = player.get_animation(&"Walk").duplicate(true)
	animation.loop_mode = Animation.LOOP_LINEAR
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"Walk", animation)
	player.add_animation_library(&"editable", library)
	var qualified: StringName = &"editable/Walk"
	var skeleton: Skeleton3D = root.find_children("*", "Skeleton3D")[0]
	var bone: int = skeleton.find_bone("b_RightHand_08")
	assert_gt(bone, -1, "the Fox has a front paw")
	var sampled: DragimationSampledPath = DragimationPathSampler.sample(
		player, qualified, skeleton, bone, SAMPLE_RATE
	)
	assert_true(sampled.is_ok(), sampled.message)
	var view: Dictionary = _front_view(sampled.points)
	var length: float = animation.length
	var drag: DragimationDragPerformance = DragimationDragPerformance.new()
	drag.loop_length = length
	assert_true(drag.setup(sampled.times, _project(view, sampled.points)), drag.failure().message)
	var old_times: Array[PackedFloat64Array] = []
	for t: int in animation.get_track_count():
		old_times.append(Fixtures.times(animation, t))
	var start: float = 0.5 * length
	var stop: float = 1.3 * length  # on through the seam, to 0.3 of the loop
	var total: float = 1.2 * (stop - start)
	var paw_at: Callable = func(s: float) -> Vector2:
		player.seek(fposmod(s, length) if s > length else s, true)
		var at: Vector3 = DragimationPathSampler.feature_position(skeleton, bone)
		return _project(view, PackedVector3Array([at]))[0]
	player.assigned_animation = qualified
	assert_true(drag.begin(paw_at.call(start), start, 50.0), drag.failure().message)
	var events: int = ceili(total * 1000.0)
	for e: int in range(1, events + 1):
		var p: float = total * e / events
		var u: float = start + (stop - start) * pow(p / total, 1.0 / 1.3)
		drag.motion(paw_at.call(u), 50.0 + p)
	var map: DragimationTimeMap = drag.finish(0.0, length)
	assert_not_null(map, drag.failure().message)
	if map == null:
		return
	var result: DragimationRetimePlan = DragimationRetimer.retime(animation, map)
	assert_true(result.is_ok(), result.message)
	# When the pace reaches unrolled source s, and where each key should land
	# (TimeMapOps.wrap_seam: after the seam from 0, not acted kept, then the
	# part before the seam).
	var reached: Callable = func(s: float) -> float:
		return total * pow((s - start) / (stop - start), 1.3)
	var crossed: float = reached.call(length)
	var resumed: float = reached.call(stop) - crossed
	var after_seam: float = stop - length
	var worst: float = 0.0
	var keys: int = 0
	for t: int in animation.get_track_count():
		var got: PackedFloat64Array = Fixtures.times(animation, t)
		assert_eq(got.size(), old_times[t].size(), "track %d: every key once" % t)
		for i: int in mini(got.size(), old_times[t].size()):
			var k: float = old_times[t][i]
			var want: float = resumed + (start - after_seam) + reached.call(k)
			if k <= after_seam:
				want = reached.call(k + length) - crossed
			elif k < start:
				want = resumed + (k - after_seam)
			worst = maxf(worst, absf(got[i] - want))
			keys += 1
			if i > 0 and not got[i] > got[i - 1]:
				fail_test("track %d: key %d out of order" % [t, i])
	assert_gt(keys, 100, "the Walk's keys")
	assert_lt(worst, 0.25 / 30.0, "every key within a quarter frame of the pace (%s s)" % worst)


func _each_animation(check: Callable) -> void:
	var seen: int = 0
	for file: String in Assets.files():
		var root: Node = Assets.instantiate(file)
		if root == null:
			fail_test("%s does not load" % file)
			continue
		for player: AnimationPlayer in Assets.players(root):
			for name: StringName in player.get_animation_list():
				check.call(file, str(name), player.get_animation(name))
				seen += 1
		root.free()
	assert_gt(seen, 15, "every clip of every asset was checked")


# Key values match; a bezier key's handles scale in time, so of its value
# array [value, in.x, in.y, out.x, out.y, mode] only the x parts may differ.
func _same_value(a: Variant, b: Variant) -> bool:
	if a is Array and b is Array and a.size() >= 5 and a.size() == b.size():
		return a[0] == b[0] and a[2] == b[2] and a[4] == b[4] and a.slice(5) == b.slice(5)
	return a == b


func _random_map(rng: RandomNumberGenerator, length: float) -> DragimationTimeMap:
	var source: Array = [0.0]
	var playback: Array = [0.0]
	var count: int = rng.randi_range(2, 12)
	for i: int in range(1, count + 1):
		source.append(length * i / count)
		playback.append(playback[-1] + length / count * rng.randf_range(0.3, 3.0))
	return Fixtures.time_map(source, playback)


func _all_key_times(animation: Animation) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for t: int in animation.get_track_count():
		out.append_array(Fixtures.times(animation, t))
	return out


func _target_playback(s: float, length: float, total: float) -> float:
	return total * pow(s / length, 1.3)


func _target_source(p: float, length: float, total: float) -> float:
	return length * pow(clampf(p / total, 0.0, 1.0), 1.0 / 1.3)


# An orthographic view along the axis the path spans least, scaled to ~800 px.
func _front_view(points: PackedVector3Array) -> Dictionary:
	var lo: Vector3 = points[0]
	var hi: Vector3 = points[0]
	for p: Vector3 in points:
		lo = lo.min(p)
		hi = hi.max(p)
	var span: Vector3 = hi - lo
	var axes: Array[int] = [0, 1, 2]
	axes.sort_custom(func(a: int, b: int) -> bool: return span[a] > span[b])
	var scale: float = 800.0 / maxf(span[axes[0]], 1e-6)
	return {"u": axes[0], "v": axes[1], "lo": lo, "scale": scale}


func _project(view: Dictionary, points: PackedVector3Array) -> PackedVector2Array:
	var out: PackedVector2Array = PackedVector2Array()
	for p: Vector3 in points:
		var d: Vector3 = (p - view.lo) * view.scale
		out.append(Vector2(d[view.u], d[view.v]) + Vector2(100, 100))
	return out
