/* test_sh_parts.c: the pieces of the shell one by one: help text
 * paragraphs and filling, mdoc escaping, the history file format and its
 * atomic save, completion candidates, "did you mean", option parsing and
 * the registration table. */
#define _GNU_SOURCE
#include "tlib.h"

#include "lfi.h"
#include "sh_buf.h"
#include "sh_commands.h"
#include "sh_complete.h"
#include "sh_help.h"
#include "sh_history.h"
#include "sh_mdoc.h"
#include "sh_opts.h"
#include "sh_text.h"

#include <editline/readline.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void test_paragraphs(void)
{
	const char *text = "One two\nthree.\n\n\n  literal  line\n  second\n\nlast";
	const char *pos = text;
	sh_para p;
	CHECK(sh_text_next(&pos, &p) && !p.literal && p.len == 14, "text-para-1");
	CHECK(sh_text_next(&pos, &p) && p.literal && strncmp(p.text, "  literal", 9) == 0,
	      "text-para-literal");
	CHECK(sh_text_next(&pos, &p) && !p.literal && p.len == 4, "text-para-last");
	CHECK(!sh_text_next(&pos, &p), "text-para-end");
	pos = NULL;
	CHECK(!sh_text_next(&pos, &p), "text-para-null");

	sh_buf b = { 0 };
	CHECK(sh_text_fill(&b, "aaa bbb  ccc\nddd", 16, 7) == 0, "text-fill-ok");
	CHECK_STR(b.data, "aaa bbb\nccc ddd\n", "text-fill-width");
	sh_buf_free(&b);
	CHECK(sh_text_fill_hanging(&b, "cmd a b c d", 11, 6, 2) == 0, "text-hanging-ok");
	CHECK_STR(b.data, "cmd a\n  b c\n  d\n", "text-hanging");
	sh_buf_free(&b);
	CHECK(sh_text_fill(&b, "averyveryverylongword x", 23, 5) == 0 &&
	      strcmp(b.data, "averyveryverylongword\nx\n") == 0, "text-fill-long-word");
	sh_buf_free(&b);
}

/* sh_text_fill_at: a start column, a hanging indent, and mdoc's rule that
 * a sentence starts a new line (the lines worked out by hand). */
static void test_fill_at(void)
{
	sh_buf b = { 0 };
	sh_fill f = { 10, 4, 4, 0 };
	CHECK(sh_text_fill_at(&b, "aa bb cc dd", 11, &f) == 0, "fill-at-ok");
	CHECK_STR(b.data, "aa bb\n    cc dd\n", "fill-at-column");
	sh_buf_free(&b);
	sh_fill s = { 72, 0, 0, 1 };
	const char *t = "One (two). Three, e.g. Four; five? six.";
	CHECK(sh_text_fill_at(&b, t, strlen(t), &s) == 0, "fill-sentences-ok");
	CHECK_STR(b.data, "One (two).\nThree, e.g.\nFour; five? six.\n", "fill-sentences");
	sh_buf_free(&b);
}

/* The Keys: list of help: placeholders from the synopsis, else from the
 * type; docs in one column after the widest entry of at most 24 bytes; a doc that
 * does not fit continues under itself, a wider entry has it below. */
static void test_help_keys(void)
{
	static const lfi_keyspec keys[] = {
		{ "length", LFI_KEY_DOUBLE, 0, NULL, "length, m" },
		{ "elements", LFI_KEY_INT, 1, NULL, "number of elements" },
		{ "kind", LFI_KEY_ENUM, 0, "beam|rod", "the kind of every element of the mesh" },
		{ "bounds", LFI_KEY_STRING, 0, NULL, "pairs" },
		{ NULL, 0, 0, NULL, NULL }
	};
	lfi_cmddef d = { "mesh", NULL, NULL, NULL, "mesh ?length=L? ?bounds={NAME {LO HI} ...}?", NULL, keys };
	sh_buf b = { 0 };
	CHECK(sh_help_keys(&d, &b, 40) == 0, "help-keys-ok");
	CHECK_STR(b.data,
		  "Keys:\n"
		  "  length=L       length, m\n"
		  "  elements=N     number of elements\n"
		  "                 (required)\n"
		  "  kind=beam|rod  the kind of every\n"
		  "                 element of the mesh\n"
		  "  bounds={NAME {LO HI} ...}\n"
		  "                 pairs\n", "help-keys");
	sh_buf_free(&b);
	d.keys = NULL;
	CHECK(sh_help_keys(&d, &b, 40) == 0 && b.len == 0, "help-keys-none");
}

