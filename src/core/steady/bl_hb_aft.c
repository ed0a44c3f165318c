/* bl_hb_aft.c: alternating frequency-time for one contact.
 *
 * The slip displacement s_X(t) = w_X^T q_c(t) has coefficients sigma =
 * sum_k w_k x[., ci_k] (on a sector, x[., ci_k] rotated by R_k: see
 * bl_hb_sector.c); its velocity has, per harmonic h, cos coefficient hW
 * sigma_s,h and sin coefficient -hW sigma_c,h. An inverse real FFT of
 * Y_h = (v_c,h - i v_s,h) / 2 gives c_j = c(t_j), t_j = j T / N (theta_j =
 * 2 pi j / N). The force of cell j, from t_j to t_{j+1}, is N times the
 * mean mbar_j of mu over c linear from c_j to c_{j+1} (bl_hb_cell.c), put
 * at the cell's centre theta_j + delta, delta = pi / N: with G the forward
 * FFT of N mbar and g_h = G_h e^{-i h delta}, Fhat_0 = Re G_0 / N, Fhat_c,h
 * = 2 Re g_h / N, Fhat_s,h = -2 Im g_h / N.
 *
 * Jacobian. With a_j, b_j = N d mbar_j / d c_j, d c_{j+1} and the
 * discrete moments A_m = (1/N) sum_j d_j cos(m theta_j), B_m = (1/N) sum_j
 * d_j sin(m theta_j) of a sequence d (from its FFT; A_{-m} = A_m, B_{-m} =
 * -B_m, period N in m), the Galerkin matrix M[d] of the multiplication by
 * d is alpha_k (1/N) sum_j d_j phi_k phi_l with
 *   cos k cos l: (A_{k-l} + A_{k+l}) / 2    sin k sin l: (A_{k-l} - A_{k+l}) / 2
 *   sin k cos l: (B_{k+l} + B_{k-l}) / 2    cos k sin l: (B_{k+l} - B_{k-l}) / 2
 * (the mean is cos 0). dFhat / d(velocity coefficients) = S(+delta) M[a] +
 * S(-delta) M[b'], b'_j = b_{j-1}, S(delta) moving the rows (phi_k(theta)
 * -> phi_k(theta + delta)); times nabla, the map from displacement to
 * velocity coefficients, it is dFhat/dsigma. Both are exact derivatives of
 * the sums (up to the Gauss rule of bl_hb_cell.c, exact on the linear
 * micro-slip branch), so Newton converges quadratically on them. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

int hb_aft_init(bl_hb *hb)
{
	int N = hb->N;
	hb->tbuf = fftw_malloc((size_t)N * sizeof *hb->tbuf);
	hb->fbuf = fftw_malloc(((size_t)N / 2 + 1) * sizeof *hb->fbuf);
	hb->sig = malloc((size_t)hb->ncomp * sizeof *hb->sig);
	hb->sv = malloc((size_t)N * sizeof *hb->sv);
	hb->rv = malloc((size_t)hb->ncomp * sizeof *hb->rv);
	hb->P = malloc((size_t)hb->ncomp * hb->ncomp * sizeof *hb->P);
	hb->P2 = malloc((size_t)hb->ncomp * hb->ncomp * sizeof *hb->P2);
	hb->ca = malloc((size_t)N * sizeof *hb->ca);
	hb->cb = malloc((size_t)N * sizeof *hb->cb);
	if (!hb->tbuf || !hb->fbuf || !hb->sig || !hb->sv || !hb->rv || !hb->P || !hb->P2 || !hb->ca || !hb->cb)
		return -1;
	hb->r2c = fftw_plan_dft_r2c_1d(N, hb->tbuf, hb->fbuf, FFTW_ESTIMATE);
	hb->c2r = fftw_plan_dft_c2r_1d(N, hb->fbuf, hb->tbuf, FFTW_ESTIMATE);
	return hb->r2c && hb->c2r ? 0 : -1;
}

void hb_aft_free(bl_hb *hb)
{
	if (hb->r2c)
		fftw_destroy_plan(hb->r2c);
	if (hb->c2r)
		fftw_destroy_plan(hb->c2r);
	fftw_free(hb->tbuf);
	fftw_free(hb->fbuf);
	free(hb->sig);
	free(hb->sv);
	free(hb->rv);
	free(hb->P);
	free(hb->P2);
	free(hb->ca);
	free(hb->cb);
}

int hb_aft_slip(bl_hb *hb, const hb_contact *c, const double *x)
{
	int nc = hb->nc, N = hb->N;
	memset(hb->sig, 0, (size_t)hb->ncomp * sizeof *hb->sig);
	for (int m = 0; m < c->nw; m++) {   /* an entry of a sector ahead: rotated */
		for (int k = 0; k < hb->ncomp; k++)
			hb->rv[k] = x[(int64_t)k * nc + c->ci[m]];
		hb_rot(hb, c->rot[m], 1, hb->rv, 1);
		for (int k = 0; k < hb->ncomp; k++)
			hb->sig[k] += c->w[m] * hb->rv[k];
	}
	memset(hb->fbuf, 0, ((size_t)N / 2 + 1) * sizeof *hb->fbuf);
	for (int h = 1; h <= hb->H; h++) {
		double vc = h * hb->W * hb->sig[hb_sin(h)], vs = -h * hb->W * hb->sig[hb_cos(h)];
		hb->fbuf[h] = 0.5 * vc - 0.5 * I * vs;
	}
	fftw_execute(hb->c2r);
	for (int j = 0; j < N; j++) {
		if (!isfinite(hb->tbuf[j]))
			return -1;
		hb->sv[j] = hb->tbuf[j];
	}
	return 0;
}

