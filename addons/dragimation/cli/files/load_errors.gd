extends Logger
## Keeps the errors Godot reports while the command line loads a file, so
## that a refusal can say why a file could not be loaded.

var _seen: PackedStringArray = []
var _mutex: Mutex = Mutex.new()


## The first error reported since the last clear() that mentions about (the
## file's own parse error, not a missing script it names), else the first.
func first(about: String = "") -> String:
	_mutex.lock()
	var out: String = _seen[0] if not _seen.is_empty() else ""
	for seen: String in _seen:
		if not about.is_empty() and seen.contains(about):
			out = seen
			break
	_mutex.unlock()
	return out


## Forgets what was seen.
func clear() -> void:
	_mutex.lock()
	_seen.clear()
	_mutex.unlock()


func _log_error(
	_function: String,
	_file: String,
	_line: int,
	code: String,
	rationale: String,
	_editor_notify: bool,
	error_type: int,
	_script_backtrace: Array[ScriptBacktrace]
) -> void:
	# Warnings (a stale uid, say) are not why a load failed.
	if error_type == ERROR_TYPE_WARNING:
		return
	_mutex.lock()
	_seen.append((rationale if not rationale.is_empty() else code).strip_edges())
	_mutex.unlock()
