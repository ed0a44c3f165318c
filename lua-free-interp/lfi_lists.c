/* lfi_lists.c: the list commands: list, llength, lindex, lrange, lappend,
 * lset, lsearch, lreverse, join, split, concat, lsort and range. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Sets the result to the list of n elements. */
static lfi_status lfi_result_list(lfi_interp *in, int n, char *const *e)
{
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (int i = 0; i < n; i++)
		lfi_list_append(&b, e[i], strlen(e[i]));
	return lfi_result_take(in, &b);
}

/* Splits argument argi; errors point at it. */
static int lfi_split_arg(lfi_interp *in, char **argv, int argi, char ***e)
{
	const char *err;
	int n = lfi_list_split_n(argv[argi], strlen(argv[argi]), e, &err);
	if (n < 0)
		lfi_error_at_arg(in, argi, "%s", err);
	return n;
}

/* An index: an integer, end, end-K or end+K, for a list of n elements. */
static lfi_status lfi_get_index(lfi_interp *in, const char *s, long long n, long long *out, int argi)
{
	long long k = 0;
	if (!strncmp(s, "end", 3)) {
		if (s[3] && ((s[3] != '-' && s[3] != '+') || !lfi_num_int(s + 4, &k) || s[4] == '-' || s[4] == '+')) {
			lfi_error_at_arg(in, argi, "bad index '%.50s': use an integer, end or end-N", s);
			return LFI_ERROR;
		}
		*out = n - 1 + (s[3] == '-' ? -k : k);
		return LFI_OK;
	}
	if (!lfi_num_int(s, &k)) {
		lfi_error_at_arg(in, argi, "bad index '%.50s': use an integer, end or end-N", s);
		return LFI_ERROR;
	}
	*out = k;
	return LFI_OK;
}

static lfi_status lfi_cmd_list(lfi_interp *in, int argc, char **argv, void *client)
{
	return lfi_result_list(in, argc - 1, argv + 1);
}

static lfi_status lfi_cmd_llength(lfi_interp *in, int argc, char **argv, void *client)
{
	char **e;
	if (argc != 2)
		return lfi_wrong_args(in, argv);
	int n = lfi_split_arg(in, argv, 1, &e);
	if (n < 0)
		return LFI_ERROR;
	lfi_list_free(e, n);
	lfi_set_result_int(in, n);
	return LFI_OK;
}

static lfi_status lfi_cmd_lindex(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc < 2)
		return lfi_wrong_args(in, argv);
	char *cur = lfi_strdup(argv[1]);
	for (int i = 2; cur && i < argc; i++) {
		char **e;
		long long k;
		int n = lfi_list_split(in, cur, &e);
		free(cur);
		cur = NULL;
		if (n < 0)
			return LFI_ERROR;
		if (lfi_get_index(in, argv[i], n, &k, i)) {
			lfi_list_free(e, n);
			return LFI_ERROR;
		}
		cur = lfi_strdup(k >= 0 && k < n ? e[k] : "");
		lfi_list_free(e, n);
	}
	if (!cur) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	lfi_set_result(in, cur);
	free(cur);
	return LFI_OK;
}

static lfi_status lfi_cmd_lrange(lfi_interp *in, int argc, char **argv, void *client)
{
	char **e;
	long long a, b;
	if (argc != 4)
		return lfi_wrong_args(in, argv);
	int n = lfi_split_arg(in, argv, 1, &e);
	if (n < 0)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	if (!lfi_get_index(in, argv[2], n, &a, 2) && !lfi_get_index(in, argv[3], n, &b, 3)) {
		if (a < 0)
			a = 0;
		if (b >= n)
			b = n - 1;
		st = lfi_result_list(in, a <= b ? (int)(b - a + 1) : 0, e + (a <= b ? a : 0));
	}
	lfi_list_free(e, n);
	return st;
}

static lfi_status lfi_cmd_lappend(lfi_interp *in, int argc, char **argv, void *client)
{
	return lfi_var_extend(in, argc, argv, 1);
}

static lfi_status lfi_cmd_lset(lfi_interp *in, int argc, char **argv, void *client)
{
	char **e;
	long long k;
	if (argc != 4)
		return lfi_wrong_args(in, argv);
	const char *cur = lfi_getvar(in, argv[1]);
	if (!cur) {
		lfi_error_at_arg(in, 1, "can't read '%.100s': no such variable", argv[1]);
		return LFI_ERROR;
	}
	int n = lfi_list_split(in, cur, &e);
	if (n < 0)
		return LFI_ERROR;
	if (lfi_get_index(in, argv[2], n, &k, 2) || k < 0 || k >= n) {
		if (!in->err_msg.len || strncmp(lfi_error_message(in), "bad index", 9))
			lfi_error_at_arg(in, 2, "list index %s out of range (the list has %d elements)", argv[2], n);
		lfi_list_free(e, n);
		return LFI_ERROR;
	}
	char *old = e[k];
	e[k] = argv[3];
	lfi_status st = lfi_result_list(in, n, e);
	e[k] = old;
	lfi_list_free(e, n);
	if (st == LFI_OK && lfi_var_set(in, argv[1], lfi_result(in), in->result.len))
		return LFI_ERROR;
	return st;
}

static lfi_status lfi_cmd_lsearch(lfi_interp *in, int argc, char **argv, void *client)
{
	char **e;
	int glob = argc == 4 && !strcmp(argv[1], "-glob");
	if (argc != 3 && !(argc == 4 && (glob || !strcmp(argv[1], "-exact"))))
		return lfi_wrong_args(in, argv);
	int n = lfi_split_arg(in, argv, argc - 2, &e), k;
	if (n < 0)
		return LFI_ERROR;
	for (k = 0; k < n; k++)
		if (glob ? lfi_match(argv[argc - 1], e[k], 0) : !strcmp(e[k], argv[argc - 1]))
			break;
	lfi_list_free(e, n);
	lfi_set_result_int(in, k < n ? k : -1);
	return LFI_OK;
}

