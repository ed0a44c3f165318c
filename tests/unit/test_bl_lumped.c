/* test_bl_lumped.c: lumped oscillator blades, ground friction contacts and
 * base excitation (issue 14), each against an independent value:
 *  - harmonic base excitation of a linear oscillator: the closed-form
 *    transmissibility |z/U| = sqrt(k^2 + (c w)^2) / sqrt((k - m w^2)^2 +
 *    (c w)^2), by a long time run and by harmonic balance;
 *  - free decay: frequency and decay rate from the zero crossings and the
 *    peaks equal sqrt(k/m - (c/2m)^2) and c/2m; modes give sqrt(k/m) and
 *    the ratio c / (2 sqrt(k m));
 *  - a Coulomb contact to the ground under a harmonic force: Den Hartog's
 *    exact steady state (1931), by harmonic balance and by time integration;
 *  - a stuck elastic ground contact (k_t): the frequency sqrt((k + k_t)/m);
 *  - the energy balance with a ground contact, its friction dissipation
 *    and the work against trapezoidal sums of the outputs;
 *  - the harmonic fit of a synthetic noisy record recovers w, a_h, b_h;
 *  - a row of oscillators with a friction element: K's entries by hand;
 *  - bad input: clear errors. */
#include "tlib.h"
#include "bl_model.h"
#include "bl_friction.h"
#include "bl_integrate.h"
#include "bl_hb.h"
#include "bl_harmfit.h"
#include "bl_reduce.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NMAX 600000

/* nb oscillators (m, k, c) in a row, no friction elements, no damping. */
static bl_model *osc_model(int nb, double m, double k, double c)
{
	bl_model *M = calloc(1, sizeof *M);
	M->nblades = nb;
	M->blades = calloc((size_t)nb, sizeof *M->blades);
	for (int j = 0; j < nb; j++)
		bl_blade_oscillator(&M->blades[j], m, k, c);
	M->pitch = 6 * M_PI / 180;
	M->exc.kind = BL_EXC_NONE;
	M->exc.t_off = INFINITY;
	M->exc.tab_blade = -1;
	return M;
}

typedef struct {
	long n;
	double *t, *v, *vd, *slip, *ft;
} trace;

static int collect(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	trace *r = ctx;
	if (r->n >= NMAX)
		return 1;
	r->t[r->n] = t;
	r->v[r->n] = q[0];
	r->vd[r->n] = qd[0];
	r->slip[r->n] = in->ncontacts ? in->slip[0] : 0;
	r->ft[r->n] = in->ncontacts ? in->ftan[0] : 0;
	r->n++;
	return 0;
}

static trace *trace_new(void)
{
	trace *r = calloc(1, sizeof *r);
	r->t = malloc(NMAX * sizeof *r->t);
	r->v = malloc(NMAX * sizeof *r->v);
	r->vd = malloc(NMAX * sizeof *r->vd);
	r->slip = malloc(NMAX * sizeof *r->slip);
	r->ft = malloc(NMAX * sizeof *r->ft);
	return r;
}

static void trace_free(trace *r)
{
	free(r->t); free(r->v); free(r->vd); free(r->slip); free(r->ft);
	free(r);
}

/* Runs s over [0, t1] with outputs every dt from (x0, v0). */
static int run(const bl_system *s, double t1, double dt, double x0, double v0, double rtol, trace *r,
	       bl_run_result *res)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.t1 = t1;
	o.dt_out = dt;
	o.rtol = rtol;
	o.atol = 1e-12;
	double q0[8] = { x0 }, qd0[8] = { v0 };
	o.q0 = q0;
	o.qd0 = qd0;
	bl_err e = { "" };
	r->n = 0;
	if (bl_integrate(s, &o, collect, r, res, &e)) {
		printf("# run failed: %s\n", e.msg);
		return -1;
	}
	return 0;
}

/* max |v| over t >= from */
static double peak_after(const trace *r, double from)
{
	double p = 0;
	for (long i = 0; i < r->n; i++)
		if (r->t[i] >= from)
			p = fmax(p, fabs(r->v[i]));
	return p;
}

