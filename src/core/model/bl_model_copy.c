/* bl_model_copy.c: deep copies of a model and of a blade definition
 * (bl_model.h): every array the original owns (the blades' element lengths
 * and sections, the friction elements, the excitation table) is copied,
 * so changing the copy leaves the original as it was. The friction laws
 * are values (bl_law holds no pointer it owns). */
#include "bl_model.h"

#include <stdlib.h>
#include <string.h>

static void *dup(const void *p, size_t n)
{
	if (!p || n == 0)
		return NULL;
	void *q = malloc(n);
	if (q)
		memcpy(q, p, n);
	return q;
}

int bl_blade_def_copy(bl_blade_def *dst, const bl_blade_def *src)
{
	*dst = *src;
	if (src->nel == 0) {   /* a lumped oscillator: no elements */
		dst->len = NULL;
		dst->sec = NULL;
		return 0;
	}
	dst->len = malloc((size_t)src->nel * sizeof *dst->len);
	dst->sec = malloc((size_t)src->nel * sizeof *dst->sec);
	if (!dst->len || !dst->sec) {
		bl_blade_def_clear(dst);
		return -1;
	}
	memcpy(dst->len, src->len, (size_t)src->nel * sizeof *dst->len);
	memcpy(dst->sec, src->sec, (size_t)src->nel * sizeof *dst->sec);
	return 0;
}

void bl_blade_def_clear(bl_blade_def *b)
{
	free(b->len);
	free(b->sec);
	b->len = NULL;
	b->sec = NULL;
	b->nel = 0;
}

bl_model *bl_model_copy(const bl_model *m, bl_err *e)
{
	bl_model *c = malloc(sizeof *c);
	if (!c) {
		bl_fail(e, "out of memory");
		return NULL;
	}
	*c = *m;
	c->blades = calloc((size_t)m->nblades, sizeof *c->blades);
	c->fric = m->nfric ? dup(m->fric, (size_t)m->nfric * sizeof *m->fric) : NULL;
	c->exc.tab_t = dup(m->exc.tab_t, (size_t)m->exc.ntab * sizeof(double));
	c->exc.tab_f = dup(m->exc.tab_f, (size_t)m->exc.ntab * sizeof(double));
	int bad = !c->blades || (m->nfric && !c->fric) || (m->exc.ntab && (!c->exc.tab_t || !c->exc.tab_f));
	for (int k = 0; c->blades && k < m->nblades; k++)
		if (bl_blade_def_copy(&c->blades[k], &m->blades[k]))
			bad = 1;
	if (bad) {
		if (!c->blades)
			c->nblades = 0;
		bl_model_free(c);
		bl_fail(e, "out of memory");
		return NULL;
	}
	return c;
}
