/* bl_hb_frc.c: the harmonic balance R(x, p) = 0 as a problem of the
 * continuation core (bl_cont.c), p the excitation frequency f or a
 * parameter moved by a callback (bl_hb_frc_opts.param).
 *
 * R_p. In the frequency: the linear part from d Dc / df and d F_eq / df by
 * central differences (two condensations at f +- FRC_DF_REL f, refreshed
 * on a corrector's first iteration: they vary slowly with f, and a
 * corrector's iterations stay within its step), the friction part exactly:
 * it depends on f through the velocities only, v = W nabla x, so dR_fric /
 * df = (2 pi / W) J_fric x, J_fric x = J x - (R_lin + F_eq). In another
 * parameter: central differences of R at fixed x, at p +- FRC_DP_REL
 * max(|p|, |to - from|) (one-sided above param_min), at every evaluation
 * (the problem moves by param(); exact to round-off where R is affine in
 * p, as in the amplitude). The points go to the caller's bl_hb_point_fn
 * with hb at the point's parameter.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "bl_cont.h"
#include "steady/bl_hb_priv.h"

#define FRC_DF_REL 1e-6      /* central-difference step in f, relative */
#define FRC_DP_REL 1e-6      /* central-difference step in another parameter, relative */

void bl_hb_frc_opts_default(bl_hb_frc_opts *o)
{
	memset(o, 0, sizeof *o);
	o->ds = 0.05;
	o->ds_min = 1e-5;
	o->ds_max = 0.5;
	o->iter_want = 4;
	o->max_points = 10000;
	bl_hb_opts_default(&o->newton);
	o->newton.max_iter = 12;
	o->param_min = -INFINITY;
	o->pname = "p";
	o->punit = "1";
}

typedef struct frc_prob {
	bl_hb *hb;
	const bl_hb_frc_opts *o;
	bl_hb_point_fn fn;
	void *ctx;
	int64_t m;
	double *rl;             /* m: scratch */
	double complex *dDc;    /* d Dc / df, (H+1) nc^2 */
	double *dFeq;           /* d F_eq / df, m */
	double p;               /* where hb is (param only) */
} frc_prob;

int hb_frc_goto(bl_hb *hb, const bl_hb_frc_opts *o, double p, bl_err *e)
{
	return o->param ? o->param(o->param_ctx, hb, p, e) : bl_hb_set_freq(hb, p, e);
}

static int frc_move(frc_prob *q, double p, bl_err *e)
{
	if (p == q->p)
		return 0;
	q->p = NAN;
	if (q->o->param(q->o->param_ctx, q->hb, p, e))
		return -1;
	q->p = p;
	return 0;
}

/* d Dc / df and d F_eq / df by central differences at f (two condensations) */
static int frc_lin_deriv(frc_prob *q, double f, bl_err *e)
{
	bl_hb *hb = q->hb;
	int64_t nd = (int64_t)(hb->H + 1) * hb->nc * hb->nc, nf = q->m;
	double df = FRC_DF_REL * f;
	if (bl_hb_set_freq(hb, f - df, e))
		return -1;
	memcpy(q->dDc, hb->Dcz, (size_t)nd * sizeof *q->dDc);
	memcpy(q->dFeq, hb->Feq, (size_t)nf * sizeof *q->dFeq);
	if (bl_hb_set_freq(hb, f + df, e))
		return -1;
	for (int64_t k = 0; k < nd; k++)
		q->dDc[k] = (hb->Dcz[k] - q->dDc[k]) / (2 * df);
	for (int64_t k = 0; k < nf; k++)
		q->dFeq[k] = (hb->Feq[k] - q->dFeq[k]) / (2 * df);
	return 0;
}

static int frc_eval_freq(frc_prob *q, const double *x, double f, int fresh, double *r, double *J, double *Rp,
			 bl_err *e)
{
	bl_hb *hb = q->hb;
	int64_t m = q->m;
	if (fresh && frc_lin_deriv(q, f, e))
		return -1;
	hb_lin_apply(hb, q->dDc, q->dFeq, x, Rp);
	if (bl_hb_set_freq(hb, f, e))
		return -1;
	hb->lam = 0;
	bl_hb_residual(hb, x, q->rl, NULL);
	hb->lam = 1;
	if (bl_hb_residual(hb, x, r, J))
		return -1;
	for (int64_t i = 0; i < m; i++) {
		double jx = 0;
		for (int64_t j = 0; j < m; j++)
			jx += J[i + j * m] * x[j];
		Rp[i] += 2 * M_PI / hb->W * (jx - (q->rl[i] + hb->Feq[i]));
	}
	return 0;
}

