# shellcheck shell=bash
# Runs the suites of `tools/dev test` and adds their counts into one closing
# line. Sourced by tools/dev.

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

# A step that must succeed for the rest to mean anything: counted as one test.
tests_step() {
	local label="$1"
	shift
	local log
	log="$TESTS_LOG_DIR/$(echo "$label" | tr ' ' '_').log"
	# A subshell, so a step that exits ends only itself.
	if ("$@") >"$log" 2>&1; then
		echo "PASS $label"
		tests_count 1 0
	else
		echo "FAIL $label (log: $log)"
		sed 's/^/    /' "$log" | tail -n 40
		tests_count 0 1
	fi
}

tests_gtest() {
	local bin="$1" log="$TESTS_LOG_DIR/core_tests.log" passed failed
	if [ ! -x "$bin" ]; then
		echo "FAIL core tests: $bin was not built"
		tests_count 0 1
		return
	fi
	"$bin" --gtest_brief=0 >"$log" 2>&1 || true
	grep -E '^\[ +(OK|FAILED) +\] [A-Za-z]' "$log" | sed -E 's/^\[ +OK +\] /PASS core::/; s/^\[ +FAILED +\] /FAIL core::/; s/ \([0-9]+ ms\)$//' || true
	passed=$(grep -cE '^\[ +OK +\] ' "$log" || true)
	failed=$(grep -cE '^\[ +FAILED +\] [A-Za-z]+\.' "$log" || true)
	if ! grep -qE '^\[ +PASSED +\] ' "$log" && [ "$failed" -eq 0 ]; then
		echo "FAIL core tests did not finish (log: $log)"
		tail -n 30 "$log" | sed 's/^/    /'
		failed=1
	fi
	grep -B2 -A12 -E 'Failure$|ERROR: AddressSanitizer|runtime error:' "$log" | head -n 60 | sed 's/^/    /' || true
	tests_count "$passed" "$failed"
}

# A fixed seed and run count keep the test run repeatable; `tools/dev fuzz`
# explores for longer.
tests_fuzz() {
	local runs="$1" f name log
	for f in build/fuzz/*; do
		[ -x "$f" ] || continue
		name=$(basename "$f")
		log="$TESTS_LOG_DIR/$name.log"
		mkdir -p "build/fuzz-corpus/$name"
		if "$f" -seed=1 -runs="$runs" "build/fuzz-corpus/$name" >"$log" 2>&1; then
			echo "PASS fuzz::$name ($(grep -oE 'Done [0-9]+ runs in [0-9]+ second' "$log" | tail -n 1))"
			tests_count 1 0
		else
			echo "FAIL fuzz::$name (log: $log)"
			grep -A20 -E 'ERROR|runtime error' "$log" | head -n 30 | sed 's/^/    /'
			tests_count 0 1
		fi
	done
}

# Adds the counts of a runner's closing line "N passed, N failed" in log; a
# missing line or a non-zero exit with no failure counted is one failure.
tests_closing_line() {
	local label="$1" log="$2" rc="$3" line passed failed
	line=$(grep -E '^[0-9]+ passed, [0-9]+ failed$' "$log" | tail -n 1 || true)
	if [ -z "$line" ]; then
		echo "FAIL $label tests did not finish (exit $rc; log: $log)"
		tail -n 30 "$log" | sed 's/^/    /'
		tests_count 0 1
		return
	fi
	passed=${line%% passed*}
	failed=${line#*, }
	failed=${failed%% failed}
	tests_count "$passed" "$failed"
	if [ "$rc" -ne 0 ] && [ "$failed" -eq 0 ]; then
		echo "FAIL $label runner exited with code $rc (log: $log)"
		tests_count 0 1
	fi
}

tests_gdscript() {
	local godot="$1" repo="$2" log="$TESTS_LOG_DIR/gdscript.log" rc=0
	"$godot" --headless --path "$repo" -s res://tests/runner/run_tests.gd >"$log" 2>&1 || rc=$?
	grep -E '^(PASS|FAIL|    )' "$log" | sed -E 's/^PASS /PASS gd::/; s/^FAIL /FAIL gd::/' || true
	tests_closing_line gdscript "$log" "$rc"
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

# Editor tests (tests/editor, or the folder $3 with label $4, e.g. the soak
# test) inside a headless editor, started by the test-only plugin.
tests_editor() {
	local godot="$1" repo="$2" only="${3:-}" label="${4:-editor}" rc=0
	local log="$TESTS_LOG_DIR/$label.log"
	DRAGIMATION_EDITOR_TEST_ONLY="$only" DRAGIMATION_EDITOR_TESTS=res://tests/runner/editor_entry.gd timeout 300 \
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
	wait "$editor" || rc=$?
	grep -E '^(PASS|FAIL|    )|^soak: ' "$log" | sed -E "s/^PASS /PASS $label::/; s/^FAIL /FAIL $label::/" || true
	tests_closing_line "$label" "$log" "$rc"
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
	local log="$TESTS_LOG_DIR/cli.log" rc=0
	GODOT="$1" python3 tests/cli/test_cli.py >"$log" 2>&1 || rc=$?
	grep -E '^(PASS|FAIL|    )' "$log" || true
	tests_closing_line cli "$log" "$rc"
}

# The addon zip installed into a fresh project, and the Windows DLL.
tests_package() {
	local log="$TESTS_LOG_DIR/package.log" rc=0
	GODOT="$1" python3 tests/package/test_package.py >"$log" 2>&1 || rc=$?
	grep -E '^(PASS|FAIL|    )' "$log" || true
	tests_closing_line package "$log" "$rc"
}

# The real assets of ../shared/data, imported in a throwaway project.
tests_assets() {
	local godot="$1" log="$TESTS_LOG_DIR/assets.log" project rc=0
	project=$(mktemp -d)
	if ! GODOT="$godot" python3 tools/asset_project.py "$project" --with tests/runner \
		--with tests/timing/fixtures.gd --with tests/assets >"$log" 2>&1; then
		echo "FAIL assets: the asset project could not be made (log: $log)"
		tests_count 0 1
		rm -rf "$project"
		return
	fi
	"$godot" --headless --path "$project" -s res://tests/runner/run_tests.gd -- res://tests/assets >>"$log" 2>&1 || rc=$?
	grep -E '^(PASS|FAIL|    [^ \[])' "$log" | sed -E 's/^PASS /PASS assets::/; s/^FAIL /FAIL assets::/' || true
	tests_closing_line assets "$log" "$rc"
	rm -rf "$project"
}

# Windowed editor checks under Xvfb: only where Xvfb is installed.
tests_windowed() {
	if ! command -v Xvfb >/dev/null 2>&1; then
		echo "note: Xvfb is not installed; windowed checks not run"
		return
	fi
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
