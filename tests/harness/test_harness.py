#!/usr/bin/env python3
"""Tests of the test harness itself: a failing test of every kind (a
GoogleTest TEST, one TEST_P instance, a GDScript test, an editor test, a
Python case) is counted exactly once by the reader tools/dev test uses
(tools/lib/test_report.py), a run that dies or says nothing is a failure,
a skipped test is not a pass, and a report whose totals disagree with its
list of tests is a failure (so the real writers, read here, agree). The
fixtures fail on purpose; they live in tests/harness/fixtures and no suite
collects them."""
import json
import os
import subprocess
import sys
import tempfile

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GODOT = os.environ["GODOT"]
READER = os.path.join(REPO, "tools", "lib", "test_report.py")
FIXTURES = os.path.join(REPO, "tests", "harness", "fixtures")
sys.path.insert(0, os.path.join(REPO, "tools"))
import test_checks  # noqa: E402  (a sibling tool, found through the path above)
import mutants  # noqa: E402  (tools/mutants.py, found the same way)


def read(report, code, prefix="x"):
    """What the reader makes of a report and exit status: (passed, failed, lines)."""
    p = subprocess.run([sys.executable, READER, prefix, report, str(code)], capture_output=True, text=True,
                       timeout=60)
    assert p.returncode == 0, p.stderr
    lines = p.stdout.splitlines()
    tag, passed, failed = lines[-1].split()
    assert tag == "COUNTS", lines[-1]
    return int(passed), int(failed), lines[:-1]


def fail_lines(lines):
    return [line for line in lines if line.startswith("FAIL ")]


def once_each(lines, names):
    fails = fail_lines(lines)
    for name in names:
        hits = [line for line in fails if name in line]
        assert len(hits) == 1, "%s counted %d times in %s" % (name, len(hits), fails)


