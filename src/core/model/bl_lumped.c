/* bl_lumped.c: a blade as a lumped oscillator, one dof v (the mass-spring-
 * damper of lumped bladed-disk models):
 *   (m + dm) v'' + c v' + k v = f(t) + (friction, element springs)
 * with k and c tied to the base (the root), fixed unless the base moves
 * (bl_base.c: then k u + c u' is a force on v, v the absolute
 * displacement). Rows and rings take it like a beam blade: the friction
 * elements' springs k_e and contacts act on its v, and, as it has no twist,
 * the contacts' arm terms drop. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "model/bl_lumped.h"

#define POS(x) ((x) > 0 && isfinite(x))
#define NONNEG(x) ((x) >= 0 && isfinite(x))

void bl_blade_oscillator(bl_blade_def *b, double m, double k, double c)
{
	bl_blade_def_clear(b);
	memset(b, 0, sizeof *b);
	b->oscillator = 1;
	b->osc_m = m;
	b->osc_k = k;
	b->osc_c = c;
}

int bl_oscillator_add(const bl_blade_def *b, int64_t v, bl_triplet *M, bl_triplet *K, bl_triplet *B)
{
	int r = bl_triplet_add(M, v, v, b->osc_m + b->dm);
	if (b->osc_k != 0)
		r |= bl_triplet_add(K, v, v, b->osc_k);
	if (b->osc_c != 0)
		r |= bl_triplet_add(B, v, v, b->osc_c);
	return r ? -1 : 0;
}

int bl_oscillator_check(const bl_blade_def *b, int j, bl_err *e)
{
	char w[48];
	if (j > 0)
		snprintf(w, sizeof w, "blade %d (lumped oscillator)", j);
	else
		snprintf(w, sizeof w, "lumped oscillator");
	if (!POS(b->osc_m))
		return bl_fail(e, "%s: mass m = %g kg: must be > 0", w, b->osc_m);
	if (!NONNEG(b->osc_k))
		return bl_fail(e, "%s: stiffness k = %g N/m: must be >= 0", w, b->osc_k);
	if (!NONNEG(b->osc_c))
		return bl_fail(e, "%s: damping c = %g N s/m: must be >= 0", w, b->osc_c);
	if (b->nel != 0)
		return bl_fail(e, "%s: %d beam elements: an oscillator has none", w, b->nel);
	if (!isfinite(b->dm) || b->osc_m + b->dm <= 0)
		return bl_fail(e, "%s: detuning mass dm = %g kg: must be finite and > -m = "
			       "%g kg (the mass stays > 0)", w, b->dm, -b->osc_m);
	if (!NONNEG(b->cq))
		return bl_fail(e, "%s: quadratic drag c_q = %g kg/m: must be >= 0 (0: none)", w, b->cq);
	if (b->sensor_offset != 0)
		return bl_fail(e, "%s: sensor offset e = %g m: an oscillator has no twist "
			       "phi for the offset to see; e must be 0", w, b->sensor_offset);
	return 0;
}

int bl_blade_oscillator_check(const bl_blade_def *b, bl_err *e)
{
	return bl_oscillator_check(b, 0, e);
}
