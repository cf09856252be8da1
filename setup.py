"""Builds the `hawser` extension module with the project's CMake build (target hawser_python)
and installs the shared object it makes. CMake and the Debian packages of the README are needed;
nothing is downloaded."""

import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE_DIR = pathlib.Path(__file__).resolve().parent


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    """Configures a build of the library and the module only (no tests, no benchmarks) for the
    interpreter that runs pip, builds it and copies the module where setuptools expects it."""

    def build_extension(self, ext):
        build_dir = pathlib.Path(self.build_temp).resolve() / "cmake"
        configure = [
            "cmake", "-S", str(SOURCE_DIR), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DHAWSER_PYTHON=ON",
            "-DHAWSER_BUILD_TESTS=OFF",
            "-DHAWSER_BUILD_BENCH=OFF",
            f"-DPython3_EXECUTABLE={sys.executable}",
        ]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(configure, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "hawser_python",
                        "-j", jobs], check=True)
        built = next((build_dir / "python").glob("hawser*.so"))
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(ext_modules=[CMakeExtension("hawser")], cmdclass={"build_ext": CMakeBuild})
