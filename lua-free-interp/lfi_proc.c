/* lfi_proc.c: procedures (proc, return) and frame commands (global,
 * upvar, uplevel). A procedure runs its body in a new frame; its
 * arguments may have defaults ({x 1}) and a last argument named args
 * collects the rest as a list. */
#include "lfi_int.h"
#include "lfi_list.h"
#include <stdlib.h>
#include <string.h>

typedef struct lfi_proc {
	int refs;
	int nargs;
	char **argn;   /* argument names */
	char **argdef; /* defaults, NULL for a required argument */
	int variadic;  /* the last argument is args */
	char *arglist; /* the argument list as written, for info args */
	char *body;
	lfi_site site;
} lfi_proc;

static void lfi_proc_unref(void *p)
{
	lfi_proc *P = p;
	if (--P->refs > 0)
		return;
	for (int i = 0; i < P->nargs; i++) {
		free(P->argn[i]);
		free(P->argdef[i]);
	}
	free(P->argn);
	free(P->argdef);
	free(P->arglist);
	free(P->body);
	lfi_src_unref(P->site.src);
	free(P);
}


/* Binds the call's words to the argument variables of the new frame. */
static lfi_status lfi_proc_bind(lfi_interp *in, lfi_proc *P, int argc, char **argv)
{
	int fixed = P->nargs - P->variadic;
	for (int i = 0; i < fixed; i++) {
		const char *v = i + 1 < argc ? argv[i + 1] : P->argdef[i];
		if (!v)
			return lfi_wrong_args(in, argv);
		if (lfi_var_set(in, P->argn[i], v, strlen(v)))
			return LFI_ERROR;
	}
	if (!P->variadic) {
		if (argc - 1 > fixed)
			return lfi_wrong_args(in, argv);
		return LFI_OK;
	}
	int k = argc - 1 > fixed ? argc - 1 - fixed : 0;
	char *list = lfi_list_join(k, argv + 1 + fixed);
	if (!list) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	int r = lfi_var_set(in, "args", list, strlen(list));
	free(list);
	return r ? LFI_ERROR : LFI_OK;
}

lfi_status lfi_proc_call(lfi_interp *in, int argc, char **argv, void *client)
{
	lfi_proc *P = client;
	lfi_frame f, *saved = in->frame;
	P->refs++; /* the proc may be redefined while it runs */
	lfi_frame_init(&f, in->frame);
	in->frame = &f;
	lfi_status st = lfi_proc_bind(in, P, argc, argv);
	if (st == LFI_OK)
		st = lfi_eval_site(in, P->body, strlen(P->body), P->site, LFI_LV_PROC);
	in->frame = saved;
	lfi_frame_free(&f);
	lfi_proc_unref(P);
	return st;
}

/* Reads one argument spec: NAME or {NAME DEFAULT}. */
static lfi_status lfi_proc_arg(lfi_interp *in, lfi_proc *P, int i, const char *spec, lfi_buf *syn)
{
	char **e;
	int n = lfi_list_split(in, spec, &e);
	if (n < 0)
		return LFI_ERROR;
	if (n < 1 || n > 2 || !*e[0]) {
		lfi_list_free(e, n);
		lfi_error_at_arg(in, 2, "bad argument spec '%s'", spec);
		return LFI_ERROR;
	}
	P->argn[i] = e[0];
	P->argdef[i] = n == 2 ? e[1] : NULL;
	free(e);
	if (i == P->nargs - 1 && n == 1 && !strcmp(P->argn[i], "args")) {
		P->variadic = 1;
		lfi_buf_adds(syn, " ?arg ...?");
	} else
		lfi_buf_printf(syn, n == 2 ? " ?%s?" : " %s", P->argn[i]);
	return LFI_OK;
}

static lfi_proc *lfi_proc_new(lfi_interp *in, char **argv, lfi_buf *syn)
{
	char **specs;
	int n = lfi_list_split(in, argv[2], &specs);
	if (n < 0)
		return NULL;
	lfi_proc *P = calloc(1, sizeof *P);
	if (P) {
		P->refs = 1;
		P->argn = calloc((size_t)n + 1, sizeof *P->argn);
		P->argdef = calloc((size_t)n + 1, sizeof *P->argdef);
		P->arglist = lfi_strdup(argv[2]);
		P->body = lfi_strdup(argv[3]);
	}
	if (!P || !P->argn || !P->argdef || !P->arglist || !P->body) {
		lfi_error(in, "out of memory");
		lfi_list_free(specs, n);
		if (P)
			lfi_proc_unref(P);
		return NULL;
	}
	P->nargs = n; /* the unset entries are NULL, so unref works at any point */
	for (int i = 0; i < n; i++) {
		if (lfi_proc_arg(in, P, i, specs[i], syn)) {
			lfi_proc_unref(P);
			lfi_list_free(specs, n);
			return NULL;
		}
	}
	lfi_list_free(specs, n);
	P->site = lfi_arg_site(in, 3);
	lfi_src_ref(P->site.src);
	return P;
}

static lfi_status lfi_cmd_proc(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc != 4)
		return lfi_wrong_args(in, argv);
	lfi_buf syn;
	lfi_buf_init(&syn);
	lfi_buf_adds(&syn, argv[1]);
	lfi_proc *P = lfi_proc_new(in, argv, &syn);
	if (!P) {
		lfi_buf_free(&syn);
		return LFI_ERROR;
	}
	lfi_cmddef d = {argv[1], lfi_proc_call, P, lfi_proc_unref, lfi_buf_str(&syn), NULL, NULL};
	int r = lfi_register(in, &d);
	lfi_buf_free(&syn);
	if (r) {
		lfi_proc_unref(P);
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	return LFI_OK;
}

