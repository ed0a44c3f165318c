/* test_bl_hb_sector.c: harmonic balance of a tuned ring on one sector
 * (bl_hb_sector_new) against the whole ring (bl_hb_new) at the reference
 * conditions (263.3 rpm, law (31) d = 2, F0 = 15 N at 131.65 Hz: sigma =
 * pi, engine order N / 2): every blade's coefficients at several
 * frequencies, for N = 4 and N = 6; the sector's Jacobian against central
 * differences of its residual; its frequency response curve against the
 * whole ring's; its Floquet multipliers among the whole ring's; and the
 * refusals (a row, a mistuned ring, a non-integer engine order). */
#include "tlib.h"
#include "bl_model.h"
#include "bl_hb.h"
#include "bl_friction.h"
#include "steady/bl_hb_priv.h"   /* hb_sector_set_system, what bl_hb_set_system calls on a sector */
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define TH 5      /* harmonics of the comparisons */
#define TN 256    /* samples */

/* the reference ring (or row) at task-1 conditions; dm: mass added to
 * blade 2's shroud; phase >= 0: the inter-blade phase given; me > 0: every
 * element's mass */
static bl_system *ring_me(int N, int is_ring, double dm, double phase, double me)
{
	bl_err e = { "" };
	bl_model *m = bl_model_reference(N, is_ring, 5, &e);
	if (!m)
		return NULL;
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 131.65;
	m->exc.t_off = INFINITY;
	if (phase >= 0) {
		m->exc.phase_given = 1;
		m->exc.phase = phase;
	}
	m->blades[1].dm = dm;
	for (int k = 0; k < m->nfric; k++) {
		if (me > 0)
			m->fric[k].me = me;
		bl_law_paper(&m->fric[k].law, 0.6, 0.3, 2.0, 1e-3, &e);
	}
	bl_system *s = bl_assemble(m, &e);
	if (!s)
		fprintf(stderr, "ring: %s\n", e.msg);
	bl_model_free(m);
	return s;
}

static bl_system *ring(int N, int is_ring, double dm, double phase)
{
	return ring_me(N, is_ring, dm, phase, 0);
}

/* the steady state at f from the linear start into Q (n (2H+1)); 0 ok */
static int solve_at(bl_hb *hb, double f, double *Q, int *iters)
{
	bl_err e = { "" };
	bl_hb_opts o;
	bl_hb_opts_default(&o);
	o.tol = 1e-11;
	o.max_iter = 60;
	bl_hb_stats st;
	double *x = calloc((size_t)bl_hb_size(hb), sizeof *x);
	int rc = x && bl_hb_set_freq(hb, f, &e) == 0 && bl_hb_solve_start(hb, x, &o, &st, &e) == 0 ? 0 : -1;
	if (rc)
		fprintf(stderr, "solve_at %g Hz: %s\n", f, e.msg);
	else
		bl_hb_expand(hb, x, Q);
	*iters = st.iters;
	free(x);
	return rc;
}

/* phase < 0: the magnet's sigma = pi, engine order N / 2; else the phase
 * given, engine order eo. ns samples: the blades' time shift T eo / N must
 * be a whole number of samples for the whole ring's AFT to be as
 * shift-invariant as the sector's (N = 6, eo = 1 at 256 samples: 1e-5) */
static void test_vs_whole(int N, double phase, int eo_want, int ns, const double *fs, int nf)
{
	bl_system *s = ring(N, 1, 0, phase);
	bl_err e = { "" };
	int eo = s ? bl_hb_sector_check(s, &e) : -1;
	char nm[160];
	snprintf(nm, sizeof nm, "sector N = %d: a tuned ring at engine order %d", N, eo_want);
	tlib_check(eo == eo_want, nm, "engine order %d (%s)", eo, e.msg);
	bl_hb *hs = s ? bl_hb_sector_new(s, TH, ns, &e) : NULL, *hw = s ? bl_hb_new(s, TH, ns, &e) : NULL;
	snprintf(nm, sizeof nm, "sector N = %d: %d unknowns on the sector, %d on the ring", N,
		 hs ? (int)bl_hb_size(hs) : -1, hw ? (int)bl_hb_size(hw) : -1);
	tlib_check(hs && hw && bl_hb_sectors(hs) == N && bl_hb_size(hw) == N * bl_hb_size(hs), nm, "%s", e.msg);
	int64_t nq = s ? s->n * (2 * TH + 1) : 1;
	double *Qs = calloc((size_t)nq, sizeof *Qs), *Qw = calloc((size_t)nq, sizeof *Qw);
	for (int k = 0; hs && hw && k < nf; k++) {
		int is, iw;
		int ok = solve_at(hs, fs[k], Qs, &is) == 0 && solve_at(hw, fs[k], Qw, &iw) == 0;
		double d = ok ? tlib_relmax(Qs, Qw, (long)nq) : INFINITY, qm = 0;
		for (int64_t i = 0; i < nq; i++)
			qm = fmax(qm, fabs(Qw[i]));
		double dmax = 0;
		for (int64_t i = 0; i < nq; i++)
			dmax = fmax(dmax, fabs(Qs[i] - Qw[i]));
		snprintf(nm, sizeof nm, "sector N = %d, engine order %d at %g Hz: every blade's coefficients = the whole ring's", N,
			 eo_want, fs[k]);
		tlib_check(ok && dmax <= 1e-8 * qm, nm, "max |dQ| %.3g of max |Q| %.3g (%.3g; %d and %d iterations)",
			   dmax, qm, d, is, iw);
	}
	free(Qs);
	free(Qw);
	bl_hb_free(hs);
	bl_hb_free(hw);
	bl_system_free(s);
}

