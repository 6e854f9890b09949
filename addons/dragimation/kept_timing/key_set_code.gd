extends RefCounted
## A track's key times as the kept timing stores them (format 6): its
## original key times, its key times now, which of its keys a timing added
## and a bezier track's handle times, coded exactly into one entry
## {"count", "bytes", "check", "data"} that tracks with the same key times
## share, and read back with a check of the entry itself.
##
## The stream is little-endian 64-bit words: the number of original keys, the
## number of keys now, the flags (HANDLES: handle times follow; NOW_ORIGINAL:
## the times now are the original times, not stored again); then each array
## of times as its mode (BY_DIFFERENCE: each time's IEEE-754 bits minus the
## bits of the time before, every time of one sign, so no difference
## overflows; BY_XOR: the bits XOR the bits of the time before) and one word
## per time: original, now (unless NOW_ORIGINAL), then the index in now of
## each added key (increasing), then in x and out x (with HANDLES). "data"
## is that stream deflated, in base64; "bytes" its length; "count" the keys
## now; "check" the first 16 hex digits of the SHA-256 of "data".

const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const DeflatedEntry := preload("res://addons/dragimation/kept_timing/deflated_entry.gd")
## The flags word.
const HANDLES: int = 1
const NOW_ORIGINAL: int = 2
## The modes of an array of times.
const BY_DIFFERENCE: int = 0
const BY_XOR: int = 1
## The most keys one track may hold in a record: a count above it is damage,
## refused before anything is allocated for it.
const MOST_KEYS: int = 1 << 26
## The words before the arrays: the two counts and the flags.
const HEAD_WORDS: int = 3
const INT64_MAX: int = 9223372036854775807


## The entry of track's key times (its path, type and timing are not in it).
static func encode(track: TimedTrack) -> Dictionary:
	var handles: bool = track.type == Animation.TYPE_BEZIER
	var same: bool = track.now == track.original
	var words: PackedInt64Array = PackedInt64Array(
		[
			track.original.size(),
			track.now.size(),
			(HANDLES if handles else 0) | (NOW_ORIGINAL if same else 0),
		]
	)
	words.append_array(_coded(track.original))
	if not same:
		words.append_array(_coded(track.now))
	for k: int in track.added.size():
		if track.added[k] != 0:
			words.append(k)
	if handles:
		words.append_array(_coded(track.in_x))
		words.append_array(_coded(track.out_x))
	var stream: PackedByteArray = words.to_byte_array()
	var data: String = Marshalls.raw_to_base64(stream.compress(FileAccess.COMPRESSION_DEFLATE))
	return {
		"count": track.now.size(),
		"bytes": stream.size(),
		"check": DeflatedEntry.check_of(data),
		"data": data,
	}


## The arrays an entry holds, as format 5 stored them in a track's entry
## ({"original", "in_x", "out_x"}: PackedInt64Arrays of the times' bits;
## "now": PackedFloat64Array; "added": PackedInt32Array, one per key now)
## plus "handles" (bool), or why the entry is not one. The times themselves
## (finite, ordered) are checked by the caller, as for format 5.
static func decode(entry: Variant) -> Variant:
	var words: Variant = _words(entry)
	if words is String:
		return words
	var w: PackedInt64Array = words
	var original_count: int = w[0]
	var count: int = w[1]
	var flags: int = w[2]
	if original_count < 0 or original_count > count or count > MOST_KEYS or count != entry.count:
		return "its key counts (%d original, %d now) do not fit its count" % [w[0], w[1]]
	if flags < 0 or flags > (HANDLES | NOW_ORIGINAL):
		return "its flags are not known"
	var same: bool = flags & NOW_ORIGINAL != 0
	var handles: bool = flags & HANDLES != 0
	if same and count != original_count:
		return "its keys now are said to be the original ones, but there are more"
	# Each array is its mode and its times: the original times, the times
	# now unless they are those, the added keys' indices, the handle times.
	var wanted: int = HEAD_WORDS + 1 + original_count
	wanted += 0 if same else 1 + count
	wanted += count - original_count
	wanted += 2 * (1 + original_count) if handles else 0
	if w.size() != wanted:
		return "it holds %d words, its counts need %d" % [w.size(), wanted]
	var at: int = HEAD_WORDS
	var out: Dictionary = {"handles": handles}
	var read: Variant = _times(w, at, original_count)
	if read is String:
		return "original: " + read
	out["original"] = read
	at += 1 + original_count
	if same:
		out["now"] = (read as PackedInt64Array).to_byte_array().to_float64_array()
	else:
		read = _times(w, at, count)
		if read is String:
			return "now: " + read
		out["now"] = (read as PackedInt64Array).to_byte_array().to_float64_array()
		at += 1 + count
	var mask: PackedInt32Array = PackedInt32Array()
	mask.resize(count)
	mask.fill(0)
	for i: int in count - original_count:
		var k: int = w[at + i]
		if k < 0 or k >= count or (i > 0 and k <= w[at + i - 1]):
			return "the added keys are not increasing indices of its keys"
		mask[k] = 1
	out["added"] = mask
	at += count - original_count
	if handles:
		for key: String in ["in_x", "out_x"]:
			read = _times(w, at, original_count)
			if read is String:
				return "%s: %s" % [key, read]
			out[key] = read
			at += 1 + original_count
	return out


# The words of entry's stream, checked against its own "bytes" and "check",
# or why they are not.
static func _words(entry: Variant) -> Variant:
	var stream: Variant = DeflatedEntry.inflate(entry, _room)
	return stream if stream is String else (stream as PackedByteArray).to_int64_array()


# The most bytes a stream of count keys' times takes (the head, four modes,
# 3 words a key for the original times and handles, 2 for the times now and
# the added indices), or why size bytes cannot be one.
static func _room(count: int, size: int) -> Variant:
	var most: int = 8 * (HEAD_WORDS + 4 + 4 * count)
	if count < 0 or count > MOST_KEYS or size < HEAD_WORDS * 8 or size % 8 != 0 or size > most:
		return "%d bytes are not a stream of %d keys' times" % [size, count]
	return most


# The bits of times, by the mode that keeps every difference in range.
static func _coded(times: PackedFloat64Array) -> PackedInt64Array:
	var bits: PackedInt64Array = times.to_byte_array().to_int64_array()
	var negative: int = 0
	for b: int in bits:
		if b < 0:
			negative += 1
	var by_xor: bool = negative != 0 and negative != bits.size()
	var out: PackedInt64Array = PackedInt64Array()
	out.resize(bits.size() + 1)
	out[0] = BY_XOR if by_xor else BY_DIFFERENCE
	var before: int = 0
	for i: int in bits.size():
		out[i + 1] = (bits[i] ^ before) if by_xor else (bits[i] - before)
		before = bits[i]
	return out


# The bits of the count times coded from word at of w on (its mode, then
# the times), or why they are not.
static func _times(w: PackedInt64Array, at: int, count: int) -> Variant:
	var mode: int = w[at]
	if mode != BY_DIFFERENCE and mode != BY_XOR:
		return "its mode %d is not known" % mode
	var bits: PackedInt64Array = w.slice(at + 1, at + 1 + count)
	var before: int = 0
	for i: int in count:
		if mode == BY_XOR:
			bits[i] ^= before
		else:
			# The encoder saw times of one sign, so no sum overflows; a
			# damaged word could, and is refused before it is added.
			if (
				(before >= 0 and bits[i] > INT64_MAX - before)
				or (before < 0 and bits[i] < -INT64_MAX - 1 - before)
			):
				return "a difference leaves the range of 64 bits"
			bits[i] += before
		before = bits[i]
	return bits
