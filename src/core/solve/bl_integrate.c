/* bl_integrate.c: the run driver common to both methods.
 *
 * The span [t0, t1] is cut at every force edge (bl_force_next_edge over all
 * forces, t_off included) into smooth pieces; the stepper is (re)started at
 * the start of each piece with a stop time at its end, so no edge is ever
 * stepped over. Within a piece the force's on/off state is that of the piece
 * (bl_force_eval_piece), so the last stage at the piece's end sees the left
 * limit. With events on, the stepper also restarts at each root
 * c_X = kink of the law. The stepper advances one step at a time; every
 * output time passed by a step is served from the stepper's interpolant, so
 * outputs never shorten the steps. The interrupt flag is polled after each
 * step; failures keep what was delivered and name the time and the worst dof.
 * Forward sensitivities (o->sens) ride along: the stepper carries them,
 * the driver hands their values from one piece to the next and serves
 * them at the outputs, so all of the above holds for them too.
 */
#include "solve/bl_step.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <stdio.h>
#include <sundials/sundials_context.h>

void bl_run_opts_default(bl_run_opts *o)
{
	memset(o, 0, sizeof *o);
	o->method = BL_METHOD_BDF;
	o->rtol = 1e-6;
	o->atol = 1e-10;
	o->t0 = 0.0;
	o->t1 = 1.0;
}

const char *bl_method_name(bl_method m)
{
	return m == BL_METHOD_BS23 ? "bs23" : "bdf";
}

int bli_sun_fail(bl_err *e, const char *what, int flag, const char *(*name)(long))
{
	char *s = name ? (char *)name(flag) : NULL;
	bl_fail(e, "%s failed: %s (flag %d)", what, s ? s : "?", flag);
	free(s);    /* the SUNDIALS flag names are malloc'ed */
	return -1;
}

void bli_err_handler(int code, const char *module, const char *func, char *msg, void *ud)
{
	bli_run *r = ud;
	(void)func;
	if (code < 0 && r)
		snprintf(r->sunmsg, sizeof r->sunmsg, "%s: %s", module ? module : "", msg ? msg : "");
}

int64_t bli_worst_component(N_Vector a, N_Vector w, int64_t len)
{
	if (!a || !w)
		return -1;
	const double *x = N_VGetArrayPointer(a), *y = N_VGetArrayPointer(w);
	double best = -1;
	int64_t k = -1;
	for (int64_t i = 0; i < len; i++) {
		double v = fabs(x[i] * y[i]);
		if (v > best) {
			best = v;
			k = i;
		}
	}
	return k;
}

void bli_roots(const bli_run *r, const double *u, double *g)
{
	for (int k = 0; k < r->nroots; k++)
		g[k] = bli_slip(&r->ode->c[r->rc[k]], u) - r->rv[k];
}

