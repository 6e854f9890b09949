@tool
extends RefCounted
## Builds the animated scenes the timing tests share.

const PassOptions := preload("res://addons/dragimation/kept_timing/pass_options.gd")


## A Node2D "Ball" bouncing right under an AnimationPlayer: keys equally
## spaced in time (0, 0.5, ..., 2.0 s), linear interpolation.
static func bouncing_ball_2d() -> Node:
	var root: Node2D = Node2D.new()
	root.name = "Root"
	var ball: Node2D = Node2D.new()
	ball.name = "Ball"
	ball.position = Vector2(7, 7)
	root.add_child(ball)
	var player: AnimationPlayer = AnimationPlayer.new()
	player.name = "Player"
	root.add_child(player)
	var animation: Animation = Animation.new()
	animation.length = 2.0
	var track: int = animation.add_track(Animation.TYPE_VALUE)
	animation.track_set_path(track, "Ball:position")
	animation.track_set_interpolation_type(track, Animation.INTERPOLATION_LINEAR)
	var points: Array[Vector2] = [
		Vector2(100, 400),
		Vector2(250, 150),
		Vector2(400, 400),
		Vector2(500, 250),
		Vector2(600, 400)
	]
	for i: int in points.size():
		animation.track_insert_key(track, 0.5 * i, points[i])
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"bounce", animation)
	player.add_animation_library(&"", library)
	return root


## An animation with one track of every kind, keys at uneven times.
static func every_track_kind() -> Animation:
	var a: Animation = Animation.new()
	a.length = 3.0
	a.step = 1.0 / 30.0
	a.loop_mode = Animation.LOOP_PINGPONG
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Node:modulate")
	a.value_track_set_update_mode(t, Animation.UPDATE_DISCRETE)
	a.track_insert_key(t, 0.0, Color.RED, 0.5)
	a.track_insert_key(t, 1.3, Color.BLUE, 2.0)
	a.track_insert_key(t, 2.9, Color.GREEN)
	t = a.add_track(Animation.TYPE_POSITION_3D)
	a.track_set_path(t, "Node3D")
	a.track_set_interpolation_type(t, Animation.INTERPOLATION_CUBIC)
	for i: int in 7:
		a.position_track_insert_key(t, 0.4 * i + 0.1, Vector3(i, i * i, -i))
	t = a.add_track(Animation.TYPE_ROTATION_3D)
	a.track_set_path(t, "Node3D")
	a.rotation_track_insert_key(t, 0.0, Quaternion.IDENTITY)
	a.rotation_track_insert_key(t, 2.0, Quaternion(Vector3.UP, 1.0))
	t = a.add_track(Animation.TYPE_SCALE_3D)
	a.track_set_path(t, "Node3D")
	a.scale_track_insert_key(t, 1.0, Vector3.ONE * 2.0)
	t = a.add_track(Animation.TYPE_BLEND_SHAPE)
	a.track_set_path(t, "Mesh:smile")
	a.blend_shape_track_insert_key(t, 0.5, 0.25)
	a.blend_shape_track_insert_key(t, 1.5, 1.0)
	t = a.add_track(Animation.TYPE_BEZIER)
	a.track_set_path(t, "Node:position:x")
	a.bezier_track_insert_key(t, 0.0, 1.0, Vector2(-0.1, 0.0), Vector2(0.3, 2.0))
	a.bezier_track_insert_key(t, 1.0, 5.0, Vector2(-0.2, -1.0), Vector2(0.2, 1.0))
	a.bezier_track_insert_key(t, 2.5, 2.0, Vector2(-0.4, 0.5), Vector2(0.1, 0.0))
	t = a.add_track(Animation.TYPE_METHOD)
	a.track_set_path(t, "Node")
	a.track_insert_key(t, 0.7, {"method": &"jump", "args": [1, "high"]})
	a.track_insert_key(t, 2.2, {"method": &"land", "args": []})
	t = a.add_track(Animation.TYPE_AUDIO)
	a.track_set_path(t, "Audio")
	a.audio_track_insert_key(t, 0.3, AudioStreamWAV.new(), 0.1, 0.2)
	t = a.add_track(Animation.TYPE_ANIMATION)
	a.track_set_path(t, "Other")
	a.animation_track_insert_key(t, 1.1, &"wave")
	a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(a.get_track_count() - 1, "Node:visible")
	return a


## Every key of every track as plain data, for exact comparisons.
static func dump(a: Animation) -> Array:
	var out: Array = [a.length, a.loop_mode, a.step]
	for t: int in a.get_track_count():
		var track: Array = [
			a.track_get_type(t),
			a.track_get_path(t),
			a.track_get_interpolation_type(t),
			a.track_is_enabled(t),
			a.track_get_interpolation_loop_wrap(t),
		]
		if a.track_get_type(t) == Animation.TYPE_VALUE:
			track.append(a.value_track_get_update_mode(t))
		var keys: Array = []
		for k: int in a.track_get_key_count(t):
			keys.append(
				[a.track_get_key_time(t, k), a.track_get_key_transition(t, k), _key_value(a, t, k)]
			)
		track.append(keys)
		out.append(track)
	return out


## Pass options from values by name (PassOptions' properties; "inbetweens"
## given a tolerance turns them on with it). An unknown name fails the
## calling test loudly.
static func options(values: Dictionary) -> PassOptions:
	var out: PassOptions = PassOptions.new()
	for name: String in values:
		if name == "inbetweens":
			out.inbetweens = true
			out.inbetween_tolerance = values[name]
		elif name in out:
			out.set(name, values[name])
		else:
			push_error("Fixtures.options: PassOptions has no '%s'" % name)
			assert(false, "unknown pass option " + name)
	return out


## The key times of track t.
static func times(a: Animation, t: int) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in a.track_get_key_count(t):
		out.append(a.track_get_key_time(t, k))
	return out


## A finalized time map from source/playback pairs.
static func time_map(source: Array, playback: Array) -> DragimationTimeMap:
	var m: DragimationTimeMap = DragimationTimeMap.new()
	(
		m
		. from_dictionary(
			{
				"format": "dragimation-time-map",
				"version": 1,
				"source": PackedFloat64Array(source),
				"playback": PackedFloat64Array(playback),
			}
		)
	)
	return m


static func _key_value(a: Animation, t: int, k: int) -> Variant:
	match a.track_get_type(t):
		Animation.TYPE_BEZIER:
			# [value, in.x, in.y, out.x, out.y] and, in editor builds, the handle mode.
			return a.track_get_key_value(t, k)
		Animation.TYPE_AUDIO:
			return [
				a.audio_track_get_key_stream(t, k),
				a.audio_track_get_key_start_offset(t, k),
				a.audio_track_get_key_end_offset(t, k),
			]
		_:
			return a.track_get_key_value(t, k)
