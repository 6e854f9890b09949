extends RefCounted
## How the command line's words name a file: res://, an absolute path, or a
## path inside the project (tools/dev makes the caller's relative paths
## absolute first, since Godot runs in the project's folder).


## A res:// path for file.
static func localize(file: String) -> String:
	if file.begins_with("res://"):
		return file
	if file.is_absolute_path():
		return ProjectSettings.localize_path(file)
	return "res://" + file


## The absolute, simplified path of file.
static func absolute(file: String) -> String:
	return ProjectSettings.globalize_path(localize(file)).simplify_path()
