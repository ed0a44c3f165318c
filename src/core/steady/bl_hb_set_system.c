/* bl_hb_set_system.c: a system of the same structure swapped into a
 * harmonic-balance problem, for the continuation in a model parameter
 * (the element mass, the speed, the pull, the amplitude: bl_hb_frc_opts.
 * param rebuilds the system at p and calls this). Same structure: the same
 * number of dofs, the same contacts on the same dofs (so the contact dofs
 * and the unknowns x keep their meaning), harmonic forces on the same dofs.
 * What may change: M, B + G, K (dense copies rebuilt), each contact's
 * normal force, law and arm, each force's amplitude. Then the linear part
 * is condensed again at the current frequency (bl_hb_cond.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

/* the structure of s against hb's system; 0 or -1 with e naming the difference */
static int same_structure(const bl_hb *hb, const bl_system *s, bl_err *e)
{
	const bl_system *o = hb->sys;
	if (s->n != o->n || s->ncontacts != o->ncontacts || s->nforces != o->nforces)
		return bl_fail(e, "harmonic balance: the new system has %lld dofs, %d contacts, %d forces; expected "
			       "%lld, %d, %d (the same structure)", (long long)s->n, s->ncontacts, s->nforces,
			       (long long)o->n, o->ncontacts, o->nforces);
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *a = &s->contacts[k], *b = &o->contacts[k];
		if (a->dof_v != b->dof_v || a->dof_phi != b->dof_phi || a->dof_e != b->dof_e ||
		    (a->arm != 0) != (b->arm != 0) || a->kt > 0)
			return bl_fail(e, "harmonic balance: contact %d of the new system is on other dofs (or has "
				       "contact stiffness): expected the structure of the old one", k + 1);
	}
	for (int k = 0; k < s->nforces; k++) {
		const bl_force *a = &s->forces[k];
		if (a->dof != o->forces[k].dof || a->kind != BL_FORCE_HARMONIC || isfinite(a->t_off))
			return bl_fail(e, "harmonic balance: force %d of the new system differs in kind or dof: "
				       "expected a harmonic force on the old one's dof", k + 1);
	}
	return 0;
}

/* B + G dense, as bl_hb_new builds it */
static double *damping_dense(const bl_system *s)
{
	double *C = bl_csc_to_dense(s->B);
	if (C && s->G)
		for (int64_t j = 0; j < s->G->n; j++)
			for (int64_t p = s->G->p[j]; p < s->G->p[j + 1]; p++)
				C[s->G->i[p] + j * s->n] += s->G->x[p];
	return C;
}

/* the contacts' weights (the arm), normal forces and laws */
static void contacts_update(bl_hb *hb, const bl_system *s)
{
	for (int k = 0; k < s->ncontacts; k++) {
		const bl_contact *c = &s->contacts[k];
		hb_contact *t = &hb->ct[k];
		for (int a = 0; a < t->nw; a++)
			if (hb->cdof[t->ci[a]] == c->dof_phi)
				t->w[a] = c->arm;
		t->normal = c->normal;
		t->law = c->law;
	}
}

int bl_hb_set_system(bl_hb *hb, const bl_system *s, bl_err *e)
{
	if (hb->nsec)   /* a sector problem holds the sector's matrices and contacts */
		return hb_sector_set_system(hb, s, e);
	if (same_structure(hb, s, e))
		return -1;
	double *M = bl_csc_to_dense(s->M), *K = bl_csc_to_dense(s->K), *C = damping_dense(s);
	if (!M || !K || !C) {
		free(M);
		free(K);
		free(C);
		return bl_fail(e, "harmonic balance: out of memory");
	}
	free(hb->Md);
	free(hb->Kd);
	free(hb->Cd);
	hb->Md = M;
	hb->Kd = K;
	hb->Cd = C;
	hb->sys = s;
	contacts_update(hb, s);
	return bl_hb_set_freq(hb, hb->f, e);
}
