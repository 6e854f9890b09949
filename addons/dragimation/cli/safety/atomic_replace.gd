extends RefCounted
## Replaces a file so that nothing is ever half written or lost: the new
## content goes to an unpredictable temporary file beside the target and is
## flushed, read back and checked before anything else happens; an in-place
## write first keeps the old content as a new numbered backup (FILE.bak,
## then FILE.bak.2, ...); one rename puts the result in place. On any failure
## the target is as it was and no temporary file is left. Every function
## takes absolute paths; the caller holds the target's lock (file_lock.gd).

const RunFiles := preload("res://addons/dragimation/cli/safety/run_files.gd")


## The path of a fresh, unpredictable temporary file beside target, with
## target's extension (Godot's loaders and savers go by it).
static func temp_path(target: String) -> String:
	return RunFiles.beside(
		target, ".%s%s.%s" % [RunFiles.tag(), RunFiles.TEMP_MARK, target.get_extension()]
	)


## Writes data to path, which must not exist (not even as a symlink), flushes
## it and reads it back. On failure path is removed and the outcome says why.
static func write_new(path: String, data: PackedByteArray) -> DragimationOutcome:
	if (
		FileAccess.file_exists(path)
		or RunFiles.is_link(path)
		or DirAccess.dir_exists_absolute(path)
	):
		return DragimationOutcome.failed(ERR_ALREADY_EXISTS, "%s already exists" % path)
	var file: FileAccess = FileAccess.open(path, FileAccess.WRITE)
	if file == null:
		var why: Error = FileAccess.get_open_error()
		return DragimationOutcome.failed(why, "cannot create %s (%s)" % [path, error_string(why)])
	var stored: bool = file.store_buffer(data)
	var err: Error = file.get_error()
	file.close()
	if not stored or err != OK:
		RunFiles.remove_file(path)
		var cause: Error = err if err != OK else ERR_FILE_CANT_WRITE
		return DragimationOutcome.failed(
			cause, "writing %s failed (%s, is the disk full?)" % [path, error_string(cause)]
		)
	if not _sync([path]):
		RunFiles.remove_file(path)
		return DragimationOutcome.failed(
			ERR_FILE_CANT_WRITE, "%s could not be flushed to the disk" % path
		)
	return _check_bytes(path, data)


## Writes data as target in one step: to a temporary file, checked (check,
## when valid, is called with its path and gives an outcome), then put in
## place (see commit).
static func write_file(
	target: String, data: PackedByteArray, original: PackedByteArray, backup: bool, check: Callable
) -> DragimationOutcome:
	var temp: String = temp_path(target)
	return commit(temp, target, original, backup, write_new(temp, data), check)


## Finishes a write whose new content is at temp (from temp_path). written:
## how writing it went; check (when valid) is called with temp and gives an
## outcome, ok when temp holds what it should. backup: target's current
## content original is first kept in a new backup file (never one that
## exists). On any failure temp is removed, target is left as it was, and the
## outcome carries the cause's error and words; otherwise its value is the
## backup's path, or "" when none was kept.
static func commit(
	temp: String,
	target: String,
	original: PackedByteArray,
	backup: bool,
	written: DragimationOutcome,
	check: Callable
) -> DragimationOutcome:
	var checked: DragimationOutcome = written
	if checked.is_ok() and check.is_valid():
		checked = check.call(temp)
	if not checked.is_ok():
		RunFiles.remove_file(temp)
		return checked.with_context("%s was not changed" % target)
	return _replace(temp, target, original, backup)


static func _replace(
	temp: String, target: String, original: PackedByteArray, backup: bool
) -> DragimationOutcome:
	var kept: String = ""
	_keep_mode_and_owner(target, temp)
	if backup:
		kept = _free_backup_name(target)
		var staged: String = temp_path(target)
		var copied: DragimationOutcome = write_new(staged, original)
		if copied.is_ok():
			_keep_mode_and_owner(target, staged)
			var renamed: Error = DirAccess.rename_absolute(staged, kept)
			if renamed != OK:
				copied = DragimationOutcome.failed(
					renamed, "cannot create the backup %s (%s)" % [kept, error_string(renamed)]
				)
		if not copied.is_ok():
			RunFiles.remove_file(staged)
			RunFiles.remove_file(temp)
			return copied.with_context("cannot keep a backup of %s (nothing was changed)" % target)
	var failed: DragimationOutcome = null
	if RunFiles.is_link(temp):
		failed = DragimationOutcome.failed(
			ERR_FILE_CANT_WRITE,
			"%s turned into a symbolic link; %s was not changed" % [temp, target]
		)
	else:
		var moved: Error = DirAccess.rename_absolute(temp, target)
		if moved != OK:
			failed = DragimationOutcome.failed(
				moved,
				(
					"cannot replace %s (the folder refused the rename: %s); nothing was changed"
					% [target, error_string(moved)]
				)
			)
	if failed != null:
		RunFiles.remove_file(temp)
		if not kept.is_empty():
			RunFiles.remove_file(kept)
		return failed
	# The renames are done; a folder that cannot be flushed changes nothing now.
	_sync([target.get_base_dir()])
	return DragimationOutcome.ok(kept)


# Ok when path holds exactly data; otherwise removes path and says so.
static func _check_bytes(path: String, data: PackedByteArray) -> DragimationOutcome:
	var back: PackedByteArray = FileAccess.get_file_as_bytes(path)
	if RunFiles.is_link(path) or back.size() != data.size() or back != data:
		RunFiles.remove_file(path)
		return DragimationOutcome.failed(
			ERR_FILE_CANT_WRITE,
			(
				"the disk kept %d of the %d bytes written to %s (is the disk full?)"
				% [back.size(), data.size(), path]
			)
		)
	return DragimationOutcome.ok()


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


static func _free_backup_name(target: String) -> String:
	var name: String = target + ".bak"
	var n: int = 1
	while (
		FileAccess.file_exists(name)
		or RunFiles.is_link(name)
		or DirAccess.dir_exists_absolute(name)
	):
		n += 1
		name = "%s.bak.%d" % [target, n]
	return name
