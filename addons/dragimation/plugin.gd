@tool
extends EditorPlugin
## Wires the Dragimation tools into the editor. Holds no logic of its own:
## the timing lives in timing/ and the native core.


func _enter_tree() -> void:
	if not ClassDB.class_exists(&"DragimationTimeMap"):
		push_warning("Dragimation: the native library is not built; run tools/dev build")


func _exit_tree() -> void:
	pass
