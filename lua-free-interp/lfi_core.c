/* lfi_core.c: the basic commands: variables (set, unset, incr, append),
 * evaluation (eval, source, catch, error), introspection (info), output
 * (puts, echo) and number precision. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <stdlib.h>
#include <string.h>

static lfi_status lfi_cmd_set(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc == 3) {
		if (lfi_var_set(in, argv[1], argv[2], strlen(argv[2])))
			return LFI_ERROR;
		lfi_set_result(in, argv[2]);
		return LFI_OK;
	}
	if (argc != 2)
		return lfi_wrong_args(in, argv);
	const char *v = lfi_getvar(in, argv[1]);
	if (!v) {
		lfi_error_at_arg(in, 1, "can't read '%.100s': no such variable", argv[1]);
		return LFI_ERROR;
	}
	lfi_set_result(in, v);
	return LFI_OK;
}

static lfi_status lfi_cmd_unset(lfi_interp *in, int argc, char **argv, void *client)
{
	int i = 1, quiet = 0;
	if (i < argc && !strcmp(argv[i], "-nocomplain")) {
		quiet = 1;
		i++;
	}
	for (; i < argc; i++)
		if (lfi_var_unset(in, argv[i]) && !quiet) {
			lfi_error_at_arg(in, i, "can't unset '%.100s': no such variable", argv[i]);
			return LFI_ERROR;
		}
	return LFI_OK;
}

/* incr: integer overflow is an error. */
static lfi_status lfi_cmd_incr(lfi_interp *in, int argc, char **argv, void *client)
{
	long long v = 0, by = 1, r;
	if (argc < 2 || argc > 3)
		return lfi_wrong_args(in, argv);
	if (argc == 3 && lfi_get_int(in, argv[2], &by, 2))
		return LFI_ERROR;
	const char *cur = lfi_getvar(in, argv[1]);
	if (cur && lfi_get_int(in, cur, &v, 1))
		return LFI_ERROR;
	if (__builtin_add_overflow(v, by, &r)) {
		lfi_error(in, "integer overflow");
		return LFI_ERROR;
	}
	lfi_set_result_int(in, r);
	return lfi_var_set(in, argv[1], lfi_result(in), in->result.len) ? LFI_ERROR : LFI_OK;
}

static lfi_status lfi_cmd_append(lfi_interp *in, int argc, char **argv, void *client)
{
	return lfi_var_extend(in, argc, argv, 0);
}

/* The arguments from first on joined with spaces (concat without list trimming). */
static char *lfi_join_args(lfi_interp *in, int argc, char **argv, int first)
{
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (int i = first; i < argc; i++) {
		if (i > first)
			lfi_buf_addc(&b, ' ');
		lfi_buf_adds(&b, argv[i]);
	}
	if (b.err) {
		lfi_buf_fail(in, &b);
		lfi_buf_free(&b);
		return NULL;
	}
	return lfi_buf_take(&b);
}

static lfi_status lfi_cmd_eval(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc < 2)
		return lfi_wrong_args(in, argv);
	if (argc == 2)
		return lfi_eval_site(in, argv[1], strlen(argv[1]), lfi_arg_site(in, 1), LFI_LV_CALL);
	char *s = lfi_join_args(in, argc, argv, 1);
	if (!s)
		return LFI_ERROR;
	lfi_site none = {NULL, 0};
	lfi_status st = lfi_eval_site(in, s, strlen(s), none, LFI_LV_CALL);
	free(s);
	return st;
}

static lfi_status lfi_cmd_subst(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 2)
		return lfi_wrong_args(in, argv);
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	lfi_status st = lfi_subst_site(in, argv[1], 0, strlen(argv[1]), lfi_arg_site(in, 1), &b);
	if (st == LFI_OK) {
		lfi_buf_free(&in->result);
		in->result = b;
	} else
		lfi_buf_free(&b);
	return st;
}

static lfi_status lfi_cmd_source(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 2)
		return lfi_wrong_args(in, argv);
	lfi_status st = lfi_source(in, argv[1]);
	if (st == LFI_ERROR && !in->err_located)
		in->err_at = LFI_AT_ARG, in->err_argi = 1;
	return st;
}

static lfi_status lfi_cmd_catch(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc < 2 || argc > 3)
		return lfi_wrong_args(in, argv);
	lfi_status st = lfi_eval_arg(in, 1, argv[1]);
	char *val = lfi_strdup(st == LFI_ERROR ? lfi_error_message(in) : lfi_result(in));
	if (st == LFI_ERROR)
		lfi_error_reset(in);
	int r = 0;
	if (val && argc == 3)
		r = lfi_var_set(in, argv[2], val, strlen(val));
	free(val);
	if (!val) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	if (r)
		return LFI_ERROR;
	lfi_set_result_int(in, st);
	return LFI_OK;
}

