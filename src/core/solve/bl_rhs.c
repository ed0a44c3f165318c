/* bl_rhs.c: the first-order form y = [q; u] of the system and its
 * right-hand side,
 *   q' = u,
 *   u' = M^{-1} r,  r = f(t) + f_fric(u) - (B + G) u - K q,
 * with f_fric = -sum_X N_X mu(c_X) w_X (MODEL.md section 5: -F_t on v_s,
 * -arm F_t on phi_s, +F_t on v_e), and for an elastic contact F_t = kt z
 * with its bristle's row kt z' = kt c - kt^2 |c| z / g(c) (bl_system.h).
 * M is factored once by KLU; a small system applies M^{-1} through the
 * dense operator of bl_dense.c instead. The loads keep their energy rates
 * for bl_ode_power (bl_energy.c), which BS23 asks for at every stage.
 */
#include "solve/bl_ode.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int check_matrix(const bl_csc *A, int64_t n, const char *name, int optional, bl_err *e)
{
	if (!A)
		return optional ? 0 : bl_fail(e, "system: matrix %s is missing", name);
	if (A->m != n || A->n != n)
		return bl_fail(e, "system: matrix %s is %lldx%lld, want %lldx%lld", name,
				(long long)A->m, (long long)A->n, (long long)n, (long long)n);
	if (!A->p || (A->p[n] > 0 && (!A->i || !A->x)))
		return bl_fail(e, "system: matrix %s has no storage", name);
	return 0;
}

static int setup_contacts(bl_ode *ode, bl_err *e)
{
	const bl_system *s = ode->s;
	ode->nc = s->ncontacts;
	if (ode->nc == 0)
		return 0;
	ode->c = calloc((size_t)ode->nc, sizeof *ode->c);
	ode->cj = calloc((size_t)ode->nc * BLI_CJ, sizeof *ode->cj);
	if (!ode->c || !ode->cj)
		return bl_fail(e, "out of memory (contacts)");
	for (int k = 0; k < ode->nc; k++) {
		const bl_contact *ct = &s->contacts[k];
		bli_contact *c = &ode->c[k];
		int64_t dof[3] = { ct->dof_v, ct->dof_phi, ct->dof_e };
		double w[3] = { 1.0, ct->arm, -1.0 };
		if (!ct->law || !ct->law->mu)
			return bl_fail(e, "contact %d: no friction law", k);
		if (!(ct->normal >= 0) || !isfinite(ct->normal))
			return bl_fail(e, "contact %d: normal force %g must be finite and >= 0", k, ct->normal);
		for (int l = 0; l < 3; l++) {
			if (dof[l] >= s->n)
				return bl_fail(e, "contact %d: dof %lld out of range (n = %lld)", k,
						(long long)dof[l], (long long)s->n);
			if (dof[l] < 0)
				continue;
			c->dof[c->nd] = dof[l];
			c->w[c->nd] = w[l];
			c->nd++;
		}
		c->N = ct->normal;
		c->law = ct->law;
		if (ct->kt > 0) {
			if (ct->dof_z < 0 || ct->dof_z >= s->n)
				return bl_fail(e, "contact %d: bristle dof %lld out of range (n = %lld)", k,
						(long long)ct->dof_z, (long long)s->n);
			if (!ct->law->slide || !(ct->normal * ct->law->slide(ct->law, 0.0, NULL) > 0))
				return bl_fail(e, "contact %d: an elastic contact needs a friction limit N s(0) > 0", k);
			c->kt = ct->kt;
			c->dof[c->nd] = ct->dof_z;
			c->w[c->nd] = 0.0;
			c->nd++;
		}
	}
	return 0;
}

static int factor_mass(bl_ode *ode, bl_err *e)
{
	const bl_csc *M = ode->s->M;
	klu_l_defaults(&ode->kc);
	ode->Msym = klu_l_analyze(ode->n, M->p, M->i, &ode->kc);
	if (!ode->Msym)
		return bl_fail(e, "KLU: analysis of the mass matrix failed (status %ld)", (long)ode->kc.status);
	ode->Mnum = klu_l_factor(M->p, M->i, M->x, ode->Msym, &ode->kc);
	if (!ode->Mnum || ode->kc.status != KLU_OK)
		return bl_fail(e, "KLU: the mass matrix is singular (status %ld): every dof needs mass",
				(long)ode->kc.status);
	return 0;
}

