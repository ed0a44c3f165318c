/* test_lfi_list.c: lists: quoting round trip (split(join(x)) == x for
 * awkward elements), the list commands, range and lsort; and number
 * formatting round trip (format then parse gives the same double). */
#include "tlib.h"
#include "lfi.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lfi_interp *I;
static char *last;

static const char *ev(const char *s)
{
	free(last);
	lfi_status st = lfi_eval(I, s, strlen(s), "l.bsh", 1);
	const char *r = st == LFI_ERROR ? lfi_error_message(I) : lfi_result(I);
	last = malloc(strlen(r) + 6);
	sprintf(last, "%s%s", st == LFI_ERROR ? "ERR: " : "", r);
	return last;
}

#define T(script, want, name) do { const char *got_ = ev(script); CHECK_STR(got_, want, name); } while (0)

/* Joins and splits n elements; 1 if they come back unchanged. */
static int roundtrip(int n, char **e)
{
	char *j = lfi_list_join(n, e), **back;
	if (!j)
		return 0;
	int m = lfi_list_split(I, j, &back), ok = m == n;
	for (int i = 0; ok && i < n; i++)
		ok = !strcmp(back[i], e[i]);
	if (!ok)
		printf("# roundtrip failed: %s\n", j);
	if (m >= 0)
		lfi_list_free(back, m);
	free(j);
	return ok;
}

static void test_roundtrip_fixed(void)
{
	char *awk[] = {"", "a b", "{", "}", "{a", "a}", "}{", "\\", "a\\", "\\{", "\"", "\"a b\"", "[x]", "$v",
		       "a;b", "#c", "x#", "\n", "\t", " ", "a\nb", "{a b} c", "\\n", "{}", "{{}", "\\}", "a\\ b",
		       "\xc3\xa9t\xc3\xa9", "}\\", "\\\\", "{\\}"};
	int n = (int)(sizeof awk / sizeof *awk);
	CHECK(roundtrip(n, awk), "roundtrip awkward elements");
	for (int i = 0; i < n; i++) {
		char name[64];
		snprintf(name, sizeof name, "roundtrip single element %d", i);
		CHECK(roundtrip(1, &awk[i]), name);
	}
}

/* Random strings from an alphabet of special characters. */
static void test_roundtrip_random(void)
{
	const char *alpha = "ab {}[]$\\\";#\n\t\"";
	unsigned seed = 12345;
	int fails = 0;
	for (int t = 0; t < 2000; t++) {
		char *e[6];
		int n = 1 + t % 6;
		for (int i = 0; i < n; i++) {
			int len = (int)((seed = seed * 1103515245 + 12345) >> 16) % 8;
			e[i] = malloc((size_t)len + 1);
			for (int k = 0; k < len; k++)
				e[i][k] = alpha[((seed = seed * 1103515245 + 12345) >> 16) % strlen(alpha)];
			e[i][len] = 0;
		}
		fails += !roundtrip(n, e);
		for (int i = 0; i < n; i++)
			free(e[i]);
	}
	CHECK(fails == 0, "roundtrip 2000 random lists");
}

static void test_split_rules(void)
{
	char **e;
	int n = lfi_list_split(I, "  a {b c}  \"d e\" f\\ g {} ", &e);
	CHECK(n == 5 && !strcmp(e[0], "a") && !strcmp(e[1], "b c") && !strcmp(e[2], "d e") && !strcmp(e[3], "f g") &&
		      !strcmp(e[4], ""),
	      "split rules");
	lfi_list_free(e, n);
	CHECK(lfi_list_split(I, "a {b", &e) < 0 && !strcmp(lfi_error_message(I), "unmatched open brace in list"),
	      "split unmatched brace");
	CHECK(lfi_list_split(I, "a \"b", &e) < 0 && !strcmp(lfi_error_message(I), "unmatched open quote in list"),
	      "split unmatched quote");
	CHECK(lfi_list_split(I, "{a}b", &e) < 0, "split brace followed by text");
	n = lfi_list_split(I, "", &e);
	CHECK(n == 0 && e, "split empty list");
	lfi_list_free(e, n);
}

