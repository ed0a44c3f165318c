/* test_lfi_eval.c: the evaluator: substitution, scope, procs, control
 * flow, catch, error reports with exact FILE:LINE:COL and caret, the
 * limits, interrupts, and two interpreters in one process. */
#include "tlib.h"
#include "lfi.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static lfi_interp *I;
static char *last;

static const char *evn(const char *s, size_t n)
{
	free(last);
	lfi_status st = lfi_eval(I, s, n, "t.bsh", 1);
	const char *r = st == LFI_ERROR ? lfi_error_message(I) : lfi_result(I);
	last = malloc(strlen(r) + 6);
	sprintf(last, "%s%s", st == LFI_ERROR ? "ERR: " : "", r);
	return last;
}

static const char *ev(const char *s)
{
	return evn(s, strlen(s));
}

/* The full error report of s (or "OK"). */
static const char *rep(const char *s)
{
	if (lfi_eval(I, s, strlen(s), "t.bsh", 1) != LFI_ERROR)
		return "OK";
	return lfi_error_report(I);
}

/* each script runs once (CHECK_STR uses its argument twice) */
#define T(script, want, name) do { const char *got_ = ev(script); CHECK_STR(got_, want, name); } while (0)
#define R(script, want, name) do { const char *got_ = rep(script); CHECK_STR(got_, want, name); } while (0)

static void test_vars(void)
{
	T("set a 1", "1", "set returns value");
	T("set a", "1", "set reads");
	T("set nope", "ERR: can't read 'nope': no such variable", "unset variable read");
	T("unset a; info exists a", "0", "unset");
	T("unset a", "ERR: can't unset 'a': no such variable", "unset missing");
	T("unset -nocomplain a", "", "unset -nocomplain");
	T("set i 5; incr i; incr i 10", "16", "incr");
	T("incr fresh", "1", "incr creates");
	T("set i 9223372036854775807; incr i", "ERR: integer overflow", "incr overflow");
	T("set i abc; incr i", "ERR: expected an integer, got 'abc'", "incr non-integer");
	T("set s a; append s b c; set s", "abc", "append");
	T("set x 3; set y $x$x", "33", "substitution");
	T("set cmd list; $cmd a b", "a b", "command from variable");
	T("set", "ERR: wrong # args: should be \"set NAME ?VALUE?\"", "wrong # args uses synopsis");
}

static void test_procs(void)
{
	T("proc sq {x} {expr {$x * $x}}; sq 7", "49", "proc basic");
	T("proc d {a {b 10}} {list $a $b}; d 1", "1 10", "proc default");
	T("d 1 2", "1 2", "proc default given");
	T("proc v {a args} {list $a $args}; v 1 2 3", "1 {2 3}", "proc args");
	T("v 1", "1 {}", "proc args empty");
	T("d", "ERR: wrong # args: should be \"d a ?b?\"", "proc too few");
	T("d 1 2 3", "ERR: wrong # args: should be \"d a ?b?\"", "proc too many");
	T("proc r {} {return 5; error no}; r", "5", "return");
	T("proc r {} {return}; r", "", "return empty");
	T("set g 1; proc loc {} {set g 2}; loc; set g", "1", "local scope");
	T("proc glo {} {global g; set g 3}; glo; set g", "3", "global");
	T("proc noglo {} {set g}; noglo", "ERR: can't read 'g': no such variable", "globals not visible");
	T("proc up {n} {upvar $n v; set v 42}; up zz; set zz", "42", "upvar");
	T("proc upl {} {uplevel {set ww 7}}; upl; set ww", "7", "uplevel");
	T("proc fact {n} {if {$n <= 1} {return 1}; expr {$n * [fact [expr {$n - 1}]]}}; fact 20",
	  "2432902008176640000", "recursion");
	T("proc self {} {proc self {} {return new}; return old}; list [self] [self]", "old new",
	  "proc redefined while running");
	T("info procs sq", "sq", "info procs");
	T("info body sq", "expr {$x * $x}", "info body");
	T("info args d", "a {b 10}", "info args");
	T("proc lv {} {info level}; lv", "1", "info level");
	T("proc bk {} {break}; bk", "ERR: invoked \"break\" outside of a loop", "break out of proc");
	T("proc u2 {} {upvar #0 gg v; set v 9}; proc u1 {} {u2}; u1; set gg", "9", "upvar #0");
	T("proc w2 {} {upvar 2 top v; set v 8}; proc w1 {} {w2}; w1; set top", "8", "upvar 2");
	T("proc x1 {} {set loc 1; x2; set loc}; proc x2 {} {uplevel 1 {incr loc}}; x1", "2", "uplevel into caller");
	T("proc y1 {} {uplevel #0 {set yy 3}}; y1; set yy", "3", "uplevel #0");
	T("proc z1 {} {upvar 5 a b}; z1", "ERR: bad level '5': expected 0 ... 1 levels up, or #0 ... #1", "upvar bad level");
	T("proc z2 {} {set q 1; global q}; z2", "ERR: variable 'q' already exists", "global after local");
	T("proc z3 {} {upvar 0 s s}; z3", "ERR: cannot link variable 's' to itself", "upvar self link");
	T("proc va {args} {llength $args}; va {*}{a b c}", "3", "expanded arguments to args");
}

