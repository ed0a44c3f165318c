/* bl_assemble.c: the equations of motion of a row or ring of blades with
 * friction elements (MODEL.md 4-6, paper (28-33)):
 *   M q'' + (B + G) q' + K q = f(t) + f_fric(q').
 * Dof ordering (bl_system.h): blade 1, v_e 1, blade 2, v_e 2, ..., then the
 * bristle dofs of the contact-stiffness extension (bl_extension.h).
 * Extensions: a detuning mass dm adds to the shroud mass (M and the
 * centrifugal force); contact stiffness kt makes each contact of the
 * element elastic (a bristle dof z per contact, bl_contact); quadratic drag
 * c_q is a ground contact on
 * the shroud v; the sensor offset is bookkeeping for the signal vsB.
 * A lumped oscillator is one dof (bl_lumped.c); ground friction contacts
 * (bl_ground.c) follow the drag contacts; base excitation adds forces
 * (bl_base.c). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "model/bl_fem.h"
#include "bl_friction.h"
#include "model/bl_lumped.h"

/* Positions of the blades and the friction elements' v_e. */
static int64_t layout(const bl_model *m, bl_system *s)
{
	int64_t d = 0;
	for (int j = 0; j < m->nblades; j++) {
		const bl_blade_def *b = &m->blades[j];
		bl_blade_dofs *bd = &s->blades[j];
		bd->first = d;
		if (b->oscillator) {   /* one dof v (bl_lumped.c) */
			bd->nnodes = 1;
			bd->shroud_v = d;
			bd->shroud_psi = bd->shroud_phi = -1;
			d += 1;
			if (j < m->nfric)
				s->element_dof[j] = d++;
			continue;
		}
		bd->nnodes = b->nel;
		bd->shroud_v = d + 3 * (int64_t)(b->nel - 1);
		bd->shroud_psi = bd->shroud_v + 1;
		bd->shroud_phi = bd->shroud_v + 2;
		bd->sensor_offset = b->sensor_offset;
		d += bl_blade_ndof(b);
		if (j < m->nfric)
			s->element_dof[j] = d++;
	}
	for (int k = 0; k < m->nfric; k++)
		if (m->fric[k].kt > 0)
			d += 2;   /* bristles z_A, z_B */
	int zg;
	bl_ground_count(m, &zg);
	return d + zg;  /* bristles of elastic ground contacts */
}

/* First bristle dof: after every blade and element dof. */
static int64_t bristle_base(const bl_model *m, const bl_system *s)
{
	int64_t d = s->n;
	int zg;
	bl_ground_count(m, &zg);
	d -= zg;
	for (int k = 0; k < m->nfric; k++)
		if (m->fric[k].kt > 0)
			d -= 2;
	return d;
}

/* Blades with quadratic drag. */
static int ndrag(const bl_model *m)
{
	int n = 0;
	for (int j = 0; j < m->nblades; j++)
		n += m->blades[j].cq > 0;
	return n;
}

/* alpha, beta of blade j from the damping definition. */
static int blade_damping(const bl_model *m, int j, double *alpha, double *beta, bl_err *e)
{
	const bl_damping_def *d = &m->damping;
	*alpha = *beta = 0.0;
	if (m->blades[j].oscillator)
		return 0;   /* its own c (bl_lumped.c) */
	if (d->kind == BL_DAMP_ALPHABETA) {
		*alpha = d->alpha;
		*beta = d->beta;
		return 0;
	}
	if (d->kind != BL_DAMP_RATIO || d->zeta == 0)
		return 0;
	/* identical blades share their coefficients */
	if (j > 0 && !m->blades[j - 1].oscillator &&
	    memcmp(&m->blades[j].mat, &m->blades[j - 1].mat, sizeof(bl_material)) == 0 &&
	    m->blades[j].nel == m->blades[j - 1].nel && m->blades[j].lumped == m->blades[j - 1].lumped &&
	    memcmp(&m->blades[j].shroud, &m->blades[j - 1].shroud, sizeof(bl_shroud)) == 0 &&
	    memcmp(m->blades[j].len, m->blades[j - 1].len, (size_t)m->blades[j].nel * sizeof(double)) == 0 &&
	    memcmp(m->blades[j].sec, m->blades[j - 1].sec, (size_t)m->blades[j].nel * sizeof(bl_section)) == 0)
		return 1; /* caller copies the previous blade's */
	return bl_blade_rayleigh(&m->blades[j], d->zeta, alpha, beta, NULL, NULL, e);
}

