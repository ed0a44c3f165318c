/* bl_ode.h: the inside of the first-order form (private to the integrator
 * files bl_rhs.c, bl_jac.c, bl_linsol.c, bl_energy.c, bl_cvode.c, bl_arkode.c,
 * bl_integrate.c). */
#ifndef BL_ODE_H
#define BL_ODE_H

#include "bl_integrate.h"
#include <klu.h>

/* One contact X, c_X = sum_k w[k] u[dof[k]] over its (up to 3) slip dofs,
 * then, for an elastic contact (kt > 0), its bristle dof with w = 0 and
 * z = u[dof[nd - 1]] (bl_contact in bl_system.h). */
typedef struct bli_contact {
	int nd;                 /* dofs present (dof index >= 0), the bristle's included */
	int64_t dof[4];
	double w[4];            /* 1, arm, -1; 0 on the bristle dof */
	double N;               /* normal force */
	const bl_law *law;
	double kt;              /* > 0: elastic contact */
} bli_contact;

#define BLI_CJ 16               /* entries of a contact's Jacobian block (4 x 4) */
/* systems up to this many dofs get the dense right-hand side (bl_dense.c) */
#define BLI_DENSE_MAX 96

struct bl_ode {
	const bl_system *s;
	int64_t n;
	/* the mass matrix, factored once */
	klu_l_common kc;
	klu_l_symbolic *Msym;
	klu_l_numeric *Mnum;
	/* contacts */
	int nc;
	bli_contact *c;
	double *cj;             /* BLI_CJ per contact: its block of C' at the last
				   Jacobian evaluation, cj[4 a + b] = -dr_a/du_b */
	/* Newton matrix A = M + gamma (B + G + F) + gamma^2 K on a fixed pattern */
	int64_t *Ap, *Ai;
	double *Ax;
	int64_t *mapM, *mapB, *mapG, *mapK; /* entry of each source in Ax */
	int64_t *mapF;          /* BLI_CJ per contact (4 a + b), -1 if absent */
	klu_l_symbolic *Asym;
	klu_l_numeric *Anum;
	double gamma;
	/* the force piece: on/off state taken at t_ref when use_ref */
	int use_ref;
	double t_ref;
	/* small systems (bl_dense.c): u' = D [q; u; r_L], D NULL above
	   BLI_DENSE_MAX; L for every system */
	double *D;              /* n x (2n + nld) by blocks of rows, packed */
	int64_t *Dbp, *Dbj;     /* block b: pieces Dbp[b] .. Dbp[b+1]-1 of
				   columns Dbj[k], BLI_DENSE_BLOCK rows each */
	double *xd;             /* 2n + nld: [q; u; r_L] */
	double *ad;             /* nr: D [q; u; r_L] */
	int64_t nr;             /* rows of D, n padded */
	int64_t *ld;            /* the load dofs L (all systems) */
	int nld;
	/* energy rates: the loads' of the last rhs, reused by bl_ode_power at
	   the same t, force piece and velocities at L (bl_energy.c) */
	int pc_ok, pc_ref;
	double pc_t, pc_tref, pc_pw, pc_pf;
	double *pc_u;           /* nld */
	int64_t *Bp, *Bi;       /* B_jj and B_ij + B_ji (i < j) by column, CSC:
				   u^T B u = sum x u_i u_j over them */
	double *Bx;
	/* work */
	double *r, *wk;
	/* counters and failure record */
	long nrhs, njac, nsetup;
	double bad_t;
	int64_t bad_idx;        /* first non-finite state index seen by the RHS, -1 */
};

/* y += alpha A x (A in CSC) */
static inline void bli_spmv(const bl_csc *A, double alpha, const double *x, double *y)
{
	if (!A)
		return;
	for (int64_t j = 0; j < A->n; j++) {
		double xj = alpha * x[j];
		if (xj == 0.0)
			continue;
		for (int64_t p = A->p[j]; p < A->p[j + 1]; p++)
			y[A->i[p]] += A->x[p] * xj;
	}
}

/* slip velocity of contact X from the velocities u */
static inline double bli_slip(const bli_contact *c, const double *u)
{
	double v = 0.0;
	for (int k = 0; k < c->nd; k++)
		v += c->w[k] * u[c->dof[k]];
	return v;
}

/* The bristle dof of an elastic contact (its last), -1 for a rigid one. */
static inline int64_t bli_zdof(const bli_contact *c)
{
	return c->kt > 0 ? c->dof[c->nd - 1] : -1;
}

/* Contact c at velocities u, slipping at v = bli_slip(c, u): returns its
 * tangential force F_t (N mu(v), or kt z of an elastic contact); *fz (if
 * not NULL) the force on the bristle dof, kt v - kt^2 |v| z / g(v), 0 for
 * a rigid contact. The generalized forces are -w_a F_t on the slip dofs
 * and *fz on the bristle dof. */
double bli_contact_force(const bli_contact *c, const double *u, double v, double *fz);
/* Its block of C' = -dr/du over its nd dofs, cj[4 a + b]. */
void bli_contact_jac(const bli_contact *c, const double *u, double *cj);
/* Its dissipation rate, F_t c - fz z (>= 0): the power the structure gives
 * the contact less the rate of the energy stored in it (N mu(c) c, or
 * kt^2 |c| z^2 / g(c)). */
double bli_contact_loss(const bli_contact *c, const double *u);
/* Energy stored in the elastic contacts, sum 1/2 kt z^2. */
double bli_stored(const bl_ode *ode, const double *u);
/* the energy rates f.u = pw and sum F_t c = pf of the loads at (t, u),
 * kept by the rhs for bl_ode_power (bl_energy.c) */
void bli_power_keep(bl_ode *ode, double t, const double *u, double pw, double pf);
/* u^T B u: B's symmetric part in its upper triangle, built once */
int bli_power_setup(bl_ode *ode, bl_err *e);
void bli_power_free(bl_ode *ode);
/* Newton matrix: friction derivatives at y, numeric assembly + factorization */
void bli_jac_eval(bl_ode *ode, const double *y);
int bli_newton_factor(bl_ode *ode, double gamma, bl_err *e);
/* pattern of the Newton matrix (bl_jac.c), built once by bl_ode_new */
int bli_newton_pattern(bl_ode *ode, bl_err *e);
void bli_newton_free(bl_ode *ode);
/* energies: 1/2 u^T M u without the bristle dofs (their 1/2 kt z^2 is
 * bli_stored, reported as potential energy) */
double bli_kinetic(const bl_ode *ode, const double *u);
double bli_potential(const bl_ode *ode, const double *q);
/* the dense right-hand side (bl_dense.c): D from the factored M (nothing
 * above BLI_DENSE_MAX), and a = D [q; u; r_L] from y and the loads r[n] */
int bli_dense_setup(bl_ode *ode, bl_err *e);
void bli_dense_free(bl_ode *ode);
void bli_dense_accel(bl_ode *ode, const double *y, const double *r, double *a);

#endif
