/* bl_modal.c: modal analysis of an assembled system without friction (the
 * contacts are ignored, the springs k_e kept).
 *
 * Symmetric case (gyroscopic = 0): K x = omega^2 M x by LAPACK dsygv;
 * x^T M x = 1. A negative eigenvalue (unstable, divergence) is reported as
 * a negative frequency -sqrt(-lambda) / 2 pi.
 *
 * Gyroscopic case, M q'' + G q' + K q = 0: with K positive definite by the
 * Hermitian form of bl_gyro.c (eigenvalues +-i omega, only the wanted ones
 * computed). Otherwise (a free friction element with k_e = 0, or a speed
 * beyond divergence) in first-order form with z = [q; q' / w], w a
 * reference circular frequency that balances the blocks,
 *   [0 I; -K/w^2 -G/w] z = mu [I 0; 0 M] z,   lambda = w mu,
 * by LAPACK dggev; the eigenvalues with Im lambda > 0 are the modes,
 * f = Im lambda / 2 pi; a double eigenvalue 0 (a free element, k_e = 0)
 * is one mode at 0 Hz; a real eigenvalue lambda > 0 (divergence, growth
 * e^(lambda t)) is reported as the negative frequency -lambda / 2 pi, as the
 * symmetric case reports its own divergence (there lambda = sqrt(-omega^2)).
 * Shapes: q part, scaled so that x^H M x = 1 and its largest entry is real,
 * then the real part is stored.
 *
 * B is not in either eigenproblem; the damping ratio of each mode is the
 * Rayleigh quotient zeta = Re(x^H B x) / (2 omega x^H M x), exact for the
 * proportional B of one blade. Type: bending if v, psi (and v_e) carry more
 * than half of x^H M x. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "model/bl_fem.h"

extern void dggev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
		   double *b, const int *ldb, double *alphar, double *alphai, double *beta,
		   double *vl, const int *ldvl, double *vr, const int *ldvr, double *work,
		   const int *lwork, int *info, size_t l1, size_t l2);

void bl_modes_free(bl_modes *m)
{
	if (!m)
		return;
	free(m->freq_hz);
	free(m->damping);
	free(m->shapes);
	free(m->type);
	free(m->bend_share);
	free(m);
}

static bl_modes *modes_new(int n, int64_t ndof)
{
	bl_modes *m = calloc(1, sizeof *m);
	if (!m)
		return NULL;
	size_t k = n > 0 ? (size_t)n : 1;
	m->n = n;
	m->ndof = ndof;
	m->freq_hz = calloc(k, sizeof *m->freq_hz);
	m->damping = calloc(k, sizeof *m->damping);
	m->shapes = calloc(k * (size_t)ndof, sizeof *m->shapes);
	m->type = calloc(k, sizeof *m->type);
	m->bend_share = calloc(k, sizeof *m->bend_share);
	if (!m->freq_hz || !m->damping || !m->shapes || !m->type || !m->bend_share) {
		bl_modes_free(m);
		return NULL;
	}
	return m;
}

/* Share, type and damping of mode k from its complex shape x (n). */
static int classify(const bl_system *s, bl_modes *md, int k, const double complex *x, bl_err *e)
{
	int64_t n = s->n;
	double *buf = calloc(6 * (size_t)n, sizeof *buf);
	if (!buf)
		return bl_fail(e, "modal analysis: out of memory");
	double *xr = buf, *xi = buf + n, *mr = buf + 2 * n, *mi = buf + 3 * n;
	double *br = buf + 4 * n, *bi = buf + 5 * n;
	for (int64_t i = 0; i < n; i++) {
		xr[i] = creal(x[i]);
		xi[i] = cimag(x[i]);
	}
	bl_csc_gaxpy(s->M, 1.0, xr, mr);
	bl_csc_gaxpy(s->M, 1.0, xi, mi);
	bl_csc_gaxpy(s->B, 1.0, xr, br);
	bl_csc_gaxpy(s->B, 1.0, xi, bi);
	/* Re(x^H A x) = xr^T A xr + xi^T A xi for symmetric A */
	double mm = 0, bb = 0;
	for (int64_t i = 0; i < n; i++) {
		mm += xr[i] * mr[i] + xi[i] * mi[i];
		bb += xr[i] * br[i] + xi[i] * bi[i];
	}
	double sr = bl_bend_share(s, mr, xr), si = bl_bend_share(s, mi, xi);
	double er = 0, ei = 0;
	for (int64_t i = 0; i < n; i++) {
		er += xr[i] * mr[i];
		ei += xi[i] * mi[i];
	}
	double share = mm > 0 ? (sr * er + si * ei) / mm : 0.0;
	double el = mm > 0 ? (bl_element_share(s, mr, xr) * er + bl_element_share(s, mi, xi) * ei) / mm : 0.0;
	double om = 2 * M_PI * fabs(md->freq_hz[k]);
	md->bend_share[k] = share;
	md->type[k] = el > 0.5 ? BL_MODE_ELEMENT : share > 0.5 ? BL_MODE_BENDING : BL_MODE_TORSION;
	md->damping[k] = (om > 0 && mm > 0) ? bb / (2 * om * mm) : 0.0;
	free(buf);
	return 0;
}

