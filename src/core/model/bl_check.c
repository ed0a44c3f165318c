/* bl_check.c: bl_model_check, every parameter of a model against its
 * allowed range. The message names the first bad parameter, its value and
 * the range. Blades and friction elements are numbered from 1 in messages. */
#include <math.h>
#include "model/bl_fem.h"
#include "model/bl_lumped.h"

#define POS(x) ((x) > 0 && isfinite(x))
#define NONNEG(x) ((x) >= 0 && isfinite(x))

static int check_section(const bl_section *s, int j, int k, bl_err *e)
{
	if (!POS(s->A))
		return bl_fail(e, "blade %d, element %d: section area A = %g m^2: must be > 0", j, k, s->A);
	if (!POS(s->Jz))
		return bl_fail(e, "blade %d, element %d: second moment J_z = %g m^4: must be > 0", j, k, s->Jz);
	if (!NONNEG(s->Jeta))
		return bl_fail(e, "blade %d, element %d: second moment J_eta = %g m^4: must be >= 0", j, k, s->Jeta);
	if (!POS(s->Jp))
		return bl_fail(e, "blade %d, element %d: polar moment J_p = %g m^4: must be > 0", j, k, s->Jp);
	if (!POS(s->Jk))
		return bl_fail(e, "blade %d, element %d: torsion constant J_k = %g m^4: must be > 0", j, k, s->Jk);
	return 0;
}

/* Extension fields of a blade (bl_extension.h); 0 is off. */
static int check_blade_ext(const bl_blade_def *b, int j, bl_err *e)
{
	if (!isfinite(b->dm) || b->shroud.m + b->dm < 0)
		return bl_fail(e, "blade %d: detuning mass dm = %g kg: must be finite and >= -m_s = %g kg "
			       "(the shroud's mass stays >= 0)", j, b->dm, -b->shroud.m);
	if (!NONNEG(b->cq))
		return bl_fail(e, "blade %d: quadratic drag c_q = %g kg/m: must be >= 0 (0: none)", j, b->cq);
	if (!isfinite(b->sensor_offset) || fabs(b->sensor_offset) > 1.0)
		return bl_fail(e, "blade %d: sensor offset e = %g m: must be in [-1, 1] m", j, b->sensor_offset);
	return 0;
}

static int check_blade(const bl_blade_def *b, int j, bl_err *e)
{
	if (b->oscillator == 1)
		return bl_oscillator_check(b, j, e) || bl_ground_check(b, j, e) ? -1 : 0;
	if (b->oscillator != 0)
		return bl_fail(e, "blade %d: oscillator = %d: must be 0 (beam) or 1 (lumped oscillator)", j, b->oscillator);
	const bl_material *m = &b->mat;
	if (!POS(m->E))
		return bl_fail(e, "blade %d: Young's modulus E = %g Pa: must be > 0", j, m->E);
	if (!(m->G > 0) && !(m->nu > -1 && m->nu < 0.5))
		return bl_fail(e, "blade %d: Poisson ratio nu = %g: must be in (-1, 0.5)", j, m->nu);
	if (!NONNEG(m->G))
		return bl_fail(e, "blade %d: shear modulus G = %g Pa: must be > 0 (or 0: from E and nu)", j, m->G);
	if (!POS(m->rho))
		return bl_fail(e, "blade %d: density rho = %g kg/m^3: must be > 0", j, m->rho);
	if (b->nel < 1 || b->nel > 10000)
		return bl_fail(e, "blade %d: number of elements %d: must be 1 ... 10000", j, b->nel);
	if (!b->len || !b->sec)
		return bl_fail(e, "blade %d: element lengths or sections missing", j);
	for (int k = 0; k < b->nel; k++) {
		if (!POS(b->len[k]))
			return bl_fail(e, "blade %d, element %d: length %g m: must be > 0", j, k + 1, b->len[k]);
		if (check_section(&b->sec[k], j, k + 1, e))
			return -1;
	}
	if (!NONNEG(b->r0))
		return bl_fail(e, "blade %d: root radius r0 = %g m: must be >= 0", j, b->r0);
	const bl_shroud *s = &b->shroud;
	if (!NONNEG(s->m))
		return bl_fail(e, "blade %d: shroud mass m_s = %g kg: must be >= 0 (0: no shroud)", j, s->m);
	if (!NONNEG(s->Ixi))
		return bl_fail(e, "blade %d: shroud inertia I_xi = %g kg m^2: must be >= 0", j, s->Ixi);
	if (!NONNEG(s->Ieta))
		return bl_fail(e, "blade %d: shroud inertia I_eta = %g kg m^2: must be >= 0", j, s->Ieta);
	if (!NONNEG(s->Izeta))
		return bl_fail(e, "blade %d: shroud inertia I_zeta = %g kg m^2: must be >= 0", j, s->Izeta);
	if (b->lumped != 0 && b->lumped != 1)
		return bl_fail(e, "blade %d: lumped = %d: must be 0 (consistent mass) or 1 (lumped)", j, b->lumped);
	return check_blade_ext(b, j, e) || bl_ground_check(b, j, e) ? -1 : 0;
}

