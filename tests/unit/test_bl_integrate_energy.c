/* test_bl_integrate_energy.c: the energy balance closes, the friction
 * dissipation is never negative and never decreases; the interrupt flag stops
 * a run cleanly keeping the data; a solver failure names the time and the dof. */
#include "tlib.h"
#include "tsys5.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include <math.h>
#include <stdio.h>

typedef struct {
	long n;
	double emax, bal_max, fric_prev, t_last;
	int fric_down, power_neg;
	volatile int *flag;
	double t_stop;
} watch;

static int on_out(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	watch *w = ctx;
	(void)q; (void)qd;
	w->n++;
	w->t_last = t;
	w->emax = fmax(w->emax, fmax(in->energy.kin + in->energy.pot, fabs(in->energy.work)));
	w->bal_max = fmax(w->bal_max, fabs(in->energy.balance));
	if (in->energy.fric < w->fric_prev - 1e-12 * fabs(w->fric_prev)) w->fric_down = 1;
	w->fric_prev = in->energy.fric;
	for (int k = 0; k < in->ncontacts; k++)
		if (in->slip[k] * in->ftan[k] < 0) w->power_neg = 1;
	if (w->flag && t >= w->t_stop) *w->flag = 1;
	return 0;
}

static void test_balance(bl_method meth, int events)
{
	bl_law law;
	bl_err e;
	bl_law_paper(&law, 0.6, 0.3, 2.0, 1e-3, &e);
	bl_system *s = tsys5_new(&law, 5.66, 15.0);
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth; o.events = events;
	o.rtol = 1e-10; o.atol = 1e-15; o.atol_v = 1e-12;
	o.t1 = meth == BL_METHOD_BS23 ? 0.1 : 0.3;
	o.dt_out = 1e-4;
	watch w = { 0 };
	bl_run_result res;
	int rc = bl_integrate(s, &o, on_out, &w, &res, &e);
	char nm[160], tag[32];
	snprintf(tag, sizeof tag, "%s%s", bl_method_name(meth), events ? " events" : "");
	snprintf(nm, sizeof nm, "%s energy: run completes", tag);
	tlib_check(rc == 0 && res.status == BL_RUN_DONE, nm, "%s", e.msg);
	snprintf(nm, sizeof nm, "%s energy: friction dissipates (D_fric > 0)", tag);
	tlib_check(res.energy.fric > 1e-3 * w.emax, nm, "D_fric %.3g, E %.3g", res.energy.fric, w.emax);
	snprintf(nm, sizeof nm, "%s energy: balance closes to 1e-6 at every output", tag);
	tlib_check(w.bal_max <= 1e-6 * w.emax, nm, "max |balance| %.3g of %.3g (%.3g)", w.bal_max, w.emax, w.bal_max / w.emax);
	snprintf(nm, sizeof nm, "%s energy: friction dissipation never decreases", tag);
	CHECK(!w.fric_down, nm);
	snprintf(nm, sizeof nm, "%s energy: friction power F_t c >= 0 at every output", tag);
	CHECK(!w.power_neg, nm);
	printf("# %s: balance %.3g rel, steps %ld, events %ld, W %.4g, Dv %.4g, Df %.4g\n", tag,
	       w.bal_max / w.emax, res.stats.steps, res.stats.events, res.energy.work, res.energy.visc, res.energy.fric);
	tsys_free(s);
}

static void test_interrupt(bl_method meth)
{
	bl_law law;
	bl_err e;
	bl_law_paper(&law, 0.6, 0.3, 2.0, 1e-3, &e);
	bl_system *s = tsys5_new(&law, 5.66, 15.0);
	volatile int flag = 0;
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth;
	o.t1 = 1.0; o.dt_out = 1e-3;
	o.interrupt = &flag;
	watch w = { 0 };
	w.flag = &flag; w.t_stop = 0.05;
	bl_run_result res;
	int rc = bl_integrate(s, &o, on_out, &w, &res, &e);
	char nm[160];
	snprintf(nm, sizeof nm, "%s interrupt: stops cleanly with status INTERRUPTED", bl_method_name(meth));
	tlib_check(rc == 0 && res.status == BL_RUN_INTERRUPTED, nm, "rc %d status %d", rc, res.status);
	snprintf(nm, sizeof nm, "%s interrupt: outputs up to the stop kept, t_end just after", bl_method_name(meth));
	tlib_check(w.n == 51 && res.t_end >= 0.05 && res.t_end < 0.06 && res.stats.steps > 0, nm,
		   "outputs %ld, t_end %g", w.n, res.t_end);
	tsys_free(s);
}

