# shellcheck shell=bash
# Runs the suites of `tools/dev test` and adds their counts into one closing
# line. Every verdict comes from a runner's exit status and its
# machine-readable report (GoogleTest XML, our runners' JSON), read by
# tools/lib/test_report.py, never from its log. Sourced by tools/dev.

TESTS_PASSED=0
TESTS_FAILED=0
TESTS_LOG_DIR="build/test-logs"

tests_begin() {
	TESTS_PASSED=0
	TESTS_FAILED=0
	mkdir -p "$TESTS_LOG_DIR"
}

tests_count() {
	TESTS_PASSED=$((TESTS_PASSED + $1))
	TESTS_FAILED=$((TESTS_FAILED + $2))
}

# One test whose verdict is a command's exit status.
tests_step() {
	local label="$1"
	shift
	local log
	log="$TESTS_LOG_DIR/$(echo "$label" | tr ' :/' '___').log"
	# A subshell, so a step that exits ends only itself.
	if ("$@") >"$log" 2>&1; then
		echo "PASS $label"
		tests_count 1 0
	else
		echo "FAIL $label (exit status $?; log: $log)"
		# A compiler's or SCons's complaint may lie anywhere in a parallel
		# build's log: those lines first, then the end of the log.
		grep -E '(error|warning):|^scons: \*\*\*|Error [0-9]+' "$log" | head -n 20 | sed 's/^/    ! /' || true
		sed 's/^/    /' "$log" | tail -n 40
		tests_count 0 1
	fi
}

# Counts a report: prefix, report file, exit status, log (shown only when the
# runner itself went wrong).
tests_report() {
	local prefix="$1" report="$2" rc="$3" log="$4" out counts passed failed
	out=$(python3 "$REPO/tools/lib/test_report.py" "$prefix" "$report" "$rc" --log "$log") || {
		echo "FAIL $prefix::<report reader failed>"
		tests_count 0 1
		return
	}
	counts=$(printf '%s\n' "$out" | tail -n 1)
	printf '%s\n' "$out" | sed '$d'
	read -r _ passed failed <<<"$counts"
	tests_count "$passed" "$failed"
}

# A fresh report path for a suite (an old report must never be counted).
tests_report_path() {
	local path="$TESTS_LOG_DIR/$1.report.${2:-json}"
	rm -f "$path" "$path.partial"
	echo "$path"
}

tests_gtest() { tests_gtest_under core core_tests "$1"; }

# A GoogleTest binary run by a command (an emulator, or nothing): prefix,
# report name, binary, command... Its report path is relative, which a
# Windows program under Wine reads as a path on the drive of its working
# directory, this one.
tests_gtest_under() {
	local prefix="$1" name="$2" bin="$3" log report rc=0
	shift 3
	log="$TESTS_LOG_DIR/$name.log"
	report=$(tests_report_path "$name" xml)
	if [ ! -f "$bin" ]; then
		echo "FAIL $prefix::<not built> ($bin)"
		tests_count 0 1
		return
	fi
	"$@" "$bin" --gtest_output="xml:$report" >"$log" 2>&1 || rc=$?
	tests_report "$prefix" "$report" "$rc" "$log"
}

# A step that cannot run on this machine: said, and counted neither way.
tests_skip() {
	echo "SKIP $1 ($2; not counted)"
}

# The core's digest (gdextension/tests/digest) on another platform against
# this machine's, bit for bit: prefix, report name, this machine's digest
# program, the other's, command that runs the other...
tests_digests() {
	local prefix="$1" name="$2" here="$3" there="$4"
	shift 4
	tests_reported "$prefix" "$name" python3 tests/platforms/compare_digests.py "$here" -- "$@" "$there"
}

