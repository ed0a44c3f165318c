/* bl_cont.c: pseudo-arclength continuation of R(x, p) = 0 on a problem of
 * callbacks (bl_cont.h).
 *
 * Scaled unknowns y = (x / x_s, p / p_s), x_s = ||x|| at the first point,
 * p_s = |to - from|, so that a step ds weighs the state and the parameter
 * alike. Predictor: y_p = y_k + ds t_k, t_k the unit tangent, the null
 * vector of [R_x x_s, R_p p_s] from the bordered system [[R_x x_s, R_p p_s];
 * [t_{k-1}^T]] t = [0; 1] (oriented along t_{k-1}, so the curve is followed
 * through turning points, where p runs backwards). Corrector: Newton on R =
 * 0 with t_k . (y - y_p) = 0 (the hyperplane through the prediction), the
 * bordered matrix again. The step is scaled by iter_want / iterations
 * (between 1/2 and 2) and halved after a failure or when the corrector
 * moved by more than CONT_DIST_MAX ds from the prediction (it would have
 * jumped to another part of the curve: across a narrow resonance peak the
 * hyperplane meets both flanks); the last point is solved at p = to
 * exactly. At ds < 2 ds_min a corner is accepted (the corrector may then
 * move by CONT_CORNER_DIST); a pass stops after CONT_MAX_CORNERS corners,
 * CONT_MAX_ROUGH results at the residual's floor or max_points points. A
 * turning point is counted where the tangent's p component changes sign.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "bl_cont.h"
#include "steady/bl_hb_priv.h"   /* bl_hb_dense_solve */

#define CONT_COS_MIN 0.7      /* cosine of the largest turn of the tangent in a step */
#define CONT_DIST_MAX 0.5     /* largest corrector move, relative to the step ds */
#define CONT_CORNER_DIST 0.01 /* largest corrector move at a corner (ds < 2 ds_min) */
#define CONT_MAX_CORNERS 12   /* corners accepted in a pass before it stops (a random walk) */
#define CONT_MAX_ROUGH 40     /* floor results in a pass before it stops (a crawl) */
#define CONT_FLOOR 100        /* a stalled corrector is accepted below CONT_FLOOR tol */
#define CONT_HOPELESS_IT 5    /* a corrector still above CONT_HOPELESS tol after so many */
#define CONT_HOPELESS 1000    /* iterations gives up (the step is halved) */
#define CONT_C_TOL 1e-9       /* the corrector's hyperplane equation, scaled units */
#define CONT_DY_STALL 1e-10   /* a vanishing corrector step, scaled units */

typedef struct cont_ws {
	const bl_cont_prob *pb;
	const bl_cont_opts *o;
	bl_cont_res *res;
	int64_t m;
	double xs, ps;
	double *r, *rp, *J, *A, *b, *t, *tn, *xp, *xk, *yo;
	int corners;            /* corners accepted in this pass */
	int rough;              /* corrector results taken at the floor (best iterate) in this pass */
	int a_valid;            /* A holds the bordered matrix at the corrector's converged point */
} cont_ws;

static double nrm(const double *v, int64_t m)
{
	double s = 0;
	for (int64_t k = 0; k < m; k++)
		s += v[k] * v[k];
	return sqrt(s);
}

/* R at (x, p) into w->r, the bordered matrix [[J xs, R_p ps]; [t^T]] into A */
static int cont_matrix(cont_ws *w, const double *x, double p, const double *t, int fresh, bl_err *e)
{
	int64_t m = w->m, m1 = m + 1;
	if (w->pb->eval(w->pb->ctx, x, p, fresh, w->r, w->J, w->rp, e))
		return -1;
	for (int64_t i = 0; i < m; i++)
		w->A[i + m * m1] = w->rp[i] * w->ps;
	for (int64_t j = 0; j < m; j++)
		for (int64_t i = 0; i < m; i++)
			w->A[i + j * m1] = w->J[i + j * m] * w->xs;
	for (int64_t j = 0; j <= m; j++)
		w->A[m + j * m1] = t[j];
	return 0;
}

