/* test_lfi_expr.c: expressions: precedence, types, functions, errors. */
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
	lfi_status st = lfi_eval(I, s, strlen(s), "e.bsh", 1);
	const char *r = st == LFI_ERROR ? lfi_error_message(I) : lfi_result(I);
	last = malloc(strlen(r) + 6);
	sprintf(last, "%s%s", st == LFI_ERROR ? "ERR: " : "", r);
	return last;
}

/* each script runs once (CHECK_STR uses its argument twice) */
#define T(script, want, name) do { const char *got_ = ev(script); CHECK_STR(got_, want, name); } while (0)

/* E(expression, result): expr {expression} */
static void E(const char *e, const char *want)
{
	char *s = malloc(strlen(e) + 16), name[200];
	sprintf(s, "expr {%s}", e);
	snprintf(name, sizeof name, "expr %s", e);
	const char *got = ev(s);
	CHECK_STR(got, want, name);
	free(s);
}

static void test_precedence(void)
{
	E("1 + 2 * 3", "7");
	E("(1 + 2) * 3", "9");
	E("10 - 4 - 3", "3");
	E("2 ** 3 ** 2", "512");
	E("-2 ** 2", "-4");
	E("2 ** -1", "0.5");
	E("1 + 2 == 3", "1");
	E("1 < 2 == 1", "1");
	E("1 | 2 ^ 3 & 4", "3");
	E("6 & 3", "2");
	E("6 | 3", "7");
	E("6 ^ 3", "5");
	E("1 << 4 >> 2", "4");
	E("1 || 0 && 0", "1");
	E("!0 + 1", "2");
	E("~0", "-1");
	E("- -3", "3");
	E("+4", "4");
	E("1 ? 2 : 3", "2");
	E("0 ? 2 : 0 ? 4 : 5", "5");
	E("1 ? 0 ? 6 : 7 : 8", "7");
	E("7 % 3", "1");
	E("-7 % 3", "2");
	E("7 % -3", "-2");
	E("3 >= 3 && 2 <= 1 || 4 > 3", "1");
	E("1 != 1", "0");
}

static void test_types(void)
{
	E("1 / 2", "0.5");
	E("4 / 2", "2.0");
	E("1.0 * 2", "2.0");
	E("2 * 3", "6");
	E("0.1 + 0.2", "0.30000000000000004");
	E("1e-3", "0.001");
	E("1E3", "1000.0");
	E("0x1F + 0b101", "36");
	E(".5 + 1", "1.5");
	E("9223372036854775807", "9223372036854775807");
	E("9223372036854775807 + 1", "ERR: integer overflow");
	E("-9223372036854775807 - 2", "ERR: integer overflow");
	E("3037000500 * 3037000500", "ERR: integer overflow");
	E("2 ** 63", "ERR: integer overflow");
	E("2 ** 62", "4611686018427387904");
	E("99999999999999999999", "1e+20");
	E("1e308 * 10", "ERR: floating-point overflow");
	E("1 / 0", "ERR: division by zero");
	E("1.5 / 0.0", "ERR: division by zero");
	E("5 % 0", "ERR: division by zero");
	E("5.5 % 2", "ERR: '%' needs integers, got a floating-point value");
	E("0 ** -1", "ERR: division by zero");
	E("1 << 64", "ERR: shift count 64 out of range 0..63");
	E("\"abc\" eq \"abc\"", "1");
	E("\"abc\" ne {abd}", "1");
	E("\"abc\" < \"abd\"", "1");
	E("\"10\" == 10.0", "1");
	E("\"1.0\" eq 1", "0");
	E("{01} == 1", "1");
	E("\"abc\" + 1", "ERR: expected a number, got 'abc' (operand of '+')");
	E("true && yes", "1");
	E("off || no", "0");
	E("-0.0", "-0.0");
	E("1e999", "ERR: expected a number, got '1e999'");
	E("max(1, 2, 3, 4, 5, 6, 7, 8, 9, 10)", "10");
}

