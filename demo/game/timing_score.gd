extends RefCounted
## The paper's measure of a timing (after Terra & Metoyer): the mean absolute
## offset between achieved and target key times, in frames. Of a set of
## trials the best (lowest) counts. Results go to a CSV under user://.

const CSV_HEADER: PackedStringArray = [
	"time", "scene", "technique", "trial", "error_frames", "keys"
]


## Mean |achieved - target| over the keys, in frames at fps. NAN when the
## key counts differ (a broken trial, never a score).
static func frame_error(
	achieved: PackedFloat64Array, target: PackedFloat64Array, fps: float
) -> float:
	if achieved.size() != target.size() or achieved.is_empty():
		return NAN
	var total: float = 0.0
	for i: int in achieved.size():
		total += absf(achieved[i] - target[i])
	return total / achieved.size() * fps


## The lowest score of errors (NAN entries are failed trials), or NAN.
static func best(errors: Array) -> float:
	var out: float = NAN
	for e: float in errors:
		if not is_nan(e) and (is_nan(out) or e < out):
			out = e
	return out


## Appends one row per trial to the CSV at path (written with a header when
## new). rows: Arrays in CSV_HEADER's order. Returns OK or the error.
static func append_csv(path: String, rows: Array) -> Error:
	var exists: bool = FileAccess.file_exists(path)
	var file: FileAccess = FileAccess.open(
		path, FileAccess.READ_WRITE if exists else FileAccess.WRITE
	)
	if file == null:
		return FileAccess.get_open_error()
	file.seek_end()
	if not exists:
		file.store_csv_line(CSV_HEADER)
	for row: Array in rows:
		var line: PackedStringArray = PackedStringArray()
		for value: Variant in row:
			line.append(str(value))
		file.store_csv_line(line)
	file.close()
	return OK
