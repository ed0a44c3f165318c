/* sh_hb_cmd.c: the hbm command: the periodic steady state at the current
 * excitation by harmonic balance (bl_hb.h), started from the linear
 * solution, kept as a run of one period sampled (so table, stat, plot and
 * compare take it), with Newton's statistics and the stability (Hill or
 * the monodromy, stability=) on standard error. */
#include "sh_hb.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

const lfi_keyspec sh_keys_hbm[] = {
	{ "name", LFI_KEY_STRING, 0, NULL, "name of the run (default run1, run2, ...)" },
	{ "harmonics", LFI_KEY_INT, 0, NULL, "harmonics H of the Fourier series (default 9)" },
	{ "samples", LFI_KEY_INT, 0, NULL, "AFT samples of a period, >= 2H+1 (default 1024)" },
	{ "tol", LFI_KEY_DOUBLE, 0, NULL, "Newton tolerance on ||R|| / ||F|| (default 1e-8)" },
	{ "max_iter", LFI_KEY_INT, 0, NULL, "Newton iterations (default 30)" },
	{ "record", LFI_KEY_STRING, 0, NULL, "list of signal names (default as run)" },
	{ "out", LFI_KEY_STRING, 0, NULL, "none (default), - for standard output, or a file: one period" },
	{ "quiet", LFI_KEY_BOOL, 0, NULL, "no statistics line on standard error" },
	{ "reduce", LFI_KEY_INT, 0, NULL, "Craig-Bampton reduction: fixed-interface modes kept per blade" },
	{ "stability", LFI_KEY_ENUM, 0, SH_HB_STAB_CHOICES, "Floquet multipliers: auto (default: Hill's method or the monodromy, whichever is estimated faster), hill, monodromy (CVODES sensitivities over one period), no; yes = auto" },
	{ "sector", LFI_KEY_BOOL, 0, NULL, "a tuned ring at an integer engine order on one sector (default: if it is one)" },
	{ "check", LFI_KEY_BOOL, 0, NULL, "solve again with H-2 harmonics and report the peaks' change (default yes)" },
	{ NULL, 0, 0, NULL, NULL }
};

static double wall_now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Newton from the linear solution, then Q and the stability */
static lfi_status hbm_solve(lfi_interp *in, sh_hb_setup *u, double *x, double *Q, bl_hb_stats *st,
			    bl_hb_floquet_res *fl)
{
	bl_err e = { "" };
	if (bl_hb_solve_start(u->hb, x, &u->newton, st, &e)) {
		lfi_error(in, "hbm: %s", e.msg);
		return LFI_ERROR;
	}
	bl_hb_expand(u->hb, x, Q);
	fl->mult_max = NAN;
	fl->stable = -1;
	if (u->stability != BL_HB_STAB_NO && bl_hb_stability(u->hb, (bl_hb_stab_method)u->stability, x, 0, fl, &e)) {
		lfi_error(in, "hbm: stability: %s", e.msg);
		return LFI_ERROR;
	}
	return LFI_OK;
}

/* The state at the end of the period (= its start) kept in r, so that
 * `run init=NAME` continues the steady state in time; of the system
 * solved (the reduced one with reduce=K). */
static int hbm_state(const sh_hb_setup *u, const double *Q, sh_run *r)
{
	int64_t n = u->hsys->n;
	double T = 1.0 / bl_hb_freq(u->hb);
	double *q = malloc((size_t)(2 * n) * sizeof *q);
	if (!q)
		return -1;
	bl_hb_state(u->hb, Q, T, q, q + n);
	int rc = sh_run_set_state(r, q, q + n, n, T);
	free(q);
	return rc;
}

