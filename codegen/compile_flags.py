"""Compiler flags for the generated C, shared by `servosizer generate` and the package build.

This file imports nothing, so that setup.py can read it before anything is installed.
"""

#: -fno-math-errno lets sqrt vectorise; -fno-trapping-math lets gcc turn the selects (sign,
#: if-else) into blends on AVX2 as well as AVX-512 (it changes no value: no FP exception is
#: ever enabled); -ffp-contract=fast fuses a*b+c into one FMA where the clone has FMA (a
#: result then differs from the scalar path by a few ulps, within the 1e-12 the tests hold);
#: -fopenmp-simd honours `#pragma omp simd` without an OpenMP runtime. No -ffast-math: no
#: reassociation, NaN and infinities keep their IEEE meaning.
CFLAGS = [
    "-O3",
    "-fPIC",
    "-fno-math-errno",
    "-fno-trapping-math",
    "-ffp-contract=fast",
    "-fopenmp-simd",
    "-fvisibility=hidden",
    "-std=c11",
]
#: libmvec supplies the vector sin, cos, atan2 that the kernels call.
LIBRARIES = ["mvec", "m"]
#: The C files of a generated model are listed under "sources" in its manifest.json.
