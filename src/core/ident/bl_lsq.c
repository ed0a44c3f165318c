/* bl_lsq.c: the least-squares problem of identification (bl_lsq.h): the
 * window and the scales, the "can sensitivities apply" test, setting the
 * parameters, the runs at the record's times and the residual. The
 * Jacobians are in bl_lsq_jac.c. */
#include "bl_lsq.h"
#include "bl_param.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void bl_lsq_window(const double *t, long n, double from, double to, long *i0, long *cnt)
{
	long i = 0;
	while (i < n && t[i] < from)
		i++;
	long j = i;
	while (j < n && t[j] <= to)
		j++;
	*i0 = i, *cnt = j - i;
}

int bl_lsq_can_sens(const bl_model *m, int np, const char *const *names, int nsig, const bl_signal *sig,
		    int elastic)
{
	for (int j = 0; j < np; j++)
		if (bl_param_law_index(names[j]) < 0)
			return 0;
	for (int j = 0; j < nsig; j++)
		if (!bl_signal_is_state(&sig[j]))
			return 0;
	for (int k = 0; k < m->nfric; k++)
		if (strcmp(m->fric[k].law.name, "paper") != 0 || (!elastic && m->fric[k].kt > 0))
			return 0;
	return m->nfric > 0;
}

void bl_lsq_init_sens(bl_lsq *l, int nsens)
{
	l->nsens = nsens;
	for (int j = 0; j < nsens; j++)
		l->lawpar[j] = bl_param_law_index(l->pname[j]);
}

int bl_lsq_alloc(bl_lsq *l, bl_err *e)
{
	size_t col = (size_t)l->ntot, m = (size_t)l->nsig * l->nw;
	if (l->np < 1 || l->np > BL_LSQ_MAXP)
		return bl_fail(e, "%d parameters: 1 ... %d can be fitted", l->np, BL_LSQ_MAXP);
	if (l->nsig < 1 || l->nsig > BL_LSQ_MAXSIG)
		return bl_fail(e, "%d signals: 1 ... %d can be compared", l->nsig, BL_LSQ_MAXSIG);
	l->sim = malloc((size_t)l->nsig * col * sizeof *l->sim);
	l->dsim = l->nsens ? malloc((size_t)l->nsens * l->nsig * col * sizeof *l->dsim) : NULL;
	l->rfirst = malloc(m * sizeof *l->rfirst);
	l->rbest = malloc(m * sizeof *l->rbest);
	l->rcache = malloc(m * sizeof *l->rcache);
	l->ssbest = INFINITY;
	l->cached = 0;
	if (!l->sim || (l->nsens && !l->dsim) || !l->rfirst || !l->rbest || !l->rcache)
		return bl_fail(e, "out of memory");
	return 0;
}

void bl_lsq_free(bl_lsq *l)
{
	free(l->sim), free(l->dsim), free(l->rfirst), free(l->rbest), free(l->rcache);
	l->sim = l->dsim = l->rfirst = l->rbest = l->rcache = NULL;
}

int bl_lsq_scale(bl_lsq *l, int *bad)
{
	for (int j = 0; j < l->nsig; j++) {
		double sq = 0;
		for (long i = l->i0; i < l->i0 + l->nw; i++)
			sq += l->rec[j][i] * l->rec[j][i];
		l->scale[j] = sqrt(sq / l->nw);
		if (!(l->scale[j] > 0)) {
			*bad = j;
			return -1;
		}
	}
	return 0;
}

int bl_lsq_set(bl_lsq *l, const double *p, bl_err *e)
{
	for (int j = 0; j < l->nnamed; j++)
		if (bl_param_set(l->m, l->pname[j], p[j], e))
			return -1;
	if (l->nnamed < l->np && l->set)
		return l->set(l->set_ctx, l->m, p, e);
	return 0;
}

