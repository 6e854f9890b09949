extends RefCounted
## Runs on one file take turns: a run holds the lock of its target (a folder
## .FILE.dragimation-lock beside it, holding the holder's "PID START") while
## it writes, waits for another run that holds it, and takes over a lock
## whose holder has died. Every function takes absolute paths.

const RunFiles := preload("res://addons/dragimation/cli/safety/run_files.gd")
## How long a run waits for another run that holds the same target, unless
## the environment variable DRAGIMATION_LOCK_WAIT_SECONDS says otherwise.
const WAIT_SECONDS: float = 60.0


## Takes the lock of target, waiting up to WAIT_SECONDS for another run,
## then removes what killed runs of ours left beside target
## (RunFiles.clean_stale). The outcome's value is the lock's path (give the
## outcome to unlock).
static func lock(target: String) -> DragimationOutcome:
	var lock_dir: String = RunFiles.beside(target, RunFiles.LOCK_MARK)
	# The owner file is written before the folder gets the lock's name, so a
	# lock is never seen without its owner (rename fails onto a full folder).
	var staged: String = RunFiles.beside(target, ".%s-new" % RunFiles.tag())
	var err: Error = DirAccess.make_dir_absolute(staged)
	if err == OK:
		err = _write_small(staged.path_join("owner"), RunFiles.owner_id())
	if err != OK:
		RunFiles.remove_tree(staged)
		return DragimationOutcome.failed(
			err,
			(
				(
					"cannot create the lock %s beside %s (%s); check the folder is writable and "
					+ "the disk has room"
				)
				% [lock_dir.get_file(), target, error_string(err)]
			)
		)
	var wait: float = WAIT_SECONDS
	var asked: String = OS.get_environment("DRAGIMATION_LOCK_WAIT_SECONDS")
	if asked.is_valid_float() and asked.to_float() >= 0.0:
		wait = asked.to_float()
	var deadline: int = Time.get_ticks_msec() + int(wait * 1000.0)
	while DirAccess.rename_absolute(staged, lock_dir) != OK:
		var holder: String = _read_small(lock_dir.path_join("owner"))
		if Time.get_ticks_msec() > deadline:
			RunFiles.remove_tree(staged)
			return (
				DragimationOutcome
				. failed(
					ERR_BUSY,
					(
						(
							"%s is being written by another Dragimation run (process %s) for over %s s; "
							+ "try again when it has finished, or remove %s if no such run exists"
						)
						% [
							target,
							holder.get_slice(" ", 0) if not holder.is_empty() else "unknown",
							wait,
							lock_dir
						]
					)
				)
			)
		if not holder.is_empty() and not RunFiles.is_alive(holder, lock_dir):
			_break_stale(target, lock_dir, holder)
		else:
			OS.delay_msec(20)
	RunFiles.clean_stale(target)
	return DragimationOutcome.ok(lock_dir)


## Gives a lock taken by lock() back (held: what lock() returned).
static func unlock(held: DragimationOutcome) -> void:
	if held.is_ok():
		RunFiles.remove_tree(held.value)


# Moves a dead holder's lock aside, then removes it if it still names that
# holder (a live run may have taken the lock in between: it gets it back).
static func _break_stale(target: String, lock_dir: String, holder: String) -> void:
	var grave: String = RunFiles.beside(target, ".%s-dead" % RunFiles.tag())
	if DirAccess.rename_absolute(lock_dir, grave) != OK:
		return
	if _read_small(grave.path_join("owner")) == holder:
		RunFiles.remove_tree(grave)
	elif DirAccess.rename_absolute(grave, lock_dir) != OK:
		RunFiles.remove_tree(grave)


static func _write_small(path: String, text: String) -> Error:
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	if file == null:
		return FileAccess.get_open_error()
	file.store_string(text)
	var err: Error = file.get_error()
	file.close()
	return err if err != OK else (OK if _read_small(path) == text else ERR_FILE_CANT_WRITE)


static func _read_small(path: String) -> String:
	if RunFiles.is_link(path) or not FileAccess.file_exists(path):
		return ""
	return FileAccess.get_file_as_string(path)
