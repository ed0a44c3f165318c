/* test_bl_integrate_sens.c: forward sensitivities as a capability of the one
 * run driver (bl_integrate with a bl_sens_spec, and bl_sens_integrate on top
 * of it), on a 1-DOF oscillator driven by a rectangular pulse train, so the
 * run restarts at NEDGE force edges and the sensitivities must be carried
 * over every restart.
 *
 *  - A stiffness parameter through the generic spec (g = dF/dk = -q) on the
 *    undamped oscillator, against the analytic derivative of the piecewise
 *    response x(t) = sum_j sigma_j F0/k (1 - cos(wn (t - t_j))), t > t_j
 *    (sigma_j = +1 at a rising edge t_j, -1 at a falling one), wn^2 = k/m:
 *      dx/dk = sum_j sigma_j F0 [-(1 - cos(wn tau))/k^2
 *                                + sin(wn tau) tau / (2 m wn k)],  tau = t - t_j.
 *  - The friction law's parameters (bl_sens_integrate) with a contact of
 *    law (31) to the ground, against central differences of two whole runs
 *    with p (1 +- h).
 *  - The initial state (s0 = e_k, no force term): on a damped 2-dof chain
 *    dy(t)/dy0 = exp(A t) by a Taylor series scaled and squared; with the
 *    law (31) contact, from a sliding start, against central differences of
 *    runs from y0 +- h e_k (from t = T1/10 on, past the identity at t0).
 *  - Statistics filled (restarts = NEDGE), Ctrl-C before and during a run
 *    (BL_RUN_INTERRUPTED), BS23 and a bad spec refused. */
#include "tlib.h"
#include "tsys.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include "bl_sens.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

#define NT 1001                 /* outputs at k DT, k = 0 .. NT - 1 */
#define DT 1e-4
#define T1 ((NT - 1) * DT)
#define PER 0.01                /* pulse train: period, width, delay */
#define TAU 0.004
#define DELAY 0.001
#define NEDGE 20                /* edges in (0, T1]: 2 per period, 10 periods */
#define M1 1.0
#define K1 (M1 * (2 * M_PI * 30) * (2 * M_PI * 30))
#define FAMP 2.0

static double T[NT];

typedef struct col {
	int n;
	double v[NT], s[3][NT];
	volatile int *flag;     /* set at t >= t_flag, as Ctrl-C would */
	double t_flag;
} col;

static bl_system *pulse_1dof(double c, const bl_law *law, double N)
{
	bl_force f;
	memset(&f, 0, sizeof f);
	f.kind = BL_FORCE_PULSES;
	f.dof = 0; f.F0 = FAMP; f.period = PER; f.tau = TAU; f.delay = DELAY;
	f.t_off = INFINITY;
	return tsys_1dof(M1, c, K1, law, N, 1, &f);
}

static bl_run_opts tight(void)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.rtol = 1e-10; o.atol = 1e-14; o.atol_v = 1e-12;
	o.t1 = T1;
	o.tout = T; o.ntout = NT;
	return o;
}

/* ---- the generic spec: p = k, dF/dk = -q ---- */
static int stiff_force(void *ctx, const bl_ode *ode, int k, double t, const double *y, double *g)
{
	(void)ctx, (void)ode, (void)k, (void)t;
	g[0] = -y[0];
	return 0;
}

static int take_run(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	col *c = ctx;
	(void)qd;
	if (c->n < NT) {
		c->v[c->n] = q[0];
		for (int k = 0; k < info->nsens && k < 3; k++)
			c->s[k][c->n] = info->sens[k][0];
		c->n++;
	}
	if (c->flag && t >= c->t_flag)
		*c->flag = 1;
	return 0;
}

static double dxdk_exact(double t)
{
	double wn = sqrt(K1 / M1), d = 0;
	for (int j = 0; j < NEDGE / 2; j++) {
		double te[2] = { DELAY + j * PER, DELAY + j * PER + TAU };
		for (int a = 0; a < 2; a++) {
			double tau = t - te[a], sg = a ? -1 : 1;
			if (tau > 0)
				d += sg * FAMP * (-(1 - cos(wn * tau)) / (K1 * K1) + sin(wn * tau) * tau / (2 * M1 * wn * K1));
		}
	}
	return d;
}

