/* sh_bl_cmd_result.c: reading recorded runs: table, stat, stats, runs. */
#include "sh_bl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The run named by run= (default: the latest). */
static sh_run *pick_run(lfi_interp *in, sh_session *s, lfi_keys *k)
{
	const char *name;
	if (lfi_keys_string(in, k, "run", NULL, &name))
		return NULL;
	if (!name) {
		if (s->nrun == 0)
			lfi_error(in, "no runs yet: use 'run' first");
		return s->nrun ? s->run[s->nrun - 1] : NULL;
	}
	sh_run *r = sh_find_run(s, name);
	if (!r)
		lfi_keys_error(in, k, "run", "no run named '%s' (see 'runs')", name);
	return r;
}

/* Column of signal name in r, or -1 with the error set. */
static int pick_col(lfi_interp *in, lfi_keys *k, const char *key, const sh_run *r, const char *name)
{
	for (int c = 0; c < r->nsig; c++)
		if (strcmp(r->sig[c].name, name) == 0)
			return c;
	char list[400] = "";
	size_t n = 0;
	for (int c = 0; c < r->nsig && n + SH_NAME_MAX + 2 < sizeof list; c++)
		n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", c ? " " : "", r->sig[c].name);
	lfi_keys_error(in, k, key, "run %s did not record '%s'; it has: %s", r->name, name, list);
	return -1;
}

/* The window [from, to] of from= and to=, or of last=S: the last S seconds
 * of run r, [t_end - S, t_end] with t_end its last sample. */
static lfi_status window(lfi_interp *in, lfi_keys *k, const sh_run *r, double *from, double *to)
{
	if (lfi_keys_double(in, k, "from", -INFINITY, from) || lfi_keys_double(in, k, "to", INFINITY, to))
		return LFI_ERROR;
	if (lfi_keys_has(k, "last")) {
		double last;
		if (lfi_keys_has(k, "from") || lfi_keys_has(k, "to")) {
			lfi_keys_error(in, k, "last", "last= goes without from= and to=: it sets the window itself");
			return LFI_ERROR;
		}
		if (lfi_keys_double(in, k, "last", 0, &last))
			return LFI_ERROR;
		if (!(last >= 0) || !isfinite(last)) {
			lfi_keys_error(in, k, "last", "got %g; must be a duration >= 0, s", last);
			return LFI_ERROR;
		}
		*to = r->nrows ? r->data[(r->nrows - 1) * (r->nsig + 1)] : 0;
		*from = *to - last;
	}
	if (!(*from <= *to)) {
		lfi_keys_error(in, k, "to", "to = %g is before from = %g", *to, *from);
		return LFI_ERROR;
	}
	return LFI_OK;
}

/* Refuses a window [from, to] that holds none of run r's samples, naming
 * the times the run has. */
static lfi_status window_rows(lfi_interp *in, const sh_run *r, double from, double to)
{
	int w = r->nsig + 1;
	for (long i = 0; i < r->nrows; i++)
		if (r->data[i * w] >= from && r->data[i * w] <= to)
			return LFI_OK;
	if (r->nrows == 0)
		lfi_error(in, "run %s has no samples", r->name);
	else if (r->nrows == 1)
		lfi_error(in, "run %s has no samples in [%g, %g] s: its one sample is at t = %g s", r->name, from, to,
			  r->data[0]);
	else
		lfi_error(in, "run %s has no samples in [%g, %g] s: its samples lie in [%g, %g] s", r->name, from, to,
			  r->data[0], r->data[(r->nrows - 1) * w]);
	return LFI_ERROR;
}

enum { ST_PEAK, ST_MAX, ST_MIN, ST_MEAN, ST_RMS, ST_PTP, ST_TPEAK, ST_N };
static const char *const stat_names[] = { "peak", "max", "min", "mean", "rms", "ptp", "tpeak" };