/* a law that turns to NaN beyond |c| > 0.01: the solver must fail and say where */
static double mu_bad(const bl_law *l, double c, double *dmu)
{
	(void)l;
	if (dmu) *dmu = 0.3;
	return fabs(c) > 0.01 ? NAN : 0.3 * c;
}

static void test_failure(bl_method meth)
{
	bl_law law;
	memset(&law, 0, sizeof law);
	law.name = "bad";
	law.mu = mu_bad;
	bl_err e;
	bl_system *s = tsys5_new(&law, 5.66, 15.0);
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth;
	o.t1 = 1.0; o.dt_out = 1e-4;
	watch w = { 0 };
	bl_run_result res;
	e.msg[0] = 0;
	int rc = bl_integrate(s, &o, on_out, &w, &res, &e);
	char nm[160];
	snprintf(nm, sizeof nm, "%s failure: reported with the time and the dof", bl_method_name(meth));
	tlib_check(rc < 0 && res.status == BL_RUN_FAILED && strstr(e.msg, "t = ") && strstr(e.msg, "dof")
		   && res.t_fail > 0 && res.t_fail < 1.0, nm, "rc %d status %d t_fail %g: %s", rc, res.status, res.t_fail, e.msg);
	snprintf(nm, sizeof nm, "%s failure: data before the failure delivered", bl_method_name(meth));
	tlib_check(w.n > 1 && w.t_last <= res.t_fail + 1e-12 && res.t_end <= res.t_fail + 1e-12, nm,
		   "outputs %ld, last %g, t_end %g, t_fail %g", w.n, w.t_last, res.t_end, res.t_fail);
	printf("# %s failure message: %s\n", bl_method_name(meth), e.msg);
	/* step limit */
	bl_law_paper(&law, 0.6, 0.3, 2.0, 1e-3, &e);
	tsys_free(s);
	s = tsys5_new(&law, 5.66, 15.0);
	o.max_steps = 50;
	rc = bl_integrate(s, &o, NULL, NULL, &res, &e);
	snprintf(nm, sizeof nm, "%s failure: step limit reported", bl_method_name(meth));
	tlib_check(rc < 0 && strstr(e.msg, "steps") && strstr(e.msg, "t = "), nm, "%s", e.msg);
	tsys_free(s);
}

static void test_bad_input(void)
{
	bl_err e;
	bl_law law;
	bl_law_none(&law);
	bl_system *s = tsys5_new(&law, 1.0, 1.0);
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.t1 = -1;
	CHECK(bl_integrate(s, &o, NULL, NULL, NULL, &e) < 0 && strstr(e.msg, "t0 < t1"), "bad input: t1 < t0 rejected");
	bl_run_opts_default(&o);
	o.rtol = 0;
	CHECK(bl_integrate(s, &o, NULL, NULL, NULL, &e) < 0 && strstr(e.msg, "rtol"), "bad input: rtol 0 rejected");
	bl_run_opts_default(&o);
	double tout[2] = { 0.5, 0.2 };
	o.tout = tout; o.ntout = 2;
	CHECK(bl_integrate(s, &o, NULL, NULL, NULL, &e) < 0 && strstr(e.msg, "ascend"), "bad input: unsorted tout rejected");
	s->M->x[0] = 0; s->M->x[1] = 0; s->M->x[2] = 0;
	bl_run_opts_default(&o);
	int rc = bl_integrate(s, &o, NULL, NULL, NULL, &e);
	tlib_check(rc < 0 && strstr(e.msg, "mass"), "bad input: singular mass rejected", "%s", e.msg);
	tsys_free(s);
}

int main(void)
{
	test_balance(BL_METHOD_BDF, 0);
	test_balance(BL_METHOD_BDF, 1);
	test_balance(BL_METHOD_BS23, 0);
	test_interrupt(BL_METHOD_BDF);
	test_interrupt(BL_METHOD_BS23);
	test_failure(BL_METHOD_BDF);
	test_failure(BL_METHOD_BS23);
	test_bad_input();
	return tlib_done();
}