static void test_stiffness_analytic(void)
{
	bl_system *s = pulse_1dof(0, NULL, 0);
	double pbar = K1;
	bl_sens_spec sp = { 1, &pbar, stiff_force, NULL, NULL };
	bl_run_opts o = tight();
	o.sens = &sp;
	static col c;
	memset(&c, 0, sizeof c);
	bl_run_result res;
	bl_err e = { "" };
	int rc = bl_integrate(s, &o, take_run, &c, &res, &e);
	tlib_check(rc == 0 && res.status == BL_RUN_DONE && c.n == NT, "sens-spec: run with dx/dk completes",
		   "rc %d status %d outputs %d: %s", rc, res.status, c.n, e.msg);
	double ex[NT];
	for (int i = 0; i < NT; i++)
		ex[i] = dxdk_exact(T[i]);
	double rel = tlib_relmax(c.s[0], ex, NT);
	/* bound: 1e-5 of the peak (tolerances 1e-10; a sensitivity dropped or
	   restarted from 0 at an edge is off by O(1)) */
	tlib_check(rel < 1e-5, "sens-spec: dx/dk across 20 force edges matches the analytic derivative",
		   "max error %.3g of the peak", rel);
	tlib_check(res.stats.restarts == NEDGE, "sens-spec: one restart per force edge", "restarts %ld, edges %d",
		   res.stats.restarts, NEDGE);
	printf("# stiffness: rel err %.2g, steps %ld\n", rel, res.stats.steps);
	tsys_free(s);
}

/* ---- the friction law's parameters (bl_sens_integrate) ---- */
static bl_law LAW;
static int64_t EDOF = -1;

/* the oscillator with a contact of law (31) (p) to the ground, with its
 * friction element declared as bl_sens_integrate wants it */
static bl_system *fric_1dof(const double p[4])
{
	bl_err e;
	bl_law_paper(&LAW, p[0], p[1], p[2], p[3], &e);
	bl_system *s = pulse_1dof(0.5, &LAW, 1.0);
	s->nelements = 1;
	s->laws = &LAW;
	s->element_dof = &EDOF;
	return s;
}

static void unfric(bl_system *s)
{
	s->nelements = 0;
	s->laws = NULL;
	s->element_dof = NULL;
	tsys_free(s);
}

static int take_sens(void *ctx, long i, double t, const double *y, const double *const *s)
{
	col *c = ctx;
	if (i < NT) {
		c->v[i] = y[0];
		for (int k = 0; k < 3; k++)
			c->s[k][i] = s[k][0];
		c->n = (int)i + 1;
	}
	if (c->flag && t >= c->t_flag)
		*c->flag = 1;
	return 0;
}

static const double P0[4] = { 0.3, 0.2, 20.0, 1e-5 };
static const int PAR[3] = { BL_SENS_FS, BL_SENS_FD, BL_SENS_D };

/* q(t) of a whole run with parameter k at P0[k] (1 + rel) */
static void run_fd(int k, double rel, double *v)
{
	double p[4];
	memcpy(p, P0, sizeof p);
	p[k] *= 1 + rel;
	bl_system *s = fric_1dof(p);
	bl_run_opts o = tight();
	static col c;
	memset(&c, 0, sizeof c);
	bl_err e;
	bl_integrate(s, &o, take_run, &c, NULL, &e);
	memcpy(v, c.v, sizeof c.v);
	unfric(s);
}