/* The moments of the samples in tbuf, after the forward FFT into fbuf. */
static void moment(const bl_hb *hb, int m, double *A, double *B)
{
	int N = hb->N;
	m %= N;
	if (m < 0)
		m += N;
	double sgn = 1;
	if (m > N / 2) {
		m = N - m;
		sgn = -1;
	}
	*A = creal(hb->fbuf[m]) / N;
	*B = -sgn * cimag(hb->fbuf[m]) / N;
}

/* comp -> (is_sin, harmonic) */
static void comp_of(int k, int *is_sin, int *h)
{
	*h = (k + 1) / 2;
	*is_sin = k > 0 && k % 2 == 0;
}

static void mult_operator(const bl_hb *hb, double *P)
{
	int nk = hb->ncomp;
	for (int l = 0; l < nk; l++) {
		int sl, hl;
		comp_of(l, &sl, &hl);
		for (int k = 0; k < nk; k++) {
			int sk, hk;
			comp_of(k, &sk, &hk);
			double Ad, Bd, As, Bs, v;
			moment(hb, hk - hl, &Ad, &Bd);
			moment(hb, hk + hl, &As, &Bs);
			if (!sk && !sl)
				v = 0.5 * (Ad + As);
			else if (sk && sl)
				v = 0.5 * (Ad - As);
			else if (sk)
				v = 0.5 * (Bs + Bd);
			else
				v = 0.5 * (Bs - Bd);
			P[k + (int64_t)l * nk] = (k == 0 ? 1.0 : 2.0) * v;
		}
	}
}

/* rows of P (the force components) moved by half a sample, by +-delta =
 * +-pi / N in theta: phi_k(theta + delta) = cos(h delta) phi_k(theta) -+
 * sin(h delta) phi_k'(theta) / h, added to Q times one */
static void rows_shift_add(const bl_hb *hb, const double *P, double sgn, double *Q)
{
	int nk = hb->ncomp;
	double delta = sgn * M_PI / hb->N;
	for (int l = 0; l < nk; l++) {
		const double *p = P + (int64_t)l * nk;
		double *q = Q + (int64_t)l * nk;
		q[0] += p[0];
		for (int h = 1; h <= hb->H; h++) {
			double cs = cos(h * delta), sn = sin(h * delta), pc = p[hb_cos(h)], ps = p[hb_sin(h)];
			q[hb_cos(h)] += cs * pc - sn * ps;
			q[hb_sin(h)] += sn * pc + cs * ps;
		}
	}
}

/* dFhat_k / dv_l = (alpha_k / N) sum_j phi_k(theta_j + delta) [a_j
 * phi_l(theta_j) + b_j phi_l(theta_j + 2 delta)]: the multiplication
 * operators of a and of b (moved by one sample) with their rows shifted by
 * +delta and -delta */
static void cell_jacobian(bl_hb *hb, const hb_contact *c, double *P)
{
	int N = hb->N, nk = hb->ncomp;
	memset(P, 0, (size_t)nk * nk * sizeof *P);
	for (int j = 0; j < N; j++)
		hb->tbuf[j] = c->normal * hb->ca[j];
	fftw_execute(hb->r2c);
	mult_operator(hb, hb->P2);
	rows_shift_add(hb, hb->P2, 1, P);
	for (int j = 0; j < N; j++)
		hb->tbuf[j] = c->normal * hb->cb[j ? j - 1 : N - 1];
	fftw_execute(hb->r2c);
	mult_operator(hb, hb->P2);
	rows_shift_add(hb, hb->P2, -1, P);
}

void hb_aft_force(bl_hb *hb, const hb_contact *c, double *Fhat, double *P)
{
	int N = hb->N;
	for (int j = 0; j < N; j++) {
		double m;
		hb_cell(c->law, hb->sv[j], hb->sv[j + 1 < N ? j + 1 : 0], &m, hb->ca + j, hb->cb + j);
		hb->tbuf[j] = c->normal * m;
	}
	fftw_execute(hb->r2c);
	Fhat[0] = creal(hb->fbuf[0]) / N;
	for (int h = 1; h <= hb->H; h++) {   /* the cell j is centred at theta_j + delta */
		double complex g = hb->fbuf[h] * cexp(-I * M_PI * h / N);
		Fhat[hb_cos(h)] = 2 * creal(g) / N;
		Fhat[hb_sin(h)] = -2 * cimag(g) / N;
	}
	if (P)
		cell_jacobian(hb, c, P);
}

void hb_aft_times_nabla(const bl_hb *hb, double *P)
{
	int nk = hb->ncomp;
	for (int h = 1; h <= hb->H; h++) {
		double *pc = P + (int64_t)hb_cos(h) * nk, *ps = P + (int64_t)hb_sin(h) * nk;
		double w = h * hb->W;
		for (int k = 0; k < nk; k++) {
			double c = pc[k], s = ps[k];
			pc[k] = -w * s;
			ps[k] = w * c;
		}
	}
	memset(P, 0, (size_t)nk * sizeof *P);
}
