"""Compiling generated C into a shared library: the flags and the parallel build.

The one C build pipeline, used by ``servosizer generate`` and by the package build (setup.py
runs this file by path before anything is installed, so it imports the standard library only).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

#: -fno-math-errno lets sqrt vectorise; -fno-trapping-math lets gcc turn the selects (sign,
#: if-else) into blends on AVX2 as well as AVX-512 (it changes no value: no FP exception is
#: ever enabled); -ffp-contract=fast fuses a*b+c into one FMA where the clone has FMA (a
#: result then differs from the scalar path by a few ulps, within the 1e-12 the tests hold);
#: -fopenmp-simd honours `#pragma omp simd` without an OpenMP runtime. No -ffast-math: no
#: reassociation, NaN and infinities keep their IEEE meaning.
CFLAGS = [
    "-fPIC",
    "-fno-math-errno",
    "-fno-trapping-math",
    "-ffp-contract=fast",
    "-fopenmp-simd",
    "-fvisibility=hidden",
    "-std=c11",
]
#: The optimisation level: -O3, the shipped build's. ``SERVOSIZER_OPTIMIZATION`` may lower it for
#: builds whose speed does not matter (the test suite's user models: their numbers agree to 1e-12).
OPTIMIZATION_LEVELS = ("-O0", "-O1", "-O2", "-O3")


def optimization_flag() -> str:
    """The -O flag of this build (``SERVOSIZER_OPTIMIZATION``, default -O3)."""
    level = os.environ.get("SERVOSIZER_OPTIMIZATION", "-O3")
    if level not in OPTIMIZATION_LEVELS:
        raise RuntimeError(f"SERVOSIZER_OPTIMIZATION must be one of {', '.join(OPTIMIZATION_LEVELS)}, got {level!r}")
    return level


#: libmvec supplies the vector sin, cos, atan2 that the kernels call.
LIBRARIES = ["mvec", "m"]
#: The C files of a generated model are listed under "sources" in its manifest.json.


def compile_shared_library(
    sources: list[Path], target: Path, compiler: str | None = None, jobs: int | None = None
) -> Path:
    """Compile ``sources`` (one object each, in parallel, the largest first) and link ``target`` atomically."""
    compiler = compiler or os.environ.get("CC", "cc")
    if shutil.which(compiler) is None:
        raise RuntimeError(f"no C compiler '{compiler}' found: install gcc or set CC")
    optimization = optimization_flag()
    target.parent.mkdir(parents=True, exist_ok=True)
    build_dir = Path(tempfile.mkdtemp(prefix=".build-", dir=target.parent))
    try:

        def compile_one(source: Path) -> Path:
            obj = build_dir / (source.stem + ".o")
            command = [compiler, optimization, *CFLAGS, "-c", str(source), "-o", str(obj)]
            result = subprocess.run(command, capture_output=True, text=True)
            if result.returncode != 0:
                raise RuntimeError(f"compiling {source} failed:\n{result.stderr[-4000:]}")
            return obj

        order = sorted(sources, key=lambda path: -path.stat().st_size)
        with ThreadPoolExecutor(jobs or os.cpu_count() or 1) as pool:
            objects = list(pool.map(compile_one, order))
        temporary = build_dir / target.name
        command = [compiler, "-shared", "-o", str(temporary), *map(str, objects), *(f"-l{lib}" for lib in LIBRARIES)]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError(f"linking {target} failed:\n{result.stderr[-4000:]}")
        os.replace(temporary, target)
    finally:
        shutil.rmtree(build_dir, ignore_errors=True)
    return target
