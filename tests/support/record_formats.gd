extends RefCounted
## The kept timing's record read and written here as docs/KEPT_TIMING.md and
## the codec's doc comment say its formats are, without the codec's own
## code: format 6's key sets decoded and coded word by word, a format 6
## record turned into the format 5 that held each track's arrays itself.

## The flags and modes of a key set's stream.
const HANDLES: int = 1
const NOW_ORIGINAL: int = 2
const BY_DIFFERENCE: int = 0
const BY_XOR: int = 1


## The words of a format 6 key set's stream (its data inflated).
static func words(key_set: Dictionary) -> PackedInt64Array:
	var packed: PackedByteArray = Marshalls.base64_to_raw(key_set.data)
	return packed.decompress(key_set.bytes, FileAccess.COMPRESSION_DEFLATE).to_int64_array()


## A format 6 key set's arrays: {"original", "now", "in_x", "out_x"}
## (PackedFloat64Arrays), "added" (PackedInt32Array mask), "handles".
static func arrays(key_set: Dictionary) -> Dictionary:
	var w: PackedInt64Array = words(key_set)
	var original_count: int = w[0]
	var count: int = w[1]
	var out: Dictionary = {"handles": w[2] & HANDLES != 0}
	var at: Array = [3]
	out["original"] = _times(w, at, original_count)
	out["now"] = out.original.duplicate() if w[2] & NOW_ORIGINAL else _times(w, at, count)
	var mask: PackedInt32Array = PackedInt32Array()
	mask.resize(count)
	mask.fill(0)
	for i: int in count - original_count:
		mask[w[at[0] + i]] = 1
	at[0] += count - original_count
	out["added"] = mask
	out["in_x"] = _times(w, at, original_count) if out.handles else PackedFloat64Array()
	out["out_x"] = _times(w, at, original_count) if out.handles else PackedFloat64Array()
	return out


## A key set entry for the arrays given (as arrays() returns them), each
## array coded in mode; its words changed by tamper (word index -> value)
## before it is deflated.
static func key_set(given: Dictionary, mode: int = BY_XOR, tamper: Dictionary = {}) -> Dictionary:
	var original: PackedFloat64Array = given.original
	var now: PackedFloat64Array = given.now
	var w: PackedInt64Array = PackedInt64Array(
		[original.size(), now.size(), HANDLES if given.get("handles", false) else 0]
	)
	for times: PackedFloat64Array in [original, now]:
		_append(w, times, mode)
	for k: int in now.size():
		if given.added[k] == 1:
			w.append(k)
	if given.get("handles", false):
		_append(w, given.in_x, mode)
		_append(w, given.out_x, mode)
	for i: int in tamper:
		w[i] = tamper[i]
	var stream: PackedByteArray = w.to_byte_array()
	var data: String = Marshalls.raw_to_base64(stream.compress(FileAccess.COMPRESSION_DEFLATE))
	return {
		"count": now.size(),
		"bytes": stream.size(),
		"check": data.sha256_text().left(16),
		"data": data,
	}


## data (a format 6 record) as format 5 wrote it: version 5, each track's
## entry holding its own arrays, no key sets.
static func as_format_five(data: Dictionary) -> Dictionary:
	var out: Dictionary = data.duplicate(true)
	out.version = 5
	out.erase("key_sets")
	for entry: Dictionary in out.tracks:
		var held: Dictionary = arrays(data.key_sets[entry.keys])
		entry.erase("keys")
		entry["original"] = _bits(held.original)
		entry["now"] = held.now
		entry["added"] = held.added
		if held.handles:
			entry["in_x"] = _bits(held.in_x)
			entry["out_x"] = _bits(held.out_x)
	return out


static func _times(w: PackedInt64Array, at: Array, count: int) -> PackedFloat64Array:
	var mode: int = w[at[0]]
	var bits: PackedInt64Array = PackedInt64Array()
	var before: int = 0
	for i: int in count:
		var word: int = w[at[0] + 1 + i]
		before = (word ^ before) if mode == BY_XOR else (before + word)
		bits.append(before)
	at[0] += 1 + count
	return bits.to_byte_array().to_float64_array()


static func _append(w: PackedInt64Array, times: PackedFloat64Array, mode: int) -> void:
	w.append(mode)
	var before: int = 0
	for b: int in _bits(times):
		w.append((b ^ before) if mode == BY_XOR else (b - before))
		before = b


static func _bits(times: PackedFloat64Array) -> PackedInt64Array:
	return times.to_byte_array().to_int64_array()
