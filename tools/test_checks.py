"""The small harness the Python-driven tests share: named cases, a line per
case, and the closing line "N passed, N failed" that tools/dev test counts."""
import traceback


class Checks:
    """Runs cases; a case fails when it raises, and the rest still run."""

    def __init__(self, prefix):
        self.prefix = prefix
        self.passed = 0
        self.failed = 0

    def case(self, name, fn):
        try:
            fn()
            self.passed += 1
            print("PASS %s::%s" % (self.prefix, name))
        except Exception as e:  # reported with its message; later cases still run
            self.failed += 1
            print("FAIL %s::%s" % (self.prefix, name))
            text = str(e) if isinstance(e, AssertionError) and str(e) else traceback.format_exc()
            for line in text.splitlines()[:15]:
                print("    " + line)

    def skip_as_failed(self, name, why):
        self.failed += 1
        print("FAIL %s::%s (%s)" % (self.prefix, name, why))

    def close(self):
        print("%d passed, %d failed" % (self.passed, self.failed))
        return 1 if self.failed else 0