/* max |q_0(t)| over one period of the HB solution of s with H harmonics */
static double hb_amp(const bl_system *s, int H, int N, double f)
{
	bl_err e = { "" };
	bl_hb *hb = bl_hb_new(s, H, N, &e);
	if (!hb) {
		printf("# hb: %s\n", e.msg);
		return NAN;
	}
	int64_t m = bl_hb_size(hb);
	double *x = calloc((size_t)m + 1, sizeof *x), *Q = calloc((size_t)s->n * (2 * H + 1), sizeof *Q);
	bl_hb_linear(hb, x);
	bl_hb_opts o;
	bl_hb_opts_default(&o);
	o.tol = 1e-10;
	o.max_iter = 60;
	bl_hb_stats st;
	double amp = NAN;
	if (m == 0 || bl_hb_solve(hb, x, &o, &st, &e) == 0) {
		bl_hb_expand(hb, x, Q);
		amp = 0;
		for (int j = 0; j < 20000; j++) {
			double q[8];
			bl_hb_state(hb, Q, j / (20000 * f), q, NULL);
			amp = fmax(amp, fabs(q[0]));
		}
	} else
		printf("# hb solve: %s\n", e.msg);
	free(x);
	free(Q);
	bl_hb_free(hb);
	return amp;
}

static void test_transmissibility(void)
{
	const double m = 2, k = 800, c = 0.8, U = 0.01;
	static const double fs[] = { 1.0, 2.0, 3.2 };
	trace *r = trace_new();
	for (int i = 0; i < 3; i++) {
		double f = fs[i], w = 2 * M_PI * f;
		double want = U * sqrt(k * k + c * c * w * w) / sqrt(pow(k - m * w * w, 2) + c * c * w * w);
		bl_model *M = osc_model(1, m, k, c);
		bl_base_harmonic(&M->base, U, f);
		bl_err e = { "" };
		bl_system *s = bl_assemble(M, &e);
		bl_run_result res;
		/* the transient decays as exp(-c t / 2m) = exp(-0.2 t): 1e-7 after 80 s */
		int ok = s && s->nforces == 1 && run(s, 80.0, 1.0 / (f * 2000), 0, 0, 1e-9, r, &res) == 0;
		double got = ok ? peak_after(r, 80.0 - 2.0 / f) : NAN, hb = s ? hb_amp(s, 3, 64, f) : NAN;
		printf("# base %g Hz: |z| time %.9g, hb %.9g, closed form %.9g (U %g)\n", f, got, hb, want, U);
		char nm[96];
		snprintf(nm, sizeof nm, "base excitation %g Hz: steady amplitude by time run = transmissibility", f);
		tlib_check(fabs(got - want) < 2e-6 * want, nm, "got %.9g, want %.9g (%s)", got, want, e.msg);
		snprintf(nm, sizeof nm, "base excitation %g Hz: hbm amplitude = transmissibility", f);
		tlib_check(fabs(hb - want) < 1e-7 * want, nm, "got %.9g, want %.9g", hb, want);
		bl_system_free(s);
		bl_model_free(M);
	}
	trace_free(r);
}