/* The friction element k: mass m_e on v_e; springs k_e from v_e to the
 * shroud v of blade k and of blade k+1 (paper (29)):
 *   K_C += k_e [1 -1; -1 1] on (v_s, v_e) for each of the two shrouds. */
static int add_element(bl_triplet *M, bl_triplet *K, int64_t ve, int64_t v1, int64_t v2,
		       const bl_friction_def *f)
{
	int r = bl_triplet_add(M, ve, ve, f->me);
	const int64_t vs[2] = {v1, v2};
	for (int a = 0; a < 2 && f->ke != 0.0; a++) {
		r |= bl_triplet_add(K, vs[a], vs[a], f->ke);
		r |= bl_triplet_add(K, ve, ve, f->ke);
		r |= bl_triplet_add(K, vs[a], ve, -f->ke);
		r |= bl_triplet_add(K, ve, vs[a], -f->ke);
	}
	return r ? -1 : 0;
}

/* Contact stiffness of element k: the bristle dofs z_A, z_B at z and z + 1
 * with mass kt each and no stiffness (bl_contact in bl_system.h: z is the
 * dof's velocity, 1/2 kt z^2 the energy stored in the contact). */
static int add_bristles(bl_triplet *M, int64_t z, const bl_friction_def *f)
{
	return bl_triplet_add(M, z, z, f->kt) | bl_triplet_add(M, z + 1, z + 1, f->kt) ? -1 : 0;
}

/* Quadratic drag on the shroud v of every blade with c_q > 0: a contact
 * against the ground, c = v_s', F = c_q |c| c (law bl_law_quadratic, the
 * coefficient carried as the normal force), after the friction contacts. */
static void drag_contacts(const bl_model *m, bl_system *s)
{
	int c = 2 * m->nfric;
	for (int j = 0; j < m->nblades; j++) {
		if (!(m->blades[j].cq > 0))
			continue;
		bl_contact *D = &s->contacts[c++];
		D->dof_v = s->blades[j].shroud_v;
		D->dof_phi = -1;
		D->dof_e = -1;
		D->arm = 0.0;
		D->normal = m->blades[j].cq;
		D->law = bl_law_quadratic_shared();
		D->blade = j;
		D->element = -1;
		D->side = 'D';
	}
}

/* An elastic contact needs a friction limit N s(0) > 0 to stick with. */
static int bristle_check(const bl_contact *X, const bl_friction_def *f, double FC, int k, bl_err *e)
{
	double s0 = X->law->slide(X->law, 0.0, NULL);
	if (X->normal * s0 > 0)
		return 0;
	if (!(s0 > 0))
		return bl_fail(e, "friction element %d: contact stiffness k_t = %g N/m needs friction: law %s has "
			       "no friction at rest (f_s = 0)", k + 1, f->kt, X->law->name);
	return bl_fail(e, "friction element %d: contact stiffness k_t = %g N/m needs a normal force: N_%c = 0 "
		       "(F_C = F_p + m_e r_e omega0^2 = %g N; set a pull F_p or a speed)", k + 1, f->kt, X->side, FC);
}

/* Contacts A (blade k, arm +r_A) and B (blade k+1, arm -r_B) of element k
 * with the normal forces of (32) under the pull F_C = F_p + m_e r_e omega0^2:
 *   N_A = F_C cos(beta + delta) / sin beta, N_B = F_C cos delta / sin beta. */
