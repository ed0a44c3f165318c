/* bl_hb_hill.c: stability of a harmonic-balance solution by Hill's method.
 *
 * A perturbation y of the periodic solution obeys the linear periodic
 * system M y'' + C y' + K y + sum_X w_X d_X(t) w_X^T y' = 0, d_X = N_X
 * mu'(c_X(t)). Floquet's form y = e^{lambda t} p(t), p of period T, with p
 * in the same Fourier basis (coefficients P, (2H+1) n), gives by Galerkin
 * the quadratic eigenproblem
 *   (L0 + lambda L1 + lambda^2 L2) P = 0,
 *   L2 = M (x) I,   L1 = C (x) I + 2 M (x) nabla + sum_X w w^T (x) P_X,
 *   L0 = K (x) I + C (x) nabla + M (x) nabla^2 + sum_X w w^T (x) P_X nabla,
 * (P_X the Galerkin matrix of the multiplication by d_X, here that of the
 * cell-averaged AFT: dFhat_X / d(velocity coefficients), nabla the time
 * derivative on the coefficients; L0 is the HB Jacobian in all dofs),
 * solved in first-order form [[0, I], [-L2^{-1} L0, -L2^{-1} L1]] of size
 * 2 (2H+1) n by LAPACK dgeev.
 *
 * Choice of the 2n exponents. An exact Floquet exponent lambda appears in
 * Hill's spectrum with its copies lambda + i k W (p(t) e^{-ikWt} is as
 * periodic as p); truncation to H harmonics spoils the copies whose
 * Fourier content is pushed towards the cut. The usual choice keeps the 2n
 * eigenvalues of smallest |Im lambda| (the copies nearest k = 0); it is
 * sound only when every physical frequency of the system lies below about
 * W/2, else two copies of one exponent are kept and another exponent is
 * lost (test_bl_hb_hill has such a mode at 1.35 Hz under 0.8 Hz forcing,
 * and a blade model has modes at many kHz). Here each eigenvalue is
 * weighted instead by the share of the mean (harmonic 0) in its
 * eigenvector's displacement part, and the 2n of largest weight are kept:
 * the centred copy of each exponent, whatever its frequency (the
 * "symmetric eigenvector" criterion). It costs the eigenvectors (dgeev
 * jobvr = V, about twice the eigenvalues alone). The multipliers exp(lambda
 * T) do not depend on which copy represents an exponent.
 * On a sector of a tuned ring (bl_hb_sector.c) the same eigenproblem with
 * the sector's operators gives the multipliers of the perturbations with
 * the solution's travelling-wave pattern only. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

extern void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda, double *wr,
		   double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
		   const int *lwork, int *info);
extern void dpotrf_(const char *uplo, const int *n, double *a, const int *lda, int *info);
extern void dpotri_(const char *uplo, const int *n, double *a, const int *lda, int *info);

static double hill_bytes(double n, int H)
{
	double m = (2.0 * H + 1) * n;
	return 8 * (8 * m * m + 40 * m);
}

double bl_hb_floquet_bytes(const bl_system *s, int H)
{
	return hill_bytes((double)s->n, H);
}

/* nabla on the components: velocity coefficient (row) of a unit
 * displacement coefficient (column) */
static double nabla(const bl_hb *hb, int k, int l)
{
	if (l == 0 || k == 0 || (k + 1) / 2 != (l + 1) / 2 || k == l)
		return 0;
	double w = ((k + 1) / 2) * hb->W;
	return k % 2 == 0 ? -w : w;   /* sin row of cos column: -hW */
}

/* L[(k n + i) + (l n + j) m] += a(i, j) b(k, l) for the dense n x n a */
static void kron_add(const bl_hb *hb, double *L, const double *a, int k, int l, double b)
{
	int64_t n = hb->n, m = hb->ncomp * n;
	if (b == 0)
		return;
	for (int64_t j = 0; j < n; j++)
		for (int64_t i = 0; i < n; i++)
			L[(k * n + i) + (l * n + j) * m] += b * a[i + j * n];
}

static void hill_linear(const bl_hb *hb, double *L0, double *L1)
{
	int nk = hb->ncomp;
	for (int k = 0; k < nk; k++) {
		double w = ((k + 1) / 2) * hb->W;
		kron_add(hb, L0, hb->Kd, k, k, 1.0);
		kron_add(hb, L0, hb->Md, k, k, -w * w);
		kron_add(hb, L1, hb->Cd, k, k, 1.0);
		for (int l = 0; l < nk; l++) {
			double d = nabla(hb, k, l);
			kron_add(hb, L0, hb->Cd, k, l, d);
			kron_add(hb, L1, hb->Md, k, l, 2 * d);
		}
	}
	if (hb->nsec)
		hb_sector_hill_add(hb, L0);
}