static void test_functions(void)
{
	E("sin(0)", "0.0");
	E("cos(0)", "1.0");
	E("atan2(1, 1) * 4 == pi", "1");
	E("sqrt(16)", "4.0");
	E("abs(-3)", "3");
	E("abs(-3.5)", "3.5");
	E("pow(2, 10)", "1024.0");
	E("min(3, 1, 2)", "1");
	E("max(3, 1.5, 2)", "3");
	E("max(1, 2.5)", "2.5");
	E("floor(2.7)", "2.0");
	E("ceil(2.1)", "3.0");
	E("round(2.5)", "3");
	E("round(-2.5)", "-3");
	E("int(-3.7)", "-3");
	E("int(5)", "5");
	E("double(3)", "3.0");
	E("fmod(7, 2)", "1.0");
	E("hypot(3, 4)", "5.0");
	E("exp(0) + log(1) + log10(100)", "3.0");
	E("sinh(0) + cosh(0) + tanh(0)", "1.0");
	E("asin(1) * 2 == pi", "1");
	E("acos(1) + atan(0) + tan(0)", "0.0");
	E("pi", "3.141592653589793");
	E("pi()", "3.141592653589793");
	E("e", "2.718281828459045");
	E("sqrt(-1)", "ERR: sqrt(-1): argument out of domain");
	E("log(0)", "ERR: log(0): result out of range");
	E("exp(1000)", "ERR: exp(1000): result out of range");
	E("int(1e300)", "ERR: integer overflow");
	E("sqrt(1, 2)", "ERR: wrong # args for sqrt(): expected 1, got 2");
	E("min()", "ERR: min() needs at least one argument");
	E("sqr(2)", "ERR: unknown function 'sqr'; did you mean 'sqrt'?");
	E("nosuchfn(2)", "ERR: unknown function 'nosuchfn'");
	E("sin(\"x\")", "ERR: expected a number, got 'x' (operand of 'sin')");
}

static void test_operands(void)
{
	ev("set x 3; set y 4.5; set s hello");
	E("$x * 2", "6");
	E("$y * 2", "9.0");
	E("${x} + 1", "4");
	E("[set x] + [expr {$x + 1}]", "7");
	E("\"$s world\" eq {hello world}", "1");
	E("$nope + 1", "ERR: can't read 'nope': no such variable");
	E("0 && $nope", "0");
	E("1 || [error never]", "1");
	E("0 ? [error never] : 2", "2");
	E("1 ? 2 : $nope", "2");
	T("expr $x + 1", "4", "expr with several words");
	T("expr {$x}", "3", "expr single var keeps string");
	T("set z 007; expr {$z}", "7", "expr of a numeric variable gives the number");
	T("set w hello; expr {$w}", "hello", "expr of a string variable gives the string");
	T("expr {$z + 0}", "7", "numeric string operand");
}

static void test_syntax(void)
{
	E("1 +", "ERR: syntax error in expression \"1 +\": expected an operand at end");
	E("(1 + 2", "ERR: syntax error in expression \"(1 + 2\": expected ')' at end");
	E("1 + 2)", "ERR: syntax error in expression \"1 + 2)\": unexpected text at ')'");
	E("1 = 2", "ERR: syntax error in expression \"1 = 2\": unexpected '=' (compare with ==) at '= 2'");
	E("1 ? 2", "ERR: syntax error in expression \"1 ? 2\": expected ':' at end");
	E("abc", "ERR: unknown name 'abc' in expression (a variable is $abc, a string \"abc\")");
	E("1.2.3", "ERR: expected a number, got '1.2.3'");
	E("12abc", "ERR: expected a number, got '12abc'");
	E("", "ERR: syntax error in expression \"\": expected an operand at end");
	E("max(1 2)", "ERR: syntax error in expression \"max(1 2)\": expected ',' or ')' at '2)'");
	E("\"abc", "ERR: syntax error in expression \"\"abc\": missing close-quote at '\"abc'");
	E("[list", "ERR: missing close-bracket");
	T("expr", "ERR: wrong # args: should be \"expr EXPRESSION\"", "expr no args");
}

static void test_precision(void)
{
	T("precision", "0", "precision default");
	T("precision 4; expr {1/3.0}", "0.3333", "precision 4");
	T("expr {2.0 * 1}", "2.0", "precision keeps .0");
	T("expr {7 * 3}", "21", "precision leaves integers");
	T("precision 0; expr {1/3.0}", "0.3333333333333333", "precision 0 shortest");
	T("precision 18", "ERR: precision must be 0 (shortest exact form) or 1..17, got 18", "precision range");
	T("precision x", "ERR: expected an integer, got 'x'", "precision not a number");
}

int main(void)
{
	I = lfi_new();
	test_precedence();
	test_types();
	test_functions();
	test_operands();
	test_syntax();
	test_precision();
	lfi_free(I);
	free(last);
	return tlib_done();
}
