/* bl_arkode.c: ARKODE ERKStep stepper with the Bogacki-Shampine 3(2) pair
 * (ARKODE_BOGACKI_SHAMPINE_4_2_3), the method of MATLAB's ode23 that the paper
 * used. Each stage solves with M (KLU). The three integrals of the energy
 * balance are appended to the state, y = [q; u; W; D_visc; D_fric], with an
 * absolute tolerance so large that they take no part in the error test.
 */
#include <stdio.h>
#include "solve/bl_step.h"
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <string.h>

static int ark_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
	bli_run *r = ud;
	double *yv = N_VGetArrayPointer(y), *dv = N_VGetArrayPointer(ydot);
	int f = bl_ode_rhs(r->ode, t, yv, dv);
	if (f)
		return f;
	bl_ode_power(r->ode, t, yv, dv + 2 * r->n);
	return 0;
}

static int ark_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	bli_run *r = ud;
	(void)t;
	bli_roots(r, N_VGetArrayPointer(y) + r->n, g);
	return 0;
}

static const char *ark_flag_name(long f) { return ERKStepGetReturnFlagName(f); }

#define ARK_TRY(call, what) do { int f_ = (call); if (f_ < 0) return bli_sun_fail(e, what, f_, ark_flag_name); } while (0)

static int ark_setup(bli_run *r, bl_err *e)
{
	double *a = N_VGetArrayPointer(r->ytmp);
	bl_ode_tolerances(r->ode, r->o->atol, r->atol_v, a);
	a[2 * r->n] = a[2 * r->n + 1] = a[2 * r->n + 2] = 1e30;
	ARK_TRY(ERKStepSetTableNum(r->mem, ARKODE_BOGACKI_SHAMPINE_4_2_3), "ERKStepSetTableNum");
	ARK_TRY(ERKStepSVtolerances(r->mem, r->o->rtol, r->ytmp), "ERKStepSVtolerances");
	ARK_TRY(ERKStepSetMaxNumSteps(r->mem, 100000), "ERKStepSetMaxNumSteps");
	if (r->o->hmax > 0)
		ARK_TRY(ERKStepSetMaxStep(r->mem, r->o->hmax), "ERKStepSetMaxStep");
	ARK_TRY(ERKStepSetMinStep(r->mem, bli_hmin(r->o)), "ERKStepSetMinStep");
	return 0;
}

static int ark_create(bli_run *r, double t0, const double *y0, bl_err *e)
{
	int64_t n2 = 2 * r->n;
	r->y = N_VNew_Serial(n2 + 3, r->ctx);
	r->ytmp = N_VNew_Serial(n2 + 3, r->ctx);
	if (!r->y || !r->ytmp)
		return bl_fail(e, "out of memory (ARKODE vectors)");
	bli_nvec_fast(r->y); bli_nvec_fast(r->ytmp);   /* bl_nvec.c */
	double *y = N_VGetArrayPointer(r->y);
	memcpy(y, y0, (size_t)n2 * sizeof(double));
	y[n2] = y[n2 + 1] = y[n2 + 2] = 0.0;
	r->mem = ERKStepCreate(ark_rhs, t0, r->y, r->ctx);
	if (!r->mem)
		return bl_fail(e, "ERKStepCreate failed");
	ARK_TRY(ERKStepSetUserData(r->mem, r), "ERKStepSetUserData");
	ARK_TRY(ERKStepSetErrHandlerFn(r->mem, bli_err_handler, r), "ERKStepSetErrHandlerFn");
	if (ark_setup(r, e))
		return -1;
	if (r->nroots > 0)
		ARK_TRY(ERKStepRootInit(r->mem, r->nroots, ark_root), "ERKStepRootInit");
	return 0;
}

