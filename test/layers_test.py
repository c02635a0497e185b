"""The library's floors import downward only (docs/architecture.md): no
header or source of a lower floor includes one of a floor above it. A
lower floor that named an upper one (scenario/'s tune plan naming tune's
search, issue 33) makes the layers one tangle; this fails naming the file,
the line and the include."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]) / "lib" / "elbench"
# Bottom to top; a folder may include its own floor and those below it.
FLOORS = [
    {"base"},
    {"model", "qp"},
    {"control"},
    {"sim", "metrics", "stats"},
    {"scenario"},
    {"experiment", "study", "sweep", "tune", "suite"},
    {"io", "report"},
]
floor_of = {folder: k for k, floors in enumerate(FLOORS) for folder in floors}
# The one known exception, kept from growing: the studies write their own
# outputs through io/ (atomic writes, JSON summaries, progress, text cells)
# instead of handing one result table up (issue 33 moves that to the output
# floor). No other folder may include io/, and nothing below may include report/.
KNOWN = {("experiment", "io"), ("sweep", "io"), ("tune", "io"), ("suite", "io")}
include = re.compile(r'#include\s+"elbench/([a-z_]+)/')
problems = []
for path in sorted(root.rglob("*")):
    if path.suffix not in (".hpp", ".cpp") or path.parent == root:
        continue
    here = path.relative_to(root).parts[0]
    if here not in floor_of:
        problems.append(f"{path}: folder '{here}' is on no floor of this test (add it to FLOORS)")
        continue
    for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
        m = include.search(line)
        if m and m.group(1) in floor_of and floor_of[m.group(1)] > floor_of[here] and (here, m.group(1)) not in KNOWN:
            problems.append(f"{path}:{number}: {here}/ includes {m.group(1)}/, a floor above it: {line.strip()}")
for p in problems:
    print(p)
print(f"{len(problems)} upward includes" if problems else "every include points down or level")
sys.exit(1 if problems else 0)
