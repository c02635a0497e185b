"""pip's way in: `pip install --no-build-isolation .` from the checkout
builds the Python module with the project's CMake and installs the package
`elbench` (python/elbench) with it. No network: setuptools and pybind11 are
Debian's (python3-setuptools, pybind11-dev; scripts/setup installs them),
which is why the build is not isolated.

CMake's build folder is reused when there is one, so an installed module is
the one the tests ran: $ELBENCH_BUILD_DIR if set, else build/ when it is
configured for this checkout, else build-pip/ (configured here, Release,
without the tests). A build folder configured for another checkout (a
copied checkout carries its build/) is never used: it would build the other
checkout's sources, into it.
The module is built for the interpreter that runs pip; a build folder made
for another one is refused rather than installed where it cannot load."""
import glob
import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

root = os.path.dirname(os.path.abspath(__file__))
os.makedirs(os.path.join(root, "build-pip"), exist_ok=True)  # setup.cfg's egg_base: it must exist


def version():
    """The project's version, as CMakeLists.txt gives it (one place to change)."""
    with open(os.path.join(root, "CMakeLists.txt")) as f:
        return re.search(r"project\(elbench VERSION ([0-9.]+)", f.read()).group(1)


def cmake_build_dir():
    """The CMake build folder of this checkout: $ELBENCH_BUILD_DIR, or build/
    when it is configured for this checkout, or build-pip/. A folder
    configured for another checkout (this one a copy of it, build/ copied
    along) would build that checkout's sources, there: it is not used."""
    given = os.environ.get("ELBENCH_BUILD_DIR")
    if given:
        return own(os.path.abspath(given), required=True)
    if os.path.exists(os.path.join(root, "build", "CMakeCache.txt")) and own(os.path.join(root, "build")):
        return os.path.join(root, "build")
    return own(os.path.join(root, "build-pip"), required=True)


def own(build, required=False):
    """`build` when it is new or configured for this checkout; else None, or
    with `required`, an exit saying whose it is."""
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        return build
    source = cached(build, "CMAKE_HOME_DIRECTORY")
    if os.path.realpath(source) == os.path.realpath(root):
        return build
    if required:
        sys.exit(f"setup.py: {build} is configured for the checkout {source}, not this one ({root}): "
                 "remove it (a copied checkout carries its build folders) or set ELBENCH_BUILD_DIR to a new folder")
    return None


def cached(build, key):
    """A CMakeCache.txt entry's value ("" when absent)."""
    with open(os.path.join(build, "CMakeCache.txt")) as f:
        for line in f:
            if line.startswith(key + ":"):
                return line.split("=", 1)[1].strip()
    return ""


class CMakeBuild(build_ext):
    """Builds the one extension, _elbench, by CMake's target of that name."""

    def build_extension(self, ext):
        build = cmake_build_dir()
        if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            subprocess.run(["cmake", "-S", root, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DBUILD_TESTING=OFF",
                            "-DELBENCH_BUILD_PYTHON=ON", f"-DPYTHON_EXECUTABLE={sys.executable}"], check=True)
        if cached(build, "ELBENCH_BUILD_PYTHON") in ("OFF", "FALSE", "0"):
            sys.exit(f"setup.py: {build} is configured without the Python module (ELBENCH_BUILD_PYTHON=OFF, as the "
                     "sanitizer and fuzz builds are); set ELBENCH_BUILD_DIR to a new folder")
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", "2")  # a 2-core machine's default; set it for more
        subprocess.run(["cmake", "--build", build, "--target", "_elbench", "-j", jobs], check=True)
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        built = os.path.join(build, "python", "elbench", "_elbench" + suffix)
        if not os.path.exists(built):
            found = [os.path.basename(p) for p in glob.glob(os.path.join(build, "python", "elbench", "_elbench*"))]
            sys.exit(f"setup.py: {build} is built for {cached(build, 'PYTHON_EXECUTABLE') or 'another Python'} "
                     f"({', '.join(found) or 'no module'}), not for {sys.executable} (Python "
                     f"{sys.version.split()[0]}, _elbench{suffix}); build with -DPYTHON_EXECUTABLE="
                     f"{sys.executable} or set ELBENCH_BUILD_DIR to a new folder")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


setup(
    name="elbench",
    version=version(),
    description="Benchmarks for controllers of Euler-Lagrange systems (robot arms): the Python API",
    python_requires=">=3.9",
    install_requires=["numpy"],
    packages=["elbench"],
    package_dir={"": "python"},
    ext_modules=[Extension("elbench._elbench", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
)