static int ark_reinit(bli_run *r, double t, const double *y, const double *quad, const double *const *s,
		      bl_err *e)
{
	(void)s;   /* no sensitivities: bl_integrate refuses them with BS23 */
	int64_t n2 = 2 * r->n;
	double *v = N_VGetArrayPointer(r->y);
	memcpy(v, y, (size_t)n2 * sizeof(double));
	memcpy(v + n2, quad, 3 * sizeof(double));
	ARK_TRY(ERKStepReInit(r->mem, ark_rhs, t, r->y), "ERKStepReInit");
	return 0;
}

static int ark_set_stop(bli_run *r, double tstop, bl_err *e)
{
	ARK_TRY(ERKStepSetStopTime(r->mem, tstop), "ERKStepSetStopTime");
	return 0;
}

static int ark_step(bli_run *r, double *t, bl_err *e)
{
	int f = ERKStepEvolve(r->mem, r->o->t1 + 1.0, r->y, t, ARK_ONE_STEP);
	if (f == ARK_ROOT_RETURN) return BLI_STEP_ROOT;
	if (f == ARK_TSTOP_RETURN) return BLI_STEP_TSTOP;
	if (f >= 0) return BLI_STEP_OK;
	ERKStepGetCurrentTime(r->mem, t);
	/* ERKStep reports these without a message: give the reason CVODES would */
	if (!r->sunmsg[0] && (f == ARK_ERR_FAILURE || f == ARK_TOO_MUCH_WORK || f == ARK_TOO_MUCH_ACC))
		snprintf(r->sunmsg, sizeof r->sunmsg, "ARKODE: %s",
			 f == ARK_ERR_FAILURE ? "the error test failed repeatedly or with |h| = hmin" :
			 f == ARK_TOO_MUCH_WORK ? "too many internal steps before the output time" :
						  "the tolerances are too small for the machine precision");
	return bli_sun_fail(e, "ARKODE BS23 step", f, ark_flag_name);
}

static int ark_dky(bli_run *r, double t, double *y, double *quad, double *const *s)
{
	(void)s;
	if (ERKStepGetDky(r->mem, t, 0, r->ytmp) < 0)
		return -1;
	double *v = N_VGetArrayPointer(r->ytmp);
	memcpy(y, v, (size_t)(2 * r->n) * sizeof(double));
	memcpy(quad, v + 2 * r->n, 3 * sizeof(double));
	return 0;
}

static void ark_stats(bli_run *r, bl_stats *s)
{
	long v;
	if (ERKStepGetNumSteps(r->mem, &v) == ARK_SUCCESS) s->steps += v;
	if (ERKStepGetNumErrTestFails(r->mem, &v) == ARK_SUCCESS) s->err_test_fails += v;
	if (r->nroots > 0 && ERKStepGetNumGEvals(r->mem, &v) == ARK_SUCCESS) s->root_evals += v;
	double h;
	if (ERKStepGetLastStep(r->mem, &h) == ARK_SUCCESS && h != 0) s->h_last = h;
	s->order_last = 3;
}

static int64_t ark_worst(bli_run *r)
{
	N_Vector ele = N_VClone(r->y), ew = N_VClone(r->y);
	int64_t k = -1;
	if (ele && ew && ERKStepGetEstLocalErrors(r->mem, ele) == ARK_SUCCESS &&
	    ERKStepGetErrWeights(r->mem, ew) == ARK_SUCCESS)
		k = bli_worst_component(ele, ew, 2 * r->n);
	if (ele) N_VDestroy(ele);
	if (ew) N_VDestroy(ew);
	return k;
}

static void ark_destroy(bli_run *r)
{
	if (r->mem) ERKStepFree(&r->mem);
	if (r->y) N_VDestroy(r->y);
	if (r->ytmp) N_VDestroy(r->ytmp);
	r->mem = NULL; r->y = r->ytmp = NULL;
}

const bli_stepper bli_arkode_stepper = {
	"BS23", ark_create, ark_reinit, ark_set_stop, ark_step, ark_dky, ark_stats, ark_worst, ark_destroy
};