/* One run of sys (full or reduced) with the signals sig. */
static int run_sys(bl_lsq *l, bl_system *sys, const bl_signal *sig, const double *t, long n, double *y,
		   double *dy, double *wall, bl_err *e)
{
	bl_run_result *rr = &l->last;
	l->runs++;
	int rc;
	if (!dy) {
		rc = bl_sim_at(sys, &l->o, t, n, sig, l->nsig, y, l->stop, rr, e);
	} else {
		l->sens_runs++;
		rc = bl_sim_at_sens(sys, &l->o, t, n, sig, l->nsig, l->nsens, l->lawpar, y, dy, rr, e);
	}
	*wall = rc ? 0 : rr->wall_s;
	return rc;
}

/* As bl_lsq_simulate, with the run's wall time. */
static int simulate(bl_lsq *l, const double *t, long n, double *y, double *dy, double *wall, bl_err *e)
{
	bl_system *sys = bl_assemble(l->m, e);
	if (!sys)
		return -1;
	if (!t)
		t = l->t;
	int rc;
	if (l->reduce < 0) {
		rc = run_sys(l, sys, l->sig, t, n, y, dy, wall, e);
	} else {
		bl_signal sig[BL_LSQ_MAXSIG];
		memcpy(sig, l->sig, (size_t)l->nsig * sizeof *sig);
		bl_reduction *red = bl_reduce(sys, l->reduce, e);
		if (!red) {
			bl_system_free(sys);
			return -1;
		}
		for (int j = 0; j < l->nsig; j++)
			bl_signal_reduce(&sig[j], red);
		rc = run_sys(l, (bl_system *)bl_reduction_system(red), sig, t, n, y, dy, wall, e);
		bl_reduction_free(red);
	}
	bl_system_free(sys);
	return rc;
}

int bl_lsq_simulate(bl_lsq *l, const double *t, long n, double *y, double *dy, bl_err *e)
{
	double wall;
	return simulate(l, t, n, y, dy, &wall, e);
}

void bl_lsq_resid_of(const bl_lsq *l, const double *y, long n, double *r)
{
	for (int j = 0; j < l->nsig; j++)
		for (long i = 0; i < l->nw; i++)
			r[j * l->nw + i] = (y[j * n + l->i0 + i] - l->rec[j][l->i0 + i]) / l->scale[j];
}

/* Keeps the first and the best residual of the fit, reports progress. */
static void record(bl_lsq *l, const double *p, const double *r, double wall, int sens)
{
	size_t m = (size_t)l->nsig * l->nw;
	double ss = 0;
	for (size_t i = 0; i < m; i++)
		ss += r[i] * r[i];
	if (l->runs == 1)
		memcpy(l->rfirst, r, m * sizeof *r);
	if (ss < l->ssbest) {
		l->ssbest = ss;
		memcpy(l->rbest, r, m * sizeof *r);
	}
	if (l->progress)
		l->progress(l->cb_ctx, l, p, sqrt(ss / m), wall, sens);
}

int bl_lsq_resid(void *ctx, const double *p, double *r, bl_err *e)
{
	bl_lsq *l = ctx;
	long n = l->i0 + l->nw;
	double wall;
	if (bl_lsq_set(l, p, e) || simulate(l, NULL, n, l->sim, NULL, &wall, e))
		return -1;
	bl_lsq_resid_of(l, l->sim, n, r);
	record(l, p, r, wall, 0);
	return 0;
}

int bl_lsq_resid_jac(void *ctx, const double *p, double *r, double *J, bl_err *e)
{
	bl_lsq *l = ctx;
	long n = l->i0 + l->nw;
	size_t m = (size_t)l->nsig * l->nw;
	double wall;
	if (bl_lsq_set(l, p, e) || simulate(l, NULL, n, l->sim, l->dsim, &wall, e))
		return -1;
	bl_lsq_resid_of(l, l->sim, n, r);
	record(l, p, r, wall, 1);
	for (int k = 0; k < l->nsens; k++)
		for (int j = 0; j < l->nsig; j++)
			for (long i = 0; i < l->nw; i++)
				J[j * l->nw + i + k * m] = l->dsim[((size_t)k * l->nsig + j) * n + l->i0 + i] / l->scale[j];
	return 0;
}

double bl_lsq_ftol(const bl_lsq *l, double ftol)
{
	return ftol > l->o.rtol ? ftol : l->o.rtol;
}
