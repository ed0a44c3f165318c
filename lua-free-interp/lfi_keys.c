/* lfi_keys.c: key=value arguments of host commands. lfi_keys_parse
 * sorts the words of a command into known keys and positional words and
 * reports, by name, unknown, duplicate and missing keys; the typed
 * getters parse one value and report the key and the bad value. Errors
 * point at the offending word. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct lfi_keys {
	const lfi_keyspec *specs;
	int nspecs;
	int *argi;        /* per spec: the word holding it, or -1 */
	const char **val; /* per spec: the value */
	int npos;
	const char **pos;
	int *posargi;
	const char *cmd;
};

void lfi_keys_free(lfi_keys *k)
{
	if (!k)
		return;
	free(k->argi);
	free(k->val);
	free(k->pos);
	free(k->posargi);
	free(k);
}

static int lfi_key_find(const lfi_keys *k, const char *name, size_t n)
{
	for (int i = 0; i < k->nspecs; i++)
		if (strlen(k->specs[i].name) == n && !strncmp(k->specs[i].name, name, n))
			return i;
	return -1;
}

/* Does word look like key=value (a name before the '=')? */
static size_t lfi_key_len(const char *w)
{
	size_t i = 0;
	if (!isalpha((unsigned char)w[0]) && w[0] != '_')
		return 0;
	while (isalnum((unsigned char)w[i]) || w[i] == '_' || w[i] == '-' || w[i] == '.')
		i++;
	return w[i] == '=' ? i : 0;
}

static void lfi_keys_valid(const lfi_keys *k, lfi_buf *b)
{
	lfi_buf_adds(b, "; valid keys: ");
	for (int i = 0; i < k->nspecs; i++)
		lfi_buf_printf(b, "%s%s", i ? ", " : "", k->specs[i].name);
	if (!k->nspecs)
		lfi_buf_adds(b, "(none)");
}

/* Reports the unknown keys among the words (first one: where to point). */
static void lfi_keys_unknown(lfi_interp *in, lfi_keys *k, int argc, char **argv, int first)
{
	lfi_buf b;
	int cnt = 0, at = -1;
	char one[48] = "";
	lfi_buf_init(&b);
	for (int i = first; i < argc; i++) {
		size_t n = lfi_key_len(argv[i]);
		if (n && lfi_key_find(k, argv[i], n) < 0) {
			lfi_buf_printf(&b, "%s'%.*s'", cnt ? ", " : "", (int)(n < 40 ? n : 40), argv[i]);
			if (!cnt++) {
				at = i;
				snprintf(one, sizeof one, "%.*s", (int)(n < 40 ? n : 40), argv[i]);
			}
		}
	}
	lfi_buf msg;
	lfi_buf_init(&msg);
	lfi_buf_printf(&msg, "unknown key%s %s for %s", cnt > 1 ? "s" : "", lfi_buf_str(&b), k->cmd);
	lfi_keys_valid(k, &msg);
	const char **names = malloc(((size_t)k->nspecs + 1) * sizeof *names);
	if (cnt == 1 && names) {
		for (int i = 0; i < k->nspecs; i++)
			names[i] = k->specs[i].name;
		const char *close = lfi_closest(one, names, (size_t)k->nspecs);
		if (close)
			lfi_buf_printf(&msg, "; did you mean '%s'?", close);
	}
	free(names);
	lfi_error_at_arg(in, at, "%s", lfi_buf_str(&msg));
	lfi_buf_free(&b);
	lfi_buf_free(&msg);
}

/* Sorts one word into a key or a positional; 0, 1 unknown key, -1 error. */
static int lfi_keys_word(lfi_interp *in, lfi_keys *k, char **argv, int i, int npos_max)
{
	size_t n = lfi_key_len(argv[i]);
	if (n) {
		int s = lfi_key_find(k, argv[i], n);
		if (s < 0)
			return 1;
		if (k->argi[s] >= 0) {
			lfi_error_at_arg(in, i, "duplicate key '%s' for %s", k->specs[s].name, k->cmd);
			return -1;
		}
		k->argi[s] = i;
		k->val[s] = argv[i] + n + 1;
		return 0;
	}
	if (npos_max >= 0 && k->npos >= npos_max) {
		if (npos_max == 0)
			lfi_error_at_arg(in, i, "%s takes no positional arguments, got '%.50s' (keys are written key=value)",
					 k->cmd, argv[i]);
		else
			lfi_error_at_arg(in, i, "too many positional arguments for %s: at most %d, got '%.50s'",
					 k->cmd, npos_max, argv[i]);
		return -1;
	}
	k->posargi[k->npos] = i;
	k->pos[k->npos++] = argv[i];
	return 0;
}