static double now_s(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static double tiny_at(double t)
{
	return 1e-12 * (fabs(t) > 1.0 ? fabs(t) : 1.0);
}

/* the next force edge after t, at least a rounding distance away (asked
 * directly: stepping over the edges closer than that took 1e-12 / T_b
 * rounds for very short pulse periods) */
static double next_edge(const bl_system *s, double t)
{
	double best = INFINITY;
	for (int k = 0; k < s->nforces; k++) {
		double te = bl_force_next_edge(&s->forces[k], t + tiny_at(t));
		if (te < best)
			best = te;
	}
	return best;
}

/* ---- output times ---- */
typedef struct {
	const bl_run_opts *o;
	long k;         /* next output index */
	long nmax;      /* grid: number of grid points */
	int final_t1;   /* grid: t1 is an extra last point */
} out_iter;

static void out_init(out_iter *it, const bl_run_opts *o)
{
	memset(it, 0, sizeof *it);
	it->o = o;
	if (!o->tout && o->dt_out > 0) {
		double m = (o->t1 - o->t0) / o->dt_out;
		it->nmax = (long)floor(m * (1 + 1e-12) + 1e-9) + 1;
		double last = o->t0 + (it->nmax - 1) * o->dt_out;
		it->final_t1 = last < o->t1 - tiny_at(o->t1);
	}
}

/* the k-th output time, or INFINITY past the last */
static double out_time(const out_iter *it)
{
	const bl_run_opts *o = it->o;
	if (o->tout)
		return it->k < o->ntout ? o->tout[it->k] : INFINITY;
	if (o->dt_out > 0) {
		if (it->k < it->nmax) {
			double t = o->t0 + it->k * o->dt_out;
			return t > o->t1 ? o->t1 : t;
		}
		return (it->final_t1 && it->k == it->nmax) ? o->t1 : INFINITY;
	}
	return it->k == 0 ? o->t0 : it->k == 1 ? o->t1 : INFINITY;
}

/* ---- one run ---- */
typedef struct {
	bli_run r;
	const bli_stepper *st;
	out_iter it;
	bl_output_fn out;
	void *ctx;
	double *yo, *slip, *ftan;   /* output buffers */
	double **so;                /* with sensitivities: np vectors of 2n, the
				       restart values and the outputs; else NULL */
	double e0;
	bl_stats acc;               /* counters of the steppers before the last restart */
	long steps;                 /* steps taken (for max_steps: no solver query a step) */
	bl_run_result *res;
} drv;

static void fill_stats(drv *d, bl_stats *s)
{
	*s = d->acc;
	if (d->r.mem)
		d->st->stats(&d->r, s);
	s->rhs_evals = d->r.ode->nrhs;
	s->jac_evals = d->r.ode->njac;
	s->lin_setups = d->r.ode->nsetup;
	s->events = d->r.nevents;
	s->sens_rhs_evals = d->r.nsrhs;
}

static void energy_at(drv *d, const double *y, const double *quad, bl_energy *en)
{
	bl_ode *ode = d->r.ode;
	en->kin = bli_kinetic(ode, y + ode->n);
	en->pot = bli_potential(ode, y) + bli_stored(ode, y + ode->n);
	en->work = quad[0];
	en->visc = quad[1];
	en->fric = quad[2];
	en->e0 = d->e0;
	en->balance = en->kin + en->pot + en->visc + en->fric - en->work - d->e0;
}

/* hands (t, y) to the callback; returns 1 if the callback asks to stop */
static int deliver(drv *d, double t, const double *y, const double *quad)
{
	bl_ode *ode = d->r.ode;
	bl_run_info info;
	memset(&info, 0, sizeof info);
	info.n = ode->n;
	info.index = d->it.k;
	d->acc.outputs++;
	if (d->so) {   /* sensitivities: state and s only (bl_run_opts.sens) */
		info.nsens = d->r.o->sens->np;
		info.sens = (const double *const *)d->so;
		d->it.k++;
		return d->out && d->out(d->ctx, t, y, y + ode->n, &info) ? 1 : 0;
	}
	energy_at(d, y, quad, &info.energy);
	d->res->energy = info.energy;
	for (int k = 0; k < ode->nc; k++) {
		const bli_contact *c = &ode->c[k];
		d->slip[k] = bli_slip(c, y + ode->n);
		d->ftan[k] = bli_contact_force(c, y + ode->n, d->slip[k], NULL);
	}
	info.ncontacts = ode->nc;
	info.slip = d->slip;
	info.ftan = d->ftan;
	fill_stats(d, &info.stats);
	d->it.k++;
	if (d->out && d->out(d->ctx, t, y, y + ode->n, &info))
		return 1;
	return 0;
}

/* serve every output time <= t from the stepper's interpolant */
static int deliver_upto(drv *d, double t, bl_err *e)
{
	double to;
	double quad[3];
	while ((to = out_time(&d->it)) <= t + tiny_at(t)) {
		if (to > t) to = t;
		if (d->st->dky(&d->r, to, d->yo, quad, d->so) < 0)
			return bl_fail(e, "interpolation at output time %.9g failed", to);
		if (deliver(d, to, d->yo, quad))
			return 1;
	}
	return 0;
}

static int setup_roots(bli_run *r, bl_err *e)
{
	bl_ode *ode = r->ode;
	int nr = 0;
	for (int k = 0; k < ode->nc; k++)
		nr += ode->c[k].kt > 0 ? 1 : ode->c[k].law->nkinks;
	if (nr == 0)
		return 0;
	r->rc = malloc((size_t)nr * sizeof(int));
	r->rv = malloc((size_t)nr * sizeof(double));
	if (!r->rc || !r->rv)
		return bl_fail(e, "out of memory (events)");
	for (int k = 0; k < ode->nc; k++) {
		if (ode->c[k].kt > 0) {   /* elastic: |c| and s(c) kink at c = 0 */
			r->rc[r->nroots] = k;
			r->rv[r->nroots++] = 0.0;
			continue;
		}
		for (int j = 0; j < ode->c[k].law->nkinks; j++) {
			r->rc[r->nroots] = k;
			r->rv[r->nroots] = ode->c[k].law->kinks[j];
			r->nroots++;
		}
	}
	return 0;
}

/* the sensitivity problem, if any (bl_sens_spec) */
static int check_sens(const bl_run_opts *o, int64_t n, bl_err *e)
{
	const bl_sens_spec *sp = o->sens;
	if (!sp)
		return 0;
	if (o->method != BL_METHOD_BDF)
		return bl_fail(e, "sensitivities need method=bdf (CVODES), not %s", bl_method_name(o->method));
	if (sp->np < 1 || sp->np > BL_SENS_MAX)
		return bl_fail(e, "sensitivities to %d parameters: need 1 ... %d", sp->np, BL_SENS_MAX);
	for (int k = 0; sp->s0 && k < sp->np; k++)
		for (int64_t i = 0; i < 2 * n; i++)
			if (!isfinite(sp->s0[k][i]))
				return bl_fail(e, "initial sensitivity s0[%d][%lld] = %g is not finite", k, (long long)i,
					       sp->s0[k][i]);
	if (sp->pbar)
		for (int k = 0; k < sp->np; k++)
			if (!(isfinite(sp->pbar[k]) && sp->pbar[k] > 0))
				return bl_fail(e, "sensitivity scale pbar[%d] = %g must be finite and > 0", k,
					       sp->pbar[k]);
	return 0;
}

static int check_opts(const bl_run_opts *o, bl_err *e)
{
	if (!(o->rtol > 0 && o->rtol < 1))
		return bl_fail(e, "rtol = %g must be in (0, 1)", o->rtol);
	if (!(o->atol > 0))
		return bl_fail(e, "atol = %g must be > 0", o->atol);
	if (o->atol_v < 0)
		return bl_fail(e, "atol_v = %g must be >= 0", o->atol_v);
	if (!(isfinite(o->t0) && isfinite(o->t1) && o->t1 > o->t0))
		return bl_fail(e, "time span [%g, %g]: need finite t0 < t1", o->t0, o->t1);
	if (o->method != BL_METHOD_BDF && o->method != BL_METHOD_BS23)
		return bl_fail(e, "unknown method %d", (int)o->method);
	if (o->max_order < 0 || o->max_order > 5)
		return bl_fail(e, "max_order = %d must be 0 (default) or 1..5", o->max_order);
	if (o->dt_out < 0)
		return bl_fail(e, "output interval %g must be >= 0", o->dt_out);
	if (o->tout)
		for (int k = 0; k < o->ntout; k++) {
			if (o->tout[k] < o->t0 || o->tout[k] > o->t1)
				return bl_fail(e, "output time %g outside [%g, %g]", o->tout[k], o->t0, o->t1);
			if (k > 0 && o->tout[k] < o->tout[k - 1])
				return bl_fail(e, "output times must ascend (%g after %g)", o->tout[k], o->tout[k - 1]);
		}
	return 0;
}

/* Names state component k (k < n: displacement of dof k, else its
 * velocity) as the signal that records it: v2 / vdot2 for blade 2's shroud,
 * phi2_3 for node 3, ve1 for friction element 1; other dofs (modal
 * coordinates of a reduction) by number; a bristle by its contact. */
static void state_name(const bl_system *s, int64_t k, char *buf, size_t len)
{
	int64_t n = s->n, d = k % n;
	const char *dot = k < n ? "" : "dot";
	static const char *const comp[] = { "v", "psi", "phi" };
	static const char *const disp[] = { "displacement v", "slope psi", "twist phi" };
	static const char *const rate[] = { "velocity dv/dt", "rate dpsi/dt", "rate dphi/dt" };
	for (int b = 0; b < s->nblades; b++) {
		const bl_blade_dofs *bd = &s->blades[b];
		if (d < bd->first || d >= bd->first + bl_blade_nd(bd))
			continue;
		int node = (int)((d - bd->first) / 3) + 1, c = (int)((d - bd->first) % 3);
		if (node == bd->nnodes)
			snprintf(buf, len, "%s%s%d (the %s at the shroud of blade %d, dof %lld)", comp[c], dot,
				 b + 1, k < n ? disp[c] : rate[c], b + 1, (long long)d);
		else
			snprintf(buf, len, "%s%s%d_%d (the %s at node %d of blade %d, dof %lld)", comp[c], dot,
				 b + 1, node, k < n ? disp[c] : rate[c], node, b + 1, (long long)d);
		return;
	}
	const char *what = k < n ? "displacement" : "velocity";
	for (int c = 0; c < s->ncontacts; c++)
		if (s->contacts[c].kt > 0 && s->contacts[c].dof_z == d) {
			snprintf(buf, len, "%s of contact %c of friction element %d (contact stiffness, dof %lld)",
				 k < n ? "the integral of the bristle deflection" : "the bristle deflection z",
				 s->contacts[c].side, s->contacts[c].element + 1, (long long)d);
			return;
		}
	for (int e = 0; e < s->nelements; e++)
		if (s->element_dof[e] == d) {
			snprintf(buf, len, "the %s of ve%d (friction element %d, dof %lld)", what, e + 1, e + 1,
				 (long long)d);
			return;
		}
	snprintf(buf, len, "the %s of dof %lld", what, (long long)d);
}

/* text for a failure: the time and the dof */
static void fail_text(drv *d, bl_err *e, double t)
{
	bl_ode *ode = d->r.ode;
	int64_t k;
	char why[512];
	snprintf(why, sizeof why, "%.300s", e ? e->msg : "");
	d->res->status = BL_RUN_FAILED;
	d->res->t_fail = t;
	if (d->r.sunmsg[0]) {
		size_t l = strlen(why);
		snprintf(why + l, sizeof why - l, "; %.200s", d->r.sunmsg);
	}
	char name[200];
	if (ode->bad_idx >= 0) {
		k = ode->bad_idx;
		d->res->bad_dof = k;
		state_name(ode->s, k, name, sizeof name);
		bl_fail(e, "not finite at t = %.9g s: %s or its rate (%s)", ode->bad_t, name, why);
		return;
	}
	k = d->st->worst(&d->r);
	d->res->bad_dof = -1;
	if (k >= 0) {
		state_name(ode->s, k, name, sizeof name);
		bl_fail(e, "solver failure at t = %.9g s: %s; largest local error in %s", t, why, name);
	} else
		bl_fail(e, "solver failure at t = %.9g s: %s", t, why);
}

/* A displacement or rotation beyond BL_DIVERGED (m or rad) is a diverging
 * run, not a vibration: the model is linear for small vibrations of blades
 * a fraction of a metre long. Left alone, such a run ends "done" with
 * values of 1e23 m. */
#define BL_DIVERGED 1e3

/* A stop the output callback asked for: an interruption if Ctrl-C is what
 * made it ask (the callback checks for it too), else a stop. */
static bl_run_status stop_status(const bl_run_opts *o)
{
	return o->interrupt && *o->interrupt ? BL_RUN_INTERRUPTED : BL_RUN_STOPPED;
}

/* Fails the run if the state y (at t) has diverged; 0 if not. */
static int check_diverged(drv *d, double t, bl_err *e)
{
	const double *y = N_VGetArrayPointer(d->r.y);
	int64_t n = d->r.n, k = -1;
	double big = 0;
	for (int64_t j = 0; j < n; j++)
		if (fabs(y[j]) > big) {
			big = fabs(y[j]);
			k = j;
		}
	if (!(big > BL_DIVERGED) || k < 0)
		return 0;
	char name[200];
	state_name(d->r.ode->s, k, name, sizeof name);
	d->res->status = BL_RUN_FAILED;
	d->res->t_fail = t;
	d->res->bad_dof = k;
	return bl_fail(e, "diverging at t = %.9g s: %s = %.6g, beyond %g (m or rad; the model is for small "
		       "vibrations)", t, name, y[k], BL_DIVERGED);
}

/* Fails the run if it diverged or took more than max_steps; 0 if not. */
static int step_limits(drv *d, double t, long max_steps, bl_err *e)
{
	if (check_diverged(d, t, e))
		return -1;
	if (++d->steps > max_steps) {   /* one internal step per step() */
		bl_fail(e, "more than max_steps = %ld steps", max_steps);
		fail_text(d, e, t);
		return -1;
	}
	return 0;
}

/* a kink at t: restart there, state (and sensitivities) from the
 * interpolant, so each piece of the law is smooth */
static int root_restart(drv *d, double t, double tb, double *quad, bl_err *e)
{
	d->r.nevents++;
	if (d->st->dky(&d->r, t, d->yo, quad, d->so) < 0 || (d->st->stats(&d->r, &d->acc), 0) ||
	    d->st->reinit(&d->r, t, d->yo, quad, (const double *const *)d->so, e)) {
		fail_text(d, e, t);
		return -1;
	}
	d->acc.restarts++;
	if (d->st->set_stop(&d->r, tb, e)) { fail_text(d, e, t); return -1; }
	return 0;
}

/* (re)starts the stepper at t, state d->yo, for the piece [t, tb], whose
 * force state is taken inside it (the left limit at tb) */
static int start_piece(drv *d, double t, double tb, const double *quad, int started, bl_err *e)
{
	bl_ode *ode = d->r.ode;
	ode->use_ref = 1;
	ode->t_ref = 0.5 * (t + tb);
	int rc = started ? d->st->reinit(&d->r, t, d->yo, quad, (const double *const *)d->so, e)
			 : d->st->create(&d->r, t, d->yo, e);
	if (rc) { fail_text(d, e, t); return -1; }
	if (started) d->acc.restarts++;
	if (d->st->set_stop(&d->r, tb, e)) { fail_text(d, e, t); return -1; }
	return 0;
}

/* steps from t to the piece's end tb, serving the outputs on the way;
 * 0 at tb, 1 stopped (interrupt or callback), -1 failure */
static int run_piece(drv *d, double t, double tb, double *quad, bl_err *e)
{
	const bl_run_opts *o = d->r.o;
	long max_steps = o->max_steps > 0 ? o->max_steps : 100000000L;
	for (;;) {
		double tr;
		if (o->interrupt && *o->interrupt) {
			d->res->status = BL_RUN_INTERRUPTED;
			d->res->t_end = t;
			return 1;
		}
		int f = d->st->step(&d->r, &tr, e);
		if (f == BLI_STEP_FAIL) { fail_text(d, e, tr); return -1; }
		d->r.ode->bad_idx = -1;  /* the step succeeded: earlier trouble is gone */
		int st = deliver_upto(d, f == BLI_STEP_TSTOP ? tb : tr, e);
		if (st < 0) { fail_text(d, e, tr); return -1; }
		t = (f == BLI_STEP_TSTOP) ? tb : tr;
		d->res->t_end = t;
		if (st > 0) { d->res->status = stop_status(o); return 1; }
		if (step_limits(d, t, max_steps, e))
			return -1;
		if (f == BLI_STEP_TSTOP || t >= tb)
			return 0;
		if (f == BLI_STEP_ROOT && root_restart(d, t, tb, quad, e))
			return -1;
	}
}

/* integrate piece by piece; returns 0, 1 (stopped) or -1 (failure) */
static int run_pieces(drv *d, const double *y0, bl_err *e)
{
	const bl_run_opts *o = d->r.o;
	double t = o->t0, quad[3] = { 0, 0, 0 };

	memcpy(d->yo, y0, (size_t)(2 * d->r.n) * sizeof(double));
	while (out_time(&d->it) <= o->t0 + tiny_at(o->t0))
		if (deliver(d, o->t0, y0, quad)) {
			d->res->status = stop_status(o);
			return 1;
		}
	for (int started = 0; t < o->t1; started = 1) {
		double tb = next_edge(d->r.ode->s, t);
		if (tb > o->t1 - tiny_at(o->t1)) tb = o->t1;
		if (start_piece(d, t, tb, quad, started, e))
			return -1;
		int rc = run_piece(d, t, tb, quad, e);
		if (rc)
			return rc;
		/* state (and sensitivities) at the end of the piece, for the restart */
		if (d->st->dky(&d->r, tb, d->yo, quad, d->so) < 0) {
			bl_fail(e, "interpolation at %.9g failed", tb);
			fail_text(d, e, tb);
			return -1;
		}
		if (tb < o->t1)
			d->st->stats(&d->r, &d->acc);  /* counters restart with reinit */
		t = tb;
	}
	return 0;
}

/* d->so: np vectors of 2n, s(t0) (the spec's s0, or 0), in one block after their
 * pointers; stays NULL without sensitivities */
static int sens_alloc(drv *d)
{
	const bl_sens_spec *sp = d->r.o->sens;
	if (!sp)
		return 0;
	size_t n2 = (size_t)(2 * d->r.n), np = (size_t)sp->np;
	d->so = calloc(1, np * sizeof(double *) + np * n2 * sizeof(double));
	if (!d->so)
		return -1;
	double *x = (double *)(d->so + np);
	for (size_t k = 0; k < np; k++)
		d->so[k] = x + k * n2;
	for (size_t k = 0; sp->s0 && k < np; k++)
		memcpy(d->so[k], sp->s0[k], n2 * sizeof(double));
	return 0;
}

/* The initial state y0[2n] from o (zero where not given); -1 if not finite. */
static int initial_state(const bl_run_opts *o, int64_t n, double *y0, bl_err *e)
{
	if (o->q0) memcpy(y0, o->q0, (size_t)n * sizeof(double));
	if (o->qd0) memcpy(y0 + n, o->qd0, (size_t)n * sizeof(double));
	for (int64_t k = 0; k < 2 * n; k++)
		if (!isfinite(y0[k]))
			return bl_fail(e, "initial state not finite at %s of dof %lld",
				       k < n ? "displacement" : "velocity", (long long)(k % n));
	return 0;
}

/* The buffers, the initial state y0 (allocated), the events and the
 * SUNDIALS context of the run d; -1 on failure (the caller frees). */
static int drv_setup(drv *d, double **y0, bl_err *e)
{
	const bl_run_opts *o = d->r.o;
	int64_t n = d->r.n;
	*y0 = calloc((size_t)(2 * n), sizeof(double));
	d->yo = malloc((size_t)(2 * n) * sizeof(double));
	d->slip = malloc((size_t)(d->r.ode->nc + 1) * sizeof(double));
	d->ftan = malloc((size_t)(d->r.ode->nc + 1) * sizeof(double));
	if (!*y0 || !d->yo || !d->slip || !d->ftan || sens_alloc(d))
		return bl_fail(e, "out of memory");
	if (initial_state(o, n, *y0, e))
		return -1;
	const double *y = *y0;
	d->e0 = bli_kinetic(d->r.ode, y + n) + bli_potential(d->r.ode, y) + bli_stored(d->r.ode, y + n);
	if (o->events && setup_roots(&d->r, e))
		return -1;
	if (SUNContext_Create(NULL, &d->r.ctx) != 0)
		return bl_fail(e, "SUNContext_Create failed");
	return 0;
}

int bl_integrate(const bl_system *s, const bl_run_opts *o, bl_output_fn out, void *ctx,
		 bl_run_result *res, bl_err *e)
{
	bl_run_result dummy;
	if (!res) res = &dummy;
	memset(res, 0, sizeof *res);
	res->status = BL_RUN_FAILED;
	res->bad_dof = -1;
	double w0 = now_s();
	if (!o || check_opts(o, e) || check_sens(o, s->n, e))
		return -1;
	drv d;
	memset(&d, 0, sizeof d);
	d.res = res;
	d.out = out;
	d.ctx = ctx;
	d.st = o->method == BL_METHOD_BS23 ? &bli_arkode_stepper : &bli_cvode_stepper;
	d.r.o = o;
	res->t_end = o->t0;
	out_init(&d.it, o);
	d.r.ode = bl_ode_new(s, e);
	if (!d.r.ode)
		return -1;
	d.r.n = s->n;
	d.r.atol_v = o->atol_v > 0 ? o->atol_v : 1000.0 * o->atol;
	int rc = -1;
	double *y0 = NULL;
	if (drv_setup(&d, &y0, e) == 0)
		rc = run_pieces(&d, y0, e);
	if (d.r.mem)
		fill_stats(&d, &res->stats);
	if (rc == 0) {
		res->status = BL_RUN_DONE;
		res->t_end = o->t1;
	}
	if (rc > 0) rc = 0;
	d.st->destroy(&d.r);
	if (d.r.ctx) SUNContext_Free(&d.r.ctx);
	bl_ode_free(d.r.ode);
	free(d.r.rc); free(d.r.rv);
	free(y0); free(d.yo); free(d.slip); free(d.ftan); free(d.so);
	res->wall_s = now_s() - w0;
	return rc;
}
