extends Node
## The demo's entry scene. Headless, it checks the native core is there and quits.


func _ready() -> void:
	var ok: bool = ClassDB.class_exists(&"DragimationTimeMap")
	print("Dragimation demo: native core %s" % ("loaded" if ok else "MISSING"))
	if DisplayServer.get_name() == "headless":
		get_tree().quit(0 if ok else 1)
