/* test_bl_contact_elastic.c: the elastic contact (bl_contact with kt > 0,
 * the contact-stiffness extension) against its analytic solution and its
 * Jacobian against differences.
 *
 * Bristle at constant slip: a contact to ground on a body so heavy that
 * its velocity c stays constant. With g = N s(c) constant,
 *   z' = c - kt |c| z / g,  z(0) = 0  =>  z(t) = sign(c) (g / kt) (1 - e^{-kt |c| t / g}),
 * so F_t = kt z rises to N s(c) sign(c), law (31)'s force beyond c_r. The
 * energy: stored 1/2 kt z^2 (in epot), dissipated
 *   int kt^2 |c| z^2 / g dt = int F_t c dt - 1/2 kt z^2,
 * both from the closed form here.
 * Jacobian: bl_ode_jac_times against central differences of bl_ode_rhs on
 * the reference couple with elastic contacts, at states sliding both ways
 * and nearly at rest; the Newton solve against (I - gamma J) x = b.
 */
#include "tlib.h"
#include "tsys.h"
#include "bl_extension.h"
#include "bl_friction.h"
#include "bl_integrate.h"
#include "bl_model.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

typedef struct brec {
	double c, g, kt, N;
	double zerr, ferr, eerr, derr, scale;
	long n;
} brec;

static int on_bristle(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	brec *r = ctx;
	(void)q;
	double a = fabs(r->c), sg = r->c > 0 ? 1 : -1;
	double z = sg * r->g / r->kt * (1 - exp(-r->kt * a * t / r->g));
	double Es = 0.5 * r->kt * z * z;
	double work = r->g * a * (t - r->g / (r->kt * a) * (1 - exp(-r->kt * a * t / r->g)));
	r->zerr = fmax(r->zerr, fabs(qd[1] - z) / (r->g / r->kt));
	r->ferr = fmax(r->ferr, fabs(in->ftan[0] - r->kt * qd[1]) / r->g);
	/* kinetic energy of the body changes by -work: compare what the
	   integrator books as stored (epot) and dissipated (fric) */
	r->eerr = fmax(r->eerr, fabs(in->energy.pot - Es) / r->g / (r->g / r->kt));
	r->derr = fmax(r->derr, fabs(in->energy.fric - (work - Es)) / fmax(work, r->g * r->g / r->kt));
	r->n++;
	return 0;
}

static void test_constant_slip(const bl_law *law, double c, const char *what)
{
	double Mbig = 1e9, kt = 1e5, N = 10;
	double M[4] = { Mbig, 0, 0, kt }, Z[4] = { 0 };
	bl_contact ct;
	memset(&ct, 0, sizeof ct);
	ct.dof_v = 0, ct.dof_phi = -1, ct.dof_e = -1, ct.normal = N, ct.law = law, ct.side = 'A';
	ct.kt = kt, ct.dof_z = 1;
	bl_system *s = tsys_new(2, M, Z, NULL, Z, 1, &ct, 0, NULL);
	brec r = { .c = c, .kt = kt, .N = N };
	r.g = N * law->slide(law, c, NULL);
	double qd0[2] = { c, 0 };
	bl_run_opts o;
	bl_run_result res;
	bl_err e = { "" };
	bl_run_opts_default(&o);
	o.rtol = 1e-9;
	o.atol = 1e-14;
	o.atol_v = 1e-14;
	o.t1 = 20 * r.g / (kt * fabs(c));
	o.dt_out = o.t1 / 200;
	o.qd0 = qd0;
	int rc = bl_integrate(s, &o, on_bristle, &r, &res, &e);
	char nm[200];
	snprintf(nm, sizeof nm, "%s, c = %g m/s: runs", what, c);
	tlib_check(rc == 0 && res.status == BL_RUN_DONE && r.n == 201, nm, "%s", e.msg);
	printf("# %s, c = %g: g = %.6g N; max |z - z_exact| / (g/kt) %.3g, |F_t - kt z| / g %.3g, epot %.3g, fric %.3g\n",
	       what, c, r.g, r.zerr, r.ferr, r.eerr, r.derr);
	snprintf(nm, sizeof nm, "%s, c = %g: z(t) = sign(c) g/kt (1 - exp(-kt |c| t / g)), F_t -> N s(c) = %.4g N",
		 what, c, r.g);
	tlib_check(r.zerr < 1e-6 && r.ferr < 1e-12, nm, "z error %.3g, F_t %.3g", r.zerr, r.ferr);
	snprintf(nm, sizeof nm, "%s, c = %g: epot = 1/2 kt z^2, fric = int F_t c dt - 1/2 kt z^2 (closed forms)",
		 what, c);
	tlib_check(r.eerr < 1e-6 && r.derr < 1e-6, nm, "epot %.3g, fric %.3g", r.eerr, r.derr);
	tsys_free(s);
}

