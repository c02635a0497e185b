#!/usr/bin/python3
"""pip installs the module from the checkout as the docs say, with no
network: a new virtual environment (Debian's python3-venv, with the system's
numpy), `pip install --no-build-isolation --no-index .` reusing the tests'
CMake build, then `import elbench` from outside the checkout finds the
installed package, at the project's version, and runs a scenario. The
checkout gains no file git would see."""
import os
import re
import subprocess
import sys
import tempfile

from pycheck import build, check, finish, source


def git_status():
    if not os.path.isdir(os.path.join(source, ".git")):
        return None  # a source archive: nothing to compare
    return subprocess.run(["git", "-C", source, "status", "--porcelain"], capture_output=True, text=True).stdout


before = git_status()
with tempfile.TemporaryDirectory() as work:
    venv = os.path.join(work, "venv")
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", venv], check=True)
    python = os.path.join(venv, "bin", "python")
    env = dict(os.environ, ELBENCH_BUILD_DIR=build, PYTHONPATH="", PIP_FIND_LINKS="")  # no wheel folder either
    # The documented command (docs/api.md), quiet; numpy, its one dependency, is the system's.
    pip = subprocess.run([python, "-m", "pip", "install", "--no-build-isolation", "--no-index", "--quiet", source],
                         env=env, capture_output=True, text=True)
    check(pip.returncode == 0, "pip install --no-build-isolation from the checkout succeeds" +
          ("" if pip.returncode == 0 else ":\n" + pip.stdout[-3000:] + pip.stderr[-3000:]))
    with open(os.path.join(source, "CMakeLists.txt")) as f:
        version = re.search(r"project\(elbench VERSION ([0-9.]+)", f.read()).group(1)
    script = (
        "import elbench, json\n"
        f"s = elbench.load({os.path.join(source, 'configs', 'pick_place.yaml')!r},"
        " {'simulation.duration': 1, 'metrics.window': [0, 1]})\n"
        "c = elbench.run(s, controllers=['proposed'])['controllers'][0]\n"
        "print(json.dumps({'file': elbench.__file__, 'version': elbench.version, 'status': c['status']}))\n")
    used = subprocess.run([python, "-c", script], env=env, cwd=work, capture_output=True, text=True)
    check(used.returncode == 0, "the installed module imports and runs" + ("" if used.returncode == 0 else ": " + used.stderr))
    if used.returncode == 0:
        import json
        got = json.loads(used.stdout.strip().splitlines()[-1])
        check(got["file"].startswith(os.path.join(venv, "lib")), f"import elbench finds the installed package ({got['file']})")
        check(got["version"] == version and got["status"] == "ok",
              f"at the project's version {version} (got {got['version']}), and a run is {got['status']}")
    shown = subprocess.run([python, "-m", "pip", "show", "elbench"], env=env, capture_output=True, text=True).stdout
    check(f"Version: {version}" in shown, "pip knows the package and its version")
check(git_status() == before, "the checkout gains no file git would see (setuptools writes under build-pip/)")
finish()
