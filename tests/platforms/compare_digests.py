#!/usr/bin/env python3
"""Compares the core's digest (gdextension/tests/digest/core_digest.cpp) on
another platform with this machine's, bit for bit: one case per line of the
digest. An identity case passes when its output is its input on both
platforms (the core promises identity maps leave keys bit for bit); every
other case when both platforms computed the same bits.

    compare_digests.py HERE_PROGRAM -- COMMAND... (runs the other platform's)

Counted through tools/test_checks.py's report, like the other Python tests."""
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
import test_checks  # noqa: E402  (a sibling tool, found through the path above)


def run(command):
    """The digest lines a program printed, {case: (count, hash)}; raises when
    it failed or printed anything else."""
    p = subprocess.run(command, capture_output=True, text=True, timeout=1800)
    lines = [line.strip() for line in p.stdout.splitlines() if line.strip()]
    if p.returncode != 0:
        raise AssertionError("%s exited %d: %s" % (command[-1], p.returncode, (p.stdout + p.stderr)[-1500:]))
    digest = {}
    for line in lines:
        parts = line.split()
        if len(parts) != 3 or parts[0] in digest:
            raise AssertionError("%s printed %r, not one '<case> <count> <hash>' line per case" % (command[-1], line))
        digest[parts[0]] = (parts[1], parts[2])
    if not digest:
        raise AssertionError("%s printed no digest" % command[-1])
    return digest


def main(argv):
    if len(argv) < 4 or argv[2] != "--":
        print("usage: compare_digests.py HERE_PROGRAM -- COMMAND...", file=sys.stderr)
        return 2
    c = test_checks.Checks("digest")
    got = {}

    def runs_on_both():
        got["here"] = run([argv[1]])
        got["there"] = run(argv[3:])
        assert set(got["here"]) == set(got["there"]), "cases differ: only here %s, only there %s" % (
            sorted(set(got["here"]) - set(got["there"])), sorted(set(got["there"]) - set(got["here"])))

    c.case("digest.runs_on_both", runs_on_both)
    if "there" not in got:
        return c.close()
    here, there = got["here"], got["there"]
    cases = sorted({name.rsplit(".", 1)[0] if name.startswith("identity.") else name for name in here})
    for case in cases:
        if case.startswith("identity."):
            def identity(case=case):
                for side, digest in (("here", here), ("there", there)):
                    assert digest[case + ".out"] == digest[case + ".in"], "%s: the output is not the input %s" % (
                        side, (digest[case + ".in"], digest[case + ".out"]))
                assert there[case + ".out"] == here[case + ".out"], "other bits there: %s, here %s" % (
                    there[case + ".out"], here[case + ".out"])
            c.case("digest." + case, identity)
        else:
            def same(case=case):
                assert there[case] == here[case], "other bits there: %s, here %s (values, hash)" % (there[case], here[case])
            c.case("digest." + case, same)
    return c.close()


if __name__ == "__main__":
    sys.exit(main(sys.argv))
