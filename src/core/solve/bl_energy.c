/* bl_energy.c: energy bookkeeping. The power balance of the system
 *   d/dt (1/2 u^T M u + 1/2 q^T K q) = f.u - u^T B u - sum_X F_tX c_X
 * (G is skew and does no work; u^T f_fric = -sum F_t w^T u = -sum F_t c),
 * so E_kin + E_pot + D_visc + D_fric - W_exc stays at its initial value.
 * An elastic contact stores 1/2 kt z^2 (the bristle dof's 1/2 u^T M u,
 * moved from the kinetic to the potential energy) and dissipates F_t c -
 * f_z z = kt^2 |c| z^2 / g, D_fric's share. The
 * three integrals are integrated by the solver as extra states from the rates
 * computed here.
 *
 * Cost: BS23 asks for the rates at every stage, right after the rhs at the
 * same (t, y). The rhs keeps f.u and sum F_t c of the loads it computed
 * (bli_power_keep), and bl_ode_power reuses them when t, the force piece
 * and the velocities at the load dofs are the same (the same products, so
 * the same numbers); u^T B u runs over the upper triangle of B + B^T.
 */
#include "solve/bl_ode.h"
#include <stdlib.h>
#include <string.h>

static double quad_form(const bl_csc *A, const double *x)
{
	double s = 0.0;
	if (!A) return 0.0;
	for (int64_t j = 0; j < A->n; j++) {
		double col = 0.0;
		for (int64_t p = A->p[j]; p < A->p[j + 1]; p++)
			col += A->x[p] * x[A->i[p]];
		s += col * x[j];
	}
	return s;
}

/* entries (i, j, x) of B to column max(i, j), row min(i, j), the pairs
 * (i, j), (j, i) summed (a short search of the column so far) */
int bli_power_setup(bl_ode *ode, bl_err *e)
{
	const bl_csc *B = ode->s->B;
	int64_t n = ode->n, nz = B ? B->p[n] : 0;
	ode->pc_u = malloc((size_t)(ode->nld + 1) * sizeof(double));
	ode->Bp = calloc((size_t)(n + 1), sizeof(int64_t));
	ode->Bi = malloc((size_t)(nz + 1) * sizeof(int64_t));
	ode->Bx = malloc((size_t)(nz + 1) * sizeof(double));
	int64_t *cnt = calloc((size_t)(n + 1), sizeof(int64_t));
	if (!ode->pc_u || !ode->Bp || !ode->Bi || !ode->Bx || !cnt) {
		free(cnt);
		return bl_fail(e, "out of memory (energy rates)");
	}
	for (int64_t j = 0; B && j < n; j++)          /* bound per column */
		for (int64_t p = B->p[j]; p < B->p[j + 1]; p++)
			cnt[(B->i[p] > j ? B->i[p] : j) + 1]++;
	for (int64_t j = 0; j < n; j++)
		cnt[j + 1] += cnt[j];
	int64_t *end = calloc((size_t)(n + 1), sizeof(int64_t));
	if (!end) { free(cnt); return bl_fail(e, "out of memory (energy rates)"); }
	memcpy(end, cnt, (size_t)(n + 1) * sizeof(int64_t));
	for (int64_t j = 0; B && j < n; j++)
		for (int64_t p = B->p[j]; p < B->p[j + 1]; p++) {
			int64_t i = B->i[p], c = i > j ? i : j, r = i > j ? j : i, q;
			for (q = cnt[c]; q < end[c] && ode->Bi[q] != r; q++)
				;
			if (q < end[c]) { ode->Bx[q] += B->x[p]; continue; }
			ode->Bi[end[c]] = r;
			ode->Bx[end[c]++] = B->x[p];
		}
	int64_t k = 0;                                 /* compact the columns */
	for (int64_t j = 0; j < n; j++) {
		int64_t a = cnt[j];
		ode->Bp[j] = k;
		for (int64_t q = a; q < end[j]; q++, k++) {
			ode->Bi[k] = ode->Bi[q];
			ode->Bx[k] = ode->Bx[q];
		}
	}
	ode->Bp[n] = k;
	free(cnt); free(end);
	return 0;
}

void bli_power_free(bl_ode *ode)
{
	free(ode->pc_u); free(ode->Bp); free(ode->Bi); free(ode->Bx);
	ode->pc_u = ode->Bx = NULL;
	ode->Bp = ode->Bi = NULL;
}

/* u^T B u over the triangle */
static double visc_rate(const bl_ode *ode, const double *u)
{
	double s = 0.0;
	for (int64_t j = 0; j < ode->n; j++) {
		double col = 0.0;
		for (int64_t p = ode->Bp[j]; p < ode->Bp[j + 1]; p++)
			col += ode->Bx[p] * u[ode->Bi[p]];
		s += col * u[j];
	}
	return s;
}

void bli_power_keep(bl_ode *ode, double t, const double *u, double pw, double pf)
{
	ode->pc_ok = 1;
	ode->pc_t = t;
	ode->pc_ref = ode->use_ref;
	ode->pc_tref = ode->t_ref;
	ode->pc_pw = pw;
	ode->pc_pf = pf;
	for (int k = 0; k < ode->nld; k++)
		ode->pc_u[k] = u[ode->ld[k]];
}

/* 1 if the kept rates hold at (t, u) */
static int power_kept(const bl_ode *ode, double t, const double *u)
{
	if (!ode->pc_ok || t != ode->pc_t || ode->pc_ref != ode->use_ref ||
	    (ode->use_ref && ode->pc_tref != ode->t_ref))
		return 0;
	for (int k = 0; k < ode->nld; k++)
		if (ode->pc_u[k] != u[ode->ld[k]])
			return 0;
	return 1;
}

double bli_stored(const bl_ode *ode, const double *u)
{
	double E = 0.0;
	for (int k = 0; k < ode->nc; k++) {
		int64_t dz = bli_zdof(&ode->c[k]);
		if (dz >= 0)
			E += 0.5 * ode->c[k].kt * u[dz] * u[dz];
	}
	return E;
}

double bli_kinetic(const bl_ode *ode, const double *u)
{
	return 0.5 * quad_form(ode->s->M, u) - bli_stored(ode, u);
}

double bli_potential(const bl_ode *ode, const double *q)
{
	return 0.5 * quad_form(ode->s->K, q);
}

void bl_ode_power(bl_ode *ode, double t, const double *y, double out[3])
{
	const bl_system *s = ode->s;
	const double *u = y + ode->n;
	out[1] = visc_rate(ode, u);
	if (power_kept(ode, t, u)) {
		out[0] = ode->pc_pw;
		out[2] = ode->pc_pf;
		return;
	}
	double pw = 0.0, pf = 0.0;
	for (int k = 0; k < s->nforces; k++) {
		const bl_force *f = &s->forces[k];
		double F = ode->use_ref ? bl_force_eval_piece(f, t, ode->t_ref) : bl_force_eval(f, t);
		pw += F * u[f->dof];
	}
	for (int k = 0; k < ode->nc; k++)
		pf += bli_contact_loss(&ode->c[k], u);
	out[0] = pw;
	out[2] = pf;
}
