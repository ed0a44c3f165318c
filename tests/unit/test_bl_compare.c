/* test_bl_compare.c: the comparison core against analytic signals: a
 * decaying sine of known damping ratio (viscous law, zeta recovered), a
 * linearly decaying one (Coulomb law), a sum of two sines (both spectral
 * peaks, beating period 1/|f1 - f2|), a pure sine's spectral amplitude and
 * frequency, a chirp's instantaneous frequency, the residual statistics and
 * the peaks missing from one spectrum. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "tlib.h"
#include "bl_compare.h"

#define FS 10000.0

static double *times(long n)
{
	double *t = malloc((size_t)n * sizeof *t);
	for (long i = 0; i < n; i++)
		t[i] = i / FS;
	return t;
}

static void test_viscous(void)
{
	long n = 10000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x), zeta = 0.01, f = 131.65;
	double wn = 2 * M_PI * f, wd = wn * sqrt(1 - zeta * zeta);
	for (long i = 0; i < n; i++)
		x[i] = 1e-3 * exp(-zeta * wn * t[i]) * sin(wd * t[i]);
	bl_oscill o;
	bl_err e;
	bl_decay d;
	CHECK(bl_oscill_find(t, x, n, 0, -1, &o, &e) == 0, "viscous-oscill");
	CHECK(o.np > 200, "viscous-lobes");
	CHECK(bl_decay_fit(&o, 0, 1, 0.05, &d) == 0, "viscous-fit");
	CHECK_STR(bl_decay_name(d.law), "viscous", "viscous-law");
	tlib_close(d.zeta, zeta, 0.02, 0, "viscous-zeta");
	tlib_close(d.freq, wd / (2 * M_PI), 1e-3, 0, "viscous-freq");
	tlib_close(d.sigma, zeta * wn, 0.02, 0, "viscous-sigma");
	bl_oscill_free(&o);
	free(t), free(x);
}

static void test_coulomb(void)
{
	/* a Coulomb oscillator loses 4 F/k of amplitude per cycle: linear decay */
	long n = 10000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x), f = 100, slope = -0.8e-3;
	for (long i = 0; i < n; i++)
		x[i] = fmax(1e-3 + slope * t[i], 0) * sin(2 * M_PI * f * t[i]);
	bl_oscill o;
	bl_err e;
	bl_decay d;
	CHECK(bl_oscill_find(t, x, n, 0, -1, &o, &e) == 0, "coulomb-oscill");
	CHECK(bl_decay_fit(&o, 0, 1, 0.05, &d) == 0, "coulomb-fit");
	CHECK_STR(bl_decay_name(d.law), "coulomb", "coulomb-law");
	tlib_close(d.slope, slope, 0.02, 0, "coulomb-slope");
	bl_decay d2;
	bl_decay_fit(&o, 0.2, 0.25, 0.05, &d2);
	CHECK_STR(bl_decay_name(d2.law), "none", "coulomb-short-window-none");
	bl_oscill_free(&o);
	free(t), free(x);
}

static void test_other(void)
{
	/* amplitude that grows then decays: neither law */
	long n = 10000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x);
	for (long i = 0; i < n; i++)
		x[i] = (0.2 + sin(M_PI * t[i])) * sin(2 * M_PI * 100 * t[i]);
	bl_oscill o;
	bl_err e;
	bl_decay d;
	bl_oscill_find(t, x, n, 0, -1, &o, &e);
	bl_decay_fit(&o, 0.3, 1, 0.05, &d);
	CHECK_STR(bl_decay_name(d.law), "other", "other-law");
	bl_oscill_free(&o);
	free(t), free(x);
}

static void test_two_sines(void)
{
	long n = 20000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x), f1 = 131.65, f2 = 140.0;
	for (long i = 0; i < n; i++)
		x[i] = 1e-3 * sin(2 * M_PI * f1 * t[i]) + 0.5e-3 * sin(2 * M_PI * f2 * t[i] + 0.3);
	bl_spectrum s;
	bl_err e;
	CHECK(bl_spectrum_amp(x, n, 1 / FS, 4, &s, &e) == 0, "two-sines-spectrum");
	bl_peak pk[8];
	int np = bl_spectrum_peaks(&s, 0.1, 8, pk);
	CHECK(np == 2, "two-sines-two-peaks");
	if (np >= 2) {
		tlib_close(pk[0].f, f1, 0, 0.05, "two-sines-f1");
		tlib_close(pk[1].f, f2, 0, 0.05, "two-sines-f2");
		tlib_close(pk[0].a, 1e-3, 0.01, 0, "two-sines-a1");
		tlib_close(pk[1].a, 0.5e-3, 0.01, 0, "two-sines-a2");
	}
	bl_oscill o;
	bl_beat b;
	bl_oscill_find(t, x, n, 0, -1, &o, &e);
	CHECK(bl_beating(&o, 0, 2, &b) == 0, "beating-run");
	CHECK(b.present, "beating-present");
	tlib_close(b.period, 1 / (f2 - f1), 0.02, 0, "beating-period");
	tlib_close(b.depth, 0.5, 0.05, 0, "beating-depth");
	/* a single sine has no beating, and lacks the second peak */
	for (long i = 0; i < n; i++)
		x[i] = 1e-3 * sin(2 * M_PI * f1 * t[i]);
	bl_oscill o1;
	bl_oscill_find(t, x, n, 0, -1, &o1, &e);
	bl_beating(&o1, 0, 2, &b);
	CHECK(!b.present, "beating-absent");
	bl_spectrum s1;
	bl_spectrum_amp(x, n, 1 / FS, 4, &s1, &e);
	bl_peak pk1[8];
	int np1 = bl_spectrum_peaks(&s1, 0.1, 8, pk1), idx[8];
	int nm = bl_peaks_missing(pk, np, pk1, np1, 0.5, 0.25, idx);
	CHECK(nm == 1 && fabs(pk[idx[0]].f - f2) < 0.1, "missing-peak-found");
	CHECK(bl_peaks_missing(pk1, np1, pk, np, 0.5, 0.25, idx) == 0, "missing-peak-none");
	bl_spectrum_free(&s), bl_spectrum_free(&s1);
	bl_oscill_free(&o), bl_oscill_free(&o1);
	free(t), free(x);
}

