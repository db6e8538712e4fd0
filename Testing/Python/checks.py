"""Named checks for the Python tests: each prints what it measured; `finish` exits 0 or 1."""
import sys


class Checks:
    def __init__(self, test_name):
        self.test_name = test_name
        self.failures = []

    def check(self, what, condition, detail=""):
        print(("  ok     " if condition else "  FAILED ") + what + (f" [{detail}]" if detail else ""))
        if not condition:
            self.failures.append(what)
        return condition

    def finish(self):
        print(f"{self.test_name}: {len(self.failures)} check(s) failed")
        sys.exit(1 if self.failures else 0)
