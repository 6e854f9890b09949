extends RefCounted
## Writes a retimed animation back: a text scene or resource by editing only
## the Animation's section of its text (resource_text.gd), anything else
## (a binary file, an imported clip's copy) through Godot's saver; either way
## through atomic_replace.gd, the result loaded back and compared key for
## key with the retime before it replaces anything.

const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/files/scene_animations.gd")
const AnimationCompare := preload("res://addons/dragimation/cli/files/animation_compare.gd")
const AtomicReplace := preload("res://addons/dragimation/cli/safety/atomic_replace.gd")
const RunFiles := preload("res://addons/dragimation/cli/safety/run_files.gd")
const TEXT: PackedStringArray = ["tscn", "tres"]


## Writes animation, retimed from entry of source (SceneAnimations.open), to
## target (absolute; in_place: target is the file it came from, which is
## backed up first); file: the file as the user named it, for messages.
## section: the Animation's id in the source text ("" for its [resource]),
## null for an imported clip. The outcome's value is {"backup" (its path or
## ""), "unchanged" (true when the file already held the retime)}.
static func write(
	file: String,
	target: String,
	in_place: bool,
	source: Dictionary,
	entry: Dictionary,
	animation: Animation,
	section: Variant
) -> DragimationOutcome:
	var check: Callable = func(temp: String) -> DragimationOutcome:
		return _loads_as(temp, entry, animation)
	var original: PackedByteArray = PackedByteArray()
	if in_place:
		original = FileAccess.get_file_as_bytes(target)
		if original.is_empty() and FileAccess.get_open_error() != OK:
			return DragimationOutcome.failed(
				FileAccess.get_open_error(), "cannot read %s again to back it up" % file
			)
	if section != null and source.path.get_extension() in TEXT and target.get_extension() in TEXT:
		var input: PackedByteArray = (
			original
			if in_place
			else FileAccess.get_file_as_bytes(ProjectSettings.globalize_path(source.path))
		)
		var text: String = input.get_string_from_utf8()
		if text.to_utf8_buffer() != input:
			return DragimationOutcome.failed(
				ERR_FILE_UNRECOGNIZED,
				"%s is not UTF-8 text as Godot writes it; save it again in Godot's editor" % file
			)
		var edited: DragimationOutcome = ResourceText.section_edits(text, section, animation)
		if not edited.is_ok():
			return edited.with_context(
				"cannot find the animation's text in %s (nothing was changed)" % file
			)
		# A text takes four bytes a character: where each character is a
		# byte the edits are made to the bytes, and the text let go before
		# the check loads the file written a second time.
		var ascii: bool = text.length() == input.size()
		var data: PackedByteArray = (
			PackedByteArray()
			if ascii
			else ResourceText.apply_edits(text, edited.value).to_utf8_buffer()
		)
		text = ""
		if ascii:
			data = ResourceText.apply_to_bytes(input, edited.value)
		input = PackedByteArray()
		if in_place and data == original:
			return DragimationOutcome.ok({"unchanged": true, "backup": ""})
		return _written(AtomicReplace.write_file(target, data, original, in_place, check))
	var resource: Resource = animation if section == null else source.resource
	var temp: String = AtomicReplace.temp_path(target)
	var saved: Error = ResourceSaver.save(resource, temp)
	var written: DragimationOutcome = DragimationOutcome.ok()
	if saved != OK:
		written = DragimationOutcome.failed(
			saved, "cannot write %s (%s)" % [target, error_string(saved)]
		)
	elif RunFiles.is_link(temp):
		written = DragimationOutcome.failed(
			ERR_FILE_CANT_WRITE, "%s turned into a symbolic link while it was written" % temp
		)
	return _written(AtomicReplace.commit(temp, target, original, in_place, written, check))


# A committed write as write() says it: value {"backup", "unchanged"}.
static func _written(committed: DragimationOutcome) -> DragimationOutcome:
	if not committed.is_ok():
		return committed
	return DragimationOutcome.ok({"backup": committed.value, "unchanged": false})


# Ok when the file at temp loads and holds animation as retimed.
static func _loads_as(temp: String, entry: Dictionary, animation: Animation) -> DragimationOutcome:
	var opened: DragimationOutcome = SceneAnimations.open(temp, entry.player_path)
	if not opened.is_ok():
		return opened.with_context("the file written does not load back")
	var written: Dictionary = opened.value
	var found: DragimationOutcome = DragimationOutcome.ok(
		written.animations[0] if written.animations.size() == 1 else {}
	)
	if written.animations.size() != 1:
		found = SceneAnimations.find(written, entry.qualified)
	var held: DragimationOutcome = found
	if found.is_ok():
		held = (
			AnimationCompare.compare(animation, found.value.animation)
			if found.value.has("animation")
			else DragimationOutcome.failed(
				ERR_DOES_NOT_EXIST, "'%s' is missing from it" % entry.qualified
			)
		)
	SceneAnimations.close(written)
	return held.with_context("the file written does not hold the retime")
