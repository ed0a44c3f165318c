/* test_bl_integrate_task1.c: task 1 of MODEL.md section 7 on the reference
 * couple (harmonic 15 N at 131.65 Hz, blade 2 lagging by sigma = pi at
 * 263.3 rpm, law (31) with d = 2): BDF and BS23 agree over the first 0.1 s
 * (the full second is in the benchmark), and the energy balance closes. */
#include "tlib.h"
#include "bl_model.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct { int64_t dof; int n; double v[2001]; double slipmax; } rec;

static int on_out(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	rec *r = ctx;
	(void)t; (void)qd;
	if (r->n < 2001) r->v[r->n++] = q[r->dof];
	for (int k = 0; k < in->ncontacts; k++)
		if (fabs(in->slip[k]) > r->slipmax) r->slipmax = fabs(in->slip[k]);
	return 0;
}

static bl_system *task1(double d, bl_err *e)
{
	bl_model *m = bl_model_reference(2, 0, 5, e);
	if (!m) return NULL;
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 131.65;
	m->exc.phase_given = 0;
	for (int k = 0; k < m->nfric; k++)
		bl_law_paper(&m->fric[k].law, 0.6, 0.3, d, 1e-3, e);
	bl_system *s = bl_assemble(m, e);
	bl_model_free(m);
	return s;
}

static rec A, B;

int main(void)
{
	bl_err e;
	bl_system *s = task1(2.0, &e);
	if (!tlib_check(s != NULL, "task 1: reference couple assembles", "%s", e.msg))
		return tlib_done();
	CHECK(s->nforces == 2 && fabs(fabs(s->forces[1].phase - s->forces[0].phase) - M_PI) < 1e-6,
	      "task 1: blade 2 lags by sigma = pi");
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.rtol = 1e-7; o.atol = 1e-12;
	o.t1 = 0.1; o.dt_out = 1e-4;
	bl_run_result rb, ra;
	A.dof = B.dof = s->blades[1].shroud_v;
	o.method = BL_METHOD_BDF;
	int rc1 = bl_integrate(s, &o, on_out, &A, &rb, &e);
	tlib_check(rc1 == 0 && rb.status == BL_RUN_DONE, "task 1: BDF run completes", "%s", e.msg);
	o.method = BL_METHOD_BS23;
	int rc2 = bl_integrate(s, &o, on_out, &B, &ra, &e);
	tlib_check(rc2 == 0 && ra.status == BL_RUN_DONE, "task 1: BS23 run completes", "%s", e.msg);
	double pk = 0, err = 0;
	for (int i = 0; i < A.n && i < B.n; i++) {
		pk = fmax(pk, fabs(A.v[i]));
		err = fmax(err, fabs(A.v[i] - B.v[i]));
	}
	CHECK(A.n == 1001 && B.n == 1001, "task 1: 1001 samples of v2 from each");
	tlib_check(err <= 1e-4 * pk, "task 1: BDF and BS23 agree on v2 to 1e-4 of its peak over 0.1 s",
		   "max difference %.3g, peak %.3g (rel %.3g)", err, pk, err / pk);
	tlib_check(pk > 5e-4 && pk < 2e-2, "task 1: v2 peak of the order of mm", "peak %g", pk);
	tlib_check(A.slipmax > 0.1, "task 1: the contacts slip (macro-slip reached)", "max slip %g", A.slipmax);
	double sc = fmax(fabs(rb.energy.work), rb.energy.kin + rb.energy.pot);
	tlib_check(fabs(rb.energy.balance) < 1e-5 * sc, "task 1: BDF energy balance closes", "balance %.3g of %.3g",
		   rb.energy.balance, sc);
	tlib_check(rb.energy.fric > 0 && ra.energy.fric > 0, "task 1: friction dissipates", "D %g %g",
		   rb.energy.fric, ra.energy.fric);
	printf("# task1 0.1 s: BDF %ld steps %.3f s, BS23 %ld steps %.3f s, rel diff %.3g, peak %.4g, slip %.3g\n",
	       rb.stats.steps, rb.wall_s, ra.stats.steps, ra.wall_s, err / pk, pk, A.slipmax);
	bl_system_free(s);
	return tlib_done();
}
