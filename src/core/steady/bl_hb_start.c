/* bl_hb_start.c: a solution from nothing but the linear one. Newton from
 * the linear solution (friction left out) first; if it fails, a homotopy
 * in the friction forces, R_s(x) = Dc x - F_eq + s sum_X w_X (x) Fhat_X(x),
 * from s = 0 (the linear solution, exact) to s = 1, each step solved by
 * Newton from the secant predictor of the last two, the step in s grown
 * after a success and halved after a failure. Last, Newton from x = 0: its
 * first step solves the problem linearized at zero slip, where the
 * contacts act as the dampers N mu'(0) of their laws' micro-slip branch
 * (law (31): N F_r / c_r), the stuck solution a heavy normal load gives
 * (the couple at 10 N pull: neither start above reaches it). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

#define START_DS0 0.25        /* first step in s */
#define START_DS_MIN (1.0 / 4096)

static int start_homotopy(bl_hb *hb, double *x, const bl_hb_opts *o, bl_hb_stats *st, bl_err *e)
{
	int64_t m = bl_hb_size(hb);
	double *xp = malloc((size_t)m * sizeof *xp), *xt = malloc((size_t)m * sizeof *xt);
	double s = 0, sp = 0, ds = START_DS0;
	int iters = st->iters, rc = -1;
	bl_hb_stats sub;
	if (!xp || !xt) {
		bl_fail(e, "harmonic balance: out of memory");
		goto out;
	}
	bl_hb_linear(hb, x);
	memcpy(xp, x, (size_t)m * sizeof *x);
	while (s < 1) {
		double st1 = fmin(1.0, s + ds), a = s > sp ? (st1 - s) / (s - sp) : 0;
		for (int64_t i = 0; i < m; i++)
			xt[i] = x[i] + a * (x[i] - xp[i]);
		hb->lam = st1;
		int ok = bl_hb_solve(hb, xt, o, &sub, e) == 0;
		iters += sub.iters;
		if (sub.interrupted) {
			st->interrupted = 1;
			goto out;
		}
		if (ok) {
			memcpy(xp, x, (size_t)m * sizeof *x);
			memcpy(x, xt, (size_t)m * sizeof *x);
			sp = s;
			s = st1;
			ds = fmin(2 * ds, 0.5);
		} else if ((ds *= 0.5) < START_DS_MIN)
			goto out;   /* e holds the last failure */
	}
	*st = sub;
	rc = 0;
out:
	st->iters = iters;
	hb->lam = 1;
	free(xp);
	free(xt);
	return rc;
}

int bl_hb_solve_start(bl_hb *hb, double *x, const bl_hb_opts *o, bl_hb_stats *st, bl_err *e)
{
	bl_hb_linear(hb, x);
	if (bl_hb_solve(hb, x, o, st, e) == 0 || st->interrupted)
		return st->interrupted ? -1 : 0;
	int iters = st->iters;
	if (start_homotopy(hb, x, o, st, e) == 0 || st->interrupted)   /* counts the iterations above too */
		return st->interrupted ? -1 : 0;
	iters = st->iters;
	bl_err e0 = { "" };
	memset(x, 0, (size_t)bl_hb_size(hb) * sizeof *x);
	if (bl_hb_solve(hb, x, o, st, &e0) == 0) {
		st->iters += iters;
		return 0;
	}
	st->iters += iters;
	return -1;   /* e: the homotopy's failure */
}