static void test_mdoc_escape(void)
{
	sh_buf b = { 0 };
	CHECK(sh_mdoc_escape(&b, ".Sh x", 5) == 0, "mdoc-escape-ok");
	CHECK(sh_mdoc_escape(&b, "'quote", 6) == 0, "mdoc-escape-ok-2");
	CHECK(sh_mdoc_escape(&b, "a\\nb", 4) == 0, "mdoc-escape-ok-3");
	CHECK_STR(b.data, "\\&.Sh x\n\\&'quote\na\\enb\n", "mdoc-escape");
	sh_buf_free(&b);

	lfi_cmddef def = { .name = "demo", .synopsis = "demo ?X?",
			   .help = "First. Second sentence.\n\n  .literal \\ line" };
	CHECK(sh_mdoc_command(&def, &b) == 0, "mdoc-command-ok");
	CHECK_STR(b.data, ".Ss \\&demo\n.Bd -literal -offset indent\ndemo ?X?\n.Ed\n"
		  "First.\nSecond sentence.\n.Bd -literal -offset indent\n\\&.literal \\e line\n.Ed\n",
		  "mdoc-command");
	sh_buf_free(&b);
	CHECK(sh_help_command(&def, &b) == 0, "help-command-ok");
	CHECK_STR(b.data, "demo ?X?\n\nFirst. Second sentence.\n\n  .literal \\ line\n",
		  "help-command-same-text");
	sh_buf_free(&b);
}

static void test_history_code(void)
{
	const char *entry = "proc f {} {\n  puts a\\tb\n}";
	char *line = sh_history_encode(entry);
	CHECK(line && strcmp(line, "proc f {} {\\n  puts a\\\\tb\\n}") == 0, "history-encode");
	char *back = line ? sh_history_decode(line) : NULL;
	CHECK(back && strcmp(back, entry) == 0, "history-roundtrip");
	free(line);
	free(back);
	back = sh_history_decode("a\\qb\\");
	CHECK(back && strcmp(back, "a\\qb\\") == 0, "history-decode-lone-backslash");
	free(back);
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	char *s = calloc(1, 65536);
	size_t n = s ? fread(s, 1, 65535, f) : 0;
	if (s)
		s[n] = '\0';
	if (fclose(f) != 0) {
		free(s);
		return NULL;
	}
	return s;
}

static void test_history_file(void)
{
	char dir[] = "/tmp/bladesh-hist-XXXXXX";
	if (!CHECK(mkdtemp(dir) != NULL, "history-tempdir"))
		return;
	char path[64];
	snprintf(path, sizeof path, "%s/h", dir);
	if (!CHECK(setenv("BLADESH_HISTORY", path, 1) == 0, "history-setenv"))
		return;
	sh_history h1, h2;
	sh_history_open(&h1);
	CHECK(h1.path && strcmp(h1.path, path) == 0 && !h1.warned, "history-path-from-env");
	sh_history_add(&h1, "set a 1");
	sh_history_add(&h1, "set a 1");       /* repeated: once */
	sh_history_add(&h1, "   ");           /* blank: never */
	sh_history_add(&h1, "puts {x\ny}");
	/* a second session saves in between: both are kept, in order */
	sh_history_open(&h2);
	sh_history_add(&h2, "version");
	CHECK(sh_history_save(&h2) == 0, "history-save-other-session");
	CHECK(sh_history_save(&h1) == 0, "history-save");
	char *text = slurp(path);
	CHECK(text && strcmp(text, "version\nset a 1\nputs {x\\ny}\n") == 0, "history-merged");
	free(text);
	/* no temporary file is left beside the history */
	CHECK(unlink(path) == 0 && rmdir(dir) == 0, "history-no-leftovers");
	sh_history_close(&h1);
	sh_history_close(&h2);

	sh_history bad;
	if (!CHECK(setenv("BLADESH_HISTORY", "/nonexistent-dir/h", 1) == 0, "history-setenv-bad"))
		return;
	sh_history_open(&bad);
	sh_history_add(&bad, "x");
	CHECK(sh_history_save(&bad) == -1 && bad.warned, "history-unwritable-warns");
	sh_history_close(&bad);
}

static int has(char **v, const char *s)
{
	for (int i = 0; v && v[i]; i++)
		if (strcmp(v[i], s) == 0)
			return 1;
	return 0;
}

static int count(char **v)
{
	int n = 0;
	while (v && v[n])
		n++;
	return n;
}

