/* bl_hb.c: the harmonic-balance problem (bl_hb.h): setup, the condensed
 * residual and its Jacobian, and the whole periodic state from the
 * condensed solution. The condensation at a frequency is in bl_hb_cond.c,
 * the friction coefficients (AFT) in bl_hb_aft.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

static double hb_bytes(double n, double ncont, int H, int N)
{
	double nc = 3.0 * ncont, nk = 2.0 * H + 1;
	if (nc > n)
		nc = n;
	return 8 * (3 * n * n) + 16 * (n * n + n * (nc + 1)) + 16 * (H + 1.0) * (nc * nc + n * nc + n) +
	       8 * 2 * (nk * nc) * (nk * nc) + 8 * 4.0 * N;
}

double bl_hb_bytes(const bl_system *s, int H, int N)
{
	return hb_bytes((double)s->n, s->ncontacts, H, N);
}

/* the excitation and the contacts HB can take; nsec > 0: the size of one
 * sector of nsec */
static int hb_check(const bl_system *s, int H, int N, int nsec, bl_err *e)
{
	if (H < 1 || H > BL_HB_MAX_H)
		return bl_fail(e, "harmonics %d: must be 1 ... %d", H, BL_HB_MAX_H);
	if (N < 2 * H + 1 || N > BL_HB_MAX_SAMPLES)
		return bl_fail(e, "samples %d: must be at least 2H+1 = %d (fewer alias the harmonics) and at most %d",
			       N, 2 * H + 1, BL_HB_MAX_SAMPLES);
	if (s->nforces < 1)
		return bl_fail(e, "no excitation: harmonic balance needs a harmonic force (excite harmonic ...)");
	for (int k = 0; k < s->nforces; k++) {
		const bl_force *f = &s->forces[k];
		if (f->kind != BL_FORCE_HARMONIC)
			return bl_fail(e, "force %d is %s: harmonic balance takes harmonic forces only (for now)", k + 1,
				       f->kind == BL_FORCE_PULSES ? "a pulse train" : "a table");
		if (isfinite(f->t_off))
			return bl_fail(e, "force %d is switched off at t = %g s: a steady state needs a force that stays on",
				       k + 1, f->t_off);
		if (!(f->freq > 0) || f->freq != s->forces[0].freq)
			return bl_fail(e, "force %d: frequency %g Hz: every force must have the same frequency > 0", k + 1,
				       f->freq);
	}
	for (int k = 0; k < s->ncontacts; k++)
		if (s->contacts[k].kt > 0)
			return bl_fail(e, "contact %d has contact stiffness (kt = %g N/m): not supported by harmonic "
				       "balance yet", k + 1, s->contacts[k].kt);
	int64_t n = nsec > 0 ? s->n / nsec : s->n;
	double by = hb_bytes((double)n, nsec > 0 ? (double)s->ncontacts / nsec : s->ncontacts, H, N);
	if (by > BL_HB_MAX_BYTES)
		return bl_fail(e, "%lld dofs with %d harmonics need about %.3g GB (the limit is %.3g GB): use fewer "
			       "harmonics or reduce=K", (long long)n, H, by / 1e9, BL_HB_MAX_BYTES / 1e9);
	return 0;
}

/* index of dof in the contact set, added if new */
static int cdof_index(bl_hb *hb, int64_t dof)
{
	for (int i = 0; i < hb->nc; i++)
		if (hb->cdof[i] == dof)
			return i;
	hb->cdof[hb->nc] = dof;
	return hb->nc++;
}

/* dof of the system -> the problem's dof and its sector shift (a sector:
 * dof mod n, dof / n) */
static int64_t dof_map(const bl_hb *hb, int64_t dof, int *shift)
{
	*shift = hb->nsec ? (int)(dof / hb->n) : 0;
	return hb->nsec ? dof % hb->n : dof;
}

/* the contacts of the problem: all, or on a sector those of element 0 and
 * blade 0's drag */
static int hb_in_problem(const bl_hb *hb, const bl_contact *c)
{
	return !hb->nsec || hb_sector_contact(c);
}

static int hb_contacts(bl_hb *hb)
{
	const bl_system *s = hb->sys;
	hb->ct = calloc((size_t)s->ncontacts + 1, sizeof *hb->ct);
	hb->cdof = malloc((3 * (size_t)s->ncontacts + 1) * sizeof *hb->cdof);
	if (!hb->ct || !hb->cdof)
		return -1;
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *c = &s->contacts[k];
		if (!hb_in_problem(hb, c))
			continue;
		hb_contact *t = &hb->ct[hb->ncont++];
		int64_t d[3] = { c->dof_v, c->dof_phi, c->dof_e };
		double w[3] = { 1.0, c->arm, -1.0 };
		for (int m = 0; m < 3; m++)
			if (d[m] >= 0 && (m != 1 || c->arm != 0)) {
				int64_t loc = dof_map(hb, d[m], &t->rot[t->nw]);
				t->ci[t->nw] = cdof_index(hb, loc);
				t->w[t->nw++] = w[m];
			}
		t->normal = c->normal;
		t->law = c->law;
	}
	return 0;
}

