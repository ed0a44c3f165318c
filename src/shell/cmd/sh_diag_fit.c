/* sh_diag_fit.c: one fit of diagnose bound to the core's least-squares
 * problem (bl_lsq.h): the base parameters (names of calibrate: fs fd d cr
 * Fp zeta me ke) and an extension's fitted parameters on a copy of the
 * model. The residual is the core's, (sim - rec) / rms_j(rec over the fit
 * window), as in calibrate. The Jacobian (bl_lsq_jac_mixed): the base
 * parameters' columns from CVODES forward sensitivities where they apply
 * (law (31) parameters, state signals, law (31) on every contact, no
 * contact stiffness), the extension's (and otherwise all) by differences
 * of whole runs with a step relative to the parameter (to its default for
 * a parameter that may be 0 or negative). The runs may use a Craig-Bampton
 * reduction (reduce=K). Here: the extension's parameters, progress lines,
 * the start scan, the held-out evaluation. */
#include "sh_diag.h"
#include "bl_compare.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* bl_lsq_set_fn: the extension's fitted parameters p[nb ...]. */
static int set_ext(void *ctx, bl_model *m, const double *p, bl_err *e)
{
	sh_dg *c = ctx;
	if (!c->x)
		return 0;
	double q[BL_EXT_MAXP];
	memcpy(q, c->xp, sizeof q);
	for (int j = 0; j < c->nx; j++)
		q[c->xi[j]] = p[c->nb + j];
	return bl_extension_apply(c->x, m, q, e);
}

static void progress(void *ctx, const bl_lsq *l, const double *p, double rms, double wall, int sens)
{
	const sh_dg *c = ctx;
	if (c->quiet)
		return;
	fprintf(stderr, "diagnose: %s: run %ld:", c->label, l->runs);
	for (int j = 0; j < c->np; j++)
		fprintf(stderr, " %.6g", p[j]);
	fprintf(stderr, ", rms %.4g (relative)\n", rms);
}

static void note(void *ctx, const char *msg)
{
	const sh_dg *c = ctx;
	if (!c->quiet)
		fprintf(stderr, "diagnose: %s: %s\n", c->label, msg);
}

void sh_dg_bind(sh_dg *c)
{
	bl_lsq *l = &c->l;
	for (int j = 0; j < c->nb; j++)
		c->pname[j] = c->bname[j];
	for (int j = 0; j < c->nx; j++) {
		const bl_ext_param *q = &c->x->param[c->xi[j]];
		c->pname[c->nb + j] = q->name;
	}
	l->np = c->np, l->pname = c->pname, l->nnamed = c->nb, l->par = c->par;
	l->set = set_ext, l->set_ctx = c;
	for (int j = 0; j < c->np; j++) {
		const bl_ext_param *q = j >= c->nb ? &c->x->param[c->xi[j - c->nb]] : NULL;
		l->floor[j] = q && !q->positive ? fabs(q->def) : 0;
	}
	l->sig = c->sig;
	bl_lsq_init_sens(l, c->sens ? c->nb : 0);
	l->stop = sh_meas_stop(c->in);
	l->progress = progress, l->note = note, l->cb_ctx = c;
}

int sh_dg_set(sh_dg *c, const double *p, bl_err *e)
{
	return bl_lsq_set(&c->l, p, e);
}

int sh_dg_simulate(sh_dg *c, long n, int dy, bl_err *e)
{
	if (lfi_interrupted(c->in))
		return bl_fail(e, "interrupted");
	return bl_lsq_simulate(&c->l, NULL, n, c->l.sim, dy ? c->l.dsim : NULL, e);
}

int sh_dg_pinned(const sh_dg *c, const double *p)
{
	for (int j = 0; j < c->nb; j++) {
		const bl_fit_param *b = &c->par[j];
		double w = b->hi - b->lo;
		if (isfinite(w) && (p[j] - b->lo < 0.01 * w || b->hi - p[j] < 0.01 * w) && p[j] != c->start0[j])
			return 1;
	}
	return 0;
}