static lfi_status lfi_cmd_lreverse(lfi_interp *in, int argc, char **argv, void *client)
{
	char **e;
	if (argc != 2)
		return lfi_wrong_args(in, argv);
	int n = lfi_split_arg(in, argv, 1, &e);
	if (n < 0)
		return LFI_ERROR;
	for (int i = 0; i < n / 2; i++) {
		char *t = e[i];
		e[i] = e[n - 1 - i];
		e[n - 1 - i] = t;
	}
	lfi_status st = lfi_result_list(in, n, e);
	lfi_list_free(e, n);
	return st;
}

static lfi_status lfi_cmd_join(lfi_interp *in, int argc, char **argv, void *client)
{
	char **e;
	if (argc != 2 && argc != 3)
		return lfi_wrong_args(in, argv);
	int n = lfi_split_arg(in, argv, 1, &e);
	if (n < 0)
		return LFI_ERROR;
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (int i = 0; i < n; i++) {
		if (i)
			lfi_buf_adds(&b, argc == 3 ? argv[2] : " ");
		lfi_buf_adds(&b, e[i]);
	}
	lfi_list_free(e, n);
	return lfi_result_take(in, &b);
}

/* split: at any of the (UTF-8) characters of seps; "" splits into characters. */
static lfi_status lfi_cmd_split(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 2 && argc != 3)
		return lfi_wrong_args(in, argv);
	const char *s = argv[1], *seps = argc == 3 ? argv[2] : " \t\n\r";
	size_t n = strlen(s), ns = strlen(seps), start = 0, i = 0;
	lfi_buf b;
	if (n == 0) {
		lfi_set_result(in, "");
		return LFI_OK;
	}
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	while (i < n) {
		size_t k = (size_t)lfi_utf8_len(s + i, n - i);
		if (ns == 0) {
			lfi_list_append(&b, s + i, k);
			start = i + k;
		} else {
			for (size_t j = 0; j < ns; j += (size_t)lfi_utf8_len(seps + j, ns - j))
				if (!strncmp(seps + j, s + i, k) && (size_t)lfi_utf8_len(seps + j, ns - j) == k) {
					lfi_list_append(&b, s + start, i - start);
					start = i + k;
					break;
				}
		}
		i += k;
	}
	if (ns) {
		lfi_list_append(&b, s + start, n - start);
	}
	return lfi_result_take(in, &b);
}

static lfi_status lfi_cmd_concat(lfi_interp *in, int argc, char **argv, void *client)
{
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (int i = 1; i < argc; i++) {
		const char *s = argv[i];
		size_t n = strlen(s);
		while (n && strchr(" \t\n\r", s[n - 1]))
			n--;
		while (n && strchr(" \t\n\r", *s))
			s++, n--;
		if (!n)
			continue;
		if (b.len)
			lfi_buf_addc(&b, ' ');
		lfi_buf_add(&b, s, n);
	}
	return lfi_result_take(in, &b);
}

static const lfi_builtin lfi_list_cmds[] = {
	{"list", lfi_cmd_list, "list ?VALUE ...?",
	 "Returns a list of the values, quoted with braces or backslashes where needed so that each "
	 "one is exactly one element."},
	{"llength", lfi_cmd_llength, "llength LIST", "Returns the number of elements of LIST."},
	{"lindex", lfi_cmd_lindex, "lindex LIST ?INDEX ...?",
	 "Returns element INDEX of LIST (0 is the first; end, end-1, ... count from the last), or an "
	 "empty string if there is none. Several indices walk into nested lists."},
	{"lrange", lfi_cmd_lrange, "lrange LIST FIRST LAST",
	 "Returns the elements FIRST to LAST (inclusive) of LIST as a list."},
	{"lappend", lfi_cmd_lappend, "lappend NAME ?VALUE ...?",
	 "Appends each VALUE as one element to the list in variable NAME (created if needed) and "
	 "returns the new list."},
	{"lset", lfi_cmd_lset, "lset NAME INDEX VALUE",
	 "Replaces element INDEX of the list in variable NAME by VALUE; returns the new list."},
	{"lsearch", lfi_cmd_lsearch, "lsearch ?-exact|-glob? LIST VALUE",
	 "Returns the index of the first element of LIST equal to VALUE (or matching the pattern, "
	 "with -glob), or -1."},
	{"lreverse", lfi_cmd_lreverse, "lreverse LIST", "Returns LIST in reverse order."},
	{"join", lfi_cmd_join, "join LIST ?SEPARATOR?",
	 "Returns the elements of LIST joined by SEPARATOR (default one space)."},
	{"split", lfi_cmd_split, "split STRING ?CHARS?",
	 "Splits STRING at each of the characters in CHARS (default white space) and returns the "
	 "pieces as a list; adjacent separators give empty elements. With CHARS empty, splits into "
	 "single characters."},
	{"concat", lfi_cmd_concat, "concat ?ARG ...?",
	 "Joins the arguments with single spaces, after trimming white space around each; empty "
	 "arguments are dropped. Joining lists gives one list of all their elements."},
	{NULL, NULL, NULL, NULL}};

int lfi_register_sort(lfi_interp *in);

int lfi_register_lists(lfi_interp *in)
{
	return lfi_register_table(in, lfi_list_cmds) || lfi_register_sort(in);
}
