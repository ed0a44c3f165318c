/* bl_hb_mono.c: stability of a harmonic-balance solution from the monodromy
 * matrix of one period of time integration.
 *
 * A perturbation of the periodic solution y(t) = [q; q'] of y' = f(t, y)
 * grows as dy(t) = Phi(t) dy(0), Phi' = J(t, y(t)) Phi, Phi(0) = I; after
 * one period T = 1/f the monodromy Phi(T) maps dy(0) to dy(T), and its
 * eigenvalues are the Floquet multipliers (stable: all |mu| <= 1). Phi is
 * integrated here by CVODES forward sensitivities to the initial state
 * (bl_sens_spec with s0 = e_k and no force term, bl_integrate.h), in
 * batches of at most BL_SENS_MAX columns, from the HB state y(0) = (q(0),
 * q'(0)) of x, on a copy of the system whose forces have the HB frequency
 * and the phase rule's phases (bl_hb_phase_rule). BDF at BL_HB_MONO_RTOL,
 * the sensitivities in the error test (an error-free Phi is the point)
 * with the scales pbar_k of the state's displacements for the columns of
 * q(0) and of its velocities for those of q'(0), so Phi dy(0) is as
 * accurate as y for a dy(0) of the state's size. No restarts at the law's
 * kinks: s is continuous across them (the law is), and on the couple they
 * gave the same multipliers to 6 digits, 10 % slower. Loose sensitivities
 * (bl_run_opts.sens_loose) take 5 times fewer steps but are not sound:
 * at rtol 1e-6 they gave 1.144 for a multiplier of 0.965 (reduced couple).
 * Multipliers: eig(Phi) by LAPACK dgeev.
 *
 * The HB state is the truncated Fourier solution, not an exact periodic
 * orbit of the integrator: r->closure = max|y(T) - y(0)| / max|y(0)|
 * (displacements and velocities each against their own scale) says how
 * far the orbit integrated from it comes back. The multipliers are those
 * of the orbit through y(0) over [0, T]; they approach the exact orbit's
 * as the closure goes to 0 (more harmonics).
 *
 * Cost: 2n sensitivities over one period, each carried by the BDF steps
 * of the state (a KLU solve of the sparse Newton system and one of M per
 * column and iteration), so about (2n + 1) times one period of the state
 * alone, and about 3 times as many steps (their error test; measured on
 * the couple, n = 31, 131.65 Hz: 2868 steps for the state, 7692 with Phi);
 * memory O(n^2). Hill's method costs O(((2H+1) n)^3) and
 * O(((2H+1) n)^2) (bl_hb_hill.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "bl_integrate.h"
#include "steady/bl_hb_priv.h"

extern void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda, double *wr,
		   double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
		   const int *lwork, int *info);

/* Largest 2n accepted (the monodromy is a dense 2n x 2n matrix). */
#define BL_HB_MONO_MAX_N2 20000

typedef struct mono_ctx {
	int64_t n2;
	int k0, nb;             /* the batch: columns k0 .. k0 + nb - 1 */
	double T;
	double *Phi;            /* n2 x n2, column-major */
	double *yT;             /* y(T), n2 */
	int got;
} mono_ctx;

/* keeps the state and the sensitivities at t = T (the last output) */
static int mono_take(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	mono_ctx *c = ctx;
	int64_t n = c->n2 / 2;
	if (info->index == 0)
		return 0;
	(void)t;
	memcpy(c->yT, q, (size_t)n * sizeof *c->yT);
	memcpy(c->yT + n, qd, (size_t)n * sizeof *c->yT);
	for (int k = 0; k < c->nb && k < info->nsens; k++)
		memcpy(c->Phi + (c->k0 + k) * c->n2, info->sens[k], (size_t)c->n2 * sizeof *c->Phi);
	c->got = 1;
	return 0;
}

/* s2: a shallow copy of hb's system whose forces F (its own array, caller
 * frees) have the HB frequency and the phase rule's phases */
