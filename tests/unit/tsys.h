/* tsys.h: small hand-made bl_system objects for the integrator tests (dense
 * input, CSC storage), independent of the model builder. Header-only. */
#ifndef TSYS_H
#define TSYS_H

#include "bl_system.h"
#include <stdlib.h>
#include <string.h>
#include <math.h>

/* CSC copy of a dense column-major n x n matrix (zeros dropped) */
static inline bl_csc *tsys_csc(int64_t n, const double *a)
{
	bl_csc *c = calloc(1, sizeof *c);
	int64_t nz = 0;
	for (int64_t k = 0; k < n * n; k++) nz += a[k] != 0.0;
	c->m = c->n = n;
	c->nzmax = nz;
	c->p = calloc((size_t)n + 1, sizeof(int64_t));
	c->i = malloc((size_t)(nz + 1) * sizeof(int64_t));
	c->x = malloc((size_t)(nz + 1) * sizeof(double));
	nz = 0;
	for (int64_t j = 0; j < n; j++) {
		for (int64_t i = 0; i < n; i++)
			if (a[i + j * n] != 0.0) {
				c->i[nz] = i;
				c->x[nz] = a[i + j * n];
				nz++;
			}
		c->p[j + 1] = nz;
	}
	return c;
}

static inline void tsys_csc_free(bl_csc *c)
{
	if (!c) return;
	free(c->p); free(c->i); free(c->x); free(c);
}

/* a system from dense M, B, G, K (G may be NULL); contacts and forces are
 * copied from the arrays given */
static inline bl_system *tsys_new(int64_t n, const double *M, const double *B, const double *G,
			   const double *K, int nc, const bl_contact *c, int nf, const bl_force *f)
{
	bl_system *s = calloc(1, sizeof *s);
	s->n = n;
	s->M = tsys_csc(n, M);
	s->B = tsys_csc(n, B);
	if (G) s->G = tsys_csc(n, G);
	s->K = tsys_csc(n, K);
	s->ncontacts = nc;
	s->contacts = calloc((size_t)nc + 1, sizeof *c);
	if (nc) memcpy(s->contacts, c, (size_t)nc * sizeof *c);
	s->nforces = nf;
	s->forces = calloc((size_t)nf + 1, sizeof *f);
	if (nf) memcpy(s->forces, f, (size_t)nf * sizeof *f);
	return s;
}

static inline void tsys_free(bl_system *s)
{
	if (!s) return;
	tsys_csc_free(s->M); tsys_csc_free(s->B); tsys_csc_free(s->G); tsys_csc_free(s->K);
	free(s->contacts); free(s->forces); free(s);
}

/* 1-DOF oscillator m x'' + c x' + k x = f, optionally one contact to ground */
static inline bl_system *tsys_1dof(double m, double c, double k, const bl_law *law, double N,
			    int nf, const bl_force *f)
{
	bl_contact ct;
	memset(&ct, 0, sizeof ct);
	ct.dof_v = 0; ct.dof_phi = -1; ct.dof_e = -1;
	ct.arm = 0; ct.normal = N; ct.law = law; ct.side = 'A';
	return tsys_new(1, &m, &c, NULL, &k, law ? 1 : 0, &ct, nf, f);
}

static inline bl_force tsys_harmonic(int64_t dof, double F0, double freq, double phase)
{
	bl_force f;
	memset(&f, 0, sizeof f);
	f.kind = BL_FORCE_HARMONIC;
	f.dof = dof; f.F0 = F0; f.freq = freq; f.phase = phase;
	f.t_off = 1.0 / 0.0;
	return f;
}

#endif