/* All statistics of column c over [from, to]; returns the samples used. */
static long compute(const sh_run *r, int c, double from, double to, double out[ST_N])
{
	long n = 0;
	double mx = -INFINITY, mn = INFINITY, sum = 0, sq = 0, pk = -1, tpk = NAN;
	int w = r->nsig + 1;
	for (long i = 0; i < r->nrows; i++) {
		const double *row = r->data + i * w;
		if (row[0] < from || row[0] > to)
			continue;
		double x = row[1 + c];
		n++;
		mx = fmax(mx, x);
		mn = fmin(mn, x);
		sum += x;
		sq += x * x;
		if (fabs(x) > pk)
			pk = fabs(x), tpk = row[0];
	}
	out[ST_PEAK] = pk, out[ST_MAX] = mx, out[ST_MIN] = mn;
	out[ST_MEAN] = n ? sum / n : NAN, out[ST_RMS] = n ? sqrt(sq / n) : NAN;
	out[ST_PTP] = mx - mn, out[ST_TPEAK] = tpk;
	return n;
}

const lfi_keyspec sh_keys_stat[] = {
	{ "run", LFI_KEY_STRING, 0, NULL, "run name (default the latest)" },
	{ "signal", LFI_KEY_STRING, 1, NULL, "recorded signal name" },
	{ "from", LFI_KEY_DOUBLE, 0, NULL, "start of the window, s" },
	{ "to", LFI_KEY_DOUBLE, 0, NULL, "end of the window, s" },
	{ "last", LFI_KEY_DOUBLE, 0, NULL, "the last S seconds of the run, instead of from= and to=" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Common part of stat and stats: run, column, window, values. */
static lfi_status stat_common(lfi_interp *in, sh_session *s, lfi_keys *k, sh_run **r, int *c, double v[ST_N])
{
	const char *sig;
	double from, to;
	if (!(*r = pick_run(in, s, k)) || lfi_keys_string(in, k, "signal", NULL, &sig) ||
	    (*c = pick_col(in, k, "signal", *r, sig)) < 0 || window(in, k, *r, &from, &to))
		return LFI_ERROR;
	if (compute(*r, *c, from, to, v) == 0)
		return window_rows(in, *r, from, to);
	return LFI_OK;
}

lfi_status sh_cmd_stat(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_stat, 0, 1);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	int which = -1, c;
	sh_run *r;
	double v[ST_N];
	if (lfi_keys_npos(k) == 0) {
		lfi_error(in, "stat: which statistic? expected peak, max, min, mean, rms, ptp or tpeak first, as in "
			  "'stat peak signal=v2' (stats gives them all)");
		goto out;
	}
	const char *w = lfi_keys_pos(k, 0);
	for (int i = 0; i < ST_N; i++)
		if (strcmp(w, stat_names[i]) == 0)
			which = i;
	if (which < 0) {
		lfi_error_at_arg(in, 1, "unknown statistic '%s': expected peak, max, min, mean, rms, ptp or tpeak", w);
		goto out;
	}
	if (stat_common(in, s, k, &r, &c, v))
		goto out;
	lfi_set_result_double(in, v[which]);
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

/* A unit as a name suffix: m/s -> mps. */
static const char *unit_suffix(const char *u)
{
	if (strcmp(u, "m/s") == 0)
		return "mps";
	if (strcmp(u, "rad/s") == 0)
		return "radps";
	return u;
}

lfi_status sh_cmd_stats(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_stat, 0, 0);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	int c;
	sh_run *r;
	double v[ST_N];
	if (stat_common(in, s, k, &r, &c, v))
		goto out;
	const char *nm = r->sig[c].name, *u = unit_suffix(r->sig[c].unit);
	char buf[32];
	for (int i = 0; i < ST_N; i++)
		printf("%s_%s_%s: %s\n", stat_names[i], nm, i == ST_TPEAK ? "s" : u,
		       lfi_format_double(in, v[i], buf));
	lfi_set_result(in, "");
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

const lfi_keyspec sh_keys_table[] = {
	{ "run", LFI_KEY_STRING, 0, NULL, "run name (default the latest)" },
	{ "signals", LFI_KEY_STRING, 0, NULL, "list of recorded signals (default all)" },
	{ "from", LFI_KEY_DOUBLE, 0, NULL, "start of the window, s" },
	{ "to", LFI_KEY_DOUBLE, 0, NULL, "end of the window, s" },
	{ "last", LFI_KEY_DOUBLE, 0, NULL, "the last S seconds of the run, instead of from= and to=" },
	{ "out", LFI_KEY_STRING, 0, NULL, "- for standard output (default) or a file" },
	{ "format", LFI_KEY_ENUM, 0, SH_FMT_CHOICES, "text (default), csv, tsv or npy; default from out='s extension" },
	{ NULL, 0, 0, NULL, NULL }
};

static lfi_status table_cols(lfi_interp *in, lfi_keys *k, const sh_run *r, int **cols, int *nc)
{
	const char *list;
	if (lfi_keys_string(in, k, "signals", NULL, &list))
		return LFI_ERROR;
	*cols = malloc(((size_t)r->nsig + 1) * sizeof **cols);
	if (!*cols) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	if (!list) {
		for (int c = 0; c < r->nsig; c++)
			(*cols)[c] = c;
		*nc = r->nsig;
		return LFI_OK;
	}
	char **names;
	int n = lfi_list_split(in, list, &names);
	if (n < 0)
		return LFI_ERROR;
	int *a = realloc(*cols, ((size_t)n + 1) * sizeof *a);
	lfi_status st = LFI_ERROR;
	if (!a) {
		lfi_error(in, "out of memory");
		goto out;
	}
	*cols = a;
	for (int i = 0; i < n; i++)
		if ((a[i] = pick_col(in, k, "signals", r, names[i])) < 0)
			goto out;
	*nc = n;
	st = LFI_OK;
out:
	lfi_list_free(names, n);
	return st;
}

lfi_status sh_cmd_table(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_table, 0, 0);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	int *cols = NULL, nc = 0;
	double from, to;
	const char *out;
	char err[600];
	sh_table_fmt fmt;
	sh_run *r = pick_run(in, s, k);
	if (!r || table_cols(in, k, r, &cols, &nc) || window(in, k, r, &from, &to) ||
	    lfi_keys_string(in, k, "out", "-", &out) || sh_table_format(in, k, out, &fmt))
		goto done;
	/* a window that misses the run would write a bare header: say so instead */
	if ((lfi_keys_has(k, "from") || lfi_keys_has(k, "to") || lfi_keys_has(k, "last")) && window_rows(in, r, from, to))
		goto done;
	sh_afile *f = sh_afile_open(out, err, sizeof err);
	if (!f) {
		lfi_keys_error(in, k, "out", "%s", err);
		goto done;
	}
	if (sh_afile_done(in, f, sh_run_write_as(f, r, cols, nc, from, to, fmt), out))
		goto done;
	lfi_set_result(in, "");
	st = LFI_OK;
done:
	free(cols);
	lfi_keys_free(k);
	return st;
}

lfi_status sh_cmd_runs(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (argc != 1) {
		lfi_error(in, "wrong # args: should be \"runs\"");
		return LFI_ERROR;
	}
	static const char *const status[] = { "done", "interrupted", "stopped", "failed" };
	printf("# name method status t_end/s samples steps wall/s signals\n");
	for (int i = 0; i < s->nrun; i++) {
		const sh_run *r = s->run[i];
		printf("%s %s %s %g %ld %ld %.3g", r->name, bl_method_name(r->method),
		       status[r->res.status & 3], r->res.t_end, r->nrows, r->res.stats.steps, r->res.wall_s);
		for (int c = 0; c < r->nsig; c++)
			printf("%s%s", c ? "," : " ", r->sig[c].name);
		printf("\n");
	}
	lfi_set_result(in, "");
	return LFI_OK;
}