/* dR/dx against central differences at a point away from the solution, at
 * engine order 1 of 6 blades (rotations by h pi / 3, not signs) */
static void test_jacobian(void)
{
	bl_system *s = ring(6, 1, 0, M_PI / 3);
	bl_err e = { "" };
	bl_hb *hb = s ? bl_hb_sector_new(s, 3, 128, &e) : NULL;
	int64_t m = hb ? bl_hb_size(hb) : 1;
	double *x = calloc((size_t)m, sizeof *x), *r1 = malloc((size_t)m * sizeof *r1), *r2 = malloc((size_t)m * sizeof *r2);
	double *J = malloc((size_t)(m * m) * sizeof *J), worst = 0, jmax = 0;
	if (hb && bl_hb_set_freq(hb, 131.0, &e) == 0) {
		bl_hb_linear(hb, x);
		for (int64_t k = 0; k < m; k++)
			x[k] *= 0.3 + 0.05 * ((k * 7) % 5);   /* a generic point: slipping, not at the solution */
		bl_hb_residual(hb, x, r1, J);
		for (int64_t k = 0; k < m * m; k++)
			jmax = fmax(jmax, fabs(J[k]));
		for (int64_t j = 0; j < m; j++) {
			double h = 1e-7 * fmax(fabs(x[j]), 1e-9), xj = x[j];
			x[j] = xj + h;
			bl_hb_residual(hb, x, r1, NULL);
			x[j] = xj - h;
			bl_hb_residual(hb, x, r2, NULL);
			x[j] = xj;
			for (int64_t i = 0; i < m; i++)
				worst = fmax(worst, fabs((r1[i] - r2[i]) / (2 * h) - J[i + j * m]));
		}
	}
	tlib_check(hb && worst <= 1e-5 * jmax, "sector Jacobian = central differences of the residual",
		   "max |diff| %.3g of max |J| %.3g (%s)", worst, jmax, e.msg);
	free(x);
	free(r1);
	free(r2);
	free(J);
	bl_hb_free(hb);
	bl_system_free(s);
}

typedef struct { int n, m; double f[2048], a[2048], *x; } curve;

/* the amplitude of harmonic 1 of blade 2's shroud v (dof 28) at each point,
 * and (if c->x) the condensed solution */
static double amp_v2(bl_hb *hb, const double *x)
{
	static double Q[64 * 16 * 8];
	bl_hb_expand(hb, x, Q);
	int64_t n = 4 * 16, dof = 16 + 12;   /* blade 2: dofs 16 ... 30, its shroud v the 5th node's v */
	return hypot(Q[1 * n + dof], Q[2 * n + dof]);
}

static int on_point(void *ctx, bl_hb *hb, const bl_hb_point *p)
{
	curve *c = ctx;
	if (c->n < 2048) {
		c->f[c->n] = p->f;
		c->a[c->n] = amp_v2(hb, p->x);
		if (c->x)
			memcpy(c->x + (int64_t)c->n * c->m, p->x, (size_t)c->m * sizeof *c->x);
		c->n++;
	}
	return 0;
}

static int run_frc(bl_hb *hb, curve *c, bl_err *e)
{
	bl_hb_frc_opts o;
	bl_hb_frc_opts_default(&o);
	o.from = 126;
	o.to = 138;
	o.newton.tol = 1e-9;
	bl_hb_frc_res res;
	c->n = 0;
	c->m = (int)bl_hb_size(hb);
	return bl_hb_frc(hb, &o, on_point, c, &res, e);
}