static int mono_system(const bl_hb *hb, bl_system *s2, bl_force **F)
{
	const bl_system *s = hb->sys;
	*s2 = *s;
	*F = malloc((size_t)(s->nforces + 1) * sizeof **F);
	if (!*F)
		return -1;
	for (int k = 0; k < s->nforces; k++) {
		(*F)[k] = s->forces[k];
		(*F)[k].freq = hb->f;
		(*F)[k].phase = hb->ph0[k] + hb->rate[k] * hb->f;
	}
	s2->forces = *F;
	return 0;
}

/* tolerances scaled by the HB state: BL_HB_MONO_RTOL of its largest
 * displacement and velocity as the absolute ones */
static void mono_opts(const bl_hb *hb, const double *y0, bl_run_opts *o)
{
	int64_t n = hb->n;
	double qs = 0, vs = 0;
	for (int64_t i = 0; i < n; i++) {
		qs = fmax(qs, fabs(y0[i]));
		vs = fmax(vs, fabs(y0[n + i]));
	}
	bl_run_opts_default(o);
	o->rtol = BL_HB_MONO_RTOL;
	o->atol = BL_HB_MONO_RTOL * (qs > 0 ? qs : 1e-6);
	o->atol_v = BL_HB_MONO_RTOL * (vs > 0 ? vs : 1e-3);
	o->t0 = 0;
	o->t1 = 1.0 / hb->f;
	o->events = 0;   /* kink restarts: same multipliers to 6 digits, 10 % slower */
	o->q0 = y0;
	o->qd0 = y0 + n;
	o->interrupt = hb->interrupt;
}

/* the columns k0 .. k0 + nb - 1 of Phi (and y(T)) by one run */
static int mono_batch(const bl_system *s2, const bl_run_opts *base, mono_ctx *c, double *E, long *steps,
		      bl_err *e)
{
	const double *cols[BL_SENS_MAX];
	double pbar[BL_SENS_MAX];
	memset(E, 0, (size_t)(c->nb * c->n2) * sizeof *E);
	for (int k = 0; k < c->nb; k++) {
		E[k * c->n2 + c->k0 + k] = 1;
		cols[k] = E + k * c->n2;
		pbar[k] = (c->k0 + k < c->n2 / 2 ? base->atol : base->atol_v) / base->rtol;
	}
	bl_sens_spec sp = { c->nb, pbar, NULL, NULL, cols };
	bl_run_opts o = *base;
	o.sens = &sp;
	bl_run_result res;
	c->got = 0;
	if (bl_integrate(s2, &o, mono_take, c, &res, e))
		return -1;
	*steps += res.stats.steps;
	if (res.status == BL_RUN_INTERRUPTED)
		return bl_fail(e, "monodromy: interrupted at t = %.6g s of the period %.6g s", res.t_end, c->T);
	if (res.status != BL_RUN_DONE || !c->got)
		return bl_fail(e, "the monodromy's run stopped at t = %.6g s of the period %.6g s", res.t_end, c->T);
	return 0;
}

/* multipliers = eig(Phi) (destroyed) into r */
static int mono_eig(int64_t n2, double *Phi, int want, bl_hb_floquet_res *r)
{
	int N = (int)n2, lw = -1, one = 1, info;
	double q, *wr = malloc((size_t)(2 * n2) * sizeof *wr), *work = NULL;
	if (!wr)
		return -1;
	dgeev_("N", "N", &N, Phi, &N, wr, wr + n2, NULL, &one, NULL, &one, &q, &lw, &info);
	if (info == 0 && (lw = (int)q) > 0 && (work = malloc((size_t)lw * sizeof *work)))
		dgeev_("N", "N", &N, Phi, &N, wr, wr + n2, NULL, &one, NULL, &one, work, &lw, &info);
	int ok = work && info == 0 && (!want || (r->mult = malloc((size_t)n2 * sizeof *r->mult)));
	if (ok) {
		r->nmult = N;
		for (int64_t k = 0; k < n2; k++) {
			double complex mu = wr[k] + I * wr[n2 + k];
			r->mult_max = fmax(r->mult_max, cabs(mu));
			if (want)
				r->mult[k] = mu;
		}
		r->stable = r->mult_max <= 1 + BL_HB_STABLE_TOL;
	}
	free(work);
	free(wr);
	return ok ? 0 : -1;
}

