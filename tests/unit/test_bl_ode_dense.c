/* test_bl_ode_dense.c: the right-hand side and the energy rates of the
 * first-order form against values formed here from the matrices, on the
 * couple (31 dofs: the dense operator of bl_dense.c) and on a couple of
 * 20 elements a blade (above BLI_DENSE_MAX: the sparse path):
 *   q' = u exactly, and M u' = f(t) + f_fric(u) - (B + G) u - K q, the
 *   residual taken with M (a product, not a solve) and the loads summed
 *   here from the law mu(c) and the force f(t);
 *   bl_ode_power = (f.u, u^T B u, sum N mu(c) c) formed here, equal after a
 *   rhs at the same state (the kept rates) and at another state (they
 *   must not be reused there), and to a fresh bl_ode that saw no rhs.
 * States: slips in the micro-slip band and outside it, both signs. */
#include "tlib.h"
#include "bl_model.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static bl_system *couple(int nel)
{
	bl_err e;
	bl_model *m = bl_model_reference(2, 0, nel, &e);
	if (!m) { fprintf(stderr, "%s\n", e.msg); exit(1); }
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 131.65;
	for (int k = 0; k < m->nfric; k++)
		bl_law_paper(&m->fric[k].law, 0.6, 0.3, 2.0, 1e-3, &e);
	bl_system *s = bl_assemble(m, &e);
	bl_model_free(m);
	if (!s) { fprintf(stderr, "%s\n", e.msg); exit(1); }
	return s;
}

/* slip of contact X at u, c = u_v + arm u_phi - u_e */
static double slip(const bl_contact *c, const double *u)
{
	double v = 0;
	if (c->dof_v >= 0) v += u[c->dof_v];
	if (c->dof_phi >= 0) v += c->arm * u[c->dof_phi];
	if (c->dof_e >= 0) v -= u[c->dof_e];
	return v;
}

/* a state: smooth q, u, then u_v of each contact's blade set so the
 * contact slips at cs[k] */
static void make_state(const bl_system *s, const double *cs, double *y)
{
	int64_t n = s->n;
	for (int64_t i = 0; i < n; i++) {
		y[i] = 1e-4 * sin(0.7 + 1.3 * (double)i);
		y[n + i] = 0.05 * cos(0.2 + 0.9 * (double)i);
	}
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *c = &s->contacts[k];
		y[n + c->dof_v] += cs[k] - slip(c, y + n);
	}
}

/* r = f(t) + f_fric(u) - (B + G) u - K q from the matrices and the law */
static void residual(const bl_system *s, double t, const double *y, double *r)
{
	int64_t n = s->n;
	memset(r, 0, (size_t)n * sizeof(double));
	for (int k = 0; k < s->nforces; k++)
		r[s->forces[k].dof] += bl_force_eval(&s->forces[k], t);
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *c = &s->contacts[k];
		double F = c->normal * c->law->mu(c->law, slip(c, y + n), NULL);
		r[c->dof_v] -= F;
		r[c->dof_phi] -= c->arm * F;
		r[c->dof_e] += F;
	}
	bl_csc_gaxpy(s->B, -1.0, y + n, r);
	if (s->G) bl_csc_gaxpy(s->G, -1.0, y + n, r);
	bl_csc_gaxpy(s->K, -1.0, y, r);
}

static void check_rhs(const bl_system *s, const char *name)
{
	bl_err e;
	int64_t n = s->n;
	bl_ode *ode = bl_ode_new(s, &e), *fresh = bl_ode_new(s, &e);
	double *y = malloc((size_t)(4 * n) * sizeof(double)), *yd = malloc((size_t)(2 * n) * sizeof(double));
	double *r = malloc((size_t)n * sizeof(double)), *mr = calloc((size_t)n, sizeof(double));
	double *bu = malloc((size_t)n * sizeof(double));
	double cs[][2] = { { 5e-4, -2e-4 }, { 0.4, -1.2 }, { -3e-3, 9e-4 } };
	for (int k = 0; k < 3; k++) {
		char nm[200];
		double t = 0.0123 * (k + 1), *y2 = y + 2 * n;
		make_state(s, cs[k], y);
		int rc = bl_ode_rhs(ode, t, y, yd);
		residual(s, t, y, r);
		memset(mr, 0, (size_t)n * sizeof(double));
		bl_csc_gaxpy(s->M, 1.0, yd + n, mr);
		snprintf(nm, sizeof nm, "%s: M u' = f + f_fric - (B+G) u - K q at slips (%g, %g)", name, cs[k][0], cs[k][1]);
		double d = tlib_relmax(mr, r, n);
		tlib_check(rc == 0 && d < 1e-10, nm, "rc %d, relative residual %.3g", rc, d);
		snprintf(nm, sizeof nm, "%s: q' = u at slips (%g, %g)", name, cs[k][0], cs[k][1]);
		CHECK(memcmp(yd, y + n, (size_t)n * sizeof(double)) == 0, nm);
		/* energy rates: formed here, kept, another state, a fresh ode */
		double want[3] = { 0, 0, 0 }, kept[3], other[3], new_[3], ref2[3];
		for (int f = 0; f < s->nforces; f++)
			want[0] += bl_force_eval(&s->forces[f], t) * y[n + s->forces[f].dof];
		memset(bu, 0, (size_t)n * sizeof(double));
		bl_csc_gaxpy(s->B, 1.0, y + n, bu);
		for (int64_t i = 0; i < n; i++) want[1] += bu[i] * y[n + i];
		for (int c = 0; c < s->ncontacts; c++) {
			const bl_contact *ct = &s->contacts[c];
			double v = slip(ct, y + n);
			want[2] += ct->normal * ct->law->mu(ct->law, v, NULL) * v;
		}
		bl_ode_power(ode, t, y, kept);
		snprintf(nm, sizeof nm, "%s: energy rates after the rhs at slips (%g, %g)", name, cs[k][0], cs[k][1]);
		d = tlib_relmax(kept, want, 3);
		tlib_check(d < 1e-12, nm, "relative difference %.3g", d);
		make_state(s, cs[(k + 1) % 3], y2);
		bl_ode_power(ode, t, y2, other);
		bl_ode_power(fresh, t, y2, ref2);
		bl_ode_power(fresh, t, y, new_);
		snprintf(nm, sizeof nm, "%s: energy rates at another state are not the kept ones", name);
		CHECK(memcmp(other, ref2, sizeof other) == 0 && memcmp(kept, new_, sizeof kept) == 0, nm);
	}
	free(y); free(yd); free(r); free(mr); free(bu);
	bl_ode_free(ode);
	bl_ode_free(fresh);
}

int main(void)
{
	bl_system *s = couple(5), *s20 = couple(20);
	tlib_check(s->n <= 96 && s20->n > 96, "the couples straddle the dense limit", "n = %lld and %lld",
		   (long long)s->n, (long long)s20->n);
	check_rhs(s, "couple, 5 elements (dense)");
	check_rhs(s20, "couple, 20 elements (sparse)");
	bl_system_free(s);
	bl_system_free(s20);
	return tlib_done();
}
