extends RefCounted
## Where a command may write a file it was asked to make (retime's --out,
## path's --png): a name with an allowed extension, in a folder that exists,
## and not a file that exists unless --force allows replacing it.

const RunFiles := preload("res://addons/dragimation/cli/safety/run_files.gd")
const FileNames := preload("res://addons/dragimation/cli/file_names.gd")


## Ok when file (given for option) may be written: allowed its extensions,
## what the words for what goes there (e.g. "a chart"), force whether an
## existing file may be replaced.
static func check(
	option: String, file: String, allowed: Array, what: String, force: bool
) -> DragimationOutcome:
	if file.strip_edges().is_empty():
		return _refused("%s needs a file name (it was given empty)" % option)
	var extension: String = file.get_extension().to_lower()
	if not extension in allowed:
		return _refused(
			(
				"%s must go to %s, not .%s (%s %s)"
				% [
					what,
					"/".join(allowed.map(func(e: String) -> String: return "." + e)),
					extension,
					option,
					file
				]
			)
		)
	var target: String = FileNames.absolute(file)
	if not DirAccess.dir_exists_absolute(target.get_base_dir()):
		return _refused(
			(
				"the folder %s of %s %s does not exist; create it first"
				% [target.get_base_dir(), option, file]
			)
		)
	if DirAccess.dir_exists_absolute(target):
		return _refused("%s %s is a folder; give a file name" % [option, file])
	if (FileAccess.file_exists(target) or RunFiles.is_link(target)) and not force:
		return _refused(
			"%s %s already exists; give --force to replace it, or another name" % [option, file]
		)
	return DragimationOutcome.ok()


static func _refused(message: String) -> DragimationOutcome:
	return DragimationOutcome.failed(ERR_INVALID_PARAMETER, message)