static lfi_status lfi_cmd_error(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 2)
		return lfi_wrong_args(in, argv);
	lfi_error(in, "%s", argv[1]);
	return LFI_ERROR;
}

/* ---- info ---- */
/* Lists command names matching pat (procs only if procs). */
static lfi_status lfi_info_cmds(lfi_interp *in, const char *pat, int procs)
{
	size_t n;
	lfi_entry **v = lfi_map_sorted(&in->cmds, &n);
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (size_t i = 0; i < n; i++) {
		lfi_cmd *c = v[i]->val;
		if ((!procs || c->def.fn == lfi_proc_call) && (!pat || lfi_match(pat, v[i]->key, 0)))
			lfi_list_append(&b, v[i]->key, strlen(v[i]->key));
	}
	free(v);
	lfi_buf_free(&in->result);
	in->result = b;
	return LFI_OK;
}

static lfi_status lfi_info_vars(lfi_interp *in, lfi_frame *f, const char *pat)
{
	size_t n;
	lfi_entry **v = lfi_map_sorted(&f->vars, &n);
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (size_t i = 0; i < n; i++)
		if (!pat || lfi_match(pat, v[i]->key, 0))
			lfi_list_append(&b, v[i]->key, strlen(v[i]->key));
	free(v);
	lfi_buf_free(&in->result);
	in->result = b;
	return LFI_OK;
}

static lfi_status lfi_cmd_info(lfi_interp *in, int argc, char **argv, void *client)
{
	const char *sub = argc > 1 ? argv[1] : "";
	const char *pat = argc > 2 ? argv[2] : NULL;
	if (!strcmp(sub, "exists") && argc == 3) {
		lfi_set_result_int(in, lfi_getvar(in, argv[2]) != NULL);
		return LFI_OK;
	}
	if ((!strcmp(sub, "commands") || !strcmp(sub, "procs")) && argc <= 3)
		return lfi_info_cmds(in, pat, sub[0] == 'p');
	if ((!strcmp(sub, "vars") || !strcmp(sub, "globals")) && argc <= 3)
		return lfi_info_vars(in, sub[0] == 'g' ? &in->global : in->frame, pat);
	if ((!strcmp(sub, "body") || !strcmp(sub, "args")) && argc == 3) {
		const char *s = lfi_proc_info(in, argv[2], sub[0] == 'b');
		if (!s) {
			lfi_error_at_arg(in, 2, "'%.100s' is not a procedure", argv[2]);
			return LFI_ERROR;
		}
		lfi_set_result(in, s);
		return LFI_OK;
	}
	if (!strcmp(sub, "level") && argc == 2) {
		lfi_set_result_int(in, in->frame->level);
		return LFI_OK;
	}
	if (!strcmp(sub, "complete") && argc == 3) {
		lfi_set_result_int(in, lfi_complete(argv[2], strlen(argv[2])));
		return LFI_OK;
	}
	static const char *const opts[] = {"args", "body", "commands", "complete", "exists",
					   "globals", "level", "procs", "vars", NULL};
	for (int k = 0; opts[k]; k++)
		if (!strcmp(sub, opts[k]))
			return lfi_wrong_args(in, argv);
	lfi_error_at_arg(in, 1, "unknown info option '%.100s'; valid options: args, body, commands, "
				"complete, exists, globals, level, procs, vars", sub);
	return LFI_ERROR;
}

/* ---- output ---- */
static lfi_status lfi_cmd_puts(lfi_interp *in, int argc, char **argv, void *client)
{
	int i = 1, nl = 1, err = 0;
	if (i < argc - 1 && !strcmp(argv[i], "-nonewline")) {
		nl = 0;
		i++;
	}
	if (i < argc - 1) {
		if (!strcmp(argv[i], "stderr"))
			err = 1;
		else if (strcmp(argv[i], "stdout")) {
			lfi_error_at_arg(in, i, "bad channel '%.100s': use stdout or stderr", argv[i]);
			return LFI_ERROR;
		}
		i++;
	}
	if (i != argc - 1)
		return lfi_wrong_args(in, argv);
	if (!nl) {
		lfi_write(in, err, argv[i], strlen(argv[i]));
		return LFI_OK;
	}
	/* one write per line, so a host sees whole lines */
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_adds(&b, argv[i]);
	lfi_buf_addc(&b, '\n');
	if (b.err) {
		lfi_buf_fail(in, &b);
		lfi_buf_free(&b);
		return LFI_ERROR;
	}
	lfi_write(in, err, b.s, b.len);
	lfi_buf_free(&b);
	return LFI_OK;
}