/* up-crossings of v by linear interpolation, and peaks (three-point parabola) */
static void test_free_decay(void)
{
	const double m = 3.0799, k = 1191, c = 0.669, x0 = 0.01;
	bl_model *M = osc_model(1, m, k, c);
	bl_err e = { "" };
	bl_system *s = bl_assemble(M, &e);
	trace *r = trace_new();
	bl_run_result res;
	double wn = sqrt(k / m), sg = c / (2 * m), wd = sqrt(wn * wn - sg * sg);
	int ok = s && run(s, 10.0, 1e-4, x0, 0, 1e-10, r, &res) == 0;
	double tc[64], pk[64], tp[64];
	int nc = 0, np = 0;
	for (long i = 1; ok && i + 1 < r->n; i++) {
		if (r->v[i - 1] < 0 && r->v[i] >= 0 && nc < 64)
			tc[nc++] = r->t[i - 1] + (r->t[i] - r->t[i - 1]) * (-r->v[i - 1]) / (r->v[i] - r->v[i - 1]);
		if (r->v[i] > r->v[i - 1] && r->v[i] >= r->v[i + 1] && np < 64) {
			double a = r->v[i - 1], b = r->v[i], cc = r->v[i + 1], d = 0.5 * (a - cc) / (a - 2 * b + cc);
			pk[np] = b - 0.25 * (a - cc) * d;
			tp[np++] = r->t[i] + d * 1e-4;
		}
	}
	double wgot = nc > 2 ? 2 * M_PI * (nc - 1) / (tc[nc - 1] - tc[0]) : NAN;
	double sgot = np > 2 ? log(pk[0] / pk[np - 1]) / (tp[np - 1] - tp[0]) : NAN;
	printf("# free decay: w_d %.9g (want %.9g), decay %.9g 1/s (want c/2m = %.9g), %d crossings\n", wgot, wd, sgot,
	       sg, nc);
	tlib_check(fabs(wgot - wd) < 1e-6 * wd, "free decay: damped frequency = sqrt(k/m - (c/2m)^2)", "got %.9g, want %.9g",
		   wgot, wd);
	tlib_check(fabs(sgot - sg) < 1e-5 * sg, "free decay: decay rate = c / 2m", "got %.9g, want %.9g", sgot, sg);
	bl_modes *md = s ? bl_modal(s, 1, 0, &e) : NULL;
	tlib_check(md && md->n == 1 && fabs(md->freq_hz[0] - wn / (2 * M_PI)) < 1e-10 * wn &&
		   fabs(md->damping[0] - c / (2 * sqrt(k * m))) < 1e-10 && md->type[0] == BL_MODE_BENDING,
		   "modes of a lumped oscillator: sqrt(k/m), ratio c / (2 sqrt(k m)), a translation (bending)",
		   "%s", md ? "values differ" : e.msg);
	bl_modes_free(md);
	trace_free(r);
	bl_system_free(s);
	bl_model_free(M);
}

/* Den Hartog (1931), m x'' + k x + F sign(x') = P sin(w t): x0 k / P =
 * sqrt(V^2 - U^2 (F/P)^2), V = 1 / (1 - beta^2), U = sin(pi/beta) / (beta
 * (1 + cos(pi/beta))), beta = w / w_n (as test_bl_hb.c). */
static double den_hartog(double beta, double FP)
{
	double V = 1 / (1 - beta * beta), U = sin(M_PI / beta) / (beta * (1 + cos(M_PI / beta)));
	return sqrt(V * V - U * U * FP * FP);
}

static bl_model *coulomb_model(double beta, double FP, double eps)
{
	bl_model *M = osc_model(1, 1.0, 1.0, 0.0);
	bl_err e = { "" };
	bl_blade_def *b = &M->blades[0];
	b->ground = 1;
	b->ground_N = 1.0;
	bl_law_coulomb(&b->ground_law, FP, eps, &e);
	M->exc.kind = BL_EXC_HARMONIC;
	M->exc.F0 = 1.0;
	M->exc.freq = beta / (2 * M_PI);
	return M;
}

static void test_den_hartog(void)
{
	static const double betas[] = { 0.6, 0.8 };
	trace *r = trace_new();
	for (int i = 0; i < 2; i++) {
		double beta = betas[i], want = den_hartog(beta, 0.3), T = 2 * M_PI / beta;
		bl_model *M = coulomb_model(beta, 0.3, 1e-5);
		bl_err e = { "" };
		bl_system *s = bl_assemble(M, &e);
		double hb = s ? hb_amp(s, 31, 1 << 15, beta / (2 * M_PI)) : NAN;
		bl_run_result res;
		/* from rest; the free part dies by friction within a few tens of periods */
		int ok = s && run(s, 120 * T, T / 2000, 0, 0, 1e-8, r, &res) == 0;
		double got = ok ? peak_after(r, 118 * T) : NAN;
		printf("# ground coulomb beta %g: hb %.6g, time %.6g, den hartog %.6g\n", beta, hb, got, want);
		char nm[96];
		snprintf(nm, sizeof nm, "ground coulomb contact beta %g: hbm = Den Hartog within 1%%", beta);
		tlib_check(fabs(hb - want) < 0.01 * want, nm, "got %.6g, want %.6g (%s)", hb, want, e.msg);
		snprintf(nm, sizeof nm, "ground coulomb contact beta %g: time run = Den Hartog within 0.5%%", beta);
		tlib_check(fabs(got - want) < 0.005 * want, nm, "got %.6g, want %.6g", got, want);
		bl_system_free(s);
		bl_model_free(M);
	}
	trace_free(r);
}

