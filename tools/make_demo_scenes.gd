extends SceneTree
## Writes the demo scenes (demo/scenes/*.tscn) from their builders in
## demo/scenes/build/, each with its target timing beside it (*.target.json).
## Run by `tools/dev demo-scenes`; the scenes are committed, so players and
## animators open them like any scene.

const Parts := preload("res://demo/scenes/build/parts.gd")
const BUILDERS: Dictionary = {
	"bouncing_ball": preload("res://demo/scenes/build/bouncing_ball.gd"),
	"jumping_lamp": preload("res://demo/scenes/build/jumping_lamp.gd"),
	"head_turn": preload("res://demo/scenes/build/head_turn.gd"),
	"tutorial_jump": preload("res://demo/scenes/build/tutorial_jump.gd"),
}


func _initialize() -> void:
	var failed: bool = false
	for name: String in BUILDERS:
		var made: Dictionary = BUILDERS[name].build()
		var root: Node3D = made.root
		Parts.own_all(root)
		var player: AnimationPlayer = root.get_node("Player")
		var animation: Animation = player.get_animation(&"act")
		var source: Array[float] = []
		for k: int in animation.track_get_key_count(0):
			source.append(animation.track_get_key_time(0, k))
		var packed: PackedScene = PackedScene.new()
		var path: String = "res://demo/scenes/%s.tscn" % name
		if packed.pack(root) != OK or ResourceSaver.save(packed, path) != OK:
			push_error("could not write %s" % path)
			failed = true
		var target: Dictionary = {
			"scene": path,
			"title": made.title,
			"about": made.about,
			"feature": made.feature,
			"player": "Player",
			"animation": "act",
			"fps": Parts.FPS,
			"source_keys": source,
			"target_keys": made.target_keys,
		}
		var file: FileAccess = FileAccess.open(
			path.replace(".tscn", ".target.json"), FileAccess.WRITE
		)
		file.store_string(JSON.stringify(target, "\t") + "\n")
		file.close()
		root.free()
		print("wrote %s (%d keys)" % [path, source.size()])
	quit(1 if failed else 0)