static int contacts(const bl_model *m, bl_system *s, double omega0, bl_err *e)
{
	int64_t p = bristle_base(m, s);
	for (int k = 0; k < m->nfric; k++) {
		const bl_friction_def *f = &m->fric[k];
		int b1 = k, b2 = (k + 1) % m->nblades;
		double FC = f->Fp + f->me * f->re * omega0 * omega0;
		bl_contact *A = &s->contacts[2 * k], *B = &s->contacts[2 * k + 1];
		s->laws[k] = f->law;
		A->dof_v = s->blades[b1].shroud_v;
		A->dof_phi = s->blades[b1].shroud_phi;
		A->dof_e = s->element_dof[k];
		A->arm = f->rA;
		A->normal = FC * cos(f->beta + f->delta) / sin(f->beta);
		A->law = &s->laws[k];
		A->blade = b1;
		A->element = k;
		A->side = 'A';
		B->dof_v = s->blades[b2].shroud_v;
		B->dof_phi = s->blades[b2].shroud_phi;
		B->dof_e = s->element_dof[k];
		B->arm = -f->rB;
		B->normal = FC * cos(f->delta) / sin(f->beta);
		B->law = &s->laws[k];
		B->blade = b2;
		B->element = k;
		B->side = 'B';
		if (f->kt > 0) {
			A->kt = B->kt = f->kt;
			A->dof_z = p++;
			B->dof_z = p++;
			if (bristle_check(A, f, FC, k, e) || bristle_check(B, f, FC, k, e))
				return -1;
		}
	}
	drag_contacts(m, s);
	return bl_ground_contacts(m, s, 2 * m->nfric + ndrag(m), m->nfric, p, e);
}

/* Forces on the shroud v of each blade j (0-based), MODEL.md 6:
 *  harmonic  F0 sin(2 pi f t - j sigma), sigma = 2 pi f dtheta / omega0
 *            (blade j lags); the phase given by the user replaces sigma;
 *            at omega0 = 0 without a given phase, sigma = 0 (all in phase).
 *  pulses    delayed by j dt, dt = dtheta / omega0 (or the given delay;
 *            0 at omega0 = 0 without one).
 *  table     the same samples on every blade, or on the one named, no delay. */
static int forces(const bl_model *m, bl_system *s, double omega0, bl_err *e)
{
	const bl_excitation_def *x = &m->exc;
	if (x->kind == BL_EXC_NONE)
		return 0;
	int nf = (x->kind == BL_EXC_TABLE && x->tab_blade >= 0) ? 1 : m->nblades;
	s->forces = calloc((size_t)nf, sizeof *s->forces);
	if (!s->forces)
		return bl_fail(e, "assembly: out of memory");
	double sigma = 0.0, dt = 0.0;
	if (x->phase_given)
		sigma = x->phase;
	else if (omega0 > 0)
		sigma = 2 * M_PI * x->freq * m->pitch / omega0;
	if (x->delay_given)
		dt = x->delay;
	else if (omega0 > 0)
		dt = m->pitch / omega0;
	if (x->kind == BL_EXC_TABLE) {
		s->tabs = malloc(2 * (size_t)x->ntab * sizeof *s->tabs);
		if (!s->tabs)
			return bl_fail(e, "assembly: out of memory");
		memcpy(s->tabs, x->tab_t, (size_t)x->ntab * sizeof *s->tabs);
		memcpy(s->tabs + x->ntab, x->tab_f, (size_t)x->ntab * sizeof *s->tabs);
	}
	for (int k = 0; k < nf; k++) {
		int j = nf == 1 && x->kind == BL_EXC_TABLE ? x->tab_blade : k;
		bl_force *f = &s->forces[k];
		f->dof = s->blades[j].shroud_v;
		f->blade = j;
		f->F0 = x->F0;
		f->t_off = x->t_off;
		switch (x->kind) {
		case BL_EXC_HARMONIC:
			f->kind = BL_FORCE_HARMONIC;
			f->freq = x->freq;
			f->phase = fmod(j * sigma, 2 * M_PI);
			break;
		case BL_EXC_PULSES:
			f->kind = BL_FORCE_PULSES;
			f->period = x->period;
			f->tau = x->tau;
			f->delay = j * dt;
			break;
		default:
			f->kind = BL_FORCE_TABLE;
			f->ntab = x->ntab;
			f->tab_t = s->tabs;
			f->tab_f = s->tabs + x->ntab;
			break;
		}
	}
	s->nforces = nf;
	return 0;
}