static lfi_status lfi_cmd_echo(lfi_interp *in, int argc, char **argv, void *client)
{
	lfi_buf b;
	lfi_buf_init(&b);
	for (int i = 1; i < argc; i++) {
		lfi_buf_adds(&b, argv[i]);
		lfi_buf_addc(&b, i < argc - 1 ? ' ' : '\n');
	}
	if (argc == 1)
		lfi_buf_addc(&b, '\n');
	if (b.err) {
		lfi_buf_fail(in, &b);
		lfi_buf_free(&b);
		return LFI_ERROR;
	}
	lfi_write(in, 0, b.s, b.len); /* one write: the whole line */
	lfi_buf_free(&b);
	return LFI_OK;
}

static lfi_status lfi_cmd_precision(lfi_interp *in, int argc, char **argv, void *client)
{
	long long n;
	if (argc > 2)
		return lfi_wrong_args(in, argv);
	if (argc == 2) {
		if (lfi_get_int(in, argv[1], &n, 1))
			return LFI_ERROR;
		if (n < 0 || n > 17) {
			lfi_error_at_arg(in, 1, "precision must be 0 (shortest exact form) or 1..17, got %lld", n);
			return LFI_ERROR;
		}
		in->precision = (int)n;
	}
	lfi_set_result_int(in, in->precision);
	return LFI_OK;
}

static const lfi_builtin lfi_core_cmds[] = {
	{"set", lfi_cmd_set, "set NAME ?VALUE?",
	 "Sets variable NAME to VALUE, or with no VALUE returns its value. The result is the value."},
	{"unset", lfi_cmd_unset, "unset ?-nocomplain? NAME ?NAME ...?",
	 "Removes variables. Removing a variable that does not exist is an error unless -nocomplain "
	 "is given."},
	{"incr", lfi_cmd_incr, "incr NAME ?AMOUNT?",
	 "Adds the integer AMOUNT (default 1) to the integer variable NAME, which is created as 0 if "
	 "needed, and returns the new value. Integer overflow is an error."},
	{"append", lfi_cmd_append, "append NAME ?VALUE ...?",
	 "Appends the values to variable NAME (created if needed) and returns the new value."},
	{"eval", lfi_cmd_eval, "eval ARG ?ARG ...?",
	 "Joins the arguments with spaces and evaluates the result as a script."},
	{"subst", lfi_cmd_subst, "subst STRING",
	 "Returns STRING with $variables, [commands] and backslash escapes substituted, as inside "
	 "double quotes."},
	{"source", lfi_cmd_source, "source FILE",
	 "Reads FILE and evaluates it as a script. return ends the file early. The result is that of "
	 "the last command."},
	{"catch", lfi_cmd_catch, "catch SCRIPT ?VARNAME?",
	 "Evaluates SCRIPT and returns its completion code: 0 ok, 1 error, 2 return, 3 break, "
	 "4 continue. VARNAME receives the result, or the error message."},
	{"error", lfi_cmd_error, "error MESSAGE", "Raises an error with MESSAGE."},
	{"info", lfi_cmd_info, "info OPTION ?ARG?",
	 "Reports on the interpreter. info exists NAME: 1 if variable NAME is set. info commands "
	 "?PATTERN?, info procs ?PATTERN?: the names of commands and of procedures. info vars "
	 "?PATTERN?, info globals ?PATTERN?: local and global variable names. info body PROC, info "
	 "args PROC: a procedure's definition. info level: the depth of procedure calls. info complete "
	 "TEXT: 1 if TEXT is a complete script."},
	{"puts", lfi_cmd_puts, "puts ?-nonewline? ?stdout|stderr? STRING",
	 "Writes STRING and a newline (unless -nonewline) to standard output or standard error."},
	{"echo", lfi_cmd_echo, "echo ?WORD ...?",
	 "Writes the words, separated by spaces, and a newline to standard output."},
	{"precision", lfi_cmd_precision, "precision ?DIGITS?",
	 "Sets the number of significant digits used to print floating-point results of expr and of "
	 "the numeric commands, or with no argument returns it. 0, the default, prints the shortest "
	 "form that reads back exactly (at most 17 digits). A floating-point value that is a whole "
	 "number prints with \".0\" (2.0), so it stays visibly a double."},
	{NULL, NULL, NULL, NULL}};

int lfi_register_core(lfi_interp *in)
{
	return lfi_register_table(in, lfi_core_cmds);
}
