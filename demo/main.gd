extends Control
## The demo's entry scene. With a display it opens the timing game; headless
## it runs the scripted demo (a perfect Dragimation trial on every scene) and
## quits with its result.

const ScriptedDemo := preload("res://demo/game/scripted_demo.gd")
const TimingGame := preload("res://demo/game/timing_game.gd")


func _ready() -> void:
	if not ClassDB.class_exists(&"DragimationTimeMap"):
		push_error("Dragimation demo: the native core is missing; run tools/dev build")
		get_tree().quit(1)
		return
	if DisplayServer.get_name() == "headless":
		var out: String = OS.get_environment("DRAGIMATION_DEMO_OUT")
		if out.is_empty():
			out = ProjectSettings.globalize_path("res://build/demo")
		get_tree().quit(ScriptedDemo.run(self, out))
		return
	add_child(TimingGame.new())
