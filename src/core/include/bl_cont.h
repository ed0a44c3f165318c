/* bl_cont.h: pseudo-arclength continuation of a curve R(x, p) = 0, x in
 * R^m, p a scalar parameter, on a problem given by callbacks (bl_cont.c).
 *
 * Scaled unknowns y = (x / x_s, p / p_s), x_s = ||x|| at the first point,
 * p_s = |to - from|. The tangent t is the null vector of [R_x x_s, R_p p_s],
 * oriented along the one before, so the curve is followed through turning
 * points (folds, where dp/ds = 0 and p runs backwards); the predictor is
 * y + ds t, the corrector Newton's method on [R; t . (y - y_pred)] = 0.
 * The harmonic balance continues its curves with it (bl_hb_frc), and so
 * can any problem that gives R, R_x and R_p (tests: a Duffing oscillator).
 */
#ifndef BL_CONT_H
#define BL_CONT_H

#include "bl_system.h"

typedef struct bl_cont_prob {
	int64_t m;              /* unknowns x */
	void *ctx;
	/* r = R(x, p), J = R_x (m x m, column-major), Rp = dR/dp (m), all at
	 * (x, p). fresh: the first evaluation of a corrector or of the first
	 * tangent (a problem may refresh parts of R_p that vary slowly with p
	 * only then). 0, or -1 with e set. */
	int (*eval)(void *ctx, const double *x, double p, int fresh, double *r, double *J, double *Rp, bl_err *e);
	/* the scale of R at the last eval (> 0): converged when ||R|| <=
	 * tol scale */
	double (*scale)(void *ctx);
	/* solves R(x, p) = 0 at fixed p in place: start != 0, the first point
	 * (x ignored: the problem's own start), else from x (the last point, at
	 * p = to). Iterations into *iters, the final ||R|| / scale into *resid;
	 * 0, or -1 with e set (and *interrupted = 1 if stopped by the user). */
	int (*solve)(void *ctx, double p, int start, double *x, int *iters, double *resid, int *interrupted,
		     bl_err *e);
	/* every point of the curve (x at p, with its corrector's iterations
	 * and residual); nonzero stops the continuation (not an error) */
	int (*point)(void *ctx, double p, const double *x, int iters, double resid);
	const char *pname, *punit;   /* the parameter in messages: "f", "Hz" */
} bl_cont_prob;

typedef struct bl_cont_opts {
	double from, to;        /* the parameter's range, either direction */
	double ds;              /* first step, scaled units */
	double ds_min, ds_max;
	int iter_want;          /* corrector iterations aimed at */
	int max_points;
	double tol;             /* ||R|| <= tol scale */
	int max_iter;           /* corrector iterations */
	volatile int *interrupt;/* polled once per corrector iteration; NULL: none */
} bl_cont_opts;

typedef struct bl_cont_res {
	int points;
	long iters;             /* corrector iterations in all */
	int turning;            /* turning points: dp/ds changed sign */
	int interrupted;
} bl_cont_res;

/* One pass from o->from to o->to (bl_cont.c's head comment: the step
 * control, corners, the last point at p = to exactly). 0 when p reached
 * `to` or point() asked to stop; -1 with e naming the parameter, the
 * residual and the step (the points so far were given to point()). */
int bl_cont_pass(const bl_cont_prob *pb, const bl_cont_opts *o, bl_cont_res *res, bl_err *e);

#endif
