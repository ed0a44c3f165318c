/* sh_bl_cmd_run.c: the run command: integrate the current model in time and
 * record the signals the user names.
 *
 * The run spans [t0, t0 + duration]: t0 = 0 from rest, or with init=RUN the
 * time t_state of RUN's final state (q, q'), which is the initial state, so
 * the forces (functions of the absolute time) continue in phase. Every run
 * keeps its final state (sh_run.q_end). With steady=TOL the run stops at the
 * end of the first period at which the response is steady
 * (sh_bl_run_steady.c); duration= is then the limit. */
#include "sh_bl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

const lfi_keyspec sh_keys_run[] = {
	{ "name", LFI_KEY_STRING, 0, NULL, "name of the run (default run1, run2, ...)" },
	{ "duration", LFI_KEY_DOUBLE, 0, NULL, "simulated time, s (default 1; with steady=, the limit, default 10)" },
	{ "init", LFI_KEY_STRING, 0, NULL, "a run (same model and reduce=) whose final state and time this run starts from" },
	{ "steady", LFI_KEY_DOUBLE, 0, NULL, "stop once the peak |x| of the first signal changes by less than this (relative) from period to period, twice in a row" },
	{ "period", LFI_KEY_DOUBLE, 0, NULL, "steady=: the period, s (default 1/f of the harmonic excitation, or the pulse period)" },
	{ "method", LFI_KEY_ENUM, 0, "bdf|bs23", "integrator (default bdf)" },
	{ "rtol", LFI_KEY_DOUBLE, 0, NULL, "relative tolerance (default 1e-6)" },
	{ "atol", LFI_KEY_DOUBLE, 0, NULL, "absolute tolerance on displacements, m or rad (default 1e-10)" },
	{ "dt", LFI_KEY_DOUBLE, 0, NULL, "output interval, s (default 1e-4)" },
	{ "events", LFI_KEY_BOOL, 0, NULL, "restart at the kinks of the friction law" },
	{ "record", LFI_KEY_STRING, 0, NULL, "list of signal names (default v and slip of every blade and contact)" },
	{ "out", LFI_KEY_STRING, 0, NULL, "none (default), - for standard output, or a file" },
	{ "max_steps", LFI_KEY_INT, 0, NULL, "limit on solver steps" },
	{ "quiet", LFI_KEY_BOOL, 0, NULL, "no statistics line on standard error" },
	{ "reduce", LFI_KEY_INT, 0, NULL, "Craig-Bampton reduction: fixed-interface modes kept per blade (default none)" },
	{ NULL, 0, 0, NULL, NULL }
};

#define ROWS_MAX_BYTES (4.0 * 1024 * 1024 * 1024)
/* The most solver steps max_steps= accepts. */
#define MAX_STEPS_LIMIT 2000000000LL
/* duration= of a run with steady= when not given, s. */
#define STEADY_DURATION 10.0
/* Fewest output samples a period that steady= accepts (its peaks). */
#define STEADY_MIN_SAMPLES 10

typedef struct run_ctx {
	lfi_interp *in;
	const bl_system *sys;
	sh_run *run;
	double t0, t1;
	sh_steady *steady;      /* steady=: the test; NULL: none */
	int is_steady;          /* steady= reached */
	int progress;
	double last_print;
	int oom;
	const char *written;     /* interrupted: the out= file written with the samples so far */
	double wall0;            /* when the run started (wall clock, s) */
} run_ctx;

