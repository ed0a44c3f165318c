/* test_lfi_parse.c: the lexer: word splitting, quoting, escapes,
 * continuation lines, comments, and lfi_complete. */
#include "tlib.h"
#include "lfi.h"
#include "lfi_int.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static lfi_interp *I;
static char *last;

/* Evaluates s: the result, or "ERR: message". */
static const char *ev(const char *s)
{
	free(last);
	lfi_status st = lfi_eval(I, s, strlen(s), "t.bsh", 1);
	const char *r = st == LFI_ERROR ? lfi_error_message(I) : lfi_result(I);
	last = malloc(strlen(r) + 6);
	sprintf(last, "%s%s", st == LFI_ERROR ? "ERR: " : "", r);
	return last;
}

/* each script runs once (CHECK_STR uses its argument twice) */
#define CHECK_WORDS(text, want, name) do { const char *got_ = words(text); CHECK_STR(got_, want, name); } while (0)
#define T(script, want, name) do { const char *got_ = ev(script); CHECK_STR(got_, want, name); } while (0)

/* Splits text into words with the parser: "w1|w2|...;" per command. */
static const char *words(const char *text)
{
	static char out[4096];
	lfi_parser p;
	lfi_word w;
	out[0] = 0;
	lfi_parse_init(&p, text, strlen(text));
	while (lfi_parse_command(&p)) {
		int r, first = 1;
		while ((r = lfi_parse_word(&p, &w)) > 0) {
			if (!first)
				strcat(out, "|");
			first = 0;
			strncat(out, text + w.cstart, w.cend - w.cstart);
		}
		if (r < 0) {
			snprintf(out, sizeof out, "error %s at %zu", p.err, p.err_off);
			return out;
		}
		strcat(out, ";");
	}
	return out;
}

static void test_lexer(void)
{
	CHECK_WORDS("a b  c", "a|b|c;", "lex blanks");
	CHECK_WORDS("a\tb;c d\ne", "a|b;c|d;e;", "lex separators");
	CHECK_WORDS("a {b c} \"d e\"", "a|b c|d e;", "lex quotes content");
	CHECK_WORDS("a {b {c d} e} f", "a|b {c d} e|f;", "lex nested braces");
	CHECK_WORDS("a [b c] d", "a|[b c]|d;", "lex bracket in word");
	CHECK_WORDS("a x[b {]} c]y d", "a|x[b {]} c]y|d;", "lex bracket with brace inside");
	CHECK_WORDS("# comment\na b", "a|b;", "lex comment");
	CHECK_WORDS("# comment \\\ncontinued\na", "a;", "lex comment continuation");
	CHECK_WORDS("a \\\n   b", "a|b;", "lex continuation separates words");
	CHECK_WORDS("a b#c", "a|b#c;", "lex hash inside word");
	CHECK_WORDS("a; # c\nb", "a;b;", "lex comment after semicolon");
	CHECK_WORDS("a \\{ b", "a|\\{|b;", "lex escaped brace is bare");
	CHECK_WORDS("a {x\\}y}", "a|x\\}y;", "lex escaped brace inside braces");
	CHECK_WORDS("a ${x y} b", "a|${x y}|b;", "lex ${} in word");
	CHECK_WORDS("a {b", "error missing close-brace at 2", "lex missing close-brace at opening");
	CHECK_WORDS("a \"b", "error missing close-quote at 2", "lex missing close-quote at opening");
	CHECK_WORDS("a [b", "error missing close-bracket at 2", "lex missing close-bracket at opening");
	CHECK_WORDS("a {b}c", "error extra characters after close-brace at 5", "lex extra after brace");
	CHECK_WORDS("a \"b\"c", "error extra characters after close-quote at 5", "lex extra after quote");
	CHECK_WORDS("", "", "lex empty");
	CHECK_WORDS("  ;;\n\n ", "", "lex only separators");
	CHECK_WORDS("a ]b", "a|]b;", "lex close bracket at top level is ordinary");
}