static bl_modes *modal_sym(const bl_system *s, int nm, bl_err *e)
{
	int n = (int)s->n;
	double *Md = bl_csc_to_dense(s->M), *Kd = bl_csc_to_dense(s->K);
	double *w = malloc((size_t)n * sizeof *w), *V = malloc((size_t)n * n * sizeof *V);
	double complex *x = malloc((size_t)n * sizeof *x);
	bl_modes *md = modes_new(nm, s->n);
	if (!Md || !Kd || !w || !V || !x || !md) {
		bl_fail(e, "modal analysis: out of memory (%d dofs)", n);
		goto fail;
	}
	if (bl_eig_sym(n, Kd, Md, w, V, e))
		goto fail;
	for (int k = 0; k < nm; k++) {
		double lam = w[k];
		md->freq_hz[k] = (lam >= 0 ? sqrt(lam) : -sqrt(-lam)) / (2 * M_PI);
		memcpy(md->shapes + (size_t)k * n, V + (size_t)k * n, (size_t)n * sizeof(double));
		for (int i = 0; i < n; i++)
			x[i] = V[(size_t)k * n + i];
		if (classify(s, md, k, x, e))
			goto fail;
	}
	free(Md); free(Kd); free(w); free(V); free(x);
	return md;
fail:
	free(Md); free(Kd); free(w); free(V); free(x);
	bl_modes_free(md);
	return NULL;
}

/* Reference frequency: sqrt of the mean of K_ii / M_ii over dofs with
 * M_ii > 0 (any value of the right order balances the two block rows). */
static double ref_omega(const bl_system *s)
{
	double sum = 0;
	int cnt = 0;
	for (int64_t i = 0; i < s->n; i++) {
		double k = bl_csc_get(s->K, i, i), m = bl_csc_get(s->M, i, i);
		if (m > 0 && k > 0) {
			sum += log(k / m);
			cnt++;
		}
	}
	return cnt ? exp(0.5 * sum / cnt) : 1.0;
}

/* |eigenvalue| / omega_ref below which a real eigenvalue counts as zero */
#define BL_MODAL_ZERO 1e-7

typedef struct { double im; int col; int real; } eigref;

static int cmp_eig(const void *a, const void *b)
{
	double x = ((const eigref *)a)->im, y = ((const eigref *)b)->im;
	return (x > y) - (x < y);
}

/* Builds A = [0 I; -K/w^2 -G/w], Bm = [I 0; 0 M] (2n x 2n column-major). */
static void first_order(const bl_system *s, double w, const double *Kd, const double *Gd,
			const double *Md, double *A, double *Bm)
{
	size_t n = (size_t)s->n, N = 2 * n;
	for (size_t j = 0; j < n; j++) {
		A[(n + j) * N + j] = 1.0;
		Bm[j * N + j] = 1.0;
		for (size_t i = 0; i < n; i++) {
			A[j * N + n + i] = -Kd[j * n + i] / (w * w);
			A[(n + j) * N + n + i] = -Gd[j * n + i] / w;
			Bm[(n + j) * N + n + i] = Md[j * n + i];
		}
	}
}