static double wall_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int record(void *p, double t, const double *q, const double *qd, const bl_run_info *info)
{
	run_ctx *c = p;
	sh_run *r = c->run;
	int w = r->nsig + 1;
	if (r->nrows == r->cap) {
		long cap = r->cap ? 2 * r->cap : 1024;
		double *d = realloc(r->data, (size_t)cap * (size_t)w * sizeof *d);
		if (!d) {
			c->oom = 1;
			return 1;
		}
		r->data = d;
		r->cap = cap;
	}
	double *row = r->data + r->nrows * w;
	row[0] = t;
	for (int k = 0; k < r->nsig; k++)
		row[1 + k] = sh_signal_value(&r->sig[k], c->sys, t, q, qd, info);
	r->nrows++;
	if (r->q_end) {   /* q and qd are consecutive: the state y */
		memcpy(r->q_end, q, (size_t)(2 * info->n) * sizeof *q);
		r->n_end = info->n;
		r->t_state = t;
	}
	if (c->steady && sh_steady_check(c->steady, r)) {
		c->is_steady = 1;
		return 1;
	}
	if (c->progress) {
		double now = wall_now();
		if (now - c->last_print > 0.25) {
			/* the time left, from the pace so far (not for steady=, whose end is unknown) */
			double frac = (t - c->t0) / (c->t1 - c->t0), left = (now - c->wall0) * (1 - frac) / frac;
			char eta[48] = "";
			if (!c->steady && frac > 0.01 && isfinite(left))
				snprintf(eta, sizeof eta, ", about %.0f s left", left);
			fprintf(stderr, "\r\033[Krun %s: t = %.4g s of %g (%.0f%%%s) ", r->name, t, c->t1, 100 * frac, eta);
			c->last_print = now;
		}
	}
	return lfi_interrupted(c->in) ? 1 : 0;
}

/* The choices of method=, by index. */
enum { METHOD_KEY_BDF, METHOD_KEY_BS23 };

lfi_status sh_solver_keys(lfi_interp *in, lfi_keys *k, bl_run_opts *o)
{
	int method = o->method == BL_METHOD_BS23 ? METHOD_KEY_BS23 : METHOD_KEY_BDF;
	if (lfi_keys_enum(in, k, "method", method, &method) ||
	    lfi_keys_double(in, k, "rtol", o->rtol, &o->rtol) || lfi_keys_double(in, k, "atol", o->atol, &o->atol))
		return LFI_ERROR;
	o->method = method == METHOD_KEY_BS23 ? BL_METHOD_BS23 : BL_METHOD_BDF;
	if (!(o->rtol >= 1e-14 && o->rtol <= 0.1)) {
		lfi_keys_error(in, k, "rtol", "got %g; must be 1e-14 ... 0.1", o->rtol);
		return LFI_ERROR;
	}
	if (!(o->atol > 0 && o->atol < 1)) {
		lfi_keys_error(in, k, "atol", "got %g; must lie in (0, 1)", o->atol);
		return LFI_ERROR;
	}
	return LFI_OK;
}

/* Options from the keys; checks ranges and the size of the record. */
static lfi_status run_options(lfi_interp *in, lfi_keys *k, bl_run_opts *o, int nsig)
{
	int ev = o->events;
	long long ms = 0;
	double dflt = lfi_keys_has(k, "steady") ? STEADY_DURATION : 1.0;
	if (lfi_keys_double(in, k, "duration", dflt, &o->t1) || sh_solver_keys(in, k, o) ||
	    lfi_keys_double(in, k, "dt", 1e-4, &o->dt_out) || lfi_keys_bool(in, k, "events", ev, &ev) ||
	    lfi_keys_int(in, k, "max_steps", 0, &ms))
		return LFI_ERROR;
	o->events = ev;
	if (lfi_keys_has(k, "max_steps") && !(ms >= 1 && ms <= MAX_STEPS_LIMIT)) {
		lfi_keys_error(in, k, "max_steps", "got %lld; must be 1 ... %lld (default 100000000)", ms, MAX_STEPS_LIMIT);
		return LFI_ERROR;
	}
	o->max_steps = (long)ms;
	if (!(o->t1 > 0) || !isfinite(o->t1)) {
		lfi_keys_error(in, k, "duration", "got %g; must be > 0", o->t1);
		return LFI_ERROR;
	}
	if (!(o->dt_out > 0) || !isfinite(o->dt_out)) {
		lfi_keys_error(in, k, "dt", "got %g; must be > 0", o->dt_out);
		return LFI_ERROR;
	}
	double rows = floor(o->t1 / o->dt_out) + 2, bytes = rows * (nsig + 1) * 8.0;
	if (bytes > ROWS_MAX_BYTES) {
		/* the key the user gave last of the two is the likelier mistake: duration= unless dt= was given */
		lfi_keys_error(in, k, lfi_keys_has(k, "dt") ? "dt" : "duration",
			       "dt = %g over %g s gives %.3g samples of %d columns, %.3g GB: "
			       "too large (the limit is %.0f GB); shorten duration=, raise dt or record fewer signals",
			       o->dt_out, o->t1, rows, nsig + 1, bytes / 1e9, ROWS_MAX_BYTES / 1e9);
		return LFI_ERROR;
	}
	return LFI_OK;
}

