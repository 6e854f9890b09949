extends RefCounted
## Writes a resource so that a failure never leaves a half-written file: save
## to a temporary file beside the target, then rename it over the target.


## Saves resource to target (res:// or an absolute path). backup: first copy
## the existing target to target + ".bak". Returns the path written, or
## "error: ..." with the original untouched.
static func save(resource: Resource, target: String, backup: bool) -> String:
	var local: String = (
		target if target.begins_with("res://") else ProjectSettings.localize_path(target)
	)
	var absolute: String = ProjectSettings.globalize_path(local)
	var dir: String = absolute.get_base_dir()
	if not DirAccess.dir_exists_absolute(dir):
		return "error: the folder %s does not exist" % dir
	var temporary: String = dir.path_join(
		".%s.dragimation-tmp.%s" % [absolute.get_file().get_basename(), absolute.get_extension()]
	)
	var err: Error = ResourceSaver.save(resource, temporary)
	if err != OK:
		DirAccess.remove_absolute(temporary)
		return "error: could not write %s (%s)" % [target, error_string(err)]
	if backup and FileAccess.file_exists(absolute):
		err = DirAccess.copy_absolute(absolute, absolute + ".bak")
		if err != OK:
			DirAccess.remove_absolute(temporary)
			return "error: could not write the backup %s.bak (%s)" % [target, error_string(err)]
	err = DirAccess.rename_absolute(temporary, absolute)
	if err != OK:
		DirAccess.remove_absolute(temporary)
		return "error: could not replace %s (%s)" % [target, error_string(err)]
	return target