/* Stuck elastic contact: well below the friction limit (k_t x / N f =
 * 0.01) the bristle is nearly a spring k_t (its Dahl hysteresis loses a
 * little, of the order of that ratio): free vibration at sqrt((k + k_t)
 * / m), started by a velocity so that the spring and the unstressed
 * bristle share the rest position. */
static void test_stuck_bristle(void)
{
	const double m = 1, k = 100, kt = 300, x0 = 1e-3;
	bl_model *M = osc_model(1, m, k, 0);
	bl_err e = { "" };
	bl_blade_def *b = &M->blades[0];
	b->ground = 1;
	b->ground_N = 100;
	b->ground_kt = kt;
	bl_law_coulomb(&b->ground_law, 0.3, 1e-4, &e);   /* limit 30 N, kt x0 = 0.3 N */
	bl_system *s = bl_assemble(M, &e);
	trace *r = trace_new();
	bl_run_result res;
	int ok = s && s->n == 2 && run(s, 5.0, 1e-4, 0, x0 * sqrt((k + kt) / m), 1e-10, r, &res) == 0;
	double t0 = NAN, t1 = NAN;
	int nc = 0;
	for (long i = 1; ok && i < r->n; i++)
		if (r->v[i - 1] < 0 && r->v[i] >= 0) {
			double tc = r->t[i - 1] + (r->t[i] - r->t[i - 1]) * (-r->v[i - 1]) / (r->v[i] - r->v[i - 1]);
			if (nc++ == 0) t0 = tc; else t1 = tc;
		}
	double w = 2 * M_PI * (nc - 1) / (t1 - t0), want = sqrt((k + kt) / m);
	printf("# stuck bristle: w %.9g, want %.9g; peak %.4g\n", w, want, peak_after(r, 4.0));
	tlib_check(fabs(w - want) < 1e-3 * want && peak_after(r, 4.0) > 0.8 * x0 && peak_after(r, 4.0) < x0,
		   "ground contact k_t, stuck: frequency sqrt((k + k_t)/m) to 1e-3; the hysteresis loses < 2% a cycle", "w %.9g, want %.9g (%s)", w, want,
		   e.msg);
	trace_free(r);
	bl_system_free(s);
	bl_model_free(M);
}

/* int_0^T f dt by the trapezoid rule on the outputs */
static double trapz(const trace *r, const double *f1, const double *f2)
{
	double s = 0;
	for (long i = 1; i < r->n; i++)
		s += 0.5 * (r->t[i] - r->t[i - 1]) * (f1[i] * f2[i] + f1[i - 1] * f2[i - 1]);
	return s;
}

