extends RefCounted
## The files a Dragimation run makes beside the file it writes (its lock, the
## lock's stage, temporary files): named .FILE.PID-START-RANDOM..., so that
## a later run can tell whose each is, remove those of runs that died, and
## no one can guess the next name. Every function takes absolute paths.

## Where no /proc tells whether a run lives, its files this old are stale.
const STALE_SECONDS: int = 600
const TEMP_MARK: String = ".dragimation-tmp"
const LOCK_MARK: String = ".dragimation-lock"


## dir/.FILE + suffix, beside target.
static func beside(target: String, suffix: String) -> String:
	var stem: String = ".%s" % target.get_file()
	if suffix.begins_with("."):
		return target.get_base_dir().path_join(stem + suffix)
	return target.get_base_dir().path_join(stem + "." + suffix)


## PID-START-RANDOM: whose a file is (see clean_stale) and unguessable.
static func tag() -> String:
	return (
		"%s-%s"
		% [owner_id().replace(" ", "-"), Crypto.new().generate_random_bytes(16).hex_encode()]
	)


## "PID START": this process, told apart from a later one with the same pid.
static func owner_id() -> String:
	return "%d %s" % [OS.get_process_id(), _start_time(OS.get_process_id())]


## Whether the run holder ("PID START", as owner_id gives it) still runs;
## without /proc, whether path is younger than STALE_SECONDS.
static func is_alive(holder: String, path: String) -> bool:
	var pid: String = holder.get_slice(" ", 0)
	if DirAccess.dir_exists_absolute("/proc/self"):
		if not pid.is_valid_int():
			return false
		return _start_time(pid.to_int()) == holder.get_slice(" ", 1)
	var age: int = int(Time.get_unix_time_from_system()) - FileAccess.get_modified_time(path)
	return age < STALE_SECONDS


## Removes what our own earlier runs left beside target when they were killed:
## temporary files and lock stages whose process is gone. Call with the lock held.
static func clean_stale(target: String) -> void:
	var dir: DirAccess = DirAccess.open(target.get_base_dir())
	if dir == null:
		return
	dir.include_hidden = true
	var prefix: String = ".%s." % target.get_file()
	for name: String in Array(dir.get_files()) + Array(dir.get_directories()):
		if not name.begins_with(prefix) or name == beside(target, LOCK_MARK).get_file():
			continue
		var rest: String = name.substr(prefix.length())
		var parts: PackedStringArray = rest.split("-", false)
		if parts.size() < 3 or not parts[0].is_valid_int() or not parts[1].is_valid_int():
			continue
		if not (name.contains(TEMP_MARK) or name.ends_with("-new") or name.ends_with("-dead")):
			continue
		var path: String = target.get_base_dir().path_join(name)
		if dir.is_link(path) or is_alive("%s %s" % [parts[0], parts[1]], path):
			continue
		remove_tree(path)


## True when path is a symbolic link (dangling or not).
static func is_link(path: String) -> bool:
	var dir: DirAccess = DirAccess.open(path.get_base_dir())
	return dir != null and dir.is_link(path)


## Removes the file (or link) at path, if there is one.
static func remove_file(path: String) -> void:
	if FileAccess.file_exists(path) or is_link(path):
		DirAccess.remove_absolute(path)


## Removes a lock or stage folder of ours (an owner file at most) or a file.
static func remove_tree(path: String) -> void:
	if DirAccess.dir_exists_absolute(path) and not is_link(path):
		remove_file(path.path_join("owner"))
	DirAccess.remove_absolute(path)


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