static void test_friction_fd(void)
{
	bl_system *s = fric_1dof(P0);
	bl_run_opts o = tight();
	static col c;
	memset(&c, 0, sizeof c);
	bl_run_result res;
	bl_err e = { "" };
	int rc = bl_sens_integrate(s, &o, 3, PAR, take_sens, &c, &res, &e);
	tlib_check(rc == 0 && res.status == BL_RUN_DONE && c.n == NT, "sens-law: run completes",
		   "rc %d status %d outputs %d: %s", rc, res.status, c.n, e.msg);
	const bl_stats *st = &res.stats;
	tlib_check(st->steps > NEDGE && st->rhs_evals > st->steps && st->lin_setups > 0 && st->nonlin_iters > 0 &&
			   st->jac_evals > 0 && st->sens_rhs_evals > 0 && st->sens_nonlin_iters > 0 &&
			   st->outputs == NT && res.wall_s > 0,
		   "sens-law: statistics filled", "steps %ld rhs %ld setups %ld newton %ld jac %ld srhs %ld snewton %ld out %ld",
		   st->steps, st->rhs_evals, st->lin_setups, st->nonlin_iters, st->jac_evals, st->sens_rhs_evals,
		   st->sens_nonlin_iters, st->outputs);
	tlib_check(st->restarts == NEDGE, "sens-law: restarts = force edges crossed", "restarts %ld, edges %d",
		   st->restarts, NEDGE);
	static const char *const nm[3] = { "sens-law: dq/df_s", "sens-law: dq/df_d", "sens-law: dq/d" };
	for (int k = 0; k < 3; k++) {
		double h = 1e-2, vp[NT], vm[NT], fd[NT];
		run_fd(PAR[k], h, vp);
		run_fd(PAR[k], -h, vm);
		double big = 0;
		for (int i = 0; i < NT; i++)
			fd[i] = (vp[i] - vm[i]) / (2 * h * P0[PAR[k]]), big = fmax(big, fabs(fd[i]));
		double rel = tlib_relmax(c.s[k], fd, NT);
		/* bound: 5e-4 of the largest difference quotient (measured 6e-5:
		   the O(h^2) truncation of the differences; smaller h is worse,
		   solver noise / h: 2e-3 at h = 1e-5). A sensitivity lost or
		   reset at an edge is off by O(1). */
		char name[128];
		snprintf(name, sizeof name, "%s across 20 force edges matches central differences of runs", nm[k]);
		tlib_check(rel < 5e-4 && big > 1e-9, name, "max |FD| %.3g, max error %.3g of it", big, rel);
		printf("# %s: max |FD| %.3g, rel err %.2g\n", nm[k], big, rel);
	}
	unfric(s);
}

static void test_interrupt(void)
{
	static volatile int flag;
	static col c;
	bl_system *s = fric_1dof(P0);
	bl_run_opts o = tight();
	o.interrupt = &flag;
	bl_run_result res;
	bl_err e = { "" };
	flag = 1;
	memset(&c, 0, sizeof c);
	int rc = bl_sens_integrate(s, &o, 3, PAR, take_sens, &c, &res, &e);
	tlib_check(rc == 0 && res.status == BL_RUN_INTERRUPTED && res.t_end == 0 && c.n <= 1,
		   "sens-interrupt: set before the run stops it at t0", "rc %d status %d t_end %g outputs %d: %s",
		   rc, res.status, res.t_end, c.n, e.msg);
	flag = 0;
	memset(&c, 0, sizeof c);
	c.flag = &flag;
	c.t_flag = 0.05;
	rc = bl_sens_integrate(s, &o, 3, PAR, take_sens, &c, &res, &e);
	tlib_check(rc == 0 && res.status == BL_RUN_INTERRUPTED && res.t_end >= 0.05 && res.t_end < 0.06 &&
			   c.n > 400 && c.n < NT && res.stats.restarts > 0 && res.stats.restarts < NEDGE,
		   "sens-interrupt: Ctrl-C at t = 0.05 s stops the run there",
		   "rc %d status %d t_end %g outputs %d restarts %ld: %s", rc, res.status, res.t_end, c.n,
		   res.stats.restarts, e.msg);
	unfric(s);
}

static void test_refused(void)
{
	bl_system *s = pulse_1dof(0, NULL, 0);
	bl_sens_spec sp = { 1, NULL, stiff_force, NULL, NULL };
	bl_run_opts o = tight();
	o.sens = &sp;
	o.method = BL_METHOD_BS23;
	bl_run_result res;
	bl_err e = { "" };
	static col c;
	int rc = bl_integrate(s, &o, take_run, &c, &res, &e);
	tlib_check(rc < 0 && strstr(e.msg, "sensitivities need method=bdf") != NULL,
		   "sens-refused: method=bs23 with sensitivities", "rc %d: %s", rc, e.msg);
	o.method = BL_METHOD_BDF;
	sp.np = 0;
	rc = bl_integrate(s, &o, take_run, &c, &res, &e);
	tlib_check(rc < 0 && strstr(e.msg, "0 parameters") != NULL, "sens-refused: no parameters", "rc %d: %s", rc,
		   e.msg);
	sp.np = 1;
	double bad = -1;
	sp.pbar = &bad;
	rc = bl_integrate(s, &o, take_run, &c, &res, &e);
	tlib_check(rc < 0 && strstr(e.msg, "pbar") != NULL, "sens-refused: a scale pbar <= 0", "rc %d: %s", rc, e.msg);
	tsys_free(s);
}


