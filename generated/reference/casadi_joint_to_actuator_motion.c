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
  #define CASADI_PREFIX(ID) casadi_joint_to_actuator_motion_ ## ID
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

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void casadi_joint_to_actuator_motion_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int casadi_joint_to_actuator_motion_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int casadi_joint_to_actuator_motion_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {18, 1, 1};

/* joint_to_actuator_motion:(joints[6],joints_d[6],joints_dd[6])->(out[18]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50;
  a00=-2.0000000000000001e-01;
  a01=arg[0]? arg[0][0] : 0;
  a02=cos(a01);
  a03=(a00*a02);
  a04=casadi_sq(a03);
  a01=sin(a01);
  a05=(a00*a01);
  a06=6.5000000000000002e-01;
  a06=(a05+a06);
  a07=casadi_sq(a06);
  a04=(a04+a07);
  a07=sqrt(a04);
  if (res[0]!=0) res[0][0]=a07;
  a08=3.4999999999999998e-01;
  a09=arg[0]? arg[0][2] : 0;
  a10=cos(a09);
  a11=(a08*a10);
  a12=arg[0]? arg[0][1] : 0;
  a13=cos(a12);
  a14=(a11*a13);
  a15=-8.0000000000000002e-02;
  a16=(a15*a13);
  a09=sin(a09);
  a17=(a16*a09);
  a14=(a14-a17);
  a17=-3.4999999999999998e-01;
  a17=(a14+a17);
  a18=casadi_sq(a17);
  a19=4.5000000000000001e-01;
  a12=sin(a12);
  a20=(a11*a12);
  a19=(a19+a20);
  a20=(a15*a09);
  a21=(a20*a12);
  a19=(a19-a21);
  a21=-2.3000000000000001e-01;
  a21=(a19+a21);
  a22=casadi_sq(a21);
  a22=(a18+a22);
  a23=1.0500000000000000e+00;
  a24=(a08*a09);
  a23=(a23+a24);
  a24=(a15*a10);
  a23=(a23+a24);
  a24=-2.9999999999999999e-01;
  a24=(a23+a24);
  a25=casadi_sq(a24);
  a22=(a22+a25);
  a26=sqrt(a22);
  if (res[0]!=0) res[0][1]=a26;
  a27=-6.7000000000000004e-01;
  a27=(a19+a27);
  a28=casadi_sq(a27);
  a18=(a18+a28);
  a18=(a18+a25);
  a25=sqrt(a18);
  if (res[0]!=0) res[0][2]=a25;
  a28=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a28;
  a28=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a28;
  a28=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a28;
  a28=arg[1]? arg[1][0] : 0;
  a29=(a28*a02);
  a29=(a00*a29);
  a30=(a29/a07);
  a31=(a30*a06);
  a32=(a28*a01);
  a32=(a00*a32);
  a33=(a32/a07);
  a34=(a33*a03);
  a31=(a31-a34);
  if (res[0]!=0) res[0][6]=a31;
  a31=arg[1]? arg[1][1] : 0;
  a34=(a31*a13);
  a11=(a11-a20);
  a20=(a34*a11);
  a35=arg[1]? arg[1][2] : 0;
  a36=(a35*a09);
  a37=(a08*a36);
  a38=(a37*a12);
  a20=(a20-a38);
  a38=(a35*a10);
  a39=(a15*a38);
  a40=(a39*a12);
  a20=(a20-a40);
  a40=(a20/a26);
  a41=(a40*a21);
  a42=(a31*a12);
  a43=(a42*a11);
  a44=(a08*a13);
  a45=(a44*a36);
  a43=(a43+a45);
  a45=(a16*a38);
  a43=(a43+a45);
  a45=(a43/a26);
  a46=(a45*a17);
  a41=(a41-a46);
  a46=(a08*a38);
  a36=(a15*a36);
  a46=(a46-a36);
  a36=(a46/a26);
  a47=(a36*a24);
  a41=(a41+a47);
  if (res[0]!=0) res[0][7]=a41;
  a41=(a20/a25);
  a47=(a41*a27);
  a48=(a43/a25);
  a49=(a48*a17);
  a47=(a47-a49);
  a49=(a46/a25);
  a50=(a49*a24);
  a47=(a47+a50);
  if (res[0]!=0) res[0][8]=a47;
  a47=arg[1]? arg[1][3] : 0;
  if (res[0]!=0) res[0][9]=a47;
  a47=arg[1]? arg[1][4] : 0;
  if (res[0]!=0) res[0][10]=a47;
  a47=arg[1]? arg[1][5] : 0;
  if (res[0]!=0) res[0][11]=a47;
  a04=(a04*a07);
  a47=(a32/a04);
  a50=-6.5000000000000002e-01;
  a50=(a50-a05);
  a05=(a47*a50);
  a05=(a05*a03);
  a30=(a30-a05);
  a04=(a29/a04);
  a50=(a04*a50);
  a50=(a50*a06);
  a30=(a30+a50);
  a29=(a29*a30);
  a47=(a47*a03);
  a47=(a47*a03);
  a47=(a47-a33);
  a04=(a04*a03);
  a04=(a04*a06);
  a47=(a47-a04);
  a32=(a32*a47);
  a29=(a29-a32);
  a32=arg[2]? arg[2][0] : 0;
  a47=(a32*a01);
  a28=casadi_sq(a28);
  a04=(a28*a02);
  a47=(a47+a04);
  a47=(a00*a47);
  a47=(a47/a07);
  a47=(a47*a03);
  a29=(a29-a47);
  a32=(a32*a02);
  a28=(a28*a01);
  a32=(a32-a28);
  a00=(a00*a32);
  a00=(a00/a07);
  a00=(a00*a06);
  a29=(a29+a00);
  if (res[0]!=0) res[0][12]=a29;
  a22=(a22*a26);
  a29=(a43/a22);
  a00=2.3000000000000001e-01;
  a00=(a00-a19);
  a06=(a29*a00);
  a06=(a06*a17);
  a40=(a40-a06);
  a06=(a20/a22);
  a07=(a06*a00);
  a07=(a07*a21);
  a40=(a40+a07);
  a22=(a46/a22);
  a00=(a22*a00);
  a00=(a00*a24);
  a40=(a40+a00);
  a40=(a20*a40);
  a14=(a08-a14);
  a00=(a06*a14);
  a00=(a00*a21);
  a07=(a29*a14);
  a07=(a07*a17);
  a45=(a45+a07);
  a00=(a00-a45);
  a45=(a22*a14);
  a45=(a45*a24);
  a00=(a00+a45);
  a00=(a43*a00);
  a40=(a40-a00);
  a00=2.9999999999999999e-01;
  a00=(a00-a23);
  a29=(a29*a00);
  a29=(a29*a17);
  a36=(a36-a29);
  a06=(a06*a00);
  a06=(a06*a21);
  a36=(a36+a06);
  a22=(a22*a00);
  a22=(a22*a24);
  a36=(a36+a22);
  a36=(a46*a36);
  a40=(a40+a36);
  a36=(a37+a39);
  a22=(a42*a36);
  a06=arg[2]? arg[2][1] : 0;
  a29=(a06*a12);
  a31=casadi_sq(a31);
  a23=(a31*a13);
  a29=(a29+a23);
  a29=(a29*a11);
  a22=(a22-a29);
  a29=arg[2]? arg[2][2] : 0;
  a23=(a29*a09);
  a35=casadi_sq(a35);
  a45=(a35*a10);
  a23=(a23+a45);
  a44=(a44*a23);
  a22=(a22-a44);
  a44=(a37*a42);
  a22=(a22+a44);
  a29=(a29*a10);
  a35=(a35*a09);
  a29=(a29-a35);
  a16=(a16*a29);
  a22=(a22-a16);
  a42=(a15*a42);
  a42=(a42*a38);
  a22=(a22+a42);
  a42=(a22/a26);
  a42=(a42*a17);
  a40=(a40+a42);
  a06=(a06*a13);
  a31=(a31*a12);
  a06=(a06-a31);
  a06=(a06*a11);
  a36=(a34*a36);
  a06=(a06-a36);
  a37=(a37*a34);
  a06=(a06-a37);
  a37=(a08*a23);
  a37=(a37*a12);
  a06=(a06-a37);
  a37=(a15*a29);
  a37=(a37*a12);
  a06=(a06-a37);
  a39=(a39*a34);
  a06=(a06-a39);
  a39=(a06/a26);
  a39=(a39*a21);
  a40=(a40+a39);
  a08=(a08*a29);
  a15=(a15*a23);
  a08=(a08-a15);
  a26=(a08/a26);
  a26=(a26*a24);
  a40=(a40+a26);
  if (res[0]!=0) res[0][13]=a40;
  a18=(a18*a25);
  a40=(a43/a18);
  a26=6.7000000000000004e-01;
  a26=(a26-a19);
  a19=(a40*a26);
  a19=(a19*a17);
  a41=(a41-a19);
  a19=(a20/a18);
  a15=(a19*a26);
  a15=(a15*a27);
  a41=(a41+a15);
  a18=(a46/a18);
  a26=(a18*a26);
  a26=(a26*a24);
  a41=(a41+a26);
  a20=(a20*a41);
  a41=(a19*a14);
  a41=(a41*a27);
  a26=(a40*a14);
  a26=(a26*a17);
  a48=(a48+a26);
  a41=(a41-a48);
  a14=(a18*a14);
  a14=(a14*a24);
  a41=(a41+a14);
  a43=(a43*a41);
  a20=(a20-a43);
  a40=(a40*a00);
  a40=(a40*a17);
  a49=(a49-a40);
  a19=(a19*a00);
  a19=(a19*a27);
  a49=(a49+a19);
  a18=(a18*a00);
  a18=(a18*a24);
  a49=(a49+a18);
  a46=(a46*a49);
  a20=(a20+a46);
  a22=(a22/a25);
  a22=(a22*a17);
  a20=(a20+a22);
  a06=(a06/a25);
  a06=(a06*a27);
  a20=(a20+a06);
  a08=(a08/a25);
  a08=(a08*a24);
  a20=(a20+a08);
  if (res[0]!=0) res[0][14]=a20;
  a20=arg[2]? arg[2][3] : 0;
  if (res[0]!=0) res[0][15]=a20;
  a20=arg[2]? arg[2][4] : 0;
  if (res[0]!=0) res[0][16]=a20;
  a20=arg[2]? arg[2][5] : 0;
  if (res[0]!=0) res[0][17]=a20;
  return 0;
}

CASADI_SYMBOL_EXPORT int joint_to_actuator_motion(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int joint_to_actuator_motion_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void joint_to_actuator_motion_release(int mem) {
}

CASADI_SYMBOL_EXPORT void joint_to_actuator_motion_incref(void) {
}

CASADI_SYMBOL_EXPORT void joint_to_actuator_motion_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int joint_to_actuator_motion_n_in(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_int joint_to_actuator_motion_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real joint_to_actuator_motion_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* joint_to_actuator_motion_name_in(casadi_int i) {
  switch (i) {
    case 0: return "joints";
    case 1: return "joints_d";
    case 2: return "joints_dd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* joint_to_actuator_motion_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* joint_to_actuator_motion_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* joint_to_actuator_motion_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int joint_to_actuator_motion_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int joint_to_actuator_motion_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 3*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


