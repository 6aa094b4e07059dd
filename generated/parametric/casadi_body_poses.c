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
  #define CASADI_PREFIX(ID) casadi_body_poses_ ## ID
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
CASADI_SYMBOL_EXPORT void casadi_body_poses_casadi_version(int* major, int* minor, int* patch) {
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int casadi_body_poses_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int casadi_body_poses_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {24, 1, 1};
static const casadi_int casadi_s2[3] = {81, 1, 1};
static const casadi_int casadi_s3[3] = {7, 1, 1};
static const casadi_int casadi_s4[3] = {210, 1, 1};

/* body_poses:(q[6],points[24],mass[81],branches[7])->(out[210]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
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
  a08=(a08*a10);
  a02=(a02+a08);
  a07=(a04*a07);
  a02=(a02-a07);
  a07=(a01*a05);
  a08=(a03*a06);
  a07=(a07+a08);
  a08=casadi_sq(a07);
  a10=(a03*a05);
  a11=(a01*a06);
  a10=(a10-a11);
  a11=casadi_sq(a10);
  a08=(a08+a11);
  a08=sqrt(a08);
  a02=(a02/a08);
  a11=(a02*a07);
  a12=arg[3]? arg[3][0] : 0;
  a13=1.;
  a14=casadi_sq(a02);
  a14=(a13-a14);
  a14=sqrt(a14);
  a12=(a12*a14);
  a14=(a12*a10);
  a11=(a11-a14);
  a11=(a11/a08);
  if (res[0]!=0) res[0][0]=a11;
  a02=(a02*a10);
  a12=(a12*a07);
  a02=(a02+a12);
  a02=(a02/a08);
  a08=(-a02);
  if (res[0]!=0) res[0][1]=a08;
  a12=0.;
  if (res[0]!=0) res[0][2]=a12;
  if (res[0]!=0) res[0][3]=a02;
  if (res[0]!=0) res[0][4]=a11;
  if (res[0]!=0) res[0][5]=a12;
  if (res[0]!=0) res[0][6]=a12;
  if (res[0]!=0) res[0][7]=a12;
  if (res[0]!=0) res[0][8]=a13;
  if (res[0]!=0) res[0][9]=a12;
  if (res[0]!=0) res[0][10]=a12;
  if (res[0]!=0) res[0][11]=a12;
  a07=arg[2]? arg[2][4] : 0;
  a10=(a07*a11);
  a14=arg[2]? arg[2][5] : 0;
  a15=(a02*a14);
  a10=(a10-a15);
  if (res[0]!=0) res[0][12]=a10;
  a07=(a07*a02);
  a14=(a14*a11);
  a07=(a07+a14);
  if (res[0]!=0) res[0][13]=a07;
  a07=arg[2]? arg[2][6] : 0;
  if (res[0]!=0) res[0][14]=a07;
  a07=arg[1]? arg[1][16] : 0;
  a14=arg[1]? arg[1][10] : 0;
  a10=arg[0]? arg[0][1] : 0;
  a15=casadi_sq(a10);
  a16=arg[1]? arg[1][13] : 0;
  a17=(a16-a14);
  a17=casadi_sq(a17);
  a17=(a15+a17);
  a18=arg[0]? arg[0][2] : 0;
  a19=casadi_sq(a18);
  a17=(a17-a19);
  a19=-2.;
  a19=(a19*a14);
  a20=(2.*a16);
  a20=(a19+a20);
  a17=(a17/a20);
  a20=(a14+a17);
  a21=arg[1]? arg[1][7] : 0;
  a22=(a20-a21);
  a23=(a07*a22);
  a24=arg[1]? arg[1][15] : 0;
  a25=arg[1]? arg[1][17] : 0;
  a26=arg[1]? arg[1][11] : 0;
  a27=arg[1]? arg[1][6] : 0;
  a28=arg[1]? arg[1][9] : 0;
  a29=(a27-a28);
  a30=casadi_sq(a29);
  a31=(a15+a30);
  a32=(a21-a14);
  a32=casadi_sq(a32);
  a31=(a31+a32);
  a32=arg[1]? arg[1][8] : 0;
  a33=(a32-a26);
  a34=casadi_sq(a33);
  a31=(a31+a34);
  a35=casadi_sq(a24);
  a31=(a31-a35);
  a36=casadi_sq(a07);
  a31=(a31-a36);
  a37=casadi_sq(a25);
  a31=(a31-a37);
  a38=(2.*a21);
  a19=(a19+a38);
  a19=(a17*a19);
  a31=(a31-a19);
  a30=(a30+a34);
  a30=sqrt(a30);
  a31=(a31/a30);
  a00=(a00*a31);
  a31=(a00/a30);
  a34=(a31*a33);
  a34=(a26+a34);
  a19=arg[3]? arg[3][2] : 0;
  a38=casadi_sq(a17);
  a15=(a15-a38);
  a00=casadi_sq(a00);
  a15=(a15-a00);
  a15=sqrt(a15);
  a19=(a19*a15);
  a19=(a19/a30);
  a30=(a19*a29);
  a34=(a34-a30);
  a30=(a34-a32);
  a35=(a35+a37);
  a35=sqrt(a35);
  a30=(a30/a35);
  a37=(a25*a30);
  a15=arg[3]? arg[3][1] : 0;
  a00=casadi_sq(a30);
  a00=(a13-a00);
  a00=sqrt(a00);
  a15=(a15*a00);
  a00=(a24*a15);
  a37=(a37-a00);
  a37=(a37/a35);
  a00=(a24*a37);
  a24=(a24*a30);
  a15=(a25*a15);
  a24=(a24+a15);
  a24=(a24/a35);
  a25=(a25*a24);
  a00=(a00-a25);
  a31=(a31*a29);
  a31=(a28+a31);
  a19=(a19*a33);
  a31=(a31+a19);
  a19=(a31-a27);
  a33=(a00*a19);
  a23=(a23+a33);
  a33=casadi_sq(a00);
  a36=(a36+a33);
  a23=(a23/a36);
  a33=(a23*a11);
  a00=(a00*a22);
  a07=(a07*a19);
  a00=(a00-a07);
  a00=(a00/a36);
  a36=(a02*a00);
  a36=(a33-a36);
  if (res[0]!=0) res[0][15]=a36;
  a07=(a02*a23);
  a19=(a11*a00);
  a07=(a07+a19);
  a22=(-a07);
  if (res[0]!=0) res[0][16]=a22;
  if (res[0]!=0) res[0][17]=a12;
  a23=(a23*a02);
  a23=(a23+a19);
  if (res[0]!=0) res[0][18]=a23;
  a00=(a00*a02);
  a33=(a33-a00);
  if (res[0]!=0) res[0][19]=a33;
  if (res[0]!=0) res[0][20]=a12;
  if (res[0]!=0) res[0][21]=a12;
  if (res[0]!=0) res[0][22]=a12;
  if (res[0]!=0) res[0][23]=a13;
  a00=(a27*a11);
  a19=(a21*a02);
  a00=(a00-a19);
  if (res[0]!=0) res[0][24]=a00;
  a27=(a27*a02);
  a21=(a21*a11);
  a27=(a27+a21);
  if (res[0]!=0) res[0][25]=a27;
  if (res[0]!=0) res[0][26]=a32;
  a21=arg[2]? arg[2][14] : 0;
  a19=(a36*a21);
  a19=(a00+a19);
  a29=arg[2]? arg[2][15] : 0;
  a25=(a07*a29);
  a19=(a19-a25);
  if (res[0]!=0) res[0][27]=a19;
  a21=(a23*a21);
  a21=(a27+a21);
  a29=(a33*a29);
  a21=(a21+a29);
  if (res[0]!=0) res[0][28]=a21;
  a21=arg[2]? arg[2][16] : 0;
  a21=(a32+a21);
  if (res[0]!=0) res[0][29]=a21;
  a21=(a36*a37);
  if (res[0]!=0) res[0][30]=a21;
  if (res[0]!=0) res[0][31]=a22;
  a36=(a36*a24);
  a22=(-a36);
  if (res[0]!=0) res[0][32]=a22;
  a22=(a23*a37);
  if (res[0]!=0) res[0][33]=a22;
  if (res[0]!=0) res[0][34]=a33;
  a23=(a23*a24);
  a29=(-a23);
  if (res[0]!=0) res[0][35]=a29;
  if (res[0]!=0) res[0][36]=a24;
  if (res[0]!=0) res[0][37]=a12;
  if (res[0]!=0) res[0][38]=a37;
  if (res[0]!=0) res[0][39]=a00;
  if (res[0]!=0) res[0][40]=a27;
  if (res[0]!=0) res[0][41]=a32;
  a29=arg[2]? arg[2][24] : 0;
  a19=(a21*a29);
  a19=(a00+a19);
  a25=arg[2]? arg[2][26] : 0;
  a35=(a36*a25);
  a19=(a19-a35);
  a35=arg[2]? arg[2][25] : 0;
  a15=(a07*a35);
  a19=(a19-a15);
  if (res[0]!=0) res[0][42]=a19;
  a19=(a22*a29);
  a19=(a27+a19);
  a15=(a23*a25);
  a19=(a19-a15);
  a35=(a33*a35);
  a19=(a19+a35);
  if (res[0]!=0) res[0][43]=a19;
  a25=(a37*a25);
  a25=(a32+a25);
  a29=(a29*a24);
  a25=(a25+a29);
  if (res[0]!=0) res[0][44]=a25;
  a25=arg[3]? arg[3][3] : 0;
  a29=(a31-a28);
  a19=casadi_sq(a29);
  a35=(a34-a26);
  a15=casadi_sq(a35);
  a19=(a19+a15);
  a19=sqrt(a19);
  a25=(a25/a19);
  a19=(a25*a35);
  a15=(a19*a11);
  if (res[0]!=0) res[0][45]=a15;
  if (res[0]!=0) res[0][46]=a08;
  a25=(a25*a29);
  a08=(a11*a25);
  if (res[0]!=0) res[0][47]=a08;
  a30=(a19*a02);
  if (res[0]!=0) res[0][48]=a30;
  if (res[0]!=0) res[0][49]=a11;
  a38=(a25*a02);
  if (res[0]!=0) res[0][50]=a38;
  a39=(-a25);
  if (res[0]!=0) res[0][51]=a39;
  if (res[0]!=0) res[0][52]=a12;
  if (res[0]!=0) res[0][53]=a19;
  a40=(a28*a11);
  a41=(a14*a02);
  a40=(a40-a41);
  if (res[0]!=0) res[0][54]=a40;
  a28=(a28*a02);
  a14=(a14*a11);
  a28=(a28+a14);
  if (res[0]!=0) res[0][55]=a28;
  if (res[0]!=0) res[0][56]=a26;
  a14=arg[2]? arg[2][35] : 0;
  a41=(a02*a14);
  a41=(a40-a41);
  a42=arg[2]? arg[2][34] : 0;
  a43=(a15*a42);
  a41=(a41+a43);
  a43=arg[2]? arg[2][36] : 0;
  a44=(a08*a43);
  a41=(a41+a44);
  if (res[0]!=0) res[0][57]=a41;
  a41=(a30*a42);
  a41=(a28+a41);
  a44=(a38*a43);
  a41=(a41+a44);
  a14=(a14*a11);
  a41=(a41+a14);
  if (res[0]!=0) res[0][58]=a41;
  a42=(a25*a42);
  a42=(a26-a42);
  a43=(a43*a19);
  a42=(a42+a43);
  if (res[0]!=0) res[0][59]=a42;
  a42=(a05*a11);
  a43=(a06*a02);
  a42=(a42-a43);
  a43=(a42-a01);
  a43=(a43/a09);
  if (res[0]!=0) res[0][60]=a43;
  a05=(a05*a02);
  a06=(a06*a11);
  a05=(a05+a06);
  a06=(a05-a03);
  a06=(a06/a09);
  a09=(-a06);
  if (res[0]!=0) res[0][61]=a09;
  if (res[0]!=0) res[0][62]=a12;
  if (res[0]!=0) res[0][63]=a06;
  if (res[0]!=0) res[0][64]=a43;
  if (res[0]!=0) res[0][65]=a12;
  if (res[0]!=0) res[0][66]=a12;
  if (res[0]!=0) res[0][67]=a12;
  if (res[0]!=0) res[0][68]=a13;
  if (res[0]!=0) res[0][69]=a01;
  if (res[0]!=0) res[0][70]=a03;
  if (res[0]!=0) res[0][71]=a04;
  a41=arg[2]? arg[2][74] : 0;
  a14=(a43*a41);
  a01=(a01+a14);
  if (res[0]!=0) res[0][72]=a01;
  a01=(a41*a06);
  a03=(a03+a01);
  if (res[0]!=0) res[0][73]=a03;
  if (res[0]!=0) res[0][74]=a04;
  if (res[0]!=0) res[0][75]=a43;
  if (res[0]!=0) res[0][76]=a09;
  if (res[0]!=0) res[0][77]=a12;
  if (res[0]!=0) res[0][78]=a06;
  if (res[0]!=0) res[0][79]=a43;
  if (res[0]!=0) res[0][80]=a12;
  if (res[0]!=0) res[0][81]=a12;
  if (res[0]!=0) res[0][82]=a12;
  if (res[0]!=0) res[0][83]=a13;
  if (res[0]!=0) res[0][84]=a42;
  if (res[0]!=0) res[0][85]=a05;
  if (res[0]!=0) res[0][86]=a04;
  a13=arg[2]? arg[2][78] : 0;
  a43=(a43*a13);
  a42=(a42-a43);
  if (res[0]!=0) res[0][87]=a42;
  a06=(a13*a06);
  a05=(a05-a06);
  if (res[0]!=0) res[0][88]=a05;
  if (res[0]!=0) res[0][89]=a04;
  if (res[0]!=0) res[0][90]=a15;
  a35=(a19*a35);
  a25=(a25*a29);
  a35=(a35+a25);
  a25=(a35/a10);
  a29=(a02*a25);
  a17=(a17/a10);
  a10=(a08*a17);
  a29=(a29+a10);
  a29=(-a29);
  if (res[0]!=0) res[0][91]=a29;
  a10=(a08*a25);
  a04=(a02*a17);
  a10=(a10-a04);
  if (res[0]!=0) res[0][92]=a10;
  if (res[0]!=0) res[0][93]=a30;
  a04=(a25*a11);
  a05=(a38*a17);
  a04=(a04-a05);
  if (res[0]!=0) res[0][94]=a04;
  a05=(a38*a25);
  a06=(a11*a17);
  a05=(a05+a06);
  if (res[0]!=0) res[0][95]=a05;
  if (res[0]!=0) res[0][96]=a39;
  a17=(a19*a17);
  a17=(-a17);
  if (res[0]!=0) res[0][97]=a17;
  a25=(a25*a19);
  if (res[0]!=0) res[0][98]=a25;
  if (res[0]!=0) res[0][99]=a40;
  if (res[0]!=0) res[0][100]=a28;
  if (res[0]!=0) res[0][101]=a26;
  a06=(a10*a41);
  a40=(a40+a06);
  if (res[0]!=0) res[0][102]=a40;
  a40=(a05*a41);
  a28=(a28+a40);
  if (res[0]!=0) res[0][103]=a28;
  a28=(a25*a41);
  a26=(a26+a28);
  if (res[0]!=0) res[0][104]=a26;
  if (res[0]!=0) res[0][105]=a15;
  if (res[0]!=0) res[0][106]=a29;
  if (res[0]!=0) res[0][107]=a10;
  if (res[0]!=0) res[0][108]=a30;
  if (res[0]!=0) res[0][109]=a04;
  if (res[0]!=0) res[0][110]=a05;
  if (res[0]!=0) res[0][111]=a39;
  if (res[0]!=0) res[0][112]=a17;
  if (res[0]!=0) res[0][113]=a25;
  a17=(a31*a11);
  a04=(a20*a02);
  a17=(a17-a04);
  if (res[0]!=0) res[0][114]=a17;
  a31=(a31*a02);
  a04=(a20*a11);
  a31=(a31+a04);
  if (res[0]!=0) res[0][115]=a31;
  if (res[0]!=0) res[0][116]=a34;
  a10=(a10*a13);
  a10=(a17-a10);
  if (res[0]!=0) res[0][117]=a10;
  a05=(a05*a13);
  a05=(a31-a05);
  if (res[0]!=0) res[0][118]=a05;
  a25=(a25*a13);
  a25=(a34-a25);
  if (res[0]!=0) res[0][119]=a25;
  if (res[0]!=0) res[0][120]=a15;
  a20=(a16-a20);
  a20=(a20/a18);
  a25=(a08*a20);
  a35=(a35/a18);
  a18=(a02*a35);
  a25=(a25-a18);
  if (res[0]!=0) res[0][121]=a25;
  a08=(a08*a35);
  a18=(a02*a20);
  a08=(a08+a18);
  if (res[0]!=0) res[0][122]=a08;
  if (res[0]!=0) res[0][123]=a30;
  a18=(a38*a20);
  a05=(a35*a11);
  a18=(a18+a05);
  if (res[0]!=0) res[0][124]=a18;
  a38=(a38*a35);
  a05=(a11*a20);
  a38=(a38-a05);
  if (res[0]!=0) res[0][125]=a38;
  if (res[0]!=0) res[0][126]=a39;
  a20=(a19*a20);
  if (res[0]!=0) res[0][127]=a20;
  a35=(a35*a19);
  if (res[0]!=0) res[0][128]=a35;
  a19=arg[1]? arg[1][12] : 0;
  a05=(a19*a11);
  a10=(a16*a02);
  a05=(a05-a10);
  if (res[0]!=0) res[0][129]=a05;
  a19=(a19*a02);
  a16=(a16*a11);
  a19=(a19+a16);
  if (res[0]!=0) res[0][130]=a19;
  a16=arg[1]? arg[1][14] : 0;
  if (res[0]!=0) res[0][131]=a16;
  a11=(a08*a41);
  a05=(a05+a11);
  if (res[0]!=0) res[0][132]=a05;
  a05=(a38*a41);
  a19=(a19+a05);
  if (res[0]!=0) res[0][133]=a19;
  a41=(a35*a41);
  a16=(a16+a41);
  if (res[0]!=0) res[0][134]=a16;
  if (res[0]!=0) res[0][135]=a15;
  if (res[0]!=0) res[0][136]=a25;
  if (res[0]!=0) res[0][137]=a08;
  if (res[0]!=0) res[0][138]=a30;
  if (res[0]!=0) res[0][139]=a18;
  if (res[0]!=0) res[0][140]=a38;
  if (res[0]!=0) res[0][141]=a39;
  if (res[0]!=0) res[0][142]=a20;
  if (res[0]!=0) res[0][143]=a35;
  if (res[0]!=0) res[0][144]=a17;
  if (res[0]!=0) res[0][145]=a31;
  if (res[0]!=0) res[0][146]=a34;
  a08=(a08*a13);
  a17=(a17-a08);
  if (res[0]!=0) res[0][147]=a17;
  a38=(a38*a13);
  a31=(a31-a38);
  if (res[0]!=0) res[0][148]=a31;
  a35=(a35*a13);
  a34=(a34-a35);
  if (res[0]!=0) res[0][149]=a34;
  if (res[0]!=0) res[0][150]=a21;
  a34=arg[0]? arg[0][3] : 0;
  a35=sin(a34);
  a13=(a36*a35);
  a34=cos(a34);
  a31=(a07*a34);
  a13=(a13+a31);
  a31=(-a13);
  if (res[0]!=0) res[0][151]=a31;
  a38=(a07*a35);
  a17=(a36*a34);
  a38=(a38-a17);
  if (res[0]!=0) res[0][152]=a38;
  if (res[0]!=0) res[0][153]=a22;
  a17=(a33*a34);
  a08=(a23*a35);
  a17=(a17-a08);
  if (res[0]!=0) res[0][154]=a17;
  a08=(a23*a34);
  a20=(a33*a35);
  a08=(a08+a20);
  a20=(-a08);
  if (res[0]!=0) res[0][155]=a20;
  if (res[0]!=0) res[0][156]=a24;
  a35=(a37*a35);
  if (res[0]!=0) res[0][157]=a35;
  a34=(a37*a34);
  if (res[0]!=0) res[0][158]=a34;
  a20=arg[1]? arg[1][18] : 0;
  a39=(a21*a20);
  a00=(a00+a39);
  a39=arg[1]? arg[1][20] : 0;
  a36=(a36*a39);
  a00=(a00-a36);
  a36=arg[1]? arg[1][19] : 0;
  a07=(a07*a36);
  a00=(a00-a07);
  if (res[0]!=0) res[0][159]=a00;
  a07=(a22*a20);
  a27=(a27+a07);
  a23=(a23*a39);
  a27=(a27-a23);
  a33=(a33*a36);
  a27=(a27+a33);
  if (res[0]!=0) res[0][160]=a27;
  a20=(a20*a24);
  a32=(a32+a20);
  a39=(a39*a37);
  a32=(a32+a39);
  if (res[0]!=0) res[0][161]=a32;
  a39=arg[2]? arg[2][45] : 0;
  a37=(a13*a39);
  a37=(a00-a37);
  a20=arg[2]? arg[2][46] : 0;
  a33=(a38*a20);
  a37=(a37+a33);
  a33=arg[2]? arg[2][44] : 0;
  a36=(a21*a33);
  a37=(a37+a36);
  if (res[0]!=0) res[0][162]=a37;
  a37=(a17*a39);
  a37=(a27+a37);
  a36=(a08*a20);
  a37=(a37-a36);
  a36=(a22*a33);
  a37=(a37+a36);
  if (res[0]!=0) res[0][163]=a37;
  a39=(a35*a39);
  a39=(a32+a39);
  a20=(a34*a20);
  a39=(a39+a20);
  a33=(a33*a24);
  a39=(a39+a33);
  if (res[0]!=0) res[0][164]=a39;
  a39=arg[0]? arg[0][4] : 0;
  a33=cos(a39);
  a20=(a21*a33);
  a39=sin(a39);
  a37=(a38*a39);
  a20=(a20-a37);
  if (res[0]!=0) res[0][165]=a20;
  if (res[0]!=0) res[0][166]=a31;
  a38=(a38*a33);
  a21=(a21*a39);
  a38=(a38+a21);
  if (res[0]!=0) res[0][167]=a38;
  a21=(a22*a33);
  a31=(a08*a39);
  a21=(a21+a31);
  if (res[0]!=0) res[0][168]=a21;
  if (res[0]!=0) res[0][169]=a17;
  a22=(a22*a39);
  a08=(a08*a33);
  a22=(a22-a08);
  if (res[0]!=0) res[0][170]=a22;
  a08=(a33*a24);
  a31=(a34*a39);
  a08=(a08-a31);
  if (res[0]!=0) res[0][171]=a08;
  if (res[0]!=0) res[0][172]=a35;
  a34=(a34*a33);
  a24=(a24*a39);
  a34=(a34+a24);
  if (res[0]!=0) res[0][173]=a34;
  if (res[0]!=0) res[0][174]=a00;
  if (res[0]!=0) res[0][175]=a27;
  if (res[0]!=0) res[0][176]=a32;
  a24=arg[2]? arg[2][55] : 0;
  a39=(a13*a24);
  a39=(a00-a39);
  a33=arg[2]? arg[2][54] : 0;
  a31=(a20*a33);
  a39=(a39+a31);
  a31=arg[2]? arg[2][56] : 0;
  a37=(a38*a31);
  a39=(a39+a37);
  if (res[0]!=0) res[0][177]=a39;
  a39=(a17*a24);
  a39=(a27+a39);
  a37=(a21*a33);
  a39=(a39+a37);
  a37=(a22*a31);
  a39=(a39+a37);
  if (res[0]!=0) res[0][178]=a39;
  a24=(a35*a24);
  a24=(a32+a24);
  a33=(a08*a33);
  a24=(a24+a33);
  a31=(a34*a31);
  a24=(a24+a31);
  if (res[0]!=0) res[0][179]=a24;
  if (res[0]!=0) res[0][180]=a20;
  a24=arg[0]? arg[0][5] : 0;
  a31=sin(a24);
  a33=(a38*a31);
  a24=cos(a24);
  a39=(a13*a24);
  a33=(a33-a39);
  if (res[0]!=0) res[0][181]=a33;
  a38=(a38*a24);
  a13=(a13*a31);
  a38=(a38+a13);
  if (res[0]!=0) res[0][182]=a38;
  if (res[0]!=0) res[0][183]=a21;
  a13=(a17*a24);
  a39=(a22*a31);
  a13=(a13+a39);
  if (res[0]!=0) res[0][184]=a13;
  a22=(a22*a24);
  a17=(a17*a31);
  a22=(a22-a17);
  if (res[0]!=0) res[0][185]=a22;
  if (res[0]!=0) res[0][186]=a08;
  a17=(a35*a24);
  a39=(a34*a31);
  a17=(a17+a39);
  if (res[0]!=0) res[0][187]=a17;
  a34=(a34*a24);
  a35=(a35*a31);
  a34=(a34-a35);
  if (res[0]!=0) res[0][188]=a34;
  if (res[0]!=0) res[0][189]=a00;
  if (res[0]!=0) res[0][190]=a27;
  if (res[0]!=0) res[0][191]=a32;
  a35=arg[2]? arg[2][64] : 0;
  a31=(a20*a35);
  a31=(a00+a31);
  a24=arg[2]? arg[2][65] : 0;
  a39=(a33*a24);
  a31=(a31+a39);
  a39=arg[2]? arg[2][66] : 0;
  a37=(a38*a39);
  a31=(a31+a37);
  if (res[0]!=0) res[0][192]=a31;
  a31=(a21*a35);
  a31=(a27+a31);
  a37=(a13*a24);
  a31=(a31+a37);
  a37=(a22*a39);
  a31=(a31+a37);
  if (res[0]!=0) res[0][193]=a31;
  a35=(a08*a35);
  a35=(a32+a35);
  a24=(a17*a24);
  a35=(a35+a24);
  a39=(a34*a39);
  a35=(a35+a39);
  if (res[0]!=0) res[0][194]=a35;
  if (res[0]!=0) res[0][195]=a20;
  if (res[0]!=0) res[0][196]=a33;
  if (res[0]!=0) res[0][197]=a38;
  if (res[0]!=0) res[0][198]=a21;
  if (res[0]!=0) res[0][199]=a13;
  if (res[0]!=0) res[0][200]=a22;
  if (res[0]!=0) res[0][201]=a08;
  if (res[0]!=0) res[0][202]=a17;
  if (res[0]!=0) res[0][203]=a34;
  a35=arg[1]? arg[1][21] : 0;
  a20=(a20*a35);
  a00=(a00+a20);
  a20=arg[1]? arg[1][22] : 0;
  a33=(a33*a20);
  a00=(a00+a33);
  a33=arg[1]? arg[1][23] : 0;
  a38=(a38*a33);
  a00=(a00+a38);
  if (res[0]!=0) res[0][204]=a00;
  a21=(a21*a35);
  a27=(a27+a21);
  a13=(a13*a20);
  a27=(a27+a13);
  a22=(a22*a33);
  a27=(a27+a22);
  if (res[0]!=0) res[0][205]=a27;
  a08=(a08*a35);
  a32=(a32+a08);
  a17=(a17*a20);
  a32=(a32+a17);
  a34=(a34*a33);
  a32=(a32+a34);
  if (res[0]!=0) res[0][206]=a32;
  if (res[0]!=0) res[0][207]=a00;
  if (res[0]!=0) res[0][208]=a27;
  if (res[0]!=0) res[0][209]=a32;
  return 0;
}

CASADI_SYMBOL_EXPORT int body_poses(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int body_poses_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void body_poses_release(int mem) {
}

CASADI_SYMBOL_EXPORT void body_poses_incref(void) {
}

CASADI_SYMBOL_EXPORT void body_poses_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int body_poses_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int body_poses_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real body_poses_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* body_poses_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
    case 1: return "points";
    case 2: return "mass";
    case 3: return "branches";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* body_poses_name_out(casadi_int i) {
  switch (i) {
    case 0: return "out";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* body_poses_sparsity_in(casadi_int i) {
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s2;
    case 3: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* body_poses_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s4;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int body_poses_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int body_poses_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