/* dense M, C = B + G, K of the whole system */
static int hb_dense(bl_hb *hb)
{
	const bl_system *s = hb->sys;
	int64_t n = s->n;
	hb->Md = bl_csc_to_dense(s->M);
	hb->Kd = bl_csc_to_dense(s->K);
	hb->Cd = bl_csc_to_dense(s->B);
	if (!hb->Md || !hb->Kd || !hb->Cd)
		return -1;
	if (s->G)
		for (int64_t j = 0; j < s->G->n; j++)
			for (int64_t p = s->G->p[j]; p < s->G->p[j + 1]; p++)
				hb->Cd[s->G->i[p] + j * n] += s->G->x[p];
	return 0;
}

static int hb_alloc(bl_hb *hb)
{
	const bl_system *s = hb->sys;
	int64_t n = hb->n, nc = hb->nc, H1 = hb->H + 1;
	if (hb->nsec ? hb_sector_blocks(hb) : hb_dense(hb))
		return -1;
	hb->Dcz = malloc((size_t)(H1 * nc * nc + 1) * sizeof *hb->Dcz);
	hb->X = malloc((size_t)(H1 * n * nc + 1) * sizeof *hb->X);
	hb->Zl = malloc((size_t)(H1 * n) * sizeof *hb->Zl);
	hb->Feq = malloc((size_t)(hb->ncomp * nc + 1) * sizeof *hb->Feq);
	hb->ph0 = malloc((size_t)s->nforces * sizeof *hb->ph0);
	hb->rate = calloc((size_t)s->nforces, sizeof *hb->rate);
	if (!hb->Dcz || !hb->X || !hb->Zl || !hb->Feq || !hb->ph0 || !hb->rate)
		return -1;
	for (int k = 0; k < s->nforces; k++)
		hb->ph0[k] = s->forces[k].phase;
	return hb_aft_init(hb);
}

bl_hb *hb_new_problem(const bl_system *s, int H, int N, int eo, bl_err *e)
{
	int nsec = eo >= 0 ? s->nblades : 0;
	if (hb_check(s, H, N, nsec, e))
		return NULL;
	bl_hb *hb = calloc(1, sizeof *hb);
	if (!hb) {
		bl_fail(e, "harmonic balance: out of memory");
		return NULL;
	}
	hb->sys = s;
	hb->H = H;
	hb->N = N;
	hb->ncomp = 2 * H + 1;
	hb->nq = s->n;
	hb->nsec = nsec;
	hb->eo = nsec ? eo : -1;
	hb->sigma = nsec ? 2 * M_PI * eo / nsec : 0;
	hb->n = nsec ? s->n / nsec : s->n;
	hb->lam = 1;
	if (hb_contacts(hb) || hb_alloc(hb)) {
		bl_hb_free(hb);
		bl_fail(e, "harmonic balance: out of memory");
		return NULL;
	}
	if (bl_hb_set_freq(hb, s->forces[0].freq, e)) {
		bl_hb_free(hb);
		return NULL;
	}
	return hb;
}

bl_hb *bl_hb_new(const bl_system *s, int H, int N, bl_err *e)
{
	return hb_new_problem(s, H, N, -1, e);
}

void bl_hb_free(bl_hb *hb)
{
	if (!hb)
		return;
	hb_aft_free(hb);
	free(hb->ct);
	free(hb->cdof);
	free(hb->cpl);
	free(hb->Md);
	free(hb->Kd);
	free(hb->Cd);
	free(hb->Dcz);
	free(hb->X);
	free(hb->Zl);
	free(hb->Feq);
	free(hb->ph0);
	free(hb->rate);
	free(hb);
}

int bl_hb_harmonics(const bl_hb *hb) { return hb->H; }
int bl_hb_samples(const bl_hb *hb) { return hb->N; }
int64_t bl_hb_size(const bl_hb *hb) { return (int64_t)hb->ncomp * hb->nc; }
int bl_hb_ncdof(const bl_hb *hb) { return hb->nc; }
int64_t bl_hb_contact_dof(const bl_hb *hb, int i) { return hb->cdof[i]; }
double bl_hb_freq(const bl_hb *hb) { return hb->f; }
double bl_hb_force_norm(const bl_hb *hb) { return hb->fnorm > 0 ? hb->fnorm : 1.0; }

void bl_hb_phase_rule(bl_hb *hb, int k, double ph0, double rate)
{
	if (k >= 0 && k < hb->sys->nforces) {
		hb->ph0[k] = ph0;
		hb->rate[k] = rate;
	}
}

void bl_hb_linear(const bl_hb *hb, double *x)
{
	int nc = hb->nc;
	for (int h = 0; h <= hb->H; h++)
		for (int i = 0; i < nc; i++) {
			double complex z = hb->Zl[(int64_t)h * hb->n + hb->cdof[i]];
			if (h == 0)
				x[i] = creal(z);
			else {
				x[hb_cos(h) * nc + i] = creal(z);
				x[hb_sin(h) * nc + i] = -cimag(z);
			}
		}
}