static void test_energy(void)
{
	const double m = 0.5, k = 2000, c = 0.3, U = 0.004, f = 9.0;
	bl_model *M = osc_model(1, m, k, c);
	bl_err e = { "" };
	bl_blade_def *b = &M->blades[0];
	b->ground = 1;
	b->ground_N = 2.0;
	bl_law_paper(&b->ground_law, 0.6, 0.3, 2.0, 1e-3, &e);
	bl_base_harmonic(&M->base, U, f);
	bl_system *s = bl_assemble(M, &e);
	trace *r = trace_new();
	bl_run_result res;
	int ok = s && run(s, 3.0, 2e-5, 0, 0, 1e-9, r, &res) == 0;
	double *F = malloc(NMAX * sizeof *F), *vis = malloc(NMAX * sizeof *vis);
	for (long i = 0; ok && i < r->n; i++) {
		F[i] = bl_force_eval(&s->forces[0], r->t[i]);
		vis[i] = c * r->vd[i];
	}
	const bl_energy *E = &res.energy;
	double fr = ok ? trapz(r, r->slip, r->ft) : NAN, wk = ok ? trapz(r, F, r->vd) : NAN;
	double vs = ok ? trapz(r, vis, r->vd) : NAN, scale = fabs(E->work);
	printf("# energy: work %.6g (trapz %.6g), visc %.6g (%.6g), fric %.6g (%.6g), kin+pot %.6g, balance %.3g\n",
	       E->work, wk, E->visc, vs, E->fric, fr, E->kin + E->pot, E->balance);
	tlib_check(ok && fabs(E->balance) < 1e-6 * scale && E->fric > 0.2 * scale,
		   "ground contact: energy balance closes (work = visc + fric + stored) with real friction dissipation",
		   "balance %.3g of %.3g, fric %.3g", E->balance, scale, E->fric);
	tlib_check(fabs(E->fric - fr) < 1e-3 * fr && fabs(E->work - wk) < 1e-3 * scale && fabs(E->visc - vs) < 1e-3 * vs,
		   "ground contact: fric, work, visc = trapezoidal sums of slip * F_t, F v', c v'^2",
		   "fric %.6g vs %.6g, work %.6g vs %.6g, visc %.6g vs %.6g", E->fric, fr, E->work, wk, E->visc, vs);
	free(F);
	free(vis);
	trace_free(r);
	bl_system_free(s);
	bl_model_free(M);
}

/* splitmix64 + Box-Muller: reproducible Gaussian noise */
static double gauss(unsigned long long *st)
{
	double u[2];
	for (int i = 0; i < 2; i++) {
		unsigned long long z = (*st += 0x9e3779b97f4a7c15ULL);
		z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
		z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
		z ^= z >> 31;
		u[i] = ((z >> 11) + 0.5) / 9007199254740992.0;
	}
	return sqrt(-2 * log(u[0])) * cos(2 * M_PI * u[1]);
}

static void test_harmfit(void)
{
	enum { N = 2501 };
	static double t[N], u[N];
	const double w = 2 * M_PI * 1.0137, a0 = 2e-4, a[3] = { 1e-3, -2e-4, 5e-5 }, b[3] = { 9e-3, 1e-4, -8e-5 };
	const double sigma = 1e-4;
	unsigned long long st = 12345;
	for (int i = 0; i < N; i++) {
		t[i] = 0.004 * i;
		u[i] = a0 + sigma * gauss(&st);
		for (int h = 1; h <= 3; h++)
			u[i] += a[h - 1] * cos(h * w * t[i]) + b[h - 1] * sin(h * w * t[i]);
	}
	bl_harmfit f;
	bl_err e = { "" };
	int rc = bl_harmfit_fit(t, u, N, 3, "u", &f, &e);
	/* standard error of a coefficient: sigma sqrt(2 / N) = 2.8e-6 m */
	double se = sigma * sqrt(2.0 / N), err = fabs(f.a0 - a0) / (se / sqrt(2.0));
	for (int h = 0; h < 3; h++)
		err = fmax(err, fmax(fabs(f.a[h] - a[h]), fabs(f.b[h] - b[h])) / se);
	printf("# harmfit: f %.7g Hz (true %.7g, FFT peak %.5g), worst coefficient error %.2f standard errors, "
	       "rms residual %.4g (sigma %.4g) of rms %.4g\n", f.w / (2 * M_PI), w / (2 * M_PI), f.f_peak, err,
	       f.rms_resid, sigma, f.rms_u);
	tlib_check(rc == 0 && fabs(f.w - w) < 1e-4 * w, "harmonic fit: drive frequency refined to 1e-4 from the FFT bin",
		   "got %.8g, want %.8g (%s)", f.w, w, e.msg);
	tlib_check(rc == 0 && err < 4.5, "harmonic fit: a0, a_h, b_h within 4.5 standard errors", "worst %.3g", err);
	tlib_check(rc == 0 && fabs(f.rms_resid - sigma) < 0.05 * sigma, "harmonic fit: rms residual = the noise's sigma",
		   "got %.4g, want %.4g", f.rms_resid, sigma);
	rc = bl_harmfit_fit(t, u, 20, 3, "u", &f, &e);
	tlib_check(rc < 0 && strstr(e.msg, "too short"), "harmonic fit: a record too short is refused", "%s", e.msg);
}

