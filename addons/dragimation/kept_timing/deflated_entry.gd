extends RefCounted
## A deflated entry of the kept timing's record, {"count", "bytes", "check",
## "data"} ("data": a stream deflated, in base64; "bytes": the stream's
## length; "check": the first 16 hex digits of the SHA-256 of "data"), read
## back with the checks of its own, before anything is made of it: formats 3
## and 4 store timings so, format 6 its key sets; and the check and base64
## text that every coded entry of the record carries.

## The most deflate inflates a byte to: a larger "bytes" is damage, refused
## before a buffer that large is taken for it.
const DEFLATE_MOST: int = 1032
## What a read says of an entry whose check is not that of its data.
const NOT_CHECKED: String = "its data does not match its check (damaged or cut short)"


## The stream entry holds, or why it does not hold one. room(count, bytes)
## gives the most bytes a stream of count can take, or says (a String) why
## the entry's count and length do not go together.
static func inflate(entry: Variant, room: Callable) -> Variant:
	if typeof(entry) != TYPE_DICTIONARY:
		return "not a Dictionary"
	var count: Variant = entry.get("count")
	var size: Variant = entry.get("bytes")
	var data: Variant = entry.get("data")
	if typeof(count) != TYPE_INT or typeof(size) != TYPE_INT or typeof(data) != TYPE_STRING:
		return "count and bytes must be integers and data a String"
	if not checks(entry, data):
		return NOT_CHECKED
	var most: Variant = room.call(count, size)
	if most is String:
		return most
	if not is_base64(data):
		return "data is not base64"
	var packed: PackedByteArray = Marshalls.base64_to_raw(data)
	if packed.is_empty() or Marshalls.raw_to_base64(packed) != data:
		return "data is not base64"
	if size > DEFLATE_MOST * packed.size():
		return "data cannot inflate to %d bytes" % size
	# "bytes" is outside the check: inflated into room for the most the
	# count can take, a stream longer than "bytes" says is refused here,
	# where a buffer of "bytes" would be zlib's engine error.
	var stream: PackedByteArray = packed.decompress(
		mini(most, DEFLATE_MOST * packed.size()), FileAccess.COMPRESSION_DEFLATE
	)
	if stream.size() != size:
		return "data does not inflate to %d bytes" % size
	return stream


## The check a coded entry of the record carries of its data: the first 16
## hex digits of the data's SHA-256.
static func check_of(data: String) -> String:
	return data.sha256_text().left(16)


## True when entry's "check" is check_of(data).
static func checks(entry: Dictionary, data: String) -> bool:
	# A check of another type (a record edited by hand) is no match; != on
	# the two would be a script error, and the read would go on.
	var check: Variant = entry.get("check")
	return typeof(check) == TYPE_STRING and check == check_of(data)


## True when text is base64 as Marshalls writes it (checked before it is
## decoded: Godot complains aloud of text that is not).
static func is_base64(text: String) -> bool:
	return (
		text.length() % 4 == 0
		and RegEx.create_from_string("^[A-Za-z0-9+/]*={0,2}$").search(text) != null
	)
