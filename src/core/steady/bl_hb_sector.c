/* bl_hb_sector.c: harmonic balance of a tuned ring on one sector (bl_hb.h,
 * "cyclic symmetry").
 *
 * The ring's dofs are N sectors of n_s each (blade j with friction element
 * j, in that order), sector j's dof i being j n_s + i. Under the travelling
 * wave of engine order EO, sigma = 2 pi EO / N, harmonic h of sector j is
 *   Z_{j,h} = e^{-i j h sigma} Z_{0,h},
 * i.e. on the real pair (Qc, Qs) with theta = j h sigma the rotation
 *   Qc' = Qc cos theta - Qs sin theta,   Qs' = Qc sin theta + Qs cos theta
 * (R_theta; the mean is unchanged). Sector 0's rows of M q'' + C q' + K q
 * then read, per harmonic, D_h Z_0 with
 *   D_h = sum_k [K_0k - (hW)^2 M_0k + i hW C_0k] e^{-i k h sigma},
 * the diagonal blocks (k = 0) dense in Md, Cd, Kd and the others, the
 * couplings to the neighbours (the springs k_e of element 0 to blade 1 and
 * of element N-1 to blade 0), as a list of entries. The same rotation
 * gives the slip of contact B of element 0 from blade 1's dofs (rot = 1 in
 * hb_contact), and its force on them comes back to blade 0 by R^T: the
 * rows of the Galerkin projection, so the Jacobian R_a^T P R_b keeps the
 * structure of the whole ring's. Everything else (condensation, AFT,
 * Newton, continuation, Hill) is the whole-system code on these pieces. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

int bl_hb_sectors(const bl_hb *hb) { return hb->nsec; }
int bl_hb_sector_order(const bl_hb *hb) { return hb->nsec ? hb->eo : -1; }

void hb_rot(const bl_hb *hb, int shift, double sgn, double *v, int64_t stride)
{
	if (!hb->nsec || shift == 0)
		return;
	for (int h = 1; h <= hb->H; h++) {
		double th = sgn * shift * h * hb->sigma, cs = cos(th), sn = sin(th);
		double *pc = v + hb_cos(h) * stride, *ps = v + hb_sin(h) * stride;
		double c = *pc, s = *ps;
		*pc = c * cs - s * sn;
		*ps = c * sn + s * cs;
	}
}

void hb_rot_block(const bl_hb *hb, const double *P, int sa, int sb, double *out)
{
	int nk = hb->ncomp;
	memcpy(out, P, (size_t)nk * nk * sizeof *out);
	for (int k = 0; k < nk; k++)   /* P R_b: each row times R_b, i.e. R_b^T on it */
		hb_rot(hb, sb, -1, out + k, nk);
	for (int l = 0; l < nk; l++)   /* R_a^T on each column */
		hb_rot(hb, sa, -1, out + (int64_t)l * nk, 1);
}

int hb_contact_rotated(const hb_contact *c)
{
	for (int m = 0; m < c->nw; m++)
		if (c->rot[m])
			return 1;
	return 0;
}

/* the entries of A in sector 0's rows: the diagonal block into D (n x n),
 * the others appended to hb->cpl as mat */
static void blocks_of(bl_hb *hb, const bl_csc *A, char mat, double *D)
{
	int64_t n = hb->n;
	for (int64_t j = 0; A && j < A->n; j++)
		for (int64_t p = A->p[j]; p < A->p[j + 1]; p++) {
			int64_t i = A->i[p];
			if (i >= n || A->x[p] == 0)
				continue;
			int shift = (int)(j / n);
			if (shift == 0)
				D[i + (j % n) * n] += A->x[p];
			else
				hb->cpl[hb->ncpl++] = (hb_cpl){ (int)i, (int)(j % n), shift, mat, A->x[p] };
		}
}

int hb_sector_blocks(bl_hb *hb)
{
	const bl_system *s = hb->sys;
	int64_t n = hb->n, nz = s->M->nzmax + s->B->nzmax + s->K->nzmax + (s->G ? s->G->nzmax : 0);
	hb->Md = calloc((size_t)(n * n), sizeof *hb->Md);
	hb->Cd = calloc((size_t)(n * n), sizeof *hb->Cd);
	hb->Kd = calloc((size_t)(n * n), sizeof *hb->Kd);
	hb->cpl = malloc((size_t)(nz + 1) * sizeof *hb->cpl);
	if (!hb->Md || !hb->Cd || !hb->Kd || !hb->cpl)
		return -1;
	hb->ncpl = 0;
	blocks_of(hb, s->M, 'M', hb->Md);
	blocks_of(hb, s->B, 'C', hb->Cd);
	blocks_of(hb, s->G, 'C', hb->Cd);
	blocks_of(hb, s->K, 'K', hb->Kd);
	return 0;
}

