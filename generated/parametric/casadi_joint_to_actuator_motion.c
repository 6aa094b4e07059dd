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
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
#define casadi_s4 CASADI_PREFIX(s4)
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
static const casadi_int casadi_s1[3] = {24, 1, 1};
static const casadi_int casadi_s2[3] = {81, 1, 1};
static const casadi_int casadi_s3[3] = {7, 1, 1};
static const casadi_int casadi_s4[3] = {18, 1, 1};

/* joint_to_actuator_motion:(joints[6],joints_d[6],joints_dd[6],points[24],mass[81],branches[7])->(out[18]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63;
  a00=arg[3]? arg[3][3] : 0;
  a01=arg[0]? arg[0][0] : 0;
  a02=cos(a01);
  a03=(a00*a02);
  a04=arg[3]? arg[3][4] : 0;
  a01=sin(a01);
  a05=(a04*a01);
  a03=(a03-a05);
  a05=arg[3]? arg[3][0] : 0;
  a06=(a03-a05);
  a07=casadi_sq(a06);
  a08=(a00*a01);
  a09=(a04*a02);
  a08=(a08+a09);
  a09=arg[3]? arg[3][1] : 0;
  a10=(a08-a09);
  a11=casadi_sq(a10);
  a07=(a07+a11);
  a11=arg[3]? arg[3][5] : 0;
  a12=arg[3]? arg[3][2] : 0;
  a11=(a11-a12);
  a11=casadi_sq(a11);
  a07=(a07+a11);
  a11=sqrt(a07);
  if (res[0]!=0) res[0][0]=a11;
  a12=arg[3]? arg[3][6] : 0;
  a13=arg[3]? arg[3][16] : 0;
  a14=arg[0]? arg[0][1] : 0;
  a15=sin(a14);
  a16=(a13*a15);
  a12=(a12-a16);
  a16=arg[3]? arg[3][15] : 0;
  a17=arg[0]? arg[0][2] : 0;
  a18=cos(a17);
  a19=(a16*a18);
  a14=cos(a14);
  a20=(a19*a14);
  a12=(a12+a20);
  a20=arg[3]? arg[3][17] : 0;
  a21=(a20*a14);
  a17=sin(a17);
  a22=(a21*a17);
  a12=(a12-a22);
  a22=arg[3]? arg[3][9] : 0;
  a23=(a12-a22);
  a24=casadi_sq(a23);
  a25=arg[3]? arg[3][7] : 0;
  a26=(a13*a14);
  a25=(a25+a26);
  a26=(a19*a15);
  a25=(a25+a26);
  a26=(a20*a17);
  a27=(a26*a15);
  a25=(a25-a27);
  a27=arg[3]? arg[3][10] : 0;
  a28=(a25-a27);
  a29=casadi_sq(a28);
  a24=(a24+a29);
  a29=arg[3]? arg[3][8] : 0;
  a30=(a16*a17);
  a29=(a29+a30);
  a30=(a20*a18);
  a29=(a29+a30);
  a30=arg[3]? arg[3][11] : 0;
  a31=(a29-a30);
  a32=casadi_sq(a31);
  a24=(a24+a32);
  a32=sqrt(a24);
  if (res[0]!=0) res[0][1]=a32;
  a33=arg[3]? arg[3][12] : 0;
  a34=(a12-a33);
  a35=casadi_sq(a34);
  a36=arg[3]? arg[3][13] : 0;
  a37=(a25-a36);
  a38=casadi_sq(a37);
  a35=(a35+a38);
  a38=arg[3]? arg[3][14] : 0;
  a39=(a29-a38);
  a40=casadi_sq(a39);
  a35=(a35+a40);
  a40=sqrt(a35);
  if (res[0]!=0) res[0][2]=a40;
  a41=arg[0]? arg[0][3] : 0;
  if (res[0]!=0) res[0][3]=a41;
  a41=arg[0]? arg[0][4] : 0;
  if (res[0]!=0) res[0][4]=a41;
  a41=arg[0]? arg[0][5] : 0;
  if (res[0]!=0) res[0][5]=a41;
  a41=arg[1]? arg[1][0] : 0;
  a42=(a41*a02);
  a43=(a00*a42);
  a44=(a41*a01);
  a45=(a04*a44);
  a43=(a43-a45);
  a45=(a43/a11);
  a46=(a45*a10);
  a44=(a00*a44);
  a42=(a04*a42);
  a44=(a44+a42);
  a42=(a44/a11);
  a47=(a42*a06);
  a46=(a46-a47);
  if (res[0]!=0) res[0][6]=a46;
  a46=arg[1]? arg[1][1] : 0;
  a47=(a46*a14);
  a19=(a19-a26);
  a26=(a47*a19);
  a48=(a46*a15);
  a49=(a13*a48);
  a26=(a26-a49);
  a49=arg[1]? arg[1][2] : 0;
  a50=(a49*a17);
  a51=(a16*a50);
  a52=(a51*a15);
  a26=(a26-a52);
  a52=(a49*a18);
  a53=(a20*a52);
  a54=(a53*a15);
  a26=(a26-a54);
  a54=(a26/a32);
  a55=(a54*a28);
  a56=(a48*a19);
  a57=(a13*a47);
  a56=(a56+a57);
  a57=(a16*a14);
  a58=(a57*a50);
  a56=(a56+a58);
  a58=(a21*a52);
  a56=(a56+a58);
  a58=(a56/a32);
  a59=(a58*a23);
  a55=(a55-a59);
  a59=(a16*a52);
  a50=(a20*a50);
  a59=(a59-a50);
  a50=(a59/a32);
  a60=(a50*a31);
  a55=(a55+a60);
  if (res[0]!=0) res[0][7]=a55;
  a55=(a26/a40);
  a60=(a55*a37);
  a61=(a56/a40);
  a62=(a61*a34);
  a60=(a60-a62);
  a62=(a59/a40);
  a63=(a62*a39);
  a60=(a60+a63);
  if (res[0]!=0) res[0][8]=a60;
  a60=arg[1]? arg[1][3] : 0;
  if (res[0]!=0) res[0][9]=a60;
  a60=arg[1]? arg[1][4] : 0;
  if (res[0]!=0) res[0][10]=a60;
  a60=arg[1]? arg[1][5] : 0;
  if (res[0]!=0) res[0][11]=a60;
  a07=(a07*a11);
  a60=(a44/a07);
  a09=(a09-a08);
  a08=(a60*a09);
  a08=(a08*a06);
  a45=(a45-a08);
  a07=(a43/a07);
  a09=(a07*a09);
  a09=(a09*a10);
  a45=(a45+a09);
  a43=(a43*a45);
  a05=(a05-a03);
  a07=(a07*a05);
  a07=(a07*a10);
  a60=(a60*a05);
  a60=(a60*a06);
  a42=(a42+a60);
  a07=(a07-a42);
  a44=(a44*a07);
  a43=(a43-a44);
  a44=arg[2]? arg[2][0] : 0;
  a07=(a44*a01);
  a41=casadi_sq(a41);
  a42=(a41*a02);
  a07=(a07+a42);
  a42=(a00*a07);
  a44=(a44*a02);
  a41=(a41*a01);
  a44=(a44-a41);
  a41=(a04*a44);
  a42=(a42+a41);
  a42=(a42/a11);
  a42=(a42*a06);
  a43=(a43-a42);
  a00=(a00*a44);
  a04=(a04*a07);
  a00=(a00-a04);
  a00=(a00/a11);
  a00=(a00*a10);
  a43=(a43+a00);
  if (res[0]!=0) res[0][12]=a43;
  a24=(a24*a32);
  a43=(a56/a24);
  a27=(a27-a25);
  a00=(a43*a27);
  a00=(a00*a23);
  a54=(a54-a00);
  a00=(a26/a24);
  a10=(a00*a27);
  a10=(a10*a28);
  a54=(a54+a10);
  a24=(a59/a24);
  a27=(a24*a27);
  a27=(a27*a31);
  a54=(a54+a27);
  a54=(a26*a54);
  a22=(a22-a12);
  a27=(a00*a22);
  a27=(a27*a28);
  a10=(a43*a22);
  a10=(a10*a23);
  a58=(a58+a10);
  a27=(a27-a58);
  a22=(a24*a22);
  a22=(a22*a31);
  a27=(a27+a22);
  a27=(a56*a27);
  a54=(a54-a27);
  a30=(a30-a29);
  a43=(a43*a30);
  a43=(a43*a23);
  a50=(a50-a43);
  a00=(a00*a30);
  a00=(a00*a28);
  a50=(a50+a00);
  a24=(a24*a30);
  a24=(a24*a31);
  a50=(a50+a24);
  a50=(a59*a50);
  a54=(a54+a50);
  a50=(a51+a53);
  a24=(a48*a50);
  a30=arg[2]? arg[2][1] : 0;
  a00=(a30*a15);
  a46=casadi_sq(a46);
  a43=(a46*a14);
  a00=(a00+a43);
  a43=(a00*a19);
  a24=(a24-a43);
  a30=(a30*a14);
  a46=(a46*a15);
  a30=(a30-a46);
  a46=(a13*a30);
  a24=(a24-a46);
  a46=arg[2]? arg[2][2] : 0;
  a14=(a46*a17);
  a49=casadi_sq(a49);
  a43=(a49*a18);
  a14=(a14+a43);
  a57=(a57*a14);
  a24=(a24-a57);
  a57=(a51*a48);
  a24=(a24+a57);
  a46=(a46*a18);
  a49=(a49*a17);
  a46=(a46-a49);
  a21=(a21*a46);
  a24=(a24-a21);
  a48=(a20*a48);
  a48=(a48*a52);
  a24=(a24+a48);
  a48=(a24/a32);
  a48=(a48*a23);
  a54=(a54+a48);
  a30=(a30*a19);
  a13=(a13*a00);
  a30=(a30-a13);
  a50=(a47*a50);
  a30=(a30-a50);
  a51=(a51*a47);
  a30=(a30-a51);
  a51=(a16*a14);
  a51=(a51*a15);
  a30=(a30-a51);
  a51=(a20*a46);
  a51=(a51*a15);
  a30=(a30-a51);
  a53=(a53*a47);
  a30=(a30-a53);
  a53=(a30/a32);
  a53=(a53*a28);
  a54=(a54+a53);
  a16=(a16*a46);
  a20=(a20*a14);
  a16=(a16-a20);
  a32=(a16/a32);
  a32=(a32*a31);
  a54=(a54+a32);
  if (res[0]!=0) res[0][13]=a54;
  a35=(a35*a40);
  a54=(a56/a35);
  a36=(a36-a25);
  a25=(a54*a36);
  a25=(a25*a34);
  a55=(a55-a25);
  a25=(a26/a35);
  a32=(a25*a36);
  a32=(a32*a37);
  a55=(a55+a32);
  a35=(a59/a35);
  a36=(a35*a36);
  a36=(a36*a39);
  a55=(a55+a36);
  a26=(a26*a55);
  a33=(a33-a12);
  a12=(a25*a33);
  a12=(a12*a37);
  a55=(a54*a33);
  a55=(a55*a34);
  a61=(a61+a55);
  a12=(a12-a61);
  a33=(a35*a33);
  a33=(a33*a39);
  a12=(a12+a33);
  a56=(a56*a12);
  a26=(a26-a56);
  a38=(a38-a29);
  a54=(a54*a38);
  a54=(a54*a34);
  a62=(a62-a54);
  a25=(a25*a38);
  a25=(a25*a37);
  a62=(a62+a25);
  a35=(a35*a38);
  a35=(a35*a39);
  a62=(a62+a35);
  a59=(a59*a62);
  a26=(a26+a59);
  a24=(a24/a40);
  a24=(a24*a34);
  a26=(a26+a24);
  a30=(a30/a40);
  a30=(a30*a37);
  a26=(a26+a30);
  a16=(a16/a40);
  a16=(a16*a39);
  a26=(a26+a16);
  if (res[0]!=0) res[0][14]=a26;
  a26=arg[2]? arg[2][3] : 0;
  if (res[0]!=0) res[0][15]=a26;
  a26=arg[2]? arg[2][4] : 0;
  if (res[0]!=0) res[0][16]=a26;
  a26=arg[2]? arg[2][5] : 0;
  if (res[0]!=0) res[0][17]=a26;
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

CASADI_SYMBOL_EXPORT casadi_int joint_to_actuator_motion_n_in(void) { return 6;}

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
    case 3: return "points";
    case 4: return "mass";
    case 5: return "branches";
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
    case 3: return casadi_s1;
    case 4: return casadi_s2;
    case 5: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* joint_to_actuator_motion_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int joint_to_actuator_motion_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int joint_to_actuator_motion_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 6*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


