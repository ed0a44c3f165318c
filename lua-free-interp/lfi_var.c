/* lfi_var.c: variables and call frames. Each procedure call has a frame
 * with its own variables; the global frame is the outermost. A variable
 * made by `global` or `upvar` is a link: it names a variable of an outer
 * frame, looked up again at every access (so it never dangles). */
#include "lfi_int.h"
#include "lfi_list.h"
#include <stdlib.h>
#include <string.h>

static void lfi_var_free(void *p)
{
	lfi_var *v = p;
	lfi_buf_free(&v->val);
	free(v->link_name);
	free(v);
}

void lfi_frame_init(lfi_frame *f, lfi_frame *caller)
{
	lfi_map_init(&f->vars);
	f->caller = caller;
	f->level = caller ? caller->level + 1 : 0;
}

void lfi_frame_free(lfi_frame *f)
{
	lfi_map_free(&f->vars, lfi_var_free);
}

/* Finds (or creates) the variable name in f, following links. */
lfi_var *lfi_var_find(lfi_interp *in, lfi_frame *f, const char *name, int create)
{
	(void)in;
	for (int hops = 0; hops < 100; hops++) {
		lfi_var *v = lfi_map_get(&f->vars, name);
		if (!v) {
			if (!create || !(v = calloc(1, sizeof *v)))
				return NULL;
			if (lfi_map_put(&f->vars, name, v, NULL)) {
				free(v);
				return NULL;
			}
			return v;
		}
		if (!v->link_frame)
			return v;
		f = v->link_frame;
		name = v->link_name;
	}
	return NULL;
}

int lfi_var_set(lfi_interp *in, const char *name, const char *s, size_t n)
{
	lfi_var *v = lfi_var_find(in, in->frame, name, 1);
	if (!v) {
		lfi_error(in, "cannot create variable '%s'", name);
		return -1;
	}
	if (v->val.s && s >= v->val.s && s <= v->val.s + v->val.len)
		return 0; /* setting a variable to its own value */
	lfi_buf_clear(&v->val);
	if (lfi_buf_add(&v->val, s, n)) {
		lfi_buf_fail(in, &v->val);
		lfi_buf_clear(&v->val);
		return -1;
	}
	return 0;
}

/* Removes a variable (through links); -1 if there is none. */
int lfi_var_unset(lfi_interp *in, const char *name)
{
	lfi_frame *f = in->frame;
	for (int hops = 0; hops < 100; hops++) {
		lfi_var *v = lfi_map_get(&f->vars, name);
		if (!v)
			return -1;
		if (!v->link_frame) {
			lfi_var_free(lfi_map_del(&f->vars, name));
			return 0;
		}
		f = v->link_frame;
		name = v->link_name;
	}
	return -1;
}

int lfi_var_link(lfi_interp *in, lfi_frame *f, const char *name, lfi_frame *target, const char *tname)
{
	if (f == target && !strcmp(name, tname)) {
		lfi_error(in, "cannot link variable '%s' to itself", name);
		return -1;
	}
	lfi_var *v = lfi_map_get(&f->vars, name);
	if (v && !v->link_frame) {
		lfi_error(in, "variable '%s' already exists", name);
		return -1;
	}
	char *tn = lfi_strdup(tname);
	if (!tn || (!v && !(v = lfi_var_find(in, f, name, 1)))) {
		free(tn);
		lfi_error(in, "out of memory");
		return -1;
	}
	free(v->link_name);
	v->link_frame = target;
	v->link_name = tn;
	return 0;
}

int lfi_setvar(lfi_interp *in, const char *name, const char *value)
{
	return lfi_var_set(in, name, value, strlen(value)) ? -1 : 0;
}

const char *lfi_getvar(lfi_interp *in, const char *name)
{
	lfi_var *v = lfi_var_find(in, in->frame, name, 0);
	if (!v || v->link_frame)
		return NULL;
	return lfi_buf_str(&v->val);
}

lfi_status lfi_var_extend(lfi_interp *in, int argc, char **argv, int as_list)
{
	if (argc < 2)
		return lfi_wrong_args(in, argv);
	lfi_var *v = lfi_var_find(in, in->frame, argv[1], 1);
	if (!v) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	lfi_buf_add(&v->val, "", 0);
	for (int i = 2; i < argc; i++) {
		if (as_list)
			lfi_list_append(&v->val, argv[i], strlen(argv[i]));
		else
			lfi_buf_adds(&v->val, argv[i]);
	}
	if (v->val.err) {
		lfi_buf_fail(in, &v->val);
		v->val.err = 0;
		return LFI_ERROR;
	}
	lfi_set_result(in, lfi_buf_str(&v->val));
	return LFI_OK;
}
