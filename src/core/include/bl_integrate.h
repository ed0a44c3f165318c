/* bl_integrate.h: time integration of the assembled system (bl_system.h)
 *
 *   M q'' + (B + G) q' + K q = f(t) + f_fric(q')
 *
 * in first-order form y = [q; u], u = q':  q' = u,  M u' = r(t, q, u),
 *   r = f(t) + f_fric(u) - (B + G) u - K q.
 * M^{-1} is never formed: every right-hand side solves with M (KLU, factored
 * once per run), and the Newton systems of BDF are reduced to the sparse
 *   (M + gamma C' + gamma^2 K) x2 = M b2 - gamma K b1,  x1 = b1 + gamma x2,
 * C' = B + G + sum_X N_X mu'(c_X) w_X w_X^T (the friction Jacobian, w_X the
 * slip row of contact X: c_X = w_X^T u).
 *
 * Methods: BL_METHOD_BDF (CVODES, variable order BDF, Newton with the analytic
 * Jacobian) and BL_METHOD_BS23 (ARKODE ERKStep, Bogacki-Shampine 3(2), the
 * paper's ode23). The run stops and restarts at every force edge and at t_off;
 * with events on it also restarts where a slip velocity crosses a kink of its
 * friction law. Outputs come from the solver's interpolant at the requested
 * times; the caller's callback receives each one and keeps what it wants.
 * With o->sens (BDF only) the same run also carries forward sensitivities
 * to parameters of the forces (bl_sens_spec), delivered beside the state.
 *
 * Contacts: a dof index < 0 in a bl_contact (dof_phi or dof_e) means "no such
 * dof" (a contact against the ground); bladesh models never use it, tests do.
 */
#ifndef BL_INTEGRATE_H
#define BL_INTEGRATE_H

#include "bl_system.h"

typedef enum { BL_METHOD_BDF = 0, BL_METHOD_BS23 = 1 } bl_method;

typedef enum {
	BL_RUN_DONE = 0,        /* reached t1 */
	BL_RUN_INTERRUPTED = 1, /* *interrupt became nonzero; data up to t_end kept */
	BL_RUN_STOPPED = 2,     /* the output callback returned nonzero */
	BL_RUN_FAILED = 3       /* solver failure: see the bl_err message, t_fail */
} bl_run_status;

/* Solver statistics, summed over all restarts. */
typedef struct bl_stats {
	long steps;             /* accepted steps */
	long rhs_evals;         /* right-hand side evaluations */
	long jac_evals;         /* Jacobian (friction derivative) evaluations (BDF) */
	long lin_setups;        /* Newton matrix factorizations (BDF) */
	long err_test_fails;    /* local error test failures (of the sensitivities too) */
	long nonlin_iters;      /* Newton iterations (BDF) */
	long nonlin_conv_fails; /* Newton convergence failures (BDF; sensitivities too) */
	long root_evals;        /* root function evaluations (events) */
	long events;            /* kink crossings found (events on) */
	long restarts;          /* solver re-initializations (edges + events) */
	long outputs;           /* callback calls */
	long sens_rhs_evals;    /* sensitivity right-hand sides (one per parameter) */
	long sens_nonlin_iters; /* Newton iterations of the sensitivity corrector */
	double h_last;          /* last step size */
	int order_last;         /* method order of the last step (BDF: 1..5, BS23: 3) */
} bl_stats;

/* Energy bookkeeping at an output (J). balance closes to 0:
 *   balance = kin + pot + visc + fric - work - (kin0 + pot0). */
typedef struct bl_energy {
	double kin;     /* 1/2 u^T M u */
	double pot;     /* 1/2 q^T K q */
	double work;    /* int f(t) . u dt, work of the excitation */
	double visc;    /* int u^T B u dt, viscous dissipation */
	double fric;    /* int sum_X F_tX c_X dt, friction dissipation (>= 0) */
	double e0;      /* kin0 + pot0 */
	double balance;
} bl_energy;

