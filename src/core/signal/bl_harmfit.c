/* bl_harmfit.c: least-squares harmonic fit at a refined drive frequency
 * (bl_harmfit.h). For a given w the fit is linear in c = [a0, a_1, b_1,
 * ..., a_H, b_H]: minimize |A c - u|^2 with A's rows [1, cos(h w t_i),
 * sin(h w t_i)], by QR (dgels). The residual S(w) has a sharp minimum at
 * the drive frequency within a bin of the FFT peak: golden-section search
 * there. */
#include "bl_harmfit.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

extern void dgels_(const char *trans, const int *m, const int *n, const int *nrhs, double *a, const int *lda,
		   double *b, const int *ldb, double *work, const int *lwork, int *info);

#define GOLDEN_ITERS 80         /* bracket shrinks by 0.618^80 ~ 2e-17 */
#define UNIFORM_TOL 0.01        /* sampling intervals within 1 % of the mean */

typedef struct {
	const double *t, *u;
	int n, H, p;
	double *A, *r, *work;
	int lwork;
} fitws;

/* Least squares at w: coefficients into c (p), residual sum of squares. */
static double lsq_at(fitws *ws, double w, double *c, bl_err *e)
{
	int n = ws->n, p = ws->p, one = 1, info = 0;
	for (int i = 0; i < n; i++) {
		ws->A[i] = 1.0;
		for (int h = 1; h <= ws->H; h++) {
			ws->A[i + (size_t)(2 * h - 1) * n] = cos(h * w * ws->t[i]);
			ws->A[i + (size_t)(2 * h) * n] = sin(h * w * ws->t[i]);
		}
		ws->r[i] = ws->u[i];
	}
	dgels_("N", &n, &p, &one, ws->A, &n, ws->r, &n, ws->work, &ws->lwork, &info);
	if (info != 0) {
		bl_fail(e, "harmonic fit: LAPACK dgels failed (info %d)", info);
		return NAN;
	}
	double s = 0;
	for (int i = p; i < n; i++)
		s += ws->r[i] * ws->r[i];   /* dgels leaves the residual's QR part below row p */
	if (c)
		memcpy(c, ws->r, (size_t)p * sizeof *c);
	return s;
}

/* The frequency (Hz) of the largest FFT bin of u - mean, among bins
 * holding at least BL_HARMFIT_MIN_PERIODS periods. */
static int fft_peak(const double *u, int n, double dt, double mean, double *f, bl_err *e)
{
	double *in = fftw_malloc((size_t)n * sizeof *in);
	fftw_complex *out = fftw_malloc(((size_t)n / 2 + 1) * sizeof *out);
	fftw_plan pl = in && out ? fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE) : NULL;
	if (!pl) {
		fftw_free(in);
		fftw_free(out);
		return bl_fail(e, "harmonic fit: out of memory (FFT)");
	}
	for (int i = 0; i < n; i++)
		in[i] = u[i] - mean;
	fftw_execute(pl);
	int best = -1;
	double big = 0;
	for (int k = BL_HARMFIT_MIN_PERIODS; k <= n / 2; k++) {
		double m2 = out[k][0] * out[k][0] + out[k][1] * out[k][1];
		if (m2 > big) {
			big = m2;
			best = k;
		}
	}
	fftw_destroy_plan(pl);
	fftw_free(in);
	fftw_free(out);
	if (best < 0)
		return bl_fail(e, "harmonic fit: the signal is constant: no drive frequency to fit");
	*f = best / (n * dt);
	return 0;
}

static int check_input(const double *t, const double *u, long n, int H, const char *what, bl_err *e)
{
	long need = (long)BL_HARMFIT_SAMPLES_PER_COEF * (2 * H + 1);
	if (H < 1 || H > BL_BASE_MAX_H)
		return bl_fail(e, "harmonic fit of %s: harmonics %d: must be 1 ... %d", what, H, BL_BASE_MAX_H);
	if (n < need || n < 4 * BL_HARMFIT_MIN_PERIODS)
		return bl_fail(e, "harmonic fit of %s: %ld samples: too short a record for %d harmonics (need at "
			       "least %ld, %d per coefficient, spanning %d drive periods)", what, n, H, need,
			       BL_HARMFIT_SAMPLES_PER_COEF, BL_HARMFIT_MIN_PERIODS);
	if (n > 0x3fffffffL)
		return bl_fail(e, "harmonic fit of %s: %ld samples: too many", what, n);
	double dt = (t[n - 1] - t[0]) / (n - 1);
	for (long i = 0; i < n; i++) {
		if (!isfinite(t[i]) || !isfinite(u[i]))
			return bl_fail(e, "harmonic fit of %s: sample %ld is not finite", what, i + 1);
		if (i > 0 && !(fabs(t[i] - t[i - 1] - dt) <= UNIFORM_TOL * dt))
			return bl_fail(e, "harmonic fit of %s: sampling is not uniform at sample %ld (interval %g s, "
				       "mean %g s): the FFT needs uniform samples", what, i + 1, t[i] - t[i - 1], dt);
	}
	return 0;
}

