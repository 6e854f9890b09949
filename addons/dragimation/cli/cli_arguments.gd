extends RefCounted
## The command line's arguments, read once by [method parse]: the command, its
## FILE and every option in a typed field. The parser refuses, each with one
## message, a command or option it does not know, an option the command does
## not take, an option given twice, a value left out or of the wrong kind, a
## second FILE, and an option the command needs.

## What each option's value is: "text" (a word, kept as given), "seconds" (0
## or more), "switch" (no value: given or not).
const OPTIONS: Dictionary = {
	"--player": "text",
	"--animation": "text",
	"--timemap": "text",
	"--out": "text",
	"--feature": "text",
	"--png": "text",
	"--tracks": "text",
	"--inbetweens": "seconds",
	"--force": "switch",
	"--keep-length": "switch",
	"--restart-timing": "switch",
}
## The options each command takes.
const TAKES: Dictionary = {
	"inspect": ["--player", "--animation"],
	"retime":
	[
		"--player",
		"--animation",
		"--timemap",
		"--out",
		"--force",
		"--tracks",
		"--keep-length",
		"--inbetweens",
		"--restart-timing",
	],
	"timing": ["--player", "--animation"],
	"path": ["--player", "--animation", "--feature", "--png", "--force"],
}
## The options each command cannot do without.
const NEEDS: Dictionary = {
	"inspect": [],
	"retime": ["--animation", "--timemap"],
	"timing": ["--animation"],
	"path": ["--animation", "--feature"],
}
const USAGE: String = "usage: inspect|retime|path|timing FILE [options] (see tools/dev help)"

## inspect, retime, path or timing.
var command: String = ""
## The scene or resource, as given.
var file: String = ""
## --player: the AnimationPlayer's path in the scene ("" for every player).
var player: String = ""
## --animation: "name" or "library/name".
var animation: String = ""
## --timemap: the time map file retime applies.
var timemap: String = ""
## --out: where retime writes instead of FILE.
var out: String = ""
## --feature: NODEPATH or NODEPATH:bone, whose path `path` samples.
var feature: String = ""
## --png: where `path` draws its chart.
var png: String = ""
## --tracks: the glob of the track paths retime retimes.
var tracks: String = ""
## --inbetweens: the tolerance of acted in-betweens, seconds of source time.
var inbetweens: float = 0.0
## --force: an existing --out or --png may be replaced.
var force: bool = false
## --keep-length: the map is scaled so that a loop keeps its length.
var keep_length: bool = false
## --restart-timing: a kept timing whose keys changed is dropped.
var restart_timing: bool = false

# Option -> the word given for it ("" for a switch).
var _given: Dictionary = {}


## Reads argv (the user's arguments after "--"). The outcome's value is the
## arguments; a refusal says what is wrong with them.
static func parse(argv: PackedStringArray) -> DragimationOutcome:
	if argv.is_empty() or not TAKES.has(argv[0]):
		return _refused(USAGE)
	# Typed as this script, which has no class_name to write.
	var out := new()
	out.command = argv[0]
	var file_given: bool = false
	var i: int = 1
	while i < argv.size():
		var word: String = argv[i]
		i += 1
		if not OPTIONS.has(word):
			if word.begins_with("--"):
				return _refused("unknown option %s" % word)
			if file_given:
				return _refused("unexpected argument %s" % word)
			out.file = word
			file_given = true
			continue
		if not word in TAKES[out.command]:
			return _refused(
				(
					"%s does not take %s (it takes %s)"
					% [out.command, word, ", ".join(TAKES[out.command])]
				)
			)
		if out.has(word):
			return _refused("%s is given twice; give it once" % word)
		var value: String = ""
		if OPTIONS[word] != "switch":
			if i >= argv.size() or OPTIONS.has(argv[i]):
				return _refused("%s needs a value" % word)
			value = argv[i]
			i += 1
		var problem: String = out._take(word, value)
		if not problem.is_empty():
			return _refused(problem)
	if not file_given:
		return _refused("%s needs a FILE" % out.command)
	for option: String in NEEDS[out.command]:
		if not out.has(option):
			return _refused("%s needs %s" % [out.command, option])
	return DragimationOutcome.ok(out)


## True when option (e.g. "--out") was given, even with an empty value.
func has(option: String) -> bool:
	return _given.has(option)


## The word given for option as it was typed ("" when none was).
func given(option: String) -> String:
	return _given.get(option, "")


# Sets option's field from value; "" or why value is not of its kind.
func _take(option: String, value: String) -> String:
	_given[option] = value
	var field: String = option.trim_prefix("--").replace("-", "_")
	match OPTIONS[option]:
		"switch":
			set(field, true)
		"seconds":
			if (
				not value.is_valid_float()
				or not is_finite(value.to_float())
				or value.to_float() < 0.0
			):
				return (
					"%s needs a tolerance of 0 or more seconds of source time, not '%s'"
					% [option, value]
				)
			set(field, value.to_float())
		_:
			set(field, value)
	return ""


static func _refused(message: String) -> DragimationOutcome:
	return DragimationOutcome.failed(ERR_INVALID_PARAMETER, message)