/* What the output callback sees besides t, q, q'. Valid during the call only. */
typedef struct bl_run_info {
	int64_t n;              /* dofs (length of q and qd) */
	long index;             /* output number, from 0 */
	bl_energy energy;
	bl_stats stats;         /* so far */
	int ncontacts;
	const double *slip;     /* slip velocity c_X of each contact (m/s) */
	const double *ftan;     /* friction force F_tX = N_X mu(c_X) of each contact (N) */
	int nsens;              /* o->sens ? o->sens->np : 0 */
	const double *const *sens; /* nsens vectors of 2n, s_k = [dq/dp_k; dq'/dp_k]
				   at t, from the interpolant like q; NULL
				   without sensitivities */
} bl_run_info;

/* Called at each output time. Return 0 to go on, nonzero to stop the run.
 * q and qd are consecutive: qd == q + n (the state y = [q; q']). */
typedef int (*bl_output_fn)(void *ctx, double t, const double *q, const double *qd,
			    const bl_run_info *info);

typedef struct bl_ode bl_ode;   /* the first-order form, opaque; bl_ode.h has the inside */

/* Forward sensitivities s_k = dy/dp_k to np parameters p_k of the
 * generalized forces or of the initial state (BL_METHOD_BDF only). With
 * y' = f(t, y; p), y(t0) = y0(p),
 *   s_k' = J(t, y) s_k + [0; M^{-1} g_k],   g_k = dF/dp_k at fixed (t, y),
 *   s_k(t0) = dy0/dp_k (s0; NULL: 0, the initial state does not depend on p),
 * so p_k = y0_k, s0 = e_k, force = NULL (g = 0) gives the columns of the
 * state transition matrix dy(t)/dy0 (after one period: the monodromy);
 * integrated by CVODES' staggered corrector beside the state; continuous
 * across force edges (their times do not depend on p) and kinks (a kink's
 * time may, but the law is continuous there, so the jump of s is 0), so
 * every restart carries s over. The driver knows nothing of what p is: force()
 * gives g_k. */
typedef struct bl_sens_spec {
	int np;                 /* number of parameters, 1..BL_SENS_MAX */
	const double *pbar;     /* np scales |p_k| (> 0) for the error weights of s_k;
				   NULL: all 1 */
	/* g[n] = dF/dp_k at (t, y[2n]) (ode: the run's first-order form, for
	   bl_ode_contact_forces); 0 on success, > 0 a recoverable failure
	   (the solver retries with a smaller step), < 0 fails the run;
	   NULL: no force term, g = 0 */
	int (*force)(void *ctx, const bl_ode *ode, int k, double t, const double *y, double *g);
	void *ctx;
	const double *const *s0; /* np initial values s_k(t0), 2n each; NULL: all 0 */
} bl_sens_spec;

#define BL_SENS_MAX 64          /* largest np of a bl_sens_spec */

typedef struct bl_run_opts {
	bl_method method;
	double rtol;            /* relative tolerance (default 1e-6) */
	double atol;            /* absolute tolerance on q (default 1e-10) */
	double atol_v;          /* absolute tolerance on q' (0: 1000 * atol) */
	long max_steps;         /* total step limit (0: 100 million) */
	double hmax;            /* largest step (0: no limit) */
	int max_order;          /* BDF: highest order 1..5; 0: from rtol, 3 for
				   rtol >= 1e-4, 4 down to 1e-7, else 5. Blade
				   models have lightly damped FE modes up to tens
				   of kHz on which BDF 4 and 5 (A(alpha) stable, 73
				   and 52 degrees) go unstable and crawl unless the
				   tolerance makes them resolve those modes
				   anyway. With elastic contacts (contact
				   stiffness) 2 at every rtol: a stuck bristle
				   is an undamped spring, the contact modes it
				   makes grow under BDF 3-5 at long steps, and
				   the bristle turns that into a spurious creep
				   (A-stable BDF 2 does not; test_bl_extension) */
	double t0, t1;          /* time span, t1 > t0 */
	const double *tout;     /* ntout output times, ascending, in [t0, t1]; or NULL */
	int ntout;
	double dt_out;          /* if tout is NULL: outputs at t0 + k dt_out and t1
				   (0: at t0 and t1 only) */
	int events;             /* 1: restart at the kinks of the friction laws */
	const double *q0, *qd0; /* initial state, n each (NULL: zero) */
	volatile int *interrupt;/* checked after every step; NULL: none */
	const bl_sens_spec *sens; /* forward sensitivities (NULL: none), delivered
				   in bl_run_info.sens; such a run integrates no
				   energy and its outputs carry only the state
				   and s: info.energy, slip, ftan and stats
				   stay 0 (the result has the statistics) */
	int sens_loose;         /* with sens: 1 leaves the sensitivities out of
				   the error test: they ride on the state's
				   steps (fit Jacobians; test_bl_fit_sens: a
				   third fewer steps, still 1e-5 of the
				   differences of runs); 0 (default) controls
				   their error too */
} bl_run_opts;

