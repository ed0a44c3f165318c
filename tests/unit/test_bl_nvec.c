/* test_bl_nvec.c: the compiled vector kernels of bl_nvec.c against the
 * SUNDIALS library's own serial operations on the same data: every
 * operation bli_nvec_fast installs, with the coefficient cases of
 * N_VLinearSum (a = b, a = -b, a or b = +-1, z aliasing x or y) and the
 * fused operations that fall back on them, must give the same numbers
 * (to the last bit; == also takes -0 for +0); clones keep the kernels. */
#include "tlib.h"
#include "solve/bl_step.h"
#include <nvector/nvector_serial.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

enum { LEN = 37 };

static void fill(N_Vector v, double s)
{
	double *d = N_VGetArrayPointer(v);
	for (int i = 0; i < LEN; i++)
		d[i] = sin(s + 1.7 * i) * pow(10.0, (i % 7) - 3);
}

static int same(N_Vector a, N_Vector b)
{
	const double *x = N_VGetArrayPointer(a), *y = N_VGetArrayPointer(b);
	for (int i = 0; i < LEN; i++)
		if (!(x[i] == y[i]))
			return 0;
	return 1;
}

/* two sets of vectors, F with the kernels and P plain, equal data */
typedef struct { N_Vector x, y, z; } set;

static void load(set *s, double a)
{
	fill(s->x, a);
	fill(s->y, a + 0.5);
	fill(s->z, a + 0.9);
}

int main(void)
{
	SUNContext ctx;
	if (SUNContext_Create(NULL, &ctx)) return 1;
	N_Vector f0 = N_VNew_Serial(LEN, ctx);
	bli_nvec_fast(f0);
	set F = { f0, N_VClone(f0), N_VClone(f0) };
	set P = { N_VNew_Serial(LEN, ctx), N_VNew_Serial(LEN, ctx), N_VNew_Serial(LEN, ctx) };
	CHECK(F.y->ops->nvlinearsum == f0->ops->nvlinearsum && f0->ops->nvlinearsum != P.x->ops->nvlinearsum,
	      "a clone keeps the kernels, a plain vector has the library's");
	double ab[][2] = { { 1, 1 }, { 1, -1 }, { -1, 1 }, { -1, -1 }, { 2.5, 2.5 }, { 3.1, -3.1 },
			   { 1, 0.37 }, { 0.37, 1 }, { -1, 0.37 }, { 0.37, -1 }, { 0.3, -7.0 }, { 0, 2.0 } };
	for (int k = 0; k < 12; k++) {
		double a = ab[k][0], b = ab[k][1];
		char nm[120];
		load(&F, k); load(&P, k);
		N_VLinearSum(a, F.x, b, F.y, F.z);
		N_VLinearSum(a, P.x, b, P.y, P.z);
		int ok = same(F.z, P.z);
		N_VLinearSum(a, F.x, b, F.y, F.y);      /* z = y */
		N_VLinearSum(a, P.x, b, P.y, P.y);
		ok &= same(F.y, P.y);
		N_VLinearSum(a, F.x, b, F.y, F.x);      /* z = x */
		N_VLinearSum(a, P.x, b, P.y, P.x);
		ok &= same(F.x, P.x);
		snprintf(nm, sizeof nm, "N_VLinearSum(a = %g, b = %g), z apart, z = y, z = x", a, b);
		CHECK(ok, nm);
	}
	load(&F, 1); load(&P, 1);
	N_VProd(F.x, F.y, F.z); N_VProd(P.x, P.y, P.z);
	int ok = same(F.z, P.z);
	N_VDiv(F.x, F.y, F.z); N_VDiv(P.x, P.y, P.z);
	ok &= same(F.z, P.z);
	N_VAbs(F.x, F.z); N_VAbs(P.x, P.z);
	ok &= same(F.z, P.z);
	N_VInv(F.y, F.z); N_VInv(P.y, P.z);
	ok &= same(F.z, P.z);
	N_VAddConst(F.x, 0.3, F.z); N_VAddConst(P.x, 0.3, P.z);
	ok &= same(F.z, P.z);
	double cs[] = { 1.0, -1.0, 0.77 };
	for (int k = 0; k < 3; k++) {
		N_VScale(cs[k], F.x, F.z); N_VScale(cs[k], P.x, P.z);
		ok &= same(F.z, P.z);
		N_VScale(cs[k], F.y, F.y); N_VScale(cs[k], P.y, P.y);
		ok &= same(F.y, P.y);
	}
	N_VConst(2.5, F.z); N_VConst(2.5, P.z);
	ok &= same(F.z, P.z);
	CHECK(ok, "N_VProd, N_VDiv, N_VAbs, N_VInv, N_VAddConst, N_VScale (c = 1, -1, other; z = x), N_VConst");
	load(&F, 2); load(&P, 2);
	N_VAbs(F.y, F.y); N_VAbs(P.y, P.y);
	CHECK(N_VWrmsNorm(F.x, F.y) == N_VWrmsNorm(P.x, P.y) && N_VDotProd(F.x, F.y) == N_VDotProd(P.x, P.y) &&
	      N_VMaxNorm(F.x) == N_VMaxNorm(P.x) && N_VWSqrSumLocal(F.x, F.y) == N_VWSqrSumLocal(P.x, P.y),
	      "N_VWrmsNorm, N_VDotProd, N_VMaxNorm, N_VWSqrSumLocal");
	/* the fused operations fall back on the kernels */
	double c[3] = { 0.4, 1.0, -1.0 };
	N_Vector XF[3] = { F.x, F.y, F.z }, XP[3] = { P.x, P.y, P.z };
	N_Vector wf = N_VClone(f0), wp = N_VClone(P.x);
	N_VLinearCombination(3, c, XF, wf);
	N_VLinearCombination(3, c, XP, wp);
	ok = same(wf, wp);
	N_VLinearCombination(3, c, XF, F.x);   /* z = X[0] */
	N_VLinearCombination(3, c, XP, P.x);
	ok &= same(F.x, P.x);
	CHECK(ok, "N_VLinearCombination (fallback on the kernels), z apart and z = X[0]");
	N_VDestroy(wf); N_VDestroy(wp);
	N_VDestroy(F.x); N_VDestroy(F.y); N_VDestroy(F.z);
	N_VDestroy(P.x); N_VDestroy(P.y); N_VDestroy(P.z);
	SUNContext_Free(&ctx);
	return tlib_done();
}