/* max|y(T) - y(0)| / max|y(0)|, displacements and velocities apart */
static double mono_closure(int64_t n, const double *y0, const double *yT)
{
	double c = 0;
	for (int part = 0; part < 2; part++) {
		double d = 0, s = 0;
		for (int64_t i = part * n; i < (part + 1) * n; i++) {
			d = fmax(d, fabs(yT[i] - y0[i]));
			s = fmax(s, fabs(y0[i]));
		}
		c = fmax(c, s > 0 ? d / s : d);
	}
	return c;
}

/* the 2n columns in batches, then the eigenvalues */
static int mono_run(bl_hb *hb, const double *y0, double *Phi, double *E, int want, bl_hb_floquet_res *r,
		    bl_err *e)
{
	bl_system s2;
	bl_force *F;
	bl_run_opts o;
	int64_t n2 = 2 * hb->n;
	double *yT = malloc((size_t)n2 * sizeof *yT);
	if (!yT || mono_system(hb, &s2, &F)) {
		free(yT);
		return bl_fail(e, "monodromy: out of memory");
	}
	mono_opts(hb, y0, &o);
	mono_ctx c = { n2, 0, 0, o.t1, Phi, yT, 0 };
	int rc = 0;
	for (int64_t k0 = 0; rc == 0 && k0 < n2; k0 += BL_SENS_MAX) {
		c.k0 = (int)k0;
		c.nb = (int)(n2 - k0 < BL_SENS_MAX ? n2 - k0 : BL_SENS_MAX);
		rc = mono_batch(&s2, &o, &c, E, &r->steps, e);
	}
	if (rc == 0) {
		r->closure = mono_closure(hb->n, y0, yT);
		if (mono_eig(n2, Phi, want, r))
			rc = bl_fail(e, "monodromy: the eigenvalue solver (dgeev) failed or is out of memory");
	}
	free(F);
	free(yT);
	return rc;
}

void bl_hb_set_interrupt(bl_hb *hb, volatile int *flag) { hb->interrupt = flag; }

int bl_hb_monodromy(bl_hb *hb, const double *x, int want_mult, bl_hb_floquet_res *r, bl_err *e)
{
	memset(r, 0, sizeof *r);
	int64_t n = hb->n, n2 = 2 * n;
	if (n2 > BL_HB_MONO_MAX_N2)
		return bl_fail(e, "monodromy: %lld states need a dense %lld x %lld matrix (at most %d states): "
			       "use reduce=K", (long long)n2, (long long)n2, (long long)n2, BL_HB_MONO_MAX_N2);
	double *Q = malloc((size_t)(hb->ncomp * n) * sizeof *Q), *y0 = malloc((size_t)n2 * sizeof *y0);
	double *Phi = malloc((size_t)(n2 * n2) * sizeof *Phi);
	double *E = malloc((size_t)(BL_SENS_MAX * n2) * sizeof *E);
	int rc;
	if (!Q || !y0 || !Phi || !E)
		rc = bl_fail(e, "monodromy: out of memory (%lld states)", (long long)n2);
	else {
		bl_hb_expand(hb, x, Q);
		bl_hb_state(hb, Q, 0.0, y0, y0 + n);
		rc = mono_run(hb, y0, Phi, E, want_mult, r, e);
	}
	free(Q);
	free(y0);
	free(Phi);
	free(E);
	if (rc && r->mult) {
		free(r->mult);
		r->mult = NULL;
	}
	return rc;
}
