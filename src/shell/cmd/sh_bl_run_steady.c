/* sh_bl_run_steady.c: run steady=TOL, the test that a response has become
 * periodic.
 *
 * The span is cut into periods [t0 + (k-1) T, t0 + k T] (T = 1/f of the
 * harmonic excitation, or the pulse period, or period=). At each period end
 * the peak P_k = max |x(t)| of the run's first signal over the period is
 * taken from the recorded samples (the period's first and last sample
 * are shared with its neighbours), refined by the quartic p(s) = sum_k a_k
 * s^k through the largest sample and its four neighbours (equal spacing h,
 * s in steps of h; its maximum on [-1, 1] by Newton on p' = 0 from the
 * parabola's vertex). The sampling phase drifts from period to period when
 * T is not a multiple of h; with the parabola of three samples that moved
 * P_k by O((omega h)^4), about 1e-5 on the couple at 140 Hz and 1e-4 s
 * samples, as much as the tolerance steady=1e-5 itself; the quartic's
 * error is O((omega h)^6).
 * The response is steady when the relative change
 *   |P_k - P_{k-1}| / P_k < tol
 * in SH_STEADY_RUNS periods in a row: one period, or two, pass by chance at
 * the turn of a beating envelope (the couple's transient at 131.65 Hz tops
 * at t = 0.55 s, 3.7 % above the steady peak, and two periods in a row
 * stopped there at steady=1e-3). The distance left is about tol times the
 * decay time in periods: the criterion bounds the rate, not the distance.
 */
#include "sh_bl.h"

#include <math.h>

/* Periods in a row whose peak change must lie within the tolerance. */
#define SH_STEADY_RUNS 10
/* Relative spread of the periods of several forces that still counts as one. */
#define SH_PERIOD_SAME 1e-9
/* Newton iterations for the maximum of the quartic. */
#define SH_PEAK_NEWTON 8

double sh_steady_period(const bl_system *sys)
{
	double T = 0;
	for (int k = 0; k < sys->nforces; k++) {
		const bl_force *f = &sys->forces[k];
		double Tk = 0;
		if (f->kind == BL_FORCE_HARMONIC && f->freq > 0)
			Tk = 1.0 / f->freq;
		else if (f->kind == BL_FORCE_PULSES && f->period > 0)
			Tk = f->period;
		else
			continue;
		if (T > 0 && fabs(Tk - T) > SH_PERIOD_SAME * T)
			return -1;
		T = Tk;
	}
	return T;
}

void sh_steady_init(sh_steady *s, double T, double tol, double t0)
{
	s->T = T;
	s->tol = tol;
	s->t0 = t0;
	s->t_next = t0 + T;
	s->row0 = 0;
	s->prev = -1;
	s->change = INFINITY;
	s->periods = 0;
	s->below = 0;
}

/* |signal 0| at row i of r */
static double absval(const sh_run *r, long i)
{
	return fabs(r->data[i * (r->nsig + 1) + 1]);
}

static double row_t(const sh_run *r, long i)
{
	return r->data[i * (r->nsig + 1)];
}

/* The peak of |x| over rows a..b, refined by the quartic through the
 * largest sample and its four neighbours (head comment). */
static double period_peak(const sh_run *r, long a, long b)
{
	long m = a;
	for (long i = a + 1; i <= b; i++)
		if (absval(r, i) > absval(r, m))
			m = i;
	double y[5], y0 = absval(r, m);
	if (m < 2 || m + 2 >= r->nrows)
		return y0;
	double h = row_t(r, m + 1) - row_t(r, m);
	for (int k = -2; k <= 2; k++) {
		double hk = row_t(r, m + k + (k < 0)) - row_t(r, m + k - (k > 0));
		if (k != 0 && !(fabs(hk - h) <= 1e-6 * h))
			return y0;
		y[k + 2] = absval(r, m + k);
	}
	/* p(s) = sum a_k s^k through (s, y) at s = -2..2 (s in steps h) */
	double a1 = (y[0] - 8 * y[1] + 8 * y[3] - y[4]) / 12;
	double a2 = (-y[0] + 16 * y[1] - 30 * y[2] + 16 * y[3] - y[4]) / 24;
	double a3 = (-y[0] + 2 * y[1] - 2 * y[3] + y[4]) / 12;
	double a4 = (y[0] - 4 * y[1] + 6 * y[2] - 4 * y[3] + y[4]) / 24;
	if (!(a2 < 0))
		return y0;
	double s = -a1 / (2 * a2);   /* the parabola's vertex, then Newton on p' = 0 */
	for (int it = 0; it < SH_PEAK_NEWTON && fabs(s) <= 1; it++) {
		double d1 = a1 + s * (2 * a2 + s * (3 * a3 + 4 * a4 * s));
		double d2 = 2 * a2 + s * (6 * a3 + 12 * a4 * s);
		if (!(d2 < 0))
			return y0;
		s -= d1 / d2;
	}
	if (!(fabs(s) <= 1))
		return y0;
	double p = y[2] + s * (a1 + s * (a2 + s * (a3 + s * a4)));
	return p > y0 ? p : y0;
}

int sh_steady_check(sh_steady *s, const sh_run *r)
{
	/* the period ends at row e (the first at or past t_next); it is taken
	   two rows later, so that rows e + 1, e + 2 are there for the quartic */
	long e = r->nrows - 3;
	if (e < 0 || row_t(r, e) < s->t_next - 1e-9 * s->T)
		return 0;
	double p = period_peak(r, s->row0, e);
	s->row0 = e;
	s->periods++;
	s->t_next = s->t0 + (s->periods + 1) * s->T;
	if (s->prev >= 0) {
		double d = fabs(p - s->prev);
		s->change = p > 0 ? d / p : (d > 0 ? INFINITY : 0);
		s->below = s->change < s->tol ? s->below + 1 : 0;
	}
	s->prev = p;
	return s->below >= SH_STEADY_RUNS;
}
