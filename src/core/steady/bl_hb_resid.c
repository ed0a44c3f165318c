/* bl_hb_resid.c: the condensed residual R(x) = Dc x - F_eq + sum_X w_X (x)
 * Fhat_X(x), its Jacobian Dc + sum_X (w_X w_X^T) (x) dFhat_X/dsigma, the
 * whole state from x (Z = Z_lin + X F_fric,c), and its values in time.
 * Dc_h = A + i B acts on (cos, sin) as [[A, B], [-B, A]] (Z = c - i s). On a
 * sector the entries of blade 1 come back rotated, R^T (bl_hb_sector.c),
 * and Q is filled for every sector. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

static void lin_residual(const bl_hb *hb, const double complex *Dcz, const double *Feq, const double *x, double *r,
			 double *J)
{
	int nc = hb->nc;
	int64_t m = bl_hb_size(hb);
	for (int64_t k = 0; k < m; k++)
		r[k] = -Feq[k];
	for (int h = 0; h <= hb->H; h++) {
		const double complex *Dc = Dcz + (int64_t)h * nc * nc;
		int oc = h == 0 ? 0 : hb_cos(h) * nc, os = hb_sin(h) * nc;
		for (int j = 0; j < nc; j++)
			for (int i = 0; i < nc; i++) {
				double A = creal(Dc[i + j * nc]), B = cimag(Dc[i + j * nc]);
				if (h == 0) {
					r[i] += A * x[j];
					if (J)
						J[i + j * m] += A;
					continue;
				}
				r[oc + i] += A * x[oc + j] + B * x[os + j];
				r[os + i] += -B * x[oc + j] + A * x[os + j];
				if (J) {
					J[(oc + i) + (oc + j) * m] += A;
					J[(oc + i) + (os + j) * m] += B;
					J[(os + i) + (oc + j) * m] += -B;
					J[(os + i) + (os + j) * m] += A;
				}
			}
	}
}

/* a contact with entries of a sector ahead: blocks w_a w_b R_a^T (P nabla)
 * R_b of J (P2 the scratch) */
static void fric_add_rotated(bl_hb *hb, const hb_contact *c, double *J)
{
	int nc = hb->nc, nk = hb->ncomp;
	int64_t m = bl_hb_size(hb);
	for (int a = 0; a < c->nw; a++)
		for (int b = 0; b < c->nw; b++) {
			double wab = hb->lam * c->w[a] * c->w[b];
			hb_rot_block(hb, hb->P, c->rot[a], c->rot[b], hb->P2);
			for (int l = 0; l < nk; l++) {
				double *col = J + (int64_t)(l * nc + c->ci[b]) * m;
				for (int k = 0; k < nk; k++)
					col[k * nc + c->ci[a]] += wab * hb->P2[k + (int64_t)l * nk];
			}
		}
}

/* adds w (x) Fhat (R^T Fhat for an entry of a sector ahead), and (w w^T)
 * (x) (P nabla) to J */
static void fric_add(bl_hb *hb, const hb_contact *c, const double *Fhat, double *r, double *J)
{
	int nc = hb->nc, nk = hb->ncomp;
	int64_t m = bl_hb_size(hb);
	for (int a = 0; a < c->nw; a++) {
		memcpy(hb->rv, Fhat, (size_t)nk * sizeof *hb->rv);
		hb_rot(hb, c->rot[a], -1, hb->rv, 1);
		for (int k = 0; k < nk; k++)
			r[k * nc + c->ci[a]] += hb->lam * c->w[a] * hb->rv[k];
	}
	if (!J)
		return;
	hb_aft_times_nabla(hb, hb->P);
	if (hb_contact_rotated(c)) {
		fric_add_rotated(hb, c, J);
		return;
	}
	for (int l = 0; l < nk; l++)
		for (int b = 0; b < c->nw; b++) {
			double *col = J + (int64_t)(l * nc + c->ci[b]) * m;
			for (int k = 0; k < nk; k++) {
				double p = hb->lam * hb->P[k + (int64_t)l * nk] * c->w[b];
				for (int a = 0; a < c->nw; a++)
					col[k * nc + c->ci[a]] += c->w[a] * p;
			}
		}
}

