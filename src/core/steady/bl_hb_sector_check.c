/* bl_hb_sector_check.c: when a system is a tuned ring under an engine-order
 * excitation, so that one sector carries its steady state (bl_hb.h).
 *
 * Engine order: N blades, N friction elements (a closed ring), one harmonic
 * force per blade, blade j's phase j sigma (mod 2 pi), and N sigma / 2 pi an
 * integer within BL_HB_EO_TOL (else the wave q_{j+1}(t) = q_j(t - sigma/W)
 * does not close on itself around the ring).
 * Tuned: n = N n_s with sector j = dofs [j n_s, (j+1) n_s) holding blade j
 * and element j at the same places; every entry of M, B, G, K from row
 * j n_s + i to column ((j+k) mod N) n_s + l equal to sector 0's (i, k n_s +
 * l), and each sector's contacts and force those of sector 0 shifted by j
 * n_s, within BL_HB_TUNED_TOL of the largest entry. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

/* the force of each blade, or -1 with e */
static int ring_forces(const bl_system *s, int *fb, bl_err *e)
{
	int N = s->nblades;
	for (int j = 0; j < N; j++)
		fb[j] = -1;
	if (s->nforces != N)
		return bl_fail(e, "%d forces on %d blades: an engine-order excitation has one harmonic force per blade "
			       "(excite harmonic ...)", s->nforces, N);
	for (int k = 0; k < s->nforces; k++) {
		const bl_force *f = &s->forces[k];
		if (f->kind != BL_FORCE_HARMONIC || f->blade < 0 || f->blade >= N || fb[f->blade] >= 0)
			return bl_fail(e, "force %d is not blade %d's only harmonic force: an engine-order excitation has "
				       "one harmonic force per blade", k + 1, f->blade + 1);
		if (f->freq != s->forces[0].freq)
			return bl_fail(e, "force %d: frequency %g Hz, force 1 %g Hz: one frequency is needed", k + 1,
				       f->freq, s->forces[0].freq);
		fb[f->blade] = k;
	}
	return 0;
}

/* x reduced to (-pi, pi] */
static double wrap(double x)
{
	x = fmod(x, 2 * M_PI);
	if (x > M_PI)
		x -= 2 * M_PI;
	else if (x <= -M_PI)
		x += 2 * M_PI;
	return x;
}

int bl_hb_engine_order(const bl_system *s, bl_err *e)
{
	int N = s->nblades;
	if (N < 2 || s->nelements != N)
		return bl_fail(e, "not a ring: %d blades with %d friction elements (a ring of N blades has N)", N,
			       s->nelements);
	int *fb = malloc((size_t)N * sizeof *fb);
	if (!fb)
		return bl_fail(e, "out of memory");
	int rc = ring_forces(s, fb, e);
	double p0 = rc ? 0 : s->forces[fb[0]].phase, sig = rc ? 0 : wrap(s->forces[fb[1]].phase - p0);
	for (int j = 2; rc == 0 && j < N; j++) {
		double d = wrap(s->forces[fb[j]].phase - p0 - j * sig);
		if (fabs(d) > BL_HB_EO_TOL * 2 * M_PI)
			rc = bl_fail(e, "blade %d's force lags blade 1's by %g rad, not %d sigma = %g rad: not a travelling "
				     "wave", j + 1, wrap(s->forces[fb[j]].phase - p0), j, wrap(j * sig));
	}
	free(fb);
	if (rc)
		return -1;
	double eo = N * sig / (2 * M_PI);
	if (eo < 0)
		eo += N;
	long r = lround(eo);
	if (fabs(eo - r) > BL_HB_EO_TOL)
		return bl_fail(e, "the engine order N sigma / 2 pi = %d x %.9g / 2 pi = %.9g is not an integer: the wave "
			       "does not close around the ring", N, sig, eo);
	return (int)(r % N);
}

/* 0 if the dofs are N equal sectors of blade j then element j */
static int sector_layout(const bl_system *s, bl_err *e)
{
	int N = s->nblades;
	int64_t ns = s->n / N;
	if (s->n % N != 0 || s->blades[0].first + 3 * s->blades[0].nnodes > ns || s->element_dof[0] >= ns)
		return bl_fail(e, "the %lld dofs are not %d sectors of one blade and one friction element "
			       "(extension dofs?)", (long long)s->n, N);
	for (int j = 1; j < N; j++)
		if (s->blades[j].first != s->blades[0].first + j * ns ||
		    s->element_dof[j] != s->element_dof[0] + j * ns || s->blades[j].nnodes != s->blades[0].nnodes)
			return bl_fail(e, "blade %d's dofs are not blade 1's shifted by %d sectors: not a tuned ring",
				       j + 1, j);
	return 0;
}

static double max_abs(const bl_csc *A)
{
	double m = 0;
	for (int64_t p = 0; A && p < A->p[A->n]; p++)
		m = fmax(m, fabs(A->x[p]));
	return m;
}

/* entry (r, c) = v of A against sector 0's (r mod ns, c shifted back) */
static int entry_ok(const bl_csc *A, int64_t ns, int N, int64_t r, int64_t c, double v, double tol)
{
	int64_t jr = r / ns, jc = c / ns;
	int k = (int)(((jc - jr) % N + N) % N);
	return fabs(v - bl_csc_get(A, r % ns, k * ns + c % ns)) <= tol;
}

