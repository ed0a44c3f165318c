/* sh_frc_cmd.c: the frc command: the frequency response curve of the
 * current model by pseudo-arclength continuation of its harmonic balance
 * (bl_hb_frc), the excitation phase following the frequency as the magnet
 * geometry makes it. Each point gives max |x(t)| over the period of every
 * record= signal and, unless stability=no, the largest Floquet
 * multiplier (Hill or the monodromy, bl_hb_stability). The curve is kept
 * as a run (abscissa f in the time column), and written as
 * "# f/Hz <signal>_amp/<unit> ... stable floquet_max". */
#include "sh_hb.h"
#include "sh_frc_param.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* frc computes the stability at every point by default when one costs at
 * most this (s, bl_hb_stability_cost). A point of the curve costs about 3
 * ms on the reduced couple (reduce=2, H = 9), Hill there 0.06 s: at every
 * point (237 of them) frc took 23 s instead of 0.8 s; on the full couple
 * Hill takes 0.9 s. With H = 5 reduced, 0.008 s. */
#define SH_FRC_STAB_EVERY_S 0.02

const lfi_keyspec sh_keys_frc[] = {
	{ "from", LFI_KEY_DOUBLE, 1, NULL, "first value of the parameter (the frequency, Hz, unless param=)" },
	{ "to", LFI_KEY_DOUBLE, 1, NULL, "last value of the parameter" },
	{ "param", LFI_KEY_ENUM, 0, SH_FRC_PARAM_CHOICES, "parameter continued at the current frequency: amplitude (F0, N), pull (F_p of every element, N), me (m_e of every element, kg), speed (rpm); default frequency" },
	{ "name", LFI_KEY_STRING, 0, NULL, "name of the curve kept as a run (default run1, ...)" },
	{ "harmonics", LFI_KEY_INT, 0, NULL, "harmonics H (default 9)" },
	{ "samples", LFI_KEY_INT, 0, NULL, "AFT samples of a period, >= 2H+1 (default 1024)" },
	{ "tol", LFI_KEY_DOUBLE, 0, NULL, "Newton tolerance on ||R|| / ||F|| (default 1e-8)" },
	{ "max_iter", LFI_KEY_INT, 0, NULL, "corrector iterations per step (default 12)" },
	{ "step", LFI_KEY_DOUBLE, 0, NULL, "first arclength step, scaled units (default 0.05)" },
	{ "step_max", LFI_KEY_DOUBLE, 0, NULL, "largest arclength step (default 0.5)" },
	{ "record", LFI_KEY_STRING, 0, NULL, "list of signal names (default as run)" },
	{ "out", LFI_KEY_STRING, 0, NULL, "none (default), - for standard output, or a file" },
	{ "quiet", LFI_KEY_BOOL, 0, NULL, "no statistics line on standard error" },
	{ "reduce", LFI_KEY_INT, 0, NULL, "Craig-Bampton reduction: fixed-interface modes kept per blade" },
	{ "stability", LFI_KEY_ENUM, 0, SH_HB_STAB_CHOICES, "Floquet multipliers: auto (default: Hill or the monodromy, whichever is estimated faster), hill, monodromy, no; yes = auto" },
	{ "stability_all", LFI_KEY_BOOL, 0, NULL, "stability at every point (default: yes if estimated at most 0.02 s a point, as on small or reduced models with few harmonics; else at the first point and after each fold, carried between)" },
	{ "sector", LFI_KEY_BOOL, 0, NULL, "a tuned ring at an integer engine order on one sector (default: if it is one)" },
	{ NULL, 0, 0, NULL, NULL }
};

typedef struct frc_ctx {
	lfi_interp *in;
	sh_hb_setup *u;
	sh_run *r;
	double *Q, *amp;
	int oom;
	int all, sign, stable;   /* stability_all=, det R_x's sign and the stability at the last point */
	long hills;              /* points where the stability was computed */
	const sh_frc_param *par; /* param=: the first column's name and unit */
	double cost;             /* estimated seconds of one stability evaluation */
	char err[512];
} frc_ctx;

/* The stability (stability='s method) at the first point, after each fold
 * (the sign of det R_x changed: a multiplier crossed +1) and, with
 * stability_all=yes (the default where a point is cheap), at every point;
 * elsewhere the stability of the point before holds (floquet_max not
 * computed: NaN, written "-"; frc_stab_note says so). A Neimark-Sacker or
 * period-doubling change between folds is seen only with stability_all=yes. */
