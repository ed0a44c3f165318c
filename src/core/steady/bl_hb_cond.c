/* bl_hb_cond.c: the linear part of the harmonic balance condensed onto the
 * contact dofs at one excitation frequency f (W = 2 pi f).
 *
 * Per harmonic h = 0..H: D_h = K - (hW)^2 M + i hW C (dense complex LU,
 * LAPACK zgesv), solved for [E_c | F_h]: X_h = D_h^{-1} E_c (n x nc) and
 * Z_lin,h = D_h^{-1} F_h. Y_h = rows c of X_h, Dc_h = Y_h^{-1} (the dynamic
 * stiffness seen at the contact dofs), F_eq,h = Dc_h Z_lin,h,c. The force
 * F0 sin(W t - phi) enters harmonic 1 as F_c - i F_s = -F0 sin phi - i F0
 * cos phi, phi = ph0 + rate f (bl_hb_phase_rule). On a sector of a tuned ring
 * (bl_hb_sector.c) D_h also has the couplings to the neighbours, rotated by
 * e^{-i k h sigma}, and only blade 0's force enters. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

extern void zgesv_(const int *n, const int *nrhs, double complex *a, const int *lda, int *ipiv,
		   double complex *b, const int *ldb, int *info);

/* D_h into D, [E_c | F_h] into R (n x (nc + 1)) */
static void cond_build(const bl_hb *hb, int h, double complex *D, double complex *R)
{
	int64_t n = hb->n, nc = hb->nc;
	double w = h * hb->W;
	for (int64_t k = 0; k < n * n; k++)
		D[k] = hb->Kd[k] - w * w * hb->Md[k] + I * w * hb->Cd[k];
	if (hb->nsec)
		hb_sector_cond_add(hb, h, D);
	memset(R, 0, (size_t)(n * (nc + 1)) * sizeof *R);
	for (int64_t i = 0; i < nc; i++)
		R[hb->cdof[i] + i * n] = 1.0;
	if (h != 1)
		return;
	const bl_system *s = hb->sys;
	for (int k = 0; k < s->nforces; k++) {
		if (hb->nsec && s->forces[k].blade != 0)
			continue;   /* a sector: blade 0's force; the others are the wave */
		double ph = hb->ph0[k] + hb->rate[k] * hb->f, F0 = s->forces[k].F0;
		R[s->forces[k].dof + nc * n] += -F0 * sin(ph) - I * F0 * cos(ph);
	}
}

/* Dc_h = Y^{-1}, F_eq,h = Dc_h Z_lin,c; Y destroyed */
static int cond_invert(bl_hb *hb, int h, double complex *Y, int *ipiv)
{
	int nc = hb->nc, info;
	double complex *Dc = hb->Dcz + (int64_t)h * nc * nc;
	memset(Dc, 0, (size_t)nc * nc * sizeof *Dc);
	for (int i = 0; i < nc; i++)
		Dc[i + i * nc] = 1.0;
	zgesv_(&nc, &nc, Y, &nc, ipiv, Dc, &nc, &info);
	if (info != 0)
		return -1;
	const double complex *Zl = hb->Zl + (int64_t)h * hb->n;
	for (int i = 0; i < nc; i++) {
		double complex s = 0;
		for (int j = 0; j < nc; j++)
			s += Dc[i + j * nc] * Zl[hb->cdof[j]];
		if (h == 0)
			hb->Feq[i] = creal(s);
		else {
			hb->Feq[hb_cos(h) * nc + i] = creal(s);
			hb->Feq[hb_sin(h) * nc + i] = -cimag(s);
		}
	}
	return 0;
}

static int cond_harmonic(bl_hb *hb, int h, double complex *D, double complex *R, int *ipiv, bl_err *e)
{
	int n = (int)hb->n, nc = hb->nc, nrhs = nc + 1, info;
	cond_build(hb, h, D, R);
	zgesv_(&n, &nrhs, D, &n, ipiv, R, &n, &info);
	if (info != 0)
		return bl_fail(e, "harmonic balance at f = %g Hz: the dynamic stiffness of harmonic %d is singular%s",
			       hb->f, h, h == 0 ? " (a dof without stiffness)" : " (an undamped resonance)");
	memcpy(hb->X + (int64_t)h * n * nc, R, (size_t)n * nc * sizeof *R);
	memcpy(hb->Zl + (int64_t)h * n, R + (int64_t)n * nc, (size_t)n * sizeof *R);
	if (nc == 0)
		return 0;
	double complex *Y = D;   /* reuse: D is spent */
	for (int j = 0; j < nc; j++)
		for (int i = 0; i < nc; i++)
			Y[i + j * nc] = R[hb->cdof[i] + (int64_t)j * n];
	if (cond_invert(hb, h, Y, ipiv))
		return bl_fail(e, "harmonic balance at f = %g Hz: the contact dofs' compliance of harmonic %d is "
			       "singular", hb->f, h);
	return 0;
}

int bl_hb_set_freq(bl_hb *hb, double f, bl_err *e)
{
	if (!(f > 0) || !isfinite(f))
		return bl_fail(e, "harmonic balance: frequency %g Hz: must be > 0", f);
	hb->f = f;
	hb->W = 2 * M_PI * f;
	int64_t n = hb->n, nc = hb->nc;
	double complex *D = malloc((size_t)(n * n + nc * nc + 1) * sizeof *D);
	double complex *R = malloc((size_t)(n * (nc + 1)) * sizeof *R);
	int *ipiv = malloc((size_t)(n + 1) * sizeof *ipiv);
	int rc = 0;
	if (!D || !R || !ipiv)
		rc = bl_fail(e, "harmonic balance: out of memory");
	memset(hb->Feq, 0, (size_t)hb->ncomp * nc * sizeof *hb->Feq);
	for (int h = 0; h <= hb->H && rc == 0; h++)
		rc = cond_harmonic(hb, h, D, R, ipiv, e);
	double s = 0;
	for (int64_t k = 0; k < hb->ncomp * nc; k++)
		s += hb->Feq[k] * hb->Feq[k];
	hb->fnorm = sqrt(s);
	free(D);
	free(R);
	free(ipiv);
	return rc;
}
