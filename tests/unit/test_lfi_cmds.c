/* test_lfi_cmds.c: the string, format, info and output commands, and a
 * fuzz run of random scripts (no input may crash the interpreter). */
#include "tlib.h"
#include "lfi.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lfi_interp *I;
static char *last;
static char outbuf[4096];

static void capture(void *ctx, int is_err, const char *s, size_t n)
{
	(void)ctx;
	size_t k = strlen(outbuf);
	snprintf(outbuf + k, sizeof outbuf - k, "%s%.*s", is_err ? "E:" : "", (int)n, s);
}

static const char *ev(const char *s)
{
	free(last);
	lfi_status st = lfi_eval(I, s, strlen(s), "c.bsh", 1);
	const char *r = st == LFI_ERROR ? lfi_error_message(I) : lfi_result(I);
	last = malloc(strlen(r) + 6);
	sprintf(last, "%s%s", st == LFI_ERROR ? "ERR: " : "", r);
	return last;
}

#define T(script, want, name) do { const char *got_ = ev(script); CHECK_STR(got_, want, name); } while (0)

static void test_string(void)
{
	T("string length h\xc3\xa9llo", "5", "string length counts characters");
	T("string index abc 1", "b", "string index");
	T("string index abc end", "c", "string index end");
	T("string index abc 9", "", "string index out of range");
	T("string range h\xc3\xa9llo 1 2", "\xc3\xa9l", "string range utf8");
	T("string range abcdef 2 end", "cdef", "string range end");
	T("string equal a a", "1", "string equal");
	T("string equal -nocase A a", "1", "string equal nocase");
	T("string compare a b", "-1", "string compare");
	T("string compare b a", "1", "string compare greater");
	T("string toupper abc", "ABC", "toupper");
	T("string tolower ABC", "abc", "tolower");
	T("string trim \"  ab  \"", "ab", "trim");
	T("string trim xxabxx x", "ab", "trim chars");
	T("string trimleft \"  ab \"", "ab ", "trimleft");
	T("string trimright \" ab  \"", " ab", "trimright");
	T("string repeat ab 3", "ababab", "repeat");
	T("string repeat ab 0", "", "repeat zero");
	T("string match a*c abbbc", "1", "match star");
	T("string match {a?[xy]} abx", "1", "match set");
	T("string match -nocase A* abc", "1", "match nocase");
	T("string match a*d abc", "0", "match fails");
	T("string first b abcb", "1", "first");
	T("string last b abcb", "3", "last");
	T("string first z abc", "-1", "first missing");
	T("string reverse abc", "cba", "reverse");
	T("string is integer 12", "1", "is integer");
	T("string is double 1.5", "1", "is double");
	T("string is integer 1.5", "0", "is integer no");
	T("string lenght x", "ERR: unknown string option 'lenght' (did you mean 'length'?); valid options: compare, equal, first, index, is, last, length, match, range, repeat, reverse, tolower, toupper, trim, trimleft, trimright",
	  "string bad option");
	T("string length", "ERR: wrong # args: should be \"string OPTION STRING ?ARG ...?\"", "string wrong args");
}

static void test_format(void)
{
	T("format %d 42", "42", "format d");
	T("format %5d| 42", "   42|", "format width");
	T("format %-5d| 42", "42   |", "format left");
	T("format %05.1f 3.14159", "003.1", "format zero pad");
	T("format %.3f 2", "2.000", "format f");
	T("format %e 12345.678", "1.234568e+04", "format e");
	T("format %g 0.0001", "0.0001", "format g");
	T("format %s-%s a b", "a-b", "format s");
	T("format {%x %X %o} 255 255 8", "ff FF 10", "format hex");
	T("format %c 65", "A", "format c");
	T("format 100%%", "100%", "format percent");
	T("format %*d 4 7", "   7", "format star width");
	T("format %d", "ERR: not enough arguments for format string", "format missing arg");
	T("format %q 1", "ERR: bad format specifier '%q'", "format bad spec");
	T("format %d abc", "ERR: expected an integer, got 'abc'", "format bad int");
	T("format %f abc", "ERR: expected a number, got 'abc'", "format bad double");
	T("format %999999999d 1", "ERR: format width or precision too large (limit 100000)", "format huge width");
	T("format %", "ERR: bad format specifier '%'", "format trailing percent");
	T("format %n 1", "ERR: bad format specifier '%n'", "format %n rejected");
}

static void test_info_output(void)
{
	T("set iv 1; info exists iv", "1", "info exists");
	T("info exists nope", "0", "info exists no");
	T("info commands lin*", "lindex", "info commands pattern");
	T("proc pp {} {}; info procs", "pp", "info procs");
	T("info complete \"a {b\"", "0", "info complete");
	T("info bogus", "ERR: unknown info option 'bogus'; valid options: args, body, commands, complete, exists, globals, level, procs, vars",
	  "info bad option");
	T("proc lv {} {set a 1; info vars}; lv", "a", "info vars");
	outbuf[0] = 0;
	lfi_set_output(I, capture, NULL);
	T("puts hello; puts -nonewline x; puts stderr oops; echo a b  c; puts stdout y", "", "output commands");
	CHECK_STR(outbuf, "hello\nxE:oops\na b c\ny\n", "output text");
	T("puts", "ERR: wrong # args: should be \"puts ?-nonewline? ?stdout|stderr? STRING\"", "puts wrong args");
	T("puts bad x", "ERR: bad channel 'bad': use stdout or stderr", "puts bad channel");
}

/* Random scripts from a small vocabulary: any result is fine, no crash. */
static void test_fuzz(void)
{
	static const char *const tok[] = {
		"set", "x", "y", "$x", "${y}", "[", "]", "{", "}", "\"", ";", "\n", " ", "\\", "list", "expr", "1", "0",
		"2.5", "+", "*", "/", "(", ")", "incr", "string", "length", "index", "lindex", "end", "proc", "p",
		"p", "$", "#", "if", "catch", "format", "%d", "%s", "split", "join", "concat", "lappend", "append",
		"\\x41", "\\u00e9", "eq", "?", ":", "&&", "||", "**", "-", "abc", "foreach", "i", "return", "break",
		"uplevel", "upvar", "global", "eval", "lsort", "lrange", "string repeat", "unset", "info", "a=b", "k={",
	};
	unsigned seed = 99;
	int n = (int)(sizeof tok / sizeof *tok), ok = 1;
	char *s = malloc(4096);
	for (int t = 0; t < 20000; t++) {
		s[0] = 0;
		int len = 1 + t % 40;
		for (int k = 0; k < len; k++) {
			seed = seed * 1103515245 + 12345;
			strcat(s, tok[(seed >> 16) % (unsigned)n]);
			if ((seed >> 8) & 1)
				strcat(s, " ");
		}
		lfi_status st = lfi_eval(I, s, strlen(s), "fuzz", 1);
		if (st == LFI_ERROR && !*lfi_error_report(I))
			ok = 0;
		lfi_complete(s, strlen(s));
	}
	free(s);
	CHECK(ok, "fuzz 20000 random scripts without a crash");
	T("set after fuzz", "fuzz", "usable after fuzz");
}

int main(void)
{
	I = lfi_new();
	test_string();
	test_format();
	test_info_output();
	lfi_set_output(I, capture, NULL);
	test_fuzz();
	lfi_free(I);
	free(last);
	return tlib_done();
}