/* Normalizes the complex q part x: x^H M x = 1, largest entry real > 0. */
static void normalize(const bl_system *s, double complex *x)
{
	int64_t n = s->n, imax = 0;
	double *buf = calloc(4 * (size_t)n, sizeof *buf);
	if (!buf)
		return; /* left unscaled; classify() divides by x^H M x anyway */
	double *xr = buf, *xi = buf + n, *mr = buf + 2 * n, *mi = buf + 3 * n;
	for (int64_t i = 0; i < n; i++) {
		xr[i] = creal(x[i]);
		xi[i] = cimag(x[i]);
		if (cabs(x[i]) > cabs(x[imax]))
			imax = i;
	}
	bl_csc_gaxpy(s->M, 1.0, xr, mr);
	bl_csc_gaxpy(s->M, 1.0, xi, mi);
	double mm = 0;
	for (int64_t i = 0; i < n; i++)
		mm += xr[i] * mr[i] + xi[i] * mi[i];
	double complex c = cabs(x[imax]) > 0 ? conj(x[imax]) / cabs(x[imax]) : 1.0;
	if (mm > 0)
		c /= sqrt(mm);
	for (int64_t i = 0; i < n; i++)
		x[i] *= c;
	free(buf);
}

static int run_dggev(int N, double *A, double *Bm, double *ar, double *ai, double *be,
		     double *VR, bl_err *e)
{
	int info = 0, lwork = -1, one = 1;
	double q, dummy;
	dggev_("N", "V", &N, A, &N, Bm, &N, ar, ai, be, &dummy, &one, VR, &N, &q, &lwork, &info, 1, 1);
	lwork = info == 0 && q > 8 * N ? (int)q : 8 * N;
	double *work = malloc((size_t)lwork * sizeof *work);
	if (!work)
		return bl_fail(e, "modal analysis: out of memory");
	dggev_("N", "V", &N, A, &N, Bm, &N, ar, ai, be, &dummy, &one, VR, &N, work, &lwork, &info, 1, 1);
	free(work);
	if (info != 0)
		return bl_fail(e, "modal analysis: LAPACK dggev failed (info %d)", info);
	return 0;
}

/* The eigenvalues (ar + i ai) / be that are modes, into ev; their count.
 * Oscillating modes (Im > 0), and zero-frequency ones: a free element
 * (k_e = 0) gives a double real eigenvalue 0, reported once at 0 Hz; a
 * real positive one is a divergence. w scales the first-order form. */
static int pick_eigs(int N, const double *ar, const double *ai, const double *be, double w, eigref *ev)
{
	int cnt = 0, nzero = 0;
	for (int j = 0; j < N; j++) {
		if (!(be[j] > 0))
			continue;
		double re = ar[j] / be[j];
		if (ai[j] > 0)
			ev[cnt++] = (eigref){ .im = w * ai[j] / be[j], .col = j, .real = 0 };
		else if (ai[j] == 0 && fabs(re) < BL_MODAL_ZERO && nzero++ % 2 == 0)
			ev[cnt++] = (eigref){ .im = 0, .col = j, .real = 1 };
		else if (ai[j] == 0 && re >= BL_MODAL_ZERO)
			ev[cnt++] = (eigref){ .im = -w * re, .col = j, .real = 1 };
	}
	return cnt;
}