bl_ode *bl_ode_new(const bl_system *s, bl_err *e)
{
	if (!s || s->n <= 0) {
		bl_fail(e, "system: empty (no dofs)");
		return NULL;
	}
	int64_t n = s->n;
	if (check_matrix(s->M, n, "M", 0, e) || check_matrix(s->K, n, "K", 0, e) ||
	    check_matrix(s->B, n, "B", 1, e) || check_matrix(s->G, n, "G", 1, e))
		return NULL;
	for (int k = 0; k < s->nforces; k++)
		if (s->forces[k].dof < 0 || s->forces[k].dof >= n) {
			bl_fail(e, "force %d: dof %lld out of range (n = %lld)", k,
				 (long long)s->forces[k].dof, (long long)n);
			return NULL;
		}
	bl_ode *ode = calloc(1, sizeof *ode);
	if (!ode) {
		bl_fail(e, "out of memory");
		return NULL;
	}
	ode->s = s;
	ode->n = n;
	ode->bad_idx = -1;
	ode->r = malloc((size_t)(2 * n) * sizeof(double));
	ode->wk = malloc((size_t)(2 * n) * sizeof(double));
	if (!ode->r || !ode->wk) {
		bl_fail(e, "out of memory");
		bl_ode_free(ode);
		return NULL;
	}
	if (setup_contacts(ode, e) || factor_mass(ode, e) || bli_dense_setup(ode, e) ||
	    bli_power_setup(ode, e) || bli_newton_pattern(ode, e)) {
		bl_ode_free(ode);
		return NULL;
	}
	return ode;
}

void bl_ode_free(bl_ode *ode)
{
	if (!ode)
		return;
	bli_newton_free(ode);
	bli_dense_free(ode);
	bli_power_free(ode);
	if (ode->Mnum) klu_l_free_numeric(&ode->Mnum, &ode->kc);
	if (ode->Msym) klu_l_free_symbolic(&ode->Msym, &ode->kc);
	free(ode->c);
	free(ode->cj);
	free(ode->r);
	free(ode->wk);
	free(ode);
}

/* phi(c) = |c| / g(c), g = N s(c) the friction limit, and dphi/dc (the
 * right derivative at c = 0, as s gives it) */
static double bristle_phi(const bli_contact *c, double v, double *dphi)
{
	double ds, g = c->N * c->law->slide(c->law, v, &ds);
	if (dphi)
		*dphi = (v >= 0 ? 1.0 : -1.0) / g - fabs(v) * c->N * ds / (g * g);
	return fabs(v) / g;
}

/* F_t of contact c at slip v (bli_contact_force), with *fz and, if loss
 * is not NULL, its dissipation rate (bli_contact_loss, the same products) */
static double contact_load(const bli_contact *c, const double *u, double v, double *fz, double *loss)
{
	int64_t dz = bli_zdof(c);
	if (dz < 0) {
		double F = c->N * c->law->mu(c->law, v, NULL);
		*fz = 0.0;
		if (loss)
			*loss = F * v;
		return F;
	}
	double z = u[dz], phi = bristle_phi(c, v, NULL);
	*fz = c->kt * (v - c->kt * phi * z);
	if (loss)
		*loss = c->kt * c->kt * phi * z * z;
	return c->kt * z;
}

double bli_contact_force(const bli_contact *c, const double *u, double v, double *fz)
{
	double f;
	return contact_load(c, u, v, fz ? fz : &f, NULL);
}

/* rigid: C'_ab = N mu'(c) w_a w_b. Elastic, s slip dofs a, b and the
 * bristle dof z: C'_az = kt w_a, C'_zb = (-kt + kt^2 z phi'(c)) w_b,
 * C'_zz = kt^2 phi(c). */
void bli_contact_jac(const bli_contact *c, const double *u, double *cj)
{
	double v = bli_slip(c, u);
	memset(cj, 0, BLI_CJ * sizeof *cj);
	if (!(c->kt > 0)) {
		double dmu;
		(void)c->law->mu(c->law, v, &dmu);
		for (int a = 0; a < c->nd; a++)
			for (int b = 0; b < c->nd; b++)
				cj[4 * a + b] = c->N * dmu * c->w[a] * c->w[b];
		return;
	}
	int zi = c->nd - 1;
	double dphi, phi = bristle_phi(c, v, &dphi), z = u[bli_zdof(c)], kt = c->kt;
	for (int a = 0; a < zi; a++) {
		cj[4 * a + zi] = kt * c->w[a];
		cj[4 * zi + a] = (-kt + kt * kt * z * dphi) * c->w[a];
	}
	cj[4 * zi + zi] = kt * kt * phi;
}

double bli_contact_loss(const bli_contact *c, const double *u)
{
	double v = bli_slip(c, u);
	int64_t dz = bli_zdof(c);
	if (dz < 0)
		return c->N * c->law->mu(c->law, v, NULL) * v;
	double z = u[dz];
	return c->kt * c->kt * bristle_phi(c, v, NULL) * z * z;
}

void bl_ode_tolerances(const bl_ode *ode, double atol, double atol_v, double *a)
{
	for (int64_t k = 0; k < ode->n; k++)
		a[k] = atol, a[ode->n + k] = atol_v;
	for (int k = 0; k < ode->nc; k++) {
		int64_t d = bli_zdof(&ode->c[k]);
		if (d >= 0)
			a[d] = 1e30, a[ode->n + d] = atol;
	}
}