static void test_completion(lfi_interp *in)
{
	sh_complete_kind kind;
	char **v = sh_complete_candidates(in, "vers", "vers", &kind);
	CHECK(v && count(v) == 1 && has(v, "version") && kind == SH_COMPLETE_COMMAND,
	      "complete-command");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "set x 1; wr", "wr", &kind);
	CHECK(has(v, "write") && kind == SH_COMPLETE_COMMAND, "complete-after-semicolon");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "puts [hel", "hel", &kind);
	CHECK(has(v, "help"), "complete-in-brackets");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "write fi", "fi", &kind);
	CHECK(v && count(v) == 1 && has(v, "file=") && kind == SH_COMPLETE_ARG, "complete-key");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "write file=x ", "", &kind);
	CHECK(count(v) == 2 && has(v, "append=") && has(v, "newline="), "complete-key-not-twice");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "write file=", "", &kind);
	CHECK(v && count(v) == 0, "complete-no-key-in-value");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "  help x for", "for", &kind);
	CHECK(has(v, "format="), "complete-help-key");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "proc f {} {\nvers", "vers", &kind);
	CHECK(has(v, "version"), "complete-after-pending-lines");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "x", "longer-than-before", &kind);
	CHECK(v != NULL, "complete-word-longer-than-text");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "run m", "m", &kind);
	CHECK(v && count(v) == 2 && has(v, "method=") && has(v, "max_steps="), "complete-domain-key");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "extension contact-stiffness k", "k", &kind);
	CHECK(v && count(v) == 1 && has(v, "kt="), "complete-catalogue-key");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "extend detuning-mass b", "b", &kind);
	CHECK(v && count(v) == 2 && has(v, "blade=") && has(v, "base="), "complete-extend-key");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "nosuchcmd ", "", &kind);
	CHECK(v && count(v) == 0 && kind == SH_COMPLETE_ARG, "complete-unknown-command");
	sh_complete_free(v);
	/* values: an enum's choices, booleans, subcommands, help's commands,
	   signal names of the model inside a list */
	v = sh_complete_candidates(in, "friction law=pa", "pa", &kind);
	CHECK(v && count(v) == 1 && has(v, "paper") && kind == SH_COMPLETE_VALUE, "complete-enum-value");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "run events=", "", &kind);
	CHECK(v && count(v) == 2 && has(v, "yes") && has(v, "no"), "complete-bool-value");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "excite ", "", &kind);
	CHECK(has(v, "harmonic") && has(v, "pulses") && has(v, "table") && has(v, "base"), "complete-subcommand");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "stat p", "p", &kind);
	CHECK(v && count(v) == 2 && has(v, "peak") && has(v, "ptp"), "complete-statistic");
	sh_complete_free(v);
	v = sh_complete_candidates(in, "help fri", "fri", &kind);
	CHECK(v && count(v) == 2 && has(v, "friction") && has(v, "friction-element"), "complete-help-command");
	sh_complete_free(v);
	lfi_eval(in, "reference", 9, "test", 1);
	v = sh_complete_candidates(in, "run record={v2 sl", "sl", &kind);
	CHECK(v && count(v) == 2 && has(v, "slipA1") && has(v, "slipB1") && kind == SH_COMPLETE_VALUE,
	      "complete-signal-in-list");
	sh_complete_free(v);
}

static void test_suggest(lfi_interp *in)
{
	sh_buf b = { 0 };
	CHECK(sh_suggest(in, "hlep", &b) == 0 && b.data && strstr(b.data, "'help'"), "suggest-close");
	sh_buf_free(&b);
	CHECK(sh_suggest(in, "zzzzqqqq", &b) == 0 && b.len == 0, "suggest-nothing-far");
	sh_buf_free(&b);
}

static void test_table(lfi_interp *in)
{
	int all = 1;
	for (const lfi_cmddef *c = sh_command_table; c->name; c++) {
		const lfi_cmddef *d = lfi_lookup(in, c->name);
		if (!d || !d->synopsis || strncmp(d->synopsis, c->name, strlen(c->name)) != 0)
			all = 0;
	}
	CHECK(all, "table-registered-with-synopsis");
	const lfi_cmddef *w = lfi_lookup(in, "write");
	CHECK(w && w->keys && strcmp(w->keys[0].name, "file") == 0 && w->keys[0].required &&
	      strcmp(w->keys[1].name, "append") == 0 && w->keys[1].type == LFI_KEY_BOOL, "table-keys-kept");
	CHECK_STR(sh_synopsis_args(w), "file=PATH ?append=BOOL? ?newline=BOOL? ?--? ?TEXT ...?",
		  "synopsis-args");
}

