/* test_bl_cont.c: the continuation core (bl_cont.h) through the turning
 * points of a hardening Duffing oscillator
 *
 *   x'' + c x' + k x + k3 x^3 = F cos(W t),
 *
 * by one-harmonic balance, x = a cos(W t) + b sin(W t), A^2 = a^2 + b^2:
 *
 *   R_a = (k - W^2) a + c W b + 3/4 k3 A^2 a - F = 0,
 *   R_b = (k - W^2) b - c W a + 3/4 k3 A^2 b     = 0,
 *
 * continued in p = W. Its amplitude-frequency relation is closed form,
 * G(A, u) = A^2 (kappa - u)^2 + c^2 u A^2 - F^2 = 0 with u = W^2, kappa = k
 * + 3/4 k3 A^2; the folds (dW/ds = 0) are where also dG/dA = 0, found here
 * from the closed form alone: for A on a fine grid, u(A) from the quadratic
 * G = 0, and bisection on dG/dA(A, u(A)). The curve must pass both folds
 * (W running backwards between them), every point must satisfy G = 0 to
 * 1e-8 F^2, the core must count 2 turning points, and the largest and
 * smallest W of the curve's points near each fold must be the fold's W to
 * the step's resolution. */
#include "tlib.h"
#include "bl_cont.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

static const double Kk = 1.0, Cc = 0.1, K3 = 1.0, Ff = 0.3;
#define DUF_MAX 20000

typedef struct { int n; double W[DUF_MAX], A[DUF_MAX]; } duf_curve;

static void duf_r(const double *x, double W, double *r)
{
	double A2 = x[0] * x[0] + x[1] * x[1], s = Kk - W * W + 0.75 * K3 * A2;
	r[0] = s * x[0] + Cc * W * x[1] - Ff;
	r[1] = s * x[1] - Cc * W * x[0];
}

static int duf_eval(void *ctx, const double *x, double W, int fresh, double *r, double *J, double *Rp, bl_err *e)
{
	double a = x[0], b = x[1], s = Kk - W * W + 0.75 * K3 * (a * a + b * b);
	(void)ctx, (void)fresh, (void)e;
	duf_r(x, W, r);
	J[0] = s + 1.5 * K3 * a * a;      /* dR_a / da */
	J[1] = -Cc * W + 1.5 * K3 * a * b; /* dR_b / da */
	J[2] = Cc * W + 1.5 * K3 * a * b;  /* dR_a / db */
	J[3] = s + 1.5 * K3 * b * b;      /* dR_b / db */
	Rp[0] = -2 * W * a + Cc * b;
	Rp[1] = -2 * W * b - Cc * a;
	return 0;
}

static double duf_scale(void *ctx) { (void)ctx; return Ff; }

/* Newton at fixed W (start: from the linear solution) */
static int duf_solve(void *ctx, double W, int start, double *x, int *iters, double *resid, int *intr, bl_err *e)
{
	double r[2], J[4], Rp[2];
	*intr = 0;
	if (start) {
		double d = (Kk - W * W) * (Kk - W * W) + Cc * Cc * W * W;
		x[0] = Ff * (Kk - W * W) / d;
		x[1] = Ff * Cc * W / d;
	}
	for (*iters = 0; *iters < 50; ++*iters) {
		duf_eval(ctx, x, W, 0, r, J, Rp, e);
		*resid = hypot(r[0], r[1]) / Ff;
		if (*resid < 1e-13)
			return 0;
		double det = J[0] * J[3] - J[1] * J[2];
		x[0] -= (J[3] * r[0] - J[2] * r[1]) / det;
		x[1] -= (-J[1] * r[0] + J[0] * r[1]) / det;
	}
	return bl_fail(e, "duffing: no convergence at W = %g", W);
}

static int duf_point(void *ctx, double W, const double *x, int iters, double resid)
{
	duf_curve *c = ctx;
	(void)iters, (void)resid;
	if (c->n < DUF_MAX) {
		c->W[c->n] = W;
		c->A[c->n++] = hypot(x[0], x[1]);
	}
	return 0;
}

/* the closed form: G and dG/dA at (A, u = W^2) */
static double duf_G(double A, double u)
{
	double ka = Kk + 0.75 * K3 * A * A;
	return A * A * (ka - u) * (ka - u) + Cc * Cc * u * A * A - Ff * Ff;
}

static double duf_GA(double A, double u)
{
	double ka = Kk + 0.75 * K3 * A * A;
	return 2 * A * (ka - u) * (ka - u) + 2 * A * A * (ka - u) * 1.5 * K3 * A + 2 * Cc * Cc * u * A;
}

/* the root u of G(A, u) = 0 on branch sg (+1 the larger), NAN if none */
static double duf_u(double A, int sg)
{
	double ka = Kk + 0.75 * K3 * A * A, bq = 2 * ka - Cc * Cc, cq = ka * ka - Ff * Ff / (A * A);
	double d = bq * bq - 4 * cq;
	double u = d >= 0 ? 0.5 * (bq + sg * sqrt(d)) : NAN;
	return u > 0 ? u : NAN;
}