/* Missing required keys, all named in one message. */
static int lfi_keys_required(lfi_interp *in, lfi_keys *k)
{
	lfi_buf b;
	int cnt = 0;
	lfi_buf_init(&b);
	for (int s = 0; s < k->nspecs; s++)
		if (k->specs[s].required && k->argi[s] < 0)
			lfi_buf_printf(&b, "%s'%s'", cnt++ ? ", " : "", k->specs[s].name);
	if (cnt)
		lfi_error(in, "missing required key%s %s for %s", cnt > 1 ? "s" : "", lfi_buf_str(&b), k->cmd);
	lfi_buf_free(&b);
	return cnt ? -1 : 0;
}

lfi_keys *lfi_keys_parse(lfi_interp *in, int argc, char **argv, int first, const lfi_keyspec *specs,
			 int npos_min, int npos_max)
{
	lfi_keys *k = calloc(1, sizeof *k);
	int ns = 0, unknown = 0, n = argc > first ? argc - first : 0;
	while (specs && specs[ns].name)
		ns++;
	if (k) {
		k->specs = specs;
		k->nspecs = ns;
		k->cmd = argc > 0 ? argv[0] : "command";
		k->argi = malloc(((size_t)ns + 1) * sizeof *k->argi);
		k->val = calloc((size_t)ns + 1, sizeof *k->val);
		k->pos = calloc((size_t)n + 1, sizeof *k->pos);
		k->posargi = calloc((size_t)n + 1, sizeof *k->posargi);
	}
	if (!k || !k->argi || !k->val || !k->pos || !k->posargi) {
		lfi_keys_free(k);
		lfi_error(in, "out of memory");
		return NULL;
	}
	for (int s = 0; s < ns; s++)
		k->argi[s] = -1;
	for (int i = first; i < argc; i++) {
		int r = lfi_keys_word(in, k, argv, i, npos_max);
		if (r < 0) {
			lfi_keys_free(k);
			return NULL;
		}
		unknown += r;
	}
	if (unknown)
		lfi_keys_unknown(in, k, argc, argv, first);
	else if (k->npos < npos_min)
		lfi_error(in, "%s needs at least %d positional argument%s, got %d", k->cmd, npos_min,
			  npos_min == 1 ? "" : "s", k->npos);
	if (unknown || k->npos < npos_min || lfi_keys_required(in, k)) {
		lfi_keys_free(k);
		return NULL;
	}
	return k;
}

int lfi_keys_has(const lfi_keys *k, const char *name)
{
	int s = lfi_key_find(k, name, strlen(name));
	return s >= 0 && k->argi[s] >= 0;
}

int lfi_keys_npos(const lfi_keys *k)
{
	return k->npos;
}

const char *lfi_keys_pos(const lfi_keys *k, int i)
{
	return i >= 0 && i < k->npos ? k->pos[i] : NULL;
}

/* The spec index of name, -2 if not a spec (a host bug), -1 if absent. */
static int lfi_keys_get(lfi_interp *in, lfi_keys *k, const char *name, const char **val)
{
	int s = lfi_key_find(k, name, strlen(name));
	if (s < 0) {
		lfi_error(in, "internal error: key '%s' is not declared for %s", name, k->cmd);
		return -2;
	}
	*val = k->val[s];
	return k->argi[s] >= 0 ? s : -1;
}

/* "key 'NAME': expected WHAT, got 'VALUE'" at the key's word. */
static lfi_status lfi_keys_bad(lfi_interp *in, lfi_keys *k, int s, const char *what, const char *v)
{
	size_t n = strlen(v);
	lfi_error_at_arg(in, k->argi[s], "key '%s': expected %s, got '%.60s%s'", k->specs[s].name, what, v,
			 n > 60 ? "..." : "");
	return LFI_ERROR;
}

lfi_status lfi_keys_double(lfi_interp *in, lfi_keys *k, const char *name, double dflt, double *out)
{
	const char *v;
	long long i;
	int s = lfi_keys_get(in, k, name, &v), t;
	*out = dflt;
	if (s < 0)
		return s == -1 ? LFI_OK : LFI_ERROR;
	if (!(t = lfi_num_parse(v, &i, out)))
		return lfi_keys_bad(in, k, s, "a number", v);
	if (t == 1)
		*out = (double)i;
	return LFI_OK;
}