int bl_hb_residual(bl_hb *hb, const double *x, double *r, double *J)
{
	int64_t m = bl_hb_size(hb);
	double *Fhat = malloc((size_t)hb->ncomp * sizeof *Fhat);
	if (!Fhat)
		return -1;
	if (J)
		memset(J, 0, (size_t)(m * m) * sizeof *J);
	lin_residual(hb, hb->Dcz, hb->Feq, x, r, J);
	int rc = 0;
	for (int k = 0; hb->lam != 0 && k < hb->ncont && rc == 0; k++) {
		if (hb_aft_slip(hb, &hb->ct[k], x)) {
			rc = -1;
			break;
		}
		hb_aft_force(hb, &hb->ct[k], Fhat, J ? hb->P : NULL);
		fric_add(hb, &hb->ct[k], Fhat, r, J);
	}
	free(Fhat);
	return rc;
}

/* F_fric,c = -sum_X w_X (x) Fhat_X, real layout (ncomp nc) */
static int fric_force(bl_hb *hb, const double *x, double *F)
{
	int nc = hb->nc, nk = hb->ncomp;
	double *Fhat = malloc((size_t)nk * sizeof *Fhat);
	if (!Fhat)
		return -1;
	memset(F, 0, (size_t)nk * nc * sizeof *F);
	for (int k = 0; k < hb->ncont; k++) {
		const hb_contact *c = &hb->ct[k];
		if (hb_aft_slip(hb, c, x) == 0)
			hb_aft_force(hb, c, Fhat, NULL);
		else
			memset(Fhat, 0, (size_t)nk * sizeof *Fhat);
		for (int a = 0; a < c->nw; a++) {
			memcpy(hb->rv, Fhat, (size_t)nk * sizeof *hb->rv);
			hb_rot(hb, c->rot[a], -1, hb->rv, 1);
			for (int j = 0; j < nk; j++)
				F[j * nc + c->ci[a]] -= c->w[a] * hb->rv[j];
		}
	}
	free(Fhat);
	return 0;
}

void bl_hb_expand(bl_hb *hb, const double *x, double *Q)
{
	int64_t n = hb->n, nc = hb->nc, nq = hb->nq;
	double *F = malloc((size_t)(hb->ncomp * nc + 1) * sizeof *F);
	if (F && fric_force(hb, x, F) != 0) {
		free(F);
		F = NULL;
	}
	for (int h = 0; h <= hb->H; h++) {
		const double complex *X = hb->X + h * n * nc, *Zl = hb->Zl + h * n;
		for (int64_t i = 0; i < n; i++) {
			double complex z = Zl[i];
			for (int64_t j = 0; F && j < nc; j++) {
				double complex fj = h == 0 ? F[j] : F[hb_cos(h) * nc + j] - I * F[hb_sin(h) * nc + j];
				z += X[i + j * n] * fj;
			}
			if (h == 0)
				Q[i] = creal(z);
			else {
				Q[hb_cos(h) * nq + i] = creal(z);
				Q[hb_sin(h) * nq + i] = -cimag(z);
			}
		}
	}
	free(F);
	if (hb->nsec)
		hb_sector_fill(hb, Q);
}

void bl_hb_state(const bl_hb *hb, const double *Q, double t, double *q, double *qd)
{
	int64_t n = hb->nq;
	for (int64_t i = 0; i < n; i++) {
		if (q)
			q[i] = Q[i];
		if (qd)
			qd[i] = 0;
	}
	for (int h = 1; h <= hb->H; h++) {
		double w = h * hb->W, c = cos(w * t), s = sin(w * t);
		const double *Qc = Q + hb_cos(h) * n, *Qs = Q + hb_sin(h) * n;
		for (int64_t i = 0; i < n; i++) {
			if (q)
				q[i] += Qc[i] * c + Qs[i] * s;
			if (qd)
				qd[i] += w * (-Qc[i] * s + Qs[i] * c);
		}
	}
}

void hb_lin_apply(const bl_hb *hb, const double complex *Dcz, const double *Feq, const double *x, double *r)
{
	lin_residual(hb, Dcz, Feq, x, r, NULL);
}
