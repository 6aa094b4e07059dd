"""Compiles the committed generated C of the shipped reference model at install.

The library is built as an extension-module file so that it lands inside the
package; the runtime loads it with ctypes (it has no Python entry point).
"""

import runpy
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).parent
FLAGS = runpy.run_path(str(HERE / "codegen" / "compile_flags.py"))
GENERATED = Path("generated") / "reference"


class BuildSharedLibrary(build_ext):
    """build_ext for a plain C shared library: no Python init symbol is exported."""

    def get_export_symbols(self, ext):
        return []


setup(
    ext_modules=[
        Extension(
            "servosizer._reference_lib",
            sources=[str(GENERATED / name) for name in FLAGS["SOURCES"]],
            extra_compile_args=[f for f in FLAGS["CFLAGS"] if f != "-fPIC"],
            libraries=FLAGS["LIBRARIES"],
        )
    ],
    cmdclass={"build_ext": BuildSharedLibrary},
)
