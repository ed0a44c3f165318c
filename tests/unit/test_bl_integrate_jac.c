/* test_bl_integrate_jac.c: the analytic Jacobian (friction included) against
 * central differences of the right-hand side at states on both sides of
 * -c_r and +c_r, and the reduced Newton solve against the unreduced system
 * (I - gamma J) x = b. */
#include "tlib.h"
#include "tsys5.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include <math.h>
#include <stdio.h>

enum { N5 = 5, Y5 = 10 };

/* a state whose contact 0 slips at c0 (contact 1 at c1) */
static void make_state(double c0, double c1, double *y)
{
	double q[N5] = { 1e-4, -2e-3, -8e-5, 1e-3, 3e-5 };
	for (int i = 0; i < N5; i++) y[i] = q[i];
	/* u: phi1 = 0.5, phi3 = -0.3, e = 0.1; v0, v2 set to give c0, c1 */
	double ue = 0.1, p1 = 0.5, p3 = -0.3;
	y[5 + 1] = p1; y[5 + 3] = p3; y[5 + 4] = ue;
	y[5 + 0] = c0 - 0.02 * p1 + ue;
	y[5 + 2] = c1 + 0.02 * p3 + ue;
}


int main(void)
{
	bl_law law;
	bl_err e;
	bl_law_paper(&law, 0.6, 0.3, 2.0, 1e-3, &e);
	bl_system *s = tsys5_new(&law, 5.66, 15.0);
	bl_ode *ode = bl_ode_new(s, &e);
	CHECK(ode != NULL, "bl_ode_new on the 5-dof system");
	/* slips on both sides of both kinks, and far out */
	double cs[][2] = { { 5e-4, -5e-4 }, { 2e-3, -2e-3 }, { -1.5e-3, 9e-4 }, { 0.3, -0.8 }, { -0.999e-3, 1.001e-3 } };
	for (int k = 0; k < 5; k++) {
		double y[Y5], Jv[Y5], fd[Y5], yp[Y5], ym[Y5], fp[Y5], fm[Y5];
		make_state(cs[k][0], cs[k][1], y);
		for (int dir = 0; dir < Y5; dir++) {
			double v[Y5] = { 0 };
			v[dir] = 1.0;
			/* step small against the distance of each slip to its kink */
			double h = (dir < N5) ? 1e-7 : 1e-8;
			for (int i = 0; i < Y5; i++) { yp[i] = y[i] + h * v[i]; ym[i] = y[i] - h * v[i]; }
			bl_ode_rhs(ode, 0.01, yp, fp);
			bl_ode_rhs(ode, 0.01, ym, fm);
			for (int i = 0; i < Y5; i++) fd[i] = (fp[i] - fm[i]) / (2 * h);
			bl_ode_jac_times(ode, 0.01, y, v, Jv);
			char nm[160];
			snprintf(nm, sizeof nm, "Jacobian column %d = FD at slips (%g, %g)", dir, cs[k][0], cs[k][1]);
			double r = tlib_relmax(Jv, fd, Y5);
			tlib_check(r < 1e-6, nm, "relative difference %.3g", r);
		}
	}
	/* the friction part is really in: without it the FD column of u_0 differs */
	{
		double y[Y5], v[Y5] = { 0 }, Jv[Y5], Jn[Y5];
		make_state(5e-4, -5e-4, y);
		v[5] = 1.0;
		bl_ode_jac_times(ode, 0.0, y, v, Jv);
		bl_law none;
		bl_law_none(&none);
		bl_system *s0 = tsys5_new(&none, 5.66, 15.0);
		bl_ode *o0 = bl_ode_new(s0, &e);
		bl_ode_jac_times(o0, 0.0, y, v, Jn);
		CHECK(tlib_relmax(Jv, Jn, Y5) > 1e-2, "Jacobian: friction derivative N mu'(c) w w^T contributes in micro-slip");
		bl_ode_free(o0);
		tsys_free(s0);
	}
	/* Newton solve: x - gamma J x = b */
	double gammas[] = { 1e-6, 1e-4, 3e-3 };
	for (int g = 0; g < 3; g++)
		for (int k = 0; k < 2; k++) {
			double y[Y5], b[Y5], x[Y5], Jx[Y5], r[Y5];
			make_state(cs[k][0], cs[k][1], y);
			for (int i = 0; i < Y5; i++) b[i] = sin(1.0 + 3.0 * i) * (i < N5 ? 1e-4 : 1e-1);
			int ok = bl_ode_newton_setup(ode, gammas[g], y, &e) == 0 && bl_ode_newton_solve(ode, b, x) == 0;
			bl_ode_jac_times(ode, 0.0, y, x, Jx);
			for (int i = 0; i < Y5; i++) r[i] = x[i] - gammas[g] * Jx[i];
			char nm[160];
			snprintf(nm, sizeof nm, "Newton solve: (I - gamma J) x = b at gamma %g, slips (%g, %g)", gammas[g], cs[k][0], cs[k][1]);
			double d = tlib_relmax(r, b, Y5);
			tlib_check(ok && d < 1e-10, nm, "ok %d, relative residual %.3g", ok, d);
		}
	bl_ode_free(ode);
	tsys_free(s);
	return tlib_done();
}