static int frc_stability(frc_ctx *c, bl_hb *hb, const bl_hb_point *pt, double *row)
{
	int sign = bl_hb_jac_sign(hb, pt->x);
	if (c->all || c->r->nrows == 0 || sign != c->sign || sign == 0) {
		bl_hb_floquet_res fl;
		bl_err e = { "" };
		if (bl_hb_stability(hb, (bl_hb_stab_method)c->u->stability, pt->x, 0, &fl, &e)) {
			snprintf(c->err, sizeof c->err, "at %s = %g %s: %s", c->par->name, pt->p, c->par->unit, e.msg);
			return 1;
		}
		c->stable = fl.stable;
		row[1] = fl.mult_max;
		c->hills++;
	}
	c->sign = sign;
	row[0] = c->stable;
	return 0;
}

static int frc_point(void *p, bl_hb *hb, const bl_hb_point *pt)
{
	frc_ctx *c = p;
	sh_run *r = c->r;
	int w = r->nsig + 1;
	if (r->nrows == r->cap) {
		long cap = r->cap ? 2 * r->cap : 64;
		double *d = realloc(r->data, (size_t)cap * w * sizeof *d);
		if (!d)
			return c->oom = 1;
		r->data = d;
		r->cap = cap;
	}
	bl_hb_expand(hb, pt->x, c->Q);
	if (sh_hb_period(c->u, c->Q, NULL, c->amp))
		return c->oom = 1;
	double *row = r->data + r->nrows * w;
	row[0] = pt->p;
	memcpy(row + 1, c->amp, (size_t)c->u->nsig * sizeof *row);
	row[w - 3] = -1;
	row[w - 2] = NAN;
	row[w - 1] = r->nrows + 1;
	if (c->u->stability != BL_HB_STAB_NO && frc_stability(c, hb, pt, row + w - 3))
		return 1;
	r->nrows++;
	return lfi_interrupted(c->in);
}

/* the run's columns: <signal>_amp, stable, floquet_max, point (1, 2, ...) */
static int frc_columns(sh_hb_setup *u, sh_run *r)
{
	r->nsig = u->nsig + 3;
	if (!(r->sig = calloc((size_t)r->nsig, sizeof *r->sig)))
		return -1;
	for (int i = 0; i < u->nsig; i++) {
		snprintf(r->sig[i].name, sizeof r->sig[i].name, "%.50s_amp", u->sig[i].name);
		r->sig[i].unit = u->sig[i].unit;
	}
	snprintf(r->sig[u->nsig].name, SH_NAME_MAX, "stable");
	snprintf(r->sig[u->nsig + 1].name, SH_NAME_MAX, "floquet_max");
	snprintf(r->sig[u->nsig + 2].name, SH_NAME_MAX, "point");
	r->sig[u->nsig].unit = r->sig[u->nsig + 1].unit = r->sig[u->nsig + 2].unit = "1";
	return 0;
}

static int frc_write(FILE *fp, const sh_run *r, const sh_frc_param *par)
{
	fprintf(fp, "# %s/%s", par->name, par->unit);
	for (int i = 0; i < r->nsig - 3; i++)
		fprintf(fp, " %s/%s", r->sig[i].name, r->sig[i].unit);
	fprintf(fp, " stable floquet_max\n");
	int w = r->nsig + 1;
	for (long j = 0; j < r->nrows; j++) {
		const double *row = r->data + j * w;
		fprintf(fp, "%.10g", row[0]);
		for (int i = 0; i < r->nsig - 3; i++)
			fprintf(fp, " %.10g", row[1 + i]);
		if (row[w - 3] < 0)   /* stability=no */
			fprintf(fp, " - -\n");
		else if (isnan(row[w - 2]))   /* held from the point before */
			fprintf(fp, " %d -\n", (int)row[w - 3]);
		else
			fprintf(fp, " %d %.8g\n", (int)row[w - 3], row[w - 2]);
	}
	return ferror(fp) ? -1 : 0;
}

/* from= to= step= step_max= max_iter=; the range of a frequency here, of
 * another parameter in sh_frc_param_setup */
