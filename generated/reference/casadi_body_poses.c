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
static const casadi_int casadi_s1[3] = {210, 1, 1};

/* body_poses:(q[6])->(out[210]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46;
  a00=1.;
  a01=7.6923076923076916e+00;
  a02=2.9375000000000001e-01;
  a03=-5.0000000000000000e-01;
  a04=arg[0]? arg[0][0] : 0;
  a05=casadi_sq(a04);
  a03=(a03*a05);
  a02=(a02+a03);
  a03=-6.2500000000000000e-02;
  a02=(a02+a03);
  a01=(a01*a02);
  a03=casadi_sq(a01);
  a03=(a00-a03);
  a03=sqrt(a03);
  if (res[0]!=0) res[0][0]=a03;
  a05=(-a01);
  if (res[0]!=0) res[0][1]=a05;
  a06=0.;
  if (res[0]!=0) res[0][2]=a06;
  if (res[0]!=0) res[0][3]=a01;
  if (res[0]!=0) res[0][4]=a03;
  if (res[0]!=0) res[0][5]=a06;
  if (res[0]!=0) res[0][6]=a06;
  if (res[0]!=0) res[0][7]=a06;
  if (res[0]!=0) res[0][8]=a00;
  if (res[0]!=0) res[0][9]=a06;
  if (res[0]!=0) res[0][10]=a06;
  if (res[0]!=0) res[0][11]=a06;
  a07=9.2307692307692291e-01;
  a07=(a07*a02);
  a07=(-a07);
  if (res[0]!=0) res[0][12]=a07;
  a07=1.2000000000000000e-01;
  a07=(a07*a03);
  if (res[0]!=0) res[0][13]=a07;
  a07=5.5000000000000004e-01;
  if (res[0]!=0) res[0][14]=a07;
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
  a10=(a09+a10);
  a14=-4.2288546533112387e-01;
  a17=1.1363636363636362e+00;
  a17=(a17*a15);
  a15=casadi_sq(a17);
  a12=(a12-a15);
  a15=6.0412209333017697e-01;
  a15=(a15*a13);
  a15=casadi_sq(a15);
  a12=(a12-a15);
  a12=sqrt(a12);
  a14=(a14*a12);
  a10=(a10-a14);
  a14=-1.0500000000000000e+00;
  a14=(a10+a14);
  a15=(a08*a14);
  a18=3.4999999999999998e-01;
  a19=2.7853100187767641e+00;
  a20=(a19*a14);
  a20=casadi_sq(a20);
  a20=(a00-a20);
  a20=sqrt(a20);
  a21=(a18*a20);
  a15=(a15+a21);
  a21=(a07*a15);
  a07=(a07*a14);
  a14=-8.0000000000000002e-02;
  a14=(a14*a20);
  a07=(a07-a14);
  a08=(a08*a07);
  a21=(a21-a08);
  a08=-2.5547445255474449e-01;
  a08=(a08*a13);
  a08=(a18+a08);
  a13=9.0618313999526545e-01;
  a13=(a13*a12);
  a08=(a08+a13);
  a13=(a21*a08);
  a12=casadi_sq(a21);
  a13=(a13/a12);
  a14=(a13*a03);
  a20=2.3000000000000001e-01;
  a22=(a20+a17);
  a23=-4.5000000000000001e-01;
  a23=(a22+a23);
  a21=(a21*a23);
  a21=(a21/a12);
  a12=(a01*a21);
  a12=(a14-a12);
  if (res[0]!=0) res[0][15]=a12;
  a23=(a01*a13);
  a24=(a03*a21);
  a23=(a23+a24);
  a25=(-a23);
  if (res[0]!=0) res[0][16]=a25;
  if (res[0]!=0) res[0][17]=a06;
  a13=(a13*a01);
  a13=(a13+a24);
  if (res[0]!=0) res[0][18]=a13;
  a21=(a21*a01);
  a14=(a14-a21);
  if (res[0]!=0) res[0][19]=a14;
  if (res[0]!=0) res[0][20]=a06;
  if (res[0]!=0) res[0][21]=a06;
  if (res[0]!=0) res[0][22]=a06;
  if (res[0]!=0) res[0][23]=a00;
  a21=3.4615384615384612e+00;
  a21=(a21*a02);
  a24=(-a21);
  if (res[0]!=0) res[0][24]=a24;
  a26=4.5000000000000001e-01;
  a26=(a26*a03);
  if (res[0]!=0) res[0][25]=a26;
  a27=1.0500000000000000e+00;
  if (res[0]!=0) res[0][26]=a27;
  if (res[0]!=0) res[0][27]=a24;
  if (res[0]!=0) res[0][28]=a26;
  if (res[0]!=0) res[0][29]=a27;
  a15=(a19*a15);
  a28=(a12*a15);
  if (res[0]!=0) res[0][30]=a28;
  if (res[0]!=0) res[0][31]=a25;
  a19=(a19*a07);
  a12=(a12*a19);
  a25=(-a12);
  if (res[0]!=0) res[0][32]=a25;
  a25=(a13*a15);
  if (res[0]!=0) res[0][33]=a25;
  if (res[0]!=0) res[0][34]=a14;
  a13=(a13*a19);
  a29=(-a13);
  if (res[0]!=0) res[0][35]=a29;
  if (res[0]!=0) res[0][36]=a19;
  if (res[0]!=0) res[0][37]=a06;
  if (res[0]!=0) res[0][38]=a15;
  if (res[0]!=0) res[0][39]=a24;
  if (res[0]!=0) res[0][40]=a26;
  if (res[0]!=0) res[0][41]=a27;
  a24=1.7999999999999999e-01;
  a29=(a24*a28);
  a29=(a29-a21);
  if (res[0]!=0) res[0][42]=a29;
  a29=(a24*a25);
  a29=(a26+a29);
  if (res[0]!=0) res[0][43]=a29;
  a29=5.0135580337981756e-01;
  a29=(a29*a07);
  a29=(a27+a29);
  if (res[0]!=0) res[0][44]=a29;
  a29=-2.9999999999999999e-01;
  a29=(a10+a29);
  a30=-3.4999999999999998e-01;
  a30=(a08+a30);
  a31=casadi_sq(a30);
  a32=casadi_sq(a29);
  a31=(a31+a32);
  a31=sqrt(a31);
  a32=(a29/a31);
  a33=(a32*a03);
  if (res[0]!=0) res[0][45]=a33;
  if (res[0]!=0) res[0][46]=a05;
  a31=(a30/a31);
  a05=(a03*a31);
  if (res[0]!=0) res[0][47]=a05;
  a34=(a32*a01);
  if (res[0]!=0) res[0][48]=a34;
  if (res[0]!=0) res[0][49]=a03;
  a35=(a31*a01);
  if (res[0]!=0) res[0][50]=a35;
  a36=(-a31);
  if (res[0]!=0) res[0][51]=a36;
  if (res[0]!=0) res[0][52]=a06;
  if (res[0]!=0) res[0][53]=a32;
  a18=(a18*a03);
  a37=1.7692307692307692e+00;
  a37=(a37*a02);
  a37=(a18-a37);
  if (res[0]!=0) res[0][54]=a37;
  a38=2.6923076923076921e+00;
  a38=(a38*a02);
  a20=(a20*a03);
  a20=(a38+a20);
  if (res[0]!=0) res[0][55]=a20;
  if (res[0]!=0) res[0][56]=a09;
  a39=1.6923076923076921e+00;
  a39=(a39*a02);
  a39=(a37-a39);
  if (res[0]!=0) res[0][57]=a39;
  a39=2.2000000000000000e-01;
  a40=(a39*a03);
  a40=(a20+a40);
  if (res[0]!=0) res[0][58]=a40;
  if (res[0]!=0) res[0][59]=a09;
  a40=-2.0000000000000001e-01;
  a40=(a40*a03);
  a41=(a40/a04);
  if (res[0]!=0) res[0][60]=a41;
  a42=-1.5384615384615383e+00;
  a42=(a42*a02);
  a43=6.5000000000000002e-01;
  a42=(a42+a43);
  a04=(a42/a04);
  a43=(-a04);
  if (res[0]!=0) res[0][61]=a43;
  if (res[0]!=0) res[0][62]=a06;
  if (res[0]!=0) res[0][63]=a04;
  if (res[0]!=0) res[0][64]=a41;
  if (res[0]!=0) res[0][65]=a06;
  if (res[0]!=0) res[0][66]=a06;
  if (res[0]!=0) res[0][67]=a06;
  if (res[0]!=0) res[0][68]=a00;
  if (res[0]!=0) res[0][69]=a06;
  a44=-6.5000000000000002e-01;
  if (res[0]!=0) res[0][70]=a44;
  a45=2.5000000000000000e-01;
  if (res[0]!=0) res[0][71]=a45;
  a46=(a24*a41);
  if (res[0]!=0) res[0][72]=a46;
  a46=(a24*a04);
  a46=(a44+a46);
  if (res[0]!=0) res[0][73]=a46;
  if (res[0]!=0) res[0][74]=a45;
  if (res[0]!=0) res[0][75]=a41;
  if (res[0]!=0) res[0][76]=a43;
  if (res[0]!=0) res[0][77]=a06;
  if (res[0]!=0) res[0][78]=a04;
  if (res[0]!=0) res[0][79]=a41;
  if (res[0]!=0) res[0][80]=a06;
  if (res[0]!=0) res[0][81]=a06;
  if (res[0]!=0) res[0][82]=a06;
  if (res[0]!=0) res[0][83]=a00;
  if (res[0]!=0) res[0][84]=a40;
  a44=(a44+a42);
  if (res[0]!=0) res[0][85]=a44;
  if (res[0]!=0) res[0][86]=a45;
  a41=(a39*a41);
  a40=(a40-a41);
  if (res[0]!=0) res[0][87]=a40;
  a04=(a39*a04);
  a44=(a44-a04);
  if (res[0]!=0) res[0][88]=a44;
  if (res[0]!=0) res[0][89]=a45;
  if (res[0]!=0) res[0][90]=a33;
  a29=(a32*a29);
  a31=(a31*a30);
  a29=(a29+a31);
  a31=(a29/a11);
  a30=(a01*a31);
  a17=(a17/a11);
  a11=(a05*a17);
  a30=(a30+a11);
  a30=(-a30);
  if (res[0]!=0) res[0][91]=a30;
  a11=(a05*a31);
  a45=(a01*a17);
  a11=(a11-a45);
  if (res[0]!=0) res[0][92]=a11;
  if (res[0]!=0) res[0][93]=a34;
  a45=(a31*a03);
  a44=(a35*a17);
  a45=(a45-a44);
  if (res[0]!=0) res[0][94]=a45;
  a44=(a35*a31);
  a04=(a03*a17);
  a44=(a44+a04);
  if (res[0]!=0) res[0][95]=a44;
  if (res[0]!=0) res[0][96]=a36;
  a17=(a32*a17);
  a17=(-a17);
  if (res[0]!=0) res[0][97]=a17;
  a31=(a31*a32);
  if (res[0]!=0) res[0][98]=a31;
  if (res[0]!=0) res[0][99]=a37;
  if (res[0]!=0) res[0][100]=a20;
  if (res[0]!=0) res[0][101]=a09;
  a04=(a24*a11);
  a37=(a37+a04);
  if (res[0]!=0) res[0][102]=a37;
  a37=(a24*a44);
  a20=(a20+a37);
  if (res[0]!=0) res[0][103]=a20;
  a20=(a24*a31);
  a20=(a09+a20);
  if (res[0]!=0) res[0][104]=a20;
  if (res[0]!=0) res[0][105]=a33;
  if (res[0]!=0) res[0][106]=a30;
  if (res[0]!=0) res[0][107]=a11;
  if (res[0]!=0) res[0][108]=a34;
  if (res[0]!=0) res[0][109]=a45;
  if (res[0]!=0) res[0][110]=a44;
  if (res[0]!=0) res[0][111]=a36;
  if (res[0]!=0) res[0][112]=a17;
  if (res[0]!=0) res[0][113]=a31;
  a17=(a08*a03);
  a45=(a22*a01);
  a17=(a17-a45);
  if (res[0]!=0) res[0][114]=a17;
  a08=(a08*a01);
  a45=(a22*a03);
  a08=(a08+a45);
  if (res[0]!=0) res[0][115]=a08;
  if (res[0]!=0) res[0][116]=a10;
  a11=(a39*a11);
  a11=(a17-a11);
  if (res[0]!=0) res[0][117]=a11;
  a44=(a39*a44);
  a44=(a08-a44);
  if (res[0]!=0) res[0][118]=a44;
  a31=(a39*a31);
  a31=(a10-a31);
  if (res[0]!=0) res[0][119]=a31;
  if (res[0]!=0) res[0][120]=a33;
  a31=6.7000000000000004e-01;
  a22=(a31-a22);
  a22=(a22/a16);
  a44=(a05*a22);
  a29=(a29/a16);
  a16=(a01*a29);
  a44=(a44-a16);
  if (res[0]!=0) res[0][121]=a44;
  a05=(a05*a29);
  a01=(a01*a22);
  a05=(a05+a01);
  if (res[0]!=0) res[0][122]=a05;
  if (res[0]!=0) res[0][123]=a34;
  a01=(a35*a22);
  a16=(a29*a03);
  a01=(a01+a16);
  if (res[0]!=0) res[0][124]=a01;
  a35=(a35*a29);
  a16=(a03*a22);
  a35=(a35-a16);
  if (res[0]!=0) res[0][125]=a35;
  if (res[0]!=0) res[0][126]=a36;
  a22=(a32*a22);
  if (res[0]!=0) res[0][127]=a22;
  a29=(a29*a32);
  if (res[0]!=0) res[0][128]=a29;
  a32=5.1538461538461533e+00;
  a32=(a32*a02);
  a18=(a18-a32);
  if (res[0]!=0) res[0][129]=a18;
  a31=(a31*a03);
  a38=(a38+a31);
  if (res[0]!=0) res[0][130]=a38;
  if (res[0]!=0) res[0][131]=a09;
  a31=(a24*a05);
  a18=(a18+a31);
  if (res[0]!=0) res[0][132]=a18;
  a18=(a24*a35);
  a38=(a38+a18);
  if (res[0]!=0) res[0][133]=a38;
  a24=(a24*a29);
  a09=(a09+a24);
  if (res[0]!=0) res[0][134]=a09;
  if (res[0]!=0) res[0][135]=a33;
  if (res[0]!=0) res[0][136]=a44;
  if (res[0]!=0) res[0][137]=a05;
  if (res[0]!=0) res[0][138]=a34;
  if (res[0]!=0) res[0][139]=a01;
  if (res[0]!=0) res[0][140]=a35;
  if (res[0]!=0) res[0][141]=a36;
  if (res[0]!=0) res[0][142]=a22;
  if (res[0]!=0) res[0][143]=a29;
  if (res[0]!=0) res[0][144]=a17;
  if (res[0]!=0) res[0][145]=a08;
  if (res[0]!=0) res[0][146]=a10;
  a05=(a39*a05);
  a17=(a17-a05);
  if (res[0]!=0) res[0][147]=a17;
  a35=(a39*a35);
  a08=(a08-a35);
  if (res[0]!=0) res[0][148]=a08;
  a39=(a39*a29);
  a10=(a10-a39);
  if (res[0]!=0) res[0][149]=a10;
  if (res[0]!=0) res[0][150]=a28;
  a10=arg[0]? arg[0][3] : 0;
  a39=sin(a10);
  a29=(a12*a39);
  a10=cos(a10);
  a08=(a23*a10);
  a29=(a29+a08);
  a08=(-a29);
  if (res[0]!=0) res[0][151]=a08;
  a23=(a23*a39);
  a12=(a12*a10);
  a23=(a23-a12);
  if (res[0]!=0) res[0][152]=a23;
  if (res[0]!=0) res[0][153]=a25;
  a12=(a14*a10);
  a35=(a13*a39);
  a12=(a12-a35);
  if (res[0]!=0) res[0][154]=a12;
  a13=(a13*a10);
  a14=(a14*a39);
  a13=(a13+a14);
  a14=(-a13);
  if (res[0]!=0) res[0][155]=a14;
  if (res[0]!=0) res[0][156]=a19;
  a39=(a15*a39);
  if (res[0]!=0) res[0][157]=a39;
  a15=(a15*a10);
  if (res[0]!=0) res[0][158]=a15;
  a10=9.0000000000000002e-01;
  a14=(a10*a28);
  a14=(a14-a21);
  if (res[0]!=0) res[0][159]=a14;
  a10=(a10*a25);
  a26=(a26+a10);
  if (res[0]!=0) res[0][160]=a26;
  a10=2.5067790168990878e+00;
  a10=(a10*a07);
  a27=(a27+a10);
  if (res[0]!=0) res[0][161]=a27;
  a10=-5.9999999999999998e-02;
  a21=(a10*a28);
  a21=(a14+a21);
  if (res[0]!=0) res[0][162]=a21;
  a10=(a10*a25);
  a10=(a26+a10);
  if (res[0]!=0) res[0][163]=a10;
  a10=-1.6711860112660584e-01;
  a10=(a10*a07);
  a10=(a27+a10);
  if (res[0]!=0) res[0][164]=a10;
  a10=arg[0]? arg[0][4] : 0;
  a07=cos(a10);
  a21=(a28*a07);
  a10=sin(a10);
  a35=(a23*a10);
  a21=(a21-a35);
  if (res[0]!=0) res[0][165]=a21;
  if (res[0]!=0) res[0][166]=a08;
  a23=(a23*a07);
  a28=(a28*a10);
  a23=(a23+a28);
  if (res[0]!=0) res[0][167]=a23;
  a28=(a25*a07);
  a08=(a13*a10);
  a28=(a28+a08);
  if (res[0]!=0) res[0][168]=a28;
  if (res[0]!=0) res[0][169]=a12;
  a25=(a25*a10);
  a13=(a13*a07);
  a25=(a25-a13);
  if (res[0]!=0) res[0][170]=a25;
  a13=(a07*a19);
  a08=(a15*a10);
  a13=(a13-a08);
  if (res[0]!=0) res[0][171]=a13;
  if (res[0]!=0) res[0][172]=a39;
  a15=(a15*a07);
  a19=(a19*a10);
  a15=(a15+a19);
  if (res[0]!=0) res[0][173]=a15;
  if (res[0]!=0) res[0][174]=a14;
  if (res[0]!=0) res[0][175]=a26;
  if (res[0]!=0) res[0][176]=a27;
  a19=4.0000000000000001e-02;
  a10=(a19*a21);
  a10=(a14+a10);
  if (res[0]!=0) res[0][177]=a10;
  a10=(a19*a28);
  a10=(a26+a10);
  if (res[0]!=0) res[0][178]=a10;
  a19=(a19*a13);
  a19=(a27+a19);
  if (res[0]!=0) res[0][179]=a19;
  if (res[0]!=0) res[0][180]=a21;
  a19=arg[0]? arg[0][5] : 0;
  a10=sin(a19);
  a07=(a23*a10);
  a19=cos(a19);
  a08=(a29*a19);
  a07=(a07-a08);
  if (res[0]!=0) res[0][181]=a07;
  a23=(a23*a19);
  a29=(a29*a10);
  a23=(a23+a29);
  if (res[0]!=0) res[0][182]=a23;
  if (res[0]!=0) res[0][183]=a28;
  a29=(a12*a19);
  a08=(a25*a10);
  a29=(a29+a08);
  if (res[0]!=0) res[0][184]=a29;
  a25=(a25*a19);
  a12=(a12*a10);
  a25=(a25-a12);
  if (res[0]!=0) res[0][185]=a25;
  if (res[0]!=0) res[0][186]=a13;
  a12=(a39*a19);
  a08=(a15*a10);
  a12=(a12+a08);
  if (res[0]!=0) res[0][187]=a12;
  a15=(a15*a19);
  a39=(a39*a10);
  a15=(a15-a39);
  if (res[0]!=0) res[0][188]=a15;
  if (res[0]!=0) res[0][189]=a14;
  if (res[0]!=0) res[0][190]=a26;
  if (res[0]!=0) res[0][191]=a27;
  a39=8.9999999999999997e-02;
  a10=(a39*a21);
  a10=(a14+a10);
  if (res[0]!=0) res[0][192]=a10;
  a10=(a39*a28);
  a10=(a26+a10);
  if (res[0]!=0) res[0][193]=a10;
  a39=(a39*a13);
  a39=(a27+a39);
  if (res[0]!=0) res[0][194]=a39;
  if (res[0]!=0) res[0][195]=a21;
  if (res[0]!=0) res[0][196]=a07;
  if (res[0]!=0) res[0][197]=a23;
  if (res[0]!=0) res[0][198]=a28;
  if (res[0]!=0) res[0][199]=a29;
  if (res[0]!=0) res[0][200]=a25;
  if (res[0]!=0) res[0][201]=a13;
  if (res[0]!=0) res[0][202]=a12;
  if (res[0]!=0) res[0][203]=a15;
  a15=1.4999999999999999e-01;
  a21=(a15*a21);
  a14=(a14+a21);
  if (res[0]!=0) res[0][204]=a14;
  a28=(a15*a28);
  a26=(a26+a28);
  if (res[0]!=0) res[0][205]=a26;
  a15=(a15*a13);
  a27=(a27+a15);
  if (res[0]!=0) res[0][206]=a27;
  if (res[0]!=0) res[0][207]=a14;
  if (res[0]!=0) res[0][208]=a26;
  if (res[0]!=0) res[0][209]=a27;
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

CASADI_SYMBOL_EXPORT casadi_int body_poses_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int body_poses_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real body_poses_default_in(casadi_int i) {
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* body_poses_name_in(casadi_int i) {
  switch (i) {
    case 0: return "q";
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
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* body_poses_sparsity_out(casadi_int i) {
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int body_poses_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int body_poses_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}


