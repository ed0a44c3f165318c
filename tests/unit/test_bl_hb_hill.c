/* test_bl_hb_hill.c: Hill's Floquet multipliers of a harmonic-balance
 * solution (bl_hb_floquet) against two monodromy matrices of one period of
 * time integration from the HB state: the CVODES one (bl_hb_monodromy,
 * sensitivities to the initial state), and one by central differences of
 * 2n one-period runs from the HB state perturbed (bl_integrate, BDF at
 * tight tolerances), their eigenvalues by LAPACK. Compared: the largest
 * |multiplier|, the sets (above 1 % of the largest) and the verdict.
 *  - A 2-dof oscillator with a smooth (tanh) friction contact between its
 *    masses, below and near its first resonance; also the HB state is
 *    periodic under the integrator.
 *  - The same with law (31) on a falling branch (f_s > f_d): an unstable
 *    point (both monodromies 1.052, Hill 1.038).
 *  - The couple at task-1 conditions, reduced (reduce=2) at 125 and
 *    131.65 Hz and full at 131.65 Hz, with the wall times printed.
 *  - A set interrupt flag stops the monodromy. */
#include "tlib.h"
#include "tsys.h"
#include "bl_hb.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include "bl_model.h"
#include "bl_reduce.h"
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

extern void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda, double *wr,
		   double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
		   const int *lwork, int *info);

typedef struct { double q[2], qd[2]; } last_state;

static int keep_last(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	last_state *s = ctx;
	(void)t; (void)info;
	memcpy(s->q, q, sizeof s->q);
	memcpy(s->qd, qd, sizeof s->qd);
	return 0;
}

/* y(T) from y0 = [q; qd] */
static int one_period(const bl_system *s, double T, const double *y0, double *yT)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.t1 = T;
	o.rtol = 1e-11;
	o.atol = 1e-13;
	o.q0 = y0;
	o.qd0 = y0 + 2;
	last_state ls;
	bl_run_result r;
	bl_err e = { "" };
	if (bl_integrate(s, &o, keep_last, &ls, &r, &e))
		return -1;
	memcpy(yT, ls.q, sizeof ls.q);
	memcpy(yT + 2, ls.qd, sizeof ls.qd);
	return 0;
}

static double max_abs_eig(double *A, int n)
{
	double wr[8], wi[8], work[64], mx = 0;
	int lw = 64, one = 1, info;
	dgeev_("N", "N", &n, A, &n, wr, wi, NULL, &one, NULL, &one, work, &lw, &info);
	for (int i = 0; info == 0 && i < n; i++)
		mx = fmax(mx, hypot(wr[i], wi[i]));
	return info == 0 ? mx : NAN;
}

static double wall_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* multipliers compared above SET_FLOOR of the largest: Hill's choice may
 * take two copies of a real pair of strongly damped exponents (seen at
 * N = 2: the monodromies give 0.132 and 4.6e-6, Hill 0.1317 twice) */
#define SET_FLOOR 0.01

/* largest distance from a multiplier of a of modulus >= floor to the
 * nearest of b (n each) */
static double set_distance(const double complex *a, const double complex *b, int n, double floor)
{
	double d = 0;
	for (int i = 0; i < n; i++) {
		if (cabs(a[i]) < floor)
			continue;
		double best = INFINITY;
		for (int j = 0; j < n; j++)
			best = fmin(best, cabs(a[i] - b[j]));
		d = fmax(d, best);
	}
	return d;
}

/* Hill's multipliers (fl) against the CVODES monodromy's at x: the largest
 * |mu| within rel_max, the sets (both ways, above SET_FLOOR) within
 * set_tol, the same verdict; returns the distance between the sets */