static void test_control(void)
{
	T("if {1} {set r a} else {set r b}", "a", "if true");
	T("if {0} {set r a} else {set r b}", "b", "if else");
	T("if {0} {set r a} elseif {1} {set r c} else {set r b}", "c", "elseif");
	T("if 0 then {set r a}", "", "if false no else");
	T("if {1} then {set r t}", "t", "if then");
	T("if {yes} {set r y}", "y", "if boolean word");
	T("set c abc; if {$c} {set r y}", "ERR: expected a boolean, got 'abc'", "if bad condition");
	T("if {abc} {set r y}", "ERR: unknown name 'abc' in expression (a variable is $abc, a string \"abc\")", "if bare word");
	T("set i 0; set s 0; while {$i < 10} {incr i; if {$i == 3} continue; if {$i > 5} break; incr s $i}; set s",
	  "12", "while break continue");
	T("set s {}; for {set i 0} {$i < 3} {incr i} {lappend s $i}; set s", "0 1 2", "for");
	T("set s {}; foreach x {a b c} {lappend s $x}; set s", "a b c", "foreach");
	T("set s {}; foreach {x y} {1 2 3} {lappend s $x-$y}; set s", "1-2 3-", "foreach pairs");
	T("set s {}; foreach x {1 2} y {a b c} {lappend s $x$y}; set s", "1a 2b c", "foreach parallel");
	T("set s {}; foreach x {1 2 3} {if {$x == 2} break; lappend s $x}; set s", "1", "foreach break");
	T("catch {error boom} m", "1", "catch code");
	T("set m", "boom", "catch message");
	T("catch {set q 5} m; set m", "5", "catch result");
	T("catch {return 3}", "2", "catch return code");
	T("catch {break}", "3", "catch break code");
	T("eval {set e 1}; eval set e 2", "2", "eval");
	T("break", "ERR: invoked \"break\" outside of a loop", "top-level break");
	T("return 9", "9", "top-level return");
	T("set a 1; error \"bad $a\"", "ERR: bad 1", "error");
	T("xyzzy", "ERR: unknown command 'xyzzy'", "unknown command");
	T("foo", "ERR: unknown command 'foo'; did you mean 'for'?", "unknown command close to for");
	T("pust x", "ERR: unknown command 'pust'; did you mean 'puts'?", "unknown command hint");
	T("whille 1 {}", "ERR: unknown command 'whille'; did you mean 'while'?", "unknown command hint 2");
}

