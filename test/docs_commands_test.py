#!/usr/bin/python3
"""Every command the README and docs/ show is run by CI:
- an elbench command (in a ```sh block or an inline `elbench ...` span)
  runs here as written, under ELBENCH_DRY_RUN=1, from a copy of the
  checkout's layout: its options, its scenario with the overrides, and
  the places it would write are checked (exit 0), and nothing is run;
- a project script (scripts/X) exists, is executable and is named by a
  test or by .ci/run, which run it; a script that regenerates a document
  (fairness, realism, ...) takes minutes to hours, so it runs here under
  ELBENCH_DRY_RUN=1 too: every elbench command it gives is checked;
- a command that needs what another documented command builds
  (build-example/) is named with the test that builds and runs it.
Forms with placeholders (FILE, DIR, KEY, ...) and bare command names in
prose are references, not commands: they are counted, not run."""
import os
import re
import shlex
import shutil
import subprocess
import tempfile

from pycheck import build, check, finish, source

ELBENCH = ("elbench", "scripts/elbench", "build/apps/elbench/elbench")
# Commands run on what another documented command builds, and the test that builds and runs them.
BUILT_ELSEWHERE = {"build-example/": ("test/data/check_install.cmake", "my-elbench"),
                   "/tmp/elbench/": ("test/data/check_install.cmake", "cmake --install"),
                   "/tmp/elbench-venv/": ("test/pip_install_test.py", "--no-build-isolation")}
TOOLS = {"cmake", "/usr/bin/python3", "python3", "sbatch", "git", "cd", "sudo", "apt-get", "pip"}
PLACEHOLDER = re.compile(r"(^|[=,/])[A-Z][A-Z0-9_]*(\.[a-z]+)?($|[=,])|\.\.\.|…|\[|\]")


def documents():
    yield os.path.join(source, "README.md")
    for name in sorted(os.listdir(os.path.join(source, "docs"))):
        if name.endswith(".md"):
            yield os.path.join(source, "docs", name)


def commands(path):
    """(line, command text) of each sh block line and each inline command span."""
    text = open(path, encoding="utf-8").read()
    for m in re.finditer(r"^[ \t]*```(?:sh|bash)\n(.*?)^[ \t]*```", text, re.S | re.M):
        first = text.count("\n", 0, m.start()) + 2
        for k, line in enumerate(m.group(1).replace("\\\n", " ").splitlines()):
            line = re.sub(r"(^|\s)#.*", "", line).strip()
            if line:
                yield first + k, line
    for m in re.finditer(r"`([^`\n]+)`", text):
        span = m.group(1).strip()
        if span.split(" ")[0] in ELBENCH or span.startswith("scripts/"):
            yield text.count("\n", 0, m.start()) + 1, span


# What CI runs: the tests, their data scripts, .ci/run and the scripts/test* steps.
ci_text = ""
for folder in (os.path.join(source, d) for d in ("test", os.path.join("test", "data"), ".ci", "scripts")):
    for name in os.listdir(folder):
        p = os.path.join(folder, name)
        if os.path.isfile(p) and (folder.endswith(".ci") or name.startswith("test") or name.endswith(
                (".py", ".cmake", ".txt"))) and name != os.path.basename(__file__):
            ci_text += open(p, encoding="utf-8", errors="replace").read()

def git_status():
    """The checkout as git sees it (None outside a git checkout): a dry run must leave it as it was."""
    if not os.path.isdir(os.path.join(source, ".git")):
        return None
    return subprocess.run(["git", "-C", source, "status", "--porcelain", "--untracked-files=all"],
                          capture_output=True, text=True).stdout


checkout_before = git_status()
# Code only: a script named in a comment or a message is mentioned, not run
# (the shell, CMake and Python files here all comment with '#').
ci_lines = [ln.split("#", 1)[0] for ln in ci_text.splitlines() if "FATAL_ERROR" not in ln and "message(" not in ln]