static double check_mono(bl_hb *hb, const double *x, const bl_hb_floquet_res *fl, const char *what, double rel_max,
			 double set_tol)
{
	bl_hb_floquet_res mo;
	bl_err e = { "" };
	char nm[256];
	double t0 = wall_now();
	int rc = bl_hb_monodromy(hb, x, 1, &mo, &e);
	double wall = wall_now() - t0;
	snprintf(nm, sizeof nm, "%s: CVODES monodromy computed", what);
	if (!tlib_check(rc == 0 && mo.nmult == fl->nmult, nm, "rc %d, %d multipliers of %d: %s", rc, mo.nmult,
			fl->nmult, e.msg))
		return NAN;
	double fl0 = SET_FLOOR * mo.mult_max, d1 = set_distance(fl->mult, mo.mult, mo.nmult, fl0);
	double d2 = set_distance(mo.mult, fl->mult, mo.nmult, fl0), dall = set_distance(mo.mult, fl->mult, mo.nmult, 0);
	snprintf(nm, sizeof nm, "%s: Hill's largest |mu| = the CVODES monodromy's", what);
	tlib_check(fabs(fl->mult_max - mo.mult_max) < rel_max * mo.mult_max, nm, "Hill %.6f, monodromy %.6f",
		   fl->mult_max, mo.mult_max);
	snprintf(nm, sizeof nm, "%s: Hill's multipliers above %g of the largest = the CVODES monodromy's", what,
		 SET_FLOOR);
	tlib_check(fmax(d1, d2) < set_tol, nm, "largest distance to the other set %.3g, %.3g", d1, d2);
	snprintf(nm, sizeof nm, "%s: Hill's verdict = the monodromy's", what);
	tlib_check(fl->stable == mo.stable, nm, "Hill stable %d (%.6f), monodromy %d (%.6f)", fl->stable,
		   fl->mult_max, mo.stable, mo.mult_max);
	for (int i = 0; getenv("HILL_DEBUG") && i < mo.nmult; i++)
		printf("# %s: hill %10.6f %+10.6fi   mono %10.6f %+10.6fi\n", what, creal(fl->mult[i]), cimag(fl->mult[i]),
		       creal(mo.mult[i]), cimag(mo.mult[i]));
	printf("# %s: Hill %.6f, monodromy %.6f, set distance %.2g (all %.2g), closure %.2g, %ld steps, %.3f s\n",
	       what, fl->mult_max, mo.mult_max, fmax(d1, d2), dall, mo.closure, mo.steps, wall);
	free(mo.mult);
	return fmax(d1, d2);
}

/* law NULL: the tanh law (f 0.5, c_eps 0.05) */
static void check_at(double freq, double Nf, const bl_law *law, double rel_max, double set_tol)
{
	static const double M[4] = { 1, 0, 0, 0.2 }, K[4] = { 50, -10, -10, 10 }, B[4] = { 0.05, 0, 0, 0.01 };
	bl_law th;
	bl_err e = { "" };
	bl_law_tanh(&th, 0.5, 0.05, &e);
	if (law)
		th = *law;
	bl_contact c = { .dof_v = 0, .dof_phi = -1, .dof_e = 1, .arm = 0, .normal = Nf, .law = &th, .side = 'A' };
	bl_force f = tsys_harmonic(0, 2.0, freq, 0.0);
	bl_system *s = tsys_new(2, M, B, NULL, K, 1, &c, 1, &f);
	bl_hb *hb = bl_hb_new(s, 20, 512, &e);
	char nm[128];
	if (!tlib_check(hb != NULL, "hill: problem built", "%s", e.msg)) return;
	double x[2 * 41], Q[2 * 41], y0[4], yT[4], Phi[16];
	bl_hb_opts o;
	bl_hb_opts_default(&o);
	o.tol = 1e-12;
	bl_hb_stats st;
	snprintf(nm, sizeof nm, "hill f = %g Hz: HB converges", freq);
	if (!tlib_check(bl_hb_solve_start(hb, x, &o, &st, &e) == 0, nm, "%s", e.msg)) return;
	bl_hb_expand(hb, x, Q);
	bl_hb_state(hb, Q, 0.0, y0, y0 + 2);
	double T = 1 / freq, per = 0, sc = 0;
	one_period(s, T, y0, yT);
	for (int i = 0; i < 4; i++) {
		per = fmax(per, fabs(yT[i] - y0[i]));
		sc = fmax(sc, fabs(y0[i]));
	}
	snprintf(nm, sizeof nm, "hill f = %g Hz: the HB state is periodic under the integrator", freq);
	tlib_check(per < (law ? 5e-2 : 1e-3) * sc, nm, "y(T) - y(0) = %.3g of %.3g", per, sc);
	for (int j = 0; j < 4; j++) {
		double yp[4], ym[4], a[4], b[4], h = 1e-6 * (sc > 0 ? sc : 1);
		memcpy(yp, y0, sizeof yp);
		memcpy(ym, y0, sizeof ym);
		yp[j] += h;
		ym[j] -= h;
		one_period(s, T, yp, a);
		one_period(s, T, ym, b);
		for (int i = 0; i < 4; i++)
			Phi[i + 4 * j] = (a[i] - b[i]) / (2 * h);
	}
	double Pc[16];
	memcpy(Pc, Phi, sizeof Pc);
	double mono = max_abs_eig(Phi, 4);
	if (getenv("HILL_DEBUG")) {
		double wr[4], wi[4], wk[64];
		int n4 = 4, one = 1, lw = 64, inf;
		dgeev_("N", "N", &n4, Pc, &n4, wr, wi, NULL, &one, NULL, &one, wk, &lw, &inf);
		for (int i = 0; i < 4; i++) printf("# mono %g %g |%g|\n", wr[i], wi[i], hypot(wr[i], wi[i]));
	}
	bl_hb_floquet_res fl;
	int rc = bl_hb_floquet(hb, x, 1, &fl, &e);
	for (int i = 0; getenv("HILL_DEBUG") && rc == 0 && i < fl.nmult; i++)
		printf("# hill %g %g |%g|\n", creal(fl.mult[i]), cimag(fl.mult[i]), cabs(fl.mult[i]));
	snprintf(nm, sizeof nm, "hill f = %g Hz: max |multiplier| = differences' monodromy's (%.6f)", freq, mono);
	tlib_check(rc == 0 && fabs(fl.mult_max - mono) < rel_max * mono, nm, "Hill %.6f, monodromy %.6f (%s)",
		   fl.mult_max, mono, e.msg);
	snprintf(nm, sizeof nm, "hill f = %g Hz: stable", freq);
	tlib_check(rc == 0 && fl.stable == (mono <= 1), nm, "Hill stable %d, monodromy max %.6f", fl.stable, mono);
	if (rc == 0) {
		snprintf(nm, sizeof nm, "hill f = %g Hz, N = %g%s", freq, Nf, law ? ", law (31) falling" : "");
		check_mono(hb, x, &fl, nm, rel_max, set_tol);
	}
	free(fl.mult);
	bl_hb_free(hb);
	tsys_free(s);
}


