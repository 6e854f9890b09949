extends "res://tests/runner/test_case.gd"
## The command line's file safety (cli/safety/): a write that fails keeps
## the target as it was, leaves no temporary file, and its outcome carries the
## cause's own error and words with what was left unchanged; a backup is
## never overwritten; one run at a time holds a target's lock.

const AtomicReplace := preload("res://addons/dragimation/cli/safety/atomic_replace.gd")
const FileLock := preload("res://addons/dragimation/cli/safety/file_lock.gd")
const RunFiles := preload("res://addons/dragimation/cli/safety/run_files.gd")
const FOLDER: String = "user://test_atomic_replace"

var _dir: String = ""


func before_each() -> void:
	_dir = ProjectSettings.globalize_path(FOLDER)
	_remove_all()
	DirAccess.make_dir_recursive_absolute(_dir)


func after_each() -> void:
	_remove_all()
	OS.unset_environment("DRAGIMATION_LOCK_WAIT_SECONDS")


func test_a_failed_write_keeps_its_cause() -> void:
	var target: String = _file("scene.tscn", "old")
	var temp: String = AtomicReplace.temp_path(target)
	_write(temp, "half")
	var cause: DragimationOutcome = DragimationOutcome.failed(
		ERR_FILE_NO_PERMISSION, "the saver was refused"
	)
	var result: DragimationOutcome = AtomicReplace.commit(
		temp, target, "old".to_utf8_buffer(), true, cause, Callable()
	)
	assert_eq(result.error, ERR_FILE_NO_PERMISSION, "the cause's error, not a generic one")
	assert_has(result.message, "the saver was refused")
	assert_has(result.message, "%s was not changed" % target)
	assert_eq(FileAccess.get_file_as_string(target), "old")
	assert_eq(_ours(), [] as Array[String], "no temporary file left, no backup")


func test_a_failed_check_keeps_its_cause() -> void:
	var target: String = _file("scene.tscn", "old")
	var check: Callable = func(_temp: String) -> DragimationOutcome:
		return DragimationOutcome.failed(ERR_INVALID_DATA, "key 3 moved")
	var result: DragimationOutcome = AtomicReplace.write_file(
		target, "new".to_utf8_buffer(), "old".to_utf8_buffer(), true, check
	)
	assert_eq(result.error, ERR_INVALID_DATA)
	assert_has(result.message, "key 3 moved")
	assert_eq(FileAccess.get_file_as_string(target), "old")
	assert_eq(_ours(), [] as Array[String])


func test_a_write_into_a_missing_folder_says_why() -> void:
	var nowhere: String = _dir.path_join("gone/scene.tscn")
	var written: DragimationOutcome = AtomicReplace.write_new(nowhere, "x".to_utf8_buffer())
	assert_false(written.is_ok())
	assert_ne(written.error, ERR_FILE_CANT_WRITE, "the open's own error: %s" % written.message)
	assert_has(written.message, "cannot create %s" % nowhere)
	var again: DragimationOutcome = AtomicReplace.write_new(_file("here", "x"), PackedByteArray())
	assert_eq(again.error, ERR_ALREADY_EXISTS, "never written over")


func test_backups_are_numbered_never_overwritten() -> void:
	var target: String = _file("scene.tscn", "first")
	var once: DragimationOutcome = AtomicReplace.write_file(
		target, "second".to_utf8_buffer(), "first".to_utf8_buffer(), true, Callable()
	)
	assert_true(once.is_ok(), once.message)
	assert_eq(once.value, target + ".bak")
	var twice: DragimationOutcome = AtomicReplace.write_file(
		target, "third".to_utf8_buffer(), "second".to_utf8_buffer(), true, Callable()
	)
	assert_eq(twice.value, target + ".bak.2")
	assert_eq(FileAccess.get_file_as_string(target + ".bak"), "first")
	assert_eq(FileAccess.get_file_as_string(target + ".bak.2"), "second")
	assert_eq(FileAccess.get_file_as_string(target), "third")


func test_a_refused_rename_removes_temp_and_backup() -> void:
	# A folder in the target's place: the rename onto it fails.
	var target: String = _dir.path_join("scene.tscn")
	DirAccess.make_dir_absolute(target)
	_write(target.path_join("inside"), "x")
	var result: DragimationOutcome = AtomicReplace.write_file(
		target, "new".to_utf8_buffer(), "old".to_utf8_buffer(), true, Callable()
	)
	assert_false(result.is_ok())
	assert_ne(result.error, OK)
	assert_has(result.message, "cannot replace %s" % target)
	assert_false(FileAccess.file_exists(target + ".bak"), "the backup of a write that failed goes")
	assert_eq(_ours(), [] as Array[String])
	DirAccess.remove_absolute(target.path_join("inside"))
	DirAccess.remove_absolute(target)


func test_a_temporary_file_turned_link_replaces_nothing() -> void:
	var target: String = _file("scene.tscn", "old")
	var elsewhere: String = _file("elsewhere.txt", "theirs")
	var temp: String = AtomicReplace.temp_path(target)
	assert_eq(OS.execute("ln", ["-s", elsewhere, temp]), 0, "made the link")
	var result: DragimationOutcome = AtomicReplace.commit(
		temp, target, "old".to_utf8_buffer(), false, DragimationOutcome.ok(), Callable()
	)
	assert_false(result.is_ok())
	assert_has(result.message, "symbolic link")
	assert_eq(FileAccess.get_file_as_string(target), "old")
	assert_eq(FileAccess.get_file_as_string(elsewhere), "theirs")
	assert_false(RunFiles.is_link(temp), "the link is removed")


func test_one_run_holds_a_lock() -> void:
	var target: String = _file("scene.tscn", "old")
	OS.set_environment("DRAGIMATION_LOCK_WAIT_SECONDS", "0")
	var held: DragimationOutcome = FileLock.lock(target)
	assert_true(held.is_ok(), held.message)
	var second: DragimationOutcome = FileLock.lock(target)
	assert_eq(second.error, ERR_BUSY)
	assert_has(second.message, "another Dragimation run (process %d)" % OS.get_process_id())
	FileLock.unlock(held)
	var after: DragimationOutcome = FileLock.lock(target)
	assert_true(after.is_ok(), after.message)
	FileLock.unlock(after)
	assert_eq(_ours(), [] as Array[String], "the lock is gone")


func test_a_lock_that_cannot_be_made_says_why() -> void:
	var held: DragimationOutcome = FileLock.lock(_dir.path_join("gone/scene.tscn"))
	assert_false(held.is_ok())
	assert_ne(held.error, OK)
	assert_has(held.message, "cannot create the lock")


func _file(name: String, text: String) -> String:
	var path: String = _dir.path_join(name)
	_write(path, text)
	return path


func _write(path: String, text: String) -> void:
	var f: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	f.store_string(text)
	f.close()


# Names of what our runs leave beside a target (temporary files, locks,
# backups); the test's own files are not listed.
func _ours() -> Array[String]:
	var out: Array[String] = []
	var dir: DirAccess = DirAccess.open(_dir)
	dir.include_hidden = true
	for name: String in Array(dir.get_files()) + Array(dir.get_directories()):
		if name.begins_with(".") or name.contains(".bak"):
			out.append(name)
	return out


func _remove_all() -> void:
	if not DirAccess.dir_exists_absolute(_dir):
		return
	var dir: DirAccess = DirAccess.open(_dir)
	dir.include_hidden = true
	for name: String in dir.get_directories():
		RunFiles.remove_tree(_dir.path_join(name))
	for name: String in dir.get_files():
		DirAccess.remove_absolute(_dir.path_join(name))
