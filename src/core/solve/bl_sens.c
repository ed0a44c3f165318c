/* bl_sens.c: forward sensitivities to the parameters of the friction law
 * (31) (bl_sens.h), as a capability of the one run driver: bl_integrate
 * with a bl_sens_spec. This file holds only the friction-law part,
 *   g_k = dF/dp_k at fixed state,
 * F the generalized contact forces (bl_ode_contact_forces): a central
 * difference in p_k with a relative step BL_SENS_REL_STEP, one-sided where
 * p + h or p - h leaves the law's range (f_d at f_s, say). mu is smooth in
 * f_s, f_d, d and c_r at fixed slip, so the difference is exact to
 * rounding. Parameter k changes the law of every friction element alike. */
#include "bl_sens.h"
#include "bl_friction.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define BL_SENS_REL_STEP 1e-6   /* relative step of the difference in p */
#define BL_SENS_ABS_STEP 1e-12  /* its step where p = 0 */
#define BL_SENS_NPAR 4          /* parameters of law (31): BL_SENS_FS .. BL_SENS_CR */

typedef struct sens_law {
	bl_system *sys;
	int64_t n;
	const int *par;
	double *fp, *fm, *f0;   /* contact forces at p + h, p - h, p (n each) */
	bl_sens_fn out;
	void *ctx;
} sens_law;

/* Sets law parameter k of every friction law to v (the others kept). */
static int law_set(bl_system *s, int k, double v)
{
	for (int l = 0; l < s->nelements; l++) {
		double p[BL_SENS_NPAR];
		memcpy(p, s->laws[l].p, sizeof p);
		p[k] = v;
		bl_err e;
		if (bl_law_paper(&s->laws[l], p[0], p[1], p[2], p[3], &e))
			return -1;
	}
	return 0;
}

/* bl_sens_spec.force: g = dF/dp_{par[i]} at y */
static int law_force(void *ctx, const bl_ode *ode, int i, double t, const double *y, double *g)
{
	sens_law *r = ctx;
	int64_t n = r->n;
	int k = r->par[i];
	(void)t;
	double p = r->sys->laws[0].p[k], h = BL_SENS_REL_STEP * fabs(p);
	if (h == 0)
		h = BL_SENS_ABS_STEP;
	memset(r->fp, 0, (size_t)(3 * n) * sizeof *r->fp);   /* fp, fm, f0 */
	int up = law_set(r->sys, k, p + h) == 0;
	if (up)
		bl_ode_contact_forces(ode, y, r->fp);
	int dn = law_set(r->sys, k, p - h) == 0;
	if (dn)
		bl_ode_contact_forces(ode, y, r->fm);
	if (law_set(r->sys, k, p))
		return -1;
	if (!up && !dn)
		return 1;
	if (!up || !dn)
		bl_ode_contact_forces(ode, y, r->f0);
	const double *a = up ? r->fp : r->f0, *b = dn ? r->fm : r->f0;
	double w = (up && dn ? 2 : 1) * h;
	for (int64_t j = 0; j < n; j++)
		g[j] = (a[j] - b[j]) / w;
	return 0;
}

/* bl_integrate's output, handed on as (index, t, y, s) */
static int law_out(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	sens_law *r = ctx;
	(void)qd;   /* qd == q + n: q is the whole state */
	return r->out(r->ctx, info->index, t, q, info->sens);
}

static int check_law(const bl_system *sys, const bl_run_opts *o, int np, const int *par, bl_err *e)
{
	if (!o->tout || o->ntout < 1)
		return bl_fail(e, "sensitivities need output times");
	if (sys->nelements < 1)
		return bl_fail(e, "sensitivities to the friction law: the model has no friction element");
	for (int l = 0; l < sys->nelements; l++)
		if (strcmp(sys->laws[l].name, "paper") != 0)
			return bl_fail(e, "sensitivities need the friction law (31) (law=paper), element %d has %s", l + 1,
				       sys->laws[l].name);
	if (np < 1 || np > BL_SENS_MAX)
		return bl_fail(e, "sensitivities to %d parameters: need 1 ... %d", np, BL_SENS_MAX);
	for (int k = 0; k < np; k++)
		if (par[k] < 0 || par[k] >= BL_SENS_NPAR)
			return bl_fail(e, "sensitivity parameter %d: not a parameter of law (31)", par[k]);
	return 0;
}

int bl_sens_integrate(bl_system *sys, const bl_run_opts *o, int np, const int *par, bl_sens_fn out,
		      void *ctx, bl_run_result *res, bl_err *e)
{
	if (res)
		memset(res, 0, sizeof *res), res->status = BL_RUN_FAILED, res->bad_dof = -1;
	if (check_law(sys, o, np, par, e))
		return -1;
	sens_law r = { sys, sys->n, par, NULL, NULL, NULL, out, ctx };
	double pbar[BL_SENS_MAX];
	for (int k = 0; k < np; k++) {
		double p = fabs(sys->laws[0].p[par[k]]);
		pbar[k] = p > 0 ? p : 1;
	}
	bl_sens_spec spec = { np, pbar, law_force, &r, NULL };
	bl_run_opts so = *o;
	so.method = BL_METHOD_BDF;   /* as always: CVODES, whatever the runs use */
	so.events = 0;               /* restarts at the force edges only */
	so.sens = &spec;
	r.fp = malloc((size_t)(3 * r.n) * sizeof *r.fp);
	if (!r.fp)
		return bl_fail(e, "out of memory");
	r.fm = r.fp + r.n, r.f0 = r.fm + r.n;
	int rc = bl_integrate(sys, &so, law_out, &r, res, e);
	free(r.fp);
	return rc;
}
