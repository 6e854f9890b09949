#!/usr/bin/env python3
"""How much of the C++ core its own tests pin down: seeded single-operator
mutants of gdextension/src/core/*.cpp, each built into the core tests and
run against them.

    tools/dev mutants [--seed N] [--count N] [--files F ...] [--match TEXT]
                      [--jobs N] [--timeout S] [--min-score P] [--list]
                      [--every-failure]

A mutant changes one operator of the code (never a comment, a string or a
preprocessor line): a relational operator (< <= > >= == !=), an arithmetic
one (+ - * / and their compound assignments), a logical one (&& ||), a
number literal off by one, or the condition of an if or while negated.
From all such mutants of the files asked for (every core .cpp by default;
--match keeps those whose `file | original -> replacement @N | line` holds
a text), --count are picked with a random generator seeded by --seed, so a
seed names the same mutants as long as the code is the same.

Nothing in the checkout is edited. Everything happens under build/mutants/:
plan/ (a copy of SConstruct, site_scons/ and gdextension/ where `scons -n tests` says how
SCons builds the core tests), base/ (a copy built by SCons once: the test
objects every mutant links against), work-N/ (one per job: the mutated
file compiled with the same command SCons uses, linked with the base's
other objects). Each mutant's tests run fastest first, stopping at the
first failure (with --every-failure all of them run, and the report names
every test that failed), within --timeout seconds. The results are in
build/mutants/report.json (every mutant: file, line, original,
replacement, status: killed, survived, timeout, did not compile,
equivalent) and the last line printed:

    killed K of N non-equivalent (P%), E equivalent, C did not compile

where K counts the mutants a test failed on or that ran past the timeout.
A mutant is equivalent (no observable change) only when
tools/mutants_equivalent.txt lists it, with a reason; the tool never
guesses. Listed mutants are still run, and one the tests kill is said to
be listed wrongly. Jobs (at most 2 by default) run under nice -n 10.
"""
import argparse
import json
import os
import random
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time
import xml.etree.ElementTree as ET

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CORE = "gdextension/src/core"
SCRATCH = os.path.join(REPO, "build", "mutants")
EQUIVALENT = os.path.join(REPO, "tools", "mutants_equivalent.txt")
TEST_BINARY = "build/tests/core_tests"
# A test that took longer than this in the unmutated run goes in the second
# round: most mutants fail a quick test, and then the slow ones never run.
QUICK_SECONDS = 0.1

RELATIONAL = {"<": ["<=", ">"], "<=": ["<", ">="], ">": [">=", "<"], ">=": [">", "<="], "==": ["!="], "!=": ["=="]}
ARITHMETIC = {"+": ["-"], "-": ["+"], "*": ["/"], "/": ["*"], "+=": ["-="], "-=": ["+="], "*=": ["/="], "/=": ["*="]}
LOGICAL = {"&&": ["||"], "||": ["&&"]}
# clang-format puts spaces round every binary operator and none inside a
# template's angle brackets, a pointer declarator or a unary minus, so an
# operator between two spaces is a binary one.
BINARY = re.compile(r"(?<= )(<=|>=|==|!=|&&|\|\||[-+*/]=|[-+*/<>])(?= )")
NUMBER = re.compile(r"(?<![\w.])(\d+\.\d*|\.\d+|\d+)([eE][-+]?\d+)?(?![\w.'])")
CONDITION = re.compile(r"\b(if|while) \(")