/* every entry equals sector 0's, and every entry of sector 0 is in every
 * sector; the first bad sector (1-based) or 0 */
static int matrix_tuned(const bl_csc *A, int64_t ns, int N)
{
	double tol = BL_HB_TUNED_TOL * max_abs(A);
	for (int64_t c = 0; A && c < A->n; c++)
		for (int64_t p = A->p[c]; p < A->p[c + 1]; p++) {
			int64_t r = A->i[p];
			if (!entry_ok(A, ns, N, r, c, A->x[p], tol))
				return (int)(r / ns) + 1;
			for (int j = 1; r < ns && j < N; j++) {
				int64_t rj = r + j * ns, cj = (c + j * ns) % (N * ns);
				if (fabs(bl_csc_get(A, rj, cj) - A->x[p]) > tol)
					return j + 1;
			}
		}
	return 0;
}

static int law_same(const bl_law *a, const bl_law *b)
{
	if (a == b)
		return 1;
	if (strcmp(a->name, b->name) != 0 || a->mu != b->mu || a->nkinks != b->nkinks)
		return 0;
	for (int k = 0; k < 8; k++)
		if (fabs(a->p[k] - b->p[k]) > BL_HB_TUNED_TOL * fmax(fabs(a->p[k]), fabs(b->p[k])))
			return 0;
	return 1;
}

/* contact c, of sector j, is contact c0 of sector 0 shifted by j */
static int contact_same(const bl_system *s, const bl_contact *c, const bl_contact *c0, int j)
{
	int64_t sh = j * (s->n / s->nblades);
	int64_t d[3] = { c0->dof_v, c0->dof_phi, c0->dof_e }, dc[3] = { c->dof_v, c->dof_phi, c->dof_e };
	for (int m = 0; m < 3; m++)
		if ((d[m] < 0) != (dc[m] < 0) || (d[m] >= 0 && (d[m] + sh) % s->n != dc[m]))
			return 0;
	double tn = BL_HB_TUNED_TOL * fmax(fabs(c0->normal), 1e-300);
	return c->side == c0->side && c->arm == c0->arm && fabs(c->normal - c0->normal) <= tn &&
	       law_same(c->law, c0->law);
}

static int contact_sector(const bl_contact *c) { return c->element >= 0 ? c->element : c->blade; }

/* every contact is a shifted contact of sector 0, and there are N of each */
static int contacts_tuned(const bl_system *s, bl_err *e)
{
	int n0 = 0;
	for (int k = 0; k < s->ncontacts; k++)
		n0 += contact_sector(&s->contacts[k]) == 0;
	if (n0 * s->nblades != s->ncontacts)
		return bl_fail(e, "the ring is mistuned: %d contacts, not %d per blade", s->ncontacts, n0);
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *c = &s->contacts[k];
		int j = contact_sector(c), found = 0;
		for (int q = 0; q < s->ncontacts && !found; q++)
			found = contact_sector(&s->contacts[q]) == 0 && contact_same(s, c, &s->contacts[q], j);
		if (!found)
			return bl_fail(e, "the ring is mistuned: contact %c of sector %d (normal force %g N) differs from "
				       "sector 1's", c->side, j + 1, c->normal);
	}
	return 0;
}

/* the forces: the same amplitude on the same dof of every sector */
static int forces_tuned(const bl_system *s, bl_err *e)
{
	int64_t ns = s->n / s->nblades;
	const bl_force *f0 = NULL;
	for (int k = 0; k < s->nforces; k++)
		if (s->forces[k].blade == 0)
			f0 = &s->forces[k];
	for (int k = 0; f0 && k < s->nforces; k++) {
		const bl_force *f = &s->forces[k];
		if (f->dof != f0->dof + f->blade * ns || fabs(f->F0 - f0->F0) > BL_HB_TUNED_TOL * fabs(f0->F0))
			return bl_fail(e, "the ring is mistuned: blade %d's force (%g N on dof %lld) is not blade 1's "
				       "(%g N) shifted", f->blade + 1, f->F0, (long long)f->dof, f0->F0);
	}
	return 0;
}

int bl_hb_sector_check(const bl_system *s, bl_err *e)
{
	int eo = bl_hb_engine_order(s, e);
	if (eo < 0 || sector_layout(s, e))
		return -1;
	int64_t ns = s->n / s->nblades;
	const bl_csc *A[4] = { s->M, s->B, s->G, s->K };
	const char *nm[4] = { "mass", "damping", "gyroscopic", "stiffness" };
	for (int m = 0; m < 4; m++) {
		int j = matrix_tuned(A[m], ns, s->nblades);
		if (j)
			return bl_fail(e, "the ring is mistuned: the %s matrix of blade %d differs from blade 1's", nm[m], j);
	}
	if (contacts_tuned(s, e) || forces_tuned(s, e))
		return -1;
	return eo;
}

bl_hb *bl_hb_sector_new(const bl_system *s, int H, int N, bl_err *e)
{
	int eo = bl_hb_sector_check(s, e);
	return eo < 0 ? NULL : hb_new_problem(s, H, N, eo, e);
}
