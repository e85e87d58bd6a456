"""pip's build of capkit (pyproject.toml): setuptools with a CMake step. CMakeBuild configures and
builds the project (its libraries, the Python module capkit._core and the command line, no tests),
installs it into a staging prefix laid out as the package (capkit/_core*.so, capkit/lib/*.so,
capkit/bin/capkit, capkit/share/capkit/ the bundled data; RPATHs relative) and copies that into the
wheel's capkit/. The `capkit` command is capkit._command, which runs capkit/bin/capkit.
CMAKE_BUILD_PARALLEL_LEVEL sets the build's jobs (default: the processors)."""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(capkit VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        cmake = os.environ.get("CMAKE", "cmake")
        temp = Path(self.build_temp).resolve()
        build, stage = temp / "cmake", temp / "stage"
        package = Path(self.get_ext_fullpath(ext.name)).resolve().parent
        subprocess.run([cmake, "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                        "-DCAPKIT_BUILD_TESTS=OFF", "-DCAPKIT_BUILD_BENCHMARKS=OFF",
                        "-DCAPKIT_PYTHON=" + sys.executable, "-DCMAKE_INSTALL_PREFIX=" + str(stage),
                        "-DCAPKIT_PYTHON_INSTALL_DIR=pkg", "-DCMAKE_INSTALL_LIBDIR=pkg/capkit/lib",
                        "-DCMAKE_INSTALL_BINDIR=pkg/capkit/bin", "-DCMAKE_INSTALL_DATADIR=pkg/capkit/share"],
                       check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run([cmake, "--build", str(build), "--parallel", jobs], check=True)
        shutil.rmtree(stage, ignore_errors=True)
        subprocess.run([cmake, "--install", str(build)], check=True, stdout=subprocess.DEVNULL)
        # The package without what only C++ consumers need (the headers, the CMake package files).
        shutil.copytree(stage / "pkg" / "capkit", package, dirs_exist_ok=True,
                        ignore=lambda folder, names: [n for n in names if n == "cmake"])


setup(version=version(), ext_modules=[Extension("capkit._core", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": "build-python"}})