/* the couple at task-1 conditions (bench_hb.c's: 263.3 rpm, law (31)
 * d = 2, 15 N, the phase following the frequency) */
static bl_system *couple(double *rate, bl_err *e)
{
	bl_model *m = bl_model_reference(2, 0, 5, e);
	if (!m)
		return NULL;
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 120.0;
	m->exc.t_off = INFINITY;
	for (int k = 0; k < m->nfric; k++)
		bl_law_paper(&m->fric[k].law, 0.6, 0.3, 2.0, 1e-3, e);
	bl_system *s = bl_assemble(m, e);
	if (s)
		*rate = 2 * M_PI * m->pitch / s->omega0;
	bl_model_free(m);
	return s;
}

/* Hill (timed) against the CVODES monodromy on s at freq with H harmonics
 * (4096 samples); the distance between the sets, NAN on failure */
static double couple_at(const bl_system *s, double rate, double freq, int H, double set_tol, const char *what)
{
	bl_err e = { "" };
	char nm[160];
	double dist = NAN;
	bl_hb *hb = bl_hb_new(s, H, 4096, &e);
	if (!tlib_check(hb != NULL, "couple: problem built", "%s", e.msg))
		return NAN;
	for (int k = 0; k < s->nforces; k++)
		bl_hb_phase_rule(hb, k, 0.0, s->forces[k].blade * rate);
	double *x = calloc((size_t)bl_hb_size(hb), sizeof *x);
	bl_hb_opts o;
	bl_hb_opts_default(&o);
	bl_hb_stats st;
	snprintf(nm, sizeof nm, "%s at %g Hz, H = %d: HB converges", what, freq, H);
	int rc = bl_hb_set_freq(hb, freq, &e) == 0 && bl_hb_solve_start(hb, x, &o, &st, &e) == 0;
	bl_hb_floquet_res fl;
	double t0 = wall_now();
	if (tlib_check(rc, nm, "%s", e.msg) && (rc = bl_hb_floquet(hb, x, 1, &fl, &e) == 0)) {
		printf("# %s at %g Hz, H = %d: Hill %.3f s (n = %lld)\n", what, freq, H, wall_now() - t0,
		       (long long)s->n);
		snprintf(nm, sizeof nm, "%s at %g Hz, H = %d", what, freq, H);
		dist = check_mono(hb, x, &fl, nm, 2e-3, set_tol);
		free(fl.mult);
	}
	free(x);
	bl_hb_free(hb);
	return dist;
}

