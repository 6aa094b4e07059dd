"""Compiles the committed generated C of the shipped reference model at install.

The library is built as an extension-module file so that it lands inside the
package; the runtime loads it with ctypes (it has no Python entry point).
Its sources are listed in the generated manifest; they compile in parallel.
"""

import json
import os
import runpy
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from types import MethodType

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).parent
FLAGS = runpy.run_path(str(HERE / "codegen" / "compile_flags.py"))
GENERATED = Path("generated") / "reference"
SOURCES = json.loads((HERE / GENERATED / "manifest.json").read_text())["sources"]


def _parallel_compile(
    self,
    sources,
    output_dir=None,
    macros=None,
    include_dirs=None,
    debug=0,
    extra_preargs=None,
    extra_postargs=None,
    depends=None,
):
    macros, objects, extra_postargs, pp_opts, build = self._setup_compile(
        output_dir, macros, include_dirs, sources, depends, extra_postargs
    )
    cc_args = self._get_cc_args(pp_opts, debug, extra_preargs)

    def compile_one(obj):
        source, extension = build[obj]
        self._compile(obj, source, extension, cc_args, extra_postargs, pp_opts)

    largest_first = sorted(objects, key=lambda obj: -os.path.getsize(build[obj][0]))
    with ThreadPoolExecutor(os.cpu_count() or 1) as pool:
        list(pool.map(compile_one, largest_first))
    return objects


class BuildSharedLibrary(build_ext):
    """build_ext for a plain C shared library: no Python init symbol, sources compiled in parallel."""

    def get_export_symbols(self, ext):
        return []

    def build_extension(self, ext):
        self.compiler.compile = MethodType(_parallel_compile, self.compiler)
        super().build_extension(ext)


setup(
    ext_modules=[
        Extension(
            "servosizer._reference_lib",
            sources=[str(GENERATED / name) for name in SOURCES],
            extra_compile_args=[f for f in FLAGS["CFLAGS"] if f != "-fPIC"],
            libraries=FLAGS["LIBRARIES"],
        )
    ],
    cmdclass={"build_ext": BuildSharedLibrary},
)
