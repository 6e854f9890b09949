#!/usr/bin/env python3
"""The error convention and the comment rules (tests/layout/convention_rules.py)
over the repository: the GDScript of the addon, the demo and the tools keeps
the error convention; no code comment names an issue by number; no doc
comment of the addon or the demo carries a benchmark's figures. Boundaries
are named below with why each is one; what other work is still mending is
listed in ALLOWED, each entry by file and function, and an entry that no
longer finds its violation fails, so the list only shrinks. The rules are
first run on planted examples: each kind is caught, and correct code is
not. Closes with "N passed, N failed"."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(REPO, "tools"))
sys.path.insert(0, HERE)
import convention_rules as rules  # noqa: E402  (beside this file)
import test_checks  # noqa: E402  (a sibling tool, found through the path above)

# Where the error convention applies: the product and the tools beside it.
CONVENTION_ROOTS = ["addons/dragimation", "demo", "tools"]
# Where doc comments may carry no benchmark figures: what an animator runs
# (the benchmark's own docs, in tools/bench, state the targets it checks).
FIGURE_ROOTS = ["addons/dragimation", "demo"]
# Where code comments may name no issue: every source file of the repository.
COMMENT_ROOTS = ["addons", "demo", "tools", "tests", "gdextension"]
COMMENT_FILES = ["SConstruct", "tools/dev", ".ci/run"]
COMMENT_ENDINGS = (".gd", ".py", ".sh", ".cpp", ".h")
SKIPPED_FOLDERS = {".godot", "build", ".venv", "bin", "__pycache__"}

# Where a message is said, once: these may report (push_error, printerr) and
# compose the line that says a message.
BOUNDARIES = {
    "addons/dragimation/plugin.gd": "the EditorPlugin: a library not built is said when the editor loads it",
    "addons/dragimation/editor/timing_pass_action.gd":
        "the undo history calls a retime's do and undo: there is no caller to give a failure to",
    "addons/dragimation/cli/cli.gd": "the command line's entry: its one stderr line",
    "demo/main.gd": "the demo's entry scene: a library not built",
    "demo/game/scripted_demo.gd": "the headless demo's report, a line per scene",
    "tools/make_demo_scenes.gd": "a developer's script run with -s: its output is its report",
    "tools/bench/run_bench.gd": "a benchmark run with -s: its output is its report",
    "tools/bench/quality_bench.gd": "a benchmark run with -s: its output is its report",
    "tools/bench/projection_sweep.gd": "a benchmark run with -s: its output is its report",
    "tools/bench/kept_timing_bench.gd": "a benchmark run with -s: its output is its report",
    "tools/bench/load_and_save.gd": "the benchmark's floor, run with -s: its one stderr line on a failure",
    "tools/bench/replay_bench.gd": "a benchmark run with -s: its output is its report",
}

# Violations let stand for a while, each (rule, file, function, or for a
# comment the words found): none now. An entry whose violation is gone
# fails below until it is removed, so the list only shrinks.
ALLOWED = []


def walk(roots, endings):
    """Files under roots (relative to the repository) whose names end so."""
    out = []
    for top in roots:
        for root, dirs, files in os.walk(os.path.join(REPO, top)):
            dirs[:] = sorted(d for d in dirs if d not in SKIPPED_FOLDERS)
            out += [os.path.relpath(os.path.join(root, n), REPO) for n in sorted(files) if n.endswith(endings)]
    return out


def read(path):
    with open(os.path.join(REPO, path), encoding="utf-8") as f:
        return f.read()


def convention_violations(texts):
    """Every (rule, file, function, line, what) of the error convention in
    texts (path -> text); a function that passes on another's sentence
    counts once that one is known, so the names are gathered to a fixpoint."""
    failing = set()
    while True:
        found = set(failing)
        for path, text in texts.items():
            for rule, function, _line, _what in rules.gdscript(path, text, path in BOUNDARIES, frozenset(failing)):
                if rule in ("sentence", "error_state"):
                    found.add(function)
        if found == failing:
            break
        failing = found
    out = []
    for path, text in sorted(texts.items()):
        for rule, function, line, what in rules.gdscript(path, text, path in BOUNDARIES, frozenset(failing)):
            out.append((rule, path, function, line, what))
    return out


def comment_violations():
    out = []
    for path in walk(COMMENT_ROOTS, COMMENT_ENDINGS) + COMMENT_FILES:
        for rule, _f, line, what in rules.issue_numbers(rules.comments_of(path, read(path))):
            out.append((rule, path, what, line, what))
    for path in walk(FIGURE_ROOTS, (".gd",)):
        source = rules.gdscript_source.Source(path, read(path))
        for rule, _f, line, what in rules.figures(source):
            out.append((rule, path, what, line, what))
    return out


def key(violation):
    rule, path, where = violation[:3]
    if rule == "issue_number":
        # An entry names the issue as the comment does, in any case.
        where = where.lower()
    return (rule, path, where)


def not_allowed(violations):
    allowed = set(ALLOWED)
    return ["%s:%d: %s in %s (%s)" % (path, line, rule, where or "the file", what)
            for rule, path, where, line, what in violations if key((rule, path, where)) not in allowed]


def stale(violations):
    seen = {key(v) for v in violations}
    return ["%s %s %s: no longer found; remove it from ALLOWED" % entry for entry in ALLOWED if entry not in seen]


def planted(path, lines, boundary=False):
    return [v[0] for v in rules.gdscript(path, "\n".join(lines) + "\n", boundary)]


def main():
    c = test_checks.Checks("conventions")
    gd = {path: read(path) for path in walk(CONVENTION_ROOTS, (".gd",))}
    found = convention_violations(gd)
    comments = comment_violations()

    def the_sources_are_found():
        assert len(gd) > 60, "too few scripts: %d" % len(gd)
        assert any(p.startswith("tools/") for p in gd) and any(p.startswith("demo/") for p in gd)

    def every_boundary_is_a_file_that_reports():
        missing = [p for p in BOUNDARIES if p not in gd]
        assert not missing, "named boundaries that are not scripts here: %s" % missing

    def a_sentence_result_is_caught():
        assert planted("a.gd", [
            "## Why it cannot, or \"\".",
            "static func problem(x: int) -> String:",
            "\tif x < 0:",
            "\t\treturn \"x must be positive\"",
            "\treturn \"\"",
        ]) == ["sentence"]
        assert planted("a.gd", ["func check() -> String:", "\treturn \"\" if ok else \"it went wrong\""]) == [
            "sentence"]
        # Passing one on, through a local variable, is caught once it is known.
        passing = rules.gdscript("b.gd", "\n".join([
            "## What blocks it, or \"\".", "func blocking() -> String:", "\tvar why: String = Other.problem(1)",
            "\treturn why"]), False, frozenset({"problem"}))
        assert [v[0] for v in passing] == ["sentence"], passing

    def an_out_parameter_is_caught():
        assert planted("a.gd", [
            "static func save(path: String, error: PackedStringArray) -> String:",
            "\terror.append(\"Could not save %s.\" % path)",
            "\treturn \"\"",
        ]) == ["out_parameter"]

    def an_error_state_is_caught():
        assert planted("a.gd", ["var _error: String = \"\"", "func get_error() -> String:", "\treturn _error"]) == [
            "error_state"]

    def a_rewritten_message_is_caught():
        for line in [
            "\treturn DragimationOutcome.failed(e.error, \"--keep-length: \" + e.message)",
            "\treturn \"cannot (%s)\" % opened.message",
            "\tsaid.emit(\"Nothing: %s\" % drag.failure().message)",
            "\tvar text: String = (\"%s of %s: %s\" % [a, b, result.message])",
            "\tresult.message = \"another text\"",
            "\tresult.message += \"; more\"",
        ]:
            assert planted("a.gd", ["func f() -> void:", line]) == ["rewrite"], line
        # Only assigning is wrong at a boundary: saying is its job.
        assert planted("a.gd", ["func f() -> void:", "\tpush_error(\"X: \" + o.message)"], True) == []
        assert planted("a.gd", ["func f() -> void:", "\to.message = \"\""], True) == ["rewrite"]

    def a_report_outside_a_boundary_is_caught():
        assert planted("a.gd", ["func f() -> void:", "\tpush_error(\"no\")"]) == ["report"]
        assert planted("a.gd", ["func f() -> void:", "\tprinterr(\"no\")"]) == ["report"]

    def correct_code_is_not_caught():
        assert planted("a.gd", [
            "## The path of the import, or \"\" when there is none.",
            "static func source(a: Animation) -> String:",
            "\tif a == null:",
            "\t\treturn \"\"",
            "\treturn a.resource_path",
            "static func localize(file: String) -> String:",
            "\treturn \"res://\" + file",
            "static func label(n: int) -> String:",
            "\treturn \"Beat %d moved\" % n",
            "func check(x: int) -> DragimationOutcome:",
            "\tvar inner: DragimationOutcome = other(x)",
            "\tif not inner.is_ok():",
            "\t\treturn inner.with_context(\"checking %d\" % x)",
            "\tsaid.emit(inner.message)",
            "\treturn DragimationOutcome.failed(inner.error, inner.message)",
            "static func _why(x: int) -> String:",
            "\treturn \"\" if x > 0 else \"x must be positive\"",
            "func keep(list: Array, x: String) -> void:",
            "\tlist.append(x)",
            "func words() -> String:",
            "\tvar t: String = \"a # is no comment, nor is .message + here\"",
            "\treturn t",
        ]) == []

    def comments_naming_issues_are_caught():
        for text, path in [("# Kept timing (issue 15): x", "a.gd"), ("## see #15 item 3", "a.gd"),
                           ("x = 1  # issues 13 and 15", "a.py"), ("int x; // Issue #7", "a.cpp"),
                           ("/* done for\n   issue 4 */", "a.h")]:
            assert [v[0] for v in rules.issue_numbers(rules.comments_of(path, text))] == ["issue_number"], text
        for text, path in [("# godot-proposals #552: input has no time", "a.gd"),
                           ('print("issue 15")', "a.py"), ('[ ${#args[@]} -eq 1 ]', "a.sh"),
                           ('const char* s = "// issue 3";', "a.cpp")]:
            assert rules.issue_numbers(rules.comments_of(path, text)) == [], text

    def benchmark_figures_are_caught():
        for lines in [["## A drag takes 0.4 ms per event."], ["## Projecting is 12x faster than brute force."],
                      ["## 24 is what the quality benchmark picked", "## (jitter at 0.66 frames)."],
                      ["## 3 us a call."]]:
            source = rules.gdscript_source.Source("a.gd", "\n".join(lines) + "\nvar x: int = 0\n")
            assert [v[0] for v in rules.figures(source)] == ["figure"], lines
        for lines in [["## Source times in seconds, 2.5 s long."], ["## Keys 0.5 frames apart stay apart."],
                      ["# 0.4 ms a call (a plain comment, not a doc one)"], ["## blue slower, orange faster"]]:
            source = rules.gdscript_source.Source("a.gd", "\n".join(lines) + "\nvar x: int = 0\n")
            assert rules.figures(source) == [], lines

    def the_error_convention_is_kept():
        wrong = not_allowed(found)
        assert not wrong, "\n".join(wrong)

    def no_comment_names_an_issue_or_a_figure():
        wrong = not_allowed(comments)
        assert not wrong, "\n".join(wrong)

    def every_allowed_entry_is_still_needed():
        gone = stale(found + comments)
        assert not gone, "\n".join(gone)

    for name, fn in [
        ("the_sources_are_found", the_sources_are_found),
        ("every_boundary_is_a_file_that_reports", every_boundary_is_a_file_that_reports),
        ("a_sentence_result_is_caught", a_sentence_result_is_caught),
        ("an_out_parameter_is_caught", an_out_parameter_is_caught),
        ("an_error_state_is_caught", an_error_state_is_caught),
        ("a_rewritten_message_is_caught", a_rewritten_message_is_caught),
        ("a_report_outside_a_boundary_is_caught", a_report_outside_a_boundary_is_caught),
        ("correct_code_is_not_caught", correct_code_is_not_caught),
        ("comments_naming_issues_are_caught", comments_naming_issues_are_caught),
        ("benchmark_figures_are_caught", benchmark_figures_are_caught),
        ("the_error_convention_is_kept", the_error_convention_is_kept),
        ("no_comment_names_an_issue_or_a_figure", no_comment_names_an_issue_or_a_figure),
        ("every_allowed_entry_is_still_needed", every_allowed_entry_is_still_needed),
    ]:
        c.case(name, fn)
    return c.close()


if __name__ == "__main__":
    sys.exit(main())
