extends "res://tests/runner/test_case.gd"
## The command line's text edit of an Animation (resource_text.gd) on every
## track kind: what it writes is what Godot's own saver writes, and nothing
## else of the file changes.

const TextFiles := preload("res://tests/support/text_files.gd")
const Fixtures := preload("res://tests/support/fixtures.gd")
const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
const TimingPass := preload("res://addons/dragimation/kept_timing/timing_pass.gd")
const AnimationCompare := preload("res://addons/dragimation/cli/files/animation_compare.gd")
const FOLDER: String = "user://test_resource_text"


func before_each() -> void:
	DirAccess.make_dir_recursive_absolute(FOLDER)


func after_each() -> void:
	for name: String in DirAccess.get_files_at(FOLDER):
		DirAccess.remove_absolute(FOLDER.path_join(name))


func test_edit_writes_what_the_saver_writes() -> void:
	var text: String = _saved(Fixtures.every_track_kind(), "before.tres")
	var loaded: Animation = _load_text(text, "loaded.tres")
	var m: DragimationTimeMap = Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 2.5])
	var result: DragimationRetimePlan = DragimationRetimer.retime(loaded, m)
	assert_true(result.is_ok(), result.message)
	var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
	assert_true(edited.is_ok(), edited.message)
	assert_ne(edited.value, text, "the retime changed the text")
	# The saver writes the retimed animation: the edit must agree with it
	# byte for byte (every track kind, Bezier handles, the length).
	assert_eq(edited.value, _saved(loaded, "after.tres"))
	var back: Animation = _load_text(edited.value, "back.tres")
	var same: DragimationOutcome = AnimationCompare.compare(loaded, back)
	assert_true(same.is_ok(), "loads as retimed: %s" % same.message)


func test_identity_leaves_the_text_as_it_was() -> void:
	var text: String = _saved(Fixtures.every_track_kind(), "before.tres")
	var loaded: Animation = _load_text(text, "loaded.tres")
	var result: DragimationRetimePlan = DragimationRetimer.retime(
		loaded, Fixtures.time_map([0.0, 3.0], [0.0, 3.0])
	)
	assert_true(result.is_ok(), result.message)
	assert_eq(ResourceText.retime_section(text, "", loaded).value, text)


func test_only_the_named_section_changes() -> void:
	var library: AnimationLibrary = AnimationLibrary.new()
	library.add_animation(&"first", Fixtures.every_track_kind())
	library.add_animation(&"second", Fixtures.every_track_kind())
	ResourceSaver.save(library, FOLDER.path_join("library.tres"))
	var text: String = FileAccess.get_file_as_string(FOLDER.path_join("library.tres"))
	var loaded: AnimationLibrary = ResourceLoader.load(
		FOLDER.path_join("library.tres"), "", ResourceLoader.CACHE_MODE_IGNORE
	)
	var second: Animation = loaded.get_animation(&"second")
	var first_before: String = var_to_str(loaded.get_animation(&"first").get("tracks/1/keys"))
	DragimationRetimer.retime(second, Fixtures.time_map([0.0, 3.0], [0.0, 6.0]))
	var id: Variant = ResourceText.section_of(second, second.resource_path.get_slice("::", 0))
	assert_true(id is String and not (id as String).is_empty(), "a sub_resource id")
	var edited: DragimationOutcome = ResourceText.retime_section(text, id, second)
	assert_true(edited.is_ok(), edited.message)
	var back: AnimationLibrary = _load_library(edited.value)
	var same: DragimationOutcome = AnimationCompare.compare(second, back.get_animation(&"second"))
	assert_true(same.is_ok(), same.message)
	assert_eq(var_to_str(back.get_animation(&"first").get("tracks/1/keys")), first_before)
	var changed: int = 0
	var old_lines: PackedStringArray = text.split("\n")
	var new_lines: PackedStringArray = (edited.value as String).split("\n")
	assert_eq(new_lines.size(), old_lines.size(), "no line added or lost")
	for i: int in mini(old_lines.size(), new_lines.size()):
		if old_lines[i] != new_lines[i]:
			changed += 1
			assert_true(
				(
					new_lines[i].begins_with("length = ")
					or new_lines[i].begins_with('"times": ')
					or new_lines[i].begins_with('"points": ')
					or new_lines[i].begins_with("tracks/")
				),
				"only times, points and length lines change: %s" % new_lines[i]
			)
	assert_gt(changed, 3, "the retime changed lines")