int sh_dg_scan(sh_dg *c, bl_err *e)
{
	static const double f[7] = { 1, 0.01, 0.1, 10, 100, 1e3, 1e4 };
	double p[SH_DG_MAXP];
	for (int j = 0; j < c->np; j++)
		p[j] = c->par[j].value;
	for (int j = c->nb; j < c->np; j++) {
		const bl_ext_param *q = &c->x->param[c->xi[j - c->nb]];
		if (!q->positive)
			continue;
		double v0 = p[j], bv = v0, best = INFINITY;
		for (int s = 0; s < 7; s++) {
			p[j] = v0 * f[s];
			if (!(p[j] > 0 && p[j] < q->hi))
				continue;
			double ss = bl_lsq_rss(&c->l, p, e);
			if (lfi_interrupted(c->in))
				return -1;
			if (isnan(ss))
				continue;
			if (!c->quiet)
				fprintf(stderr, "diagnose: %s: start %s = %g: rms %.4g (relative)\n", c->label, q->name, p[j],
					sqrt(ss / ((double)c->l.nsig * c->l.nw)));
			if (ss < best)
				best = ss, bv = p[j];
		}
		p[j] = c->par[j].value = bv;
	}
	return 0;
}

int sh_dg_fit(sh_dg *c, int max_runs, bl_fit_result *res, bl_err *e)
{
	bl_fit_opts fo;
	bl_fit_opts_default(&fo);
	fo.jac = bl_lsq_jac_mixed;
	fo.max_evals = max_runs;
	bl_lsq *l = &c->l;
	/* the fits are compared, not reported to 8 digits: stop when a step
	 * gains less than 1e-6 of the RSS (or than rtol, the runs' own noise:
	 * bl_lsq_ftol) or moves theta by less than 1e-5 */
	fo.ftol = bl_lsq_ftol(l, 1e-6);
	fo.xtol = 1e-5;
	l->cached = 0;
	l->rcache = malloc((size_t)l->nsig * l->nw * sizeof *l->rcache);
	if (!l->rcache)
		return bl_fail(e, "out of memory");
	int rc = bl_fit_lm(c->np, c->par, l->nsig * (int)l->nw, bl_lsq_resid_cached, l, &fo, res, e);
	free(l->rcache);
	l->rcache = NULL;
	l->cached = 0;
	c->sens = l->nsens > 0;
	return rc;
}

/* Relative RSS over the held-out window of the held-out record at the
 * current parameters: the model set up by c->hsetup (if any) run at its
 * times. */
static int hold_rss(sh_dg *c, double *sh, bl_err *e)
{
	const bl_record *d = c->hr->rec;
	bl_model *m0 = c->l.m, *hm = NULL;
	if (c->hsetup && !(hm = sh_diag_model_setup(c->in, c->ses, c->l.m, c->hsetup, e)))
		return -1;
	if (hm)
		c->l.m = hm;
	int rc = lfi_interrupted(c->in) ? bl_fail(e, "interrupted")
		 : bl_lsq_simulate(&c->l, d->col[d->tcol], d->n, c->hsim, NULL, e);
	c->l.m = m0;
	bl_model_free(hm);
	if (rc)
		return -1;
	for (int j = 0; j < c->l.nsig; j++)
		for (long i = c->h0; i < c->h0 + c->hn; i++) {
			double x = (c->hsim[j * d->n + i] - d->col[c->hcol[j]][i]) / c->l.scale[j];
			*sh += x * x;
		}
	return 0;
}

int sh_dg_eval(sh_dg *c, double *rms_fit, double *rms_hold, double *rss, double *noise, bl_err *e)
{
	double p[SH_DG_MAXP];
	const bl_lsq *l = &c->l;
	for (int j = 0; j < c->np; j++)
		p[j] = c->par[j].value;
	if (sh_dg_set(c, p, e) || sh_dg_simulate(c, l->ntot, 0, e))
		return -1;
	double sf = 0, sh = 0;
	double *r = malloc((size_t)l->ntot * sizeof *r);
	if (!r)
		return bl_fail(e, "out of memory");
	for (int j = 0; j < l->nsig; j++) {
		double s2 = l->scale[j] * l->scale[j];
		for (long i = 0; i < l->ntot; i++)
			r[i] = l->sim[j * l->ntot + i] - l->rec[j][i];
		for (long i = l->i0; i < l->i0 + l->nw; i++)
			sf += r[i] * r[i] / s2;
		for (long i = c->h0; !c->hr && i < c->h0 + c->hn; i++)
			sh += r[i] * r[i] / s2;
		noise[j] = bl_noise_sigma(r, l->ntot);
	}
	free(r);
	if (c->hr && hold_rss(c, &sh, e))
		return -1;
	*rss = sf;
	*rms_fit = sqrt(sf / ((double)l->nsig * l->nw));
	*rms_hold = c->hn ? sqrt(sh / ((double)l->nsig * c->hn)) : NAN;
	return 0;
}
