"""Compiler flags for the generated C, shared by `servosizer generate` and the package build.

This file imports nothing, so that setup.py can read it before anything is installed.
"""

#: -fno-math-errno lets sqrt vectorise; -fopenmp-simd honours `#pragma omp simd`
#: without an OpenMP runtime. No -ffast-math: results stay IEEE and equal the scalar path.
CFLAGS = [
    "-O3",
    "-fPIC",
    "-fno-math-errno",
    "-fopenmp-simd",
    "-fvisibility=hidden",
    "-std=c11",
]
#: libmvec supplies the vector sin, cos, atan2 that the kernels call.
LIBRARIES = ["mvec", "m"]
#: The C files of a generated model are listed under "sources" in its manifest.json.
