/* lfi_ctrl.c: control structures: if, while, for, foreach, break,
 * continue. Bodies are evaluated with lfi_eval_arg so that errors inside
 * them point at their place in the source. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <stdlib.h>
#include <string.h>

static lfi_status lfi_check_interrupt(lfi_interp *in)
{
	if (!in->interrupt)
		return LFI_OK;
	lfi_error(in, "interrupted");
	return LFI_ERROR;
}

static lfi_status lfi_cmd_if(lfi_interp *in, int argc, char **argv, void *client)
{
	int i = 1;
	for (;;) {
		int ci = i++, b;
		if (i < argc && !strcmp(argv[i], "then"))
			i++;
		if (i >= argc)
			return lfi_wrong_args(in, argv);
		int bi = i++;
		if (lfi_expr_bool(in, argv[ci], ci, &b))
			return LFI_ERROR;
		if (b)
			return lfi_eval_arg(in, bi, argv[bi]);
		if (i >= argc)
			return LFI_OK;
		if (!strcmp(argv[i], "elseif")) {
			if (++i >= argc)
				return lfi_wrong_args(in, argv);
			continue;
		}
		if (!strcmp(argv[i], "else"))
			i++;
		if (i != argc - 1)
			return lfi_wrong_args(in, argv);
		return lfi_eval_arg(in, i, argv[i]);
	}
}

/* Runs a loop body; *stop is set for break. Errors and return pass. */
static lfi_status lfi_loop_body(lfi_interp *in, int argi, const char *body, int *stop)
{
	lfi_status st = lfi_eval_arg(in, argi, body);
	*stop = st == LFI_BREAK;
	if (st == LFI_BREAK || st == LFI_CONTINUE)
		return LFI_OK;
	if (st == LFI_OK)
		return lfi_check_interrupt(in);
	return st;
}

static lfi_status lfi_cmd_while(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 3)
		return lfi_wrong_args(in, argv);
	for (;;) {
		int b, stop;
		if (lfi_check_interrupt(in) || lfi_expr_bool(in, argv[1], 1, &b))
			return LFI_ERROR;
		if (!b)
			break;
		lfi_status st = lfi_loop_body(in, 2, argv[2], &stop);
		if (st != LFI_OK)
			return st;
		if (stop)
			break;
	}
	lfi_set_result(in, "");
	return LFI_OK;
}

static lfi_status lfi_cmd_for(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 5)
		return lfi_wrong_args(in, argv);
	lfi_status st = lfi_eval_arg(in, 1, argv[1]);
	if (st != LFI_OK)
		return st;
	for (;;) {
		int b, stop;
		if (lfi_check_interrupt(in) || lfi_expr_bool(in, argv[2], 2, &b))
			return LFI_ERROR;
		if (!b)
			break;
		if ((st = lfi_loop_body(in, 4, argv[4], &stop)) != LFI_OK)
			return st;
		if (stop)
			break;
		if ((st = lfi_eval_arg(in, 3, argv[3])) != LFI_OK)
			return st;
	}
	lfi_set_result(in, "");
	return LFI_OK;
}

/* One VARS LIST pair of foreach. */
typedef struct lfi_fe {
	char **vars, **vals;
	int nvars, nvals;
} lfi_fe;

static void lfi_fe_free(lfi_fe *g, int n)
{
	for (int i = 0; i < n; i++) {
		lfi_list_free(g[i].vars, g[i].nvars);
		lfi_list_free(g[i].vals, g[i].nvals);
	}
	free(g);
}

/* Splits the VARS LIST pairs; returns the number of iterations or -1. */
static long lfi_fe_setup(lfi_interp *in, int argc, char **argv, lfi_fe *g)
{
	long iters = 0;
	for (int k = 0; k < (argc - 2) / 2; k++) {
		g[k].nvars = lfi_list_split(in, argv[1 + 2 * k], &g[k].vars);
		if (g[k].nvars < 0)
			return -1;
		if (g[k].nvars == 0) {
			lfi_error_at_arg(in, 1 + 2 * k, "foreach needs at least one variable");
			return -1;
		}
		g[k].nvals = lfi_list_split(in, argv[2 + 2 * k], &g[k].vals);
		if (g[k].nvals < 0)
			return -1;
		long it = (g[k].nvals + g[k].nvars - 1) / g[k].nvars;
		if (it > iters)
			iters = it;
	}
	return iters;
}

/* Sets the loop variables for iteration it. */
static lfi_status lfi_fe_assign(lfi_interp *in, lfi_fe *g, int ng, long it)
{
	for (int k = 0; k < ng; k++)
		for (int v = 0; v < g[k].nvars; v++) {
			long idx = it * g[k].nvars + v;
			const char *s = idx < g[k].nvals ? g[k].vals[idx] : "";
			if (lfi_var_set(in, g[k].vars[v], s, strlen(s)))
				return LFI_ERROR;
		}
	return LFI_OK;
}

static lfi_status lfi_cmd_foreach(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc < 4 || argc % 2)
		return lfi_wrong_args(in, argv);
	int ng = (argc - 2) / 2;
	lfi_fe *g = calloc((size_t)ng, sizeof *g);
	if (!g) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	long iters = lfi_fe_setup(in, argc, argv, g);
	lfi_status st = iters < 0 ? LFI_ERROR : LFI_OK;
	for (long it = 0; st == LFI_OK && it < iters; it++) {
		int stop;
		if ((st = lfi_fe_assign(in, g, ng, it)) != LFI_OK)
			break;
		if ((st = lfi_loop_body(in, argc - 1, argv[argc - 1], &stop)) != LFI_OK || stop)
			break;
	}
	lfi_fe_free(g, ng);
	if (st == LFI_OK)
		lfi_set_result(in, "");
	return st;
}

static lfi_status lfi_cmd_break(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 1)
		return lfi_wrong_args(in, argv);
	return LFI_BREAK;
}

static lfi_status lfi_cmd_continue(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 1)
		return lfi_wrong_args(in, argv);
	return LFI_CONTINUE;
}

static const lfi_builtin lfi_ctrl_cmds[] = {
	{"if", lfi_cmd_if, "if COND ?then? BODY ?elseif COND ?then? BODY ...? ?else? ?BODY?",
	 "Evaluates the expression COND (see expr); if it is true (a non-zero number, or yes, on, true) "
	 "runs BODY. Otherwise tries each elseif condition in turn, and runs the else BODY if none "
	 "was true. The result is that of the body that ran, or empty."},
	{"while", lfi_cmd_while, "while COND BODY",
	 "Runs BODY as long as the expression COND is true. break leaves the loop, continue starts "
	 "the next round. The result is empty."},
	{"for", lfi_cmd_for, "for INIT COND NEXT BODY",
	 "Runs the script INIT, then, as long as the expression COND is true, runs BODY and then the "
	 "script NEXT. Example: for {set i 0} {$i < 10} {incr i} {puts $i}"},
	{"foreach", lfi_cmd_foreach, "foreach VARS LIST ?VARS LIST ...? BODY",
	 "Runs BODY once for each element of LIST, with the variable VARS set to it. If VARS is a list "
	 "of several names, each round takes that many elements (missing ones are empty). With several "
	 "VARS LIST pairs, the lists are walked in parallel."},
	{"break", lfi_cmd_break, "break", "Leaves the innermost while, for or foreach loop."},
	{"continue", lfi_cmd_continue, "continue",
	 "Ends the current round of the innermost while, for or foreach loop and starts the next."},
	{NULL, NULL, NULL, NULL}};

int lfi_register_ctrl(lfi_interp *in)
{
	return lfi_register_table(in, lfi_ctrl_cmds);
}
