/* bl_ground.c: a friction contact between a blade's shroud (or a lumped
 * oscillator) and the ground, fixed, under a given normal load N:
 *   c = v_s' + r phi_s'   (r the arm; an oscillator has no phi: c = v'),
 *   F_t = N mu(c) on v_s (-F_t) and phi_s (-r F_t),
 * with any friction law of the friction elements, or elastic with contact
 * stiffness kt > 0 (F_t = kt z, the bristle dof of bl_contact), as the
 * contact-stiffness extension. It is a bl_contact with dof_e = -1 (side
 * 'G', element = the blade), so the integrators, the energy balance
 * (F_t c is its dissipation) and harmonic balance take it as they take
 * the friction elements' contacts. */
#include <math.h>
#include "model/bl_lumped.h"

#define NONNEG(x) ((x) >= 0 && isfinite(x))

int bl_ground_count(const bl_model *m, int *nbristles)
{
	int n = 0, z = 0;
	for (int j = 0; j < m->nblades; j++)
		if (m->blades[j].ground) {
			n++;
			z += m->blades[j].ground_kt > 0;
		}
	if (nbristles)
		*nbristles = z;
	return n;
}

int bl_ground_contacts(const bl_model *m, bl_system *s, int c0, int l0, int64_t z0, bl_err *e)
{
	for (int j = 0, c = c0, l = l0; j < m->nblades; j++) {
		const bl_blade_def *b = &m->blades[j];
		if (!b->ground)
			continue;
		bl_contact *X = &s->contacts[c++];
		s->laws[l] = b->ground_law;
		X->dof_v = s->blades[j].shroud_v;
		X->dof_phi = b->ground_arm != 0 ? s->blades[j].shroud_phi : -1;
		X->dof_e = -1;
		X->arm = b->ground_arm;
		X->normal = b->ground_N;
		X->law = &s->laws[l++];
		X->blade = j;
		X->element = j;
		X->side = 'G';
		if (b->ground_kt > 0) {
			X->kt = b->ground_kt;
			X->dof_z = z0++;
			if (!(X->normal * X->law->slide(X->law, 0.0, NULL) > 0))
				return bl_fail(e, "blade %d: ground contact stiffness k_t = %g N/m needs a friction limit "
					       "N s(0) > 0 (N = %g N, law %s)", j + 1, b->ground_kt, b->ground_N,
					       X->law->name);
		}
	}
	return 0;
}

int bl_ground_bristles(const bl_model *m, bl_triplet *M, int64_t z0)
{
	for (int j = 0; j < m->nblades; j++) {
		if (!m->blades[j].ground || !(m->blades[j].ground_kt > 0))
			continue;
		int64_t z = z0++;
		if (bl_triplet_add(M, z, z, m->blades[j].ground_kt))
			return -1;
	}
	return 0;
}

int bl_ground_check(const bl_blade_def *b, int j, bl_err *e)
{
	if (!b->ground)
		return 0;
	if (b->ground != 1)
		return bl_fail(e, "blade %d: ground = %d: must be 0 (none) or 1", j, b->ground);
	if (!NONNEG(b->ground_N))
		return bl_fail(e, "blade %d: ground contact normal load N = %g N: must be >= 0", j, b->ground_N);
	if (!isfinite(b->ground_arm))
		return bl_fail(e, "blade %d: ground contact arm r = %g m: must be finite", j, b->ground_arm);
	if (b->oscillator && b->ground_arm != 0)
		return bl_fail(e, "blade %d: ground contact arm r = %g m on a lumped oscillator: it has no twist "
			       "phi; the arm must be 0", j, b->ground_arm);
	if (!b->ground_law.mu)
		return bl_fail(e, "blade %d: ground contact without a friction law", j);
	if (!NONNEG(b->ground_kt))
		return bl_fail(e, "blade %d: ground contact stiffness k_t = %g N/m: must be >= 0 (0: rigid)", j,
			       b->ground_kt);
	if (b->ground_kt > 0 && !b->ground_law.slide)
		return bl_fail(e, "blade %d: ground contact stiffness k_t = %g N/m needs a friction law with a sliding "
			       "characteristic (paper, tanh or coulomb), not %s", j, b->ground_kt, b->ground_law.name);
	return 0;
}