def main():
    c = test_checks.Checks("harness")
    work = tempfile.mkdtemp(prefix="dragimation-harness-")

    def gtest_fail_and_param_instance_once():
        binary = os.path.join(work, "failing_gtest")
        built = subprocess.run(["g++", "-std=c++17", os.path.join(FIXTURES, "failing_gtest.cpp"), "-o", binary,
                                "-lgtest", "-lgtest_main", "-pthread"], capture_output=True, text=True)
        assert built.returncode == 0, built.stderr[-2000:]
        report = os.path.join(work, "gtest.xml")
        run = subprocess.run([binary, "--gtest_output=xml:" + report], capture_output=True, text=True)
        assert run.returncode != 0, "the fixture fails, so its exit status is not 0"
        passed, failed, lines = read(report, run.returncode)
        assert (passed, failed) == (3, 2), (passed, failed, lines)
        once_each(lines, ["HarnessFixture.Fails", "Values/HarnessParam.OnlyTwoFails/1"])

    def gdscript_failure_and_no_assertion_once():
        report = os.path.join(work, "gd.json")
        env = dict(os.environ, DRAGIMATION_TEST_REPORT=report)
        run = subprocess.run([GODOT, "--headless", "--path", REPO, "-s", "res://tests/runner/run_tests.gd", "--",
                              "res://tests/harness/fixtures/fixture_counts.gd"], env=env, capture_output=True,
                             text=True, timeout=300)
        assert run.returncode == 1, "exit status %d" % run.returncode
        passed, failed, lines = read(report, run.returncode)
        assert (passed, failed) == (1, 2), (passed, failed, lines)
        once_each(lines, ["test_fails_an_assertion", "test_makes_no_assertion"])

    def editor_failure_once():
        report = os.path.join(work, "editor.json")
        log = os.path.join(work, "editor.log")
        env = dict(os.environ, DRAGIMATION_TEST_REPORT=report,
                   DRAGIMATION_EDITOR_TEST_ONLY="res://tests/harness/fixtures/fixture_counts.gd")
        # The same launcher tools/dev test uses for the editor suite.
        script = 'source tools/lib/tests.sh && tests_run_editor "$1" "$2" "$3"'
        run = subprocess.run(["bash", "-c", script, "run_editor", GODOT, REPO, log], cwd=REPO, env=env,
                             capture_output=True, text=True, timeout=400)
        passed, failed, lines = read(report, run.returncode)
        assert run.returncode != 0, "the editor run failed a test, so its exit status is not 0"
        assert (passed, failed) == (1, 2), (passed, failed, lines)
        once_each(lines, ["test_fails_an_assertion", "test_makes_no_assertion"])

    def python_case_once():
        report = os.path.join(work, "py.json")
        inner = test_checks.Checks("fixture")
        saved = os.environ.get("DRAGIMATION_TEST_REPORT")
        os.environ["DRAGIMATION_TEST_REPORT"] = report
        try:
            inner.case("passes", lambda: None)
            inner.case("fails", lambda: (_ for _ in ()).throw(AssertionError("fails on purpose")))
            code = inner.close()
        finally:
            if saved is None:
                del os.environ["DRAGIMATION_TEST_REPORT"]
            else:
                os.environ["DRAGIMATION_TEST_REPORT"] = saved
        passed, failed, lines = read(report, code)
        assert code == 1 and (passed, failed) == (1, 1), (code, passed, failed, lines)
        once_each(lines, ["::fails"])

    def a_dead_or_silent_runner_fails():
        missing = os.path.join(work, "never-written.json")
        assert read(missing, 0)[:2] == (0, 1), "no report is a failure"
        assert read(missing, 139)[:2] == (0, 1), "a crash without a report is one failure"
        unfinished = os.path.join(work, "unfinished.json")
        with open(unfinished, "w") as f:
            json.dump({"passed": 1, "failed": 0, "tests": [{"name": "a", "status": "passed"}]}, f)
        assert read(unfinished, 0)[:2] == (1, 1), "a report without finished=true adds a failure"
        empty = os.path.join(work, "empty.json")
        with open(empty, "w") as f:
            json.dump({"finished": True, "passed": 0, "failed": 0, "tests": []}, f)
        assert read(empty, 0)[:2] == (0, 1), "a run of no test is a failure"
        passing = os.path.join(work, "passing.json")
        with open(passing, "w") as f:
            json.dump({"finished": True, "passed": 1, "failed": 0, "tests": [{"name": "a", "status": "passed"}]}, f)
        assert read(passing, 0)[:2] == (1, 0)
        assert read(passing, 1)[:2] == (1, 1), "a non-zero exit with every test passed is a failure"
        truncated = os.path.join(work, "truncated.xml")
        with open(truncated, "w") as f:
            f.write('<?xml version="1.0"?><testsuites tests="2"><testsuite name="S"><testcase name="a"')
        assert read(truncated, 0)[:2] == (0, 1), "a truncated report is a failure"

    def a_skipped_gtest_is_not_a_pass():
        report = os.path.join(work, "skipped.xml")
        with open(report, "w") as f:
            f.write('<?xml version="1.0"?><testsuites tests="2" failures="0"><testsuite name="S" tests="2">'
                    '<testcase name="ran" status="run" result="completed" classname="S"/>'
                    '<testcase name="skipped" status="run" result="skipped" classname="S"/>'
                    '</testsuite></testsuites>')
        passed, failed, lines = read(report, 0)
        assert (passed, failed) == (1, 1), (passed, failed, lines)

    def a_report_whose_totals_disagree_fails():
        def json_report(name, totals, statuses):
            path = os.path.join(work, name + ".json")
            tests = [{"name": "t%d" % i, "status": s} for i, s in enumerate(statuses)]
            with open(path, "w") as f:
                json.dump(dict(totals, finished=True, tests=tests), f)
            return read(path, 0 if "failed" not in statuses else 1)

        def disagrees(lines):
            return [line for line in fail_lines(lines) if "totals disagree" in line]

        passed, failed, lines = json_report("agree", {"passed": 1, "failed": 1}, ["passed", "failed"])
        assert (passed, failed) == (1, 1) and not disagrees(lines), lines
        for why, totals in [
            ("a test too many", {"passed": 2, "failed": 0}),
            ("a failure too many", {"passed": 1, "failed": 1}),
            ("no totals", {}),
            ("one total", {"passed": 1}),
            ("a total as text", {"passed": "1", "failed": 0}),
            ("a total as a bool", {"passed": True, "failed": False}),
            ("a total as a float", {"passed": 1.0, "failed": 0}),
            ("a negative total", {"passed": -1, "failed": 0}),
        ]:
            passed, failed, lines = json_report("disagree", totals, ["passed"])
            assert (passed, failed) == (1, 1), (why, passed, failed, lines)
            assert len(disagrees(lines)) == 1, (why, lines)
        passed, failed, lines = json_report("hidden", {"passed": 2, "failed": 0}, ["passed", "failed"])
        assert (passed, failed) == (1, 2), (passed, failed, lines)

        def gtest_report(failures):
            path = os.path.join(work, "totals.xml")
            with open(path, "w") as f:
                f.write('<?xml version="1.0"?><testsuites tests="2"%s><testsuite name="S" tests="2">'
                        '<testcase name="ok" status="run" result="completed" classname="S"/>'
                        '<testcase name="bad" status="run" result="completed" classname="S">'
                        '<failure message="on purpose"/><failure message="twice"/></testcase>'
                        '</testsuite></testsuites>' % failures)
            return read(path, 1)

        passed, failed, lines = gtest_report(' failures="1"')
        assert (passed, failed) == (1, 1) and not disagrees(lines), lines
        for failures in [' failures="0"', ' failures="2"', '', ' failures="one"']:
            passed, failed, lines = gtest_report(failures)
            assert (passed, failed) == (1, 2) and len(disagrees(lines)) == 1, (failures, lines)

    def mutants_only_touch_code():
        text = "\n".join([
            '#include <vector>  // a < b',
            '#define HALF(x) ((x) / 2)',
            '/* a + b, c && d,',
            '   if (x) { 3 } */',
            'std::vector<std::size_t> v; const auto *p = &v; int n = -1;',
            'const char *s = "a < b + 2 || c"; char c = \'<\';',
            'if (a < b && c != 4) { x = y * 2; } // y - 1',
            'while (k + 1 >= n) { t -= 0.5; }',
        ])
        found = {(m["line"], m["original"], m["replacement"]) for m in mutants.sites("x.cpp", text)}
        originals = sorted({(line, original) for line, original, _ in found})
        assert originals == [
            (5, "1"), (7, "!="), (7, "&&"), (7, "(a < b && c != 4)"), (7, "*"), (7, "2"), (7, "4"), (7, "<"),
            (8, "(k + 1 >= n)"), (8, "+"), (8, "-="), (8, "0.5"), (8, "1"), (8, ">="),
        ], originals
        assert (7, "<", "<=") in found and (7, "<", ">") in found and (7, "&&", "||") in found
        assert (7, "(a < b && c != 4)", "(!(a < b && c != 4))") in found
        assert (8, "0.5", "1.5") in found and (8, "0.5", "-0.5") in found and (8, "1", "0") in found

    def mutants_are_named_by_their_seed():
        files = mutants.core_files()
        assert files, "the core has .cpp files"
        first, total = mutants.pick(files, 3, 25)
        again, _ = mutants.pick(files, 3, 25)
        other, _ = mutants.pick(files, 4, 25)
        assert len(first) == 25 and total > 1000, (len(first), total)
        assert [m["key"] for m in first] == [m["key"] for m in again], "the same seed names the same mutants"
        assert [m["key"] for m in first] != [m["key"] for m in other], "another seed, other mutants"
        every, _ = mutants.pick(files, 3, 10 ** 6)
        assert len(every) == total, "asked for more than there are: all of them"

    def mutants_equivalent_list_is_read_as_written():
        listed = os.path.join(work, "equivalent.txt")
        with open(listed, "w") as f:
            f.write("# a comment\n\nx.cpp | < -> <= @1 | if (a < b) { | a and b are never equal here\n")
        assert mutants.read_equivalent(listed) == {"x.cpp | < -> <= @1 | if (a < b) {": "a and b are never equal here"}
        with open(listed, "w") as f:
            f.write("x.cpp | < -> <= @1 | if (a < b) {\n")
        try:
            mutants.read_equivalent(listed)
        except SystemExit as e:
            assert "is not `file | original -> replacement" in str(e), e
        else:
            raise AssertionError("an entry without a reason is refused")

    for name, fn in [
        ("gtest_fail_and_param_instance_once", gtest_fail_and_param_instance_once),
        ("gdscript_failure_and_no_assertion_once", gdscript_failure_and_no_assertion_once),
        ("editor_failure_once", editor_failure_once),
        ("python_case_once", python_case_once),
        ("a_dead_or_silent_runner_fails", a_dead_or_silent_runner_fails),
        ("a_skipped_gtest_is_not_a_pass", a_skipped_gtest_is_not_a_pass),
        ("a_report_whose_totals_disagree_fails", a_report_whose_totals_disagree_fails),
        ("mutants_only_touch_code", mutants_only_touch_code),
        ("mutants_are_named_by_their_seed", mutants_are_named_by_their_seed),
        ("mutants_equivalent_list_is_read_as_written", mutants_equivalent_list_is_read_as_written),
    ]:
        c.case(name, fn)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