static void run_report(const sh_run *r)
{
	const bl_stats *st = &r->res.stats;
	fprintf(stderr, "run %s: %s, t = %g s, %ld steps, %ld rhs, %ld jac, %ld setups, %ld err-test fails, "
		"%ld newton fails, %ld restarts, %.3g s wall\n",
		r->name, bl_method_name(r->method), r->res.t_end, st->steps, st->rhs_evals, st->jac_evals,
		st->lin_setups, st->err_test_fails, st->nonlin_conv_fails, st->restarts, r->res.wall_s);
}

/* Writes the run's table into the open file f (NULL: out=none). */
static lfi_status run_output(lfi_interp *in, const sh_run *r, sh_afile *f, const char *out)
{
	if (!f)
		return LFI_OK;
	return sh_afile_done(in, f, sh_run_write(f, r, NULL, 0, -INFINITY, INFINITY), out);
}

/* init=RUN: the run starts from RUN's final state at its time (o->t1 holds
 * the duration and becomes the end). n: dofs of the system integrated. */
static lfi_status run_init(lfi_interp *in, sh_session *s, lfi_keys *k, int64_t n, bl_run_opts *o)
{
	const char *name = NULL;
	if (lfi_keys_string(in, k, "init", NULL, &name))
		return LFI_ERROR;
	if (!name)
		return LFI_OK;
	const sh_run *a = sh_find_run(s, name);
	if (!a) {
		lfi_keys_error(in, k, "init", "no run named '%s'", name);
		return LFI_ERROR;
	}
	if (a->n_end <= 0 || !a->q_end) {
		lfi_error(in, "run init=%s: %s has no final state to start from (a failed run, or a result "
			  "that keeps none)", name, name);
		return LFI_ERROR;
	}
	if (a->n_end != n) {
		lfi_error(in, "run init=%s: %s has %lld states, this model has %lld (another model, or reduce= "
			  "differs?)", name, name, (long long)(2 * a->n_end), (long long)(2 * n));
		return LFI_ERROR;
	}
	o->q0 = a->q_end;
	o->qd0 = a->q_end + n;
	o->t0 = a->t_state;
	o->t1 += a->t_state;
	return LFI_OK;
}

/* steady=TOL and period=S into st (*use = 0 without steady=); the period
 * from the excitation of sys unless given. */
static lfi_status run_steady_keys(lfi_interp *in, lfi_keys *k, const bl_system *sys, const bl_run_opts *o,
				  sh_steady *st, int *use)
{
	double tol, T;
	*use = 0;
	if (lfi_keys_has(k, "period") && !lfi_keys_has(k, "steady")) {
		lfi_keys_error(in, k, "period", "only goes with steady=");
		return LFI_ERROR;
	}
	if (!lfi_keys_has(k, "steady"))
		return LFI_OK;
	if (lfi_keys_double(in, k, "steady", 0, &tol) || lfi_keys_double(in, k, "period", sh_steady_period(sys), &T))
		return LFI_ERROR;
	if (!(tol > 0 && tol < 1)) {
		lfi_keys_error(in, k, "steady", "got %g; must lie in (0, 1) (a relative change of the peak)", tol);
		return LFI_ERROR;
	}
	if (lfi_keys_has(k, "period") && !(T > 0 && isfinite(T))) {
		lfi_keys_error(in, k, "period", "got %g; must be > 0", T);
		return LFI_ERROR;
	}
	if (!(T > 0)) {
		lfi_keys_error(in, k, "steady", "%s; give the period with period=S",
			       T < 0 ? "the forces have different periods" : "the excitation has no period (not harmonic or pulses)");
		return LFI_ERROR;
	}
	if (o->dt_out > T / STEADY_MIN_SAMPLES) {
		lfi_keys_error(in, k, "steady", "dt = %g s gives fewer than %d samples a period of %g s; lower dt",
			       o->dt_out, STEADY_MIN_SAMPLES, T);
		return LFI_ERROR;
	}
	sh_steady_init(st, T, tol, o->t0);
	*use = 1;
	return LFI_OK;
}

