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
static const casadi_int casadi_s2[3] = {81, 1, 1};
static const casadi_int casadi_s3[3] = {7, 1, 1};

/* direct_kinematics:(q[6],points[24],mass[81],branches[7])->(out[24]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51;
  a00=5.0000000000000000e-01;
  a01=arg[1]? arg[1][0] : 0;
  a02=casadi_sq(a01);
  a02=(a00*a02);
  a03=arg[1]? arg[1][1] : 0;
  a04=casadi_sq(a03);
  a04=(a00*a04);
  a02=(a02+a04);
  a04=arg[1]? arg[1][2] : 0;
  a05=casadi_sq(a04);
  a05=(a00*a05);
  a02=(a02+a05);
  a05=arg[1]? arg[1][3] : 0;
  a06=casadi_sq(a05);
  a06=(a00*a06);
  a02=(a02+a06);
  a06=arg[1]? arg[1][4] : 0;
  a07=casadi_sq(a06);
  a07=(a00*a07);
  a02=(a02+a07);
  a07=arg[1]? arg[1][5] : 0;
  a08=casadi_sq(a07);
  a08=(a00*a08);
  a02=(a02+a08);
  a08=-5.0000000000000000e-01;
  a09=arg[0]? arg[0][0] : 0;
  a10=casadi_sq(a09);
  a10=(a08*a10);
  a02=(a02+a10);
  a04=(a04*a07);
  a02=(a02-a04);
  a04=(a01*a05);
  a07=(a03*a06);
  a04=(a04+a07);
  a07=casadi_sq(a04);
  a10=(a03*a05);
  a11=(a01*a06);
  a10=(a10-a11);
  a11=casadi_sq(a10);
  a07=(a07+a11);
  a07=sqrt(a07);
  a02=(a02/a07);
  a11=(a02*a10);
  a12=arg[3]? arg[3][0] : 0;
  a13=1.;
  a14=casadi_sq(a02);
  a14=(a13-a14);
  a15=sqrt(a14);
  a12=(a12*a15);
  a15=(a12*a04);
  a11=(a11+a15);
  a11=(a11/a07);
  a02=(a02*a04);
  a12=(a12*a10);
  a02=(a02-a12);
  a02=(a02/a07);
  a07=atan2(a11,a02);
  if (res[0]!=0) res[0][0]=a07;
  a07=arg[1]? arg[1][15] : 0;
  a12=arg[1]? arg[1][17] : 0;
  a10=arg[1]? arg[1][11] : 0;
  a04=arg[0]? arg[0][1] : 0;
  a15=casadi_sq(a04);
  a16=arg[1]? arg[1][6] : 0;
  a17=arg[1]? arg[1][9] : 0;
  a18=(a16-a17);
  a19=casadi_sq(a18);
  a20=(a15+a19);
  a21=arg[1]? arg[1][7] : 0;
  a22=arg[1]? arg[1][10] : 0;
  a23=(a21-a22);
  a23=casadi_sq(a23);
  a20=(a20+a23);
  a23=arg[1]? arg[1][8] : 0;
  a24=(a23-a10);
  a25=casadi_sq(a24);
  a20=(a20+a25);
  a26=casadi_sq(a07);
  a20=(a20-a26);
  a27=arg[1]? arg[1][16] : 0;
  a28=casadi_sq(a27);
  a20=(a20-a28);
  a29=casadi_sq(a12);
  a20=(a20-a29);
  a30=arg[1]? arg[1][13] : 0;
  a31=(a30-a22);
  a31=casadi_sq(a31);
  a31=(a15+a31);
  a32=arg[0]? arg[0][2] : 0;
  a33=casadi_sq(a32);
  a31=(a31-a33);
  a33=-2.;
  a33=(a33*a22);
  a34=(2.*a30);
  a34=(a33+a34);
  a31=(a31/a34);
  a34=(2.*a21);
  a33=(a33+a34);
  a33=(a31*a33);
  a20=(a20-a33);
  a19=(a19+a25);
  a19=sqrt(a19);
  a20=(a20/a19);
  a20=(a00*a20);
  a25=(a20/a19);
  a33=(a25*a24);
  a33=(a10+a33);
  a34=arg[3]? arg[3][2] : 0;
  a35=casadi_sq(a31);
  a35=(a15-a35);
  a20=casadi_sq(a20);
  a35=(a35-a20);
  a20=sqrt(a35);
  a34=(a34*a20);
  a34=(a34/a19);
  a19=(a34*a18);
  a33=(a33-a19);
  a19=(a33-a23);
  a26=(a26+a29);
  a26=sqrt(a26);
  a29=(a19/a26);
  a20=(a12*a29);
  a36=arg[3]? arg[3][1] : 0;
  a37=casadi_sq(a29);
  a37=(a13-a37);
  a38=sqrt(a37);
  a36=(a36*a38);
  a38=(a07*a36);
  a20=(a20-a38);
  a20=(a20/a26);
  a38=(a07*a20);
  a07=(a07*a29);
  a36=(a12*a36);
  a07=(a07+a36);
  a07=(a07/a26);
  a12=(a12*a07);
  a38=(a38-a12);
  a22=(a22+a31);
  a12=(a22-a21);
  a26=(a38*a12);
  a25=(a25*a18);
  a25=(a17+a25);
  a34=(a34*a24);
  a25=(a25+a34);
  a34=(a25-a16);
  a24=(a27*a34);
  a26=(a26-a24);
  a24=casadi_sq(a38);
  a28=(a28+a24);
  a26=(a26/a28);
  a27=(a27*a12);
  a38=(a38*a34);
  a27=(a27+a38);
  a27=(a27/a28);
  a28=atan2(a26,a27);
  if (res[0]!=0) res[0][1]=a28;
  a28=atan2(a07,a20);
  if (res[0]!=0) res[0][2]=a28;
  a28=arg[3]? arg[3][3] : 0;
  a17=(a25-a17);
  a38=casadi_sq(a17);
  a10=(a33-a10);
  a24=casadi_sq(a10);
  a38=(a38+a24);
  a38=sqrt(a38);
  a28=(a28/a38);
  a38=(a28*a17);
  a28=(a28*a10);
  a24=atan2(a38,a28);
  if (res[0]!=0) res[0][3]=a24;
  a24=(a05*a11);
  a18=(a06*a02);
  a24=(a24+a18);
  a03=(a24-a03);
  a18=(a03/a09);
  a05=(a05*a02);
  a06=(a06*a11);
  a05=(a05-a06);
  a01=(a05-a01);
  a06=(a01/a09);
  a18=atan2(a18,a06);
  if (res[0]!=0) res[0][4]=a18;
  a18=(a31/a04);
  a18=(-a18);
  a28=(a28*a10);
  a38=(a38*a17);
  a28=(a28+a38);
  a38=(a28/a04);
  a18=atan2(a18,a38);
  if (res[0]!=0) res[0][5]=a18;
  a18=(a30-a22);
  a18=(a18/a32);
  a28=(a28/a32);
  a18=atan2(a18,a28);
  if (res[0]!=0) res[0][6]=a18;
  a18=(a16*a02);
  a28=(a21*a11);
  a18=(a18-a28);
  a28=(a27*a02);
  a38=(a11*a26);
  a38=(a28-a38);
  a06=(a38*a20);
  a36=arg[1]? arg[1][18] : 0;
  a29=(a06*a36);
  a18=(a18+a29);
  a38=(a38*a07);
  a29=arg[1]? arg[1][20] : 0;
  a39=(a38*a29);
  a18=(a18-a39);
  a39=(a11*a27);
  a40=(a02*a26);
  a39=(a39+a40);
  a41=arg[1]? arg[1][19] : 0;
  a42=(a39*a41);
  a18=(a18-a42);
  a42=arg[0]? arg[0][4] : 0;
  a43=cos(a42);
  a44=(a06*a43);
  a45=arg[0]? arg[0][3] : 0;
  a46=sin(a45);
  a47=(a39*a46);
  a45=cos(a45);
  a48=(a38*a45);
  a47=(a47-a48);
  a42=sin(a42);
  a48=(a47*a42);
  a44=(a44-a48);
  a48=arg[1]? arg[1][21] : 0;
  a49=(a44*a48);
  a18=(a18+a49);
  a47=(a47*a43);
  a06=(a06*a42);
  a47=(a47+a06);
  a06=arg[0]? arg[0][5] : 0;
  a49=sin(a06);
  a50=(a47*a49);
  a38=(a38*a46);
  a39=(a39*a45);
  a38=(a38+a39);
  a06=cos(a06);
  a39=(a38*a06);
  a50=(a50-a39);
  a39=arg[1]? arg[1][22] : 0;
  a51=(a50*a39);
  a18=(a18+a51);
  a47=(a47*a06);
  a38=(a38*a49);
  a47=(a47+a38);
  a38=arg[1]? arg[1][23] : 0;
  a51=(a47*a38);
  a18=(a18+a51);
  if (res[0]!=0) res[0][7]=a18;
  a16=(a16*a11);
  a02=(a21*a02);
  a16=(a16+a02);
  a02=(a27*a11);
  a02=(a02+a40);
  a40=(a02*a20);
  a18=(a40*a36);
  a16=(a16+a18);
  a02=(a02*a07);
  a18=(a02*a29);
  a16=(a16-a18);
  a11=(a26*a11);
  a28=(a28-a11);
  a41=(a28*a41);
  a16=(a16+a41);
  a41=(a40*a43);
  a11=(a02*a45);
  a18=(a28*a46);
  a11=(a11+a18);
  a18=(a11*a42);
  a41=(a41+a18);
  a18=(a41*a48);
  a16=(a16+a18);
  a28=(a28*a45);
  a02=(a02*a46);
  a28=(a28-a02);
  a02=(a28*a06);
  a40=(a40*a42);
  a11=(a11*a43);
  a40=(a40-a11);
  a11=(a40*a49);
  a02=(a02+a11);
  a11=(a02*a39);
  a16=(a16+a11);
  a40=(a40*a06);
  a28=(a28*a49);
  a40=(a40-a28);
  a28=(a40*a38);
  a16=(a16+a28);
  if (res[0]!=0) res[0][8]=a16;
  a36=(a36*a07);
  a23=(a23+a36);
  a29=(a29*a20);
  a23=(a23+a29);
  a29=(a43*a07);
  a45=(a20*a45);
  a36=(a45*a42);
  a29=(a29-a36);
  a48=(a29*a48);
  a23=(a23+a48);
  a20=(a20*a46);
  a46=(a20*a06);
  a45=(a45*a43);
  a07=(a07*a42);
  a45=(a45+a07);
  a07=(a45*a49);
  a46=(a46+a07);
  a39=(a46*a39);
  a23=(a23+a39);
  a45=(a45*a06);
  a20=(a20*a49);
  a45=(a45-a20);
  a38=(a45*a38);
  a23=(a23+a38);
  if (res[0]!=0) res[0][9]=a23;
  if (res[0]!=0) res[0][10]=a44;
  if (res[0]!=0) res[0][11]=a50;
  if (res[0]!=0) res[0][12]=a47;
  if (res[0]!=0) res[0][13]=a41;
  if (res[0]!=0) res[0][14]=a02;
  if (res[0]!=0) res[0][15]=a40;
  if (res[0]!=0) res[0][16]=a29;
  if (res[0]!=0) res[0][17]=a46;
  if (res[0]!=0) res[0][18]=a45;
  a05=(a05*a03);
  a24=(a24*a01);
  a05=(a05-a24);
  a05=(a05/a09);
  a05=casadi_fabs(a05);
  a21=(a21-a22);
  a09=(a21/a04);
  a09=(a09*a17);
  a24=(a34/a04);
  a24=(a24*a31);
  a09=(a09+a24);
  a09=(a00*a09);
  a24=arg[1]? arg[1][14] : 0;
  a33=(a33-a24);
  a33=(a33/a32);
  a24=(a27*a34);
  a12=(a26*a12);
  a24=(a24+a12);
  a33=(a33*a24);
  a12=(a27/a32);
  a01=arg[1]? arg[1][12] : 0;
  a25=(a25-a01);
  a12=(a12*a25);
  a12=(a12*a19);
  a33=(a33-a12);
  a12=(a26/a32);
  a22=(a22-a30);
  a12=(a12*a22);
  a12=(a12*a19);
  a33=(a33-a12);
  a12=(a00*a33);
  a12=(a09+a12);
  a12=casadi_sq(a12);
  a21=(a21/a32);
  a21=(a21*a25);
  a34=(a34/a32);
  a34=(a34*a22);
  a21=(a21+a34);
  a21=(a00*a21);
  a10=(a10/a04);
  a10=(a10*a24);
  a27=(a27/a04);
  a27=(a27*a17);
  a27=(a27*a19);
  a10=(a10-a27);
  a26=(a26/a04);
  a26=(a26*a31);
  a26=(a26*a19);
  a10=(a10-a26);
  a26=(a08*a10);
  a26=(a21+a26);
  a26=casadi_sq(a26);
  a12=(a12+a26);
  a12=sqrt(a12);
  a00=(a00*a10);
  a00=(a00+a21);
  a00=casadi_sq(a00);
  a08=(a08*a33);
  a09=(a09+a08);
  a09=casadi_sq(a09);
  a00=(a00+a09);
  a00=sqrt(a00);
  a09=(a12+a00);
  a09=casadi_fmax(a05,a09);
  a12=(a12-a00);
  a12=casadi_fabs(a12);
  a05=casadi_fmin(a05,a12);
  a09=(a09/a05);
  if (res[0]!=0) res[0][19]=a09;
  a43=casadi_fabs(a43);
  a09=(a13-a43);
  a09=(1./a09);
  a09=sqrt(a09);
  a13=(a13+a43);
  a13=sqrt(a13);
  a09=(a09*a13);
  if (res[0]!=0) res[0][20]=a09;
  if (res[0]!=0) res[0][21]=a14;
  a35=(a35/a15);
  if (res[0]!=0) res[0][22]=a35;
  if (res[0]!=0) res[0][23]=a37;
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

CASADI_SYMBOL_EXPORT casadi_int direct_kinematics_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int direct_kinematics_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real direct_kinematics_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* direct_kinematics_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "points";
    case 2: return "mass";
    case 3: return "branches";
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
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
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
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int direct_kinematics_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