/* ---- Jacobian ---- */
/* A state of the couple: small displacements, velocities that give contact
 * A the slip cA (and B about -cA / 2), bristles at fractions of g / kt. */
static void couple_state(const bl_system *s, double cA, double zf, double *y)
{
	int64_t n = s->n;
	for (int64_t i = 0; i < n; i++) {
		y[i] = 1e-5 * sin(1.0 + i);
		y[n + i] = 1e-3 * cos(2.0 + 0.7 * i);
	}
	const bl_contact *A = &s->contacts[0], *B = &s->contacts[1];
	double ue = y[n + A->dof_e];
	y[n + A->dof_v] = cA - A->arm * y[n + A->dof_phi] + ue;
	y[n + B->dof_v] = -0.5 * cA - B->arm * y[n + B->dof_phi] + ue;
	double g = A->normal * A->law->slide(A->law, 0, NULL);
	y[n + A->dof_z] = zf * g / A->kt;
	y[n + B->dof_z] = -0.6 * zf * g / B->kt;
}

static void test_jacobian(void)
{
	bl_err e = { "" };
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	m->fric[0].Fp = 10.0;
	const bl_extension *x = bl_extension_find("contact-stiffness");
	double p[BL_EXT_MAXP];
	bl_extension_defaults(x, p);
	bl_extension_apply(x, m, p, &e);
	bl_system *s = bl_assemble(m, &e);
	bl_ode *ode = s ? bl_ode_new(s, &e) : NULL;
	if (!tlib_check(ode != NULL, "elastic contacts: the couple assembles", "%s", e.msg))
		return;
	int64_t n = s->n, N2 = 2 * n;
	double *y = malloc(6 * (size_t)N2 * sizeof *y), *Jv = y + N2, *fd = Jv + N2, *yp = fd + N2, *fp = yp + N2,
	       *fm = fp + N2;
	double cs[][2] = { { 0.3, 0.5 }, { -0.3, -0.8 }, { 2e-4, 0.9 }, { -5e-5, 0.1 } };
	for (int k = 0; k < 4; k++) {
		couple_state(s, cs[k][0], cs[k][1], y);
		double worst = 0;
		int64_t wdir = -1;
		for (int64_t dir = 0; dir < N2; dir++) {
			/* a step far below the slip on the contacts' own
			   velocities (no kink crossed), 1e-7 elsewhere */
			double h = dir < n ? 1e-8 : 1e-7;
			for (int c = 0; c < 2; c++) {
				const bl_contact *X = &s->contacts[c];
				if (dir == n + X->dof_v || dir == n + X->dof_phi || dir == n + X->dof_e)
					h = fmin(h, 1e-3 * fabs(cs[k][0]));
			}
			memcpy(yp, y, (size_t)N2 * sizeof *y);
			yp[dir] = y[dir] + h;
			bl_ode_rhs(ode, 0.0, yp, fp);
			yp[dir] = y[dir] - h;
			bl_ode_rhs(ode, 0.0, yp, fm);
			for (int64_t i = 0; i < N2; i++)
				fd[i] = (fp[i] - fm[i]) / (2 * h);
			memset(yp, 0, (size_t)N2 * sizeof *y);
			yp[dir] = 1.0;
			bl_ode_jac_times(ode, 0.0, y, yp, Jv);
			double r = tlib_relmax(Jv, fd, N2);
			if (r > worst)
				worst = r, wdir = dir;
		}
		char nm[200];
		snprintf(nm, sizeof nm, "elastic contacts: all %lld Jacobian columns = central differences (slip A %g m/s, "
			 "z_A = %g g/kt)", (long long)N2, cs[k][0], cs[k][1]);
		tlib_check(worst < 1e-5, nm, "worst column %lld: relative difference %.3g", (long long)wdir, worst);
	}
	/* the bristle rows are really in: the z_A column differs from a rigid contact's */
	{
		int64_t dz = s->contacts[0].dof_z;
		memset(yp, 0, (size_t)N2 * sizeof *y);
		yp[n + dz] = 1.0;
		couple_state(s, 0.3, 0.5, y);
		bl_ode_jac_times(ode, 0.0, y, yp, Jv);
		CHECK(fabs(Jv[n + s->contacts[0].dof_v]) > 0 && fabs(Jv[n + dz]) > 0,
		      "elastic contacts: z_A acts on the shroud (F_t = kt z) and relaxes itself (kt^2 |c| / g)");
	}
	double gammas[] = { 1e-6, 1e-4, 3e-3 };
	for (int g = 0; g < 3; g++) {
		double *b = fd, *xs = fp, *r = fm;
		couple_state(s, 0.3, 0.5, y);
		for (int64_t i = 0; i < N2; i++)
			b[i] = sin(1.0 + 3.0 * i) * (i < n ? 1e-4 : 1e-1);
		int ok = bl_ode_newton_setup(ode, gammas[g], y, &e) == 0 && bl_ode_newton_solve(ode, b, xs) == 0;
		bl_ode_jac_times(ode, 0.0, y, xs, Jv);
		for (int64_t i = 0; i < N2; i++)
			r[i] = xs[i] - gammas[g] * Jv[i];
		char nm[160];
		snprintf(nm, sizeof nm, "elastic contacts: Newton solve (I - gamma J) x = b at gamma %g", gammas[g]);
		double d = tlib_relmax(r, b, N2);
		tlib_check(ok && d < 1e-7, nm, "ok %d, relative residual %.3g", ok, d);
	}
	free(y);
	bl_ode_free(ode);
	bl_system_free(s);
	bl_model_free(m);
}