static void test_escapes(void)
{
	T("set a \"x\\ty\"", "x\ty", "escape tab");
	T("set a x\\ny", "x\ny", "escape newline bare");
	T("set a \"\\\\ \\$ \\[ \\\" \\{ \\}\"", "\\ $ [ \" { }", "escape specials");
	T("set a \\x41\\x62", "Ab", "escape hex");
	T("set a \\xe9", "\xc3\xa9", "escape hex is a code point (UTF-8)");
	T("set a \\u00e9", "\xc3\xa9", "escape unicode");
	T("set a {\\n}", "\\n", "no escapes in braces");
	T("set a \"a\\\n    b\"", "a b", "backslash-newline in quotes is a space");
	T("set a \\x00", "ERR: escape makes a NUL byte", "escape NUL is an error");
	T("set a \\q", "q", "unknown escape is the character");
	T("set a x\\", "x\\", "trailing backslash is literal");
}

static void test_words(void)
{
	T("list a \"b c\" {d e}", "a {b c} {d e}", "words quoted");
	T("set x 5; list $x ${x} \"$x\" {$x}", "5 5 5 {$x}", "words substitution forms");
	T("set a(1) q; set {a(1)}", "q", "odd variable names via braces");
	T("set x 1; set y a${x}b", "a1b", "braced var name in word");
	T("set x 1; set y $x$x", "11", "two vars");
	T("set y a$", "a$", "lone dollar");
	T("set y [list a [list b c]]", "a {b c}", "nested commands");
	T("set y \"[list a b]\"", "a b", "command in quotes");
	T("set y x[set z 1]y", "x1y", "command inside bare word");
	T("set y {a\n  b}", "a\n  b", "braces keep newlines");
	T("set y [\n list a \n]", "a", "newlines in brackets");
	T("set y 1 ;# trailing comment", "1", "comment after semicolon");
	T("list \\\n a", "a", "continuation before first argument");
	T("set {x y} 3; set r ${x y}", "3", "variable name with space");
	T("set x {}", "", "empty braces");
	T("set x \"\"", "", "empty quotes");
	T("set x [list]", "", "empty command result");
	T("set q [set w 2][set w 3]", "23", "adjacent commands");
	T("set o {a {b c} d}; list x {*}$o y", "x a {b c} d y", "expand {*}");
	T("list {*}{}", "", "expand empty");
	T("{*}{list 1 2}", "1 2", "expand command word");
	T("list {*}", "*", "brace star alone is a word");
	T("set o \"a {b\"; list {*}$o", "ERR: unmatched open brace in list", "expand bad list");
	T("set x 5; subst {x=$x [expr {$x*2}]\\t.}", "x=5 10\t.", "subst");
}

static void test_complete(void)
{
	CHECK(lfi_complete("set a 1", 7), "complete simple");
	CHECK(!lfi_complete("proc f {} {", 11), "incomplete brace");
	CHECK(!lfi_complete("set a [list", 11), "incomplete bracket");
	CHECK(!lfi_complete("set a \"x", 8), "incomplete quote");
	CHECK(!lfi_complete("set a \\\n", 8), "incomplete backslash at end");
	CHECK(lfi_complete("set a \\\\\n", 9), "double backslash is complete");
	CHECK(lfi_complete("set a {x}y", 10), "syntax error counts as complete");
	CHECK(lfi_complete("", 0), "empty is complete");
	CHECK(lfi_complete("# {\n", 4), "brace in comment is ignored");
	CHECK(!lfi_complete("if 1 {\n  puts [\n", 16), "nested open");
	CHECK(!lfi_complete("mesh freqs={1 2", 15), "open key={ value");
	CHECK(!lfi_complete("mesh title=\"a b", 15), "open key=\" value");
	CHECK(lfi_complete("set a \\{", 8), "escaped brace is complete");
}

int main(void)
{
	I = lfi_new();
	CHECK(I != NULL, "lfi_new");
	test_lexer();
	test_escapes();
	test_words();
	test_complete();
	lfi_free(I);
	free(last);
	return tlib_done();
}