/* ---- sensitivities to the initial state: s0 = e_k, no force term ---- */
#define N2 4                    /* the 2-dof state */

typedef struct phi_col {
	int n;
	double t[NT];
	double phi[NT][N2 * N2];   /* phi[i][r + N2 k] = d y_r(t_i) / d y0_k */
	double y[NT][N2];
} phi_col;

static int take_phi(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	phi_col *c = ctx;
	int n = (int)info->n;
	if (c->n < NT) {
		c->t[c->n] = t;
		for (int r = 0; r < n; r++)
			c->y[c->n][r] = q[r], c->y[c->n][n + r] = qd[r];
		for (int k = 0; k < info->nsens; k++)
			for (int r = 0; r < 2 * n; r++)
				c->phi[c->n][r + 2 * n * k] = info->sens[k][r];
		c->n++;
	}
	return 0;
}

/* exp(A t) of the m x m A (m <= N2) by scaling and squaring of the Taylor
 * series: independent of the integrator */
static void expm(int m, const double *A, double t, double *E)
{
	double X[N2 * N2], P[N2 * N2], S[N2 * N2], nrm = 0;
	for (int i = 0; i < m * m; i++)
		nrm = fmax(nrm, fabs(A[i] * t));
	int sq = 0;
	while (nrm * m > 0.5)
		nrm /= 2, sq++;
	for (int i = 0; i < m * m; i++)
		X[i] = A[i] * t / pow(2, sq), S[i] = P[i] = (i % (m + 1) == 0);
	for (int k = 1; k <= 30; k++) {
		double Q[N2 * N2] = { 0 };
		for (int j = 0; j < m; j++)
			for (int l = 0; l < m; l++)
				for (int i = 0; i < m; i++)
					Q[i + m * j] += P[i + m * l] * X[l + m * j] / k;
		memcpy(P, Q, sizeof Q);
		for (int i = 0; i < m * m; i++)
			S[i] += P[i];
	}
	for (; sq > 0; sq--) {
		double Q[N2 * N2] = { 0 };
		for (int j = 0; j < m; j++)
			for (int l = 0; l < m; l++)
				for (int i = 0; i < m; i++)
					Q[i + m * j] += S[i + m * l] * S[l + m * j];
		memcpy(S, Q, sizeof Q);
	}
	memcpy(E, S, (size_t)(m * m) * sizeof *E);
}

static const double *const *unit_columns(int m)
{
	static double e[N2][N2];
	static const double *col[N2];
	for (int k = 0; k < m; k++) {
		memset(e[k], 0, sizeof e[k]);
		e[k][k] = 1;
		col[k] = e[k];
	}
	return col;
}

/* a damped 2-dof chain under the pulse train (20 restarts): dy(t)/dy0 =
 * exp(A t), A = [[0, I], [-M^-1 K, -M^-1 B]] */
static void test_initial_linear(void)
{
	static const double M[4] = { 1, 0, 0, 0.5 }, K[4] = { 4e4, -1e4, -1e4, 3e4 }, B[4] = { 2, 0, 0, 1 };
	bl_force f;
	memset(&f, 0, sizeof f);
	f.kind = BL_FORCE_PULSES;
	f.dof = 0; f.F0 = FAMP; f.period = PER; f.tau = TAU; f.delay = DELAY;
	f.t_off = INFINITY;
	bl_system *s = tsys_new(2, M, B, NULL, K, 0, NULL, 1, &f);
	bl_sens_spec sp = { N2, NULL, NULL, NULL, unit_columns(N2) };
	bl_run_opts o = tight();
	o.sens = &sp;
	static phi_col c;
	memset(&c, 0, sizeof c);
	bl_run_result res;
	bl_err e = { "" };
	int rc = bl_integrate(s, &o, take_phi, &c, &res, &e);
	tlib_check(rc == 0 && res.status == BL_RUN_DONE && c.n == NT && res.stats.restarts == NEDGE,
		   "sens-y0: linear run with s0 = e_k, no force term, completes across 20 edges",
		   "rc %d status %d outputs %d restarts %ld: %s", rc, res.status, c.n, res.stats.restarts, e.msg);
	double A[16] = { 0 }, err = 0, big = 0, at0 = 0;
	for (int i = 0; i < 2; i++) {
		A[i + 4 * (2 + i)] = 1;
		for (int j = 0; j < 2; j++) {
			A[(2 + i) + 4 * j] = -K[i + 2 * j] / M[i + 2 * i];
			A[(2 + i) + 4 * (2 + j)] = -B[i + 2 * j] / M[i + 2 * i];
		}
	}
	for (int i = 0; i < c.n; i++) {
		double E[16];
		expm(4, A, c.t[i], E);
		for (int r = 0; r < 16; r++) {
			/* rows 0-1 (displacements) scaled by wn ~ 200 rad/s to compare with the velocities */
			double w = (r % 4) < 2 ? 200.0 : 1.0;
			err = fmax(err, w * fabs(c.phi[i][r] - E[r]));
			big = fmax(big, w * fabs(E[r]));
			if (i == 0)
				at0 = fmax(at0, fabs(c.phi[0][r] - (r % 5 == 0)));
		}
	}
	tlib_check(at0 == 0, "sens-y0: the output at t0 gives s0 = I", "max |s(t0) - I| %.3g", at0);
	/* bound: 1e-6 of the largest entry (rtol 1e-10 over 10 periods of
	   the faster mode; a sensitivity reset to 0 or e_k at a restart is off
	   by O(1)) */
	tlib_check(err < 1e-6 * big, "sens-y0: dy(t)/dy0 of a linear 2-dof system = exp(A t) (Taylor, squared)",
		   "max error %.3g of %.3g", err, big);
	printf("# linear dy/dy0: max error %.2g of %.3g\n", err / big, big);
	tsys_free(s);
}

