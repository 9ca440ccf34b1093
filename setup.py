"""Builds the extension msseg._msseg with the project's CMake, target msseg_python, for the
interpreter that runs pip (pyproject.toml holds the rest of the package's description).

By default CMake configures a build tree of its own under build/python-package/ (the tool,
tests, examples and benchmarks off). MSSEG_CMAKE_BUILD_DIR names a CMake build tree to build
the target in instead, e.g. scripts/setup.sh's build/, whose module is then packaged without a
second compile. CMAKE_ARGS adds options to the configure step (e.g.
-DCMAKE_CXX_COMPILER_LAUNCHER=ccache), CMAKE_BUILD_PARALLEL_LEVEL sets the jobs.
"""
import os
import pathlib
import re
import shlex
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    """the version of project(MSSeg VERSION ...) in CMakeLists.txt: one version for both."""
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(MSSeg VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("MSSEG_CMAKE_BUILD_DIR") or self.build_temp)
        build_dir = build_dir.resolve()
        if not (build_dir / "CMakeCache.txt").exists():
            options = ["-DCMAKE_BUILD_TYPE=Release", f"-DPython3_EXECUTABLE={sys.executable}",
                       "-DMSSEG_BUILD_PYTHON=ON", "-DMSSEG_BUILD_TOOL=OFF",
                       "-DMSSEG_BUILD_TESTS=OFF", "-DMSSEG_BUILD_EXAMPLES=OFF",
                       "-DMSSEG_BUILD_BENCH=OFF", "-DBUILD_TESTING=OFF"]
            options += shlex.split(os.environ.get("CMAKE_ARGS", ""))
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), *options], check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "msseg_python",
                        "-j", jobs], check=True)
        # The module's file name ends in the interpreter's suffix, or this interpreter would
        # not load it (a build tree configured for another Python).
        built = build_dir / "python" / "msseg" / ("_msseg" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.exists():
            sys.exit(f"setup.py: {built} was not built: is {build_dir} configured for "
                     f"{sys.executable} (Python {sys.version.split()[0]})?")
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        self.copy_file(str(built), str(target))


setup(
    version=project_version(),
    ext_modules=[Extension("msseg._msseg", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own build folders apart from a CMake tree at build/
    options={"build": {"build_base": "build/python-package"}},
)
