#!/usr/bin/env python3
"""Turns one test runner's machine-readable report and exit status into the
verdict `tools/dev test` counts: a PASS or FAIL line per test, then a last
line "COUNTS <passed> <failed>".

    test_report.py PREFIX REPORT EXIT_CODE [--log LOG]

REPORT is GoogleTest's XML (--gtest_output=xml:FILE) or the JSON our own
runners write (tests/runner for GDScript, tools/test_checks.py for Python):
{"finished": true, "tests": [{"name": ..., "status": "passed"|"failed",
"details": [...]}]}. The log is never read for the verdict; it is only shown
when something went wrong.

Every test is counted once, from the report. A skipped or disabled test is
a failure (it proves nothing). A missing, unreadable or unfinished report is
one more failure, and so is a non-zero exit status with no failing test in
the report (a crash after the last test, a sanitizer report at exit), and a
report whose own totals (JSON "passed"/"failed", GoogleTest's "tests" and
"failures") disagree with its list of tests: its writer lost or doubled one.
"""
import json
import sys
import xml.etree.ElementTree as ET


class Verdict:
    """The tests of one report, in order, each passed or failed once."""

    def __init__(self, prefix):
        self.prefix = prefix
        self.passed = 0
        self.failed = 0
        self.lines = []

    def test(self, name, ok, details=()):
        if ok:
            self.passed += 1
            self.lines.append("PASS %s::%s" % (self.prefix, name))
        else:
            self.failed += 1
            self.lines.append("FAIL %s::%s" % (self.prefix, name))
            for line in list(details)[:15]:
                self.lines.append("    " + line)


class TotalsDisagree(ValueError):
    """A report's own totals are not those of its list of tests."""


def is_count(value):
    """A whole number of tests, as a report states it (a bool is not one)."""
    return isinstance(value, int) and not isinstance(value, bool) and value >= 0


def read_gtest(verdict, path):
    """Reads GoogleTest XML; returns False when it is not a whole report."""
    root = ET.parse(path).getroot()
    if root.tag != "testsuites":
        raise ValueError("not a GoogleTest report (root <%s>)" % root.tag)
    seen = 0
    failing = 0
    for suite in root.iter("testsuite"):
        for case in suite.iter("testcase"):
            seen += 1
            name = "%s.%s" % (case.get("classname", suite.get("name", "?")), case.get("name", "?"))
            problems = case.findall("failure") + case.findall("error")
            failing += 1 if problems else 0
            details = []
            for p in problems:
                details.extend((p.get("message") or p.text or "failure").splitlines())
            if case.get("status") == "notrun" or case.get("result") in ("skipped", "suppressed"):
                details.append("not run (skipped or disabled): a skipped test is not a pass")
                problems.append(case)
            verdict.test(name, not problems, details)
    declared = int(root.get("tests", "-1"))
    if seen > 0 and declared == seen:
        failures = root.get("failures")
        if failures is None or not failures.isdigit() or int(failures) != failing:
            raise TotalsDisagree("it says %s failed, its list has %d failing" % (failures, failing))
    return seen > 0 and declared == seen


def read_json(verdict, path):
    """Reads our runners' JSON; returns False when the run did not finish."""
    with open(path, encoding="utf-8") as f:
        data = json.load(f)
    if not isinstance(data, dict) or not isinstance(data.get("tests"), list):
        raise ValueError("not a test report (no 'tests' list)")
    listed = {"passed": 0, "failed": 0}
    for t in data["tests"]:
        status = t.get("status")
        if status not in ("passed", "failed"):
            raise ValueError("test %r has status %r" % (t.get("name"), status))
        listed[status] += 1
        verdict.test(str(t.get("name")), status == "passed", [str(d) for d in t.get("details", [])])
    stated = {key: data.get(key) for key in listed}
    if not all(is_count(v) for v in stated.values()) or stated != listed:
        raise TotalsDisagree("it says passed %r, failed %r; its list has passed %d, failed %d"
                             % (stated["passed"], stated["failed"], listed["passed"], listed["failed"]))
    return data.get("finished") is True


def main(argv):
    if len(argv) < 4:
        print("usage: test_report.py PREFIX REPORT EXIT_CODE [--log LOG]", file=sys.stderr)
        return 2
    prefix, report, code = argv[1], argv[2], int(argv[3])
    log = argv[5] if len(argv) > 5 and argv[4] == "--log" else None
    verdict = Verdict(prefix)
    whole = False
    problem = ""
    try:
        if report.endswith(".xml"):
            whole = read_gtest(verdict, report)
        else:
            whole = read_json(verdict, report)
        if not whole:
            problem = "the report is not complete (the run stopped part-way)"
    except FileNotFoundError:
        problem = "wrote no report"
    except TotalsDisagree as e:
        problem = "wrote a report whose totals disagree with its tests (%s)" % e
    except (ValueError, ET.ParseError, json.JSONDecodeError, UnicodeDecodeError) as e:
        problem = "wrote a report that cannot be read (%s)" % e
    if not problem and verdict.passed + verdict.failed == 0:
        problem = "ran no test"
    if not problem and code != 0 and verdict.failed == 0:
        problem = "exited with status %d although every test in its report passed" % code
    if problem:
        details = ["exit status %d%s" % (code, "; log: " + log if log else "")]
        if log:
            try:
                with open(log, encoding="utf-8", errors="replace") as f:
                    details.extend(f.read().splitlines()[-25:])
            except OSError:
                pass
        verdict.test("<runner> " + problem, False, details)
    for line in verdict.lines:
        print(line)
    print("COUNTS %d %d" % (verdict.passed, verdict.failed))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