static void test_listing(lfi_interp *in)
{
	sh_buf b = { 0 };
	CHECK(sh_help_list(in, &b) == 0 && b.data, "list-ok");
	/* groups: a title line "... (help TOPIC):", then names indented by
	   SH_LIST_INDENT, sorted within the group, continuations deeper */
	int longest = 0, names = 0, cont_ok = 1, sorted = 1, groups = 0;
	const char *prev = NULL;
	for (char *line = b.data; line && *line;) {
		char *nl = strchr(line, '\n');
		int n = nl ? (int)(nl - line) : (int)strlen(line);
		if (n > longest)
			longest = n;
		if (n == 0) {
			line = nl ? nl + 1 : NULL;
			continue;
		}
		if (*line != ' ') {
			groups += n > 2 && strncmp(line + n - 2, "):", 2) == 0 && strstr(line, "(help ") != NULL;
			prev = NULL;
		} else if (line[SH_LIST_INDENT] != ' ') {
			line += SH_LIST_INDENT;
			n -= SH_LIST_INDENT;
			names++;
			size_t a = prev ? strcspn(prev, " \n") : 0, c = strcspn(line, " \n");
			int cmp = prev ? strncmp(prev, line, a < c ? a : c) : -1;
			if (cmp > 0 || (cmp == 0 && a >= c))
				sorted = 0;
			prev = line;
		} else if (strncmp(line, "        ", 8) != 0) {
			cont_ok = 0;
		}
		line = nl ? nl + 1 : NULL;
	}
	CHECK(sorted, "list-sorted");
	tlib_check(longest <= SH_HELP_WIDTH, "list-wrapped", "longest line %d", longest);
	CHECK(cont_ok, "list-continuations-indented");
	CHECK(names >= 5 && strstr(b.data, "\n  write ") && strstr(b.data, "\n  help "),
	      "list-has-names");
	CHECK(groups >= 2, "list-grouped-by-topic");
	sh_buf_free(&b);
}

static int parse(int argc, const char *const *words, sh_opts *o)
{
	return sh_opts_parse(argc, (char **)words, o);
}

static void test_options(void)
{
	sh_opts o;
	const char *a1[] = { "bladesh", NULL };
	CHECK(parse(1, a1, &o) == 0 && o.mode == SH_MODE_AUTO && o.nargs == 0, "opts-none");
	const char *a2[] = { "bladesh", "x.bsh", "-c", "y", NULL };
	CHECK(parse(4, a2, &o) == 0 && o.mode == SH_MODE_FILE && strcmp(o.source, "x.bsh") == 0 &&
	      o.nargs == 2 && strcmp(o.args[0], "-c") == 0, "opts-file-args");
	const char *a3[] = { "bladesh", "-c", "puts 1", "a", NULL };
	CHECK(parse(4, a3, &o) == 0 && o.mode == SH_MODE_STRING && o.nargs == 1, "opts-c");
	const char *a4[] = { "bladesh", "-", "a", "b", NULL };
	CHECK(parse(4, a4, &o) == 0 && o.mode == SH_MODE_STDIN && o.nargs == 2, "opts-dash");
	const char *a5[] = { "bladesh", "--", "-odd.bsh", NULL };
	CHECK(parse(3, a5, &o) == 0 && o.mode == SH_MODE_FILE && strcmp(o.source, "-odd.bsh") == 0,
	      "opts-double-dash");
	const char *a6[] = { "bladesh", "--dump-mdoc", NULL };
	CHECK(parse(2, a6, &o) == 0 && o.mode == SH_MODE_DUMP_MDOC, "opts-dump-mdoc");
	const char *a7[] = { "bladesh", "--bogus", NULL };
	CHECK(parse(2, a7, &o) == 2, "opts-unknown-is-usage-error");
	const char *a8[] = { "bladesh", "-c", NULL };
	CHECK(parse(2, a8, &o) == 2, "opts-c-without-text");
}

int main(void)
{
	test_paragraphs();
	test_fill_at();
	test_help_keys();
	test_mdoc_escape();
	test_history_code();
	/* the history functions use libedit's list: keep it off the terminal */
	rl_outstream = stderr;
	test_history_file();
	test_options();
	lfi_interp *in = lfi_new();
	if (CHECK(in != NULL, "interp") && CHECK(sh_register_commands(in) == 0, "register")) {
		test_completion(in);
		test_suggest(in);
		test_table(in);
		test_listing(in);
	}
	if (in)
		lfi_free(in);
	return tlib_done();
}