func test_strings_that_look_like_sections_or_properties_stay_strings() -> void:
	var a: Animation = Fixtures.every_track_kind()
	# Multi-line strings, as the saver writes them, whose lines look like a
	# property and a section header, with escaped quotes and backslashes:
	# the resource's name comes before its length and tracks, metadata after.
	var name: String = 'one "quoted\\" line\nlength = 9.0\n[sub_resource id="x"]\\'
	a.resource_name = name
	a.set_meta(&"after", 'tracks/0/keys = "\n[ext_resource]')
	var text: String = _saved(a, "strings.tres")
	assert_has(text, "\nlength = 9.0\n[sub_resource", "the string's lines are in the file as such")
	var loaded: Animation = _load_text(text, "strings_loaded.tres")
	DragimationRetimer.retime(loaded, Fixtures.time_map([0.0, 3.0], [0.0, 1.5]))
	var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
	assert_true(edited.is_ok(), edited.message)
	assert_eq(edited.value, _saved(loaded, "strings_after.tres"), "what the saver writes")
	var back: Animation = _load_text(edited.value, "strings_back.tres")
	assert_eq(back.resource_name, name, "the string kept")
	assert_eq(back.length, 1.5, "the real length line edited, not the string's")
	assert_true(AnimationCompare.compare(loaded, back).is_ok())


func test_crlf_text_keeps_its_line_ends() -> void:
	var text: String = _saved(Fixtures.every_track_kind(), "before.tres").replace("\n", "\r\n")
	var loaded: Animation = _load_text(text, "crlf.tres")
	DragimationRetimer.retime(loaded, Fixtures.time_map([0.0, 3.0], [0.0, 1.5]))
	var edited: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
	assert_true(edited.is_ok(), edited.message)
	assert_eq((edited.value as String).count("\r\n"), text.count("\r\n"), "every CRLF kept")
	assert_eq((edited.value as String).count("\n"), text.count("\n"), "no bare LF added")
	var same: DragimationOutcome = AnimationCompare.compare(
		loaded, _load_text(edited.value, "crlf2.tres")
	)
	assert_true(same.is_ok(), same.message)


func test_default_length_line_is_added_where_the_saver_puts_it() -> void:
	var a: Animation = Fixtures.every_track_kind()
	a.length = 1.0
	a.resource_name = "clip"
	var text: String = _saved(a, "before.tres")
	assert_false(text.contains("\nlength = "), "the saver leaves the default out")
	var loaded: Animation = _load_text(text, "loaded.tres")
	DragimationRetimer.retime(loaded, Fixtures.time_map([0.0, 3.0], [0.0, 6.0]))
	assert_eq(ResourceText.retime_section(text, "", loaded).value, _saved(loaded, "after.tres"))


func test_timing_metadata_adds_then_replaces_one_line() -> void:
	# The kept timing is written as the clip's one metadata line: added by the
	# first retime that records one, replaced in place by the next.
	var text: String = _saved(Fixtures.every_track_kind(), "before.tres")
	var loaded: Animation = _load_text(text, "loaded.tres")
	loaded.set_meta("dragimation_timing", {"keys": [1.0, 2.0]})
	var once: DragimationOutcome = ResourceText.retime_section(text, "", loaded)
	assert_true(once.is_ok(), once.message)
	loaded.set_meta("dragimation_timing", {"keys": [3.0]})
	var twice: DragimationOutcome = ResourceText.retime_section(once.value, "", loaded)
	assert_true(twice.is_ok(), twice.message)
	assert_eq((twice.value as String).count("metadata/dragimation_timing = "), 1)
	var back: Animation = _load_text(twice.value, "meta.tres")
	assert_eq(back.get_meta("dragimation_timing"), {"keys": [3.0]})
	var same: DragimationOutcome = AnimationCompare.compare(loaded, back)
	assert_true(same.is_ok(), "keys untouched, the record as written: %s" % same.message)
	var missing: DragimationOutcome = ResourceText.retime_section(text, "Nope", loaded)
	assert_eq(missing.error, ERR_PARSE_ERROR)
	assert_has(missing.message, "Nope")


