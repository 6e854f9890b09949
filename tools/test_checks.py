"""The small harness the Python-driven tests share: named cases, a line per
case, the closing line "N passed, N failed", and, when
DRAGIMATION_TEST_REPORT names a file, the machine-readable report that
tools/dev test counts (JSON: every case with its status and details)."""
import json
import os
import traceback


class Checks:
    """Runs cases; a case fails when it raises, and the rest still run."""

    def __init__(self, prefix):
        self.prefix = prefix
        self.passed = 0
        self.failed = 0
        self.results = []

    def case(self, name, fn):
        try:
            fn()
            self.passed += 1
            self.results.append({"name": name, "status": "passed", "details": []})
            print("PASS %s::%s" % (self.prefix, name))
        except Exception as e:  # reported with its message; later cases still run
            text = str(e) if isinstance(e, AssertionError) and str(e) else traceback.format_exc()
            self._fail(name, text.splitlines()[:15])

    def skip_as_failed(self, name, why):
        self._fail(name, ["not run: " + why])

    def _fail(self, name, details):
        self.failed += 1
        self.results.append({"name": name, "status": "failed", "details": details})
        print("FAIL %s::%s" % (self.prefix, name))
        for line in details:
            print("    " + line)

    def close(self):
        """Prints the closing line, writes the report; returns the exit code."""
        path = os.environ.get("DRAGIMATION_TEST_REPORT", "")
        if path:
            data = {"finished": True, "passed": self.passed, "failed": self.failed, "tests": self.results}
            with open(path + ".partial", "w", encoding="utf-8") as f:
                json.dump(data, f, indent=1)
            os.replace(path + ".partial", path)
        print("%d passed, %d failed" % (self.passed, self.failed))
        return 1 if self.failed else 0