/* The line on standard error of a steady= run. */
static void steady_report(const sh_run *r, const sh_steady *st)
{
	fprintf(stderr, "run %s: steady after %d periods of %g s (t = %g s): the peak of %s changed by %.3g %% in "
		"the last period (steady=%g)\n", r->name, st->periods, st->T, r->t_state, r->sig[0].name,
		100 * st->change, st->tol);
}

/* The run's outcome: LFI_OK, or the error for a failure, an interruption,
 * no memory or steady= not reached; the samples are kept in every case. */
static lfi_status run_outcome(lfi_interp *in, const run_ctx *c, int rc, const bl_err *e)
{
	sh_run *r = c->run;
	if (c->oom) {
		lfi_error(in, "run %s: out of memory after %ld samples (t = %g s); the samples so far are kept", r->name, r->nrows, r->res.t_end);
		return LFI_ERROR;
	}
	if (rc != 0) {
		lfi_error(in, "run %s failed: %s; the %ld sample%s up to t = %g s %s kept", r->name, e->msg, r->nrows,
			  r->nrows == 1 ? "" : "s", r->res.t_end, r->nrows == 1 ? "is" : "are");
		return LFI_ERROR;
	}
	if (r->res.status == BL_RUN_STOPPED || r->res.status == BL_RUN_INTERRUPTED) {
		lfi_error(in, "run %s interrupted at t = %g s; the %ld samples so far are kept%s%s", r->name,
			  r->res.t_end, r->nrows, c->written ? " and written to " : "", c->written ? c->written : "");
		return LFI_ERROR;
	}
	if (c->steady && !c->is_steady) {
		lfi_error(in, "run %s: not steady after %g s (%d periods): the peak of %s still changed by %.3g %% "
			  "per period (steady=%g); the %ld samples are kept", r->name, c->t1 - c->t0,
			  c->steady->periods, r->sig[0].name, 100 * c->steady->change, c->steady->tol, r->nrows);
		return LFI_ERROR;
	}
	return LFI_OK;
}

/* Keys, output file, reduction, initial state and steady test of a run;
 * *f and *red are set (NULL if none) and left for the caller to free. */
static lfi_status run_setup(lfi_interp *in, sh_session *s, lfi_keys *k, const bl_system *sys, sh_run *r,
			    bl_run_opts *o, sh_afile **f, bl_reduction **red, sh_steady *st, int *use_steady)
{
	const char *out;
	*f = NULL;
	*red = NULL;
	if (sh_signal_keys(in, k, sys, &r->sig, &r->nsig) || run_options(in, k, o, r->nsig) ||
	    lfi_keys_string(in, k, "out", "none", &out))
		return LFI_ERROR;
	/* open the output first: a bad path is reported before the work */
	char err[600];
	if (strcmp(out, "none") != 0 && !(*f = sh_afile_open(out, err, sizeof err))) {
		lfi_keys_error(in, k, "out", "%s", err);
		return LFI_ERROR;
	}
	r->method = o->method;
	if (sh_reduce_keys(in, k, sys, r->sig, r->nsig, red) != LFI_OK)
		return LFI_ERROR;
	const bl_system *run_sys = *red ? bl_reduction_system(*red) : sys;
	if (run_init(in, s, k, run_sys->n, o) || run_steady_keys(in, k, sys, o, st, use_steady))
		return LFI_ERROR;
	if (!(r->q_end = malloc((size_t)(2 * run_sys->n) * sizeof *r->q_end))) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	return LFI_OK;
}

