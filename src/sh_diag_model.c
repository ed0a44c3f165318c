/* sh_diag_model.c: a deep copy of a model, so that diagnose tries each
 * extension without touching the session's. */
#include "sh_diag.h"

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

bl_model *sh_diag_model_copy(const bl_model *m)
{
	bl_model *c = malloc(sizeof *c);
	if (!c)
		return NULL;
	*c = *m;
	c->blades = calloc((size_t)m->nblades, sizeof *c->blades);
	c->fric = m->nfric ? dup(m->fric, (size_t)m->nfric * sizeof *m->fric) : NULL;
	c->exc.tab_t = dup(m->exc.tab_t, (size_t)m->exc.ntab * sizeof(double));
	c->exc.tab_f = dup(m->exc.tab_f, (size_t)m->exc.ntab * sizeof(double));
	int bad = !c->blades || (m->nfric && !c->fric) || (m->exc.ntab && (!c->exc.tab_t || !c->exc.tab_f));
	for (int k = 0; c->blades && k < m->nblades; k++) {
		c->blades[k] = m->blades[k];
		c->blades[k].len = dup(m->blades[k].len, (size_t)m->blades[k].nel * sizeof(double));
		c->blades[k].sec = dup(m->blades[k].sec, (size_t)m->blades[k].nel * sizeof(bl_section));
		if (!c->blades[k].len || !c->blades[k].sec)
			bad = 1;
	}
	if (bad) {
		if (!c->blades)
			c->nblades = 0;
		bl_model_free(c);
		return NULL;
	}
	return c;
}