/* the sector at f by Newton from the chord of the sector curve whose
 * amplitude there is nearest want (for a point of the whole ring's curve
 * that the sector's, rounded differently, does not have); its relative
 * difference from want */
static double sector_at(bl_hb *hs, const curve *cs, double f, double want)
{
	double best = INFINITY;
	int jb = -1;
	for (int j = 0; j + 1 < cs->n; j++)
		if ((cs->f[j] - f) * (cs->f[j + 1] - f) <= 0 && cs->f[j] != cs->f[j + 1]) {
			double t = (f - cs->f[j]) / (cs->f[j + 1] - cs->f[j]), a = cs->a[j] + t * (cs->a[j + 1] - cs->a[j]);
			if (fabs(a - want) < best)
				best = fabs(a - want), jb = j;
		}
	if (jb < 0)
		return INFINITY;
	double t = (f - cs->f[jb]) / (cs->f[jb + 1] - cs->f[jb]), x[64];
	for (int k = 0; k < cs->m; k++)
		x[k] = cs->x[jb * cs->m + k] + t * (cs->x[(jb + 1) * cs->m + k] - cs->x[jb * cs->m + k]);
	bl_err e = { "" };
	bl_hb_opts o;
	bl_hb_opts_default(&o);
	o.tol = 1e-9;
	bl_hb_stats st;
	if (bl_hb_set_freq(hs, f, &e) || bl_hb_solve(hs, x, &o, &st, &e))
		return INFINITY;
	return fabs(amp_v2(hs, x) - want) / want;
}

static void test_frc(void)
{
	bl_system *s = ring(4, 1, 0, -1);
	bl_err e = { "" };
	bl_hb *hs = s ? bl_hb_sector_new(s, 3, 128, &e) : NULL, *hw = s ? bl_hb_new(s, 3, 128, &e) : NULL;
	static curve cs, cw;
	cs.x = malloc(2048 * 64 * sizeof *cs.x);
	int ok = cs.x && hs && hw && s->blades[1].first == 16 && s->blades[1].shroud_v == 28 && bl_hb_size(hs) <= 64 &&
		 run_frc(hs, &cs, &e) == 0 && run_frc(hw, &cw, &e) == 0;
	tlib_check(ok && cs.n >= 20, "sector frc: 126 ... 138 Hz in 20 points or more", "%d points (%s)", cs.n, e.msg);
	double worst = 0;
	for (int k = 0; ok && k < cw.n; k++)
		if (k < cs.n && fabs(cs.f[k] - cw.f[k]) <= 1e-9 * cw.f[k])   /* the same point */
			worst = fmax(worst, fabs(cs.a[k] - cw.a[k]) / cw.a[k]);
		else
			worst = fmax(worst, sector_at(hs, &cs, cw.f[k], cw.a[k]));
	tlib_check(ok && worst < 1e-6, "sector frc = whole-ring frc at each of its frequencies",
		   "worst relative difference of |v2| %.3g over %d whole-ring points (sector %d points)", worst, cw.n,
		   cs.n);
	free(cs.x);
	bl_hb_free(hs);
	bl_hb_free(hw);
	bl_system_free(s);
}

/* every multiplier of the sector is one of the whole ring's, at engine
 * order 1 of 6 blades (66 samples: a whole number per blade's shift) */