/* the contacts' terms at the condensed solution x */
static int hill_friction(bl_hb *hb, const double *x, double *L0, double *L1, double *Fhat, double *PN, double *RP)
{
	int64_t n = hb->n, m = hb->ncomp * n;
	int nk = hb->ncomp;
	for (int c = 0; c < hb->ncont; c++) {
		const hb_contact *t = &hb->ct[c];
		if (hb_aft_slip(hb, t, x))
			return -1;
		hb_aft_force(hb, t, Fhat, hb->P);
		memcpy(PN, hb->P, (size_t)nk * nk * sizeof *PN);
		hb_aft_times_nabla(hb, PN);
		for (int a = 0; a < t->nw; a++)
			for (int b = 0; b < t->nw; b++) {
				int64_t i = hb->cdof[t->ci[a]], j = hb->cdof[t->ci[b]];
				double ww = t->w[a] * t->w[b];
				/* a sector: R_a^T P R_b (bl_hb_sector.c); R commutes with nabla */
				hb_rot_block(hb, hb->P, t->rot[a], t->rot[b], RP);
				hb_rot_block(hb, PN, t->rot[a], t->rot[b], RP + nk * nk);
				for (int l = 0; l < nk; l++)
					for (int k = 0; k < nk; k++) {
						int64_t p = (k * n + i) + (l * n + j) * m;
						L1[p] += ww * RP[k + l * nk];
						L0[p] += ww * RP[nk * nk + k + l * nk];
					}
			}
	}
	return 0;
}

/* A = [[0, I], [-Minv L0, -Minv L1]] (2m x 2m), Minv blockwise */
static int hill_companion(const bl_hb *hb, const double *L0, const double *L1, double *A)
{
	int n = (int)hb->n, info;
	int64_t m = (int64_t)hb->ncomp * n, m2 = 2 * m;
	double *Mi = malloc((size_t)n * n * sizeof *Mi);
	if (!Mi)
		return -1;
	memcpy(Mi, hb->Md, (size_t)n * n * sizeof *Mi);
	dpotrf_("L", &n, Mi, &n, &info);
	if (info == 0)
		dpotri_("L", &n, Mi, &n, &info);
	if (info != 0) {
		free(Mi);
		return -1;
	}
	for (int j = 0; j < n; j++)
		for (int i = 0; i < j; i++)
			Mi[i + j * n] = Mi[j + i * n];
	memset(A, 0, (size_t)(m2 * m2) * sizeof *A);
	for (int64_t i = 0; i < m; i++)
		A[i + (m + i) * m2] = 1;
	for (int k = 0; k < hb->ncomp; k++)
		for (int64_t col = 0; col < m; col++)
			for (int i = 0; i < n; i++) {
				double s0 = 0, s1 = 0;
				for (int j = 0; j < n; j++) {
					s0 += Mi[i + j * n] * L0[(k * n + j) + col * m];
					s1 += Mi[i + j * n] * L1[(k * n + j) + col * m];
				}
				A[(m + k * n + i) + col * m2] = -s0;
				A[(m + k * n + i) + (m + col) * m2] = -s1;
			}
	free(Mi);
	return 0;
}

/* the 2n eigenvalues whose eigenvectors are most centred (see the head
 * comment): weight = share of the harmonic-0 block in the displacement part
 * of the eigenvector; vr from dgeev (a complex pair: columns j, j + 1) */
static void hill_weights(const bl_hb *hb, const double *wi, const double *vr, int64_t m2, double *wt)
{
	int64_t n = hb->n, m = m2 / 2;
	for (int64_t j = 0; j < m2; j++) {
		int64_t jr = j, ji = -1;
		if (wi[j] > 0)
			ji = j + 1;
		else if (wi[j] < 0)
			jr = j - 1, ji = j;
		double c = 0, a = 0;
		for (int64_t i = 0; i < m; i++) {
			double re = vr[i + jr * m2], im = ji >= 0 ? vr[i + ji * m2] : 0, v = re * re + im * im;
			a += v;
			if (i < n)
				c += v;
		}
		wt[j] = a > 0 ? c / a : 0;
	}
}

