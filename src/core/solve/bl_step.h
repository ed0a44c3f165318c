/* bl_step.h: what the driver (bl_integrate.c) needs from a SUNDIALS stepper
 * (bl_cvode.c: CVODES BDF, bl_arkode.c: ARKODE ERKStep BS23). Private. */
#ifndef BL_STEP_H
#define BL_STEP_H

#include "solve/bl_ode.h"
#include <sundials/sundials_context.h>
#include <sundials/sundials_nvector.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_linearsolver.h>

typedef struct bli_run bli_run;

/* step(): outcome of one internal step */
enum { BLI_STEP_OK = 0, BLI_STEP_TSTOP = 1, BLI_STEP_ROOT = 2, BLI_STEP_FAIL = -1 };

typedef struct bli_stepper {
	const char *name;
	/* create at (t0, y0, quad0 = 0, sensitivities s0 = 0 if r->o->sens) */
	int (*create)(bli_run *r, double t0, const double *y0, bl_err *e);
	/* restart at (t, y, quad, s): a new smooth piece; s (np vectors of 2n)
	   only with r->o->sens, else NULL */
	int (*reinit)(bli_run *r, double t, const double *y, const double *quad, const double *const *s,
		      bl_err *e);
	int (*set_stop)(bli_run *r, double tstop, bl_err *e);
	/* one step; *t is the time reached (a root or tstop) */
	int (*step)(bli_run *r, double *t, bl_err *e);
	/* state y (2n), quadratures (3) and, if s is not NULL, the sensitivities
	   s[k] (2n each) at t inside the last step */
	int (*dky)(bli_run *r, double t, double *y, double *quad, double *const *s);
	/* solver counters since the last create/reinit, into s (added) */
	void (*stats)(bli_run *r, bl_stats *s);
	/* dof with the largest weighted local error (for failure messages) */
	int64_t (*worst)(bli_run *r);
	void (*destroy)(bli_run *r);
} bli_stepper;

extern const bli_stepper bli_cvode_stepper;
extern const bli_stepper bli_arkode_stepper;

struct bli_run {
	bl_ode *ode;
	const bl_run_opts *o;
	int64_t n;
	SUNContext ctx;
	void *mem;              /* CVODES or ARKODE memory */
	N_Vector y, yq, ytmp;   /* state, quadratures, work */
	SUNMatrix A;
	SUNLinearSolver LS;
	double atol_v;
	/* events: root k is slip(contact rc[k]) - rv[k] */
	int nroots;
	int *rc;
	double *rv;
	long nevents;
	/* sensitivities (r->o->sens; BDF only) */
	N_Vector *yS;           /* np vectors: initial values, then work */
	double *g;              /* dF/dp_k (n) */
	long nsrhs;             /* sensitivity right-hand sides evaluated */
	char sunmsg[256];       /* last SUNDIALS error message (warnings dropped) */
};

/* SUNDIALS error handler: keeps the last error text in r->sunmsg, prints nothing */
void bli_err_handler(int code, const char *module, const char *func, char *msg, void *ud);

/* root functions g_k = c_{rc[k]} - rv[k] from the velocities u */
void bli_roots(const bli_run *r, const double *u, double *g);
/* Index of the largest |a_i w_i| (the local error estimate times the error
 * weights: the component that limits the step), or -1 if a or w is NULL. */
int64_t bli_worst_component(N_Vector a, N_Vector w, int64_t len);
/* smallest step: below it the run fails instead of crawling. None when
 * the sensitivities are in the error test: law (31)'s slope jumps at
 * |c| = c_r, so s' = J s + df/dp jumps there, and at tight tolerances
 * (rtol 1e-9) the error test localises each crossing with steps of 1e-15 s
 * and less, which is slow but converges (no kink events in sensitivity
 * runs); the driver's max_steps still bounds a run. */
static inline double bli_hmin(const bl_run_opts *o)
{
	if (o->sens && !o->sens_loose)
		return 0.0;
	double a = o->t1 > -o->t0 ? o->t1 : -o->t0;
	return 1e-14 * (a > 1.0 ? a : 1.0);
}
/* compiled kernels over a serial vector's operations (bl_nvec.c: the
 * packaged SUNDIALS is built without optimisation); its clones inherit them */
void bli_nvec_fast(N_Vector v);
/* the custom Newton matrix and solver (bl_linsol.c) into r->A, r->LS */
int bli_custom_ls(bli_run *r, bl_err *e);
int bli_linsys(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix A, sunbooleantype jok,
	       sunbooleantype *jcur, sunrealtype gamma, void *ud, N_Vector t1, N_Vector t2, N_Vector t3);
/* the stepper's failure text */
int bli_sun_fail(bl_err *e, const char *what, int flag, const char *(*name)(long));

#endif
