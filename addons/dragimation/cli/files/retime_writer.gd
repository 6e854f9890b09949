extends RefCounted
## Writes a retimed animation back: a text scene or resource by editing only
## the Animation's section of its text (resource_text.gd), anything else
## (a binary file, an imported clip's copy) through Godot's saver; either way
## through safe_write.gd, the result loaded back and compared key for key
## with the retime before it replaces anything.

const ResourceText := preload("res://addons/dragimation/cli/files/resource_text.gd")
const SafeWrite := preload("res://addons/dragimation/cli/files/safe_write.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/commands/scene_animations.gd")
const AnimationCompare := preload("res://addons/dragimation/cli/files/animation_compare.gd")
const TEXT: PackedStringArray = ["tscn", "tres"]


## args: the command's options with "target" (absolute) and "in_place";
## section: the Animation's id in the source text ("" for its [resource]),
## null for an imported clip. The outcome's value is {"backup" (its path or
## ""), "unchanged" (true when the file already held the retime)}.
static func write(
	args: Dictionary, source: Dictionary, entry: Dictionary, animation: Animation, section: Variant
) -> DragimationOutcome:
	var target: String = args.target
	var check: Callable = func(temp: String) -> String: return _loads_as(temp, entry, animation)
	var original: PackedByteArray = PackedByteArray()
	if args.in_place:
		original = FileAccess.get_file_as_bytes(target)
		if original.is_empty() and FileAccess.get_open_error() != OK:
			return DragimationOutcome.failed(
				FileAccess.get_open_error(), "cannot read %s again to back it up" % args.file
			)
	if section != null and source.path.get_extension() in TEXT and target.get_extension() in TEXT:
		var input: PackedByteArray = (
			original
			if args.in_place
			else FileAccess.get_file_as_bytes(ProjectSettings.globalize_path(source.path))
		)
		var text: String = input.get_string_from_utf8()
		if text.to_utf8_buffer() != input:
			return DragimationOutcome.failed(
				ERR_FILE_UNRECOGNIZED,
				(
					"%s is not UTF-8 text as Godot writes it; save it again in Godot's editor"
					% args.file
				)
			)
		var edited: DragimationOutcome = ResourceText.retime_section(text, section, animation)
		if not edited.is_ok():
			return DragimationOutcome.failed(
				edited.error,
				(
					"cannot find the animation's text in %s (%s); nothing was changed"
					% [args.file, edited.message]
				)
			)
		var data: PackedByteArray = (edited.value as String).to_utf8_buffer()
		if args.in_place and data == original:
			return DragimationOutcome.ok({"unchanged": true, "backup": ""})
		return _written(SafeWrite.write_file(target, data, original, args.in_place, check))
	var resource: Resource = animation if section == null else source.resource
	var temp: String = SafeWrite.temp_path(target)
	var err: Error = ResourceSaver.save(resource, temp)
	var problem: String = "" if err == OK else "cannot write %s (%s)" % [target, error_string(err)]
	if problem.is_empty() and SafeWrite.is_link(temp):
		problem = "%s turned into a symbolic link while it was written" % temp
	return _written(SafeWrite.commit(temp, target, original, args.in_place, problem, check))


# A committed write as write() says it: value {"backup", "unchanged"}.
static func _written(committed: DragimationOutcome) -> DragimationOutcome:
	if not committed.is_ok():
		return committed
	return DragimationOutcome.ok({"backup": committed.value, "unchanged": false})


# "" when the file at temp loads and holds animation as retimed.
static func _loads_as(temp: String, entry: Dictionary, animation: Animation) -> String:
	var opened: DragimationOutcome = SceneAnimations.open(temp, entry.player_path)
	if not opened.is_ok():
		return "the file written does not load back (%s)" % opened.message
	var written: Dictionary = opened.value
	var found: Dictionary = {}
	if written.animations.size() == 1:
		found = written.animations[0]
	else:
		var named: DragimationOutcome = SceneAnimations.find(written, entry.qualified)
		if not named.is_ok():
			SceneAnimations.close(written)
			return "the file written does not hold the retime: %s" % named.message
		found = named.value
	var difference: String = (
		AnimationCompare.difference(animation, found.animation)
		if found.has("animation")
		else "'%s' is missing from it" % entry.qualified
	)
	SceneAnimations.close(written)
	if not difference.is_empty():
		return "the file written does not hold the retime: %s" % difference
	return ""
