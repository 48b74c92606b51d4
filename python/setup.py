"""Builds the compiled part with the project's CMake build and packages it with fdyn/*.py.

The extension comes from CMake (target fdyn_python, in FDYN_BUILD_DIR, default ../build; the
build is configured there if needed), so `pip install ./python` ships exactly the module that
`PYTHONPATH=build/python` imports. No network: use `pip install --no-build-isolation ./python`.
"""
import glob
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("FDYN_BUILD_DIR", ROOT / "build")).resolve()
        if not (build / "CMakeCache.txt").exists():
            subprocess.check_call(["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                                   f"-DPython3_EXECUTABLE={sys.executable}"])
        jobs = str(os.cpu_count() or 2)
        subprocess.check_call(["cmake", "--build", str(build), "--target", "fdyn_python", "-j", jobs])
        built = glob.glob(str(build / "python" / "fdyn" / "_fdyn*.so"))
        if not built:
            raise RuntimeError(f"no _fdyn*.so in {build / 'python' / 'fdyn'} (is python3-dev / pybind11-dev installed?)")
        dst = pathlib.Path(self.get_ext_fullpath(ext.name))
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], dst)


setup(ext_modules=[Extension("fdyn._fdyn", sources=[])], cmdclass={"build_ext": CMakeBuild})
