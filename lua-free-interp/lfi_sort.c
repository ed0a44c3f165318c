/* lfi_sort.c: lsort and range, the list commands that compute numbers. */
#define _GNU_SOURCE /* qsort_r */
#include "lfi_int.h"
#include "lfi_list.h"
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* One element with its numeric key. */
typedef struct lfi_skey {
	char *s;
	double d;
	long long i;
} lfi_skey;

typedef struct lfi_sortopt {
	int mode; /* 0 ascii, 1 integer, 2 real */
	int desc;
} lfi_sortopt;

static int lfi_sort_cmp(const void *pa, const void *pb, void *ctx)
{
	const lfi_skey *a = pa, *b = pb;
	const lfi_sortopt *o = ctx;
	int c;
	if (o->mode == 1)
		c = (a->i > b->i) - (a->i < b->i);
	else if (o->mode == 2)
		c = (a->d > b->d) - (a->d < b->d);
	else
		c = strcmp(a->s, b->s);
	return o->desc ? -c : c;
}

/* Reads the options of lsort; returns the index of the list argument. */
static int lfi_sort_opts(lfi_interp *in, int argc, char **argv, lfi_sortopt *o, int *unique)
{
	int i;
	for (i = 1; i < argc - 1; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "-ascii"))
			o->mode = 0;
		else if (!strcmp(a, "-integer"))
			o->mode = 1;
		else if (!strcmp(a, "-real") || !strcmp(a, "-numeric"))
			o->mode = 2;
		else if (!strcmp(a, "-increasing"))
			o->desc = 0;
		else if (!strcmp(a, "-decreasing"))
			o->desc = 1;
		else if (!strcmp(a, "-unique"))
			*unique = 1;
		else {
			lfi_error_at_arg(in, i, "bad option '%.50s': use -ascii, -integer, -real, -numeric, "
						"-increasing, -decreasing or -unique", a);
			return -1;
		}
	}
	if (i != argc - 1) {
		lfi_wrong_args(in, argv);
		return -1;
	}
	return i;
}

static lfi_status lfi_cmd_lsort(lfi_interp *in, int argc, char **argv, void *client)
{
	lfi_sortopt o = {0, 0};
	int unique = 0, li = lfi_sort_opts(in, argc, argv, &o, &unique);
	char **e;
	if (li < 0)
		return LFI_ERROR;
	int n = lfi_list_split(in, argv[li], &e);
	if (n < 0)
		return LFI_ERROR;
	lfi_skey *k = malloc(((size_t)n + 1) * sizeof *k);
	lfi_status st = k ? LFI_OK : LFI_ERROR;
	if (!k)
		lfi_error(in, "out of memory");
	for (int i = 0; st == LFI_OK && i < n; i++) {
		k[i].s = e[i];
		if (o.mode == 1)
			st = lfi_get_int(in, e[i], &k[i].i, li);
		else if (o.mode == 2)
			st = lfi_get_double(in, e[i], &k[i].d, li);
	}
	if (st == LFI_OK) {
		qsort_r(k, (size_t)n, sizeof *k, lfi_sort_cmp, &o);
		int m = 0, kept = -1;
		for (int i = 0; i < n; i++)
			if (!unique || kept < 0 || lfi_sort_cmp(&k[kept], &k[i], &o)) {
				e[m++] = k[i].s;
				kept = i;
			} else
				free(k[i].s);
		n = m;
		lfi_buf b;
		lfi_buf_init(&b);
		lfi_buf_add(&b, "", 0);
		for (int i = 0; i < n; i++)
			lfi_list_append(&b, e[i], strlen(e[i]));
		if (b.err) {
			st = lfi_buf_fail(in, &b);
			lfi_buf_free(&b);
		} else {
			lfi_buf_free(&in->result);
			in->result = b;
		}
	}
	free(k);
	lfi_list_free(e, n);
	return st;
}

/* The number of values of range a b s, or -1 (error set). The last value
 * counts when it lands on b within 1e-9 relative to b or s. */
