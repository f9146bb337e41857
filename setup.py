"""`pip install .`: setuptools builds the `safegym` package's compiled module with the project's CMake build.

The CMake build goes to $SAFEGYM_BUILD_DIR if it is set (an existing build tree is reused and brought up to date:
the tests install from theirs), else to build-pip/ in the source tree. Only the module's target is built; the
package gets the module and the project libraries it loads (libsafegym, libsafegym_render), which it finds
beside it ($ORIGIN in its RUNPATH). System libraries (MuJoCo, OSMesa, FFmpeg, ...) are Debian's, installed by
scripts/setup.sh.
"""
import glob
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

SOURCE_DIR = pathlib.Path(__file__).resolve().parent
# The project libraries the module links, by the folder of the build tree that holds each.
PROJECT_LIBRARIES = {"libsafegym.so.0": "environments", "libsafegym_render.so.0": "render"}


class CMakeBuild(build_ext):
    def build_extension(self, extension):
        build_dir = pathlib.Path(os.environ.get("SAFEGYM_BUILD_DIR", SOURCE_DIR / "build-pip")).resolve()
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(SOURCE_DIR), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                            f"-DPython_EXECUTABLE={sys.executable}", "-DSAFEGYM_BUILD_TESTS=OFF",
                            "-DSAFEGYM_BUILD_BENCH=OFF"], check=True)
        jobs = str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "safegym_python", "-j", jobs], check=True)

        package_dir = pathlib.Path(self.get_ext_fullpath(extension.name)).parent
        package_dir.mkdir(parents=True, exist_ok=True)
        modules = glob.glob(str(build_dir / "python" / "safegym" / "_safegym*.so"))
        if len(modules) != 1:
            raise RuntimeError(f"expected one compiled module in {build_dir}/python/safegym, found {modules}")
        shutil.copyfile(modules[0], self.get_ext_fullpath(extension.name))
        for library, folder in PROJECT_LIBRARIES.items():
            shutil.copyfile(build_dir / folder / library, package_dir / library)  # the file, not the symlink


setup(ext_modules=[Extension("safegym._safegym", sources=[])], cmdclass={"build_ext": CMakeBuild})
