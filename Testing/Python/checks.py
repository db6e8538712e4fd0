"""Named checks for the Python tests: each prints what it measured; `finish` exits 0 or 1.
`require_files` skips a test (exit 125) whose ../shared/data meshes are missing, or fails it
under CI=true, where ../shared is always there."""
import os
import sys


def require_files(test_name, paths):
    """Exits 125 (skipped), or 1 under CI=true, when one of `paths` is not a file."""
    missing = [path for path in paths if not os.path.isfile(path)]
    if not missing:
        return
    if os.environ.get("CI") == "true":
        print(f"{test_name}: FAILED: {missing[0]} is missing, and CI=true requires ../shared/data")
        sys.exit(1)
    print(f"{test_name}: SKIPPED: {missing[0]} is missing (../shared/data is not beside the "
          "checkout)")
    sys.exit(125)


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