void hb_sector_cond_add(const bl_hb *hb, int h, double complex *D)
{
	double w = h * hb->W;
	for (int k = 0; k < hb->ncpl; k++) {
		const hb_cpl *c = &hb->cpl[k];
		double complex a = c->mat == 'K' ? c->v : c->mat == 'M' ? -w * w * c->v : I * w * c->v;
		D[c->i + (int64_t)c->j * hb->n] += a * cexp(-I * (double)c->shift * h * hb->sigma);
	}
}

int hb_sector_mass_coupled(const bl_hb *hb)
{
	for (int k = 0; k < hb->ncpl; k++)
		if (hb->cpl[k].mat != 'K')
			return 1;
	return 0;
}

/* L0 of Hill's method (m = ncomp n): the stiffness couplings, K e^{-i k h
 * sigma} = A + i B acting on (cos, sin) as [[A, B], [-B, A]] */
void hb_sector_hill_add(const bl_hb *hb, double *L0)
{
	int64_t n = hb->n, m = hb->ncomp * n;
	for (int k = 0; k < hb->ncpl; k++) {
		const hb_cpl *c = &hb->cpl[k];
		if (c->mat != 'K')
			continue;
		L0[c->i + c->j * m] += c->v;
		for (int h = 1; h <= hb->H; h++) {
			double th = c->shift * h * hb->sigma, A = c->v * cos(th), B = -c->v * sin(th);
			int64_t oc = hb_cos(h) * n, os = hb_sin(h) * n;
			L0[(oc + c->i) + (oc + c->j) * m] += A;
			L0[(oc + c->i) + (os + c->j) * m] += B;
			L0[(os + c->i) + (oc + c->j) * m] -= B;
			L0[(os + c->i) + (os + c->j) * m] += A;
		}
	}
}

void hb_sector_fill(const bl_hb *hb, double *Q)
{
	int64_t n = hb->n, nq = hb->nq;
	for (int j = 1; j < hb->nsec; j++)
		for (int64_t i = 0; i < n; i++) {
			double *v = Q + j * n + i;
			for (int k = 0; k < hb->ncomp; k++)
				v[k * nq] = Q[k * nq + i];
			hb_rot(hb, j, 1, v, nq);
		}
}

int hb_sector_contact(const bl_contact *c)
{
	return c->element == 0 || (c->element < 0 && c->blade == 0);
}

/* the sector's contacts' arms, normal forces and laws from s */
static void sector_contacts_update(bl_hb *hb, const bl_system *s)
{
	int idx = 0;
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *c = &s->contacts[k];
		if (!hb_sector_contact(c))
			continue;
		hb_contact *t = &hb->ct[idx++];
		int64_t d[3] = { c->dof_v, c->dof_phi, c->dof_e };
		for (int m = 0, a = 0; m < 3; m++)
			if (d[m] >= 0 && (m != 1 || c->arm != 0)) {
				if (m == 1)
					t->w[a] = c->arm;
				a++;
			}
		t->normal = c->normal;
		t->law = c->law;
	}
}

int hb_sector_set_system(bl_hb *hb, const bl_system *s, bl_err *e)
{
	bl_err why = { "" };
	int eo = bl_hb_sector_check(s, &why);
	if (eo != hb->eo || s->n != hb->nq || s->nblades != hb->nsec || s->ncontacts != hb->sys->ncontacts)
		return bl_fail(e, "harmonic balance on a sector: the new system is not a tuned ring of %d blades at engine "
			       "order %d (%s): use sector=no", hb->nsec, hb->eo, eo < 0 ? why.msg : "another size or order");
	for (int k = 0; k < s->ncontacts; k++)
		if ((s->contacts[k].arm != 0) != (hb->sys->contacts[k].arm != 0) ||
		    s->contacts[k].dof_v != hb->sys->contacts[k].dof_v)
			return bl_fail(e, "harmonic balance on a sector: contact %d of the new system is on other dofs", k + 1);
	double *M = hb->Md, *C = hb->Cd, *K = hb->Kd;
	hb_cpl *cp = hb->cpl;
	const bl_system *old = hb->sys;
	hb->sys = s;
	if (hb_sector_blocks(hb)) {
		free(hb->Md);
		free(hb->Cd);
		free(hb->Kd);
		free(hb->cpl);
		hb->Md = M, hb->Cd = C, hb->Kd = K, hb->cpl = cp, hb->sys = old;
		return bl_fail(e, "harmonic balance: out of memory");
	}
	free(M);
	free(C);
	free(K);
	free(cp);
	sector_contacts_update(hb, s);
	return bl_hb_set_freq(hb, hb->f, e);
}
