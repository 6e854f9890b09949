extends "res://tests/runner/test_case.gd"
## DragimationTimeMap.source_at gives the very bits of TimeMapOps._source_at,
## the GDScript copy compose() used for its bit-exact identity stretches, on
## every kind of point compose() asks about: tuples, untouched ends and
## stretches, acted stretches, holds, -0.0. Delete this file together with
## TimeMapOps._source_at once compose() calls the native source_at.

const TimeMapOps: GDScript = preload("res://addons/dragimation/timing/time_map_ops.gd")


func test_native_source_at_has_the_bits_of_the_gdscript_copy() -> void:
	var maps: Array[Array] = [
		[[0.3, 0.5, 0.9, 1.7], [0.3, 0.8, 0.9, 1.7]],
		[[0.0, 1.0], [0.5, 1.5]],
		[[-1.0, -0.0, 0.1, 0.7, 2.0], [0.0, 0.35, 0.6, 0.95, 3.0]],
		[[0.0, 1.0, 1.0, 2.0], [0.0, 1.0, 3.0, 4.0]],
		[[0.25], [0.25]],
		[[0.0, 0.1, 0.2, 0.3], [0.0, 0.1, 0.2, 0.3]],
	]
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 13
	for m: int in 20:
		maps.append(_random_map(rng))
	var compared: int = 0
	for pair: Array in maps:
		var source: PackedFloat64Array = PackedFloat64Array(pair[0])
		var playback: PackedFloat64Array = PackedFloat64Array(pair[1])
		var map: DragimationTimeMap = DragimationTimeMap.new()
		assert_eq(map.from_dictionary(_file(source, playback)), OK, map.get_error_message())
		for x: float in _points_to_ask(rng, playback):
			var native: float = map.source_at(x)
			var copy: float = TimeMapOps._source_at(source, playback, x)
			assert_eq(_bits(native), _bits(copy), "source_at(%s) on %s" % [var_to_str(x), pair])
			compared += 1
	assert_gt(compared, 1000, "enough points compared")


# Every tuple, its neighbours one ulp away, midpoints, random points inside,
# and points before and after the map.
func _points_to_ask(rng: RandomNumberGenerator, playback: PackedFloat64Array) -> Array[float]:
	var out: Array[float] = [-1e6, playback[0] - 3.7, playback[-1] + 11.3, 1e6]
	for i: int in playback.size():
		out.append(playback[i])
		out.append(_next_after(playback[i], INF))
		out.append(_next_after(playback[i], -INF))
		if i > 0:
			out.append((playback[i - 1] + playback[i]) * 0.5)
	for i: int in 40:
		out.append(rng.randf_range(playback[0] - 1.0, playback[-1] + 1.0))
	return out


# A finalized map of random stretches: some untouched (source = playback),
# some acted, some holds.
func _random_map(rng: RandomNumberGenerator) -> Array:
	var source: Array[float] = [rng.randf_range(0.0, 1.0)]
	var playback: Array[float] = [source[0] if rng.randf() < 0.5 else rng.randf_range(0.0, 2.0)]
	for i: int in rng.randi_range(1, 12):
		var kind: float = rng.randf()
		var p: float = playback[-1] + rng.randf_range(0.01, 0.5)
		var s: float = source[-1]
		if kind < 0.4 and p > s:
			s = p  # back on the authored timing: an untouched stretch may follow
		elif kind < 0.8:
			s += rng.randf_range(0.0, 0.5)
		source.append(s)
		playback.append(p)
	return [source, playback]


func _file(source: PackedFloat64Array, playback: PackedFloat64Array) -> Dictionary:
	return {"format": "dragimation-time-map", "version": 1, "source": source, "playback": playback}


func _bits(x: float) -> PackedByteArray:
	return PackedFloat64Array([x]).to_byte_array()


# The double next to x towards to (x and to finite or infinite, x != to).
func _next_after(x: float, to: float) -> float:
	var bytes: PackedByteArray = PackedFloat64Array([x]).to_byte_array()
	var bits: int = bytes.decode_s64(0)
	if x == 0.0:
		bits = 1 if to > 0.0 else (1 | (1 << 63))
	elif (x > 0.0) == (to > x):
		bits += 1
	else:
		bits -= 1
	bytes.encode_s64(0, bits)
	return bytes.to_float64_array()[0]