# A fixed seed and run count keep the test run repeatable; `tools/dev fuzz`
# explores for longer. libFuzzer exits non-zero on any finding (the targets
# are built so that undefined behaviour aborts).
tests_fuzz() {
	local runs="$1" f name found=0
	for f in build/fuzz/*; do
		[ -x "$f" ] || continue
		found=1
		name=$(basename "$f")
		# Findings (crash-, slow-unit-...) go under build/, never the checkout.
		mkdir -p "build/fuzz-corpus/$name" build/fuzz-artifacts
		tests_step "fuzz::$name" "$f" -seed=1 -runs="$runs" \
			-artifact_prefix="build/fuzz-artifacts/$name-" "build/fuzz-corpus/$name"
	done
	if [ "$found" -eq 0 ]; then
		echo "FAIL fuzz::<no fuzz target was built>"
		tests_count 0 1
	fi
}

# Runs a command with DRAGIMATION_TEST_REPORT set and counts its report:
# prefix, log name, command...
tests_reported() {
	local prefix="$1" name="$2" log report rc=0
	shift 2
	log="$TESTS_LOG_DIR/$name.log"
	report=$(tests_report_path "$name")
	DRAGIMATION_TEST_REPORT="$REPO/$report" "$@" >"$log" 2>&1 || rc=$?
	tests_report "$prefix" "$report" "$rc" "$log"
}

tests_gdscript() {
	tests_reported gd gdscript "$1" --headless --path "$2" -s res://tests/runner/run_tests.gd
}

# The demo's main scene, headless, as `tools/dev demo` runs it: exit 0 and
# not one engine error line (a library loaded twice shows up here first).
tests_demo() {
	local log="$TESTS_LOG_DIR/demo.log" rc=0
	"$1" --headless --path "$2" >"$log" 2>&1 || rc=$?
	if [ "$rc" -eq 0 ] && ! grep -qE '^(ERROR|SCRIPT ERROR)' "$log"; then
		echo "PASS demo::runs_clean"
		tests_count 1 0
	else
		echo "FAIL demo::runs_clean (exit $rc; log: $log)"
		grep -E '^(ERROR|SCRIPT ERROR)' "$log" | head -n 5 | sed 's/^/    /'
		tests_count 0 1
	fi
}

# Runs the editor with the tests' driver (started by the test-only plugin);
# extra environment (DRAGIMATION_EDITOR_TEST_ONLY, the report) passes through.
tests_run_editor() {
	local godot="$1" repo="$2" log="$3"
	DRAGIMATION_EDITOR_TESTS=res://tests/runner/editor_entry.gd timeout 300 \
		"$godot" --headless --editor --path "$repo" >"$log" 2>&1 &
	local editor=$!
	# A plugin that does not load never starts the tests: stop waiting then.
	while kill -0 "$editor" 2>/dev/null; do
		if grep -q 'Failed to load script "res://addons/dragimation' "$log" 2>/dev/null; then
			kill "$editor" 2>/dev/null || true
			break
		fi
		sleep 1
	done
	wait "$editor"
}

# Editor tests (tests/editor, or the folder $3 with label $4, e.g. the soak
# test) inside a headless editor.
tests_editor() {
	# DRAGIMATION_EDITOR_TEST_ONLY (FILE[:TEST]) narrows the editor step to one file or test.
	local godot="$1" repo="$2" only="${3:-${DRAGIMATION_EDITOR_TEST_ONLY:-}}" label="${4:-editor}" report rc=0
	local log="$TESTS_LOG_DIR/$label.log"
	report=$(tests_report_path "$label")
	DRAGIMATION_EDITOR_TEST_ONLY="$only" DRAGIMATION_TEST_REPORT="$REPO/$report" \
		tests_run_editor "$godot" "$repo" "$log" || rc=$?
	grep -E '^soak: ' "$log" | sed 's/^/    /' || true
	tests_report "$label" "$report" "$rc" "$log"
	# What the plugin creates must be freed with it (a reference cycle leaks).
	if grep -q 'still in use at exit' "$log"; then
		echo "FAIL $label::no_leak_at_exit ($(grep -m1 'still in use at exit' "$log"))"
		tests_count 0 1
	else
		echo "PASS $label::no_leak_at_exit"
		tests_count 1 0
	fi
}

# The command line from outside, on a throwaway project with the shared data.
tests_cli() {
	GODOT="$1" tests_reported cli cli python3 tests/cli/test_cli.py
}

# The kept timing from the command line (tests/cli/test_timing_cli.py).
tests_timing_cli() {
	GODOT="$1" tests_reported cli timing_cli python3 tests/cli/test_timing_cli.py
}

# The command line as a hostile user runs it (tests/hostile): concurrent
# runs, a full disk (a small tmpfs, so root), symlinks, kills, bad input.
tests_hostile() {
	GODOT="$1" tests_reported hostile hostile python3 tests/hostile/test_hostile.py
}

# The addon zip installed into a fresh project, and the Windows DLL.
tests_package() {
	GODOT="$1" tests_reported package package python3 tests/package/test_package.py
}

# The harness itself: a failing test of every kind is counted exactly once.
tests_harness() {
	GODOT="$1" tests_reported harness harness python3 tests/harness/test_harness.py
}

# The real assets of ../shared/data, imported in a throwaway project.
tests_assets() {
	local godot="$1" log="$TESTS_LOG_DIR/assets_project.log" project
	project=$(mktemp -d)
	if ! GODOT="$godot" python3 tools/asset_project.py "$project" --with tests/runner \
		--with tests/support/fixtures.gd --with tests/assets >"$log" 2>&1; then
		echo "FAIL assets::<the asset project could not be made> (log: $log)"
		tests_count 0 1
		rm -rf "$project"
		return
	fi
	tests_reported assets assets "$godot" --headless --path "$project" \
		-s res://tests/runner/run_tests.gd -- res://tests/assets
	rm -rf "$project"
}

# Windowed editor checks under Xvfb, each a test by its exit status.
tests_windowed() {
	local f
	for f in tests/windowed/*.sh; do
		[ -f "$f" ] || continue
		tests_step "windowed::$(basename "$f" .sh)" bash "$f"
	done
}

tests_end() {
	echo "${TESTS_PASSED} passed, ${TESTS_FAILED} failed"
	[ "$TESTS_FAILED" -eq 0 ]
}
