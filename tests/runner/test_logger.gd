@tool
extends Logger
## Counts engine and script errors so the runner can fail the test during
## which they happened. Tests that provoke an error on purpose call
## expect_errors() first.

## Errors seen since the runner started (expected ones excluded).
var error_count: int = 0
var _capturing: bool = false
var _captured: PackedStringArray = PackedStringArray()
var _expected: int = 0
var _ignoring: bool = false
var _mutex: Mutex = Mutex.new()


## Starts collecting error lines for one test.
func start_capture() -> void:
	_mutex.lock()
	_capturing = true
	_captured = PackedStringArray()
	_expected = 0
	_mutex.unlock()


## Stops collecting and returns the lines collected.
func stop_capture() -> PackedStringArray:
	_mutex.lock()
	_capturing = false
	var out: PackedStringArray = _captured
	_mutex.unlock()
	return out


## While on, errors are not counted (loading files known to log some).
func ignore_errors(on: bool) -> void:
	_mutex.lock()
	_ignoring = on
	_mutex.unlock()


## Lets the next count errors pass without failing the test.
func expect_errors(count: int) -> void:
	_mutex.lock()
	_expected += count
	_mutex.unlock()


func _log_error(
	function: String,
	file: String,
	line: int,
	code: String,
	rationale: String,
	_editor_notify: bool,
	error_type: int,
	_script_backtraces: Array[ScriptBacktrace]
) -> void:
	if error_type == ERROR_TYPE_WARNING:
		return
	_mutex.lock()
	if _ignoring:
		pass
	elif _expected > 0:
		_expected -= 1
	else:
		error_count += 1
		if _capturing:
			var text: String = rationale if not rationale.is_empty() else code
			_captured.append("%s (%s at %s:%d)" % [text, function, file, line])
	_mutex.unlock()


func _log_message(_message: String, _error: bool) -> void:
	pass