/* Golden-section search of S(w) on [lo, hi]; the best w. */
static double golden(fitws *ws, double lo, double hi, bl_err *e)
{
	const double g = (sqrt(5.0) - 1) / 2;
	double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
	double s1 = lsq_at(ws, x1, NULL, e), s2 = lsq_at(ws, x2, NULL, e);
	for (int it = 0; it < GOLDEN_ITERS && isfinite(s1) && isfinite(s2); it++) {
		if (s1 <= s2) {
			hi = x2, x2 = x1, s2 = s1;
			x1 = hi - g * (hi - lo);
			s1 = lsq_at(ws, x1, NULL, e);
		} else {
			lo = x1, x1 = x2, s1 = s2;
			x2 = lo + g * (hi - lo);
			s2 = lsq_at(ws, x2, NULL, e);
		}
	}
	if (!isfinite(s1) || !isfinite(s2))
		return NAN;
	return s1 <= s2 ? x1 : x2;
}

static void fill_out(bl_harmfit *o, const fitws *ws, const double *c, double w, double S, double mean)
{
	double v = 0;
	for (int i = 0; i < ws->n; i++)
		v += (ws->u[i] - mean) * (ws->u[i] - mean);
	o->w = w;
	o->a0 = c[0];
	o->nh = ws->H;
	for (int h = 1; h <= ws->H; h++) {
		o->a[h - 1] = c[2 * h - 1];
		o->b[h - 1] = c[2 * h];
	}
	o->rms_resid = sqrt(S / ws->n);
	o->rms_u = sqrt(v / ws->n);
}

int bl_harmfit_fit(const double *t, const double *u, long n, int H, const char *what, bl_harmfit *out,
		   bl_err *e)
{
	if (check_input(t, u, n, H, what, e))
		return -1;
	double mean = 0, dt = (t[n - 1] - t[0]) / (n - 1), fpk = 0, c[2 * BL_BASE_MAX_H + 1];
	for (long i = 0; i < n; i++)
		mean += u[i] / n;
	if (fft_peak(u, (int)n, dt, mean, &fpk, e))
		return -1;
	fitws ws = { t, u, (int)n, H, 2 * H + 1, NULL, NULL, NULL, 0 };
	ws.lwork = ws.p + ws.n * 4 + 64;
	ws.A = malloc((size_t)ws.n * ws.p * sizeof *ws.A);
	ws.r = malloc((size_t)ws.n * sizeof *ws.r);
	ws.work = malloc((size_t)ws.lwork * sizeof *ws.work);
	int rc = -1;
	if (!ws.A || !ws.r || !ws.work) {
		bl_fail(e, "harmonic fit: out of memory");
		goto done;
	}
	double bin = 2 * M_PI / (n * dt), w0 = 2 * M_PI * fpk;
	double w = golden(&ws, w0 - bin, w0 + bin, e);
	double S = isfinite(w) ? lsq_at(&ws, w, c, e) : NAN;
	if (!isfinite(S))
		goto done;
	fill_out(out, &ws, c, w, S, mean);
	out->f_peak = fpk;
	rc = 0;
done:
	free(ws.A);
	free(ws.r);
	free(ws.work);
	return rc;
}

void bl_harmfit_base(const bl_harmfit *f, bl_base *b)
{
	*b = (bl_base){ 0 };
	b->on = 1;
	b->w = f->w;
	b->a0 = f->a0;
	b->nh = f->nh;
	memcpy(b->a, f->a, sizeof b->a);
	memcpy(b->b, f->b, sizeof b->b);
}
