/* sh_bl_session.c: the session of the domain commands: named library
 * objects, the current model, recorded runs. */
#include "sh_bl.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

sh_session *sh_session_new(void)
{
	sh_session *s = calloc(1, sizeof *s);
	if (!s)
		return NULL;
	bl_err e;
	s->model = bl_model_reference(2, 0, 5, &e);
	if (!s->model) {
		free(s);
		return NULL;
	}
	return s;
}

void sh_run_free(sh_run *r)
{
	if (!r)
		return;
	free(r->sig);
	free(r->data);
	free(r->q_end);
	free(r);
}

int sh_run_set_state(sh_run *r, const double *q, const double *qd, int64_t n, double t)
{
	if (n != r->n_end || !r->q_end) {
		free(r->q_end);
		r->n_end = 0;
		if (n <= 0 || !(r->q_end = malloc((size_t)(2 * n) * sizeof(double))))
			return n <= 0 ? 0 : -1;
		r->n_end = n;
	}
	memcpy(r->q_end, q, (size_t)n * sizeof(double));
	if (qd)
		memcpy(r->q_end + n, qd, (size_t)n * sizeof(double));
	else
		memset(r->q_end + n, 0, (size_t)n * sizeof(double));
	r->t_state = t;
	return 0;
}

void sh_blade_clear(bl_blade_def *b)
{
	bl_blade_def_clear(b);
}

void sh_session_free(sh_session *s)
{
	if (!s)
		return;
	for (int k = 0; k < s->nbld; k++)
		sh_blade_clear(&s->bld[k].v);
	for (int k = 0; k < s->nrun; k++)
		sh_run_free(s->run[k]);
	free(s->mat);
	free(s->sec);
	free(s->shr);
	free(s->bld);
	free(s->run);
	bl_model_free(s->model);
	free(s);
}

int sh_blade_copy(bl_blade_def *dst, const bl_blade_def *src)
{
	return bl_blade_def_copy(dst, src);
}

/* Finds name in an array of records whose first member is the name. */
static void *find_named(void *arr, int n, size_t size, const char *name)
{
	char *p = arr;
	for (int k = 0; k < n; k++, p += size)
		if (strcmp(p, name) == 0)
			return p;
	return NULL;
}

/* Appends a zeroed record named name; the array grows by doubling. */
static void *put_named(void **arr, int *n, size_t size, const char *name)
{
	void *old = find_named(*arr, *n, size, name);
	if (old)
		return old;
	if ((*n & (*n - 1)) == 0) {   /* n is 0 or a power of two: grow */
		size_t cap = *n ? 2 * (size_t)*n : 4;
		void *a = realloc(*arr, cap * size);
		if (!a)
			return NULL;
		*arr = a;
	}
	char *p = (char *)*arr + (size_t)*n * size;
	memset(p, 0, size);
	snprintf(p, SH_NAME_MAX, "%s", name);
	(*n)++;
	return p;
}

#define SH_FIND(fn, T, arr, cnt) \
	T *fn(sh_session *s, const char *name) { return find_named(s->arr, s->cnt, sizeof(T), name); }
#define SH_PUT(fn, T, arr, cnt) \
	T *fn(sh_session *s, const char *name) { return put_named((void **)&s->arr, &s->cnt, sizeof(T), name); }

SH_FIND(sh_find_material, sh_named_material, mat, nmat)
SH_FIND(sh_find_section, sh_named_section, sec, nsec)
SH_FIND(sh_find_shroud, sh_named_shroud, shr, nshr)
SH_FIND(sh_find_blade, sh_named_blade, bld, nbld)
SH_PUT(sh_put_material, sh_named_material, mat, nmat)
SH_PUT(sh_put_section, sh_named_section, sec, nsec)
SH_PUT(sh_put_shroud, sh_named_shroud, shr, nshr)
SH_PUT(sh_put_blade, sh_named_blade, bld, nbld)

sh_run *sh_find_run(sh_session *s, const char *name)
{
	for (int k = 0; k < s->nrun; k++)
		if (strcmp(s->run[k]->name, name) == 0)
			return s->run[k];
	return NULL;
}

/* The newest run is always last: a run that replaces one of the same name
 * moves to the end. */
void sh_run_describe(sh_run *r, const bl_model *m, const char *what)
{
	char ex[80] = "no excitation", law[60] = "no friction";
	const bl_excitation_def *x = &m->exc;
	if (x->kind == BL_EXC_HARMONIC)
		snprintf(ex, sizeof ex, "harmonic %g N at %g Hz", x->F0, x->freq);
	else if (x->kind == BL_EXC_PULSES)
		snprintf(ex, sizeof ex, "pulses of %g N every %g s", x->F0, x->period);
	else if (x->kind == BL_EXC_TABLE)
		snprintf(ex, sizeof ex, "a force table");
	if (m->base.on)
		snprintf(ex, sizeof ex, "base motion");
	const char *ln = m->nfric > 0 ? m->fric[0].law.name : NULL;
	if (ln && strcmp(ln, "paper") == 0)
		snprintf(law, sizeof law, "law (31) d=%g", m->fric[0].law.p[2]);
	else if (ln && strcmp(ln, "none") != 0)
		snprintf(law, sizeof law, "law %s", ln);
	snprintf(r->desc, sizeof r->desc, "%s: %s of %d blade%s%s at %g rpm, %s, %s", r->name, what, m->nblades,
		 m->nblades == 1 ? "" : "s", m->ring ? " (ring)" : "", m->rpm, ex, law);
}

int sh_put_run(sh_session *s, sh_run *r)
{
	for (int k = 0; k < s->nrun; k++)
		if (strcmp(s->run[k]->name, r->name) == 0) {
			fprintf(stderr, "note: %s replaces the earlier result of that name\n", r->name);
			sh_run_free(s->run[k]);
			memmove(s->run + k, s->run + k + 1, (size_t)(s->nrun - k - 1) * sizeof *s->run);
			s->run[s->nrun - 1] = r;
			return 0;
		}
	sh_run **a = realloc(s->run, ((size_t)s->nrun + 1) * sizeof *a);
	if (!a)
		return -1;
	s->run = a;
	s->run[s->nrun++] = r;
	return 0;
}

int sh_name_ok(lfi_interp *in, const char *name, int argi)
{
	size_t n = strlen(name);
	int ok = n > 0 && n < SH_NAME_MAX && (isalpha((unsigned char)name[0]) || name[0] == '_');
	for (size_t k = 0; ok && k < n; k++) {
		unsigned char c = (unsigned char)name[k];
		ok = isalnum(c) || c == '_' || c == '-' || c == '.';
	}
	if (!ok)
		lfi_error_at_arg(in, argi, "bad name '%s': expected a letter, then letters, digits, "
				 "'_', '-' or '.', at most %d characters", name, SH_NAME_MAX - 1);
	return ok;
}

int sh_need_model(lfi_interp *in, sh_session *s)
{
	if (s->have_model)
		return 1;
	lfi_error(in, "no model yet: define one with 'reference', 'row' or 'ring'");
	return 0;
}

bl_system *sh_assemble(lfi_interp *in, sh_session *s)
{
	if (!sh_need_model(in, s))
		return NULL;
	bl_err e = { "" };
	bl_system *sys = bl_assemble(s->model, &e);
	if (!sys)
		lfi_error(in, "%s", e.msg);
	return sys;
}