# A sandbox with the checkout's layout: what a command writes lands here, not in the checkout.
sandbox = tempfile.mkdtemp(prefix="docs-commands-")
for name in os.listdir(source):
    if name not in ("build", "out") and not name.startswith("."):
        os.symlink(os.path.join(source, name), os.path.join(sandbox, name))
os.symlink(build, os.path.join(sandbox, "build"))  # the scripts' elbench: this build's
env = dict(os.environ, ELBENCH_DRY_RUN="1", ELBENCH_PROGRESS="0")
elbench = os.path.join(build, "apps", "elbench", "elbench")
counts = {"ran": 0, "script": 0, "dry script": 0, "elsewhere": 0, "reference": 0, "tool": 0}
dry_scripts = {}
for doc in documents():
    where_doc = os.path.relpath(doc, source)
    for line, command in commands(doc):
        for piece in re.split(r"\s*(?:&&|\|\||;|\|)\s*", command):
            try:
                words = shlex.split(piece)
            except ValueError:
                words = piece.split()
            if not words:
                continue
            where = f"{where_doc}:{line}: {piece}"
            program = words[0]
            elsewhere = [k for k in BUILT_ELSEWHERE if any(k in w for w in words)]
            if elsewhere:
                test_file, token = BUILT_ELSEWHERE[elsewhere[0]]
                check(token in open(os.path.join(source, test_file), encoding="utf-8").read(),
                      f"{where}  (run by {test_file})")
                counts["elsewhere"] += 1
            elif program in ELBENCH:
                if (len(words) < 3 and words[1:] != ["gains"]) or any(PLACEHOLDER.search(w) for w in words[1:]):
                    counts["reference"] += 1
                    continue
                run = subprocess.run([elbench] + words[1:], cwd=sandbox, env=env, capture_output=True, text=True,
                                     timeout=120)
                check(run.returncode == 0, where + ("" if run.returncode == 0 else
                                                    f"\n      exit {run.returncode}: {run.stderr.strip()[-600:]}"))
                counts["ran"] += 1
            elif program.startswith("scripts/"):
                script = os.path.join(source, program)
                # Named as CI runs it: scripts/NAME, or "NAME" beside "scripts" on a line (os.path.join).
                name = os.path.basename(program)
                named = any(program in ln or (f'"{name}"' in ln and '"scripts"' in ln)
                            for ln in ci_lines)
                if not os.path.isfile(script) or "DRY_RUN" not in open(script, encoding="utf-8").read():
                    check(os.access(script, os.X_OK) and named,
                          f"{where}  (the script exists and is run by a test or .ci/run: {named})")
                    counts["script"] += 1
                elif program not in dry_scripts:
                    run = subprocess.run([os.path.join(sandbox, program)] + words[1:], cwd=sandbox, env=env,
                                         capture_output=True, text=True, timeout=300)
                    dry_scripts[program] = run
                    check(run.returncode == 0, f"{where}  (dry run)" + ("" if run.returncode == 0 else
                          f"\n      exit {run.returncode}: {run.stderr.strip()[-900:]}"))
                    counts["dry script"] += 1
            elif program in TOOLS or program.startswith(("-", "'")):
                counts["tool"] += 1
            else:
                check(False, f"{where}: an unknown program {program!r} (run it in a test, or list it here)")
left = [n for n in os.listdir(sandbox) if not os.path.islink(os.path.join(sandbox, n))]
shutil.rmtree(sandbox)
check(not left, f"a dry run writes nothing beside the checkout (the sandbox gained {left or 'nothing'})")
check(git_status() == checkout_before, "a dry run leaves the checkout as git saw it (docs/, configs/, test/ ...)")
print(f"     {counts['ran']} elbench commands run (dry), {counts['script']} scripts named by CI, "
      f"{counts['dry script']} regenerating scripts run (dry), "
      f"{counts['elsewhere']} run by the tests that build what they need, {counts['reference']} references, "
      f"{counts['tool']} system tools")
check(counts["ran"] >= 20, f"the documents' commands were found ({counts['ran']} run)")
finish()