static double lfi_range_count(lfi_interp *in, char **argv, int argc, double a, double b, double s)
{
	if (s == 0) {
		lfi_error_at_arg(in, argc == 4 ? 3 : 0, "range step must not be 0");
		return -1;
	}
	double q = (b - a) / s, tol = 1e-9 * (fabs(b) > fabs(s) ? fabs(b) : fabs(s));
	double rq = nearbyint(q);
	if (q < 0 && !(rq == 0 && fabs(a - b) <= tol)) {
		lfi_error_at_arg(in, argc == 4 ? 3 : 2, "range step %s goes away from %s to %s",
				 argc == 4 ? argv[3] : "1", argv[1], argv[2]);
		return -1;
	}
	double cnt = (rq > q && fabs(a + rq * s - b) <= tol ? rq : floor(q > 0 ? q : 0)) + 1;
	if (!(cnt <= 1e7)) {
		lfi_error(in, "range of %.0f values is too long (limit 10000000)", cnt);
		return -1;
	}
	return cnt;
}

/* Value i of n: an integer range, or a double one ending exactly on b. */
static int lfi_range_value(lfi_interp *in, lfi_buf *r, int ints, long long ia, long long is, double a, double b,
			   double s, long i, long n)
{
	char buf[32];
	if (ints) { /* the values lie between FROM and TO, so they fit */
		__int128 v = (__int128)ia + (__int128)i * is;
		if (v > LLONG_MAX || v < LLONG_MIN) {
			lfi_error(in, "integer overflow");
			return -1;
		}
		return lfi_buf_printf(r, "%lld", (long long)v);
	}
	double x = a + (double)i * s;
	if (i == n - 1 && fabs(x - b) <= 1e-9 * (fabs(b) > fabs(s) ? fabs(b) : fabs(s)))
		x = b;
	return lfi_buf_adds(r, lfi_format_double(in, x, buf));
}

/* range FROM TO ?STEP?: integers if all three are integers, else doubles. */
static lfi_status lfi_cmd_range(lfi_interp *in, int argc, char **argv, void *client)
{
	double a, b, s = 1, dummy;
	long long ia, ib, is = 1;
	if (argc != 3 && argc != 4)
		return lfi_wrong_args(in, argv);
	if (lfi_get_double(in, argv[1], &a, 1) || lfi_get_double(in, argv[2], &b, 2) ||
	    (argc == 4 && lfi_get_double(in, argv[3], &s, 3)))
		return LFI_ERROR;
	int ints = lfi_num_parse(argv[1], &ia, &dummy) == 1 && lfi_num_parse(argv[2], &ib, &dummy) == 1 &&
		   (argc == 3 || lfi_num_parse(argv[3], &is, &dummy) == 1);
	double cnt = lfi_range_count(in, argv, argc, a, b, s);
	if (cnt < 0)
		return LFI_ERROR;
	long n = (long)cnt;
	lfi_buf r;
	lfi_buf_init(&r);
	lfi_buf_add(&r, "", 0);
	for (long i = 0; i < n; i++) {
		if (i)
			lfi_buf_addc(&r, ' ');
		if (lfi_range_value(in, &r, ints, ia, is, a, b, s, i, n) && !r.err) {
			lfi_buf_free(&r);
			return LFI_ERROR;
		}
	}
	return lfi_result_take(in, &r);
}

static const lfi_builtin lfi_sort_cmds[] = {
	{"lsort", lfi_cmd_lsort, "lsort ?-ascii|-integer|-real|-numeric? ?-increasing|-decreasing? ?-unique? LIST",
	 "Returns LIST sorted: as strings (-ascii, the default), as integers (-integer) or as "
	 "floating-point numbers (-real, or -numeric). -decreasing reverses the order; -unique keeps "
	 "one of each run of equal elements."},
	{"range", lfi_cmd_range, "range FROM TO ?STEP?",
	 "Returns the list of numbers FROM, FROM+STEP, ... up to TO (inclusive when TO is reached "
	 "within 1e-9 relative; the last value is then exactly TO). STEP defaults to 1. If all three "
	 "are integers the values are integers, else doubles: range 0 1 0.25 gives 0.0 0.25 0.5 0.75 "
	 "1.0. A zero STEP, or one that goes away from TO, is an error; so is a list of more than "
	 "10000000 values."},
	{NULL, NULL, NULL, NULL}};

int lfi_register_sort(lfi_interp *in)
{
	return lfi_register_table(in, lfi_sort_cmds);
}