static lfi_status hbm_keep(lfi_interp *in, sh_session *s, sh_hb_setup *u, const double *Q, const char *name,
			   double wall)
{
	sh_run *r = calloc(1, sizeof *r);
	if (!r || sh_hb_period(u, Q, r, NULL)) {
		sh_run_free(r);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	snprintf(r->name, sizeof r->name, "%s", name);
	r->nsig = u->nsig;
	r->sig = u->sig;
	for (int i = 0; i < u->nsig; i++)
		r->sig[i].red = NULL;
	u->sig = NULL;
	u->nsig = 0;
	r->res.status = BL_RUN_DONE;
	r->res.t_end = 1.0 / bl_hb_freq(u->hb);
	r->res.wall_s = wall;
	r->res.bad_dof = -1;
	snprintf(r->status_msg, sizeof r->status_msg, "steady state by harmonic balance");
	sh_run_describe(r, s->model, "hbm");
	if (hbm_state(u, Q, r)) {
		sh_run_free(r);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	if (sh_put_run(s, r)) {
		sh_run_free(r);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	s->run_counter++;
	return LFI_OK;
}

static void hbm_report(const char *name, const sh_hb_setup *u, const bl_hb_stats *st, const bl_hb_floquet_res *fl,
		       double conv, int Hc, double wall)
{
	fprintf(stderr, "hbm %s: f = %g Hz, %d harmonics, %d samples, %lld unknowns (%d contact dofs), %d newton "
		"iterations, residual %.3g", name, bl_hb_freq(u->hb), bl_hb_harmonics(u->hb), bl_hb_samples(u->hb),
		(long long)bl_hb_size(u->hb), bl_hb_ncdof(u->hb), st->iters, st->resid);
	bl_hb_stab_method m = (bl_hb_stab_method)u->stability;
	if (m == BL_HB_STAB_AUTO)
		m = bl_hb_stability_choice(u->hb);
	if (fl->stable >= 0)
		fprintf(stderr, ", floquet max %.6g (%s) by %s", fl->mult_max, fl->stable ? "stable" : "unstable",
			m == BL_HB_STAB_HILL ? "Hill's method" : "the monodromy");
	if (fl->stable >= 0 && m == BL_HB_STAB_MONO)
		fprintf(stderr, " (|y(T) - y(0)| %.2g of |y(0)|)", fl->closure);
	if (!isnan(conv))
		fprintf(stderr, ", peaks %.2g %% from %d harmonics", 100 * conv, Hc);
	fprintf(stderr, ", %.3g s wall\n", wall);
}

/* check=: the change of the peaks from H - 2 harmonics, warned above
 * SH_HB_CONV_WARN even with quiet=yes */
static double hbm_check(lfi_interp *in, lfi_keys *k, sh_session *s, sh_hb_setup *u, const double *x,
			const double *Q, int *Hc, int *bad)
{
	int check;
	*Hc = 0;
	if ((*bad = lfi_keys_bool(in, k, "check", 1, &check) != LFI_OK) || !check)
		return NAN;
	double conv = sh_hb_conv(s, u, x, Q, Hc);
	if (conv > SH_HB_CONV_WARN)
		fprintf(stderr, "warning: hbm: the peaks change by %.3g %% from %d to %d harmonics: the balance has not "
			"converged in the harmonics (a contact near sticking slips in short bursts?) and may be off "
			"by more; raise harmonics= and samples=, or check it with run steady=\n", 100 * conv, *Hc,
			bl_hb_harmonics(u->hb));
	return conv;
}

static lfi_status hbm_write(lfi_interp *in, sh_session *s, const char *name, const char *out)
{
	if (strcmp(out, "none") == 0)
		return LFI_OK;
	char err[600];
	sh_afile *f = sh_afile_open(out, err, sizeof err);
	if (!f) {
		lfi_error(in, "hbm: out=%s: %s", out, err);
		return LFI_ERROR;
	}
	return sh_afile_done(in, f, sh_run_write(f, sh_find_run(s, name), NULL, 0, -INFINITY, INFINITY), out);
}

lfi_status sh_cmd_hbm(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_hbm, 0, 0);
	if (!k)
		return LFI_ERROR;
	double t0 = wall_now();
	char dflt[32], name[SH_NAME_MAX];
	const char *nm, *out;
	snprintf(dflt, sizeof dflt, "run%u", s->run_counter + 1);
	sh_hb_setup u = { 0 };
	double *x = NULL, *Q = NULL;
	bl_hb_stats st = { 0 };
	bl_hb_floquet_res fl = { 0 };
	lfi_status rc = LFI_ERROR;
	if (lfi_keys_string(in, k, "name", dflt, &nm) || !sh_name_ok(in, nm, 1) ||
	    lfi_keys_string(in, k, "out", "none", &out))
		goto done;
	snprintf(name, sizeof name, "%s", nm);
	if (sh_hb_prepare(in, s, k, &u))
		goto done;
	x = calloc((size_t)bl_hb_size(u.hb) + 1, sizeof *x);
	Q = calloc((size_t)(u.hsys->n * (2 * bl_hb_harmonics(u.hb) + 1)), sizeof *Q);
	if (!x || !Q) {
		lfi_error(in, "out of memory");
		goto done;
	}
	if (hbm_solve(in, &u, x, Q, &st, &fl))
		goto done;
	int Hc, bad;
	double conv = hbm_check(in, k, s, &u, x, Q, &Hc, &bad), wall = wall_now() - t0;
	if (bad)
		goto done;
	if (!u.quiet)
		hbm_report(name, &u, &st, &fl, conv, Hc, wall);
	if (hbm_keep(in, s, &u, Q, name, wall) || hbm_write(in, s, name, out))
		goto done;
	lfi_set_result(in, name);
	rc = LFI_OK;
done:
	free(x);
	free(Q);
	sh_hb_setup_free(&u);
	lfi_keys_free(k);
	return rc;
}
