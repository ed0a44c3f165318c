/* sh_bl_cmd_excite.c: the excitation command, and reading force tables. */
#include "sh_bl.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const lfi_keyspec excite_keys[] = {
	{ "amplitude", LFI_KEY_DOUBLE, 0, NULL, "F0, N" },
	{ "frequency", LFI_KEY_DOUBLE, 0, NULL, "harmonic: frequency, Hz" },
	{ "phase_deg", LFI_KEY_DOUBLE, 0, NULL, "harmonic: lag of each blade on the one before, degrees (default from pitch and speed)" },
	{ "period", LFI_KEY_DOUBLE, 0, NULL, "pulses: period T_b, s" },
	{ "width", LFI_KEY_DOUBLE, 0, NULL, "pulses: width tau, s" },
	{ "delay", LFI_KEY_DOUBLE, 0, NULL, "pulses: delay of each blade on the one before, s (default pitch / omega0)" },
	{ "off", LFI_KEY_DOUBLE, 0, NULL, "switch-off time t_off, s (default never)" },
	{ "file", LFI_KEY_STRING, 0, NULL, "table: file of t F rows" },
	{ "blade", LFI_KEY_INT, 0, NULL, "table: the one blade it acts on (default all)" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Parses one "t F" line; returns 1 for a data line, 0 for blank/comment, -1 bad. */
static int table_line(char *line, double *t, double *f, char *why, size_t n)
{
	char *p = line;
	while (*p == ' ' || *p == '\t' || *p == '\r')
		p++;
	if (*p == '\0' || *p == '\n' || *p == '#')
		return 0;
	char *end;
	for (int c = 0; c < 2; c++) {
		errno = 0;
		double v = strtod(p, &end);
		if (end == p || (*end && !strchr(" \t,\r\n", *end))) {
			snprintf(why, n, "column %d: expected a number", c + 1);
			return -1;
		}
		if (!isfinite(v)) {
			snprintf(why, n, "column %d: %s is not a finite number", c + 1, c ? "F" : "t");
			return -1;
		}
		*(c ? f : t) = v;
		p = end;
		while (*p == ' ' || *p == '\t' || *p == ',' || *p == '\r')
			p++;
	}
	if (*p && *p != '\n' && *p != '#') {
		snprintf(why, n, "expected 2 columns (t F), found more");
		return -1;
	}
	return 1;
}

static int table_push(double **t, double **f, int *n, int *cap, double tv, double fv)
{
	if (*n == *cap) {
		int c = *cap ? 2 * *cap : 256;
		if (c > 50000000)
			return -1;
		double *a = realloc(*t, (size_t)c * sizeof *a), *b;
		if (!a)
			return -1;
		*t = a;
		if (!(b = realloc(*f, (size_t)c * sizeof *b)))
			return -1;
		*f = b;
		*cap = c;
	}
	(*t)[*n] = tv;
	(*f)[*n] = fv;
	(*n)++;
	return 0;
}

/* Reads a force table: rows "t F" (whitespace or commas), '#' comments,
 * t strictly increasing, at least 2 rows. Errors name FILE:LINE. */
static int table_read(lfi_interp *in, const char *path, double **tt, double **ff, int *nn)
{
	FILE *fp = fopen(path, "r");
	if (!fp) {
		lfi_error(in, "cannot read '%s': %s", path, strerror(errno));
		return -1;
	}
	char *line = NULL, why[128];
	size_t cap = 0;
	int n = 0, tc = 0, lineno = 0, rc = -1;
	double *t = NULL, *f = NULL, tv, fv;
	while (getline(&line, &cap, fp) >= 0) {
		lineno++;
		int r = table_line(line, &tv, &fv, why, sizeof why);
		if (r < 0) {
			lfi_error(in, "%s:%d: %s", path, lineno, why);
			goto out;
		}
		if (r == 0)
			continue;
		if (n > 0 && !(tv > t[n - 1])) {
			lfi_error(in, "%s:%d: time %g is not after the previous %g (t must increase)", path, lineno, tv, t[n - 1]);
			goto out;
		}
		if (table_push(&t, &f, &n, &tc, tv, fv)) {
			lfi_error(in, "%s:%d: out of memory (table too large)", path, lineno);
			goto out;
		}
	}
	if (ferror(fp)) {
		lfi_error(in, "cannot read '%s': %s", path, strerror(errno));
		goto out;
	}
	if (n < 2) {
		lfi_error(in, "%s: %d data rows; a force table needs at least 2", path, n);
		goto out;
	}
	*tt = t, *ff = f, *nn = n;
	t = f = NULL;
	rc = 0;
out:
	free(t);
	free(f);
	free(line);
	fclose(fp);
	return rc;
}

/* Keys allowed for each kind: harmonic, pulses, table. */
static lfi_status excite_fit(lfi_interp *in, lfi_keys *k, const char *kind, const char *const *own)
{
	for (const lfi_keyspec *sp = excite_keys; sp->name; sp++) {
		if (!lfi_keys_has(k, sp->name))
			continue;
		int ok = 0;
		for (const char *const *o = own; *o; o++)
			ok |= strcmp(*o, sp->name) == 0;
		if (!ok) {
			lfi_keys_error(in, k, sp->name, "does not belong to 'excite %s'", kind);
			return LFI_ERROR;
		}
	}
	return LFI_OK;
}

static lfi_status need(lfi_interp *in, lfi_keys *k, const char *key, const char *kind)
{
	if (lfi_keys_has(k, key))
		return LFI_OK;
	lfi_error(in, "excite %s: missing key '%s'", kind, key);
	return LFI_ERROR;
}

static lfi_status excite_harmonic(lfi_interp *in, lfi_keys *k, bl_excitation_def *x)
{
	static const char *const own[] = { "amplitude", "frequency", "phase_deg", "off", NULL };
	double ph = 0;
	if (excite_fit(in, k, "harmonic", own) || need(in, k, "amplitude", "harmonic") ||
	    need(in, k, "frequency", "harmonic") || lfi_keys_double(in, k, "amplitude", 0, &x->F0) ||
	    lfi_keys_double(in, k, "frequency", 0, &x->freq) || lfi_keys_double(in, k, "phase_deg", 0, &ph))
		return LFI_ERROR;
	x->kind = BL_EXC_HARMONIC;
	x->phase_given = lfi_keys_has(k, "phase_deg");
	x->phase = ph * M_PI / 180.0;
	return LFI_OK;
}

static lfi_status excite_pulses(lfi_interp *in, lfi_keys *k, bl_excitation_def *x)
{
	static const char *const own[] = { "amplitude", "period", "width", "delay", "off", NULL };
	if (excite_fit(in, k, "pulses", own) || need(in, k, "amplitude", "pulses") ||
	    need(in, k, "period", "pulses") || need(in, k, "width", "pulses") ||
	    lfi_keys_double(in, k, "amplitude", 0, &x->F0) || lfi_keys_double(in, k, "period", 0, &x->period) ||
	    lfi_keys_double(in, k, "width", 0, &x->tau) || lfi_keys_double(in, k, "delay", 0, &x->delay))
		return LFI_ERROR;
	x->kind = BL_EXC_PULSES;
	x->delay_given = lfi_keys_has(k, "delay");
	return LFI_OK;
}

static lfi_status excite_table(lfi_interp *in, lfi_keys *k, const bl_model *m, bl_excitation_def *x)
{
	static const char *const own[] = { "file", "blade", "off", NULL };
	const char *path;
	long long blade;
	if (excite_fit(in, k, "table", own) || need(in, k, "file", "table") ||
	    lfi_keys_string(in, k, "file", NULL, &path) || lfi_keys_int(in, k, "blade", 0, &blade))
		return LFI_ERROR;
	if (lfi_keys_has(k, "blade") && (blade < 1 || blade > m->nblades)) {
		lfi_keys_error(in, k, "blade", "got %lld; the model has blades 1 ... %d", blade, m->nblades);
		return LFI_ERROR;
	}
	if (table_read(in, path, &x->tab_t, &x->tab_f, &x->ntab))
		return LFI_ERROR;
	x->kind = BL_EXC_TABLE;
	x->F0 = 1.0;
	x->tab_blade = lfi_keys_has(k, "blade") ? (int)blade - 1 : -1;
	return LFI_OK;
}

SH_BL_CMD(sh_cmd_excite)
{
	sh_session *s = client;
	if (!sh_need_model(in, s))
		return LFI_ERROR;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, excite_keys, 1, 1);
	if (!k)
		return LFI_ERROR;
	static const char *const kinds[] = { "none", "harmonic", "pulses", "table" };
	const char *kind = lfi_keys_pos(k, 0);
	bl_excitation_def x = { 0 };
	x.t_off = INFINITY;
	x.tab_blade = -1;
	lfi_status st = LFI_ERROR;
	int which = -1;
	for (int i = 0; i < 4; i++)
		if (strcmp(kind, kinds[i]) == 0)
			which = i;
	if (which < 0) {
		lfi_error_at_arg(in, 1, "unknown excitation '%s': expected none, harmonic, pulses or table", kind);
		goto out;
	}
	if (lfi_keys_double(in, k, "off", INFINITY, &x.t_off))
		goto out;
	if (which == 0 && excite_fit(in, k, "none", (const char *const[]){ NULL }))
		goto out;
	if ((which == 1 && excite_harmonic(in, k, &x)) || (which == 2 && excite_pulses(in, k, &x)) ||
	    (which == 3 && excite_table(in, k, s->model, &x)))
		goto out;
	bl_excitation_def old = s->model->exc;
	s->model->exc = x;
	bl_err e = { "" };
	if (bl_model_check_params(s->model, &e)) {
		s->model->exc = old;
		free(x.tab_t);
		free(x.tab_f);
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	free(old.tab_t);
	free(old.tab_f);
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}