static void test_list_cmds(void)
{
	T("list a {b c} \"\" {$x}", "a {b c} {} {$x}", "list quoting");
	T("list \"a\\{\"", "a\\{", "list escapes unbalanced brace");
	T("llength {a {b c} d}", "3", "llength");
	T("llength \"a {b\"", "ERR: unmatched open brace in list", "llength bad list");
	T("lindex {a b c} 1", "b", "lindex");
	T("lindex {a b c} end", "c", "lindex end");
	T("lindex {a b c} end-1", "b", "lindex end-1");
	T("lindex {a b c} 5", "", "lindex out of range");
	T("lindex {a {b c}} 1 0", "b", "lindex nested");
	T("lindex {a b} 1.0", "b", "lindex integral double");
	T("lindex {a b} 0.5", "ERR: bad index '0.5': use an integer, end or end-N", "lindex bad index");
	T("lrange {a b c d} 1 2", "b c", "lrange");
	T("lrange {a b c d} 2 end", "c d", "lrange end");
	T("lrange {a b c} 2 1", "", "lrange empty");
	T("set l {}; lappend l a {b c}; lappend l d", "a {b c} d", "lappend");
	T("set l {a b c}; lset l 1 X", "a X c", "lset");
	T("lset l 5 X", "ERR: list index 5 out of range (the list has 3 elements)", "lset range");
	T("lsearch {a b c} c", "2", "lsearch");
	T("lsearch {a b c} z", "-1", "lsearch missing");
	T("lsearch -glob {apple banana} b*", "1", "lsearch glob");
	T("lreverse {1 2 3}", "3 2 1", "lreverse");
	T("join {a b c} ,", "a,b,c", "join");
	T("join {a {b c}}", "a b c", "join default");
	T("split a,b,,c ,", "a b {} c", "split");
	T("split \"a b\"", "a b", "split default");
	T("split abc {}", "a b c", "split chars");
	T("split x:y\\;z :\\;", "x y z", "split several chars");
	T("concat {a b} { c } {} d", "a b c d", "concat");
	T("lsort {b a c}", "a b c", "lsort");
	T("lsort -decreasing {b a c}", "c b a", "lsort decreasing");
	T("lsort -integer {10 9 100}", "9 10 100", "lsort integer");
	T("lsort -real {1.5 -2 1e1}", "-2 1.5 1e1", "lsort real");
	T("lsort -numeric {3 0.5 2}", "0.5 2 3", "lsort numeric");
	T("lsort -unique {b a b c a}", "a b c", "lsort unique");
	T("lsort -integer {1 x}", "ERR: expected an integer, got 'x'", "lsort bad number");
	T("lsort -bogus {1}", "ERR: bad option '-bogus': use -ascii, -integer, -real, -numeric, -increasing, -decreasing or -unique",
	  "lsort bad option");
}

static void test_range(void)
{
	T("range 0 1 0.25", "0.0 0.25 0.5 0.75 1.0", "range doubles");
	T("range 1 5", "1 2 3 4 5", "range integers");
	T("range 0 10 3", "0 3 6 9", "range integer step");
	T("range 5 1 -2", "5 3 1", "range negative step");
	T("range 0 1 0.1", "0.0 0.1 0.2 0.30000000000000004 0.4 0.5 0.6000000000000001 0.7000000000000001 0.8 0.9 1.0",
	  "range tenths end exactly at TO");
	T("llength [range 0 1 0.001]", "1001", "range count with rounding");
	T("range 0 0.3 0.1", "0.0 0.1 0.2 0.3", "range end within tolerance");
	T("range 1 1", "1", "range single");
	T("range 0 1 0", "ERR: range step must not be 0", "range zero step");
	T("range 5 1", "ERR: range step 1 goes away from 5 to 1", "range wrong sign");
	T("range 0 1 -0.5", "ERR: range step -0.5 goes away from 0 to 1", "range wrong sign explicit");
	T("range 0 1e9", "ERR: range of 1000000001 values is too long (limit 10000000)", "range too long");
	T("range a 1", "ERR: expected a number, got 'a'", "range bad number");
	T("llength [range 1 100000]", "100000", "range large");
	T("range -9000000000000000000 9000000000000000000 9000000000000000000", "-9000000000000000000 0 9000000000000000000",
	  "range extreme integers");
	T("range 3 1 -1", "3 2 1", "range integer down");
	T("range 0 -1 -0.5", "0.0 -0.5 -1.0", "range double down");
}