/* For info body / info args: the proc behind a command name, or NULL. */
const char *lfi_proc_info(lfi_interp *in, const char *name, int what)
{
	const lfi_cmddef *d = lfi_lookup(in, name);
	if (!d || d->fn != lfi_proc_call)
		return NULL;
	lfi_proc *P = d->client;
	return what ? P->body : P->arglist;
}

static lfi_status lfi_cmd_return(lfi_interp *in, int argc, char **argv, void *client)
{
	if (argc > 2)
		return lfi_wrong_args(in, argv);
	lfi_set_result(in, argc == 2 ? argv[1] : "");
	return LFI_RETURN;
}

/* Frame named by a level word: N levels up, or #N absolute. NULL if not a level. */
static lfi_frame *lfi_frame_at(lfi_interp *in, const char *s)
{
	int abs = s[0] == '#';
	const char *d = s + abs;
	if (!*d || strspn(d, "0123456789") != strlen(d) || strlen(d) > 6)
		return NULL;
	int n = atoi(d);
	int target = abs ? n : in->frame->level - n;
	lfi_frame *f = in->frame;
	while (f && f->level > target)
		f = f->caller;
	return f && f->level == target ? f : NULL;
}

static lfi_status lfi_cmd_global(lfi_interp *in, int argc, char **argv, void *client)
{
	if (in->frame == &in->global)
		return LFI_OK;
	for (int i = 1; i < argc; i++)
		if (lfi_var_link(in, in->frame, argv[i], &in->global, argv[i]))
			return LFI_ERROR;
	return LFI_OK;
}

static lfi_status lfi_cmd_upvar(lfi_interp *in, int argc, char **argv, void *client)
{
	int i = 1;
	lfi_frame *f = argc > 1 ? lfi_frame_at(in, argv[1]) : NULL;
	if (f)
		i = 2;
	else if (argc > 1 && (argv[1][0] == '#' || (argv[1][0] >= '0' && argv[1][0] <= '9'))) {
		lfi_error_at_arg(in, 1, "bad level '%s': expected 0 ... %d levels up, or #0 ... #%d", argv[1],
				 in->frame->level, in->frame->level);
		return LFI_ERROR;
	} else
		f = lfi_frame_at(in, "1");
	if (argc - i < 2 || (argc - i) % 2)
		return lfi_wrong_args(in, argv);
	if (!f) {
		lfi_error(in, "bad level: no frame above this one");
		return LFI_ERROR;
	}
	for (; i < argc; i += 2)
		if (lfi_var_link(in, in->frame, argv[i + 1], f, argv[i]))
			return LFI_ERROR;
	return LFI_OK;
}

static lfi_status lfi_cmd_uplevel(lfi_interp *in, int argc, char **argv, void *client)
{
	int i = 1;
	lfi_frame *f = argc > 2 ? lfi_frame_at(in, argv[1]) : NULL;
	if (f)
		i = 2;
	else
		f = lfi_frame_at(in, "1");
	if (argc - i < 1)
		return lfi_wrong_args(in, argv);
	if (!f) {
		lfi_error(in, "bad level: no frame above this one");
		return LFI_ERROR;
	}
	lfi_buf b;
	lfi_buf_init(&b);
	lfi_buf_add(&b, "", 0);
	for (int k = i; k < argc; k++) {
		if (k > i)
			lfi_buf_addc(&b, ' ');
		lfi_buf_adds(&b, argv[k]);
	}
	if (b.err) {
		lfi_buf_fail(in, &b);
		lfi_buf_free(&b);
		return LFI_ERROR;
	}
	lfi_site site = argc - i == 1 ? lfi_arg_site(in, i) : (lfi_site){NULL, 0};
	lfi_frame *saved = in->frame;
	in->frame = f;
	lfi_status st = lfi_eval_site(in, b.s, b.len, site, LFI_LV_CALL);
	in->frame = saved;
	lfi_buf_free(&b);
	return st;
}

static const lfi_builtin lfi_proc_cmds[] = {
	{"proc", lfi_cmd_proc, "proc NAME ARGS BODY",
	 "Defines a procedure: a new command NAME that runs BODY in a new frame of local variables. "
	 "ARGS is a list of argument names; an element {NAME DEFAULT} makes the argument optional. "
	 "If the last name is args, it receives the remaining words as a list.\n\n"
	 "The result of a call is the value given to return, or the result of the last command of BODY. "
	 "Defining an existing name replaces the command."},
	{"return", lfi_cmd_return, "return ?VALUE?",
	 "Ends the current procedure (or sourced file) with VALUE as its result (empty by default)."},
	{"global", lfi_cmd_global, "global NAME ?NAME ...?",
	 "Inside a procedure, makes each NAME refer to the global variable of that name."},
	{"upvar", lfi_cmd_upvar, "upvar ?LEVEL? OTHER LOCAL ?OTHER LOCAL ...?",
	 "Makes local variable LOCAL refer to variable OTHER of the frame LEVEL levels up (default 1, "
	 "the caller; #0 is the global frame). Used to pass variables by name."},
	{"uplevel", lfi_cmd_uplevel, "uplevel ?LEVEL? SCRIPT ?ARG ...?",
	 "Evaluates the script (the arguments joined with spaces) in the variable frame LEVEL levels "
	 "up (default 1, the caller; #0 is the global frame)."},
	{NULL, NULL, NULL, NULL}};

int lfi_register_procs(lfi_interp *in)
{
	return lfi_register_table(in, lfi_proc_cmds);
}
