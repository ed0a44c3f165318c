/* test_bl_integrate_1dof.c: the integrators on oscillators with analytic
 * solutions: forced damped response (transient + steady state), response to
 * one rectangular pulse (edges not smeared), and the free decay with Coulomb
 * friction, whose amplitude drops by 4 F_f / k per cycle. */
#include "tlib.h"
#include "tsys.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include <math.h>
#include <stdio.h>

typedef struct { int n; double t[20001], x[20001], v[20001]; } rec;

static int record(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	rec *r = ctx;
	(void)info;
	if (r->n < 20001) {
		r->t[r->n] = t; r->x[r->n] = q[0]; r->v[r->n] = qd[0]; r->n++;
	}
	return 0;
}

static rec R;

/* m x'' + c x' + k x = F0 sin(w t), x(0) = x'(0) = 0 */
static double forced_exact(double m, double c, double k, double F0, double w, double t)
{
	double A = k - m * w * w, B = c * w, D = A * A + B * B;
	double wn = sqrt(k / m), z = c / (2 * m * wn), wd = wn * sqrt(1 - z * z);
	double xp0 = -F0 * B / D, vp0 = F0 * A * w / D;
	double C1 = -xp0, C2 = (-vp0 + z * wn * C1) / wd;
	return F0 / D * (A * sin(w * t) - B * cos(w * t)) +
	       exp(-z * wn * t) * (C1 * cos(wd * t) + C2 * sin(wd * t));
}

static void test_forced(bl_method meth)
{
	double m = 2.0, wn = 2 * M_PI * 10, k = m * wn * wn, c = 2 * 0.02 * wn * m, F0 = 3.0, f = 7.0;
	bl_force fo = tsys_harmonic(0, F0, f, 0.0);
	bl_system *s = tsys_1dof(m, c, k, NULL, 0, 1, &fo);
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth;
	o.rtol = 1e-10; o.atol = 1e-15; o.atol_v = 1e-13;
	o.t1 = 1.0; o.dt_out = 1e-3;
	bl_run_result res;
	bl_err e;
	R.n = 0;
	int rc = bl_integrate(s, &o, record, &R, &res, &e);
	char nm[128];
	snprintf(nm, sizeof nm, "%s forced 1-DOF: run completes", bl_method_name(meth));
	tlib_check(rc == 0 && res.status == BL_RUN_DONE, nm, "rc %d status %d: %s", rc, res.status, e.msg);
	snprintf(nm, sizeof nm, "%s forced 1-DOF: 1001 outputs at t0 + k dt", bl_method_name(meth));
	CHECK(R.n == 1001 && R.t[0] == 0.0 && fabs(R.t[1000] - 1.0) < 1e-12 && fabs(R.t[500] - 0.5) < 1e-12, nm);
	double emax = 0, xmax = 0;
	for (int i = 0; i < R.n; i++) {
		double ex = forced_exact(m, c, k, F0, 2 * M_PI * f, R.t[i]);
		if (fabs(R.x[i] - ex) > emax) emax = fabs(R.x[i] - ex);
		if (fabs(ex) > xmax) xmax = fabs(ex);
	}
	snprintf(nm, sizeof nm, "%s forced 1-DOF: matches analytic to 1e-6 relative", bl_method_name(meth));
	tlib_check(emax <= 1e-6 * xmax, nm, "max error %.3g, peak %.3g (rel %.3g)", emax, xmax, emax / xmax);
	snprintf(nm, sizeof nm, "%s forced 1-DOF: energy balance closes", bl_method_name(meth));
	double scale = fmax(fabs(res.energy.work), res.energy.kin + res.energy.pot);
	tlib_check(fabs(res.energy.balance) <= 1e-6 * scale, nm, "balance %.3g of %.3g", res.energy.balance, scale);
	printf("# %s forced: steps %ld rhs %ld jac %ld setups %ld rel err %.2g\n", bl_method_name(meth),
	       res.stats.steps, res.stats.rhs_evals, res.stats.jac_evals, res.stats.lin_setups, emax / xmax);
	tsys_free(s);
}

/* undamped m x'' + k x = F0 on [a, a + tau): exact piecewise response */
static double pulse_exact(double wn, double F0k, double a, double tau, double t)
{
	double x = 0;
	if (t > a) x += F0k * (1 - cos(wn * (t - a)));
	if (t > a + tau) x -= F0k * (1 - cos(wn * (t - a - tau)));
	return x;
}

