/* bench_hb.c: the harmonic balance (bl_hb.h) on the couple at task-1
 * conditions (MODEL.md 7: 263.3 rpm, law (31) d = 2, F0 = 15 N, the phase
 * following the frequency as the magnet makes it): the frequency response
 * curve from 120 to 145 Hz by frc's continuation with the shell's defaults
 * (9 harmonics, 1024 samples; tol 1e-6, no stability), its wall time,
 * points, mean corrector iterations and passes (2: continued from both
 * ends); and one hbm with Hill's stability
 * on the reduced couple (2 modes per blade). Then the 60-blade ring (5
 * elements per blade, the same conditions, sigma = pi fixed: engine order
 * 30) over 120 ... 145 Hz on one sector at the defaults, and on the sector
 * and the whole ring at RING_H harmonics over RING_FROM ... RING_TO Hz (the
 * whole ring at 1 harmonic over 120 ... 145 Hz took 364 s on this machine
 * when shared; at the defaults it has 5 times the factorizations per
 * frequency and a dense Newton of 3420 unknowns: an hour or more). Prints "name: value"
 * lines; wall times are the minimum of BENCH_REPEAT runs (default 3; the
 * whole ring BENCH_RING_REPEAT, default 1). */
#include "bl_model.h"
#include "bl_hb.h"
#include "bl_friction.h"
#include "bl_reduce.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

/* the settings of the whole 60-blade ring's curve (and the sector's beside it) */
#define RING_H 1
#define RING_N 64
#define RING_FROM 131.0
#define RING_TO 134.0

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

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
		*rate = 2 * M_PI * m->pitch / s->omega0;   /* blade j lags by j rate f */
	bl_model_free(m);
	return s;
}

/* ---- the 60-blade ring (5 elements per blade) at the reference
 * conditions, 263.3 rpm, sigma = pi (engine order 30) fixed over the sweep,
 * stability off: the curve on one sector and on the whole ring ---- */

typedef struct { double peak, fpeak; int64_t dof, nq; double *Q; } ring_peak;

/* the largest harmonic-1 amplitude of blade 2's shroud v along the curve */
static int ring_point(void *ctx, bl_hb *hb, const bl_hb_point *p)
{
	ring_peak *r = ctx;
	bl_hb_expand(hb, p->x, r->Q);
	double a = hypot(r->Q[r->nq + r->dof], r->Q[2 * r->nq + r->dof]);
	if (a > r->peak)
		r->peak = a, r->fpeak = p->f;
	return 0;
}

static bl_system *ring60(bl_err *e)
{
	bl_model *m = bl_model_reference(60, 1, 5, e);
	if (!m)
		return NULL;
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 131.65;   /* sigma = pi: engine order 30 */
	m->exc.t_off = INFINITY;
	for (int k = 0; k < m->nfric; k++)
		bl_law_paper(&m->fric[k].law, 0.6, 0.3, 2.0, 1e-3, e);
	bl_system *s = bl_assemble(m, e);
	bl_model_free(m);
	return s;
}

/* one curve from..to Hz (best wall time of rep runs) and its peak */
static int ring_frc(const bl_system *s, int sector, int H, int N, double from, double to, int rep, double *wall,
		    bl_hb_frc_res *res, ring_peak *pk)
{
	bl_err e = { "" };
	int rc = 0;
	*wall = INFINITY;
	pk->nq = s->n;
	pk->dof = s->blades[1].shroud_v;
	pk->Q = malloc((size_t)(s->n * (2 * H + 1)) * sizeof *pk->Q);
	for (int r = 0; pk->Q && r < (rep > 0 ? rep : 1); r++) {
		double t0 = now();
		bl_hb *hb = sector ? bl_hb_sector_new(s, H, N, &e) : bl_hb_new(s, H, N, &e);
		bl_hb_frc_opts o;
		bl_hb_frc_opts_default(&o);
		o.from = from;
		o.to = to;
		o.newton.tol = 1e-6;
		pk->peak = 0;
		rc = hb ? bl_hb_frc(hb, &o, ring_point, pk, res, &e) : -1;
		*wall = fmin(*wall, now() - t0);
		bl_hb_free(hb);
	}
	if (rc)
		printf("# ring60 %s, %d harmonics: %s\n", sector ? "sector" : "full", H, e.msg);
	free(pk->Q);
	return rc;
}