static int check_friction(const bl_friction_def *f, int k, bl_err *e)
{
	if (!POS(f->me))
		return bl_fail(e, "friction element %d: mass m_e = %g kg: must be > 0", k, f->me);
	if (!NONNEG(f->ke))
		return bl_fail(e, "friction element %d: spring k_e = %g N/m: must be >= 0", k, f->ke);
	if (!NONNEG(f->re))
		return bl_fail(e, "friction element %d: radius r_e = %g m: must be >= 0", k, f->re);
	/* the user gives the angles in degrees (beta_deg=, delta_deg=): so do the messages */
	if (!(f->beta > 0 && f->beta < M_PI))
		return bl_fail(e, "friction element %d: wedge angle beta = %g deg: must be in (0, 180) deg", k,
			       f->beta * 180 / M_PI);
	if (!isfinite(f->delta) || cos(f->delta) < 0 || cos(f->beta + f->delta) < 0)
		return bl_fail(e, "friction element %d: wedge angles beta = %g deg, delta = %g deg: the normal "
			       "forces need cos(delta) >= 0 and cos(beta + delta) >= 0, so |delta| <= 90 deg and "
			       "|beta + delta| <= 90 deg", k, f->beta * 180 / M_PI, f->delta * 180 / M_PI);
	if (!NONNEG(f->rA))
		return bl_fail(e, "friction element %d: contact arm r_A = %g m: must be >= 0", k, f->rA);
	if (!NONNEG(f->rB))
		return bl_fail(e, "friction element %d: contact arm r_B = %g m: must be >= 0", k, f->rB);
	if (!NONNEG(f->Fp))
		return bl_fail(e, "friction element %d: static pull F_p = %g N: must be >= 0", k, f->Fp);
	if (!f->law.mu)
		return bl_fail(e, "friction element %d: no friction law", k);
	if (!NONNEG(f->kt))
		return bl_fail(e, "friction element %d: contact stiffness k_t = %g N/m: must be >= 0 (0: rigid contact)",
			       k, f->kt);
	if (f->kt > 0 && !f->law.slide)
		return bl_fail(e, "friction element %d: contact stiffness k_t = %g N/m needs a friction law with a "
			       "sliding characteristic (paper, tanh or coulomb), not %s", k, f->kt, f->law.name);
	return 0;
}

static int check_damping(const bl_damping_def *d, bl_err *e)
{
	switch (d->kind) {
	case BL_DAMP_NONE:
		return 0;
	case BL_DAMP_RATIO:
		if (!(d->zeta >= 0 && d->zeta < 1))
			return bl_fail(e, "damping ratio zeta = %g: must be in [0, 1)", d->zeta);
		return 0;
	case BL_DAMP_ALPHABETA:
		if (!NONNEG(d->alpha))
			return bl_fail(e, "damping alpha = %g 1/s: must be >= 0", d->alpha);
		if (!NONNEG(d->beta))
			return bl_fail(e, "damping beta = %g s: must be >= 0", d->beta);
		return 0;
	}
	return bl_fail(e, "damping kind %d: unknown", (int)d->kind);
}