static void test_reports(void)
{
	R("set a 1\nxyzzy bar", "t.bsh:2:1: unknown command 'xyzzy'\n    xyzzy bar\n    ^", "report unknown command");
	R("set a 1; set b [nope 2]", "t.bsh:1:17: unknown command 'nope'\n    set a 1; set b [nope 2]\n                    ^",
	  "report inside brackets");
	R("if {1} {\n  set x 1\n    bad\n}", "t.bsh:3:5: unknown command 'bad'\n        bad\n        ^", "report in if body");
	R("proc p {} {\n\tset x 1\n\tzork\n}\np", "t.bsh:3:2: unknown command 'zork'\n    \tzork\n    \t^\n    called from t.bsh:5:1",
	  "report in proc body with tab");
	R("set x \\\n  [list] ; set y \\\n  $nope", "t.bsh:3:3: can't read 'nope': no such variable\n      $nope\n      ^",
	  "report across continuation lines");
	R("foreach i {1 2} {\n  while {1} {\n    for {} {1} {} {\n      error deep\n    }\n  }\n}",
	  "t.bsh:4:7: deep\n          error deep\n          ^", "report in nested loop bodies");
	R("set a {x\nset b [list\n", "t.bsh:1:7: missing close-brace\n    set a {x\n          ^", "report open brace position");
	R("proc f {} {\n  if {1} {\n    set x 1\n", "t.bsh:1:11: missing close-brace (the innermost unclosed '{' is at line 2, column 10)\n    proc f {} {\n              ^",
	  "report innermost unclosed brace");
	R("puts \"abc", "t.bsh:1:6: missing close-quote\n    puts \"abc\n         ^", "report open quote");
	R("list a [list b", "t.bsh:1:8: missing close-bracket\n    list a [list b\n           ^", "report open bracket");
	R("set a 1 2 3", "t.bsh:1:1: wrong # args: should be \"set NAME ?VALUE?\"\n    set a 1 2 3\n    ^", "report wrong args");
	R("lindex {a b} x", "t.bsh:1:14: bad index 'x': use an integer, end or end-N\n    lindex {a b} x\n                 ^",
	  "report points at bad argument");
	R("proc a {} {b}\nproc b {} {\n  c\n}\nproc c {} {error inner}\na",
	  "t.bsh:5:12: inner\n    proc c {} {error inner}\n               ^\n    called from t.bsh:3:3\n    called from t.bsh:1:12\n    called from t.bsh:6:1",
	  "report call chain");
	R("set x \"a\nb\" ; zork", "t.bsh:2:6: unknown command 'zork'\n    b\" ; zork\n         ^", "report line count in quoted word");
	R("eval {\n  zork\n}", "t.bsh:2:3: unknown command 'zork'\n      zork\n      ^\n    called from t.bsh:1:1", "report in eval");
	R("set b {zork}; eval $b", "t.bsh:1:15: unknown command 'zork'\n    set b {zork}; eval $b\n                  ^", "report dynamic eval at caller");
	R("expr {1 +}", "t.bsh:1:10: syntax error in expression \"1 +\": expected an operand at end\n    expr {1 +}\n             ^",
	  "report expr syntax at its place");
	R("set x [expr {1 +\n  $nope}]", "t.bsh:2:3: can't read 'nope': no such variable\n      $nope}]\n      ^",
	  "report unknown variable inside a braced expression");
	R("expr {2 * 12x}", "t.bsh:1:11: expected a number, got '12x'\n    expr {2 * 12x}\n              ^", "report bad number in expression");
	R("set e {$qz}; expr $e", "t.bsh:1:19: can't read 'qz': no such variable\n    set e {$qz}; expr $e\n                      ^",
	  "report expression from a variable at its word");
	R("set a 1\r\nzork\r\n", "t.bsh:2:1: unknown command 'zork'\n    zork\n    ^", "report CRLF line");
	R("set x \xc3\xa9; zork", "t.bsh:1:11: unknown command 'zork'\n    set x \xc3\xa9; zork\n             ^", "report caret counts characters, column bytes");
	R("catch {error x}; set ok 1", "OK", "catch clears the error");
}

