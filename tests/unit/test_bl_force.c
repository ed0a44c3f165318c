/* test_bl_force.c: harmonic values, pulse on/off at the edges, the sequence
 * of edges, table interpolation, switch-off. */
#include "tlib.h"
#include "bl_integrate.h"
#include <math.h>
#include <string.h>

int main(void)
{
	bl_force f;
	memset(&f, 0, sizeof f);
	f.kind = BL_FORCE_HARMONIC;
	f.F0 = 15; f.freq = 131.65; f.phase = M_PI; f.t_off = INFINITY;
	tlib_close(bl_force_eval(&f, 0.001), 15 * sin(2 * M_PI * 131.65 * 0.001 - M_PI), 1e-14, 1e-14, "harmonic: value with phase");
	tlib_close(bl_force_eval(&f, 0.0), 0.0, 0, 1e-13, "harmonic: 0 at t = 0");
	CHECK(isinf(bl_force_next_edge(&f, 0.3)), "harmonic: no edges");
	f.t_off = 0.5;
	CHECK(bl_force_eval(&f, 0.5) == 0.0 && bl_force_eval(&f, 0.6) == 0.0, "harmonic: 0 from t_off on");
	CHECK(bl_force_eval(&f, 0.4999) != 0.0, "harmonic: on before t_off");
	tlib_close(bl_force_next_edge(&f, 0.1), 0.5, 0, 0, "harmonic: t_off is an edge");
	CHECK(isinf(bl_force_next_edge(&f, 0.5)), "harmonic: no edge after t_off");
	tlib_close(bl_force_eval_piece(&f, 0.5, 0.49), 15 * sin(2 * M_PI * 131.65 * 0.5 - M_PI), 1e-12, 1e-12,
		   "harmonic: piece before t_off evaluated at t_off gives the left limit");

	/* pulses: T = 30/394.95, tau = 0.00566, delay 0.00253 */
	memset(&f, 0, sizeof f);
	f.kind = BL_FORCE_PULSES;
	f.F0 = 15; f.period = 30 / 394.95; f.tau = 0.00566; f.delay = 0.00253; f.t_off = INFINITY;
	double T = f.period;
	CHECK(bl_force_eval(&f, 0.0) == 0.0, "pulses: off before the delay");
	CHECK(bl_force_eval(&f, 0.00253) == 15.0, "pulses: on at the start edge (closed)");
	CHECK(bl_force_eval(&f, 0.00253 + 0.00566) == 0.0, "pulses: off at the end edge (open)");
	CHECK(bl_force_eval(&f, 0.00253 + 0.00565) == 15.0, "pulses: on just before the end");
	CHECK(bl_force_eval(&f, 3 * T + 0.00253) == 15.0, "pulses: pulse 3 on at its start");
	CHECK(bl_force_eval(&f, 3 * T + 0.00253 - 1e-9) == 0.0, "pulses: off just before pulse 3");
	CHECK(bl_force_eval(&f, 3 * T + 0.004) == 15.0, "pulses: pulse 3 on inside");
	/* edge sequence */
	double want[] = { 0.00253, 0.00253 + 0.00566, T + 0.00253, T + 0.00253 + 0.00566,
			  2 * T + 0.00253, 2 * T + 0.00253 + 0.00566 };
	double t = 0.0;
	int ok = 1;
	for (int k = 0; k < 6; k++) {
		t = bl_force_next_edge(&f, t);
		if (fabs(t - want[k]) > 1e-15) ok = 0;
	}
	CHECK(ok, "pulses: next_edge walks start, end, start, end ...");
	/* 1000 edges later, still on the grid */
	t = 0.0;
	for (int k = 0; k < 1000; k++) t = bl_force_next_edge(&f, t);
	tlib_close(t, 499 * T + 0.00253 + 0.00566, 1e-13, 0, "pulses: 1000th edge");
	f.t_off = 1.0;
	double last = 0; t = 0.0;
	while (isfinite(t)) { last = t; t = bl_force_next_edge(&f, t); }
	tlib_close(last, 1.0, 0, 0, "pulses: last edge is t_off");
	CHECK(bl_force_eval(&f, 13 * T + 0.004) == 15.0, "pulses: pulse 13 on before t_off");
	CHECK(bl_force_eval(&f, 14 * T + 0.004) == 0.0, "pulses: off after t_off");
	CHECK(bl_force_eval_piece(&f, f.delay + f.tau, f.delay + 0.5 * f.tau) == 15.0,
	      "pulses: piece inside the pulse evaluated at its end is still on");

	/* table */
	double tt[] = { 0.1, 0.2, 0.4 }, ff[] = { 1.0, 3.0, -1.0 };
	memset(&f, 0, sizeof f);
	f.kind = BL_FORCE_TABLE;
	f.ntab = 3; f.tab_t = tt; f.tab_f = ff; f.t_off = INFINITY;
	CHECK(bl_force_eval(&f, 0.05) == 0.0, "table: 0 before");
	tlib_close(bl_force_eval(&f, 0.15), 2.0, 1e-14, 0, "table: interpolates");
	tlib_close(bl_force_eval(&f, 0.3), 1.0, 1e-14, 0, "table: interpolates 2");
	CHECK(bl_force_eval(&f, 0.4) == 0.0, "table: 0 from the last sample on");
	tlib_close(bl_force_next_edge(&f, 0.0), 0.1, 0, 0, "table: start is an edge");
	tlib_close(bl_force_next_edge(&f, 0.1), 0.2, 0, 0, "table: a knot (a kink) is an edge");
	tlib_close(bl_force_next_edge(&f, 0.2), 0.4, 0, 0, "table: end is an edge");
	return tlib_done();
}
