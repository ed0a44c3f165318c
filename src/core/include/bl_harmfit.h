/* bl_harmfit.h: a least-squares harmonic fit of a sampled signal at an
 * unknown drive frequency,
 *   u(t) ~ a0 + sum_{h=1..H} a_h cos(h w t) + b_h sin(h w t),
 * for the base motion of a measured record (bl_system.h, bl_base): the
 * fit is smooth, so its exact derivative is the base velocity, where
 * differencing the noisy samples would amplify the noise by about w.
 *
 * w: the largest peak of the FFT of u - mean(u) (bins k / T_rec, at least
 * BL_HARMFIT_MIN_PERIODS periods in the record), then refined by golden-
 * section search of the residual sum of squares of the whole fit over one
 * bin either side. a0, a_h, b_h: linear least squares (LAPACK dgels) at
 * that w, on the samples' own times.
 */
#ifndef BL_HARMFIT_H
#define BL_HARMFIT_H

#include "bl_system.h"

#define BL_HARMFIT_MIN_PERIODS 2     /* drive periods the record must hold */
#define BL_HARMFIT_SAMPLES_PER_COEF 4 /* at least this many samples per coefficient */

typedef struct bl_harmfit {
	double w;               /* fitted drive frequency, rad/s */
	double f_peak;          /* the FFT peak it started from, Hz */
	double a0;              /* mean, units of u */
	int nh;
	double a[BL_BASE_MAX_H], b[BL_BASE_MAX_H];
	double rms_resid;       /* rms of u - fit */
	double rms_u;           /* rms of u - mean(u) */
} bl_harmfit;

/* Fits H harmonics (1 ... BL_BASE_MAX_H) to n samples (t strictly
 * increasing, uniform within 1 %, for the FFT); what names u in messages.
 * -1 with e set (too short a record, no peak, non-finite samples). */
int bl_harmfit_fit(const double *t, const double *u, long n, int H, const char *what, bl_harmfit *out,
		   bl_err *e);
/* The fit as a base motion (on = 1). */
void bl_harmfit_base(const bl_harmfit *f, bl_base *b);

#endif
