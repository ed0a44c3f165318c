/* test_bl_friction.c: the friction laws against hand-computed values, their
 * derivatives against finite differences, oddness, mu c >= 0, and the
 * parameter checks. */
#include "tlib.h"
#include "bl_friction.h"
#include <math.h>
#include <string.h>

static double mu(const bl_law *l, double c) { return l->mu(l, c, NULL); }
static double dmu(const bl_law *l, double c) { double d; l->mu(l, c, &d); return d; }

static void check_derivative(const bl_law *l, const double *cs, int nc, const char *name)
{
	char nm[128];
	for (int k = 0; k < nc; k++) {
		double c = cs[k], h = 1e-6 * (fabs(c) > 1e-3 ? fabs(c) : 1e-3);
		double fd = (mu(l, c + h) - mu(l, c - h)) / (2 * h);
		snprintf(nm, sizeof nm, "%s: dmu/dc = central FD at c = %g", name, c);
		tlib_close(dmu(l, c), fd, 1e-6, 1e-9, nm);
	}
}

static void check_kinks_one_sided(const bl_law *l, const char *name)
{
	char nm[128];
	for (int k = 0; k < l->nkinks; k++) {
		double c = l->kinks[k], h = 1e-9;
		double right = (mu(l, c + h) - mu(l, c)) / h;
		double left = (mu(l, c) - mu(l, c - h)) / h;
		snprintf(nm, sizeof nm, "%s: right derivative at kink %g", name, c);
		tlib_close(dmu(l, c), right, 1e-5, 1e-6, nm);
		snprintf(nm, sizeof nm, "%s: just left of kink %g gives the left branch", name, c);
		tlib_close(dmu(l, c - 1e-7), left, 1e-4, 1e-6, nm);
	}
}

static void check_odd_dissipative(const bl_law *l, const char *name)
{
	int odd = 1, diss = 1;
	for (int k = -2000; k <= 2000; k++) {
		double c = k * 1e-3 * (k % 3 ? 1e-2 : 1.0);
		if (fabs(mu(l, c) + mu(l, -c)) > 1e-15) odd = 0;
		if (mu(l, c) * c < 0) diss = 0;
	}
	char nm[128];
	snprintf(nm, sizeof nm, "%s: odd", name);
	CHECK(odd, nm);
	snprintf(nm, sizeof nm, "%s: mu(c) c >= 0", name);
	CHECK(diss, nm);
}