/* unit tangent at (x, p) into w->tn, oriented along t */
static int cont_tangent(cont_ws *w, const double *x, double p, const double *t, int fresh, bl_err *e)
{
	int64_t m = w->m;
	int reuse = w->a_valid && !fresh;   /* the corrector stopped there: A is its last matrix */
	w->a_valid = 0;
	if (!reuse && cont_matrix(w, x, p, t, fresh, e))
		return -1;
	memset(w->tn, 0, (size_t)(m + 1) * sizeof *w->tn);
	w->tn[m] = 1;
	if (bl_hb_dense_solve((int)m + 1, w->A, w->tn))
		return bl_fail(e, "continuation at %s = %g %s: singular tangent system", w->pb->pname, p, w->pb->punit);
	double s = nrm(w->tn, m + 1), d = 0;
	for (int64_t k = 0; k <= m; k++)
		d += w->tn[k] * t[k];
	for (int64_t k = 0; k <= m; k++)
		w->tn[k] /= d < 0 ? -s : s;
	return 0;
}

/* the corrector stalled: the best iterate if its residual is below
 * CONT_FLOOR tol (a piecewise-smooth residual can make Newton cycle a
 * little above tol), else -1 */
static int cont_best(cont_ws *w, double *y, double best, int it, double *resid)
{
	if (!(best <= CONT_FLOOR * w->o->tol))
		return -1;
	w->rough++;
	memcpy(y, w->yo, (size_t)(w->m + 1) * sizeof *y);
	for (int64_t k = 0; k < w->m; k++)
		w->xk[k] = y[k] * w->xs;
	*resid = best;
	return it;
}

/* Newton on [R; t . (y - yp)] = 0 from yp into y; iterations, or -1. A
 * corrector still above CONT_HOPELESS tol after CONT_HOPELESS_IT
 * iterations gives up early (its step will be halved). */
static int cont_correct(cont_ws *w, const double *yp, double *y, double *resid, bl_err *e)
{
	int64_t m = w->m;
	const bl_cont_opts *o = w->o;
	double dy = INFINITY, best = INFINITY;
	w->a_valid = 0;
	memcpy(y, yp, (size_t)(m + 1) * sizeof *y);
	for (int it = 0;; it++) {
		for (int64_t k = 0; k < m; k++)
			w->xk[k] = y[k] * w->xs;
		if (cont_matrix(w, w->xk, y[m] * w->ps, w->t, it == 0, e))
			return -1;
		double c = 0;
		for (int64_t k = 0; k <= m; k++)
			c += w->t[k] * (y[k] - yp[k]);
		*resid = nrm(w->r, m) / w->pb->scale(w->pb->ctx);
		/* converged, or at the floor of a piecewise-smooth residual (vanishing
		 * steps); A is the matrix there */
		w->a_valid = (*resid <= o->tol && fabs(c) < CONT_C_TOL && it > 0) ||
			     (*resid <= CONT_FLOOR * o->tol && it > 1 && dy < CONT_DY_STALL);
		if (w->a_valid)
			return it;
		if (it > 0 && *resid < best) {
			best = *resid;
			memcpy(w->yo, y, (size_t)(m + 1) * sizeof *y);
		}
		if (it >= o->max_iter || (it >= CONT_HOPELESS_IT && best > CONT_HOPELESS * o->tol))
			return cont_best(w, y, best, it, resid);
		if (o->interrupt && *o->interrupt) {
			w->res->interrupted = 1;
			return -1;
		}
		for (int64_t k = 0; k < m; k++)
			w->b[k] = -w->r[k];
		w->b[m] = -c;
		if (bl_hb_dense_solve((int)m + 1, w->A, w->b))
			return -1;
		for (int64_t k = 0; k <= m; k++)
			y[k] += w->b[k];
		dy = nrm(w->b, m + 1);
		w->res->iters++;
	}
}

static int cont_emit(cont_ws *w, const double *y, int iters, double resid)
{
	for (int64_t k = 0; k < w->m; k++)
		w->xk[k] = y[k] * w->xs;
	w->res->points++;
	return w->pb->point ? w->pb->point(w->pb->ctx, y[w->m] * w->ps, w->xk, iters, resid) : 0;
}

