extends "res://tests/runner/test_case.gd"
## The command line's arguments (cli_arguments.gd): typed fields from one
## parse, and one refusal each for an unknown, duplicated, missing,
## misplaced or wrong-typed argument.

const CliArguments := preload("res://addons/dragimation/cli/cli_arguments.gd")


func test_a_full_retime_line_fills_its_fields() -> void:
	var parsed: DragimationOutcome = _parse(
		[
			"retime",
			"scene.tscn",
			"--animation",
			"lib/walk",
			"--timemap",
			"m.json",
			"--player",
			"Rig/Player",
			"--out",
			"copy.tscn",
			"--force",
			"--tracks",
			"Body*",
			"--keep-length",
			"--inbetweens",
			"0.25",
			"--restart-timing",
		]
	)
	assert_true(parsed.is_ok(), parsed.message)
	var args: CliArguments = parsed.value
	assert_eq(args.command, "retime")
	assert_eq(args.file, "scene.tscn")
	assert_eq(args.animation, "lib/walk")
	assert_eq(args.timemap, "m.json")
	assert_eq(args.player, "Rig/Player")
	assert_eq(args.out, "copy.tscn")
	assert_eq(args.tracks, "Body*")
	assert_almost_eq(args.inbetweens, 0.25, 0.0)
	assert_eq(args.given("--inbetweens"), "0.25", "the word as typed, for the record")
	assert_true(args.force and args.keep_length and args.restart_timing)
	assert_true(args.has("--out"))


func test_options_left_out_keep_their_defaults() -> void:
	var parsed: DragimationOutcome = _parse(["inspect", "a.tscn"])
	assert_true(parsed.is_ok(), parsed.message)
	var args: CliArguments = parsed.value
	assert_false(args.has("--animation"))
	assert_eq(args.animation, "")
	assert_eq(args.given("--animation"), "")
	assert_false(args.force)


func test_an_empty_value_is_given_not_left_out() -> void:
	# --out "" must reach the command, which says it needs a name.
	var args: CliArguments = (
		_parse(["retime", "a.tscn", "--animation", "x", "--timemap", "m", "--out", ""]).value
	)
	assert_true(args.has("--out"))
	assert_eq(args.out, "")


func test_each_wrong_line_is_refused_with_one_message() -> void:
	var cases: Array = [
		[[], "usage: inspect|retime|path|timing"],
		[["retiem", "a.tscn"], "usage: "],
		[["inspect", "a.tscn", "--colour", "red"], "unknown option --colour"],
		[["inspect", "a.tscn", "--png", "x.png"], "inspect does not take --png"],
		[
			["path", "a.tscn", "--animation", "a", "--feature", "F", "--tracks", "*"],
			"path does not take --tracks"
		],
		[["inspect", "a.tscn", "--player", "P", "--player", "Q"], "--player is given twice"],
		[["retime", "a.tscn", "--force", "--force"], "--force is given twice"],
		[["retime", "a.tscn", "--animation"], "--animation needs a value"],
		[["retime", "a.tscn", "--out", "--force"], "--out needs a value"],
		[["inspect"], "inspect needs a FILE"],
		[["inspect", "a.tscn", "b.tscn"], "unexpected argument b.tscn"],
		[["retime", "a.tscn", "--animation", "a"], "retime needs --timemap"],
		[["path", "a.tscn", "--animation", "a"], "path needs --feature"],
		[["timing", "a.tscn"], "timing needs --animation"],
	]
	for bad: String in ["abc", "-1", "nan", "inf", "", "1e400"]:
		cases.append(
			[
				["retime", "a.tscn", "--animation", "a", "--timemap", "m", "--inbetweens", bad],
				"--inbetweens needs a tolerance of 0 or more seconds of source time, not '%s'" % bad
			]
		)
	for case: Array in cases:
		var parsed: DragimationOutcome = _parse(case[0])
		assert_false(parsed.is_ok(), "refused: %s" % [case[0]])
		assert_eq(parsed.error, ERR_INVALID_PARAMETER, "%s" % [case[0]])
		assert_has(parsed.message, case[1], "%s" % [case[0]])
		assert_false(parsed.message.contains("\n"), "one line")


func test_a_huge_line_is_read_or_refused_without_trouble() -> void:
	var long_name: String = "x".repeat(100000) + ".tscn"
	var parsed: DragimationOutcome = _parse(["inspect", long_name, "--animation", "é/✓"])
	assert_true(parsed.is_ok(), parsed.message)
	assert_eq((parsed.value as CliArguments).file, long_name)
	var many: PackedStringArray = ["inspect", "a.tscn"]
	for i: int in 10000:
		many.append("stray%d" % i)
	assert_has(_parse(many).message, "unexpected argument stray0")


func _parse(words: Array) -> DragimationOutcome:
	return CliArguments.parse(PackedStringArray(words))