/* y(t_i) of a run of the frictional oscillator from y0 */
static void run_from(const double *y0, phi_col *c)
{
	bl_system *s = fric_1dof(P0);
	bl_run_opts o = tight();
	o.q0 = y0;
	o.qd0 = y0 + 1;
	memset(c, 0, sizeof *c);
	bl_err e;
	bl_integrate(s, &o, take_phi, c, NULL, &e);
	unfric(s);
}

/* the oscillator with a law (31) contact to the ground, from a sliding
 * start: dy(t)/dy0 against central differences of runs from y0 +- h e_k */
static void test_initial_friction(void)
{
	static phi_col c, cp, cm;
	const double y0[2] = { 2e-5, 0.01 }, sc[2] = { 5e-5, 0.01 };
	bl_system *s = fric_1dof(P0);
	bl_sens_spec sp = { 2, NULL, NULL, NULL, unit_columns(2) };
	bl_run_opts o = tight();
	o.q0 = y0;
	o.qd0 = y0 + 1;
	o.sens = &sp;
	memset(&c, 0, sizeof c);
	bl_run_result res;
	bl_err e = { "" };
	int rc = bl_integrate(s, &o, take_phi, &c, &res, &e);
	unfric(s);
	tlib_check(rc == 0 && res.status == BL_RUN_DONE && c.n == NT, "sens-y0: frictional run with s0 = e_k completes",
		   "rc %d status %d outputs %d: %s", rc, res.status, c.n, e.msg);
	for (int k = 0; k < 2; k++) {
		double yp[2] = { y0[0], y0[1] }, ym[2] = { y0[0], y0[1] }, h = 1e-4 * sc[k], err = 0, big = 0;
		yp[k] += h;
		ym[k] -= h;
		run_from(yp, &cp);
		run_from(ym, &cm);
		for (int i = NT / 10; i < NT; i++)
			for (int r = 0; r < 2; r++) {
				double fd = (cp.y[i][r] - cm.y[i][r]) / (2 * h), w = sc[k] / sc[r];
				err = fmax(err, w * fabs(c.phi[i][r + 2 * k] - fd));
				big = fmax(big, w * fabs(fd));
			}
		char nm[128];
		snprintf(nm, sizeof nm, "sens-y0: dy/d%s0 with friction matches central differences of runs",
			 k ? "v" : "q");
		/* bound: 1e-3 (measured 5e-5, the O(h^2) of the differences) */
		tlib_check(err < 1e-3 * big && big > 0.1, nm, "max error %.3g of %.3g", err, big);
		printf("# friction dy/d%s0: max error %.2g of %.3g\n", k ? "v" : "q", err / big, big);
	}
}
int main(void)
{
	for (int i = 0; i < NT; i++)
		T[i] = i * DT;
	test_stiffness_analytic();
	test_friction_fd();
	test_interrupt();
	test_refused();
	test_initial_linear();
	test_initial_friction();
	return tlib_done();
}