static int check_table(const bl_excitation_def *x, int nblades, bl_err *e)
{
	if (x->ntab < 1 || !x->tab_t || !x->tab_f)
		return bl_fail(e, "excitation table: %d samples: must have at least 1", x->ntab);
	for (int k = 0; k < x->ntab; k++) {
		if (!isfinite(x->tab_t[k]) || !isfinite(x->tab_f[k]))
			return bl_fail(e, "excitation table: sample %d is not finite", k + 1);
		if (k > 0 && !(x->tab_t[k] > x->tab_t[k - 1]))
			return bl_fail(e, "excitation table: times must increase (sample %d: %g after %g)",
				       k + 1, x->tab_t[k], x->tab_t[k - 1]);
	}
	if (x->tab_blade < -1 || x->tab_blade >= nblades)
		return bl_fail(e, "excitation table: unknown blade %d: must be 1 ... %d (or all)",
			       x->tab_blade + 1, nblades);
	return 0;
}

static int check_excitation(const bl_excitation_def *x, int nblades, bl_err *e)
{
	if (x->kind == BL_EXC_NONE)
		return 0;
	if (isnan(x->t_off) || x->t_off < 0)
		return bl_fail(e, "excitation switch-off t_off = %g s: must be >= 0 (or inf: never)", x->t_off);
	if (x->kind == BL_EXC_TABLE)
		return check_table(x, nblades, e);
	if (!NONNEG(x->F0))
		return bl_fail(e, "excitation amplitude F0 = %g N: must be >= 0 and finite (phase_deg=180 "
			       "reverses a harmonic force)", x->F0);
	if (x->kind == BL_EXC_HARMONIC) {
		if (!POS(x->freq))
			return bl_fail(e, "excitation frequency f = %g Hz: must be > 0", x->freq);
		if (x->phase_given && !isfinite(x->phase))
			return bl_fail(e, "excitation phase %g rad: must be finite", x->phase);
		return 0;
	}
	if (x->kind == BL_EXC_PULSES) {
		if (!POS(x->period))
			return bl_fail(e, "pulse period T_b = %g s: must be > 0", x->period);
		if (!(x->tau > 0 && x->tau <= x->period))
			return bl_fail(e, "pulse width tau = %g s: must be in (0, T_b = %g s]", x->tau, x->period);
		if (x->delay_given && !NONNEG(x->delay))
			return bl_fail(e, "pulse delay %g s: must be >= 0", x->delay);
		return 0;
	}
	return bl_fail(e, "excitation kind %d: unknown", (int)x->kind);
}

static int check_count(const bl_model *m, bl_err *e)
{
	int want = m->ring ? m->nblades : m->nblades - 1;
	if (m->nfric < 0)
		return bl_fail(e, "number of friction elements %d: must be >= 0", m->nfric);
	if (m->nfric > want) {
		/* element k (1-based) lies between blade k and blade k+1 */
		int k = want + 1;
		if (m->ring)
			return bl_fail(e, "friction element %d: a ring of %d blades has only %d elements "
				       "(element k lies between blades k and k+1)", k, m->nblades, want);
		return bl_fail(e, "friction element %d would lie between blade %d and blade %d, "
			       "which does not exist (the row has %d blades)", k, k, k + 1, m->nblades);
	}
	if (m->nfric != 0 && m->nfric != want)
		return bl_fail(e, "number of friction elements %d: must be 0 or %d for a %s of %d blades",
			       m->nfric, want, m->ring ? "ring" : "row", m->nblades);
	if (m->nfric && !m->fric)
		return bl_fail(e, "friction elements missing");
	return 0;
}