int bl_ode_max_order(const bl_ode *ode, const bl_run_opts *o)
{
	if (o->max_order > 0)
		return o->max_order;
	for (int k = 0; k < ode->nc; k++)
		if (ode->c[k].kt > 0)
			return 2;
	return o->rtol >= 1e-4 ? 3 : o->rtol >= 1e-7 ? 4 : 5;
}

/* Index of the first non-finite entry of x[len], -1 if all are finite:
 * x_k * 0 is 0 for a finite x_k and NaN for Inf or NaN, so the sums below
 * are 0 unless some entry is not finite. Four sums, so the common case is
 * one pass without branches or a long chain of dependent adds. */
static int64_t first_nonfinite(const double *x, int64_t len)
{
	double z0 = 0.0, z1 = 0.0, z2 = 0.0, z3 = 0.0;
	int64_t k = 0;
	for (; k + 4 <= len; k += 4) {
		z0 += x[k] * 0.0;
		z1 += x[k + 1] * 0.0;
		z2 += x[k + 2] * 0.0;
		z3 += x[k + 3] * 0.0;
	}
	for (; k < len; k++)
		z0 += x[k] * 0.0;
	if (z0 + z1 + z2 + z3 == 0.0)
		return -1;
	for (k = 0; k < len; k++)
		if (!isfinite(x[k]))
			return k;
	return -1;
}

/* Record the first non-finite entry of y; returns 1 if there is one. */
static int check_finite(bl_ode *ode, double t, const double *y)
{
	int64_t k = first_nonfinite(y, 2 * ode->n);
	if (k < 0)
		return 0;
	if (ode->bad_idx < 0) {
		ode->bad_idx = k;
		ode->bad_t = t;
	}
	return 1;
}

void bl_ode_contact_forces(const bl_ode *ode, const double *y, double *r)
{
	const double *u = y + ode->n;
	for (int k = 0; k < ode->nc; k++) {
		const bli_contact *c = &ode->c[k];
		double fz, F = bli_contact_force(c, u, bli_slip(c, u), &fz);
		for (int l = 0; l < c->nd; l++)
			r[c->dof[l]] -= c->w[l] * F;
		if (bli_zdof(c) >= 0)
			r[bli_zdof(c)] += fz;
	}
}

/* r += f(t) + f_fric(u), and the energy rates of these loads into the
 * cache that bl_ode_power reads (bl_energy.c): f.u and sum F_t c */
static void loads(bl_ode *ode, double t, const double *u, double *r)
{
	const bl_system *s = ode->s;
	double pw = 0.0, pf = 0.0;
	for (int k = 0; k < s->nforces; k++) {
		const bl_force *f = &s->forces[k];
		double F = ode->use_ref ? bl_force_eval_piece(f, t, ode->t_ref) : bl_force_eval(f, t);
		r[f->dof] += F;
		pw += F * u[f->dof];
	}
	for (int k = 0; k < ode->nc; k++) {
		const bli_contact *c = &ode->c[k];
		double fz, loss, F = contact_load(c, u, bli_slip(c, u), &fz, &loss);
		for (int l = 0; l < c->nd; l++)
			r[c->dof[l]] -= c->w[l] * F;
		if (bli_zdof(c) >= 0)
			r[bli_zdof(c)] += fz;
		pf += loss;
	}
	bli_power_keep(ode, t, u, pw, pf);
}

/* u' = M^{-1} r into a: dense D (bl_dense.c) for a small system, else the
 * three sparse products and a solve with the factored M; -1 if KLU fails */
static int accel(bl_ode *ode, const double *y, double *r, double *a)
{
	const bl_system *s = ode->s;
	int64_t n = ode->n;
	const double *q = y, *u = y + n;
	if (ode->D) {
		bli_dense_accel(ode, y, r, a);
		return 0;
	}
	bli_spmv(s->B, -1.0, u, r);
	bli_spmv(s->G, -1.0, u, r);
	bli_spmv(s->K, -1.0, q, r);
	if (klu_l_solve(ode->Msym, ode->Mnum, n, 1, r, &ode->kc) != 1)
		return -1;
	memcpy(a, r, (size_t)n * sizeof(double));
	return 0;
}

int bl_ode_rhs(bl_ode *ode, double t, const double *y, double *ydot)
{
	int64_t n = ode->n;
	double *r = ode->r;
	ode->nrhs++;
	if (check_finite(ode, t, y))
		return -1;      /* the state itself is lost: unrecoverable */
	memset(r, 0, (size_t)n * sizeof(double));
	loads(ode, t, y + n, r);
	if (accel(ode, y, r, ydot + n))
		return -1;
	/* a non-finite acceleration from a finite state: recoverable, the
	   solver retries with a smaller step (and fails at its minimum step) */
	int64_t k = first_nonfinite(ydot + n, n);
	if (k >= 0) {
		if (ode->bad_idx < 0) {
			ode->bad_idx = n + k;
			ode->bad_t = t;
		}
		return 1;
	}
	memcpy(ydot, y + n, (size_t)n * sizeof(double));
	return 0;
}