/* the last point at p = to exactly, from the chord between y0 and y1 */
static int cont_last(cont_ws *w, const double *y0, double *y1, int *iters, double *resid, bl_err *e)
{
	int64_t m = w->m;
	int intr = 0;
	double to = w->o->to, a = (to / w->ps - y0[m]) / (y1[m] - y0[m]);
	for (int64_t k = 0; k < m; k++)
		w->xk[k] = (y0[k] + a * (y1[k] - y0[k])) * w->xs;
	if (w->pb->solve(w->pb->ctx, to, 0, w->xk, iters, resid, &intr, e)) {
		w->res->interrupted |= intr;
		return -1;
	}
	for (int64_t k = 0; k < m; k++)
		y1[k] = w->xk[k] / w->xs;
	y1[m] = to / w->ps;
	return 0;
}

/* does the corrector's result y (from the prediction yp, it iterations)
 * stand: forward, close to the prediction, a tangent found there */
static int cont_accept(cont_ws *w, const double *y, const double *yp, int it, double ds, bl_err *e)
{
	int64_t m = w->m;
	double adv = 0, dist = 0;
	if (it < 0)
		return 0;
	for (int64_t k = 0; k <= m; k++) {
		adv += (y[k] - w->xp[k]) * w->t[k];
		dist += (y[k] - yp[k]) * (y[k] - yp[k]);
	}
	return adv > 0 && sqrt(dist) <= (ds < 2 * w->o->ds_min ? CONT_CORNER_DIST : CONT_DIST_MAX * ds) &&
	       cont_tangent(w, w->xk, y[m] * w->ps, w->t, 0, e) == 0;
}

/* One step from y (tangent w->t): the corrector from y + ds t, accepted if it
 * moved forward and the new tangent (into w->tn) turned by less than
 * CONT_COS_MIN (else, and after a failure, ds is halved; at ds_min a corner
 * of the curve is accepted). The iterations, or -1. */
static int cont_step(cont_ws *w, double *y, double *yp, double *ds, double *resid, bl_err *e)
{
	int64_t m = w->m;
	const char *pn = w->pb->pname, *pu = w->pb->punit;
	double pk = y[m] * w->ps;
	memcpy(w->xp, y, (size_t)(m + 1) * sizeof *y);
	for (;;) {
		for (int64_t k = 0; k <= m; k++)
			yp[k] = w->xp[k] + *ds * w->t[k];
		int it = cont_correct(w, yp, y, resid, e);
		if (w->rough > CONT_MAX_ROUGH)
			return bl_fail(e, "continuation stopped at %s = %g %s: %d points at the residual's floor (%.3g of "
				       "the force, above tol): a rough stretch", pn, pk, pu, w->rough - 1, *resid);
		if (w->res->interrupted)
			return bl_fail(e, "continuation interrupted at %s = %g %s", pn, pk, pu);
		if (cont_accept(w, y, yp, it, *ds, e)) {
			double dot = 0;
			for (int64_t k = 0; k <= m; k++)
				dot += w->tn[k] * w->t[k];
			w->corners += dot < CONT_COS_MIN;
			if (w->corners > CONT_MAX_CORNERS)
				return bl_fail(e, "continuation stopped at %s = %g %s after %d corners (the residual is rough "
					       "there: %.3g of the force)", pn, pk, pu, w->corners - 1, *resid);
			if (dot >= CONT_COS_MIN || *ds < 2 * w->o->ds_min)
				return it;
		}
		if ((*ds *= 0.5) < w->o->ds_min)
			return bl_fail(e, "continuation failed at %s = %g %s: the corrector does not converge (residual "
				       "%.3g of the force) even with the step %.3g", pn, pk, pu, *resid, *ds * 2);
	}
}

static int cont_alloc(cont_ws *w, int64_t m)
{
	int64_t m1 = m + 1;
	w->m = m;
	w->r = malloc((size_t)m1 * sizeof *w->r);
	w->rp = malloc((size_t)m1 * sizeof *w->rp);
	w->J = malloc((size_t)(m1 * m1) * sizeof *w->J);
	w->A = malloc((size_t)(m1 * m1) * sizeof *w->A);
	w->b = malloc((size_t)m1 * 6 * sizeof *w->b);
	if (!w->r || !w->rp || !w->J || !w->A || !w->b)
		return -1;
	w->t = w->b + m1;
	w->tn = w->t + m1;
	w->xp = w->tn + m1;   /* the point before: y_k */
	w->xk = w->xp + m1;
	w->yo = w->xk + m1;   /* the corrector's best iterate */
	return 0;
}

