/* DO NOT EDIT: generated code.
 * Generator: servosizer_codegen (servosizer 0.1.0), SymPy 1.14.0, CasADi 3.8.2.
 * Model: reference, hash sha256:362c2ef203c05af5ab8627853f65c954bbe5c68083d216053629bec0d16a3596
 * Regenerate with: servosizer generate [--model FILE] [--out DIR]
 */
/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) casadi_inverse_kinematics_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_fabs CASADI_PREFIX(fabs)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_fabs(casadi_real x) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>0 ? x : -x;
#else
  return fabs(x);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void casadi_inverse_kinematics_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int casadi_inverse_kinematics_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int casadi_inverse_kinematics_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {12, 1, 1};

/* inverse_kinematics:(pose[12])->(out[12]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22;
  a00=-2.0000000000000001e-01;
  a01=1.;
  a02=5.0000000000000000e-01;
  a03=arg[0]? arg[0][0] : 0;
  a04=1.4999999999999999e-01;
  a05=arg[0]? arg[0][3] : 0;
  a06=(a04*a05);
  a03=(a03-a06);
  a06=casadi_sq(a03);
  a06=(a02*a06);
  a07=arg[0]? arg[0][1] : 0;
  a08=arg[0]? arg[0][6] : 0;
  a09=(a04*a08);
  a07=(a07-a09);
  a09=casadi_sq(a07);
  a02=(a02*a09);
  a06=(a06+a02);
  a02=-1.0125000000000001e-01;
  a06=(a06+a02);
  a02=-5.0000000000000000e-01;
  a09=9.0000000000000002e-01;
  a10=1.1111111111111112e+00;
  a11=arg[0]? arg[0][2] : 0;
  a12=arg[0]? arg[0][9] : 0;
  a04=(a04*a12);
  a11=(a11-a04);
  a04=-1.0500000000000000e+00;
  a11=(a11+a04);
  a10=(a10*a11);
  a04=casadi_sq(a10);
  a04=(a01-a04);
  a13=sqrt(a04);
  a09=(a09*a13);
  a14=casadi_sq(a09);
  a02=(a02*a14);
  a06=(a06+a02);
  a02=4.0500000000000003e-01;
  a02=(a02*a13);
  a14=casadi_fabs(a02);
  a06=(a06/a14);
  a15=casadi_sq(a06);
  a15=(a01-a15);
  a16=sqrt(a15);
  a16=(a16*a02);
  a16=(a16/a14);
  a17=(a16*a09);
  a18=(a17*a03);
  a19=4.5000000000000001e-01;
  a06=(a06*a02);
  a06=(a06/a14);
  a09=(a09*a06);
  a09=(a19+a09);
  a14=(a09*a07);
  a18=(a18+a14);
  a14=casadi_sq(a17);
  a02=casadi_sq(a09);
  a14=(a14+a02);
  a18=(a18/a14);
  a02=(a00*a18);
  a02=casadi_sq(a02);
  a20=6.5000000000000002e-01;
  a17=(a17*a07);
  a09=(a09*a03);
  a17=(a17-a09);
  a17=(a17/a14);
  a00=(a00*a17);
  a20=(a20+a00);
  a20=casadi_sq(a20);
  a02=(a02+a20);
  a02=sqrt(a02);
  if (res[0]!=0) res[0][0]=a02;
  a02=3.4999999999999998e-01;
  a20=(a13*a16);
  a00=(a02*a20);
  a14=-8.0000000000000002e-02;
  a09=(a16*a10);
  a03=(a14*a09);
  a00=(a00-a03);
  a03=-3.4999999999999998e-01;
  a00=(a00+a03);
  a00=casadi_sq(a00);
  a03=(a13*a06);
  a02=(a02*a03);
  a19=(a19+a02);
  a02=(a10*a06);
  a07=(a14*a02);
  a19=(a19-a07);
  a07=-2.3000000000000001e-01;
  a07=(a19+a07);
  a07=casadi_sq(a07);
  a07=(a00+a07);
  a21=1.0500000000000000e+00;
  a22=3.8888888888888890e-01;
  a22=(a22*a11);
  a21=(a21+a22);
  a14=(a14*a13);
  a21=(a21+a14);
  a14=-2.9999999999999999e-01;
  a21=(a21+a14);
  a21=casadi_sq(a21);
  a07=(a07+a21);
  a07=sqrt(a07);
  if (res[0]!=0) res[0][1]=a07;
  a07=-6.7000000000000004e-01;
  a19=(a19+a07);
  a19=casadi_sq(a19);
  a00=(a00+a19);
  a00=(a00+a21);
  a00=sqrt(a00);
  if (res[0]!=0) res[0][2]=a00;
  a00=(a16*a18);
  a21=(a06*a17);
  a00=(a00-a21);
  a00=(a00*a08);
  a21=(a06*a18);
  a19=(a16*a17);
  a21=(a21+a19);
  a21=(a21*a05);
  a00=(a00-a21);
  a21=(a02*a17);
  a19=(a09*a18);
  a21=(a21-a19);
  a21=(a21*a05);
  a09=(a09*a17);
  a02=(a02*a18);
  a09=(a09+a02);
  a09=(a09*a08);
  a21=(a21-a09);
  a09=(a13*a12);
  a21=(a21+a09);
  a09=(-a21);
  a09=atan2(a00,a09);
  if (res[0]!=0) res[0][3]=a09;
  a00=casadi_sq(a00);
  a21=casadi_sq(a21);
  a00=(a00+a21);
  a00=sqrt(a00);
  a21=(a20*a18);
  a09=(a03*a17);
  a21=(a21-a09);
  a05=(a21*a05);
  a20=(a20*a17);
  a03=(a03*a18);
  a20=(a20+a03);
  a08=(a20*a08);
  a05=(a05+a08);
  a12=(a12*a10);
  a05=(a05+a12);
  a00=atan2(a00,a05);
  if (res[0]!=0) res[0][4]=a00;
  a00=arg[0]? arg[0][4] : 0;
  a00=(a21*a00);
  a12=arg[0]? arg[0][7] : 0;
  a12=(a20*a12);
  a00=(a00+a12);
  a12=arg[0]? arg[0][10] : 0;
  a12=(a12*a10);
  a00=(a00+a12);
  a12=arg[0]? arg[0][5] : 0;
  a21=(a21*a12);
  a12=arg[0]? arg[0][8] : 0;
  a20=(a20*a12);
  a21=(a21+a20);
  a20=arg[0]? arg[0][11] : 0;
  a20=(a20*a10);
  a21=(a21+a20);
  a00=atan2(a00,a21);
  if (res[0]!=0) res[0][5]=a00;
  a17=atan2(a17,a18);
  if (res[0]!=0) res[0][6]=a17;
  a06=atan2(a06,a16);
  if (res[0]!=0) res[0][7]=a06;
  a10=atan2(a10,a13);
  if (res[0]!=0) res[0][8]=a10;
  if (res[0]!=0) res[0][9]=a04;
  if (res[0]!=0) res[0][10]=a15;
  a05=casadi_fabs(a05);
  a15=(a01-a05);
  a15=(1./a15);
  a15=sqrt(a15);
  a01=(a01+a05);
  a01=sqrt(a01);
  a15=(a15*a01);
  if (res[0]!=0) res[0][11]=a15;
  return 0;
}

CASADI_SYMBOL_EXPORT int inverse_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int inverse_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void inverse_kinematics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void inverse_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void inverse_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int inverse_kinematics_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int inverse_kinematics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real inverse_kinematics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* inverse_kinematics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "pose";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* inverse_kinematics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* inverse_kinematics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* inverse_kinematics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int inverse_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int inverse_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


