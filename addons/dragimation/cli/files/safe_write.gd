extends RefCounted
## Replaces a file so that nothing is ever half written, lost or raced:
## the target is locked against other Dragimation runs, the new content goes
## to an unpredictable temporary file beside it and is read back and checked
## before anything else happens, an in-place write first keeps the old
## content as a new numbered backup (FILE.bak, then FILE.bak.2, ...), and one
## rename puts the result in place. Every function takes absolute paths.

## How long a run waits for another run that holds the same target, unless
## the environment variable DRAGIMATION_LOCK_WAIT_SECONDS says otherwise.
const WAIT_SECONDS: float = 60.0
## Where no /proc tells whether a lock's holder lives, a lock this old is stale.
const STALE_LOCK_SECONDS: int = 600
const TEMP_MARK: String = ".dragimation-tmp"
const LOCK_MARK: String = ".dragimation-lock"


## Takes the lock of target (a folder .NAME.dragimation-lock beside it
## holding the owner's pid), waiting up to WAIT_SECONDS for another run, then
## removes what killed runs of ours left beside target (clean_stale).
## The outcome's value is the lock's path (give the outcome to unlock).
static func lock(target: String) -> DragimationOutcome:
	var lock_dir: String = _beside(target, LOCK_MARK)
	var me: String = owner_id()
	# The owner file is written before the folder gets the lock's name, so a
	# lock is never seen without its owner (rename fails onto a full folder).
	var staged: String = _beside(target, ".%s-new" % _tag())
	var err: Error = DirAccess.make_dir_absolute(staged)
	if err == OK:
		err = _write_small(staged.path_join("owner"), me)
	if err != OK:
		_remove_tree(staged)
		return (
			DragimationOutcome
			. failed(
				err,
				(
					"cannot create the lock %s beside %s (%s); check the folder is writable and the disk has room"
					% [lock_dir.get_file(), target, error_string(err)]
				)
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
			_remove_tree(staged)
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
		if not holder.is_empty() and not _alive(holder, lock_dir):
			_break_stale(target, lock_dir, holder)
		else:
			OS.delay_msec(20)
	clean_stale(target)
	return DragimationOutcome.ok(lock_dir)


## Gives a lock taken by lock() back (held: what lock() returned).
static func unlock(held: DragimationOutcome) -> void:
	if held.is_ok():
		_remove_tree(held.value)


## Removes what our own earlier runs left beside target when they were killed:
## temporary files and lock stages whose process is gone. Call with the lock held.
static func clean_stale(target: String) -> void:
	var dir: DirAccess = DirAccess.open(target.get_base_dir())
	if dir == null:
		return
	dir.include_hidden = true
	var prefix: String = ".%s." % target.get_file()
	for name: String in Array(dir.get_files()) + Array(dir.get_directories()):
		if not name.begins_with(prefix) or name == _beside(target, LOCK_MARK).get_file():
			continue
		var rest: String = name.substr(prefix.length())
		var parts: PackedStringArray = rest.split("-", false)
		if parts.size() < 3 or not parts[0].is_valid_int() or not parts[1].is_valid_int():
			continue
		if not (name.contains(TEMP_MARK) or name.ends_with("-new") or name.ends_with("-dead")):
			continue
		var path: String = target.get_base_dir().path_join(name)
		if dir.is_link(path) or _alive("%s %s" % [parts[0], parts[1]], path):
			continue
		_remove_tree(path)


## The path of a fresh, unpredictable temporary file beside target, with
## target's extension (Godot's loaders and savers go by it).
static func temp_path(target: String) -> String:
	return _beside(target, ".%s%s.%s" % [_tag(), TEMP_MARK, target.get_extension()])


## Writes data to path, which must not exist (not even as a symlink), then
## reads it back. Returns "" or what went wrong; on failure path is removed.
static func write_new(path: String, data: PackedByteArray) -> String:
	if FileAccess.file_exists(path) or is_link(path) or DirAccess.dir_exists_absolute(path):
		return "%s already exists" % path
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	if file == null:
		return "cannot create %s (%s)" % [path, error_string(FileAccess.get_open_error())]
	var stored: bool = file.store_buffer(data)
	var err: Error = file.get_error()
	file.close()
	if not stored or err != OK:
		_remove_file(path)
		return "writing %s failed (%s, is the disk full?)" % [path, error_string(err)]
	if not _sync([path]):
		_remove_file(path)
		return "%s could not be flushed to the disk" % path
	return check_bytes(path, data)


## "" when path holds exactly data; otherwise removes path and says so.
static func check_bytes(path: String, data: PackedByteArray) -> String:
	var back: PackedByteArray = FileAccess.get_file_as_bytes(path)
	if is_link(path) or back.size() != data.size() or back != data:
		_remove_file(path)
		return (
			"the disk kept %d of the %d bytes written to %s (is the disk full?)"
			% [back.size(), data.size(), path]
		)
	return ""


## Puts the finished temporary file temp in place of target. backup: target's
## current content original is first kept in a new backup file (never one
## that exists). The outcome's value is the backup's path, or "" when none
## was kept; on error target is as it was and temp is removed.
static func replace(
	temp: String, target: String, original: PackedByteArray, backup: bool
) -> DragimationOutcome:
	var kept: String = ""
	_keep_mode_and_owner(target, temp)
	if backup:
		kept = _free_backup_name(target)
		var staged: String = temp_path(target)
		var problem: String = write_new(staged, original)
		if problem.is_empty():
			_keep_mode_and_owner(target, staged)
			if DirAccess.rename_absolute(staged, kept) != OK:
				problem = "cannot create the backup %s" % kept
		if not problem.is_empty():
			_remove_file(staged)
			_remove_file(temp)
			return DragimationOutcome.failed(
				ERR_FILE_CANT_WRITE,
				"cannot keep a backup of %s: %s; nothing was changed" % [target, problem]
			)
	if is_link(temp) or DirAccess.rename_absolute(temp, target) != OK:
		_remove_file(temp)
		if not kept.is_empty():
			_remove_file(kept)
		return DragimationOutcome.failed(
			ERR_FILE_CANT_WRITE,
			"cannot replace %s (the folder refused the rename); nothing was changed" % target
		)
	# The renames are done; a folder that cannot be flushed changes nothing now.
	_sync([target.get_base_dir()])
	return DragimationOutcome.ok(kept)


## Writes data as target in one step (see replace). check: called with the
## finished temporary path, returns "" when it holds what it should.
static func write_file(
	target: String, data: PackedByteArray, original: PackedByteArray, backup: bool, check: Callable
) -> DragimationOutcome:
	var temp: String = temp_path(target)
	return commit(temp, target, original, backup, write_new(temp, data), check)


## Finishes a write whose new content is at temp (from temp_path): problem
## is "" or why writing it failed; check (when valid) is called with temp and
## returns "" when it holds what it should. On any problem temp is removed and
## target left as it was; otherwise target is replaced (see replace).
static func commit(
	temp: String,
	target: String,
	original: PackedByteArray,
	backup: bool,
	problem: String,
	check: Callable
) -> DragimationOutcome:
	if problem.is_empty() and check.is_valid():
		problem = check.call(temp)
	if not problem.is_empty():
		_remove_file(temp)
		return DragimationOutcome.failed(
			ERR_FILE_CANT_WRITE, problem + "; %s was not changed" % target
		)
	return replace(temp, target, original, backup)


# Gives path the mode (and, where the user may, the owner) of reference.
static func _keep_mode_and_owner(reference: String, path: String) -> void:
	if not FileAccess.file_exists(reference):
		return
	var mode: int = FileAccess.get_unix_permissions(reference)
	if mode != 0:
		FileAccess.set_unix_permissions(path, mode)
	if OS.has_feature("linuxbsd"):
		# Only root may give a file away; for others it is theirs already.
		OS.execute("chown", ["-h", "--reference=" + reference, "--", path])


# fsync through coreutils' sync (Godot's FileAccess has none): true when
# flushed, or where there is no sync to run.
static func _sync(paths: Array) -> bool:
	if not OS.has_feature("linuxbsd"):
		return true
	var code: int = OS.execute("sync", ["--"] + paths)
	return code == 0 or code == 127 or code == -1


## "PID START": this process, told apart from a later one with the same pid.
static func owner_id() -> String:
	return "%d %s" % [OS.get_process_id(), _start_time(OS.get_process_id())]


static func _alive(holder: String, path: String) -> bool:
	var pid: String = holder.get_slice(" ", 0)
	if DirAccess.dir_exists_absolute("/proc/self"):
		if not pid.is_valid_int():
			return false
		return _start_time(pid.to_int()) == holder.get_slice(" ", 1)
	var age: int = int(Time.get_unix_time_from_system()) - FileAccess.get_modified_time(path)
	return age < STALE_LOCK_SECONDS


# Field 22 of /proc/PID/stat (after the command, which may hold spaces);
# "0" where there is no /proc, "" when the process does not exist.
static func _start_time(pid: int) -> String:
	if not DirAccess.dir_exists_absolute("/proc/self"):
		return "0"
	var file: FileAccess = FileAccess.open("/proc/%d/stat" % pid, FileAccess.READ)
	if file == null:
		return ""
	var line: String = file.get_line()
	var fields: PackedStringArray = line.substr(line.rfind(")") + 2).split(" ")
	return fields[19] if fields.size() > 19 else ""


# Moves a dead holder's lock aside, then removes it if it still names that
# holder (a live run may have taken the lock in between: it gets it back).
static func _break_stale(target: String, lock_dir: String, holder: String) -> void:
	var grave: String = _beside(target, ".%s-dead" % _tag())
	if DirAccess.rename_absolute(lock_dir, grave) != OK:
		return
	if _read_small(grave.path_join("owner")) == holder:
		_remove_tree(grave)
	elif DirAccess.rename_absolute(grave, lock_dir) != OK:
		_remove_tree(grave)


static func _free_backup_name(target: String) -> String:
	var name: String = target + ".bak"
	var n: int = 1
	while FileAccess.file_exists(name) or is_link(name) or DirAccess.dir_exists_absolute(name):
		n += 1
		name = "%s.bak.%d" % [target, n]
	return name


# dir/.FILE + suffix, beside target.
static func _beside(target: String, suffix: String) -> String:
	var stem: String = ".%s" % target.get_file()
	if suffix.begins_with("."):
		return target.get_base_dir().path_join(stem + suffix)
	return target.get_base_dir().path_join(stem + "." + suffix)


# PID-START-RANDOM: whose it is (for clean_stale) and unguessable.
static func _tag() -> String:
	return (
		"%s-%s"
		% [owner_id().replace(" ", "-"), Crypto.new().generate_random_bytes(16).hex_encode()]
	)


## True when path is a symbolic link (dangling or not).
static func is_link(path: String) -> bool:
	var dir: DirAccess = DirAccess.open(path.get_base_dir())
	return dir != null and dir.is_link(path)


static func _write_small(path: String, text: String) -> Error:
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	if file == null:
		return FileAccess.get_open_error()
	file.store_string(text)
	var err: Error = file.get_error()
	file.close()
	return err if err != OK else (OK if _read_small(path) == text else ERR_FILE_CANT_WRITE)


static func _read_small(path: String) -> String:
	if is_link(path) or not FileAccess.file_exists(path):
		return ""
	return FileAccess.get_file_as_string(path)


static func _remove_file(path: String) -> void:
	if FileAccess.file_exists(path) or is_link(path):
		DirAccess.remove_absolute(path)


# Removes a lock or stage folder of ours (an owner file at most) or a file.
static func _remove_tree(path: String) -> void:
	if DirAccess.dir_exists_absolute(path) and not is_link(path):
		_remove_file(path.path_join("owner"))
	DirAccess.remove_absolute(path)