static void cont_free(cont_ws *w)
{
	free(w->r);
	free(w->rp);
	free(w->J);
	free(w->A);
	free(w->b);
}

/* the first point, by the problem's own solve at p = from */
static int cont_first(cont_ws *w, double *y, double *resid, bl_err *e)
{
	int64_t m = w->m;
	int iters = 0, intr = 0;
	const bl_cont_opts *o = w->o;
	if (w->pb->solve(w->pb->ctx, o->from, 1, w->xk, &iters, resid, &intr, e)) {
		w->res->interrupted = intr;
		return -1;
	}
	w->res->iters += iters;
	w->xs = nrm(w->xk, m);
	if (!(w->xs > 0))
		w->xs = 1;
	w->ps = fabs(o->to - o->from);
	for (int64_t k = 0; k < m; k++)
		y[k] = w->xk[k] / w->xs;
	y[m] = o->from / w->ps;
	memset(w->t, 0, (size_t)(m + 1) * sizeof *w->t);
	w->t[m] = o->to > o->from ? 1 : -1;
	return iters;
}

/* after an accepted step to y: the turning point count, the range check,
 * the point (the last one at p = to exactly); 1 when done, -1 on error */
static int cont_advance(cont_ws *w, double *y, int it, double resid, bl_err *e)
{
	int64_t m = w->m;
	const bl_cont_opts *o = w->o;
	double dir = o->to > o->from ? 1 : -1, p = y[m] * w->ps;
	if (w->tn[m] * w->t[m] < 0)
		w->res->turning++;
	memcpy(w->t, w->tn, (size_t)(m + 1) * sizeof *w->t);
	if (dir * (p - o->from) < -0.5 * w->ps)
		return bl_fail(e, "continuation left the range: %s = %g %s after a turning point", w->pb->pname, p,
			       w->pb->punit);
	int last = dir * (p - o->to) >= 0;
	if (last && cont_last(w, w->xp, y, &it, &resid, e))
		return -1;
	return cont_emit(w, y, it, resid) || last ? 1 : 0;
}

int bl_cont_pass(const bl_cont_prob *pb, const bl_cont_opts *o, bl_cont_res *res, bl_err *e)
{
	cont_ws w = { pb, o, res, 0, 0, 0, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, 0, 0, 0 };
	int64_t m = pb->m, m1 = m + 1;
	double *y = malloc((size_t)m1 * 2 * sizeof *y), *yp = y ? y + m1 : NULL, ds = o->ds, resid = 0;
	int rc = -1, it;
	memset(res, 0, sizeof *res);
	if (!y || cont_alloc(&w, m)) {
		bl_fail(e, "continuation: out of memory");
		goto out;
	}
	if ((it = cont_first(&w, y, &resid, e)) < 0)
		goto out;
	if (cont_emit(&w, y, it, resid))
		goto done;
	if (cont_tangent(&w, w.xk, o->from, w.t, 1, e))
		goto out;
	memcpy(w.t, w.tn, (size_t)m1 * sizeof *w.t);
	while (res->points < o->max_points) {
		if ((it = cont_step(&w, y, yp, &ds, &resid, e)) < 0)
			goto out;
		int a = cont_advance(&w, y, it, resid, e);
		if (a < 0)
			goto out;
		if (a > 0)
			goto done;
		ds *= fmin(2.0, fmax(0.5, (double)o->iter_want / (it > 0 ? it : 1)));
		ds = fmin(fmax(ds, o->ds_min), o->ds_max);
	}
	bl_fail(e, "continuation stopped at %s = %g %s: max_points = %d points without reaching %g %s", pb->pname,
		y[m] * w.ps, pb->punit, o->max_points, o->to, pb->punit);
	goto out;
done:
	rc = 0;
out:
	cont_free(&w);
	free(y);
	return rc;
}