static lfi_status run_integrate(lfi_interp *in, sh_session *s, lfi_keys *k, const bl_system *sys, sh_run *r)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	const char *out;
	int quiet, use_steady = 0;
	sh_afile *f = NULL;
	bl_reduction *red = NULL;
	sh_steady st;
	if (lfi_keys_string(in, k, "out", "none", &out) || lfi_keys_bool(in, k, "quiet", 0, &quiet) ||
	    run_setup(in, s, k, sys, r, &o, &f, &red, &st, &use_steady)) {
		if (f)
			sh_afile_abort(f);
		bl_reduction_free(red);
		return LFI_ERROR;
	}
	sh_warn_model(s, sys);
	sh_warn_sampling(sys, o.dt_out, o.t1 - o.t0);
	const bl_system *run_sys = red ? bl_reduction_system(red) : sys;
	run_ctx c = { in, run_sys, r, o.t0, o.t1, use_steady ? &st : NULL, 0, isatty(2), wall_now(), 0, NULL, wall_now() };
	o.interrupt = lfi_interrupt_flag(in);   /* after every step, not only at outputs */
	bl_err e = { "" };
	int rc = bl_integrate(run_sys, &o, record, &c, &r->res, &e);
	for (int i = 0; i < r->nsig; i++)
		r->sig[i].red = NULL;
	bl_reduction_free(red);
	if (rc != 0 || r->n_end == 0) {   /* a failed run keeps no state to go on from */
		free(r->q_end);
		r->q_end = NULL;
		r->n_end = 0;
	}
	if (c.is_steady && r->res.status == BL_RUN_STOPPED) {   /* steady: done at that output */
		r->res.status = BL_RUN_DONE;
		r->res.t_end = r->t_state;
		snprintf(r->status_msg, sizeof r->status_msg, "steady after %d periods", st.periods);
	}
	if (c.progress)
		fprintf(stderr, "\r\033[K");
	if (!quiet)
		run_report(r);
	if (c.is_steady && !quiet)
		steady_report(r, &st);
	if (f && r->res.status == BL_RUN_INTERRUPTED && r->nrows > 0 && !c.oom) {
		/* Ctrl-C: the samples so far go to out= as well (atomically) */
		char err[600];
		int bad = sh_run_write(f, r, NULL, 0, -INFINITY, INFINITY);
		if (bad)
			sh_afile_abort(f);
		else if (sh_afile_commit(f, err, sizeof err) == 0)
			c.written = out;
		f = NULL;
	}
	lfi_status stt = run_outcome(in, &c, rc, &e);
	if (stt == LFI_OK)
		return run_output(in, r, f, out);
	if (f)
		sh_afile_abort(f);
	return stt;
}

lfi_status sh_cmd_run(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_run, 0, 0);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	bl_system *sys = NULL;
	sh_run *r = calloc(1, sizeof *r);
	const char *name;
	char dflt[32];
	snprintf(dflt, sizeof dflt, "run%u", s->run_counter + 1);
	if (!r) {
		lfi_error(in, "out of memory");
		goto out;
	}
	if (lfi_keys_string(in, k, "name", dflt, &name))
		goto out;
	if (!sh_name_ok(in, name, 1))
		goto out;
	snprintf(r->name, sizeof r->name, "%s", name);
	if (!(sys = sh_assemble(in, s)))
		goto out;
	st = run_integrate(in, s, k, sys, r);
	if (r->nrows > 0 || st == LFI_OK) {
		sh_run_describe(r, s->model, "run");
		if (sh_put_run(s, r)) {
			lfi_error(in, "out of memory");
			st = LFI_ERROR;
			goto out;
		}
		s->run_counter++;
		if (st == LFI_OK)
			lfi_set_result(in, r->name);
		r = NULL;
	}
out:
	sh_run_free(r);
	bl_system_free(sys);
	lfi_keys_free(k);
	return st;
}