static void bench_ring60(int rep)
{
	bl_err e = { "" };
	bl_system *s = ring60(&e);
	if (!s) {
		printf("# ring60: %s\n", e.msg);
		return;
	}
	int rr = getenv("BENCH_RING_REPEAT") ? atoi(getenv("BENCH_RING_REPEAT")) : 1;
	bl_hb_frc_res res = { 0 };
	ring_peak ps, pf, p1;
	double w;
	ring_frc(s, 1, 9, 1024, 120, 145, rep, &w, &res, &ps);
	printf("hbm_ring60_sector_frc_wall_s: %.3f\nhbm_ring60_sector_frc_points: %d\n", w, res.points);
	printf("hbm_ring60_sector_frc_peak_v2_m: %.6g\nhbm_ring60_sector_frc_peak_hz: %.4f\n", ps.peak, ps.fpeak);
	/* the whole ring at 9 harmonics would take an hour or more (a dense
	 * complex LU of 960 dofs per harmonic at every corrector iteration):
	 * both at RING_H */
	printf("# the whole ring is benched at %d harmonics, %d samples, %g ... %g Hz; the sector too (_h%d lines)\n",
	       RING_H, RING_N, RING_FROM, RING_TO, RING_H);
	printf("hbm_ring60_full_frc_harmonics: %d\n", RING_H);
	ring_frc(s, 1, RING_H, RING_N, RING_FROM, RING_TO, rep, &w, &res, &p1);
	printf("hbm_ring60_sector_frc_h%d_wall_s: %.4f\nhbm_ring60_sector_frc_h%d_points: %d\n", RING_H, w, RING_H,
	       res.points);
	ring_frc(s, 0, RING_H, RING_N, RING_FROM, RING_TO, rr, &w, &res, &pf);
	printf("hbm_ring60_full_frc_wall_s: %.3f\nhbm_ring60_full_frc_points: %d\n", w, res.points);
	printf("hbm_ring60_full_vs_sector_peak_rel_diff: %.3g\n", fabs(pf.peak - p1.peak) / p1.peak);
	bl_system_free(s);
}

int main(void)
{
	bl_err e = { "" };
	double rate = 0;
	bl_system *s = couple(&rate, &e);
	if (!s) {
		fprintf(stderr, "bench_hb: %s\n", e.msg);
		return 1;
	}
	int rep = getenv("BENCH_REPEAT") ? atoi(getenv("BENCH_REPEAT")) : 3;
	double best = INFINITY;
	bl_hb_frc_res res = { 0 };
	int rc = 0;
	for (int r = 0; r < (rep > 0 ? rep : 1); r++) {
		double t0 = now();
		bl_hb *hb = bl_hb_new(s, 9, 1024, &e);   /* the shell's defaults */
		if (!hb) {
			fprintf(stderr, "bench_hb: %s\n", e.msg);
			return 1;
		}
		for (int k = 0; k < s->nforces; k++)
			bl_hb_phase_rule(hb, k, 0.0, s->forces[k].blade * rate);
		bl_hb_frc_opts o;
		bl_hb_frc_opts_default(&o);
		o.from = 120;
		o.to = 145;
		o.newton.tol = 1e-6;
		rc = bl_hb_frc(hb, &o, NULL, NULL, &res, &e);
		best = fmin(best, now() - t0);
		bl_hb_free(hb);
	}
	if (rc)
		printf("# hbm_couple_frc: stopped: %s\n", e.msg);
	printf("hbm_couple_frc_wall_s: %.3f\n", best);
	printf("hbm_couple_frc_points: %d\n", res.points);
	printf("hbm_newton_iters_mean: %.2f\n", res.points ? (double)res.iters / res.points : 0.0);
	printf("hbm_couple_frc_passes: %d\n", res.passes);
	if (res.gap)
		printf("# hbm_couple_frc: no curve between %g and %g Hz: %s\n", res.gap_from, res.gap_to, e.msg);
	bl_reduction *red = bl_reduce(s, 2, &e);
	if (red) {
		const bl_system *rs = bl_reduction_system(red);
		double t0 = now();
		bl_hb *hb = bl_hb_new(rs, 9, 4096, &e);
		bl_hb_opts o;
		bl_hb_opts_default(&o);
		bl_hb_stats st;
		bl_hb_floquet_res fl;
		double *x = hb ? calloc((size_t)bl_hb_size(hb), sizeof *x) : NULL;
		if (x && bl_hb_set_freq(hb, 131.65, &e) == 0 && bl_hb_solve_start(hb, x, &o, &st, &e) == 0 &&
		    bl_hb_floquet(hb, x, 0, &fl, &e) == 0)
			printf("hbm_couple_cb2_hill_wall_s: %.3f\nhbm_couple_cb2_floquet_max: %.6f\n", now() - t0,
			       fl.mult_max);
		free(x);
		bl_hb_free(hb);
		bl_reduction_free(red);
	}
	bench_ring60(rep);
	bl_system_free(s);
	return 0;
}