static void test_source(void)
{
	char path[] = "/tmp/lfi_test_srcXXXXXX";
	int fd = mkstemp(path);
	const char *text = "set sv 10\nproc sp {} {\n  nosuch\n}\nreturn early\nset sv 20\n";
	CHECK(fd >= 0 && write(fd, text, strlen(text)) == (ssize_t)strlen(text), "write temp script");
	close(fd);
	char cmd[256], want[512];
	snprintf(cmd, sizeof cmd, "source %s", path);
	T(cmd, "early", "source returns early");
	T("set sv", "10", "source ran the file");
	snprintf(want, sizeof want, "%s:3:3: unknown command 'nosuch'\n      nosuch\n      ^\n    called from t.bsh:1:1", path);
	R("sp", want, "report line in sourced proc");
	snprintf(cmd, sizeof cmd, "set q 1\nsource %s\nsp", path);
	snprintf(want, sizeof want, "%s:3:3: unknown command 'nosuch'\n      nosuch\n      ^\n    called from t.bsh:3:1", path);
	R(cmd, want, "report line in sourced proc, later call");
	CHECK(lfi_source(I, path) == LFI_OK && !strcmp(lfi_result(I), "early"), "lfi_source");
	unlink(path);
	T("source /nonexistent/x.bsh", "ERR: cannot read '/nonexistent/x.bsh': No such file or directory", "source missing file");
	CHECK(lfi_source(I, "x.bsh") == LFI_ERROR &&
		      !strcmp(lfi_error_message(I), "cannot read 'x.bsh': No such file or directory"),
	      "lfi_source missing file message");
}

static void test_limits(void)
{
	T("proc inf {} {inf}; inf", "ERR: too many nested evaluations (infinite recursion?)", "deep recursion is an error");
	T("proc inf2 {n} {inf2 [expr {$n+1}]}; catch {inf2 0} m; set m", "too many nested evaluations (infinite recursion?)",
	  "deep recursion caught");
	T("set ok 1", "1", "interpreter usable after recursion");
	/* a 10 MB line of words */
	size_t n = 1500000;
	char *big = malloc(n * 7 + 64);
	size_t k = (size_t)sprintf(big, "llength [list");
	for (size_t i = 0; i < n; i++)
		k += (size_t)sprintf(big + k, " w%05zu", i % 100000);
	k += (size_t)sprintf(big + k, "]");
	CHECK(k > 10000000, "big line over 10 MB");
	T(big, "1500000", "10 MB line of words");
	free(big);
	T("string repeat abc 100000000", "ERR: string repeat: result too long (limit 256 MiB)", "value size limit");
	const char nul[] = "set a 1\nset b x\0y\n";
	{ const char *got_ = evn(nul, sizeof nul - 1); CHECK_STR(got_, "ERR: NUL byte in script", "NUL byte"); }
	CHECK_STR(lfi_error_report(I), "t.bsh:2:8: NUL byte in script\n    set b x\xef\xbf\xbdy\n           ^", "NUL byte position");
	T("set a 1\nset b \xff\n", "ERR: invalid UTF-8 byte 0xff", "invalid UTF-8");
	CHECK_STR(lfi_error_report(I), "t.bsh:2:7: invalid UTF-8 byte 0xff\n    set b \xef\xbf\xbd\n          ^", "invalid UTF-8 position");
	T("set a \xc3(", "ERR: invalid UTF-8 byte 0xc3", "truncated UTF-8");
	T("set a \xe2\x82\xac", "\xe2\x82\xac", "valid UTF-8");
	char *deep = malloc(5000);
	strcpy(deep, "set a ");
	for (int i = 0; i < 1500; i++)
		strcat(deep, "[");
	T(deep, "ERR: too many nested brackets", "deeply nested brackets");
	strcpy(deep, "expr {");
	for (int i = 0; i < 3000; i++)
		strcat(deep, "(");
	strcat(deep, "}");
	T(deep, "ERR: expression nested too deeply", "deeply nested parentheses");
	free(deep);
	T("range 0 1e12", "ERR: range of 1000000000001 values is too long (limit 10000000)", "range too long");
}

