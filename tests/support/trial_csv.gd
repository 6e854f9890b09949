extends RefCounted
## The demo's trial CSV read back, to check what timing_score.gd's
## append_csv wrote.


## The CSV at path as Dictionaries keyed by its header (error_frames and
## trial as numbers); empty when there is no file.
static func read(path: String) -> Array[Dictionary]:
	var out: Array[Dictionary] = []
	var file: FileAccess = FileAccess.open(path, FileAccess.READ)
	if file == null:
		return out
	var header: PackedStringArray = file.get_csv_line()
	while not file.eof_reached():
		var line: PackedStringArray = file.get_csv_line()
		if line.size() != header.size():
			continue
		var row: Dictionary = {}
		for i: int in header.size():
			row[header[i]] = line[i]
		row.trial = int(row.trial)
		row.error_frames = float(row.error_frames)
		out.append(row)
	return out
