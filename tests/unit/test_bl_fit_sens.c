/* test_bl_fit_sens.c: CVODES forward sensitivities to the friction law's
 * parameters (bl_sens) against central differences of two whole runs
 * (bl_integrate) on the identification rig of MODEL.md 7, shortened, with
 * rigid contacts and with elastic ones (contact stiffness k_t = 1e5 N/m,
 * where c_r does nothing: both are 0 there). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "tlib.h"
#include "bl_model.h"
#include "bl_friction.h"
#include "bl_sens.h"

#define NT 301
static double T[NT];
static int64_t DOF;

typedef struct col { double v[NT]; double s[4][NT]; } col;

static int take(void *ctx, long i, double t, const double *y, const double *const *s)
{
	col *c = ctx;
	(void)t;
	c->v[i] = y[DOF];
	for (int k = 0; k < 4; k++)
		c->s[k][i] = s[k][DOF];
	return 0;
}

static int take_run(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	double *v = ctx;
	(void)t, (void)qd;
	v[info->index] = q[DOF];
	return 0;
}

static bl_model *rig(double kt)
{
	bl_err e;
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	m->fric[0].Fp = 10;
	m->fric[0].kt = kt;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15;
	m->exc.freq = 131.65;
	m->exc.phase_given = 1;
	m->exc.phase = M_PI;
	m->exc.t_off = 0.02;
	return m;
}

/* Tight tolerances, outputs at the times T. */
static bl_run_opts tight_opts(void)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.rtol = 1e-8;
	o.atol = 1e-13;
	o.t1 = T[NT - 1];
	o.tout = T;
	o.ntout = NT;
	return o;
}

static void run_v(bl_model *m, int k, double p, double *v)
{
	double q[4];
	memcpy(q, m->fric[0].law.p, sizeof q);
	double p0 = q[k];
	q[k] = p;
	bl_err e;
	bl_law_paper(&m->fric[0].law, q[0], q[1], q[2], q[3], &e);
	bl_system *s = bl_assemble(m, &e);
	bl_run_opts o = tight_opts();
	bl_run_result r;
	bl_integrate(s, &o, take_run, v, &r, &e);
	bl_system_free(s);
	q[k] = p0;
	bl_law_paper(&m->fric[0].law, q[0], q[1], q[2], q[3], &e);   /* restore */
}

static void check_sens(double kt, int loose)
{
	bl_err e = { "" };
	bl_model *m = rig(kt);
	bl_system *s = bl_assemble(m, &e);
	DOF = s->blades[1].shroud_v;
	bl_run_opts o = tight_opts();
	o.sens_loose = loose;
	int par[4] = { BL_SENS_FS, BL_SENS_FD, BL_SENS_D, BL_SENS_CR };
	col *c = calloc(1, sizeof *c);
	bl_run_result res;
	int rc = bl_sens_integrate(s, &o, 4, par, take, c, &res, &e);
	char nm[64];
	snprintf(nm, sizeof nm, "sens-run (k_t %g%s)", kt, loose ? ", no error test on s" : "");
	if (!tlib_check(rc == 0, nm, "%s", e.msg))
		return;
	fprintf(stderr, "sensitivities (k_t %g%s): %ld steps, %.3g s\n", kt, loose ? ", loose" : "", res.stats.steps,
		res.wall_s);
	double base[NT];
	run_v(m, 0, m->fric[0].law.p[0], base);
	double worst = 0, big = 0;
	for (int i = 0; i < NT; i++)
		worst = fmax(worst, fabs(base[i] - c->v[i])), big = fmax(big, fabs(base[i]));
	snprintf(nm, sizeof nm, "sens-state-matches-run (k_t %g)", kt);
	tlib_check(worst < 1e-4 * big, nm, "state differs by %g of %g", worst, big);
	static const char *const names[4] = { "sens-fs", "sens-fd", "sens-d", "sens-cr" };
	for (int k = 0; k < 4; k++) {
		double p = m->fric[0].law.p[k], h = 1e-3 * p, vp[NT], vm[NT];
		run_v(m, k, p + h, vp);
		run_v(m, k, p - h, vm);
		double err = 0, mag = 0;
		for (int i = 0; i < NT; i++) {
			double fd = (vp[i] - vm[i]) / (2 * h);
			err = fmax(err, fabs(fd - c->s[k][i]));
			mag = fmax(mag, fabs(fd));
		}
		fprintf(stderr, "%s (k_t %g): max |FD| %g, max |FD - CVODES| %g\n", names[k], kt, mag, err);
		snprintf(nm, sizeof nm, "%s (k_t %g%s)%s", names[k], kt, loose ? ", no error test on s" : "",
			 kt > 0 && k == 3 ? ": 0, as it should" : "");
		tlib_check(err < 0.02 * mag + 1e-12 && (kt == 0 || k != 3 ? mag > 1e-7 : mag == 0), nm,
			   "CVODES differs from FD by %g of %g", err, mag);
	}
	free(c);
	bl_system_free(s);
	bl_model_free(m);
}

int main(void)
{
	for (int i = 0; i < NT; i++)
		T[i] = i * 1e-4;
	check_sens(0, 0);
	check_sens(1e5, 0);
	check_sens(0, 1);   /* as diagnose runs them */
	return tlib_done();
}
