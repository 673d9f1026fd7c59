"""Builds the charcoal Python module with this tree's CMake (python/CMakeLists.txt) for the interpreter
pip runs, and packages python/charcoal beside it. See pyproject.toml and docs/python.md."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(charcoal VERSION ([0-9.]+)", text).group(1)


class CMakeBuild(build_ext):
    """The one extension, _charcoal, is CMake's target charcoal_python: configured without the tests,
    benchmarks and viewer, for sys.executable, then copied where setuptools packs it."""

    def build_extension(self, extension):
        build = Path(self.build_temp).resolve() / "cmake"
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                     "-DCHARCOAL_BUILD_TESTS=OFF", "-DCHARCOAL_BUILD_BENCHMARKS=OFF",
                     "-DCHARCOAL_BUILD_VIEWER=OFF", "-DCHARCOAL_INSTALL=OFF", "-DCHARCOAL_BUILD_PYTHON=ON",
                     f"-DCHARCOAL_PYTHON={sys.executable}"]
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "charcoal_python"], check=True)
        built = next((build / "python" / "charcoal").glob("_charcoal*.so"))
        target = Path(self.get_ext_fullpath(extension.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


setup(
    version=project_version(),
    packages=["charcoal"],
    package_dir={"charcoal": "python/charcoal"},
    ext_modules=[Extension("charcoal._charcoal", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # Not build/: that is the tree's own CMake build (scripts/build.sh), which pip's must not touch.
    options={"build": {"build_base": "build-pip"}},
    zip_safe=False,
)