/* Result of a run, filled also on failure and interruption. */
typedef struct bl_run_result {
	bl_run_status status;
	double t_end;           /* last time integrated and delivered to the callback */
	bl_stats stats;
	bl_energy energy;       /* at t_end */
	double wall_s;          /* wall-clock time of the run */
	double t_fail;          /* BL_RUN_FAILED: time of the failure */
	int64_t bad_dof;        /* BL_RUN_FAILED with NaN/Inf: worst state index
				   (0..n-1 displacement q, n..2n-1 velocity q'), else -1 */
} bl_run_result;

/* Defaults: BDF, rtol 1e-6, atol 1e-10, events off, t0 = 0, t1 = 1. */
void bl_run_opts_default(bl_run_opts *o);

/* Integrates s over [t0, t1]. Returns 0 when the run reached t1, was
 * interrupted or stopped by the callback (res->status tells), -1 on bad input
 * or solver failure (e names the time and the reason; everything integrated
 * before it has been delivered to the callback). out may be NULL. */
int bl_integrate(const bl_system *s, const bl_run_opts *o, bl_output_fn out, void *ctx,
		 bl_run_result *res, bl_err *e);

const char *bl_method_name(bl_method m);

/* ---- the first-order form, for tests and for other drivers ---- */

/* Builds the first-order form of s: checks sizes, factors M. */
bl_ode *bl_ode_new(const bl_system *s, bl_err *e);
void bl_ode_free(bl_ode *ode);
/* ydot = f(t, y), y and ydot of length 2n. 0 on success, 1 if y is not finite. */
int bl_ode_rhs(bl_ode *ode, double t, const double *y, double *ydot);
/* Jv = J(t, y) v with the analytic Jacobian (friction included). */
int bl_ode_jac_times(bl_ode *ode, double t, const double *y, const double *v, double *Jv);
/* Jv = J(t, y) v + [0; M^{-1} g] for a force g[n] (NULL: none), with one
 * solve with M (the sensitivity right-hand side J s + df/dp). */
int bl_ode_jac_times_force(bl_ode *ode, double t, const double *y, const double *v, const double *g,
			   double *Jv);
/* Adds the generalized contact forces at y into r[n]: -w_a F_t on each
 * contact's slip dofs, f_z on an elastic contact's bristle dof. */
void bl_ode_contact_forces(const bl_ode *ode, const double *y, double *r);
/* Newton system: set up (I - gamma J(y)), then solve (I - gamma J) x = b. */
int bl_ode_newton_setup(bl_ode *ode, double gamma, const double *y, bl_err *e);
int bl_ode_newton_solve(bl_ode *ode, const double *b, double *x);
/* Absolute tolerances a[2n] for y = [q; u]: atol on q, atol_v on u, but
 * atol on the velocity of an elastic contact's bristle dof (z, a
 * deflection in m) and none (1e30) on its displacement (the integral of z,
 * which no equation uses). */
void bl_ode_tolerances(const bl_ode *ode, double atol, double atol_v, double *a);
/* The highest BDF order for o on this system (bl_run_opts.max_order;
 * measured on task 1, bench_task1: 3 is fastest at loose, 4 at medium, 5
 * at tight tolerances). */
int bl_ode_max_order(const bl_ode *ode, const bl_run_opts *o);
/* Energy rates at (t, y): out[0] = f.u, out[1] = u^T B u, out[2] = sum F_t c. */
void bl_ode_power(bl_ode *ode, double t, const double *y, double out[3]);

/* Force value at t of the smooth piece that contains t_ref: on/off state
 * (pulse, table range, t_off) taken at t_ref, value at t. A solver working on
 * the piece [a, b] evaluates at t = b with t_ref inside (a, b), so it sees
 * the left limit at b, never the next piece. */
double bl_force_eval_piece(const bl_force *f, double t, double t_ref);

#endif