/* Two oscillators and a friction element (k_e): K by hand; arm terms drop. */
static void test_row(void)
{
	bl_model *M = osc_model(2, 1.0, 100.0, 0.1);
	bl_model *R = bl_model_reference(2, 0, 1, &(bl_err){ "" });
	M->nfric = 1;
	M->fric = malloc(sizeof *M->fric);
	M->fric[0] = R->fric[0];
	M->fric[0].ke = 50;
	M->fric[0].Fp = 10;
	bl_err e = { "" };
	bl_system *s = bl_assemble(M, &e);
	int ok = s && s->n == 3 && s->ncontacts == 2 && s->contacts[0].dof_phi < 0 && s->contacts[1].dof_phi < 0;
	ok = ok && fabs(bl_csc_get(s->K, 0, 0) - 150) < 1e-12 && fabs(bl_csc_get(s->K, 1, 1) - 100) < 1e-12 &&
	     fabs(bl_csc_get(s->K, 0, 1) + 50) < 1e-12 && fabs(bl_csc_get(s->K, 2, 2) - 150) < 1e-12 &&
	     fabs(bl_csc_get(s->M, 1, 1) - R->fric[0].me) < 1e-15 && fabs(bl_csc_get(s->B, 2, 2) - 0.1) < 1e-15;
	tlib_check(ok, "row of two oscillators and a friction element: K = k + k_e, -k_e, contacts without phi",
		   "%s", s ? "entries differ" : e.msg);
	tlib_check(s && bl_reduce_check(s, 2, &e) < 0 && strstr(e.msg, "lumped oscillator"),
		   "reduce= on a lumped oscillator refused", "%s", e.msg);
	bl_system_free(s);
	bl_model_free(M);
	bl_model_free(R);
}

static void test_bad_input(void)
{
	bl_err e = { "" };
	bl_model *M = osc_model(1, -1.0, 10, 0);
	tlib_check(bl_model_check(M, &e) < 0 && strstr(e.msg, "mass m = -1 kg: must be > 0"),
		   "bad input: negative oscillator mass", "%s", e.msg);
	M->blades[0].osc_m = 1;
	M->blades[0].ground = 1;
	M->blades[0].ground_N = -2;
	bl_law_coulomb(&M->blades[0].ground_law, 0.3, 1e-4, &e);
	tlib_check(bl_model_check(M, &e) < 0 && strstr(e.msg, "normal load N = -2 N"), "bad input: negative normal load",
		   "%s", e.msg);
	M->blades[0].ground_N = 2;
	M->blades[0].ground_arm = 0.01;
	tlib_check(bl_model_check(M, &e) < 0 && strstr(e.msg, "arm must be 0"), "bad input: an arm on an oscillator",
		   "%s", e.msg);
	bl_model_free(M);
	bl_model *R = bl_model_reference(2, 0, 3, &e);
	bl_base_harmonic(&R->base, 0.01, 1.0);
	tlib_check(bl_model_check(R, &e) < 0 && strstr(e.msg, "beam blade"),
		   "bad input: base excitation on a model without lumped blades", "%s", e.msg);
	bl_model_free(R);
}

int main(void)
{
	test_transmissibility();
	test_free_decay();
	test_den_hartog();
	test_stuck_bristle();
	test_energy();
	test_harmfit();
	test_row();
	test_bad_input();
	return tlib_done();
}