def mask(text):
    """The text with every comment, string or character literal and
    preprocessor line blanked to spaces (newlines kept), so that offsets
    stay those of the source."""
    out = list(text)
    i = 0
    n = len(text)
    line_start = True

    def blank(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and (text[j] != "\n" or text[j - 1] == "\\"):
                j += 1
            blank(i, j)
            i = j
            continue
        if c == "\n":
            line_start = True
            i += 1
            continue
        if c in " \t":
            i += 1
            continue
        line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            blank(i, j)
            i = j
        elif c == 'R' and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            open_paren = text.find("(", i + 2)
            delimiter = text[i + 2:open_paren]
            j = text.find(")" + delimiter + '"', open_paren)
            j = n if j < 0 else j + len(delimiter) + 2
            blank(i, j)
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(n, j + 1)
            blank(i, j)
            i = j
        else:
            i += 1
    return "".join(out)


def off_by_one(literal):
    """The literal one more and one less (never below zero for a whole
    number, whose type may be unsigned), written as the same kind of
    literal."""
    if re.fullmatch(r"\d+", literal):
        value = int(literal)
        return [str(value + 1)] + ([str(value - 1)] if value > 0 else [])
    value = float(literal)
    found = []
    for v in (value + 1.0, value - 1.0):
        text = repr(v)
        if not re.search(r"[.eE]", text):
            text += ".0"
        found.append(text)
    return found


def matching_paren(masked, start):
    """The index of the ')' closing the '(' at start, or -1."""
    depth = 0
    for k in range(start, len(masked)):
        if masked[k] == "(":
            depth += 1
        elif masked[k] == ")":
            depth -= 1
            if depth == 0:
                return k
    return -1


def sites(name, text):
    """Every mutant of one file's text, in order of place: dicts with the
    file's name, offset, original text, replacement and kind."""
    masked = mask(text)
    found = []
    for m in BINARY.finditer(masked):
        op = m.group(1)
        line_start = text.rfind("\n", 0, m.start()) + 1
        if op in ARITHMETIC and '"' in text[line_start:text.find("\n", m.start())]:
            continue  # a + on a line with a string joins a message: a mutant there does not compile
        for table, kind in ((RELATIONAL, "relational"), (ARITHMETIC, "arithmetic"), (LOGICAL, "logical")):
            for replacement in table.get(op, []):
                found.append({"file": name, "offset": m.start(1), "original": op, "replacement": replacement,
                              "kind": kind})
    for m in NUMBER.finditer(masked):
        literal = m.group(0)
        for replacement in off_by_one(literal):
            found.append({"file": name, "offset": m.start(), "original": literal, "replacement": replacement,
                          "kind": "constant"})
    for m in CONDITION.finditer(masked):
        open_paren = m.end() - 1
        close = matching_paren(masked, open_paren)
        if close < 0:
            continue
        original = text[open_paren:close + 1]
        found.append({"file": name, "offset": open_paren, "original": original,
                      "replacement": "(!" + original + ")", "kind": "negated condition"})
    found.sort(key=lambda s: (s["offset"], s["kind"], s["replacement"]))
    for s in found:
        line_start = text.rfind("\n", 0, s["offset"]) + 1
        line_end = text.find("\n", s["offset"])
        line_end = len(text) if line_end < 0 else line_end
        s["line"] = text.count("\n", 0, s["offset"]) + 1
        s["column"] = s["offset"] - line_start + 1
        s["source_line"] = text[line_start:line_end].strip()
    # The how-manyth such change of that line's text in the file (a line may
    # be written twice, in two functions): what names a mutant in the list
    # of equivalent ones, whatever line it moves to.
    seen = {}
    for s in found:
        same = (s["source_line"], s["original"], s["replacement"])
        seen[same] = seen.get(same, 0) + 1
        s["occurrence"] = seen[same]
        s["key"] = "%s | %s -> %s @%d | %s" % (name, s["original"], s["replacement"], s["occurrence"],
                                                s["source_line"])
    return found


def core_files():
    folder = os.path.join(REPO, CORE)
    return sorted(f for f in os.listdir(folder) if f.endswith(".cpp"))


def pick(files, seed, count, match=()):
    """The mutants a seed names: count of all mutants of files (all if
    fewer), drawn by random.Random(seed), in order of file and place; with
    match, only those whose key holds one of its texts."""
    every = []
    for name in sorted(files):
        with open(os.path.join(REPO, CORE, name)) as f:
            every.extend(s for s in sites(name, f.read()) if not match or any(t in s["key"] for t in match))
    rng = random.Random(seed)
    chosen = sorted(rng.sample(range(len(every)), min(count, len(every))))
    return [every[i] for i in chosen], len(every)


def read_equivalent(path=EQUIVALENT):
    """{key: reason} from the hand-kept list: one mutant a line as
    `file | original -> replacement @N | source line | reason`, @N the
    how-manyth such change of that line's text in the file."""
    listed = {}
    if not os.path.exists(path):
        return listed
    with open(path) as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.lstrip().startswith("#"):
                continue
            parts = line.split(" | ")
            if len(parts) < 4 or not parts[3].strip():
                raise SystemExit("dragimation: %s:%d is not `file | original -> replacement @N | source line | "
                                 "reason`" % (path, number))
            key = " | ".join(p.strip() for p in parts[:3])
            listed[key] = " | ".join(parts[3:]).strip()
    return listed


def run(cmd, cwd, timeout=None, log=None):
    """Runs cmd under nice in its own process group; (exit code or None on
    timeout, output)."""
    p = subprocess.Popen(["nice", "-n", "10"] + cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         text=True, errors="replace", start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
        return p.returncode, out
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        out, _ = p.communicate()
        return None, out


def sync_tree(src, dst):
    """Makes dst a copy of src, copying only files whose content differs
    (so SCons rebuilds only what changed) and removing those src lacks."""
    os.makedirs(dst, exist_ok=True)
    wanted = set()
    for root, dirs, files in os.walk(src):
        rel = os.path.relpath(root, src)
        os.makedirs(os.path.join(dst, rel), exist_ok=True)
        for f in files:
            wanted.add(os.path.normpath(os.path.join(rel, f)))
            a = os.path.join(root, f)
            b = os.path.join(dst, rel, f)
            if not os.path.exists(b) or open(a, "rb").read() != open(b, "rb").read():
                shutil.copy2(a, b)
    for root, dirs, files in os.walk(dst):
        for f in files:
            rel = os.path.normpath(os.path.relpath(os.path.join(root, f), dst))
            if rel not in wanted:
                os.remove(os.path.join(root, f))


def copy_sources(dst):
    sync_tree(os.path.join(REPO, "gdextension"), os.path.join(dst, "gdextension"))
    shutil.copy2(os.path.join(REPO, "SConstruct"), os.path.join(dst, "SConstruct"))
    sync_tree(os.path.join(REPO, "site_scons"), os.path.join(dst, "site_scons"))


def build_plan(jobs):
    """How SCons builds the core tests: {source: compile command}, the link
    command; and the base build those commands ran in."""
    plan = os.path.join(SCRATCH, "plan")
    shutil.rmtree(plan, ignore_errors=True)
    os.makedirs(plan)
    copy_sources(plan)
    code, out = run(["scons", "-Q", "-n", "tests"], plan)
    if code != 0:
        raise SystemExit("dragimation: `scons -n tests` failed in %s:\n%s" % (plan, out[-3000:]))
    compiles = {}
    link = None
    for line in out.splitlines():
        tokens = shlex.split(line)
        if "-o" not in tokens:
            continue
        target = tokens[tokens.index("-o") + 1]
        if "-c" in tokens:
            compiles[tokens[-1]] = tokens
        elif target == TEST_BINARY:
            link = tokens
    if link is None or not compiles:
        raise SystemExit("dragimation: `scons -n tests` named no compile or link of %s:\n%s" % (TEST_BINARY, out))
    base = os.path.join(SCRATCH, "base")
    copy_sources(base)
    code, out = run(["scons", "-Q", "-j%d" % jobs, "tests"], base)
    if code != 0:
        raise SystemExit("dragimation: the unmutated core tests do not build:\n%s" % out[-3000:])
    return compiles, link, base


def baseline(base, timeout):
    """Runs the unmutated tests once: (quick tests, slow tests, seconds);
    stops the whole run when one fails (no mutant could be judged)."""
    report = os.path.join(SCRATCH, "baseline.xml")
    if os.path.exists(report):
        os.remove(report)
    started = time.monotonic()
    code, out = run([os.path.join(base, TEST_BINARY), "--gtest_output=xml:" + report], base, timeout)
    seconds = time.monotonic() - started
    if code != 0:
        raise SystemExit("dragimation: the unmutated core tests fail (exit %s); fix them first:\n%s" %
                         (code, out[-3000:]))
    quick, slow = [], []
    for suite in ET.parse(report).getroot().iter("testsuite"):
        for case in suite.iter("testcase"):
            name = "%s.%s" % (case.get("classname"), case.get("name"))
            (quick if float(case.get("time", "0")) < QUICK_SECONDS else slow).append(name)
    return quick, slow, seconds


def failures(out):
    """The tests a run's output says failed, in order, once each."""
    names = []
    for m in re.finditer(r"^\[  FAILED  \] ([\w/]+\.[\w/]+)", out, re.M):
        if m.group(1) not in names:
            names.append(m.group(1))
    return names


def first_failure(out):
    named = failures(out)
    if named:
        return named[0]
    for marker in ("AddressSanitizer", "runtime error", "UndefinedBehaviorSanitizer"):
        if marker in out:
            return "crash (%s)" % marker
    return "crash or non-zero exit"


class Worker:
    """One job's scratch folder: a copy of the core's sources, where one
    mutated file at a time is compiled and linked with the base objects."""

    def __init__(self, index, compiles, link, base, tests, timeout, every_failure=False):
        self.dir = os.path.join(SCRATCH, "work-%d" % index)
        shutil.rmtree(self.dir, ignore_errors=True)
        shutil.copytree(os.path.join(base, "gdextension", "src"), os.path.join(self.dir, "gdextension", "src"))
        os.makedirs(os.path.join(self.dir, "build"), exist_ok=True)
        self.compiles = compiles
        self.link = link
        self.base = base
        self.tests = tests
        self.timeout = timeout
        self.every_failure = every_failure
        self.failed = []

    def judge(self, mutant, text):
        source = "%s/%s" % (CORE, mutant["file"])
        path = os.path.join(self.dir, source)
        mutated = text[:mutant["offset"]] + mutant["replacement"] + text[mutant["offset"] + len(mutant["original"]):]
        with open(path, "w") as f:
            f.write(mutated)
        try:
            return self._build_and_test(source)
        finally:
            with open(path, "w") as f:
                f.write(text)

    def _build_and_test(self, source):
        self.failed = []
        compile_cmd = list(self.compiles[source])
        obj = compile_cmd[compile_cmd.index("-o") + 1]
        os.makedirs(os.path.join(self.dir, os.path.dirname(obj)), exist_ok=True)
        code, out = run(compile_cmd, self.dir)
        if code != 0:
            errors = [line for line in out.splitlines() if "error" in line]
            return "did not compile", (errors or ["compiler exit %d" % code])[0][:300]
        binary = os.path.join(self.dir, "core_tests")
        link_cmd = list(self.link)
        for k, token in enumerate(link_cmd):
            if k > 0 and link_cmd[k - 1] == "-o":
                link_cmd[k] = binary
            elif token.endswith(".o") and token != obj:
                link_cmd[k] = os.path.join(self.base, token)
        code, out = run(link_cmd, self.dir)
        if code != 0:
            return "did not compile", "link: " + out.strip()[:300]
        verdict = None
        for names in self.tests:
            if not names:
                continue
            fast = [] if self.every_failure else ["--gtest_fail_fast"]
            code, out = run([binary] + fast + ["--gtest_filter=" + ":".join(names)], self.dir, self.timeout)
            if code is None:
                return "timeout", "over %d s" % self.timeout
            if code != 0:
                self.failed += failures(out) or [first_failure(out)]
                verdict = verdict or ("killed", first_failure(out))
                if not self.every_failure:
                    break
        return verdict or ("survived", "")


def summary(results):
    counts = {}
    for r in results:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    equivalent = counts.get("equivalent", 0)
    broken = counts.get("did not compile", 0)
    killed = counts.get("killed", 0) + counts.get("timeout", 0)
    judged = killed + counts.get("survived", 0)
    percent = 100.0 * killed / judged if judged else 0.0
    line = "killed %d of %d non-equivalent (%.0f%%), %d equivalent, %d did not compile" % (
        killed, judged, percent, equivalent, broken)
    return line, {"killed": killed, "non_equivalent": judged, "percent": round(percent, 1),
                  "timeout": counts.get("timeout", 0), "survived": counts.get("survived", 0),
                  "equivalent": equivalent, "did_not_compile": broken}


def git_head():
    p = subprocess.run(["git", "rev-parse", "HEAD"], cwd=REPO, capture_output=True, text=True)
    dirty = subprocess.run(["git", "status", "--porcelain", "--", CORE], cwd=REPO, capture_output=True, text=True)
    return p.stdout.strip() + (" (core edited)" if dirty.stdout.strip() else "")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="tools/dev mutants", description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--count", type=int, default=120)
    parser.add_argument("--files", nargs="+", metavar="FILE", help="core .cpp files (default: all of %s)" % CORE)
    parser.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1))
    parser.add_argument("--timeout", type=int, default=0, help="seconds per test round (default: from the "
                        "unmutated run, at least 60)")
    parser.add_argument("--min-score", type=float, default=None, help="exit 1 when fewer per cent are killed")
    parser.add_argument("--list", action="store_true", help="print the mutants picked, build nothing")
    parser.add_argument("--match", action="append", default=[], metavar="TEXT", help="only mutants whose "
                        "`file | original -> replacement @N | line` holds TEXT (repeatable)")
    parser.add_argument("--every-failure", action="store_true", help="run every test on each mutant (not stopping "
                        "at the first failure) and list all that fail: which tests kill what")
    args = parser.parse_args(argv)
    if args.count < 1 or args.jobs < 1:
        parser.error("--count and --jobs must be 1 or more")
    every = core_files()
    files = every
    if args.files:
        files = [os.path.basename(f) for f in args.files]
        unknown = [f for f in files if f not in every]
        if unknown:
            parser.error("not a core .cpp file: %s (they are: %s)" % (", ".join(unknown), ", ".join(every)))
    mutants, total = pick(files, args.seed, args.count, args.match)
    if not mutants:
        parser.error("no mutant matches")
    equivalent = read_equivalent()
    if args.list:
        for m in mutants:
            print("%s:%d:%d %s  [%s]" % (m["file"], m["line"], m["column"], m["key"], m["kind"]))
        print("%d of %d mutants" % (len(mutants), total))
        return 0
    os.makedirs(SCRATCH, exist_ok=True)
    compiles, link, base = build_plan(args.jobs)
    quick, slow, seconds = baseline(base, max(600, args.timeout))
    timeout = args.timeout or int(max(60, 8 * seconds))
    texts = {}
    for name in files:
        with open(os.path.join(REPO, CORE, name)) as f:
            texts[name] = f.read()
    print("dragimation: %d mutants (seed %d) of %d in %s; unmutated tests %.1f s; %d jobs" % (
        len(mutants), args.seed, total, ", ".join(files), seconds, args.jobs), flush=True)
    results = [None] * len(mutants)
    queue = list(range(len(mutants)))
    lock = threading.Lock()
    done = [0]

    def work(index):
        worker = Worker(index, compiles, link, base, [quick, slow], timeout, args.every_failure)
        while True:
            with lock:
                if not queue:
                    return
                i = queue.pop(0)
            m = mutants[i]
            started = time.monotonic()
            status, detail = worker.judge(m, texts[m["file"]])
            r = {k: m[k] for k in ("file", "line", "column", "kind", "original", "replacement", "source_line",
                                   "key")}
            r.update(status=status, detail=detail, seconds=round(time.monotonic() - started, 1))
            if args.every_failure:
                r["failed_tests"] = worker.failed
            if m["key"] in equivalent:
                r["ran"] = status
                r["status"] = "equivalent"
                r["reason"] = equivalent[m["key"]]
            with lock:
                results[i] = r
                done[0] += 1
                wrong = " (LISTED AS EQUIVALENT, BUT KILLED)" if r.get("ran") in ("killed", "timeout") else ""
                print("[%d/%d] %-16s %s:%d %s -> %s%s%s" % (
                    done[0], len(mutants), r["status"], r["file"], r["line"], r["original"], r["replacement"],
                    "  (" + detail + ")" if detail and status == "killed" else "", wrong), flush=True)

    threads = [threading.Thread(target=work, args=(j,)) for j in range(min(args.jobs, len(mutants)))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    line, counts = summary(results)
    listed_wrongly = [r["key"] for r in results if r.get("ran") in ("killed", "timeout")]
    stale = sorted(set(equivalent) - {k for name in every for k in (s["key"] for s in sites(
        name, open(os.path.join(REPO, CORE, name)).read()))})
    report = {"seed": args.seed, "count": args.count, "files": files, "mutants_in_files": total,
              "commit": git_head(), "unmutated_seconds": round(seconds, 2), "timeout_seconds": timeout,
              "summary": line, "counts": counts, "listed_equivalent_but_killed": listed_wrongly,
              "stale_equivalent_entries": stale, "mutants": results}
    with open(os.path.join(SCRATCH, "report.json"), "w") as f:
        json.dump(report, f, indent=1)
    for r in results:
        if r["status"] == "survived":
            print("survived: %s:%d:%d %s -> %s   %s" % (r["file"], r["line"], r["column"], r["original"],
                                                        r["replacement"], r["source_line"]))
    for key in listed_wrongly:
        print("dragimation: listed as equivalent but a test kills it: %s" % key)
    for key in stale:
        print("dragimation: %s lists a mutant the code no longer has: %s" % (os.path.relpath(EQUIVALENT, REPO), key))
    print("report: %s" % os.path.relpath(os.path.join(SCRATCH, "report.json"), REPO))
    print(line)
    if args.min_score is not None and counts["percent"] < args.min_score:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
