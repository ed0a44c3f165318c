/* bl_cvode.c: CVODES BDF stepper with an analytic Newton matrix.
 *
 * CVLS sees the custom matrix and direct solver of bl_linsol.c (the reduced
 * sparse Newton system, KLU). CVODES applies its own gamma-ratio scaling of
 * the solution between setups. The integrals of the
 * energy balance are CVODES quadratures, excluded from the error test.
 * With r->o->sens the stepper also carries the forward sensitivities
 * (bl_sens_spec): CVODES' staggered corrector, s_k' = J s_k + [0; M^{-1} g_k],
 * re-initialised with s at every restart and served from CVodeGetSensDky at
 * the output times, like the state; without the energy integrals, which
 * cost a tenth of such a run on a reduced model (its fits need none). The
 * one call of CVode() in the tree is here (cv_step).
 */
#include "solve/bl_step.h"
#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <stdlib.h>
#include <string.h>

static int cv_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *ud)
{
	bli_run *r = ud;
	return bl_ode_rhs(r->ode, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

static int cv_quad(sunrealtype t, N_Vector y, N_Vector qdot, void *ud)
{
	bli_run *r = ud;
	bl_ode_power(r->ode, t, N_VGetArrayPointer(y), N_VGetArrayPointer(qdot));
	return 0;
}

static int cv_root(sunrealtype t, N_Vector y, sunrealtype *g, void *ud)
{
	bli_run *r = ud;
	(void)t;
	bli_roots(r, N_VGetArrayPointer(y) + r->n, g);
	return 0;
}

static const char *cv_flag_name(long f) { return CVodeGetReturnFlagName(f); }

#define CV_TRY(call, what) do { int f_ = (call); if (f_ < 0) return bli_sun_fail(e, what, f_, cv_flag_name); } while (0)

/* ---- forward sensitivities (r->o->sens) ---- */

/* s_k' = J s_k + [0; M^{-1} g_k]: g_k from the spec, one solve with M for
 * both parts (bl_ode_jac_times_force) */
static int cv_sens_rhs(int ns, sunrealtype t, N_Vector y, N_Vector ydot, int k, N_Vector yS,
		       N_Vector ySdot, void *ud, N_Vector tmp1, N_Vector tmp2)
{
	bli_run *r = ud;
	const bl_sens_spec *sp = r->o->sens;
	double *yv = N_VGetArrayPointer(y);
	(void)ns, (void)ydot, (void)tmp1, (void)tmp2;
	int f = sp->force ? sp->force(sp->ctx, r->ode, k, t, yv, r->g) : 0;
	if (f)
		return f;
	r->nsrhs++;
	return bl_ode_jac_times_force(r->ode, t, yv, N_VGetArrayPointer(yS), sp->force ? r->g : NULL,
				      N_VGetArrayPointer(ySdot))
		       ? 1 : 0;
}

/* copies s (NULL: zero; at the start the spec's s0) into the initial-value vectors r->yS */
static void cv_sens_load(bli_run *r, const double *const *s)
{
	for (int k = 0; k < r->o->sens->np; k++)
		if (s)
			memcpy(N_VGetArrayPointer(r->yS[k]), s[k], (size_t)(2 * r->n) * sizeof(double));
		else
			N_VConst(0.0, r->yS[k]);
}

/* The staggered corrector (the state's Newton iterations converge first,
 * then the sensitivities', with the same Newton matrix), error weights
 * from rtol and atol / pbar_k (CVodeSensEEtolerances), error control on s
 * unless sens_loose. */
static int cv_sens_create(bli_run *r, bl_err *e)
{
	const bl_sens_spec *sp = r->o->sens;
	r->yS = N_VCloneVectorArray(sp->np, r->y);
	r->g = malloc((size_t)r->n * sizeof(double));
	if (!r->yS || !r->g)
		return bl_fail(e, "out of memory (sensitivity vectors)");
	cv_sens_load(r, sp->s0);
	CV_TRY(CVodeSensInit1(r->mem, sp->np, CV_STAGGERED, cv_sens_rhs, r->yS), "CVodeSensInit1");
	CV_TRY(CVodeSetSensParams(r->mem, NULL, (sunrealtype *)sp->pbar, NULL), "CVodeSetSensParams");
	CV_TRY(CVodeSensEEtolerances(r->mem), "CVodeSensEEtolerances");
	CV_TRY(CVodeSetSensErrCon(r->mem, r->o->sens_loose ? SUNFALSE : SUNTRUE), "CVodeSetSensErrCon");
	return 0;
}

static int cv_tolerances(bli_run *r, bl_err *e)
{
	N_Vector av = r->ytmp;
	double *a = N_VGetArrayPointer(av);
	bl_ode_tolerances(r->ode, r->o->atol, r->atol_v, a);
	CV_TRY(CVodeSVtolerances(r->mem, r->o->rtol, av), "CVodeSVtolerances");
	return 0;
}

static int cv_linear_solver(bli_run *r, bl_err *e)
{
	if (bli_custom_ls(r, e))
		return -1;
	CV_TRY(CVodeSetLinearSolver(r->mem, r->LS, r->A), "CVodeSetLinearSolver");
	CV_TRY(CVodeSetLinSysFn(r->mem, bli_linsys), "CVodeSetLinSysFn");
	return 0;
}

static int cv_create(bli_run *r, double t0, const double *y0, bl_err *e)
{
	int64_t n2 = 2 * r->n;
	r->y = N_VNew_Serial(n2, r->ctx);
	r->ytmp = N_VNew_Serial(n2, r->ctx);
	r->yq = N_VNew_Serial(3, r->ctx);
	if (!r->y || !r->ytmp || !r->yq)
		return bl_fail(e, "out of memory (CVODES vectors)");
	bli_nvec_fast(r->y); bli_nvec_fast(r->ytmp); bli_nvec_fast(r->yq);   /* bl_nvec.c */
	memcpy(N_VGetArrayPointer(r->y), y0, (size_t)n2 * sizeof(double));
	N_VConst(0.0, r->yq);
	r->mem = CVodeCreate(CV_BDF, r->ctx);
	if (!r->mem)
		return bl_fail(e, "CVodeCreate failed");
	CV_TRY(CVodeInit(r->mem, cv_rhs, t0, r->y), "CVodeInit");
	CV_TRY(CVodeSetUserData(r->mem, r), "CVodeSetUserData");
	CV_TRY(CVodeSetErrHandlerFn(r->mem, bli_err_handler, r), "CVodeSetErrHandlerFn");
	if (cv_tolerances(r, e))
		return -1;
	CV_TRY(CVodeSetMaxNumSteps(r->mem, 100000), "CVodeSetMaxNumSteps");
	if (r->o->hmax > 0)
		CV_TRY(CVodeSetMaxStep(r->mem, r->o->hmax), "CVodeSetMaxStep");
	CV_TRY(CVodeSetMinStep(r->mem, bli_hmin(r->o)), "CVodeSetMinStep");
	CV_TRY(CVodeSetMaxOrd(r->mem, bl_ode_max_order(r->ode, r->o)), "CVodeSetMaxOrd");
	if (cv_linear_solver(r, e))
		return -1;
	if (!r->o->sens) {   /* the energy integrals; none with sensitivities */
		CV_TRY(CVodeQuadInit(r->mem, cv_quad, r->yq), "CVodeQuadInit");
		CV_TRY(CVodeSetQuadErrCon(r->mem, SUNFALSE), "CVodeSetQuadErrCon");
	}
	if (r->nroots > 0)
		CV_TRY(CVodeRootInit(r->mem, r->nroots, cv_root), "CVodeRootInit");
	return r->o->sens ? cv_sens_create(r, e) : 0;
}

static int cv_reinit(bli_run *r, double t, const double *y, const double *quad, const double *const *s,
		     bl_err *e)
{
	memcpy(N_VGetArrayPointer(r->y), y, (size_t)(2 * r->n) * sizeof(double));
	memcpy(N_VGetArrayPointer(r->yq), quad, 3 * sizeof(double));
	CV_TRY(CVodeReInit(r->mem, t, r->y), "CVodeReInit");
	if (!r->o->sens)
		CV_TRY(CVodeQuadReInit(r->mem, r->yq), "CVodeQuadReInit");
	else {
		cv_sens_load(r, s);
		CV_TRY(CVodeSensReInit(r->mem, CV_STAGGERED, r->yS), "CVodeSensReInit");
	}
	return 0;
}

static int cv_set_stop(bli_run *r, double tstop, bl_err *e)
{
	CV_TRY(CVodeSetStopTime(r->mem, tstop), "CVodeSetStopTime");
	return 0;
}

static int cv_step(bli_run *r, double *t, bl_err *e)
{
	int f = CVode(r->mem, r->o->t1 + 1.0, r->y, t, CV_ONE_STEP);
	if (f == CV_ROOT_RETURN) return BLI_STEP_ROOT;
	if (f == CV_TSTOP_RETURN) return BLI_STEP_TSTOP;
	if (f >= 0) return BLI_STEP_OK;
	CVodeGetCurrentTime(r->mem, t);
	return bli_sun_fail(e, "CVODES BDF step", f, cv_flag_name);
}

static int cv_dky(bli_run *r, double t, double *y, double *quad, double *const *s)
{
	N_Vector v = r->ytmp;
	if (CVodeGetDky(r->mem, t, 0, v) < 0)
		return -1;
	memcpy(y, N_VGetArrayPointer(v), (size_t)(2 * r->n) * sizeof(double));
	if (!r->o->sens) {
		if (CVodeGetQuadDky(r->mem, t, 0, r->yq) < 0)
			return -1;
		memcpy(quad, N_VGetArrayPointer(r->yq), 3 * sizeof(double));
		return 0;
	}
	memset(quad, 0, 3 * sizeof(double));
	if (!s)
		return 0;
	if (CVodeGetSensDky(r->mem, t, 0, r->yS) < 0)
		return -1;
	for (int k = 0; k < r->o->sens->np; k++)
		memcpy(s[k], N_VGetArrayPointer(r->yS[k]), (size_t)(2 * r->n) * sizeof(double));
	return 0;
}

static void cv_stats(bli_run *r, bl_stats *s)
{
	long v;
	if (CVodeGetNumSteps(r->mem, &v) == CV_SUCCESS) s->steps += v;
	if (CVodeGetNumErrTestFails(r->mem, &v) == CV_SUCCESS) s->err_test_fails += v;
	if (CVodeGetNumNonlinSolvIters(r->mem, &v) == CV_SUCCESS) s->nonlin_iters += v;
	if (CVodeGetNumNonlinSolvConvFails(r->mem, &v) == CV_SUCCESS) s->nonlin_conv_fails += v;
	if (r->nroots > 0 && CVodeGetNumGEvals(r->mem, &v) == CV_SUCCESS) s->root_evals += v;
	if (r->o->sens) {
		if (CVodeGetSensNumErrTestFails(r->mem, &v) == CV_SUCCESS) s->err_test_fails += v;
		if (CVodeGetSensNumNonlinSolvIters(r->mem, &v) == CV_SUCCESS) s->sens_nonlin_iters += v;
		if (CVodeGetSensNumNonlinSolvConvFails(r->mem, &v) == CV_SUCCESS) s->nonlin_conv_fails += v;
	}
	double h;
	int q;
	if (CVodeGetLastStep(r->mem, &h) == CV_SUCCESS && h != 0) s->h_last = h;
	if (CVodeGetLastOrder(r->mem, &q) == CV_SUCCESS && q > 0) s->order_last = q;
}

static int64_t cv_worst(bli_run *r)
{
	N_Vector ele = N_VClone(r->y), ew = N_VClone(r->y);
	int64_t k = -1;
	if (ele && ew && CVodeGetEstLocalErrors(r->mem, ele) == CV_SUCCESS &&
	    CVodeGetErrWeights(r->mem, ew) == CV_SUCCESS)
		k = bli_worst_component(ele, ew, 2 * r->n);
	if (ele) N_VDestroy(ele);
	if (ew) N_VDestroy(ew);
	return k;
}

static void cv_destroy(bli_run *r)
{
	if (r->mem) CVodeFree(&r->mem);
	if (r->LS) SUNLinSolFree(r->LS);
	if (r->A) SUNMatDestroy(r->A);
	if (r->y) N_VDestroy(r->y);
	if (r->ytmp) N_VDestroy(r->ytmp);
	if (r->yq) N_VDestroy(r->yq);
	if (r->yS) N_VDestroyVectorArray(r->yS, r->o->sens->np);
	free(r->g);
	r->yS = NULL; r->g = NULL;
	r->mem = NULL; r->LS = NULL; r->A = NULL; r->y = r->ytmp = r->yq = NULL;
}

const bli_stepper bli_cvode_stepper = {
	"BDF", cv_create, cv_reinit, cv_set_stop, cv_step, cv_dky, cv_stats, cv_worst, cv_destroy
};
