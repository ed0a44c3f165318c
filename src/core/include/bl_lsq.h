/* bl_lsq.h: the least-squares problem of identification: named model
 * parameters p (bl_param.h, and an optional caller's setter for others,
 * e.g. an extension's) fitted so that the simulated signals match a
 * record's. The residual of signal j at sample i of the fit window
 * [i0, i0 + nw) is
 *   r_{j nw + i} = (y_j(t_{i0+i}; p) - d_j(t_{i0+i})) / s_j,
 *   s_j = sqrt(1/nw sum_i d_j(t_{i0+i})^2)      (RMS of the record there),
 * so signals of different units weigh alike. y comes from a run of the
 * model from rest at the record's times (bl_sim.h), of the full system or
 * of its Craig-Bampton reduction (reduce >= 0). The Jacobian
 * J_{k, c} = d r_k / d p_c comes from
 *   - CVODES forward sensitivities (one run: residual and columns) for the
 *     parameters of the friction law (31) and state signals
 *     (bl_lsq_can_sens), columns dy_j / dp_c / s_j;
 *   - differences of whole runs (bl_lsq_jac_mixed, diagnose), with a step
 *     h = step |p_c| (at least floor_c, 1 if both are 0): forward
 *     (r(p + h e_c) - r(p)) / h, or central (r(p + h) - r(p - h)) / (2 h)
 *     when the residual at p comes from the sensitivity integrator (its
 *     solution differs from a plain run's at the level of the tolerances);
 *   - or bl_fit's own differences of bl_lsq_resid in its variables theta
 *     (calibrate's jacobian=central|forward).
 * The core prints nothing: progress and notes go to callbacks; a Ctrl-C
 * flag (stop) is polled at every output. Errors go through bl_err. */
#ifndef BL_LSQ_H
#define BL_LSQ_H

#include "bl_fit.h"
#include "bl_model.h"
#include "bl_sim.h"

#define BL_LSQ_MAXP 32      /* fitted parameters */
#define BL_LSQ_MAXSIG 64    /* compared signals */

typedef struct bl_lsq bl_lsq;

/* Sets the parameters the names do not cover, p[nnamed .. np-1], in m. */
typedef int (*bl_lsq_set_fn)(void *ctx, bl_model *m, const double *p, bl_err *e);
/* After a residual at p (rms relative; wall_s of the run; sens: 1 if the
 * run had sensitivities). */
typedef void (*bl_lsq_progress_fn)(void *ctx, const bl_lsq *l, const double *p, double rms, double wall_s, int sens);
/* A note in words (e.g. a fallback to differences). */
typedef void (*bl_lsq_note_fn)(void *ctx, const char *msg);

struct bl_lsq {
	/* the parameters, set by the caller */
	bl_model *m;                /* the model they are set in (the caller's or a copy) */
	int np;                     /* <= BL_LSQ_MAXP */
	const char *const *pname;   /* np names (the first nnamed are bl_param names) */
	int nnamed;
	bl_lsq_set_fn set;          /* the others (NULL if nnamed == np) */
	void *set_ctx;
	bl_fit_param *par;          /* np values and bounds */
	double floor[BL_LSQ_MAXP];  /* least |p| of a difference step (0: none) */
	/* the signals and the record */
	int nsig;                   /* <= BL_LSQ_MAXSIG */
	const bl_signal *sig;       /* parsed against the full system */
	const double *t;            /* the record's times */
	long ntot;                  /* its samples */
	const double *rec[BL_LSQ_MAXSIG];   /* its column of each signal */
	long i0, nw;                /* fit window */
	double scale[BL_LSQ_MAXSIG];/* s_j (bl_lsq_scale) */
	/* the runs */
	bl_run_opts o;
	int reduce;                 /* Craig-Bampton modes per blade; -1: none */
	int nsens;                  /* columns 0 .. nsens-1 from sensitivities (0: none) */
	int lawpar[BL_LSQ_MAXP];    /* their BL_SENS_* (bl_lsq_init_sens) */
	double step;                /* relative difference step */
	volatile int *stop;         /* Ctrl-C (may be NULL) */
	bl_lsq_progress_fn progress;
	bl_lsq_note_fn note;
	void *cb_ctx;               /* of progress and note */
	/* work and results, owned (bl_lsq_alloc, bl_lsq_free) */
	double *sim, *dsim;         /* nsig x ntot; nsens x nsig x ntot */
	double *rfirst, *rbest;     /* the first and the best residual of the fit */
	double ssbest;
	double *rcache, cache_p[BL_LSQ_MAXP];
	int cached;
	bl_run_result last;         /* of the latest run */
	long runs, sens_runs;
	int unobservable;           /* a difference column past nnamed was zero */
};