static int counter;
static lfi_status cmd_tick(lfi_interp *in, int argc, char **argv, void *client)
{
	(void)argc, (void)argv, (void)client;
	if (++counter == 100)
		lfi_interrupt(in);
	return LFI_OK;
}

static void test_interrupt(void)
{
	lfi_cmddef d = {"tick", cmd_tick, NULL, NULL, "tick", "Counts.", NULL};
	CHECK(lfi_register(I, &d) == 0, "register host command");
	T("while 1 {tick}", "ERR: interrupted", "interrupt stops a loop");
	CHECK(counter == 100, "interrupt at the next command");
	CHECK(!lfi_interrupted(I), "interrupt consumed by top-level eval");
	T("set after 1", "1", "runs again after interrupt");
	lfi_interrupt(I);
	CHECK(lfi_interrupted(I), "interrupt pending");
	lfi_clear_interrupt(I);
	T("set after 2", "2", "cleared interrupt");
}

static lfi_status evi(lfi_interp *in, const char *s)
{
	return lfi_eval(in, s, strlen(s), "x.bsh", 1);
}

static void test_two_interps(void)
{
	lfi_interp *a = lfi_new(), *b = lfi_new();
	evi(a, "set v A; proc only_a {} {return a}; precision 3");
	evi(b, "set v B");
	CHECK(lfi_getvar(a, "v") && !strcmp(lfi_getvar(a, "v"), "A"), "interp a var");
	CHECK(lfi_getvar(b, "v") && !strcmp(lfi_getvar(b, "v"), "B"), "interp b var");
	CHECK(lfi_lookup(a, "only_a") && !lfi_lookup(b, "only_a"), "procs not shared");
	evi(a, "expr 1/3.0");
	CHECK_STR(lfi_result(a), "0.333", "precision in a");
	evi(b, "expr 1/3.0");
	CHECK_STR(lfi_result(b), "0.3333333333333333", "precision not in b");
	evi(a, "nope");
	CHECK(evi(b, "set ok 1") == LFI_OK, "error in a does not affect b");
	lfi_free(a);
	CHECK(lfi_getvar(b, "v") && !strcmp(lfi_getvar(b, "v"), "B"), "b survives freeing a");
	lfi_free(b);
}

static void test_host_api(void)
{
	CHECK(lfi_setvar(I, "hv", "x y") == 0 && !strcmp(lfi_getvar(I, "hv"), "x y"), "setvar/getvar");
	CHECK(lfi_getvar(I, "nonexistent_var") == NULL, "getvar missing");
	lfi_set_result_double(I, 2.0);
	CHECK_STR(lfi_result(I), "2.0", "result double whole");
	lfi_set_result_double(I, 0.1);
	CHECK_STR(lfi_result(I), "0.1", "result double short");
	lfi_set_result_int(I, -42);
	CHECK_STR(lfi_result(I), "-42", "result int");
	lfi_set_resultf(I, "%s-%d", "a", 5);
	CHECK_STR(lfi_result(I), "a-5", "resultf");
	const lfi_cmddef *d = lfi_lookup(I, "set");
	CHECK(d && !strcmp(d->synopsis, "set NAME ?VALUE?") && d->help && *d->help, "lookup builtin");
}

static int nbuiltins, nohelp;
static void count_cmd(const lfi_cmddef *d, void *ctx)
{
	nbuiltins++;
	if (!d->help || !*d->help || !d->synopsis || strncmp(d->synopsis, d->name, strlen(d->name)))
		nohelp++;
	(void)ctx;
}

static void test_foreach_command(void)
{
	lfi_interp *in = lfi_new();
	lfi_foreach_command(in, count_cmd, NULL);
	CHECK(nbuiltins >= 35, "many built-ins listed");
	CHECK(nohelp == 0, "every built-in has synopsis and help");
	lfi_free(in);
}

int main(void)
{
	I = lfi_new();
	test_vars();
	test_procs();
	test_control();
	test_reports();
	test_source();
	test_limits();
	test_interrupt();
	test_two_interps();
	test_host_api();
	test_foreach_command();
	lfi_free(I);
	free(last);
	return tlib_done();
}
