"""What the Python tests share: the build and source folders from their
arguments (BUILD SOURCE), the built module on sys.path, and check()."""
import os
import sys

build, source = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(build, "python"))
failures = []


def check(ok, what):
    """Prints ok or FAIL with what was checked, and keeps the failures."""
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def finish():
    """Exits non-zero when a check failed."""
    sys.exit(f"{len(failures)} check(s) failed" if failures else 0)