static bl_modes *modal_qz(const bl_system *s, int nm, bl_err *e)
{
	int n = (int)s->n, N = 2 * n;
	size_t NN = (size_t)N * N;
	double *Md = bl_csc_to_dense(s->M), *Kd = bl_csc_to_dense(s->K), *Gd = bl_csc_to_dense(s->G);
	double *A = calloc(NN, sizeof *A), *Bm = calloc(NN, sizeof *Bm), *VR = malloc(NN * sizeof *VR);
	double *ar = malloc((size_t)N * sizeof *ar), *ai = malloc((size_t)N * sizeof *ai);
	double *be = malloc((size_t)N * sizeof *be);
	eigref *ev = malloc((size_t)N * sizeof *ev);
	double complex *x = malloc((size_t)n * sizeof *x);
	bl_modes *md = NULL;
	if (!Md || !Kd || !Gd || !A || !Bm || !VR || !ar || !ai || !be || !ev || !x) {
		bl_fail(e, "modal analysis: out of memory (%d dofs)", n);
		goto fail;
	}
	double w = ref_omega(s);
	first_order(s, w, Kd, Gd, Md, A, Bm);
	if (run_dggev(N, A, Bm, ar, ai, be, VR, e))
		goto fail;
	int cnt = pick_eigs(N, ar, ai, be, w, ev);
	qsort(ev, (size_t)cnt, sizeof *ev, cmp_eig);
	if (nm > cnt)
		nm = cnt;
	md = modes_new(nm, s->n);
	if (!md) {
		bl_fail(e, "modal analysis: out of memory");
		goto fail;
	}
	for (int k = 0; k < nm; k++) {
		int j = ev[k].col; /* pair: columns j (real part), j+1 (imaginary) */
		for (int i = 0; i < n; i++)
			x[i] = VR[(size_t)j * N + i] + (ev[k].real ? 0.0 : I * VR[(size_t)(j + 1) * N + i]);
		normalize(s, x);
		md->freq_hz[k] = ev[k].im / (2 * M_PI);
		for (int i = 0; i < n; i++)
			md->shapes[(size_t)k * n + i] = creal(x[i]);
		if (classify(s, md, k, x, e))
			goto fail;
	}
	free(Md); free(Kd); free(Gd); free(A); free(Bm); free(VR);
	free(ar); free(ai); free(be); free(ev); free(x);
	return md;
fail:
	free(Md); free(Kd); free(Gd); free(A); free(Bm); free(VR);
	free(ar); free(ai); free(be); free(ev); free(x);
	bl_modes_free(md);
	return NULL;
}

/* Gyroscopic modes by the Hermitian form; NULL and *fallback = 1 if K or M
 * is not positive definite. */
static bl_modes *modal_herm(const bl_system *s, int nm, int *fallback, bl_err *e)
{
	int64_t n = s->n;
	double *om = malloc((size_t)nm * sizeof *om), *X = malloc(2 * (size_t)nm * (size_t)n * sizeof *X);
	bl_modes *md = modes_new(nm, n);
	*fallback = 0;
	if (!om || !X || !md) {
		bl_fail(e, "modal analysis: out of memory");
		goto fail;
	}
	int r = bl_gyro_hermitian(s, nm, om, X, e);
	if (r) {
		*fallback = r == 1;
		goto fail;
	}
	for (int k = 0; k < nm; k++) {
		double complex *x = (double complex *)X + (size_t)k * n;
		normalize(s, x);
		md->freq_hz[k] = om[k] / (2 * M_PI);
		for (int64_t i = 0; i < n; i++)
			md->shapes[(size_t)k * n + i] = creal(x[i]);
		if (classify(s, md, k, x, e))
			goto fail;
	}
	free(om);
	free(X);
	return md;
fail:
	free(om);
	free(X);
	bl_modes_free(md);
	return NULL;
}

/* The leading n x n block of A. */
static bl_csc *leading(const bl_csc *A, int64_t n)
{
	bl_csc *B = bl_csc_copy(A);
	if (!B)
		return NULL;
	int64_t nz = 0;
	for (int64_t j = 0; j < n; j++) {
		int64_t p0 = B->p[j];
		B->p[j] = nz;
		for (int64_t p = p0; p < A->p[j + 1]; p++)
			if (A->i[p] < n) {
				B->i[nz] = A->i[p];
				B->x[nz++] = A->x[p];
			}
	}
	B->p[n] = nz;
	B->m = B->n = n;
	return B;
}

