extends RefCounted
## What the windowed editor's drivers share with the pointer's process: JSON
## files written whole, files the other side writes waited for, and the key
## times of a clip's first track they report.


## Writes data to path as JSON.
static func write_json(path: String, data: Dictionary) -> void:
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	file.store_string(JSON.stringify(data))
	file.close()


## Waits until path exists, looking every poll seconds, for at most patience.
static func wait_for(tree: SceneTree, path: String, patience: float, poll: float) -> void:
	var waited: float = 0.0
	while not FileAccess.file_exists(path) and waited < patience:
		await tree.create_timer(poll).timeout
		waited += poll


## The key times of animation's first track.
static func first_track_times(animation: Animation) -> PackedFloat64Array:
	var out: PackedFloat64Array = PackedFloat64Array()
	for k: int in animation.track_get_key_count(0):
		out.append(animation.track_get_key_time(0, k))
	return out
