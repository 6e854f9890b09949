extends RefCounted
## Writes a retimed animation back: a text scene or resource by editing only
## the Animation's section of its text (resource_text.gd), anything else
## (a binary file, an imported clip's copy) through Godot's saver; either way
## through safe_write.gd, the result loaded back and compared key for key
## with the retime before it replaces anything.

const ResourceText := preload("res://addons/dragimation/cli/resource_text.gd")
const SafeWrite := preload("res://addons/dragimation/cli/safe_write.gd")
const SceneAnimations := preload("res://addons/dragimation/cli/scene_animations.gd")
const AnimationCompare := preload("res://addons/dragimation/cli/animation_compare.gd")
const TEXT: PackedStringArray = ["tscn", "tres"]


## args: the command's options with "target" (absolute) and "in_place";
## section: the Animation's id in the source text ("" for its [resource]),
## null for an imported clip. Returns {"backup", "unchanged"} or {"error"}.
static func write(
	args: Dictionary, source: Dictionary, entry: Dictionary, animation: Animation, section: Variant
) -> Dictionary:
	var target: String = args.target
	var check: Callable = func(temp: String) -> String: return _loads_as(temp, entry, animation)
	var original: PackedByteArray = PackedByteArray()
	if args.in_place:
		original = FileAccess.get_file_as_bytes(target)
		if original.is_empty() and FileAccess.get_open_error() != OK:
			return {"error": "cannot read %s again to back it up" % args.file}
	if section != null and source.path.get_extension() in TEXT and target.get_extension() in TEXT:
		var input: PackedByteArray = (
			original
			if args.in_place
			else FileAccess.get_file_as_bytes(ProjectSettings.globalize_path(source.path))
		)
		var text: String = input.get_string_from_utf8()
		if text.to_utf8_buffer() != input:
			return {
				"error":
				(
					"%s is not UTF-8 text as Godot writes it; save it again in Godot's editor"
					% args.file
				)
			}
		var edited: Dictionary = ResourceText.retime_section(text, section, animation)
		if edited.has("error"):
			return {
				"error":
				(
					"cannot find the animation's text in %s (%s); nothing was changed"
					% [args.file, edited.error]
				)
			}
		var data: PackedByteArray = (edited.text as String).to_utf8_buffer()
		if args.in_place and data == original:
			return {"unchanged": true, "backup": ""}
		return SafeWrite.write_file(target, data, original, args.in_place, check)
	var resource: Resource = animation if section == null else source.resource
	var temp: String = SafeWrite.temp_path(target)
	var err: Error = ResourceSaver.save(resource, temp)
	var problem: String = "" if err == OK else "cannot write %s (%s)" % [target, error_string(err)]
	if problem.is_empty() and SafeWrite.is_link(temp):
		problem = "%s turned into a symbolic link while it was written" % temp
	return SafeWrite.commit(temp, target, original, args.in_place, problem, check)


# "" when the file at temp loads and holds animation as retimed.
static func _loads_as(temp: String, entry: Dictionary, animation: Animation) -> String:
	var written: Dictionary = SceneAnimations.open(temp, entry.player_path)
	if written.has("error"):
		return "the file written does not load back (%s)" % written.error
	var found: Dictionary = (
		written.animations[0]
		if written.animations.size() == 1
		else SceneAnimations.find(written, entry.qualified)
	)
	var difference: String = (
		AnimationCompare.difference(animation, found.animation)
		if found.has("animation")
		else "'%s' is missing from it" % entry.qualified
	)
	SceneAnimations.close(written)
	if not difference.is_empty():
		return "the file written does not hold the retime: %s" % difference
	return ""