static void test_pure_sine(void)
{
	/* between bins: frequency and amplitude from the parabola on the padded spectrum */
	long n = 5000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x), f = 123.456, A = 2.5;
	for (long i = 0; i < n; i++)
		x[i] = 0.7 + A * sin(2 * M_PI * f * t[i]);
	bl_spectrum s;
	bl_err e;
	bl_spectrum_amp(x, n, 1 / FS, 4, &s, &e);
	bl_peak pk[4];
	int np = bl_spectrum_peaks(&s, 0.05, 4, pk);
	CHECK(np == 1, "sine-one-peak");
	tlib_close(pk[0].f, f, 0, 0.02, "sine-frequency");
	tlib_close(pk[0].a, A, 0.005, 0, "sine-amplitude");
	CHECK(s.a[0] < 1e-3 * A, "sine-mean-removed");
	bl_spectrum_free(&s);
	CHECK(bl_spectrum_amp(x, 2, 1 / FS, 4, &s, &e) != 0, "spectrum-too-short");
	free(t), free(x);
}

static void test_chirp(void)
{
	/* x = sin(2 pi (f0 t + k t^2 / 2)): instantaneous frequency f0 + k t */
	long n = 10000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x), f0 = 100, k = 50;
	for (long i = 0; i < n; i++)
		x[i] = sin(2 * M_PI * (f0 * t[i] + 0.5 * k * t[i] * t[i]));
	bl_oscill o;
	bl_err e;
	bl_oscill_find(t, x, n, 0, -1, &o, &e);
	double *ti, *fi, *ai, worst = 0;
	long m = bl_instfreq(&o, &ti, &fi, &ai);
	CHECK(m > 200, "chirp-count");
	for (long j = 0; j < m; j++)
		worst = fmax(worst, fabs(fi[j] - (f0 + k * ti[j])));
	tlib_check(worst < 0.01, "chirp-instfreq", "worst error %g Hz", worst);
	CHECK(m > 10 && fabs(ai[5] - 1) < 1e-3, "chirp-amplitude");
	free(ti), free(fi), free(ai);
	bl_oscill_free(&o);
	free(t), free(x);
}

static void test_noise_hysteresis(void)
{
	/* noise of 2 % of the amplitude does not split lobes */
	long n = 10000;
	double *t = times(n), *x = malloc((size_t)n * sizeof *x);
	unsigned long long s = 12345;
	for (long i = 0; i < n; i++) {
		s = s * 6364136223846793005ULL + 1442695040888963407ULL;
		double u = (double)(s >> 11) / 9007199254740992.0 - 0.5;
		x[i] = sin(2 * M_PI * 50 * t[i]) + 0.04 * u;
	}
	bl_oscill o;
	bl_err e;
	bl_oscill_find(t, x, n, 0, -1, &o, &e);
	tlib_check(o.nz >= 98 && o.nz <= 100, "noise-crossings", "%ld crossings, want 99", o.nz);
	/* uniform noise of width 0.04: deviation 0.04 / sqrt(12) */
	tlib_close(bl_noise_sigma(x, n), 0.04 / sqrt(12.0), 0.1, 0, "noise-sigma");
	bl_oscill_free(&o);
	/* a decay into noise: the envelope stops near 3 sigma, no spurious lobes */
	for (long i = 0; i < n; i++) {
		s = s * 6364136223846793005ULL + 1442695040888963407ULL;
		double u = (double)(s >> 11) / 9007199254740992.0 - 0.5;
		x[i] = exp(-5 * t[i]) * sin(2 * M_PI * 50 * t[i]) + 0.02 * u;
	}
	bl_oscill_find(t, x, n, 0, -1, &o, &e);
	double worst = 0;
	for (long i = 1; i < o.nz; i++)
		worst = fmax(worst, fabs((o.tz[i] - o.tz[i - 1]) - 0.01));
	tlib_check(worst < 0.002, "noise-decay-no-spurious", "half periods off by up to %g s", worst);
	bl_oscill_free(&o);
	free(t), free(x);
}

static void test_errstat(void)
{
	double t[5] = { 0, 1, 2, 3, 4 }, a[5] = { 1, 2, 3, 4, 5 }, b[5] = { 1, 2, 3, 4, 1 };
	bl_errstat st;
	CHECK(bl_error_stats(t, a, b, 5, -INFINITY, INFINITY, &st) == 0, "errstat-ok");
	tlib_close(st.rms, sqrt(16.0 / 5), 1e-12, 0, "errstat-rms");
	tlib_close(st.peak, 4, 1e-12, 0, "errstat-peak");
	tlib_close(st.t_peak, 4, 1e-12, 0, "errstat-tpeak");
	CHECK(bl_error_stats(t, a, b, 5, 0, 3, &st) == 0 && st.rms == 0 && st.n == 4, "errstat-window");
	CHECK(bl_error_stats(t, a, b, 5, 10, 11, &st) == -1, "errstat-empty");
}

int main(void)
{
	test_viscous();
	test_coulomb();
	test_other();
	test_two_sines();
	test_pure_sine();
	test_chirp();
	test_noise_hysteresis();
	test_errstat();
	return tlib_done();
}