/* Requests too large to compute are refused here, with an estimate, before
 * any memory is taken: the assembled system and the solver take about
 * SYS_BYTES_PER_DOF per degree of freedom (measured: 350 MB for a ring of
 * 1000 blades of 100 elements, 300001 dofs), and damping ratio= solves a
 * dense eigenproblem of each blade (five n x n matrices, O(n^3) work: about
 * 2 s at n = 900, 30 s at n = 1800 with the reference BLAS). */
#define SYS_BYTES_PER_DOF 1200.0
#define SYS_BYTES_MAX 4e9
#define RAYLEIGH_DOFS_MAX 1500
static int check_size(const bl_model *m, bl_err *e)
{
	double dofs = m->nfric;
	for (int j = 0; j < m->nblades; j++)
		dofs += m->blades[j].oscillator ? 1.0 : 3.0 * m->blades[j].nel;
	if (dofs * SYS_BYTES_PER_DOF > SYS_BYTES_MAX)
		return bl_fail(e, "model of %d blades: %.3g degrees of freedom need about %.3g GB to assemble and "
			       "integrate: too large (the limit is %.0f GB, about %.3g dofs); use fewer blades or "
			       "elements", m->nblades, dofs, dofs * SYS_BYTES_PER_DOF / 1e9, SYS_BYTES_MAX / 1e9,
			       SYS_BYTES_MAX / SYS_BYTES_PER_DOF);
	return 0;
}

static int check_rayleigh(const bl_model *m, bl_err *e)
{
	if (m->damping.kind != BL_DAMP_RATIO)
		return 0;
	for (int j = 0; j < m->nblades; j++) {
		double n = 3.0 * m->blades[j].nel;
		if (n > RAYLEIGH_DOFS_MAX)
			return bl_fail(e, "blade %d: %d elements, %.0f dofs: damping ratio= needs the blade's modes from a "
				       "dense eigensolver, about %.3g GB and roughly %.0f s (2 s at 300 elements, growing "
				       "as the cube): too large (the limit is %d elements); use fewer elements or damping "
				       "alpha=A beta=B", j + 1, m->blades[j].nel, n, 5 * n * n * 8 / 1e9,
				       2 * pow(n / 900, 3), RAYLEIGH_DOFS_MAX / 3);
	}
	return 0;
}

int bl_model_check_params(const bl_model *m, bl_err *e)
{
	if (!m)
		return bl_fail(e, "no model");
	if (m->nblades < 1 || m->nblades > 100000)
		return bl_fail(e, "number of blades %d: must be 1 ... 100000", m->nblades);
	if (!m->blades)
		return bl_fail(e, "blades missing");
	if (m->ring != 0 && m->ring != 1)
		return bl_fail(e, "ring = %d: must be 0 (row) or 1 (ring)", m->ring);
	if (m->ring && m->nblades < 2)
		return bl_fail(e, "a ring needs at least 2 blades (got %d)", m->nblades);
	for (int j = 0; j < m->nblades; j++)
		if (check_blade(&m->blades[j], j + 1, e))
			return -1;
	if (check_count(m, e))
		return -1;
	for (int k = 0; k < m->nfric; k++)
		if (check_friction(&m->fric[k], k + 1, e))
			return -1;
	if (check_damping(&m->damping, e) || check_size(m, e))
		return -1;
	if (!NONNEG(m->rpm))
		return bl_fail(e, "speed n = %g rpm: must be >= 0", m->rpm);
	if (!(m->pitch > 0 && m->pitch <= 2 * M_PI))
		return bl_fail(e, "blade pitch = %g rad: must be in (0, 2 pi]", m->pitch);
	return check_excitation(&m->exc, m->nblades, e) || bl_base_check(m, e) ? -1 : 0;
}

int bl_model_check(const bl_model *m, bl_err *e)
{
	return bl_model_check_params(m, e) || check_rayleigh(m, e) ? -1 : 0;
}
