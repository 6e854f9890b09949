extends "res://tests/runner/test_case.gd"
## A hostile reader of the command line's text edit (resource_text.gd): a
## file changed where the tool does not own it (line ends, a missing last
## newline, sections before the Animation's holding strings that look like
## headers and properties, an empty section, text beyond ASCII) gets the
## edit its plain twin gets, changed the same way; the edit made to the
## bytes is the edit made to the text; what is written loads as retimed.

const TextFiles := preload("res://tests/support/text_files.gd")
const Fixtures := preload("res://tests/support/fixtures.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
const AnimationCompare := preload("res://addons/dragimation/cli/files/animation_compare.gd")
const FOLDER: String = "user://test_resource_text_attacks"
# A section the tool does not own, before the Animation's: a multi-line
# string whose lines look like the [resource] header and its properties,
# with escaped quotes and a backslash before the closing quote.
const HOSTILE: String = (
	'[sub_resource type="Resource" id="Hostile_1"]\n'
	+ 'metadata/note = "a \\"quoted\\" word\n[resource]\nlength = 7.0\n'
	+ 'tracks/0/keys = {\n\\\\"\n'
	+ 'metadata/other = "[\\\\\\""\n\n'
	+ '[sub_resource type="Resource" id="Empty_1"]\n\n'
)
const VARIANTS: Array[String] = [
	"a comment line with a quote before it",
	"no last newline",
	"spaces around = as a hand may write them",
	"sections before it",
	"text beyond ASCII before it",
	"text beyond ASCII in it"
]


func before_each() -> void:
	DirAccess.make_dir_recursive_absolute(FOLDER)


func after_each() -> void:
	for name: String in DirAccess.get_files_at(FOLDER):
		DirAccess.remove_absolute(FOLDER.path_join(name))


func test_a_changed_file_gets_the_edit_of_its_plain_twin() -> void:
	var plain: String = _saved(_clip(), "plain.tres")
	for timed: bool in [false, true]:
		var loaded: Animation = _load_text(plain, "loaded.tres")
		_retime(loaded, timed)
		var expected: DragimationOutcome = ResourceText.retime_section(plain, "", loaded)
		assert_true(expected.is_ok(), expected.message)
		if not expected.is_ok():
			return
		for label: String in VARIANTS:
			var text: String = _variant(label, plain)
			var what: String = "%s%s" % [label, " (kept timing)" if timed else ""]
			assert_ne(text, plain, what + ": the variant differs")
			var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
			assert_true(edited.is_ok(), "%s: %s" % [what, edited.message])
			if not edited.is_ok():
				continue
			assert_eq(edited.value, _variant(label, expected.value), what + ": the twin's edit")
			var back: Animation = _load_text(edited.value, "back.tres")
			var same: DragimationOutcome = AnimationCompare.compare(loaded, back)
			assert_true(same.is_ok(), "%s: loads as retimed: %s" % [what, same.message])
			_assert_bytes_edit_is_text_edit(text, loaded, what)


func test_crlf_file_with_a_kept_timing_keeps_its_line_ends() -> void:
	# The kept timing's metadata line is added by the first retime and its
	# keys written whole when their count changes: in a file of CRLF lines
	# neither may bring bare LFs into it.
	var text: String = _saved(_clip(), "plain.tres").replace("\n", "\r\n")
	var loaded: Animation = _load_text(text, "crlf.tres")
	_retime(loaded, true)
	var last: int = loaded.get_track_count() - 1
	loaded.track_insert_key(last, 0.1, 0.5)
	var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
	assert_true(edited.is_ok(), edited.message)
	if not edited.is_ok():
		return
	var out: String = edited.value
	assert_eq(out.count("\n"), out.count("\r\n"), "no bare LF in a CRLF file")
	var back: Animation = _load_text(out, "crlf_back.tres")
	var same: DragimationOutcome = AnimationCompare.compare(loaded, back)
	assert_true(same.is_ok(), "loads as retimed: %s" % same.message)
	assert_eq(
		back.get_meta(DragimationTiming.META_KEY),
		loaded.get_meta(DragimationTiming.META_KEY),
		"the record as written"
	)


func test_metadata_around_the_kept_timing_stays_through_two_retimes() -> void:
	# Metadata of the user's before and after the kept timing's line, one a
	# multi-line string whose lines look like that line and a header: the
	# first retime adds the record, the second replaces it, the rest stays.
	var a: Animation = _clip()
	var trap: String = 'x\nmetadata/dragimation_timing = {\n[resource]\n"q\\'
	a.set_meta(&"aa_note", "before")
	a.set_meta(&"zz_note", trap)
	var text: String = _saved(a, "notes.tres")
	var loaded: Animation = _load_text(text, "notes_loaded.tres")
	for round: int in 2:
		_retime(loaded, true)
		var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
		assert_true(edited.is_ok(), edited.message)
		if not edited.is_ok():
			return
		text = edited.value
		assert_eq(
			text.count("\nmetadata/dragimation_timing = "), 2, "the record's line and the string's"
		)
		assert_true(text.contains(var_to_str(trap)), "the user's string as it was")
		var back: Animation = _load_text(text, "notes_back.tres")
		assert_eq(back.get_meta(&"zz_note"), trap, "round %d: the note after it" % round)
		assert_eq(back.get_meta(&"aa_note"), "before", "round %d: the note before it" % round)
		assert_eq(
			back.get_meta(DragimationTiming.META_KEY),
			loaded.get_meta(DragimationTiming.META_KEY),
			"round %d: the record as the retime made it" % round
		)
		var same: DragimationOutcome = AnimationCompare.compare(loaded, back)
		assert_true(same.is_ok(), "round %d: %s" % [round, same.message])


func test_an_unclosed_string_before_the_section_is_refused() -> void:
	# A quote never closed (a file cut or edited by hand) hides every header
	# after it: the edit is refused, never made somewhere else.
	var plain: String = _saved(_clip(), "plain.tres")
	var text: String = plain.replace(
		"[resource]\n",
		'[sub_resource type="Resource" id="Cut_1"]\nmetadata/x = "cut\n\n[resource]\n'
	)
	var loaded: Animation = _load_text(plain, "loaded.tres")
	_retime(loaded, false)
	var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
	assert_eq(edited.error, ERR_PARSE_ERROR, "refused")
	assert_has(edited.message, "[resource]")


func test_compare_is_never_looser_than_key_by_key() -> void:
	var a: Animation = _clip()
	# A shallow copy shares the audio key's stream, so it starts the same.
	assert_true(AnimationCompare.compare(a, a.duplicate()).is_ok(), "a copy is the same")
	var last: int = a.get_track_count() - 1
	for label: String in [
		"an int value for a float",
		"a time one float32 step later",
		"a StringName argument for a String",
		"another transition",
	]:
		var b: Animation = a.duplicate()
		match label:
			"an int value for a float":
				b.track_set_key_value(last, 1, 1)
			"a time one float32 step later":
				var time: float = b.track_get_key_time(last, 2)
				b.track_set_key_time(last, 2, time + time * 1.2e-7)
			"a StringName argument for a String":
				b.track_set_key_value(6, 0, {"method": &"jump", "args": [1, &"high"]})
			"another transition":
				b.track_set_key_transition(1, 3, 0.5)
		assert_false(AnimationCompare.compare(a, b).is_ok(), label + ": a difference")
	var rounded: Animation = a.duplicate()
	rounded.track_set_key_value(last, 0, PackedFloat32Array([0.1])[0])
	a.track_set_key_value(last, 0, 0.1)
	assert_true(AnimationCompare.compare(a, rounded).is_ok(), "a value equal as float32 is same")


# text changed as the variant label changes it.
func _variant(label: String, text: String) -> String:
	var out: String = text
	match label:
		"a comment line with a quote before it":
			# Godot's loader skips a ";" comment to its line's end.
			out = text.replace("[resource]\n", '; the "walk, by hand\n\n[resource]\n')
		"no last newline":
			out = text.trim_suffix("\n")
		"spaces around = as a hand may write them":
			# Godot's loader reads "name=value" and "name =\tvalue" alike.
			out = text.replace("\nlength = ", "\nlength=").replace(
				"\ntracks/1/keys = ", "\ntracks/1/keys =\t"
			)
		"sections before it":
			out = text.replace("[resource]\n", HOSTILE + "[resource]\n")
		"text beyond ASCII before it":
			out = text.replace(
				"[resource]\n", HOSTILE.replace("word", "wörd 漢字 😀") + "[resource]\n"
			)
		"text beyond ASCII in it":
			out = text.replace('resource_name = "clip"', 'resource_name = "clïp ☃ \\"[x]\\""')
	return out


# The edit made to the file's bytes, where each character is one, is the
# edit made to its text.
func _assert_bytes_edit_is_text_edit(text: String, loaded: Animation, what: String) -> void:
	var bytes: PackedByteArray = text.to_utf8_buffer()
	if bytes.size() != text.length():
		return
	var edits: DragimationOutcome = ResourceText.section_edits(text, "", loaded)
	assert_eq(
		ResourceText.apply_to_bytes(bytes, edits.value),
		ResourceText.apply_edits(text, edits.value).to_utf8_buffer(),
		what + ": the bytes' edit"
	)


# every_track_kind with a name and a last value track whose keys move.
func _clip() -> Animation:
	var a: Animation = Fixtures.every_track_kind()
	a.resource_name = "clip"
	var t: int = a.add_track(Animation.TYPE_VALUE)
	a.track_set_path(t, "Node:rotation")
	for k: int in 4:
		a.track_insert_key(t, 0.2 + 0.8 * k, 0.3 * k)
	return a


func _retime(loaded: Animation, timed: bool) -> void:
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 1.7, 2.6])
	if timed:
		var planned: DragimationOutcome = TimingPass.plan(loaded, m)
		assert_eq(planned.error, OK, planned.message)
		TimingPass.apply(loaded, planned.value)
	else:
		var plan: DragimationRetimePlan = DragimationRetimer.retime(loaded, m)
		assert_true(plan.is_ok(), plan.message)


func _saved(a: Animation, name: String) -> String:
	var text: String = TextFiles.saved(a, FOLDER.path_join(name))
	assert_false(text.is_empty(), "saved %s" % name)
	return text


func _load_text(text: String, name: String) -> Animation:
	return TextFiles.loaded(text, FOLDER.path_join(name))