static void test_numbers(void)
{
	unsigned long long s = 88172645463325252ull;
	int bad = 0;
	char buf[32];
	for (int i = 0; i < 20000; i++) {
		s ^= s << 13;
		s ^= s >> 7;
		s ^= s << 17;
		double x;
		memcpy(&x, &s, sizeof x);
		if (!isfinite(x))
			continue;
		lfi_format_double(NULL, x, buf);
		double y;
		if (lfi_get_double(I, buf, &y, -1) != LFI_OK || memcmp(&x, &y, sizeof x)) {
			if (bad++ < 3)
				printf("# %.17g -> %s\n", x, buf);
		}
	}
	CHECK(bad == 0, "format/parse round trip of 20000 random doubles");
	double v[] = {0.1, 1.0 / 3, 1e-300, 5e-324, 1.7976931348623157e308, 123456789012345678.0, -2.5, 100};
	for (size_t i = 0; i < sizeof v / sizeof *v; i++) {
		double y;
		lfi_format_double(I, v[i], buf);
		CHECK(lfi_get_double(I, buf, &y, -1) == LFI_OK && y == v[i], buf);
	}
	CHECK_STR(lfi_format_double(NULL, 0.1, buf), "0.1", "shortest 0.1");
	CHECK_STR(lfi_format_double(NULL, 100, buf), "100.0", "whole double keeps .0");
	CHECK_STR(lfi_format_double(NULL, 1e21, buf), "1e+21", "exponent form");
	CHECK_STR(lfi_format_double(NULL, INFINITY, buf), "Inf", "inf prints");
	long long k;
	double d;
	CHECK(lfi_get_int(I, " 42 ", &k, -1) == LFI_OK && k == 42, "get_int blanks");
	CHECK(lfi_get_int(I, "0x10", &k, -1) == LFI_OK && k == 16, "get_int hex");
	CHECK(lfi_get_int(I, "4.0", &k, -1) == LFI_OK && k == 4, "get_int integral double");
	CHECK(lfi_get_int(I, "5.5", &k, -1) == LFI_ERROR && !strcmp(lfi_error_message(I), "expected an integer, got '5.5'"),
	      "get_int rejects 5.5");
	CHECK(lfi_get_double(I, "abc", &d, -1) == LFI_ERROR && !strcmp(lfi_error_message(I), "expected a number, got 'abc'"),
	      "get_double message");
	CHECK(lfi_get_double(I, "inf", &d, -1) == LFI_ERROR, "inf is not a number");
	CHECK(lfi_get_double(I, "nan", &d, -1) == LFI_ERROR, "nan is not a number");
	CHECK(lfi_get_double(I, "1e", &d, -1) == LFI_ERROR, "1e is not a number");
	CHECK(lfi_get_double(I, "", &d, -1) == LFI_ERROR, "empty is not a number");
	CHECK(lfi_get_double(I, "-1.5e-3", &d, -1) == LFI_OK && d == -1.5e-3, "get_double exponent");
}

int main(void)
{
	I = lfi_new();
	test_roundtrip_fixed();
	test_roundtrip_random();
	test_split_rules();
	test_list_cmds();
	test_range();
	test_numbers();
	lfi_free(I);
	free(last);
	return tlib_done();
}
