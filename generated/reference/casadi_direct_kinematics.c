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
  #define CASADI_PREFIX(ID) casadi_direct_kinematics_ ## ID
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
#define casadi_fmax CASADI_PREFIX(fmax)
#define casadi_fmin CASADI_PREFIX(fmin)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_s1 CASADI_PREFIX(s1)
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

casadi_real casadi_fmax(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x>y ? x : y;
#else
  return fmax(x, y);
#endif
}

casadi_real casadi_fmin(casadi_real x, casadi_real y) {
/* Pre-c99 compatibility */
#if __STDC_VERSION__ < 199901L
  return x<y ? x : y;
#else
  return fmin(x, y);
#endif
}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void casadi_direct_kinematics_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int casadi_direct_kinematics_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int casadi_direct_kinematics_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {24, 1, 1};

/* direct_kinematics:(q[6])->(out[24]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41;
  a00=7.6923076923076916e+00;
  a01=2.9375000000000001e-01;
  a02=-5.0000000000000000e-01;
  a03=arg[0]? arg[0][0] : 0;
  a04=casadi_sq(a03);
  a04=(a02*a04);
  a01=(a01+a04);
  a04=-6.2500000000000000e-02;
  a01=(a01+a04);
  a00=(a00*a01);
  a04=1.;
  a05=casadi_sq(a00);
  a05=(a04-a05);
  a06=sqrt(a05);
  a07=atan2(a00,a06);
  if (res[0]!=0) res[0][0]=a07;
  a07=9.7485850657186734e-01;
  a08=-2.2282480150214112e-01;
  a09=2.9999999999999999e-01;
  a10=5.4744525547445255e-01;
  a11=arg[0]? arg[0][1] : 0;
  a12=casadi_sq(a11);
  a13=1.2249999999999998e-01;
  a13=(a12+a13);
  a14=4.8399999999999999e-02;
  a13=(a13+a14);
  a14=5.6250000000000000e-01;
  a13=(a13+a14);
  a14=-1.2249999999999998e-01;
  a13=(a13+a14);
  a14=-6.4000000000000003e-03;
  a13=(a13+a14);
  a14=4.9999999999999994e-01;
  a15=1.9360000000000005e-01;
  a15=(a12+a15);
  a16=arg[0]? arg[0][2] : 0;
  a17=casadi_sq(a16);
  a15=(a15-a17);
  a14=(a14*a15);
  a13=(a13-a14);
  a10=(a10*a13);
  a09=(a09+a10);
  a10=-4.2288546533112387e-01;
  a14=1.1363636363636362e+00;
  a14=(a14*a15);
  a15=casadi_sq(a14);
  a15=(a12-a15);
  a17=6.0412209333017697e-01;
  a17=(a17*a13);
  a17=casadi_sq(a17);
  a15=(a15-a17);
  a17=sqrt(a15);
  a10=(a10*a17);
  a09=(a09-a10);
  a10=-1.0500000000000000e+00;
  a10=(a09+a10);
  a18=(a08*a10);
  a19=3.4999999999999998e-01;
  a20=2.7853100187767641e+00;
  a21=(a20*a10);
  a21=casadi_sq(a21);
  a21=(a04-a21);
  a22=sqrt(a21);
  a23=(a19*a22);
  a18=(a18+a23);
  a23=(a07*a18);
  a07=(a07*a10);
  a24=-8.0000000000000002e-02;
  a24=(a24*a22);
  a07=(a07-a24);
  a08=(a08*a07);
  a23=(a23-a08);
  a08=2.3000000000000001e-01;
  a08=(a08+a14);
  a24=-4.5000000000000001e-01;
  a24=(a08+a24);
  a22=(a23*a24);
  a25=casadi_sq(a23);
  a22=(a22/a25);
  a26=-2.5547445255474449e-01;
  a26=(a26*a13);
  a19=(a19+a26);
  a26=9.0618313999526545e-01;
  a26=(a26*a17);
  a19=(a19+a26);
  a23=(a23*a19);
  a23=(a23/a25);
  a25=atan2(a22,a23);
  if (res[0]!=0) res[0][1]=a25;
  a25=(a20*a07);
  a20=(a20*a18);
  a18=atan2(a25,a20);
  if (res[0]!=0) res[0][2]=a18;
  a18=-3.4999999999999998e-01;
  a18=(a19+a18);
  a26=casadi_sq(a18);
  a17=-2.9999999999999999e-01;
  a09=(a09+a17);
  a17=casadi_sq(a09);
  a26=(a26+a17);
  a26=sqrt(a26);
  a17=(a18/a26);
  a26=(a09/a26);
  a13=atan2(a17,a26);
  if (res[0]!=0) res[0][3]=a13;
  a13=-1.5384615384615383e+00;
  a13=(a13*a01);
  a27=6.5000000000000002e-01;
  a27=(a13+a27);
  a28=(a27/a03);
  a29=-2.0000000000000001e-01;
  a29=(a29*a06);
  a30=(a29/a03);
  a28=atan2(a28,a30);
  if (res[0]!=0) res[0][4]=a28;
  a14=(a14/a11);
  a14=(-a14);
  a26=(a26*a09);
  a17=(a17*a18);
  a26=(a26+a17);
  a17=(a26/a11);
  a14=atan2(a14,a17);
  if (res[0]!=0) res[0][5]=a14;
  a14=6.7000000000000004e-01;
  a14=(a14-a08);
  a14=(a14/a16);
  a26=(a26/a16);
  a14=atan2(a14,a26);
  if (res[0]!=0) res[0][6]=a14;
  a14=9.0000000000000002e-01;
  a26=(a23*a06);
  a17=(a00*a22);
  a17=(a26-a17);
  a28=(a17*a20);
  a30=(a14*a28);
  a31=3.4615384615384612e+00;
  a31=(a31*a01);
  a30=(a30-a31);
  a31=1.4999999999999999e-01;
  a01=arg[0]? arg[0][4] : 0;
  a32=cos(a01);
  a33=(a28*a32);
  a34=(a00*a23);
  a35=(a06*a22);
  a34=(a34+a35);
  a36=arg[0]? arg[0][3] : 0;
  a37=sin(a36);
  a38=(a34*a37);
  a17=(a17*a25);
  a36=cos(a36);
  a39=(a17*a36);
  a38=(a38-a39);
  a01=sin(a01);
  a39=(a38*a01);
  a33=(a33-a39);
  a39=(a31*a33);
  a30=(a30+a39);
  if (res[0]!=0) res[0][7]=a30;
  a30=4.5000000000000001e-01;
  a06=(a30*a06);
  a39=(a23*a00);
  a39=(a39+a35);
  a35=(a39*a20);
  a14=(a14*a35);
  a06=(a06+a14);
  a14=(a35*a32);
  a39=(a39*a25);
  a40=(a39*a36);
  a00=(a22*a00);
  a26=(a26-a00);
  a00=(a26*a37);
  a40=(a40+a00);
  a00=(a40*a01);
  a14=(a14+a00);
  a00=(a31*a14);
  a06=(a06+a00);
  if (res[0]!=0) res[0][8]=a06;
  a06=1.0500000000000000e+00;
  a00=2.5067790168990878e+00;
  a00=(a00*a07);
  a06=(a06+a00);
  a00=(a32*a25);
  a07=(a20*a36);
  a41=(a07*a01);
  a00=(a00-a41);
  a31=(a31*a00);
  a06=(a06+a31);
  if (res[0]!=0) res[0][9]=a06;
  if (res[0]!=0) res[0][10]=a33;
  a38=(a38*a32);
  a28=(a28*a01);
  a38=(a38+a28);
  a28=arg[0]? arg[0][5] : 0;
  a33=sin(a28);
  a06=(a38*a33);
  a17=(a17*a37);
  a34=(a34*a36);
  a17=(a17+a34);
  a28=cos(a28);
  a34=(a17*a28);
  a06=(a06-a34);
  if (res[0]!=0) res[0][11]=a06;
  a38=(a38*a28);
  a17=(a17*a33);
  a38=(a38+a17);
  if (res[0]!=0) res[0][12]=a38;
  if (res[0]!=0) res[0][13]=a14;
  a26=(a26*a36);
  a39=(a39*a37);
  a26=(a26-a39);
  a39=(a26*a28);
  a35=(a35*a01);
  a40=(a40*a32);
  a35=(a35-a40);
  a40=(a35*a33);
  a39=(a39+a40);
  if (res[0]!=0) res[0][14]=a39;
  a35=(a35*a28);
  a26=(a26*a33);
  a35=(a35-a26);
  if (res[0]!=0) res[0][15]=a35;
  if (res[0]!=0) res[0][16]=a00;
  a20=(a20*a37);
  a37=(a20*a28);
  a07=(a07*a32);
  a25=(a25*a01);
  a07=(a07+a25);
  a25=(a07*a33);
  a37=(a37+a25);
  if (res[0]!=0) res[0][17]=a37;
  a07=(a07*a28);
  a20=(a20*a33);
  a07=(a07-a20);
  if (res[0]!=0) res[0][18]=a07;
  a27=(a29*a27);
  a13=(a13*a29);
  a27=(a27-a13);
  a27=(a27/a03);
  a27=casadi_fabs(a27);
  a03=5.0000000000000000e-01;
  a30=(a30-a08);
  a13=(a30/a11);
  a13=(a13*a18);
  a29=(a19/a11);
  a07=-2.3000000000000001e-01;
  a07=(a08+a07);
  a29=(a29*a07);
  a13=(a13+a29);
  a13=(a03*a13);
  a29=(a09/a16);
  a20=(a23*a19);
  a24=(a22*a24);
  a20=(a20+a24);
  a29=(a29*a20);
  a24=(a23/a16);
  a24=(a24*a18);
  a24=(a24*a10);
  a29=(a29-a24);
  a24=(a22/a16);
  a33=-6.7000000000000004e-01;
  a08=(a08+a33);
  a24=(a24*a08);
  a24=(a24*a10);
  a29=(a29-a24);
  a24=(a03*a29);
  a24=(a13+a24);
  a24=casadi_sq(a24);
  a30=(a30/a16);
  a30=(a30*a18);
  a19=(a19/a16);
  a19=(a19*a08);
  a30=(a30+a19);
  a30=(a03*a30);
  a09=(a09/a11);
  a09=(a09*a20);
  a23=(a23/a11);
  a23=(a23*a18);
  a23=(a23*a10);
  a09=(a09-a23);
  a22=(a22/a11);
  a22=(a22*a07);
  a22=(a22*a10);
  a09=(a09-a22);
  a22=(a02*a09);
  a22=(a30+a22);
  a22=casadi_sq(a22);
  a24=(a24+a22);
  a24=sqrt(a24);
  a03=(a03*a09);
  a03=(a03+a30);
  a03=casadi_sq(a03);
  a02=(a02*a29);
  a13=(a13+a02);
  a13=casadi_sq(a13);
  a03=(a03+a13);
  a03=sqrt(a03);
  a13=(a24+a03);
  a13=casadi_fmax(a27,a13);
  a24=(a24-a03);
  a24=casadi_fabs(a24);
  a27=casadi_fmin(a27,a24);
  a13=(a13/a27);
  if (res[0]!=0) res[0][19]=a13;
  a32=casadi_fabs(a32);
  a13=(a04-a32);
  a13=(1./a13);
  a13=sqrt(a13);
  a04=(a04+a32);
  a04=sqrt(a04);
  a13=(a13*a04);
  if (res[0]!=0) res[0][20]=a13;
  if (res[0]!=0) res[0][21]=a05;
  a15=(a15/a12);
  if (res[0]!=0) res[0][22]=a15;
  if (res[0]!=0) res[0][23]=a21;
  return 0;
}

CASADI_SYMBOL_EXPORT int direct_kinematics(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int direct_kinematics_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void direct_kinematics_release(int mem) {
}

CASADI_SYMBOL_EXPORT void direct_kinematics_incref(void) {
}

CASADI_SYMBOL_EXPORT void direct_kinematics_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int direct_kinematics_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int direct_kinematics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real direct_kinematics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* direct_kinematics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* direct_kinematics_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* direct_kinematics_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* direct_kinematics_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int direct_kinematics_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int direct_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


