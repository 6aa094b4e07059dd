/* DO NOT EDIT: generated code.
 * Generator: servosizer_codegen (servosizer 0.1.0), SymPy 1.14.0, CasADi 3.8.2.
 * Parametric: the points, mass properties and branch signs are inputs (any geometry of this
 * architecture); the model below gave the derivation its structure, not its numbers.
 * Model: reference, hash sha256:362c2ef203c05af5ab8627853f65c954bbe5c68083d216053629bec0d16a3596
 * Regenerate with: servosizer generate --parametric [--model FILE] [--out DIR]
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
#define casadi_s1 CASADI_PREFIX(s1)
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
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
static const casadi_int casadi_s1[3] = {24, 1, 1};
static const casadi_int casadi_s2[3] = {81, 1, 1};
static const casadi_int casadi_s3[3] = {7, 1, 1};

/* inverse_kinematics:(pose[12],points[24],mass[81],branches[7])->(out[12]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29;
  a00=arg[1]? arg[1][5] : 0;
  a01=arg[1]? arg[1][2] : 0;
  a00=(a00-a01);
  a00=casadi_sq(a00);
  a01=arg[1]? arg[1][3] : 0;
  a02=arg[1]? arg[1][6] : 0;
  a03=5.0000000000000000e-01;
  a04=arg[0]? arg[0][0] : 0;
  a05=arg[1]? arg[1][21] : 0;
  a06=arg[0]? arg[0][3] : 0;
  a07=(a05*a06);
  a04=(a04-a07);
  a07=arg[1]? arg[1][22] : 0;
  a08=arg[0]? arg[0][4] : 0;
  a09=(a07*a08);
  a04=(a04-a09);
  a09=arg[1]? arg[1][23] : 0;
  a10=arg[0]? arg[0][5] : 0;
  a11=(a09*a10);
  a04=(a04-a11);
  a11=casadi_sq(a04);
  a11=(a03*a11);
  a12=arg[0]? arg[0][1] : 0;
  a13=arg[0]? arg[0][6] : 0;
  a14=(a05*a13);
  a12=(a12-a14);
  a14=arg[0]? arg[0][7] : 0;
  a15=(a07*a14);
  a12=(a12-a15);
  a15=arg[0]? arg[0][8] : 0;
  a16=(a09*a15);
  a12=(a12-a16);
  a16=casadi_sq(a12);
  a03=(a03*a16);
  a11=(a11+a03);
  a03=-5.0000000000000000e-01;
  a16=casadi_sq(a02);
  a16=(a03*a16);
  a11=(a11+a16);
  a16=arg[1]? arg[1][7] : 0;
  a17=casadi_sq(a16);
  a17=(a03*a17);
  a11=(a11+a17);
  a17=arg[1]? arg[1][19] : 0;
  a18=casadi_sq(a17);
  a18=(a03*a18);
  a11=(a11+a18);
  a18=arg[1]? arg[1][18] : 0;
  a19=arg[1]? arg[1][20] : 0;
  a20=arg[0]? arg[0][2] : 0;
  a21=arg[0]? arg[0][9] : 0;
  a05=(a05*a21);
  a20=(a20-a05);
  a05=arg[0]? arg[0][10] : 0;
  a07=(a07*a05);
  a20=(a20-a07);
  a07=arg[0]? arg[0][11] : 0;
  a09=(a09*a07);
  a20=(a20-a09);
  a09=arg[1]? arg[1][8] : 0;
  a20=(a20-a09);
  a22=casadi_sq(a18);
  a23=casadi_sq(a19);
  a22=(a22+a23);
  a22=sqrt(a22);
  a20=(a20/a22);
  a23=(a19*a20);
  a24=arg[3]? arg[3][4] : 0;
  a25=1.;
  a26=casadi_sq(a20);
  a26=(a25-a26);
  a27=sqrt(a26);
  a24=(a24*a27);
  a27=(a18*a24);
  a23=(a23-a27);
  a23=(a23/a22);
  a27=(a18*a23);
  a18=(a18*a20);
  a24=(a19*a24);
  a18=(a18+a24);
  a18=(a18/a22);
  a19=(a19*a18);
  a27=(a27-a19);
  a19=casadi_sq(a27);
  a03=(a03*a19);
  a11=(a11+a03);
  a03=(a02*a27);
  a19=(a16*a17);
  a03=(a03+a19);
  a19=casadi_sq(a03);
  a22=(a16*a27);
  a24=(a02*a17);
  a22=(a22-a24);
  a24=casadi_sq(a22);
  a19=(a19+a24);
  a19=sqrt(a19);
  a11=(a11/a19);
  a24=(a11*a03);
  a20=arg[3]? arg[3][5] : 0;
  a28=casadi_sq(a11);
  a28=(a25-a28);
  a29=sqrt(a28);
  a20=(a20*a29);
  a29=(a20*a22);
  a24=(a24-a29);
  a24=(a24/a19);
  a29=(a24*a27);
  a29=(a02+a29);
  a11=(a11*a22);
  a20=(a20*a03);
  a11=(a11+a20);
  a11=(a11/a19);
  a19=(a17*a11);
  a29=(a29-a19);
  a19=(a29*a04);
  a17=(a17*a24);
  a17=(a16+a17);
  a27=(a27*a11);
  a17=(a17+a27);
  a27=(a17*a12);
  a19=(a19+a27);
  a27=casadi_sq(a29);
  a20=casadi_sq(a17);
  a27=(a27+a20);
  a19=(a19/a27);
  a20=(a01*a19);
  a03=arg[1]? arg[1][0] : 0;
  a20=(a20-a03);
  a03=arg[1]? arg[1][4] : 0;
  a29=(a29*a12);
  a17=(a17*a04);
  a29=(a29-a17);
  a29=(a29/a27);
  a27=(a03*a29);
  a20=(a20-a27);
  a20=casadi_sq(a20);
  a00=(a00+a20);
  a01=(a01*a29);
  a20=arg[1]? arg[1][1] : 0;
  a01=(a01-a20);
  a03=(a03*a19);
  a01=(a01+a03);
  a01=casadi_sq(a01);
  a00=(a00+a01);
  a00=sqrt(a00);
  if (res[0]!=0) res[0][0]=a00;
  a00=arg[1]? arg[1][15] : 0;
  a01=(a23*a24);
  a03=(a00*a01);
  a02=(a02+a03);
  a03=arg[1]? arg[1][16] : 0;
  a20=(a03*a11);
  a02=(a02-a20);
  a20=arg[1]? arg[1][17] : 0;
  a27=(a24*a18);
  a17=(a20*a27);
  a02=(a02-a17);
  a17=arg[1]? arg[1][9] : 0;
  a17=(a02-a17);
  a17=casadi_sq(a17);
  a04=(a23*a11);
  a12=(a00*a04);
  a16=(a16+a12);
  a03=(a03*a24);
  a16=(a16+a03);
  a03=(a18*a11);
  a12=(a20*a03);
  a16=(a16-a12);
  a12=arg[1]? arg[1][10] : 0;
  a12=(a16-a12);
  a12=casadi_sq(a12);
  a17=(a17+a12);
  a00=(a00*a18);
  a09=(a09+a00);
  a20=(a20*a23);
  a09=(a09+a20);
  a20=arg[1]? arg[1][11] : 0;
  a20=(a09-a20);
  a20=casadi_sq(a20);
  a17=(a17+a20);
  a17=sqrt(a17);
  if (res[0]!=0) res[0][1]=a17;
  a17=arg[1]? arg[1][12] : 0;
  a02=(a02-a17);
  a02=casadi_sq(a02);
  a17=arg[1]? arg[1][13] : 0;
  a16=(a16-a17);
  a16=casadi_sq(a16);
  a02=(a02+a16);
  a16=arg[1]? arg[1][14] : 0;
  a09=(a09-a16);
  a09=casadi_sq(a09);
  a02=(a02+a09);
  a02=sqrt(a02);
  if (res[0]!=0) res[0][2]=a02;
  a02=(a24*a19);
  a09=(a11*a29);
  a02=(a02-a09);
  a02=(a02*a13);
  a09=(a11*a19);
  a16=(a24*a29);
  a09=(a09+a16);
  a09=(a09*a06);
  a02=(a02-a09);
  a09=arg[3]? arg[3][6] : 0;
  a16=(a02*a09);
  a17=(a03*a29);
  a20=(a27*a19);
  a17=(a17-a20);
  a17=(a17*a06);
  a27=(a27*a29);
  a03=(a03*a19);
  a27=(a27+a03);
  a27=(a27*a13);
  a17=(a17-a27);
  a27=(a23*a21);
  a17=(a17+a27);
  a27=(a17*a09);
  a27=(-a27);
  a16=atan2(a16,a27);
  if (res[0]!=0) res[0][3]=a16;
  a02=casadi_sq(a02);
  a17=casadi_sq(a17);
  a02=(a02+a17);
  a02=sqrt(a02);
  a02=(a09*a02);
  a17=(a01*a19);
  a16=(a04*a29);
  a17=(a17-a16);
  a06=(a17*a06);
  a01=(a01*a29);
  a04=(a04*a19);
  a01=(a01+a04);
  a13=(a01*a13);
  a06=(a06+a13);
  a21=(a21*a18);
  a06=(a06+a21);
  a02=atan2(a02,a06);
  if (res[0]!=0) res[0][4]=a02;
  a08=(a17*a08);
  a14=(a01*a14);
  a08=(a08+a14);
  a05=(a05*a18);
  a08=(a08+a05);
  a08=(a08*a09);
  a17=(a17*a10);
  a01=(a01*a15);
  a17=(a17+a01);
  a07=(a07*a18);
  a17=(a17+a07);
  a17=(a17*a09);
  a08=atan2(a08,a17);
  if (res[0]!=0) res[0][5]=a08;
  a29=atan2(a29,a19);
  if (res[0]!=0) res[0][6]=a29;
  a11=atan2(a11,a24);
  if (res[0]!=0) res[0][7]=a11;
  a18=atan2(a18,a23);
  if (res[0]!=0) res[0][8]=a18;
  if (res[0]!=0) res[0][9]=a26;
  if (res[0]!=0) res[0][10]=a28;
  a06=casadi_fabs(a06);
  a28=(a25-a06);
  a28=(1./a28);
  a28=sqrt(a28);
  a25=(a25+a06);
  a25=sqrt(a25);
  a28=(a28*a25);
  if (res[0]!=0) res[0][11]=a28;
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

CASADI_SYMBOL_EXPORT casadi_int inverse_kinematics_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int inverse_kinematics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real inverse_kinematics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* inverse_kinematics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "pose";
    case 1: return "points";
    case 2: return "mass";
    case 3: return "branches";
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
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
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
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int inverse_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