/* Bristle dofs of elastic contacts (the last dofs): the contacts are not in
 * the eigenproblem, so neither are they (with mass and no stiffness they
 * would be modes at 0 Hz). Returns how many. */
static int64_t bristles(const bl_system *s)
{
	int64_t nb = 0;
	for (int c = 0; c < s->ncontacts; c++)
		nb += s->contacts[c].kt > 0;
	return nb;
}

static bl_modes *modal_of(const bl_system *s, int nmodes, int method, bl_err *e);

/* Modes of s without its nb trailing bristle dofs, shapes padded with 0. */
static bl_modes *modal_rigid(const bl_system *s, int64_t nb, int nmodes, int method, bl_err *e)
{
	int64_t n = s->n - nb;
	for (int c = 0; c < s->ncontacts; c++)
		if (s->contacts[c].kt > 0 && s->contacts[c].dof_z < n) {
			bl_fail(e, "modal analysis: bristle dof %lld is not among the last dofs",
				(long long)s->contacts[c].dof_z);
			return NULL;
		}
	bl_system t = *s;
	t.n = n;
	t.ncontacts = 0;
	t.M = leading(s->M, n), t.K = leading(s->K, n), t.B = leading(s->B, n), t.G = leading(s->G, n);
	bl_modes *r = NULL, *md = NULL;
	if (!t.M || !t.K || !t.B || !t.G)
		bl_fail(e, "modal analysis: out of memory");
	else
		md = modal_of(&t, nmodes, method, e);
	if (md && !(r = modes_new(md->n, s->n)))
		bl_fail(e, "modal analysis: out of memory");
	if (r) {
		memcpy(r->freq_hz, md->freq_hz, (size_t)md->n * sizeof *r->freq_hz);
		memcpy(r->damping, md->damping, (size_t)md->n * sizeof *r->damping);
		memcpy(r->type, md->type, (size_t)md->n * sizeof *r->type);
		memcpy(r->bend_share, md->bend_share, (size_t)md->n * sizeof *r->bend_share);
		for (int k = 0; k < md->n; k++)
			memcpy(r->shapes + (size_t)k * (size_t)s->n, md->shapes + (size_t)k * (size_t)n,
			       (size_t)n * sizeof *r->shapes);
	}
	bl_modes_free(md);
	bl_csc_free(t.M); bl_csc_free(t.K); bl_csc_free(t.B); bl_csc_free(t.G);
	return r;
}

bl_modes *bl_modal_method(const bl_system *s, int nmodes, int method, bl_err *e)
{
	if (!s || !s->M || !s->K || !s->B || !s->G) {
		bl_fail(e, "modal analysis: no assembled system");
		return NULL;
	}
	int64_t nb = bristles(s);
	if (nb > 0 && nb < s->n)
		return modal_rigid(s, nb, nmodes, method, e);
	return modal_of(s, nmodes, method, e);
}

static bl_modes *modal_of(const bl_system *s, int nmodes, int method, bl_err *e)
{
	if (nmodes < 1) {
		bl_fail(e, "number of modes %d: must be >= 1", nmodes);
		return NULL;
	}
	/* dense solvers: n^2 doubles (symmetric), (2n)^2 complex (gyroscopic) */
	int64_t lim = method == 0 ? bl_dense_max : bl_dense_max / 2;
	if (s->n > lim) {
		bl_fail(e, "modal analysis: %lld dofs: the dense %s solver is limited to %lld dofs "
			"(use fewer elements or blades)", (long long)s->n, method == 0 ? "symmetric" : "gyroscopic",
			(long long)lim);
		return NULL;
	}
	int nm = nmodes < s->n ? nmodes : (int)s->n;
	if (method == 0)
		return modal_sym(s, nm, e);
	if (method == 1) {
		int fallback = 0;
		bl_modes *md = modal_herm(s, nm, &fallback, e);
		if (md || !fallback)
			return md;
	}
	return modal_qz(s, nm, e);
}

bl_modes *bl_modal(const bl_system *s, int nmodes, int gyroscopic, bl_err *e)
{
	return bl_modal_method(s, nmodes, gyroscopic ? 1 : 0, e);
}