static lfi_status frc_opts(lfi_interp *in, lfi_keys *k, const sh_hb_setup *u, bl_hb_frc_opts *o)
{
	bl_hb_frc_opts_default(o);
	if (lfi_keys_double(in, k, "from", 0, &o->from) || lfi_keys_double(in, k, "to", 0, &o->to) ||
	    lfi_keys_double(in, k, "step", o->ds, &o->ds) || lfi_keys_double(in, k, "step_max", o->ds_max, &o->ds_max))
		return LFI_ERROR;
	int kind;
	if (lfi_keys_enum(in, k, "param", SH_FRC_FREQUENCY, &kind))
		return LFI_ERROR;
	int freq = kind == SH_FRC_FREQUENCY;
	if (freq && (!(o->from > 0) || !isfinite(o->from) || !(o->to > 0) || !isfinite(o->to) || o->from == o->to)) {
		lfi_keys_error(in, k, "to", "from = %g Hz, to = %g Hz: both must be > 0 and differ", o->from, o->to);
		return LFI_ERROR;
	}
	if (!(o->ds > o->ds_min && o->ds_max >= o->ds && o->ds_max <= 100)) {
		lfi_keys_error(in, k, "step", "step = %g, step_max = %g: need %g < step <= step_max <= 100", o->ds,
			       o->ds_max, o->ds_min);
		return LFI_ERROR;
	}
	int it = o->newton.max_iter;
	o->newton = u->newton;
	if (!lfi_keys_has(k, "max_iter"))
		o->newton.max_iter = it;
	return LFI_OK;
}

/* Says on stderr (also with quiet=yes: it qualifies the table) where the
 * stability column was carried from the point before, not computed. */
static void frc_stab_note(const frc_ctx *c)
{
	const sh_hb_setup *u = c->u;
	long n = c->r->nrows;
	if (u->stability == BL_HB_STAB_NO || c->hills >= n)
		return;
	bl_hb_stab_method m = (bl_hb_stab_method)u->stability;
	if (m == BL_HB_STAB_AUTO)
		m = bl_hb_stability_choice(u->hb);
	fprintf(stderr, "frc %s: stability (%s) computed at %ld of %ld points: the first and where det R_x changed "
		"sign (a fold); carried from the point before at the other %ld (floquet_max '-'), so a Neimark-Sacker "
		"or period-doubling change there is not seen, nor a jump of a multiplier across 1 at a corner of the "
		"friction law; stability_all=yes computes every point (about %.2g s each)\n", c->r->name,
		bl_hb_stab_name(m), c->hills, n, n - c->hills, c->cost);
}

/* the statistics line, the stability note and the warning of a gap, on stderr */
static void frc_report(const sh_hb_setup *u, const sh_run *r, const bl_hb_frc_opts *o, const bl_hb_frc_res *res,
		       const frc_ctx *c, const bl_err *e, int rc)
{
	const char *un = c->par->unit;
	if (!u->quiet)
		fprintf(stderr, "frc %s: %ld points, %g ... %g %s, %ld corrector iterations (%.2f per point), %d turning "
			"points, %d pass%s, stability at %ld points\n", r->name, r->nrows, o->from,
			r->nrows ? r->data[(r->nrows - 1) * (r->nsig + 1)] : o->from, un, res->iters,
			r->nrows ? (double)res->iters / r->nrows : 0.0, res->turning, res->passes,
			res->passes > 1 ? "es" : "", c->hills);
	frc_stab_note(c);
	if (rc == 0 && res->gap)
		fprintf(stderr, "frc %s: warning: continued from both ends, no curve between %g and %g %s (%s)\n", r->name,
			res->gap_from, res->gap_to, un, e->msg);
}

/* the continuation itself, its points into r */
static int frc_solve(frc_ctx *c, const bl_hb_frc_opts *o, bl_hb_frc_res *res, bl_err *e)
{
	sh_hb_setup *u = c->u;
	if (c->par->kind != SH_FRC_FREQUENCY && !u->quiet)
		fprintf(stderr, "frc %s: param=%s from %g to %g %s at the current excitation frequency, %g Hz\n",
			c->r->name, c->par->name, o->from, o->to, c->par->unit, bl_hb_freq(u->hb));
	c->Q = malloc((size_t)(u->hsys->n * (2 * bl_hb_harmonics(u->hb) + 1)) * sizeof *c->Q);
	c->amp = malloc((size_t)(u->nsig + 1) * sizeof *c->amp);
	memset(res, 0, sizeof *res);
	int rc = c->Q && c->amp ? bl_hb_frc(u->hb, o, frc_point, c, res, e) : -1;
	free(c->Q);
	free(c->amp);
	return rc;
}