func test_a_difference_is_refused_with_where_it_is() -> void:
	var expected: Animation = Fixtures.every_track_kind()
	var got: Animation = expected.duplicate(true)
	got.track_set_key_time(1, 1, got.track_get_key_time(1, 1) + 0.25)
	var compared: DragimationOutcome = AnimationCompare.compare(expected, got)
	assert_false(compared.is_ok())
	assert_eq(compared.error, ERR_INVALID_DATA)
	assert_has(compared.message, "track 1")
	assert_true(AnimationCompare.compare(got, got).is_ok(), "an animation is the same as itself")


func test_the_kept_timing_is_compared_too() -> void:
	# Loaded first, as the command line has it: its audio stream then comes
	# from a file, as the one loaded back does.
	var a: Animation = _load_text(_saved(Fixtures.every_track_kind(), "src.tres"), "src_back.tres")
	var planned: DragimationOutcome = TimingPass.plan(
		a, Fixtures.time_map([0.0, 1.0, 3.0], [0.0, 2.0, 2.5])
	)
	assert_eq(planned.error, OK, planned.message)
	TimingPass.apply(a, planned.value)
	var back: Animation = _load_text(_saved(a, "kept.tres"), "kept_back.tres")
	var same: DragimationOutcome = AnimationCompare.compare(a, back)
	assert_true(same.is_ok(), "the record loads back as written: %s" % same.message)
	var edited: Animation = back.duplicate(true)
	var record: Dictionary = (edited.get_meta(DragimationTiming.META_KEY) as Dictionary).duplicate(
		true
	)
	record.passes[0].technique = "something else"
	edited.set_meta(DragimationTiming.META_KEY, record)
	var changed: DragimationOutcome = AnimationCompare.compare(a, edited)
	assert_eq(changed.error, ERR_INVALID_DATA, "a record other than the one written")
	assert_has(changed.message, "dragimation_timing")
	edited.remove_meta(DragimationTiming.META_KEY)
	assert_has(AnimationCompare.compare(a, edited).message, "missing", "a record lost")
	assert_has(AnimationCompare.compare(edited, a).message, "not expected", "a record gained")
	a.set_meta(&"someone_elses", 1)
	assert_true(AnimationCompare.compare(a, back).is_ok(), "only the add-on's metadata counts")


func test_a_section_of_another_type_is_refused() -> void:
	var text: String = _saved(Fixtures.every_track_kind(), "before.tres")
	var sub: RegExMatch = (
		RegEx.create_from_string('\\[sub_resource type="(\\w+)" id="([^"]+)"').search(text)
	)
	assert_not_null(sub, "the audio stream is a sub_resource")
	var edited: DragimationOutcome = ResourceText.retime_section(
		text, sub.get_string(2), Fixtures.every_track_kind()
	)
	assert_false(edited.is_ok())
	assert_has(edited.message, "not an Animation")


func _saved(a: Animation, name: String) -> String:
	var text: String = TextFiles.saved(a, FOLDER.path_join(name))
	assert_false(text.is_empty(), "saved %s" % name)
	return text


func _load_text(text: String, name: String) -> Animation:
	return TextFiles.loaded(text, FOLDER.path_join(name))


func _load_library(text: String) -> AnimationLibrary:
	return TextFiles.loaded(text, FOLDER.path_join("library_back.tres"))