/* The couple, reduced and full. At 125 Hz the reduced couple's HB state
 * closes only to 2.6 % at H = 9 (0.6 % at 20, 0.15 % at 40) and the
 * multipliers below the largest differ by up to 0.12 (0.089, 0.033):
 * Hill's truncated basis converges more slowly than the monodromy from the
 * HB state (its largest: 0.95989, 0.95927, 0.95928). Checked: the distance
 * shrinks with H. */
static void check_couple(void)
{
	bl_err e = { "" };
	double rate = 0;
	bl_system *s = couple(&rate, &e);
	if (!tlib_check(s != NULL, "couple: assembled", "%s", e.msg))
		return;
	bl_reduction *red = bl_reduce(s, 2, &e);
	if (tlib_check(red != NULL, "couple: reduced to 2 modes a blade", "%s", e.msg)) {
		const bl_system *rs = bl_reduction_system(red);
		double d9 = couple_at(rs, rate, 125.0, 9, 0.15, "couple reduce=2");
		double d20 = couple_at(rs, rate, 125.0, 20, 0.15, "couple reduce=2");
		tlib_check(d20 < 0.85 * d9, "couple reduce=2 at 125 Hz: Hill's multipliers approach the monodromy's as H grows",
			   "set distance %.3g at H = 9, %.3g at H = 20", d9, d20);
		couple_at(rs, rate, 131.65, 9, 1e-2, "couple reduce=2");
		bl_reduction_free(red);
	}
	couple_at(s, rate, 131.65, 9, 1e-2, "couple full");
	bl_system_free(s);
}


/* a flag set (Ctrl-C) stops the monodromy's runs: an error, no result */
static void check_interrupt(void)
{
	static const double M[4] = { 1, 0, 0, 0.2 }, K[4] = { 50, -10, -10, 10 }, B[4] = { 0.05, 0, 0, 0.01 };
	static volatile int flag = 1;
	bl_law th;
	bl_err e = { "" };
	bl_law_tanh(&th, 0.5, 0.05, &e);
	bl_contact c = { .dof_v = 0, .dof_phi = -1, .dof_e = 1, .arm = 0, .normal = 0.5, .law = &th, .side = 'A' };
	bl_force f = tsys_harmonic(0, 2.0, 0.8, 0.0);
	bl_system *s = tsys_new(2, M, B, NULL, K, 1, &c, 1, &f);
	bl_hb *hb = bl_hb_new(s, 20, 512, &e);
	double x[2 * 41];
	bl_hb_opts o;
	bl_hb_opts_default(&o);
	bl_hb_stats st;
	bl_hb_floquet_res r;
	int rc = hb && bl_hb_solve_start(hb, x, &o, &st, &e) == 0 ? 0 : -2;
	if (rc == 0) {
		bl_hb_set_interrupt(hb, &flag);
		rc = bl_hb_monodromy(hb, x, 1, &r, &e);
	}
	tlib_check(rc == -1 && strstr(e.msg, "interrupted") && r.mult == NULL, "monodromy: a set interrupt flag stops it",
		   "rc %d: %s", rc, e.msg);
	bl_hb_free(hb);
	tsys_free(s);
}
int main(void)
{
	check_at(0.8, 0.5, NULL, 2e-3, 5e-3);
	check_at(1.1, 0.5, NULL, 2e-3, 5e-3);
	check_at(1.1, 2.0, NULL, 2e-3, 5e-3);
	/* an unstable point: law (31) with a falling branch, f_s = 0.6 > f_d =
	   0.3, d = 5 s/m, c_r = 1e-3 m/s: the negative slope feeds energy in
	   (measured: Hill 1.038, monodromy 1.052, closure 7.6 %: this HB state
	   is far from periodic, so only 2 % and 0.15) */
	bl_law neg;
	bl_err e;
	bl_law_paper(&neg, 0.6, 0.3, 5.0, 1e-3, &e);
	check_at(1.1, 2.0, &neg, 2e-2, 0.15);
	check_interrupt();
	check_couple();
	return tlib_done();
}