static lfi_status frc_run(lfi_interp *in, sh_session *s, lfi_keys *k, sh_hb_setup *u, sh_run *r, const char *out)
{
	bl_hb_frc_opts o;
	sh_frc_param par = { 0 };
	if (frc_opts(in, k, u, &o) || sh_frc_param_setup(in, k, s, u, &o, &par)) {
		sh_frc_param_free(&par);
		return LFI_ERROR;
	}
	if (u->sys->base.on && (par.kind == SH_FRC_FREQUENCY || par.kind == SH_FRC_AMPLITUDE)) {
		sh_frc_param_free(&par);
		lfi_error(in, "frc: a base excitation's force k u + c u' changes with the frequency, and frc "
			  "does not follow that (nor its amplitude): solve hbm at each frequency instead, "
			  "foreach f {...} {excite base amplitude=U frequency=$f; hbm ...}; param=pull, me and "
			  "speed work");
		return LFI_ERROR;
	}
	snprintf(r->xname, sizeof r->xname, "%s", par.name);   /* table and plot: f/Hz, pull/N, ... */
	snprintf(r->xunit, sizeof r->xunit, "%s", par.unit);
	sh_run_describe(r, s->model, par.kind == SH_FRC_FREQUENCY ? "frc" : "frc in a parameter");
	if (frc_columns(u, r)) {
		sh_frc_param_free(&par);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	frc_ctx c = { in, u, r, NULL, NULL, 0, 0, 0, 0, 0, &par, 0, "" };
	bl_hb_frc_res res;
	bl_err e = { "" };
	c.cost = bl_hb_stability_cost(u->hb, (bl_hb_stab_method)u->stability);
	int rc = lfi_keys_bool(in, k, "stability_all", c.cost <= SH_FRC_STAB_EVERY_S, &c.all) ? -2
										       : frc_solve(&c, &o, &res, &e);
	sh_frc_param_free(&par);
	if (rc == -2)
		return LFI_ERROR;
	frc_report(u, r, &o, &res, &c, &e, rc);
	if (rc || c.oom || c.err[0] || lfi_interrupted(in)) {
		const char *why = c.oom ? "out of memory" : c.err[0] ? c.err : rc ? e.msg : "interrupted";
		lfi_error(in, "frc %s: %s; the %ld points so far are kept", r->name, why, r->nrows);
		return LFI_ERROR;
	}
	if (strcmp(out, "none") == 0)
		return LFI_OK;
	char err[600];
	sh_afile *f = sh_afile_open(out, err, sizeof err);
	if (!f) {
		lfi_error(in, "frc: out=%s: %s", out, err);
		return LFI_ERROR;
	}
	return sh_afile_done(in, f, frc_write(sh_afile_stream(f), r, &par), out);
}

lfi_status sh_cmd_frc(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_frc, 0, 0);
	if (!k)
		return LFI_ERROR;
	char dflt[32];
	const char *nm, *out;
	snprintf(dflt, sizeof dflt, "run%u", s->run_counter + 1);
	sh_hb_setup u = { 0 };
	sh_run *r = calloc(1, sizeof *r);
	lfi_status rc = LFI_ERROR;
	if (!r) {
		lfi_error(in, "out of memory");
		goto done;
	}
	if (lfi_keys_string(in, k, "name", dflt, &nm) || !sh_name_ok(in, nm, 1) ||
	    lfi_keys_string(in, k, "out", "none", &out))
		goto done;
	snprintf(r->name, sizeof r->name, "%s", nm);
	if (sh_hb_prepare(in, s, k, &u))
		goto done;
	rc = frc_run(in, s, k, &u, r, out);
	if (r->nrows > 0) {
		r->res.status = rc == LFI_OK ? BL_RUN_DONE : BL_RUN_STOPPED;
		r->res.t_end = r->data[(r->nrows - 1) * (r->nsig + 1)];
		r->res.bad_dof = -1;
		if (sh_put_run(s, r)) {
			lfi_error(in, "out of memory");
			rc = LFI_ERROR;
			goto done;
		}
		s->run_counter++;
		r = NULL;
		if (rc == LFI_OK)
			lfi_set_result(in, nm);
	}
done:
	sh_run_free(r);
	sh_hb_setup_free(&u);
	lfi_keys_free(k);
	return rc;
}