static int frc_eval_param(frc_prob *q, const double *x, double p, double *r, double *J, double *Rp, bl_err *e)
{
	const bl_hb_frc_opts *o = q->o;
	double pe = fmax(p, o->param_min), dp = FRC_DP_REL * fmax(fabs(pe), fabs(o->to - o->from));
	double lo = fmax(pe - dp, o->param_min), hi = pe + dp;
	if (frc_move(q, lo, e) || bl_hb_residual(q->hb, x, q->rl, NULL) || frc_move(q, hi, e) ||
	    bl_hb_residual(q->hb, x, Rp, NULL))
		return bl_fail(e, "continuation at %s = %g %s: %s", o->pname, p, o->punit,
			       e->msg[0] ? e->msg : "the residual is not finite");
	for (int64_t i = 0; i < q->m; i++)
		Rp[i] = (Rp[i] - q->rl[i]) / (hi - lo);
	if (frc_move(q, pe, e) || bl_hb_residual(q->hb, x, r, J))
		return -1;
	return 0;
}

static int frc_eval(void *ctx, const double *x, double p, int fresh, double *r, double *J, double *Rp, bl_err *e)
{
	frc_prob *q = ctx;
	e->msg[0] = 0;
	return q->o->param ? frc_eval_param(q, x, p, r, J, Rp, e) : frc_eval_freq(q, x, p, fresh, r, J, Rp, e);
}

static double frc_scale(void *ctx)
{
	return bl_hb_force_norm(((frc_prob *)ctx)->hb);
}

static int frc_solve(void *ctx, double p, int start, double *x, int *iters, double *resid, int *intr, bl_err *e)
{
	frc_prob *q = ctx;
	bl_hb_stats st = { 0 };
	int rc = (q->o->param ? frc_move(q, fmax(p, q->o->param_min), e) : bl_hb_set_freq(q->hb, p, e)) ||
		 (start ? bl_hb_solve_start(q->hb, x, &q->o->newton, &st, e) : bl_hb_solve(q->hb, x, &q->o->newton, &st, e));
	*iters = st.iters;
	*resid = st.resid;
	*intr = st.interrupted;
	return rc ? -1 : 0;
}

static int frc_point(void *ctx, double p, const double *x, int iters, double resid)
{
	frc_prob *q = ctx;
	bl_hb_point pt = { q->o->param ? bl_hb_freq(q->hb) : p, x, iters, resid, p };
	return q->fn ? q->fn(q->ctx, q->hb, &pt) : 0;
}

int hb_frc_pass(bl_hb *hb, const bl_hb_frc_opts *o, bl_hb_point_fn fn, void *ctx, bl_hb_frc_res *res, bl_err *e)
{
	int64_t m = bl_hb_size(hb);
	frc_prob q = { hb, o, fn, ctx, m, NULL, NULL, NULL, NAN };
	bl_cont_prob pb = { m, &q, frc_eval, frc_scale, frc_solve, frc_point, o->param ? o->pname : "f",
			    o->param ? o->punit : "Hz" };
	bl_cont_opts co = { o->from, o->to, o->ds, o->ds_min, o->ds_max, o->iter_want, o->max_points,
			    o->newton.tol, o->newton.max_iter, o->newton.interrupt };
	bl_cont_res cr = { 0 };
	memset(res, 0, sizeof *res);
	q.rl = malloc((size_t)(m + 1) * sizeof *q.rl);
	q.dDc = malloc((size_t)((hb->H + 1) * hb->nc * hb->nc + 1) * sizeof *q.dDc);
	q.dFeq = malloc((size_t)(m + 1) * sizeof *q.dFeq);
	int rc = q.rl && q.dDc && q.dFeq ? bl_cont_pass(&pb, &co, &cr, e) : bl_fail(e, "continuation: out of memory");
	res->points = cr.points;
	res->iters = cr.iters;
	res->turning = cr.turning;
	res->interrupted = cr.interrupted;
	free(q.rl);
	free(q.dDc);
	free(q.dFeq);
	return rc;
}
