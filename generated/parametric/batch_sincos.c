/* DO NOT EDIT: generated code.
 * Generator: servosizer_codegen (servosizer 0.1.0), SymPy 1.14.0, CasADi 3.8.2.
 * Parametric: the points, mass properties and branch signs are inputs (any geometry of this
 * architecture); the model below gave the derivation its structure, not its numbers.
 * Model: reference, hash sha256:362c2ef203c05af5ab8627853f65c954bbe5c68083d216053629bec0d16a3596
 * Regenerate with: servosizer generate --parametric [--model FILE] [--out DIR]
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SS_BLOCK 64
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__) && !defined(SS_NO_CLONES)
#define SS_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#define SS_HAS_TARGET() 1
#else
#define SS_CLONES
#define SS_HAS_TARGET() 1
#endif
#define SS_EXPORT __attribute__((visibility("default")))

#define SS_SINCOS_MAX 1.0e5
static inline void ss_sincos(double x, double* s, double* c) {
  const double n = (x * 6.36619772367581382433e-01 + 0x1.8p52) - 0x1.8p52;
  double r = x - n * 1.57079632673412561417e+00;
  r = r - n * 6.07710050630396597660e-11;
  r = r - n * 2.02226624879595063154e-21;
  const double z = r * r, w = z * z;
  const double sr = 8.33333333332248946124e-03 + z * (-1.98412698298579493134e-04 + z * 2.75573137070700676789e-06)
      + z * w * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10);
  const double sin_r = r + z * r * (-1.66666666666666324348e-01 + z * sr);
  const double cr = z * (4.16666666666666019037e-02
                         + z * (-1.38888888888741095749e-03 + z * 2.48015872894767294178e-05))
      + w * w * (-2.75573143513906633035e-07 + z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11));
  const double hz = 0.5 * z, v = 1.0 - hz;
  const double cos_r = v + (((1.0 - v) - hz) + z * cr);
  const double odd = n - 2.0 * floor(0.5 * n);                          /* quadrant n mod 2 */
  const double sin_negative = floor(0.5 * n) - 2.0 * floor(0.25 * n);   /* quadrant 2 or 3 */
  const double cos_negative = floor(0.5 * (n + 1.0)) - 2.0 * floor(0.25 * (n + 1.0));  /* 1 or 2 */
  const double s_abs = odd != 0.0 ? cos_r : sin_r;
  const double c_abs = odd != 0.0 ? sin_r : cos_r;
  *s = sin_negative != 0.0 ? -s_abs : s_abs;
  *c = cos_negative != 0.0 ? -c_abs : c_abs;
}

SS_EXPORT SS_CLONES void ss_sincos_batch(const double* restrict x, double* restrict s, double* restrict c, long n) {
  #pragma omp simd
  for (long j = 0; j < n; ++j) ss_sincos(x[j], &s[j], &c[j]);
}
