extends RefCounted
## The model's time map, written from the rules (docs/KEPT_TIMING.md) alone:
## (source, playback) tuples, source non-decreasing, playback increasing; a
## key at source s plays when the map first reaches s; outside the tuples
## both times go on at one to one. Brute force, and independent of the
## product (no DragimationTimeMap, no TimeMapOps).

const ModelMap := preload("res://tests/kept_timing/model/model_map.gd")

var source: PackedFloat64Array = PackedFloat64Array()
var playback: PackedFloat64Array = PackedFloat64Array()


static func of(s: PackedFloat64Array, p: PackedFloat64Array) -> ModelMap:
	var map: ModelMap = ModelMap.new()
	map.source = s.duplicate()
	map.playback = p.duplicate()
	return map


## Where the map first reaches source time s.
func playback_at(s: float) -> float:
	var n: int = source.size()
	if s < source[0]:
		return playback[0] + (s - source[0])
	if s > source[n - 1]:
		return playback[n - 1] + (s - source[n - 1])
	var j: int = 0
	while source[j] < s:
		j += 1
	if source[j] == s or j == 0:
		return playback[j]
	var rate: float = (playback[j] - playback[j - 1]) / (source[j] - source[j - 1])
	# An untouched stretch leaves its keys bit for bit.
	if rate == 1.0 and playback[j - 1] == source[j - 1]:
		return s
	return playback[j - 1] + (s - source[j - 1]) * rate


## The source time shown at playback time p.
func source_at(p: float) -> float:
	var n: int = playback.size()
	if p <= playback[0]:
		return p if source[0] == playback[0] else source[0] + (p - playback[0])
	if p >= playback[n - 1]:
		return p if source[n - 1] == playback[n - 1] else source[n - 1] + (p - playback[n - 1])
	var j: int = 0
	while playback[j] <= p:
		j += 1
	if playback[j - 1] == p:
		return source[j - 1]
	if source[j - 1] == playback[j - 1] and source[j] == playback[j]:
		return p
	var u: float = (p - playback[j - 1]) / (playback[j] - playback[j - 1])
	return source[j - 1] + (source[j] - source[j - 1]) * u


## The slope (playback per source second) of the stretch holding s that has
## source length (1 outside the tuples).
func rate_at(s: float) -> float:
	var n: int = source.size()
	if n < 2 or s < source[0] or s > source[n - 1]:
		return 1.0
	var j: int = 0
	while j < n and source[j] <= s:
		j += 1
	if j >= n:
		j = n - 1
	while j > 0 and not source[j] > source[j - 1]:
		j -= 1
	if j == 0:
		return 1.0
	var rate: float = (playback[j] - playback[j - 1]) / (source[j] - source[j - 1])
	return rate if rate > 0.0 and is_finite(rate) else 1.0


## The largest slope over the map's stretches (how much it can stretch an
## error in its source times).
func steepest() -> float:
	var most: float = 1.0
	for i: int in range(1, source.size()):
		if source[i] > source[i - 1]:
			most = maxf(most, (playback[i] - playback[i - 1]) / (source[i] - source[i - 1]))
	return most


## [first, last] playback of the hold at source s (two tuples or more with
## source s), or empty.
func hold_at(s: float) -> PackedFloat64Array:
	for i: int in range(source.size() - 1):
		if source[i] == s and source[i + 1] == s:
			var j: int = i + 1
			while j + 1 < source.size() and source[j + 1] == s:
				j += 1
			return PackedFloat64Array([playback[i], playback[j]])
	return PackedFloat64Array()


## This map with source and playback times multiplied by factor.
func scaled(factor: float) -> ModelMap:
	var out: ModelMap = ModelMap.of(source, playback)
	for i: int in source.size():
		out.source[i] *= factor
		out.playback[i] *= factor
	return out


## The rule of Keep the loop length: the map keeps length (playback_at(length)
## = length); the stretch after the acting, which the map only shifts,
## absorbs the change when it can (the acting ends before length); otherwise
## the acting, from where the map stops being the identity, is scaled to end
## at length. Keys before the acting never move; past length: the identity.
## null when it cannot (the map does not start at 0, or leaves no length).
func keep_length(length: float) -> ModelMap:
	if playback_at(0.0) != 0.0:
		return null
	var end: float = playback_at(length)
	if end == length:
		return self
	var s: PackedFloat64Array = PackedFloat64Array()
	var p: PackedFloat64Array = PackedFloat64Array()
	for i: int in source.size():
		if source[i] < length:
			s.append(source[i])
			p.append(playback[i])
	s.append(length)
	p.append(end)
	var n: int = s.size()
	var shift: float = end - length
	var tail: int = n - 1
	while (
		tail > 0
		and absf((p[tail - 1] - s[tail - 1]) - shift) <= 1e-12 * maxf(1.0, absf(p[tail - 1]))
	):
		tail -= 1
	if tail < n - 1 and p[tail] < length:
		s.resize(tail + 1)
		p.resize(tail + 1)
		s.append(length)
		p.append(length)
		return ModelMap.of(s, p)
	var start: int = 0
	while start + 1 < n and p[start + 1] == s[start + 1]:
		start += 1
	var from: float = s[start]
	if not is_finite(end) or end <= from:
		return null
	var factor: float = (length - from) / (end - from)
	for i: int in range(start + 1, n):
		p[i] = from + (p[i] - from) * factor
	p[n - 1] = length
	return ModelMap.of(s, p)