/* Refused: an elastic contact without a friction limit. */
static void test_refused(void)
{
	bl_err e = { "" };
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	m->fric[0].kt = 1e5;
	bl_system *s = bl_assemble(m, &e);
	CHECK(!s && strstr(e.msg, "needs a normal force") && strstr(e.msg, "F_p"),
	      "elastic contact at rest without a pull (N = 0): refused, naming F_p");
	bl_system_free(s);
	m->fric[0].Fp = 10;
	bl_law_paper(&m->fric[0].law, 0, 0, 2, 1e-3, &e);
	s = bl_assemble(m, &e);
	CHECK(!s && strstr(e.msg, "no friction at rest"), "elastic contact with f_s = f_d = 0: refused");
	bl_system_free(s);
	bl_model_free(m);
}

int main(void)
{
	bl_law paper, coul;
	bl_err e;
	bl_law_paper(&paper, 0.6, 0.3, 2.0, 1e-3, &e);
	bl_law_coulomb(&coul, 0.4, 1e-3, &e);
	test_constant_slip(&paper, 0.5, "bristle, law (31)");
	test_constant_slip(&paper, -0.05, "bristle, law (31)");
	test_constant_slip(&coul, 0.2, "bristle, Coulomb law");
	test_jacobian();
	test_refused();
	return tlib_done();
}