static void test_floquet(void)
{
	bl_system *s = ring(6, 1, 0, M_PI / 3);
	bl_err e = { "" };
	bl_hb *hs = s ? bl_hb_sector_new(s, 2, 66, &e) : NULL, *hw = s ? bl_hb_new(s, 2, 66, &e) : NULL;
	double *Q = s ? calloc((size_t)(s->n * 5), sizeof *Q) : NULL, worst = 0;
	bl_hb_floquet_res rs = { 0 }, rw = { 0 };
	int ok = 0;
	if (hs && hw && Q && bl_hb_set_freq(hs, 131.0, &e) == 0 && bl_hb_set_freq(hw, 131.0, &e) == 0) {
		int64_t ms = bl_hb_size(hs), mw = bl_hb_size(hw);
		double *xs = calloc((size_t)ms, sizeof *xs), *xw = calloc((size_t)mw, sizeof *xw);
		bl_hb_opts o;
		bl_hb_opts_default(&o);
		bl_hb_stats st;
		ok = xs && xw && bl_hb_solve_start(hs, xs, &o, &st, &e) == 0 && bl_hb_solve_start(hw, xw, &o, &st, &e) == 0 &&
		     bl_hb_floquet(hs, xs, 1, &rs, &e) == 0 && bl_hb_floquet(hw, xw, 1, &rw, &e) == 0;
		for (int i = 0; ok && i < rs.nmult; i++) {
			double best = INFINITY;
			for (int j = 0; j < rw.nmult; j++)
				best = fmin(best, cabs(rs.mult[i] - rw.mult[j]));
			worst = fmax(worst, best);
		}
		free(xs);
		free(xw);
	}
	tlib_check(ok && rs.nmult == 2 * 16 && worst < 1e-6, "sector Floquet multipliers are among the whole ring's",
		   "%d multipliers, worst distance %.3g, sector max %.6g, ring max %.6g (%s)", rs.nmult, worst, rs.mult_max,
		   rw.mult_max, e.msg);
	free(rs.mult);
	free(rw.mult);
	free(Q);
	bl_hb_free(hs);
	bl_hb_free(hw);
	bl_system_free(s);
}


/* another tuned ring swapped in (for a continuation in a model parameter:
 * every element's mass 0.02 kg, so its normal forces and M change) gives
 * the solution of a sector built on it; a mistuned one is refused */
static void test_set_system(void)
{
	bl_system *s1 = ring(4, 1, 0, -1), *s2 = ring_me(4, 1, 0, -1, 0.02), *s3 = ring(4, 1, 0.01, -1);
	bl_err e = { "" };
	bl_hb *ha = s1 ? bl_hb_sector_new(s1, 3, 128, &e) : NULL, *hb = s2 ? bl_hb_sector_new(s2, 3, 128, &e) : NULL;
	int64_t nq = s1 ? s1->n * 7 : 1;
	double *Qa = calloc((size_t)nq, sizeof *Qa), *Qb = calloc((size_t)nq, sizeof *Qb), dmax = 0, qm = 0;
	int ia, ib, ok = ha && hb && hb_sector_set_system(ha, s2, &e) == 0 && solve_at(ha, 131.0, Qa, &ia) == 0 &&
			 solve_at(hb, 131.0, Qb, &ib) == 0;
	for (int64_t i = 0; ok && i < nq; i++) {
		dmax = fmax(dmax, fabs(Qa[i] - Qb[i]));
		qm = fmax(qm, fabs(Qb[i]));
	}
	tlib_check(ok && dmax <= 1e-10 * qm, "sector: a tuned ring swapped in = a sector built on it",
		   "max |dQ| %.3g of %.3g (%s)", dmax, qm, e.msg);
	e.msg[0] = 0;
	int rc = ha && s3 ? hb_sector_set_system(ha, s3, &e) : 0;
	tlib_check(rc == -1 && strstr(e.msg, "use sector=no") && strstr(e.msg, "mistuned"),
		   "sector: a mistuned ring swapped in is refused", "rc %d, \"%s\"", rc, e.msg);
	free(Qa);
	free(Qb);
	bl_hb_free(ha);
	bl_hb_free(hb);
	bl_system_free(s1);
	bl_system_free(s2);
	bl_system_free(s3);
}
static void refused(bl_system *s, const char *what, const char *want)
{
	bl_err e = { "" };
	bl_hb *hb = s ? bl_hb_sector_new(s, 3, 64, &e) : NULL;
	char nm[160];
	snprintf(nm, sizeof nm, "sector refused on %s: \"%s\"", what, want);
	tlib_check(s && !hb && strstr(e.msg, want) != NULL, nm, "got \"%s\"", e.msg);
	bl_hb_free(hb);
	bl_system_free(s);
}

int main(void)
{
	const double f4[] = { 125.0, 128.0, 131.65, 133.0 }, f6[] = { 131.65 };
	test_vs_whole(4, -1, 2, TN, f4, 4);
	test_vs_whole(6, -1, 3, TN, f6, 1);
	test_vs_whole(6, M_PI / 3, 1, 258, f6, 1);   /* sigma = pi / 3: the rotations are not signs */
	test_jacobian();
	test_frc();
	test_floquet();
	test_set_system();
	refused(ring(4, 0, 0, -1), "a row", "not a ring");
	refused(ring(4, 1, 0.01, -1), "a mistuned ring", "mistuned");
	refused(ring(4, 1, 0, 1.0), "a non-integer engine order", "is not an integer");
	return tlib_done();
}
