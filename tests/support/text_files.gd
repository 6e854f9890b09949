extends RefCounted
## Resources through their text files, for the text edit's tests: one saved
## and read back as text, a text written and loaded as Godot loads it.


## The text of a saved at path by Godot's saver, "" when it cannot be saved.
static func saved(a: Resource, path: String) -> String:
	if ResourceSaver.save(a, path) != OK:
		return ""
	return FileAccess.get_file_as_string(path)


## What Godot loads from text written at path (not from its cache).
static func loaded(text: String, path: String) -> Resource:
	var f: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	f.store_string(text)
	f.close()
	return ResourceLoader.load(path, "", ResourceLoader.CACHE_MODE_IGNORE)
