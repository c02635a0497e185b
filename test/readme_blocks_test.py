#!/usr/bin/python3
"""Runs every ```python block of the Markdown files given (the README,
docs/api.md), each in a fresh interpreter from the working directory, as a
reader would paste it: a block that raises fails the test, naming its file
and line."""
import re
import subprocess
import sys
import textwrap

blocks = []
for path in sys.argv[1:]:
    text = open(path, encoding="utf-8").read()
    blocks += [(f"{path}:{text.count(chr(10), 0, m.start()) + 1}", textwrap.dedent(m.group(1)))
               for m in re.finditer(r"^[ \t]*```python\n(.*?)^[ \t]*```", text, re.S | re.M)]
if not blocks:
    sys.exit("no python block found")
failed = 0
for line, code in blocks:
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    print(f"{'ok  ' if run.returncode == 0 else 'FAIL'} block at {line}")
    if run.returncode != 0:
        failed += 1
        print(run.stdout + run.stderr)
sys.exit(1 if failed else 0)