lfi_status lfi_keys_int(lfi_interp *in, lfi_keys *k, const char *name, long long dflt, long long *out)
{
	const char *v;
	double d;
	int s = lfi_keys_get(in, k, name, &v);
	*out = dflt;
	if (s < 0)
		return s == -1 ? LFI_OK : LFI_ERROR;
	switch (lfi_num_parse(v, out, &d)) {
	case 1:
		return LFI_OK;
	case 2: /* 4.0, as from expr {$n/2}, is an integer too */
		if (d == floor(d) && fabs(d) < 9007199254740992.0) {
			*out = (long long)d;
			return LFI_OK;
		}
	}
	*out = dflt;
	return lfi_keys_bad(in, k, s, "an integer", v);
}

lfi_status lfi_keys_string(lfi_interp *in, lfi_keys *k, const char *name, const char *dflt, const char **out)
{
	const char *v;
	int s = lfi_keys_get(in, k, name, &v);
	*out = dflt;
	if (s < 0)
		return s == -1 ? LFI_OK : LFI_ERROR;
	*out = v;
	return LFI_OK;
}

/* Index of v among the '|' separated choices, or -1. */
static int lfi_choice(const char *choices, const char *v)
{
	size_t n = strlen(v);
	int idx = 0;
	for (const char *p = choices; p; idx++) {
		const char *bar = strchr(p, '|');
		size_t len = bar ? (size_t)(bar - p) : strlen(p);
		if (len == n && !strncmp(p, v, n))
			return idx;
		p = bar ? bar + 1 : NULL;
	}
	return -1;
}

lfi_status lfi_keys_enum(lfi_interp *in, lfi_keys *k, const char *name, int dflt, int *out)
{
	const char *v;
	int s = lfi_keys_get(in, k, name, &v);
	*out = dflt;
	if (s < 0)
		return s == -1 ? LFI_OK : LFI_ERROR;
	const char *choices = k->specs[s].choices ? k->specs[s].choices : "";
	int c = lfi_choice(choices, v);
	if (c >= 0) {
		*out = c;
		return LFI_OK;
	}
	lfi_buf what;
	lfi_buf_init(&what);
	lfi_buf_adds(&what, "one of ");
	for (const char *p = choices; *p; p++)
		lfi_buf_adds(&what, *p == '|' ? ", " : (char[]){*p, 0});
	lfi_keys_bad(in, k, s, lfi_buf_str(&what), v);
	lfi_buf_free(&what);
	return LFI_ERROR;
}

lfi_status lfi_keys_bool(lfi_interp *in, lfi_keys *k, const char *name, int dflt, int *out)
{
	const char *v;
	int s = lfi_keys_get(in, k, name, &v);
	*out = dflt;
	if (s < 0)
		return s == -1 ? LFI_OK : LFI_ERROR;
	if (!lfi_bool_parse(v, out))
		return lfi_keys_bad(in, k, s, "a boolean (yes/no, on/off, true/false, 1/0)", v);
	return LFI_OK;
}

lfi_status lfi_keys_list(lfi_interp *in, lfi_keys *k, const char *name, double **out, int *n)
{
	const char *v, *err;
	char **e;
	int s = lfi_keys_get(in, k, name, &v);
	*out = NULL;
	*n = 0;
	if (s < 0)
		return s == -1 ? LFI_OK : LFI_ERROR;
	int cnt = lfi_list_split_n(v, strlen(v), &e, &err);
	if (cnt < 0)
		return lfi_keys_bad(in, k, s, "a list of numbers", v);
	double *d = malloc(((size_t)cnt + 1) * sizeof *d);
	if (!d) {
		lfi_list_free(e, cnt);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	for (int i = 0; i < cnt; i++) {
		long long iv;
		int t = lfi_num_parse(e[i], &iv, &d[i]);
		if (t == 1)
			d[i] = (double)iv;
		if (!t) {
			lfi_error_at_arg(in, k->argi[s], "key '%s': element %d: expected a number, got '%.60s'",
					 k->specs[s].name, i + 1, e[i]);
			lfi_list_free(e, cnt);
			free(d);
			return LFI_ERROR;
		}
	}
	lfi_list_free(e, cnt);
	if (!cnt) {
		free(d);
		d = NULL;
	}
	*out = d;
	*n = cnt;
	return LFI_OK;
}

void lfi_keys_error(lfi_interp *in, lfi_keys *k, const char *name, const char *fmt, ...)
{
	lfi_buf b;
	va_list ap;
	int s = lfi_key_find(k, name, strlen(name));
	lfi_buf_init(&b);
	va_start(ap, fmt);
	lfi_buf_vprintf(&b, fmt, ap);
	va_end(ap);
	lfi_error_at_arg(in, s >= 0 ? k->argi[s] : -1, "key '%s': %s", name, lfi_buf_str(&b));
	lfi_buf_free(&b);
}