static void test_pulse(bl_method meth)
{
	double m = 1.0, wn = 2 * M_PI * 5, k = wn * wn;
	bl_force fo;
	memset(&fo, 0, sizeof fo);
	fo.kind = BL_FORCE_PULSES; fo.dof = 0; fo.F0 = 2.0;
	fo.period = 10.0; fo.tau = 0.0313; fo.delay = 0.0171; fo.t_off = INFINITY;
	bl_system *s = tsys_1dof(m, 0.0, k, NULL, 0, 1, &fo);
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth;
	o.rtol = 1e-10; o.atol = 1e-14;
	o.t1 = 0.5; o.dt_out = 1e-3;
	bl_run_result res;
	bl_err e;
	R.n = 0;
	int rc = bl_integrate(s, &o, record, &R, &res, &e);
	double emax = 0, xmax = 0;
	for (int i = 0; i < R.n; i++) {
		double ex = pulse_exact(wn, 2.0 / k, 0.0171, 0.0313, R.t[i]);
		emax = fmax(emax, fabs(R.x[i] - ex));
		xmax = fmax(xmax, fabs(ex));
	}
	char nm[128];
	snprintf(nm, sizeof nm, "%s pulse 1-DOF: edges kept, matches analytic to 1e-6", bl_method_name(meth));
	tlib_check(rc == 0 && emax <= 1e-6 * xmax, nm, "rc %d, max error %.3g of %.3g", rc, emax, xmax);
	snprintf(nm, sizeof nm, "%s pulse 1-DOF: restarted at both edges", bl_method_name(meth));
	tlib_check(res.stats.restarts == 2, nm, "restarts %ld", res.stats.restarts);
	tsys_free(s);
}

/* free decay from x0 with Coulomb friction F_f = N f: peaks at t = j T drop by 4 F_f / k */
static void test_coulomb(bl_method meth, int events)
{
	double m = 1.0, wn = 2 * M_PI, k = wn * wn, N = 1.0, fc = 0.1, x0 = 0.1;
	bl_law law;
	bl_err e;
	bl_law_coulomb(&law, fc, 1e-7, &e);
	bl_system *s = tsys_1dof(m, 0.0, k, &law, N, 0, NULL);
	double tout[6] = { 0, 1, 2, 3, 4, 5 };
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth;
	o.events = events;
	o.rtol = 1e-9; o.atol = 1e-13;
	o.t1 = 5.0; o.tout = tout; o.ntout = 6;
	o.q0 = &x0;
	bl_run_result res;
	R.n = 0;
	int rc = bl_integrate(s, &o, record, &R, &res, &e);
	double drop = 4 * N * fc / k, emax = 0;
	for (int j = 0; j < R.n; j++)
		emax = fmax(emax, fabs(R.x[j] - (x0 - j * drop)));
	char nm[128];
	snprintf(nm, sizeof nm, "%s%s Coulomb decay: amplitude drops 4 F_f/k per cycle",
		 bl_method_name(meth), events ? " events" : "");
	tlib_check(rc == 0 && R.n == 6 && emax < 1e-4 * drop, nm, "rc %d (%s), n %d, max error %.3g of drop %.3g",
		   rc, rc ? e.msg : "", R.n, emax, drop);
	printf("# %s%s coulomb: steps %ld rhs %ld events %ld restarts %ld wall %.3f s\n", bl_method_name(meth),
	       events ? " events" : "", res.stats.steps, res.stats.rhs_evals, res.stats.events, res.stats.restarts,
	       res.wall_s);
	if (events) {
		snprintf(nm, sizeof nm, "%s Coulomb decay with events: 2 kink crossings per half cycle", bl_method_name(meth));
		tlib_check(res.stats.events >= 18 && res.stats.events <= 22, nm, "events %ld", res.stats.events);
	}
	tsys_free(s);
}

int main(void)
{
	test_forced(BL_METHOD_BDF);
	test_forced(BL_METHOD_BS23);
	test_pulse(BL_METHOD_BDF);
	test_pulse(BL_METHOD_BS23);
	test_coulomb(BL_METHOD_BDF, 0);
	test_coulomb(BL_METHOD_BDF, 1);
	test_coulomb(BL_METHOD_BS23, 1);
	return tlib_done();
}