static int alloc_parts(const bl_model *m, bl_system *s)
{
	s->nblades = m->nblades;
	s->nelements = m->nfric;
	s->ncontacts = 2 * m->nfric + ndrag(m) + bl_ground_count(m, NULL);
	s->blades = calloc((size_t)m->nblades, sizeof *s->blades);
	s->alpha = calloc((size_t)m->nblades, sizeof *s->alpha);
	s->beta = calloc((size_t)m->nblades, sizeof *s->beta);
	size_t ne = m->nfric ? (size_t)m->nfric : 1;
	s->element_dof = calloc(ne, sizeof *s->element_dof);
	s->contacts = calloc((size_t)s->ncontacts + 1, sizeof *s->contacts);
	s->laws = calloc(ne + (size_t)m->nblades, sizeof *s->laws); /* elements', then ground contacts' */
	return (s->blades && s->alpha && s->beta && s->element_dof && s->contacts && s->laws) ? 0 : -1;
}

/* Assembles M, B, G, K of all blades and elements into triplets, then CSC. */
static int matrices(const bl_model *m, bl_system *s, double omega0, bl_err *e)
{
	int64_t n = s->n, nz = 0;
	for (int j = 0; j < m->nblades; j++)
		nz += 36 * (int64_t)m->blades[j].nel + 8;
	bl_blade_out o = {0};
	int rc = -1;
	o.M = bl_triplet_new(n, n, nz);
	o.K = bl_triplet_new(n, n, 2 * nz + 8 * m->nfric);
	o.G = bl_triplet_new(n, n, omega0 > 0 ? nz : 1);
	o.B = bl_triplet_new(n, n, 2 * nz);
	if (!o.M || !o.K || !o.G || !o.B) {
		bl_fail(e, "assembly: out of memory");
		goto done;
	}
	for (int j = 0; j < m->nblades; j++) {
		int r = blade_damping(m, j, &s->alpha[j], &s->beta[j], e);
		if (r < 0)
			goto done;
		if (r == 1) {
			s->alpha[j] = s->alpha[j - 1];
			s->beta[j] = s->beta[j - 1];
		}
		o.alpha = s->alpha[j];
		o.beta = s->beta[j];
		if (m->blades[j].oscillator) {
			if (bl_oscillator_add(&m->blades[j], s->blades[j].shroud_v, o.M, o.K, o.B)) {
				bl_fail(e, "assembly: out of memory");
				goto done;
			}
			continue;
		}
		bl_blade_def b = m->blades[j];
		b.shroud.m += b.dm;   /* detuning mass: a point mass at the shroud centre */
		if (bl_blade_add(&b, omega0, s->blades[j].first, &o, e))
			goto done;
	}
	int64_t p = bristle_base(m, s);
	for (int k = 0; k < m->nfric; k++) {
		int b2 = (k + 1) % m->nblades;
		if (add_element(o.M, o.K, s->element_dof[k], s->blades[k].shroud_v,
				s->blades[b2].shroud_v, &m->fric[k]) ||
		    (m->fric[k].kt > 0 && add_bristles(o.M, p, &m->fric[k]))) {
			bl_fail(e, "assembly: out of memory");
			goto done;
		}
		if (m->fric[k].kt > 0)
			p += 2;
	}
	if (bl_ground_bristles(m, o.M, p)) {
		bl_fail(e, "assembly: out of memory");
		goto done;
	}
	s->M = bl_csc_from_triplet(o.M);
	s->K = bl_csc_from_triplet(o.K);
	s->G = bl_csc_from_triplet(o.G);
	s->B = bl_csc_from_triplet(o.B);
	if (!s->M || !s->K || !s->G || !s->B) {
		bl_fail(e, "assembly: out of memory");
		goto done;
	}
	rc = 0;
done:
	bl_triplet_free(o.M);
	bl_triplet_free(o.K);
	bl_triplet_free(o.G);
	bl_triplet_free(o.B);
	return rc;
}

bl_system *bl_assemble(const bl_model *m, bl_err *e)
{
	if (bl_model_check(m, e))
		return NULL;
	bl_system *s = calloc(1, sizeof *s);
	if (!s || alloc_parts(m, s)) {
		bl_fail(e, "assembly: out of memory");
		bl_system_free(s);
		return NULL;
	}
	double omega0 = 2.0 * M_PI * m->rpm / 60.0;
	s->omega0 = omega0;
	s->n = layout(m, s);
	if (matrices(m, s, omega0, e) || forces(m, s, omega0, e) || bl_base_forces(m, s, e) ||
	    contacts(m, s, omega0, e)) {
		bl_system_free(s);
		return NULL;
	}
	return s;
}
