extends "res://tests/runner/test_case.gd"
## The command line's reading of a time map file (time_map_file.gd): the
## lists read a piece at a time give what JSON.parse gives, bit for bit, and
## a file they do not fit is read by JSON.parse whole.

const TimeMapFile := preload("res://addons/dragimation/cli/files/time_map_file.gd")
const FOLDER: String = "user://test_time_map_file"


func before_each() -> void:
	DirAccess.make_dir_recursive_absolute(FOLDER)


func after_each() -> void:
	for name: String in DirAccess.get_files_at(FOLDER):
		DirAccess.remove_absolute(FOLDER.path_join(name))


func test_the_lists_read_in_pieces_are_what_json_reads() -> void:
	var rng: RandomNumberGenerator = RandomNumberGenerator.new()
	rng.seed = 11
	var source: Array = [0.0]
	var playback: Array = [0.0]
	for i: int in 60000:
		source.append(source[-1] + rng.randf_range(0.0, 2e-3))
		playback.append(
			playback[-1] + rng.randf_range(1e-7, 5e-3) * pow(10.0, rng.randi_range(-3, 3))
		)
	var data: Dictionary = {
		"format": "dragimation-time-map", "version": 1, "source": source, "playback": playback
	}
	var texts: Dictionary = {
		"as the bench writes it": JSON.stringify(data, "", false, true),
		"indented, keys sorted": JSON.stringify(data, "\t", true, true),
		"shortest digits": JSON.stringify(data),
	}
	# Exponents, -0, spaces and line breaks of every kind JSON allows.
	texts["by hand"] = (
		'{ "source" : [0, 1e-5, 2.5E+1 ,\r\n 30.0e0,\t40 ] ,\n"playback":[ -0, 0.5,1.5e-0, 2 ,3],'
		+ ' "format": "dragimation-time-map", "version": 1 }'
	)
	for label: String in texts:
		var bytes: PackedByteArray = (texts[label] as String).to_utf8_buffer()
		var fast: Variant = TimeMapFile.data_of(bytes)
		assert_eq(typeof(fast), TYPE_DICTIONARY, label + ": read in pieces")
		if typeof(fast) != TYPE_DICTIONARY:
			continue
		var whole: Dictionary = JSON.parse_string(texts[label])
		for key: String in ["source", "playback"]:
			assert_eq(typeof(fast[key]), TYPE_PACKED_FLOAT64_ARRAY, label)
			assert_eq(
				(fast[key] as PackedFloat64Array).to_byte_array(),
				PackedFloat64Array(whole[key]).to_byte_array(),
				"%s: %s bit for bit" % [label, key]
			)
		assert_eq(fast.format, whole.format, label)
		assert_eq(fast.version, whole.version, label)
	var read: DragimationOutcome = TimeMapFile.read(_file(texts["as the bench writes it"]))
	assert_true(read.is_ok(), read.message)
	if read.is_ok():
		var map: DragimationTimeMap = read.value
		assert_eq(map.size(), source.size())
		var whole: Dictionary = JSON.parse_string(texts["as the bench writes it"])
		assert_eq(map.get_playback(), PackedFloat64Array(whole.playback))


func test_a_file_the_pieces_do_not_fit_is_read_whole() -> void:
	var head: String = '"format": "dragimation-time-map", "version": 1'
	var cases: Dictionary = {
		"a list twice": '{%s, "source": [0, 1], "source": [0, 2], "playback": [0, 1]}' % head,
		"a string in a list": '{%s, "source": [0, "1"], "playback": [0, 1]}' % head,
		"a list in a list": '{%s, "source": [0, [1]], "playback": [0, 1]}' % head,
		"an object in a list": '{%s, "source": [0, {}], "playback": [0, 1]}' % head,
		"null in a list": '{%s, "source": [0, null], "playback": [0, 1]}' % head,
		"a list missing": '{%s, "source": [0, 1]}' % head,
		"two commas": '{%s, "source": [0,, 1], "playback": [0, 1]}' % head,
		"not a number": '{%s, "source": [0, 1x], "playback": [0, 1]}' % head,
		"an unended string": '{%s, "source": [0, 1], "playback": [0, 1], "x": "' % head,
		"broken elsewhere": '{%s, "source": [0, 1], "playback": [0, 1]' % head,
		"a list of something else": '[{%s, "source": [0, 1], "playback": [0, 1]}]' % head,
	}
	for label: String in cases:
		assert_eq(TimeMapFile.data_of((cases[label] as String).to_utf8_buffer()), null, label)
	# Whatever JSON accepts beyond the standard (a trailing comma, a leading
	# zero) is read as JSON reads it; two commas where the pieces meet are
	# refused as JSON refuses them.
	cases["a trailing comma"] = '{%s, "source": [0, 1,], "playback": [0, 1]}' % head
	cases["a leading zero"] = '{%s, "source": [0, 01], "playback": [0, 1]}' % head
	var numbers: String = ", ".join(range(TimeMapFile.PIECE_BYTES / 5).map(str))
	var comma: int = numbers.rfind(",", TimeMapFile.PIECE_BYTES - 2)
	var doubled: String = numbers.substr(0, comma) + "," + numbers.substr(comma)
	for shift: int in range(-1, 2):
		# Spaces before the numbers put the doubled comma where a piece
		# ends: the second comma at PIECE_BYTES into the list when shift is 0.
		var pad: String = " ".repeat(TimeMapFile.PIECE_BYTES - 1 - comma + shift)
		cases["two commas where pieces meet, %d" % shift] = (
			'{%s, "source": [%s%s], "playback": [0, 1]}' % [head, pad, doubled]
		)
	cases["a piece of spaces, then a comma"] = (
		'{%s, "source": [%s, 1], "playback": [0, 1]}'
		% [head, " ".repeat(TimeMapFile.PIECE_BYTES + 10)]
	)
	for label: String in cases:
		var text: String = cases[label]
		var json: JSON = JSON.new()
		var whole: Variant = json.data if json.parse(text) == OK else null
		var fast: Variant = TimeMapFile.data_of(text.to_utf8_buffer())
		if fast != null:
			assert_eq(
				typeof(whole), TYPE_DICTIONARY, label + ": read in pieces only what JSON reads"
			)
			if typeof(whole) == TYPE_DICTIONARY:
				for key: String in ["source", "playback"]:
					assert_eq(fast[key], PackedFloat64Array(whole[key]), "%s: %s" % [label, key])
		var read: DragimationOutcome = TimeMapFile.read(_file(text))
		var map: DragimationTimeMap = DragimationTimeMap.new()
		var expected: Error = (
			map.from_dictionary(whole) if typeof(whole) == TYPE_DICTIONARY else ERR_INVALID_DATA
		)
		assert_eq(read.is_ok(), expected == OK, label)
		if read.is_ok() and expected == OK:
			assert_eq((read.value as DragimationTimeMap).get_source(), map.get_source(), label)
	var missing: DragimationOutcome = TimeMapFile.read(FOLDER.path_join("none.json"))
	assert_eq(missing.error, ERR_FILE_NOT_FOUND)
	var not_json: DragimationOutcome = TimeMapFile.read(_file("{"))
	assert_has(not_json.message, "is not valid JSON")
	var no_map: DragimationOutcome = TimeMapFile.read(
		_file('{%s, "source": [0, 2, 1], "playback": [0, 1, 2]}' % head)
	)
	assert_eq(no_map.error, ERR_INVALID_DATA, "read in pieces, refused by the map's own check")


func _file(text: String) -> String:
	var path: String = FOLDER.path_join("map.json")
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	file.store_string(text)
	file.close()
	return ProjectSettings.globalize_path(path)