/* the 2n eigenvalues of largest weight wt into r */
static int hill_select(const bl_hb *hb, const double *wr, const double *wi, const double *wt, int64_t m2, int want,
		       bl_hb_floquet_res *r)
{
	int64_t n2 = 2 * hb->n;
	double T = 1.0 / hb->f;
	char *used = calloc((size_t)m2, 1);
	if (!used || (want && !(r->mult = malloc((size_t)n2 * sizeof *r->mult)))) {
		free(used);
		return -1;
	}
	r->nmult = (int)n2;
	r->mult_max = 0;
	for (int64_t k = 0; k < n2; k++) {
		int64_t best = -1;
		for (int64_t i = 0; i < m2; i++)
			if (!used[i] && (best < 0 || wt[i] > wt[best]))
				best = i;
		used[best] = 1;
		double complex mu = cexp((wr[best] + I * wi[best]) * T);
		r->mult_max = fmax(r->mult_max, cabs(mu));
		if (want)
			r->mult[k] = mu;
	}
	r->stable = r->mult_max <= 1 + BL_HB_STABLE_TOL;
	free(used);
	return 0;
}

/* eigenvalues (wr, wi) and the weights wt of A (destroyed) */
static int hill_eig(const bl_hb *hb, double *A, int64_t m2, double *wr, double *wi, double *wt)
{
	int N = (int)m2, lw = -1, one = 1, info;
	double q;
	double *vr = malloc((size_t)(m2 * m2) * sizeof *vr);
	if (!vr)
		return -1;
	dgeev_("N", "V", &N, A, &N, wr, wi, NULL, &one, vr, &N, &q, &lw, &info);
	lw = (int)q;
	double *work = malloc((size_t)lw * sizeof *work);
	if (work)
		dgeev_("N", "V", &N, A, &N, wr, wi, NULL, &one, vr, &N, work, &lw, &info);
	if (work && info == 0)
		hill_weights(hb, wi, vr, m2, wt);
	free(work);
	free(vr);
	return work && info == 0 ? 0 : -1;
}

int bl_hb_floquet(bl_hb *hb, const double *x, int want_mult, bl_hb_floquet_res *r, bl_err *e)
{
	memset(r, 0, sizeof *r);
	if (hb->nsec && hb_sector_mass_coupled(hb))
		return bl_fail(e, "Hill's method on a sector: the mass or damping couples the blades (not supported): "
			       "use stability=no");
	double by = hill_bytes((double)hb->n, hb->H);
	if (by > BL_HB_MAX_BYTES)
		return bl_fail(e, "Hill's eigenproblem of %lld unknowns needs about %.3g GB (the limit is %.3g GB): "
			       "use fewer harmonics or reduce=K", (long long)(2 * hb->ncomp * hb->n), by / 1e9,
			       BL_HB_MAX_BYTES / 1e9);
	int64_t m = (int64_t)hb->ncomp * hb->n, m2 = 2 * m;
	double *L0 = calloc((size_t)(m * m), sizeof *L0), *L1 = calloc((size_t)(m * m), sizeof *L1);
	double *A = malloc((size_t)(m2 * m2) * sizeof *A), *wr = malloc((size_t)m2 * 3 * sizeof *wr);
	double *Fh = malloc((size_t)hb->ncomp * (3 * hb->ncomp + 1) * sizeof *Fh);
	int rc = -1, ok = L0 && L1 && A && wr && Fh;
	if (!ok)
		bl_fail(e, "Hill's method: out of memory");
	else if (hill_linear(hb, L0, L1), hill_friction(hb, x, L0, L1, Fh, Fh + hb->ncomp, Fh + hb->ncomp * (hb->ncomp + 1)))
		bl_fail(e, "Hill's method: the solution is not finite");
	else if (hill_companion(hb, L0, L1, A))
		bl_fail(e, "Hill's method: the mass matrix is not positive definite");
	else
		rc = 1;
	free(L0);
	free(L1);
	if (rc == 1 && hill_eig(hb, A, m2, wr, wr + m2, wr + 2 * m2))
		rc = bl_fail(e, "Hill's method: the eigenvalue solver (dgeev) failed or is out of memory");
	else if (rc == 1 && hill_select(hb, wr, wr + m2, wr + 2 * m2, m2, want_mult, r))
		rc = bl_fail(e, "Hill's method: out of memory");
	else if (rc == 1)
		rc = 0;
	free(A);
	free(wr);
	free(Fh);
	return rc;
}