/* The samples of t[0..n-1] in [from, to]: the first i0 and their count. */
void bl_lsq_window(const double *t, long n, double from, double to, long *i0, long *cnt);
/* 1 if CVODES sensitivities apply to parameters names[0..np-1] and the
 * signals: law (31) parameters on every friction element (of which there
 * is one at least), state signals; with elastic 0 also no contact
 * stiffness (sensitivities are correct there but slower than differences). */
int bl_lsq_can_sens(const bl_model *m, int np, const char *const *names, int nsig, const bl_signal *sig,
		    int elastic);
/* Sets nsens and lawpar for the first nsens (named) parameters. */
void bl_lsq_init_sens(bl_lsq *l, int nsens);
/* Allocates the work arrays (nsig, ntot, nsens set); -1 with e. */
int bl_lsq_alloc(bl_lsq *l, bl_err *e);
void bl_lsq_free(bl_lsq *l);
/* The scales s_j over the fit window; -1 with *bad the first signal
 * whose record is zero there. */
int bl_lsq_scale(bl_lsq *l, int *bad);

/* Sets p in l->m. */
int bl_lsq_set(bl_lsq *l, const double *p, bl_err *e);
/* A run of l->m as it is at the first n times of the record (or of t if
 * not NULL), signals into y (nsig x n), with dy the sensitivities of the
 * first nsens parameters (nsens x nsig x n). */
int bl_lsq_simulate(bl_lsq *l, const double *t, long n, double *y, double *dy, bl_err *e);
/* The residual over the fit window from signals y (nsig x n). */
void bl_lsq_resid_of(const bl_lsq *l, const double *y, long n, double *r);

/* bl_fit_fn: a plain run at p, its residual (keeps the first and best). */
int bl_lsq_resid(void *l, const double *p, double *r, bl_err *e);
/* bl_fit_jac_fn: one run with sensitivities to every parameter (nsens = np). */
int bl_lsq_resid_jac(void *l, const double *p, double *r, double *J, bl_err *e);
/* bl_fit_fn: the residual at p from a run with sensitivities if nsens > 0
 * (falling back to plain runs and differences if that run fails, with a
 * note), else a plain run; kept for the Jacobian at the same p. */
int bl_lsq_resid_cached(void *l, const double *p, double *r, bl_err *e);
/* bl_fit_jac_fn: the cached residual, sensitivity columns, the others by
 * differences (see above). */
int bl_lsq_jac_mixed(void *l, const double *p, double *r, double *J, bl_err *e);
/* sum r^2 at p (a plain run); NAN with e set on failure. */
double bl_lsq_rss(bl_lsq *l, const double *p, bl_err *e);
/* The stop test on the relative gain of the RSS for a fit of l: ftol, but
 * not below the runs' rtol. A run at relative tolerance rtol gives the RSS
 * only to about rtol: on the rig of identify-demo (reduce=4, rtol 1e-4) the
 * RSS scatters by 3e-4 of itself about a straight line over steps of 2e-5
 * in f_d. A smaller gain is the integrator's noise; chasing it cost one
 * rejected run after another at the end of every fit. */
double bl_lsq_ftol(const bl_lsq *l, double ftol);

/* The logarithmic sensitivities S_{j,c}(t_i) = p_c dy_j / dp_c over the
 * whole record (ntot samples) into S[(j np + c) ntot + i]: from one run
 * with CVODES sensitivities (cvodes 1; law parameters) or by central
 * differences in ln p, (y(p e^h) - y(p e^-h)) / (2 h), h = step, with a
 * note after each parameter. The model is restored. -1 with e set if a run
 * fails (the message names the parameter and its value), -2 if a value
 * cannot be set (bl_param_set's message). */
int bl_lsq_logsens(bl_lsq *l, int cvodes, double *S, bl_err *e);

#endif