int main(void)
{
	bl_law l;
	bl_err e;

	/* law (31), reference parameters */
	CHECK(bl_law_paper(&l, 0.6, 0.3, 2.0, 1e-3, &e) == 0, "paper: reference parameters accepted");
	CHECK_STR(l.name, "paper", "paper: name");
	double Fr = 0.3 + 0.3 * exp(-2.0 * 1e-3);
	tlib_close(mu(&l, 0.0), 0.0, 0, 1e-18, "paper: mu(0) = 0");
	tlib_close(mu(&l, 5e-4), Fr * 0.5, 1e-14, 0, "paper: micro-slip mu(c_r/2) = F_r/2");
	tlib_close(mu(&l, 1e-3), Fr, 1e-14, 0, "paper: mu(c_r) = F_r");
	tlib_close(mu(&l, 0.5), 0.3 + 0.3 * exp(-1.0), 1e-14, 0, "paper: mu(0.5) = 0.3 + 0.3 e^-1");
	tlib_close(mu(&l, -2.0), -(0.3 + 0.3 * exp(-4.0)), 1e-14, 0, "paper: mu(-2) = -(0.3 + 0.3 e^-4)");
	tlib_close(dmu(&l, 0.5), -2.0 * 0.3 * exp(-1.0), 1e-14, 0, "paper: dmu(0.5) = -d (f_s - f_d) e^-1");
	tlib_close(dmu(&l, -0.5), -2.0 * 0.3 * exp(-1.0), 1e-14, 0, "paper: dmu(-0.5) (even derivative)");
	tlib_close(dmu(&l, 2e-4), Fr / 1e-3, 1e-14, 0, "paper: dmu inside = F_r / c_r");
	CHECK(l.nkinks == 2 && l.kinks[0] == -1e-3 && l.kinks[1] == 1e-3, "paper: kinks at -c_r, +c_r");
	/* continuity at the kinks */
	tlib_close(mu(&l, 1e-3 + 1e-12), mu(&l, 1e-3), 1e-8, 0, "paper: continuous at +c_r");
	double cs[] = { -1.5, -0.02, -5e-4, 1e-5, 3e-4, 0.0025, 0.7, 3.0 };
	check_derivative(&l, cs, 8, "paper");
	check_kinks_one_sided(&l, "paper");
	check_odd_dissipative(&l, "paper");
	/* d = 50 */
	CHECK(bl_law_paper(&l, 0.6, 0.3, 50.0, 1e-3, &e) == 0, "paper d=50: accepted");
	tlib_close(mu(&l, 0.1), 0.3 + 0.3 * exp(-5.0), 1e-14, 0, "paper d=50: mu(0.1)");
	check_derivative(&l, cs, 8, "paper d=50");

	/* parameter checks */
	CHECK(bl_law_paper(&l, 0.6, 0.3, 2.0, 0.0, &e) < 0 && strstr(e.msg, "c_r"), "paper: rejects c_r = 0");
	CHECK(bl_law_paper(&l, 0.2, 0.3, 2.0, 1e-3, &e) < 0 && strstr(e.msg, "f_s"), "paper: rejects f_s < f_d");
	CHECK(bl_law_paper(&l, 0.6, -0.1, 2.0, 1e-3, &e) < 0 && strstr(e.msg, "f_d"), "paper: rejects f_d < 0");
	CHECK(bl_law_paper(&l, 0.6, 0.3, -1.0, 1e-3, &e) < 0 && strstr(e.msg, "d ="), "paper: rejects d < 0");
	CHECK(bl_law_paper(&l, NAN, 0.3, 2.0, 1e-3, &e) < 0, "paper: rejects NaN");
	CHECK(bl_law_paper(&l, 0.0, 0.0, 2.0, 1e-3, &e) == 0 && mu(&l, 0.3) == 0.0, "paper: f_s = f_d = 0 gives no friction");

	/* tanh */
	CHECK(bl_law_tanh(&l, 0.3, 1e-3, &e) == 0, "tanh: accepted");
	tlib_close(mu(&l, 1e-3), 0.3 * tanh(1.0), 1e-14, 0, "tanh: mu(c_eps) = f tanh 1");
	tlib_close(dmu(&l, 0.0), 300.0, 1e-14, 0, "tanh: dmu(0) = f / c_eps");
	CHECK(l.nkinks == 0, "tanh: no kinks");
	check_derivative(&l, cs, 8, "tanh");
	check_odd_dissipative(&l, "tanh");
	CHECK(bl_law_tanh(&l, 0.3, 0.0, &e) < 0 && strstr(e.msg, "c_eps"), "tanh: rejects c_eps = 0");
	CHECK(bl_law_tanh(&l, -0.3, 1e-3, &e) < 0, "tanh: rejects f < 0");

	/* Coulomb */
	CHECK(bl_law_coulomb(&l, 0.4, 1e-4, &e) == 0, "coulomb: accepted");
	tlib_close(mu(&l, 5e-5), 0.2, 1e-14, 0, "coulomb: mu(eps/2) = f/2");
	tlib_close(mu(&l, -3.0), -0.4, 1e-14, 0, "coulomb: mu(-3) = -f");
	tlib_close(dmu(&l, 0.1), 0.0, 0, 1e-18, "coulomb: dmu outside = 0");
	double cs2[] = { -0.5, -5e-5, 2e-5, 0.01 };
	check_derivative(&l, cs2, 4, "coulomb");
	check_kinks_one_sided(&l, "coulomb");
	check_odd_dissipative(&l, "coulomb");
	CHECK(bl_law_coulomb(&l, 0.4, -1.0, &e) < 0 && strstr(e.msg, "eps"), "coulomb: rejects eps < 0");

	/* none */
	bl_law_none(&l);
	CHECK(mu(&l, 1.0) == 0.0 && dmu(&l, 1.0) == 0.0 && l.nkinks == 0, "none: mu = 0");
	return tlib_done();
}
