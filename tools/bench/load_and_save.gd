extends SceneTree
## What Godot itself takes to open and save a scene, the floor under any
## command that reads a scene and writes it back: loads the file after "--"
## and saves it to the second, with no add-on code in between.


func _init() -> void:
	var args: PackedStringArray = OS.get_cmdline_user_args()
	var loaded: Resource = (
		ResourceLoader.load(args[0], "", ResourceLoader.CACHE_MODE_IGNORE)
		if args.size() == 2
		else null
	)
	var saved: Error = ResourceSaver.save(loaded, args[1]) if loaded != null else FAILED
	if saved != OK:
		printerr("load_and_save: cannot load %s and save it" % [args])
	quit(0 if saved == OK else 1)
