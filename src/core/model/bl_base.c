/* bl_base.c: support (base) excitation of lumped oscillators by a
 * prescribed base displacement (bl_system.h, bl_base)
 *   u(t) = a0 + sum_h a_h cos(h w t) + b_h sin(h w t).
 * The oscillator m z'' + c (z' - u') + k (z - u) = ... is
 *   m z'' + c z' + k z = k u + c u' + ...,
 * z absolute: the base acts through the forces k u + c u'. Harmonic h
 * gives k (a cos + b sin) + c h w (b cos - a sin) = P sin + Q cos with
 * P = k b - c h w a, Q = k a + c h w b, that is the harmonic force
 *   F_h sin(h w t - phi_h),  F_h = hypot(P, Q),  phi_h = atan2(-Q, P);
 * u = U sin(w t) gives F = U sqrt(k^2 + (c w)^2), phi = -atan2(c w, k).
 * The mean a0 gives the constant k a0, a harmonic force of frequency 0
 * and phase -pi/2 (F0 sin(pi/2) = F0). */
#include <math.h>
#include <stdlib.h>
#include "model/bl_lumped.h"

double bl_base_u(const bl_base *b, double t, double *ud)
{
	double u = b->a0, du = 0.0;
	for (int h = 1; h <= b->nh; h++) {
		double th = h * b->w * t, c = cos(th), s = sin(th);
		u += b->a[h - 1] * c + b->b[h - 1] * s;
		du += h * b->w * (b->b[h - 1] * c - b->a[h - 1] * s);
	}
	if (ud)
		*ud = du;
	return u;
}

void bl_base_harmonic(bl_base *b, double U, double f)
{
	*b = (bl_base){ 0 };
	b->on = 1;
	b->w = 2.0 * M_PI * f;
	b->nh = 1;
	b->b[0] = U;
}

/* Forces of one oscillator: one per nonzero harmonic, and the mean. */
static int osc_forces(const bl_base *u, const bl_blade_def *bd, int j, int64_t v, bl_force *f)
{
	int n = 0;
	double k = bd->osc_k, c = bd->osc_c;
	for (int h = 1; h <= u->nh; h++) {
		double a = u->a[h - 1], b = u->b[h - 1], hw = h * u->w;
		double P = k * b - c * hw * a, Q = k * a + c * hw * b;
		if (P == 0 && Q == 0)
			continue;
		f[n] = (bl_force){ .kind = BL_FORCE_HARMONIC, .dof = v, .blade = j, .F0 = hypot(P, Q),
				   .freq = hw / (2 * M_PI), .phase = atan2(-Q, P), .t_off = INFINITY };
		n++;
	}
	if (u->a0 != 0 && k != 0)
		f[n++] = (bl_force){ .kind = BL_FORCE_HARMONIC, .dof = v, .blade = j, .F0 = k * u->a0,
				     .freq = 0.0, .phase = -M_PI / 2, .t_off = INFINITY };
	return n;
}

int bl_base_forces(const bl_model *m, bl_system *s, bl_err *e)
{
	if (!m->base.on)
		return 0;
	s->base = m->base;
	size_t nmax = (size_t)s->nforces + (size_t)m->nblades * (BL_BASE_MAX_H + 1);
	bl_force *f = realloc(s->forces, nmax * sizeof *f);
	if (!f)
		return bl_fail(e, "assembly: out of memory");
	s->forces = f;
	for (int j = 0; j < m->nblades; j++)
		s->nforces += osc_forces(&m->base, &m->blades[j], j, s->blades[j].shroud_v, f + s->nforces);
	return 0;
}

int bl_base_check(const bl_model *m, bl_err *e)
{
	const bl_base *b = &m->base;
	if (!b->on)
		return 0;
	for (int j = 0; j < m->nblades; j++)
		if (!m->blades[j].oscillator)
			return bl_fail(e, "base excitation: blade %d is a beam blade: the base motion moves the base of "
				       "lumped oscillators only (a beam's moving root is not modelled); define the "
				       "blades with 'lumped', or remove the base motion with 'excite none'", j + 1);
	if (!(b->w > 0) || !isfinite(b->w))
		return bl_fail(e, "base excitation: frequency %g Hz: must be > 0", b->w / (2 * M_PI));
	if (b->nh < 1 || b->nh > BL_BASE_MAX_H)
		return bl_fail(e, "base excitation: %d harmonics: must be 1 ... %d", b->nh, BL_BASE_MAX_H);
	if (!isfinite(b->a0))
		return bl_fail(e, "base excitation: mean %g m: must be finite", b->a0);
	for (int h = 0; h < b->nh; h++)
		if (!isfinite(b->a[h]) || !isfinite(b->b[h]))
			return bl_fail(e, "base excitation: harmonic %d (%g, %g) m: must be finite", h + 1, b->a[h],
				       b->b[h]);
	return 0;
}