#define FOLD_GRID 20000
/* the folds of the closed form: (A, W) where G = 0 and dG/dA = 0 */
static int duf_folds(double *Af, double *Wf, int max)
{
	int nf = 0;
	double Amax = 2 * Ff / (Cc * 0.5);   /* beyond the peak F / (c W) for W > 0.5 */
	for (int sg = -1; sg <= 1; sg += 2) {
		double A0 = NAN, g0 = NAN;
		for (int i = 1; i <= FOLD_GRID; i++) {
			double A = Amax * i / FOLD_GRID, u = duf_u(A, sg), g = duf_GA(A, u);
			if (isfinite(g) && isfinite(g0) && (g > 0) != (g0 > 0) && nf < max) {
				double lo = A0, hi = A;
				for (int it = 0; it < 100; it++) {
					double mid = 0.5 * (lo + hi), gm = duf_GA(mid, duf_u(mid, sg));
					if ((gm > 0) == (g0 > 0))
						lo = mid;
					else
						hi = mid;
				}
				Af[nf] = 0.5 * (lo + hi);
				Wf[nf] = sqrt(duf_u(Af[nf], sg));
				nf++;
			}
			A0 = A;
			g0 = g;
		}
	}
	return nf;
}

/* each local extremum of W along the curve against the nearest fold */
static void check_folds(const duf_curve *c, const double *Af, const double *Wf, int nf)
{
	int ext = 0;
	for (int i = 1; i + 1 < c->n; i++) {
		double d0 = c->W[i] - c->W[i - 1], d1 = c->W[i + 1] - c->W[i];
		if (d0 * d1 >= 0)
			continue;
		ext++;
		int j = 0;
		for (int k = 1; k < nf; k++)
			if (fabs(c->W[i] - Wf[k]) + fabs(c->A[i] - Af[k]) < fabs(c->W[i] - Wf[j]) + fabs(c->A[i] - Af[j]))
				j = k;
		double res = fmax(fabs(d0), fabs(d1)), side = d0 > 0 ? Wf[j] - c->W[i] : c->W[i] - Wf[j];
		double alo = fmin(c->A[i - 1], c->A[i + 1]), ahi = fmax(c->A[i - 1], c->A[i + 1]);
		char nm[160];
		snprintf(nm, sizeof nm, "duffing: the curve's turn at W = %.6f is the fold W = %.6f of the closed form",
			 c->W[i], Wf[j]);
		tlib_check(side >= -1e-9 && side <= res && Af[j] >= alo && Af[j] <= ahi, nm,
			   "W beyond the fold by %.3g (resolution %.3g), A %g not in [%g, %g]", side, res, Af[j], alo, ahi);
	}
	tlib_check(ext == 2, "duffing: W has 2 local extrema along the curve", "%d", ext);
}

static void test_duffing(double from, double to)
{
	static duf_curve c;
	memset(&c, 0, sizeof c);
	bl_cont_prob pb = { 2, &c, duf_eval, duf_scale, duf_solve, duf_point, "W", "rad/s" };
	bl_cont_opts o = { from, to, 0.05, 1e-5, 0.2, 4, 10000, 1e-11, 12, NULL };
	bl_cont_res res;
	bl_err e = { "" };
	int rc = bl_cont_pass(&pb, &o, &res, &e);
	char nm[160];
	snprintf(nm, sizeof nm, "duffing %g -> %g rad/s: reaches the end", from, to);
	tlib_check(rc == 0 && c.n > 2 && c.W[c.n - 1] == to, nm, "%s (%d points)", e.msg, c.n);
	double gmax = 0;
	int back = 0;
	for (int i = 0; i < c.n; i++) {
		gmax = fmax(gmax, fabs(duf_G(c.A[i], c.W[i] * c.W[i])) / (Ff * Ff));
		back += i > 0 && (c.W[i] - c.W[i - 1]) * (to - from) < 0;
	}
	snprintf(nm, sizeof nm, "duffing %g -> %g rad/s: every point on the closed form", from, to);
	tlib_check(gmax < 1e-8, nm, "max |G| / F^2 = %.3g over %d points", gmax, c.n);
	snprintf(nm, sizeof nm, "duffing %g -> %g rad/s: W runs backwards between the folds", from, to);
	tlib_check(back >= 3, nm, "%d backward steps", back);
	snprintf(nm, sizeof nm, "duffing %g -> %g rad/s: 2 turning points counted", from, to);
	tlib_check(res.turning == 2, nm, "%d", res.turning);
	double Af[8], Wf[8];
	int nf = duf_folds(Af, Wf, 8);
	tlib_check(nf == 2, "duffing: the closed form has 2 folds", "%d", nf);
	if (nf == 2)
		check_folds(&c, Af, Wf, nf);
	printf("# duffing %g -> %g: %d points, %ld iterations, folds of the closed form at W = %.6f (A %.6f), "
	       "%.6f (A %.6f), max |G| / F^2 %.2g\n", from, to, c.n, res.iters, Wf[0], Af[0], Wf[1], Af[1], gmax);
}

int main(void)
{
	test_duffing(0.5, 4.0);
	test_duffing(4.0, 0.5);
	return tlib_done();
}
