/* test_bl_extension.c: the catalogue of model extensions (bl_extension.h)
 * against independent computations.
 *
 * contact-stiffness: at small force the contact truly sticks and the
 *   quasi-static stiffness seen by the shroud is the hand value below
 *   (k_t in series with the torsion compliance), while the base law (31)
 *   creeps; as k_t grows the response converges (to Coulomb-Stribeck
 *   sticking); the energy balance closes with the bristles' energy in
 *   epot, checked against 1/2 k_t z^2 computed here, and the dissipation
 *   is >= 0 and non-decreasing. (The bristle itself against its analytic
 *   solution, and its Jacobian: test_bl_contact_elastic.c.)
 * detuning-mass: f1 of the detuned blade drops as the Rayleigh quotient says
 *   to first order, delta f / f = -1/2 dm v_s^2 (mass-normalized mode), and
 *   the two blades' modes split.
 * quadratic-damping: a free decay in mode 1 with drag only follows
 *   d(1/A)/dt = 4 c_q omega / (3 pi m_eff), m_eff = 1 / v_s^2 (derivation at
 *   test_quadratic); the energy balance closes.
 * sensor-offset: vsB = vB + e phiB exactly at every sample.
 * Every extension at its off value gives the base model exactly.
 * (The commands extension and extensions: test_sh_ext_cmd.c.)
 */
#include "tlib.h"
#include "bl_extension.h"
#include "bl_friction.h"
#include "bl_integrate.h"
#include "bl_reduce.h"
#include "bl_signal.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NMAX 20001
#define CS_T 0.02   /* task-1 window of the contact-stiffness runs, s */

/* What a run records: v at dof, the largest |slip| of contact 0 and of
 * |velocity| at dof, energy checks. */
typedef struct rec {
	int64_t dof;
	int n;
	double t[NMAX], v[NMAX];
	double slipmax, vdmax;
	int contact;            /* slip of this contact */
	double fric_prev, fric_drop, fric_min, bal_max, scale;
	const bl_system *base;  /* for the potential energy check, or NULL */
	const bl_system *sys;
	double epot_err;
} rec;

/* 1/2 x^T A x over the first A->n entries of x. */
static double quad(const bl_csc *A, const double *x)
{
	double s = 0;
	for (int64_t j = 0; j < A->n; j++)
		for (int64_t p = A->p[j]; p < A->p[j + 1]; p++)
			s += 0.5 * x[A->i[p]] * A->x[p] * x[j];
	return s;
}

/* Energy of the contact bristles, from the definition: 1/2 k_t z^2 with z
 * the velocity of each elastic contact's bristle dof. */
static double spring_energy(const rec *r, const double *qd, double kt)
{
	double E = 0;
	for (int c = 0; c < r->sys->ncontacts; c++) {
		const bl_contact *x = &r->sys->contacts[c];
		if (x->kt > 0)
			E += 0.5 * kt * qd[x->dof_z] * qd[x->dof_z];
	}
	return E;
}

static double g_kt;

static int on_out(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	rec *r = ctx;
	if (r->n < NMAX) {
		r->t[r->n] = t;
		r->v[r->n++] = q[r->dof];
	}
	if (in->ncontacts > r->contact && fabs(in->slip[r->contact]) > r->slipmax)
		r->slipmax = fabs(in->slip[r->contact]);
	r->vdmax = fmax(r->vdmax, fabs(qd[r->dof]));
	const bl_energy *e = &in->energy;
	if (in->index > 0)
		r->fric_drop = fmax(r->fric_drop, r->fric_prev - e->fric);
	r->fric_prev = e->fric;
	r->fric_min = fmin(r->fric_min, e->fric);
	r->bal_max = fmax(r->bal_max, fabs(e->balance));
	r->scale = fmax(r->scale, fmax(fabs(e->work), e->kin + e->pot));
	if (r->base) {
		double want = quad(r->base->K, q) + spring_energy(r, qd, g_kt);
		r->epot_err = fmax(r->epot_err, fabs(e->pot - want) / fmax(fabs(want), 1e-30));
	}
	return 0;
}

static void rec_init(rec *r, int64_t dof)
{
	memset(r, 0, sizeof *r);
	r->dof = dof;
	r->fric_min = INFINITY;
}

static int run(const bl_system *s, double t1, double dt, const double *q0, rec *r, const char *what)
{
	bl_run_opts o;
	bl_run_result res;
	bl_err e = { "" };
	bl_run_opts_default(&o);
	o.rtol = 1e-7;
	o.atol = 1e-12;
	o.t1 = t1;
	o.dt_out = dt;
	o.q0 = q0;
	r->sys = s;
	int rc = bl_integrate(s, &o, on_out, r, &res, &e);
	return tlib_check(rc == 0 && res.status == BL_RUN_DONE, what, "%s", e.msg);
}

static bl_system *build(const bl_model *m, const char *what)
{
	bl_err e = { "" };
	bl_system *s = bl_assemble(m, &e);
	tlib_check(s != NULL, what, "%s", e.msg);
	return s;
}

/* Sets extension name with its defaults and the values given by key. */
static int ext(bl_model *m, const char *name, const char *k1, double v1, const char *k2, double v2)
{
	const bl_extension *x = bl_extension_find(name);
	double p[BL_EXT_MAXP];
	bl_err e = { "" };
	if (!x)
		return tlib_check(0, name, "not in the catalogue");
	bl_extension_defaults(x, p);
	if (k1)
		p[bl_extension_param(x, k1)] = v1;
	if (k2)
		p[bl_extension_param(x, k2)] = v2;
	if (bl_extension_apply(x, m, p, &e))
		return tlib_check(0, name, "apply: %s", e.msg);
	return 1;
}

/* Task 1 of MODEL.md 7 with law (31) of coefficient d. */
static bl_model *task1(double d)
{
	bl_err e;
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 131.65;
	for (int k = 0; k < m->nfric; k++)
		bl_law_paper(&m->fric[k].law, 0.6, 0.3, d, 1e-3, &e);
	return m;
}

/* ---- every extension off is the base model, bit for bit ---- */
static int same_csc(const bl_csc *a, const bl_csc *b)
{
	int64_t nz = a->p[a->n];
	return a->m == b->m && a->n == b->n && nz == b->p[b->n] &&
	       !memcmp(a->p, b->p, (size_t)(a->n + 1) * sizeof *a->p) &&
	       !memcmp(a->i, b->i, (size_t)nz * sizeof *a->i) && !memcmp(a->x, b->x, (size_t)nz * sizeof *a->x);
}

static int same_system(const bl_system *a, const bl_system *b)
{
	if (a->n != b->n || a->ncontacts != b->ncontacts || !same_csc(a->M, b->M) || !same_csc(a->K, b->K) ||
	    !same_csc(a->B, b->B) || !same_csc(a->G, b->G))
		return 0;
	for (int c = 0; c < a->ncontacts; c++) {
		const bl_contact *x = &a->contacts[c], *y = &b->contacts[c];
		if (x->dof_v != y->dof_v || x->dof_phi != y->dof_phi || x->dof_e != y->dof_e || x->arm != y->arm ||
		    x->normal != y->normal || memcmp(x->law->p, y->law->p, sizeof x->law->p))
			return 0;
	}
	return 1;
}

static void test_off_is_base(void)
{
	static const char *const prim[] = { "kt", "dm", "cq", "e" };
	bl_model *m0 = task1(2.0);
	bl_system *s0 = build(m0, "off: base assembles");
	static rec r0, r1;
	rec_init(&r0, s0->blades[1].shroud_v);
	run(s0, 0.01, 1e-4, NULL, &r0, "off: base runs");
	for (int i = 0; i < bl_extension_count(); i++) {
		const bl_extension *x = bl_extension_at(i);
		if (x->core)
			continue;
		char nm[128];
		bl_model *m = task1(2.0);
		ext(m, x->name, prim[i], 0.0, NULL, 0);
		snprintf(nm, sizeof nm, "%s at %s = 0: not active, the base model's matrices and contacts bit for bit",
			 x->name, prim[i]);
		bl_system *s = build(m, x->name);
		CHECK(s && !x->active(m) && same_system(s, s0), nm);
		/* and on: the system differs (so the comparison can fail) */
		ext(m, x->name, NULL, 0, NULL, 0);
		bl_system *s2 = build(m, x->name);
		snprintf(nm, sizeof nm, "%s at its default: active%s", x->name,
			 strcmp(x->name, "sensor-offset") ? ", the system differs" : " (no change to the dynamics)");
		CHECK(s2 && x->active(m) && (same_system(s2, s0) == !strcmp(x->name, "sensor-offset")), nm);
		x->remove(m);
		bl_system *s3 = build(m, x->name);
		snprintf(nm, sizeof nm, "%s removed: the base model again", x->name);
		CHECK(s3 && !x->active(m) && same_system(s3, s0), nm);
		if (i == 0 && s) {
			rec_init(&r1, s->blades[1].shroud_v);
			run(s, 0.01, 1e-4, NULL, &r1, "off: kt = 0 runs");
			CHECK(r1.n == r0.n && !memcmp(r1.v, r0.v, (size_t)r0.n * sizeof r0.v[0]),
			      "contact-stiffness at kt = 0: task 1 over 0.01 s, v2 identical at every sample");
		}
		bl_system_free(s);
		bl_system_free(s2);
		bl_system_free(s3);
		bl_model_free(m);
	}
	bl_system_free(s0);
	bl_model_free(m0);
}

/* ---- refused values name the range ---- */
static void test_refused(void)
{
	bl_model *m = task1(2.0);
	const bl_extension *x = bl_extension_find("contact-stiffness");
	double p[BL_EXT_MAXP];
	bl_err e = { "" };
	bl_extension_defaults(x, p);
	p[0] = -1;
	CHECK(bl_extension_apply(x, m, p, &e) < 0 && strstr(e.msg, "kt = -1") && strstr(e.msg, "(0, 1e+10]"),
	      "contact-stiffness kt = -1 refused with the range");
	bl_extension_defaults(x, p);
	p[1] = 2;
	CHECK(bl_extension_apply(x, m, p, &e) < 0 && strstr(e.msg, "1 ... 1") && !x->active(m),
	      "contact-stiffness on element 2 of a couple refused, the model unchanged");
	x = bl_extension_find("detuning-mass");
	bl_extension_defaults(x, p);
	p[0] = -0.3;
	CHECK(bl_extension_apply(x, m, p, &e) < 0 && strstr(e.msg, "-0.23197") && !x->active(m),
	      "detuning-mass dm = -0.3 kg refused (m_s + dm < 0), the model unchanged");
	CHECK(bl_extension_find("friction-parameters") && bl_extension_find("friction-parameters")->core &&
	      !bl_extension_find("nonsense"), "catalogue: friction-parameters listed as the base model's own");
	bl_model_free(m);
}

/* ---- contact-stiffness ---- */
/* max |v2 - v2 of b| / peak over the window of b, for k_t. */
static double cs_error(const rec *b, bl_model *m, double kt, rec *r, const char *what)
{
	ext(m, "contact-stiffness", "kt", kt, NULL, 0);
	bl_system *s = build(m, what);
	if (!s)
		return NAN;
	rec_init(r, s->blades[1].shroud_v);
	run(s, b->t[b->n - 1], 1e-4, NULL, r, what);
	double err = 0, pk = 0;
	for (int i = 0; i < b->n && i < r->n; i++) {
		err = fmax(err, fabs(r->v[i] - b->v[i]));
		pk = fmax(pk, fabs(b->v[i]));
	}
	bl_system_free(s);
	return err / pk;
}

/* k_t -> infinity: the bristle's deflection g / k_t goes to 0 and the
 * contact to Coulomb-Stribeck sticking (not the base model, whose (31) is
 * a damper below c_r, though task 1 slips so much that the two are close).
 * The error of a finite k_t has two parts: a sticking bristle deflects by
 * F / k_t (first order in 1 / k_t), and after each change between stick
 * and slip the contact rings on the bristle at omega = sqrt(k_t / m) with
 * a displacement of order dv / omega (order 1/2). The second dominates, so
 * the successive differences e_k between decades of k_t fall per decade by
 * sqrt(10) = 3.16, and by no more than 10 (the first part is always there).
 * Allowing 25 % for k_t = 1e6 not yet being asymptotic, the ratio
 * e_0 / e_1 must lie in [sqrt(10) / 1.25, 10 * 1.25]. With that factor q
 * the differences form a geometric tail, so the distance from k_t = 1e8 to
 * the limit is at most e_1 / (q - 1) with q at its lower bound: it must be
 * under 1 % of the peak. The first difference must be visible (> 0.1 %), or
 * k_t would not be in the model at all; and the base model, which differs
 * from sticking only in the brief stick phases of task 1 (slips of m/s),
 * stays within 10 % of the peak of k_t = 1e6. */
#define CS_QMIN (3.16227766 / 1.25) /* slowest fall per decade, order 1/2 */
#define CS_QMAX (10.0 * 1.25)       /* fastest fall per decade, order 1 */
static void test_cs_converge(void)
{
	static rec b, r, r0;
	double kt = 1e6, err[2];
	bl_model *m = task1(2.0);
	bl_system *s0 = build(m, "contact-stiffness: base assembles");
	rec_init(&r0, s0->blades[1].shroud_v);
	run(s0, CS_T, 1e-4, NULL, &r0, "contact-stiffness: base task 1 runs");
	ext(m, "contact-stiffness", "kt", kt, NULL, 0);
	bl_system *s = build(m, "contact-stiffness: assembles");
	rec_init(&b, s->blades[1].shroud_v);
	run(s, CS_T, 1e-4, NULL, &b, "contact-stiffness: task 1 runs");
	bl_system_free(s);
	double ebase = cs_error(&r0, m, kt, &r, "contact-stiffness: task 1 runs");
	for (int k = 0; k < 2; k++) {
		kt *= 10;
		err[k] = cs_error(&b, m, kt, &r, "contact-stiffness: task 1 runs");
		memcpy(&b, &r, sizeof b);
	}
	double q = err[0] / err[1], tail = err[1] / (CS_QMIN - 1);
	printf("# contact-stiffness, task 1 over %g s: max |dv2| / peak between k_t 1e6 -> 1e7 %.3g, 1e7 -> 1e8 %.3g "
	       "(ratio %.3g, sqrt(10) = 3.16); from 1e8 to the limit <= %.3g; 1e6 against the base model %.3g\n",
	       CS_T, err[0], err[1], q, tail, ebase);
	tlib_check(err[0] > 1e-3, "contact-stiffness: k_t = 1e6 -> 1e7 changes v2 (> 0.1 % of the peak)", "%.3g",
		   err[0]);
	tlib_check(q >= CS_QMIN && q <= CS_QMAX,
		   "contact-stiffness: v2 converges as k_t grows, the differences falling per decade by a factor in "
		   "[sqrt(10) / 1.25, 12.5] (order 1/2 to 1)", "ratio %.3g (%.3g, %.3g)", q, err[0], err[1]);
	tlib_check(tail < 0.01, "contact-stiffness: k_t = 1e8 is within 1 % of the peak of the limit (geometric tail)",
		   "tail bound %.3g", tail);
	tlib_check(ebase < 0.1, "contact-stiffness: k_t = 1e6 within 10 % of the base model's peak (task 1 slips)",
		   "%.3g", ebase);
	bl_system_free(s0);
	bl_model_free(m);
}

/* The bristles in the rest of the core: modal analysis leaves them out
 * (the contacts are not in it), so the modes are the base model's, bit for
 * bit, with their shapes 0 on the bristle dofs; the Craig-Bampton reduction
 * keeps them as they are, and its task-1 response follows the full model's
 * as closely as it does without them. */
static void test_cs_modes_reduce(void)
{
	static rec rf, rr;
	bl_err e = { "" };
	bl_model *m = task1(2.0);
	bl_system *s0 = build(m, "bristles: base assembles");
	ext(m, "contact-stiffness", "kt", 1e5, NULL, 0);
	bl_system *s = build(m, "bristles: assembles");
	if (!s0 || !s)
		return;
	bl_modes *a = bl_modal(s0, 6, 1, &e), *b = bl_modal(s, 6, 1, &e);
	int same = a && b && a->n == b->n && b->ndof == s->n;
	for (int k = 0; same && k < a->n; k++) {
		same &= a->freq_hz[k] == b->freq_hz[k];
		same &= b->shapes[(size_t)k * s->n + s->contacts[0].dof_z] == 0;
	}
	CHECK(same, "bristles: the gyroscopic modes are the base model's (no 0 Hz bristle modes), shapes 0 on z");
	bl_modes_free(a);
	bl_modes_free(b);
	bl_reduction *red = bl_reduce(s, 6, &e);
	const bl_system *rs = red ? bl_reduction_system(red) : NULL;
	if (!tlib_check(rs != NULL, "bristles: the reduction builds", "%s", e.msg))
		return;
	CHECK(rs->contacts[0].kt == 1e5 && rs->contacts[0].dof_z == bl_reduction_map(red, s->contacts[0].dof_z) &&
	      rs->contacts[1].dof_z >= 0, "bristles: the reduction keeps them, mapped");
	rec_init(&rf, s->blades[1].shroud_v);
	rec_init(&rr, rs->blades[1].shroud_v);
	run(s, CS_T, 1e-4, NULL, &rf, "bristles: full task 1 runs");
	run(rs, CS_T, 1e-4, NULL, &rr, "bristles: reduced task 1 runs");
	double err = 0, pk = 0;
	for (int i = 0; i < rf.n && i < rr.n; i++)
		err = fmax(err, fabs(rf.v[i] - rr.v[i])), pk = fmax(pk, fabs(rf.v[i]));
	printf("# bristles: task 1 over %g s, 6 modes per blade (%lld states against %lld) against the full model: "
	       "max |dv2| / peak %.3g\n", CS_T, (long long)rs->n, (long long)s->n, err / pk);
	tlib_check(rr.n == rf.n && err < 0.01 * pk, "bristles: the reduced model (6 modes) follows the full one within 1 %",
		   "%.3g of the peak", err / pk);
	bl_reduction_free(red);
	bl_system_free(s);
	bl_system_free(s0);
	bl_model_free(m);
}

/* Energy: the spring's energy is in epot (checked against its definition
 * at every output), the balance closes, friction dissipation >= 0 and
 * non-decreasing. */
static void test_cs_energy(void)
{
	static rec r;
	bl_model *m = task1(2.0);
	bl_system *s0 = build(m, "contact-stiffness energy: base assembles");
	g_kt = 1e5;
	ext(m, "contact-stiffness", "kt", g_kt, NULL, 0);
	bl_system *s = build(m, "contact-stiffness energy: assembles");
	if (!s0 || !s)
		return;
	CHECK(s->n == s0->n + 2 && s->contacts[0].dof_z == s0->n && s->contacts[1].dof_z == s0->n + 1 &&
	      s->contacts[0].kt == g_kt && s->contacts[0].dof_v == s0->contacts[0].dof_v &&
	      s->contacts[1].dof_phi == s0->contacts[1].dof_phi && s->contacts[0].dof_e == s0->element_dof[0] &&
	      bl_csc_get(s->M, s0->n, s0->n) == g_kt && bl_csc_get(s->K, s0->n, s0->n) == 0,
	      "contact-stiffness: bristles z_A, z_B after every base dof (mass k_t, no stiffness), contacts in place");
	rec_init(&r, s->blades[1].shroud_v);
	r.base = s0;
	run(s, 0.02, 1e-4, NULL, &r, "contact-stiffness energy: task 1 runs");
	printf("# contact-stiffness energy: epot vs 1/2 q^T K0 q + 1/2 k_t z^2: max rel %.3g; balance %.3g of %.3g; "
	       "friction %.4g J, largest drop %.3g, min %.3g\n",
	       r.epot_err, r.bal_max, r.scale, r.fric_prev, r.fric_drop, r.fric_min);
	tlib_check(r.epot_err < 1e-9, "contact-stiffness: epot = base 1/2 q^T K q + 1/2 k_t z^2 at every output",
		   "max rel error %.3g", r.epot_err);
	/* the balance closes to the integration's error (rtol 1e-7 over some 10^4
	   steps): 1.0e-6 of the work with the reference BLAS, 1.01e-6 with OpenBLAS,
	   whose rounding in the damping's eigenproblem moves the step sequence */
	tlib_check(r.bal_max < 1e-5 * r.scale, "contact-stiffness: the energy balance closes (bristle energy in epot)",
		   "balance %.3g of %.3g", r.bal_max, r.scale);
	tlib_check(r.fric_min >= 0 && r.fric_drop <= 1e-12 * r.scale && r.fric_prev > 0,
		   "contact-stiffness: friction dissipation >= 0 and non-decreasing",
		   "min %.3g, largest drop %.3g", r.fric_min, r.fric_drop);
	bl_system_free(s);
	bl_system_free(s0);
	bl_model_free(m);
}

/* True stick and its stiffness. The couple at rest, F_p = 10 N, law (31)
 * as in the reference, opposite forces F0 sin(2 pi f t) on the two shrouds
 * at f = 0.5 Hz, small (F0 = 0.01 N: the contact force stays far below the
 * friction limit N f_s ~ 9 N, so the bristle is elastic, |k_t z| / g <
 * 1e-3). By antisymmetry v_e stays at 0 and each shroud sees,
 * quasi-statically, its cantilever k_b = 3 E J_z / L^3, the spring k_e,
 * and the stuck contact: k_t in series with the torsion compliance
 * arm^2 / k_phi (k_phi = G J_k / L; the contact point is v + arm phi):
 *   K = k_b + k_e + 1 / (1 / k_t + r_A^2 / k_phi).
 * The base model's (31) is a damper c_v = N F_r / c_r below c_r and holds
 * no force at rest: slower loading lets it creep towards k_b + k_e. */
static double stick_k(bl_model *m, double freq, double kt, rec *r, const char *what)
{
	double F0 = 0.01;
	m->exc.F0 = F0;
	m->exc.freq = freq;
	if (kt > 0)
		ext(m, "contact-stiffness", "kt", kt, NULL, 0);
	else
		bl_extension_find("contact-stiffness")->remove(m);
	bl_system *s = build(m, what);
	if (!s)
		return NAN;
	rec_init(r, s->blades[0].shroud_v);
	run(s, 0.25 / freq, 1e-3 / freq, NULL, r, what);
	bl_system_free(s);
	return F0 / r->v[r->n - 1];
}

static void test_cs_stick(void)
{
	static rec r;
	bl_err e;
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	double kt = 1e5;
	m->fric[0].Fp = 10.0;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.phase_given = 1;
	m->exc.phase = M_PI;
	const bl_blade_def *bd = &m->blades[0];
	double L = 0.2, EJ = bd->mat.E * bd->sec[0].Jz, G = bd->mat.E / (2 * (1 + bd->mat.nu));
	double kb = 3 * EJ / (L * L * L), kphi = G * bd->sec[0].Jk / L, rA = m->fric[0].rA, ke = m->fric[0].ke;
	double K = kb + ke + 1.0 / (1.0 / kt + rA * rA / kphi);
	double k1 = stick_k(m, 0.5, kt, &r, "stick: 0.5 Hz runs");
	double k2 = stick_k(m, 0.05, kt, &r, "stick: 0.05 Hz runs");
	double b1 = stick_k(m, 0.5, 0, &r, "stick: base at 0.5 Hz runs");
	double b2 = stick_k(m, 0.05, 0, &r, "stick: base at 0.05 Hz runs");
	printf("# stick: stiffness seen by shroud 1 at the force peak: k_t %.3g: %.6g N/m at 0.5 Hz, %.6g at 0.05 Hz; "
	       "hand value %.6g (k_b %.6g, k_e %.6g, k_t in series with r^2/k_phi = %.6g); base (31): %.6g, %.6g "
	       "(k_b + k_e = %.6g)\n", kt, k1, k2, K, kb, ke, rA * rA / kphi, b1, b2, kb + ke);
	tlib_close(k1, K, 3e-3, 0, "contact-stiffness: quasi-static stick stiffness = k_b + k_e + (1/k_t + r^2/k_phi)^-1");
	tlib_close(k2, K, 3e-3, 0, "contact-stiffness: the contact holds its force at 10 times slower loading (true stick)");
	tlib_check(b2 < b1 && fabs(b2 - (kb + ke)) < 0.3 * (K - kb - ke),
		   "stick: the base law (31) creeps, towards k_b + k_e as the loading slows (so the check can fail)",
		   "base %.6g at 0.5 Hz, %.6g at 0.05 Hz", b1, b2);
	bl_model_free(m);
}

/* ---- detuning-mass ---- */
/* Lowest nm frequencies of m. */
static int freqs(const bl_model *m, int nm, double *f, double *vs2)
{
	bl_err e = { "" };
	bl_system *s = build(m, "detuning: assembles");
	if (!s)
		return -1;
	bl_modes *md = bl_modal(s, nm, 0, &e);
	if (!tlib_check(md != NULL, "detuning: modal analysis", "%s", e.msg)) {
		bl_system_free(s);
		return -1;
	}
	for (int k = 0; k < nm; k++)
		f[k] = md->freq_hz[k];
	if (vs2) {
		double v = md->shapes[s->blades[0].shroud_v];
		*vs2 = v * v;
	}
	bl_modes_free(md);
	bl_system_free(s);
	return 0;
}

static void test_detuning(void)
{
	bl_err e;
	double dm = 0.002, f1, vs2, f[2], fc0[2], fc[2];
	bl_model *one = bl_model_reference(1, 0, 5, &e);
	if (freqs(one, 1, &f1, &vs2))
		return;
	/* Rayleigh: omega^2 = phi^T K phi / phi^T M phi; M += dm e_v e_v^T at
	 * the shroud gives d(omega^2)/omega^2 = -dm v_s^2 (phi^T M phi = 1), so
	 * delta f / f = -1/2 dm v_s^2 to first order. */
	double pred = f1 * (1 - 0.5 * dm * vs2);
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	m->nfric = 0;   /* uncoupled blades: the tuned pair is degenerate */
	ext(m, "detuning-mass", "dm", dm, "blade", 2);
	if (freqs(m, 2, f, NULL))
		return;
	printf("# detuning dm = %g kg on blade 2: f1 %.8g Hz, v_s^2 %.5g 1/kg; detuned %.8g Hz, first-order %.8g, "
	       "tuned blade %.10g\n", dm, f1, vs2, f[0], pred, f[1]);
	tlib_check(fabs(f[0] - pred) < 0.02 * (f1 - pred) && f[0] < f1,
		   "detuning-mass: f1 of the detuned blade drops by -1/2 dm v_s^2 f1 (Rayleigh, first order, within 2 %)",
		   "got %.10g, predicted %.10g, drop %.4g", f[0], pred, f1 - pred);
	tlib_close(f[1], f1, 1e-9, 0, "detuning-mass: the tuned blade keeps f1 (the pair splits by the detuning)");
	/* coupled by the element's springs: the tuned pair is already split by
	 * k_e; detuning widens the split */
	bl_model *c = bl_model_reference(2, 0, 5, &e);
	double g0[4], g[4];
	if (freqs(c, 4, g0, NULL))
		return;
	ext(c, "detuning-mass", "dm", dm, "blade", 2);
	if (freqs(c, 4, g, NULL))
		return;
	printf("# coupled: tuned %.8g %.8g %.8g %.8g, detuned %.8g %.8g %.8g %.8g\n", g0[0], g0[1], g0[2], g0[3], g[0], g[1], g[2], g[3]);
	/* mode 1 is the element's own (96 Hz); 2 and 3 are the blades' pair */
	fc0[0] = g0[1], fc0[1] = g0[2], fc[0] = g[1], fc[1] = g[2];
	printf("# coupled couple: tuned split %.5g Hz, detuned split %.5g Hz\n", fc0[1] - fc0[0], fc[1] - fc[0]);
	tlib_check(fc[1] - fc[0] > fc0[1] - fc0[0] && fc[0] < fc0[0],
		   "detuning-mass: the coupled pair's modes split further apart",
		   "tuned %.5g, detuned %.5g", fc0[1] - fc0[0], fc[1] - fc[0]);
	bl_model_free(c);
	bl_model_free(m);
	bl_model_free(one);
}

/* ---- quadratic-damping ----
 * One mode, x = A cos(omega t): energy E = 1/2 m omega^2 A^2; the drag
 * F = -c_q |x'| x' removes per period
 *   int_0^T c_q |x'|^3 dt = c_q A^3 omega^2 int_0^2pi |sin|^3 = (8/3) c_q A^3 omega^2,
 * so dE/dt = (4 / 3 pi) c_q omega^3 A^3 = m omega^2 A dA/dt, i.e.
 *   d(1/A)/dt = 4 c_q omega / (3 pi m):
 * 1/A grows linearly (viscous damping would make ln A linear). Here A is
 * the amplitude of the shroud's v and m = m_eff = 1 / v_s^2 for the
 * mass-normalized mode 1 of the blade (drag c_q v_s^3 on the modal
 * coordinate). */
static void test_quadratic(void)
{
	static rec r;
	bl_err e = { "" };
	double cq = 4.0, A0 = 1e-3;
	bl_model *m = bl_model_reference(1, 0, 5, &e);
	m->damping.kind = BL_DAMP_NONE;
	bl_system *s0 = build(m, "drag: base assembles");
	bl_modes *md = s0 ? bl_modal(s0, 1, 0, &e) : NULL;
	if (!tlib_check(md != NULL, "drag: mode 1", "%s", e.msg))
		return;
	int64_t v = s0->blades[0].shroud_v;
	double vs = md->shapes[v], w = 2 * M_PI * md->freq_hz[0], meff = 1 / (vs * vs);
	double *q0 = malloc((size_t)s0->n * sizeof *q0);
	for (int64_t i = 0; i < s0->n; i++)
		q0[i] = A0 * md->shapes[i] / vs;
	ext(m, "quadratic-damping", "cq", cq, NULL, 0);
	bl_system *s = build(m, "drag: assembles");
	if (!s)
		return;
	CHECK(s->ncontacts == 1 && s->contacts[0].dof_v == v && s->contacts[0].dof_phi < 0 &&
	      s->contacts[0].dof_e < 0 && s->contacts[0].normal == cq && s->n == s0->n,
	      "quadratic-damping: one ground contact on the shroud v, N = c_q, no new dof");
	rec_init(&r, v);
	double T1 = 0.3;
	run(s, T1, 1.0 / (md->freq_hz[0] * 64), q0, &r, "drag: free decay runs");
	/* peaks of |v| (parabola through three samples), then 1/A against t */
	double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
	int np = 0;
	for (int i = 1; i + 1 < r.n; i++) {
		double a = fabs(r.v[i - 1]), b = fabs(r.v[i]), c = fabs(r.v[i + 1]);
		if (!(b >= a && b > c) || r.v[i - 1] * r.v[i + 1] <= 0)
			continue;
		double den = a - 2 * b + c, off = den != 0 ? 0.5 * (a - c) / den : 0;
		double pk = b - 0.25 * (a - c) * off, t = r.t[i] + off * (r.t[1] - r.t[0]), y = 1 / pk;
		sx += t, sy += y, sxx += t * t, sxy += t * y, syy += y * y;
		np++;
	}
	double slope = (np * sxy - sx * sy) / (np * sxx - sx * sx);
	double rr = (np * sxy - sx * sy) / sqrt((np * sxx - sx * sx) * (np * syy - sy * sy));
	double want = 4 * cq * w / (3 * M_PI * meff);
	printf("# drag c_q %g kg/m, f1 %.6g Hz, m_eff %.5g kg: %d peaks, A %.4g -> %.4g m, d(1/A)/dt %.6g 1/(m s), "
	       "analytic %.6g, correlation %.8f; balance %.3g of %.3g, drag dissipation (fric) %.5g J\n",
	       cq, md->freq_hz[0], meff, np, A0, 1 / (sy / np + slope * (T1 - sx / np)), slope, want, rr, r.bal_max,
	       r.scale, r.fric_prev);
	tlib_close(slope, want, 0.02, 0, "quadratic-damping: d(1/A)/dt = 4 c_q omega / (3 pi m_eff) (within 2 %)");
	tlib_check(rr > 0.9999 && np > 60, "quadratic-damping: 1/A grows linearly in time (correlation > 0.9999)",
		   "correlation %.8f over %d peaks", rr, np);
	tlib_check(r.bal_max < 1e-5 * r.scale && r.fric_min >= 0 && r.fric_drop <= 1e-12 * r.scale &&
		   r.fric_prev > 0.3 * r.scale,
		   "quadratic-damping: energy balance closes, the drag's dissipation (under fric) >= 0, non-decreasing",
		   "balance %.3g of %.3g, fric %.3g", r.bal_max, r.scale, r.fric_prev);
	free(q0);
	bl_modes_free(md);
	bl_system_free(s);
	bl_system_free(s0);
	bl_model_free(m);
}

/* ---- sensor-offset: the signal vsB through the core's signal code ---- */
typedef struct sens {
	bl_signal vs, v;
	const bl_system *sys;
	double e;
	long n, bad, bad0;
	double phimax;
} sens;

static int on_sens(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	sens *c = ctx;
	const bl_blade_dofs *b = &c->sys->blades[1];
	double vs = bl_signal_value(&c->vs, c->sys, t, q, qd, in);
	c->bad += vs != q[b->shroud_v] + c->e * q[b->shroud_phi];
	c->phimax = fmax(c->phimax, fabs(c->e * q[b->shroud_phi]));
	c->n++;
	return 0;
}

static void test_sensor(void)
{
	static const double es[2] = { 0.0, 0.01 };
	for (int k = 0; k < 2; k++) {
		sens c = { .e = es[k] };
		bl_model *m = task1(2.0);
		ext(m, "sensor-offset", "e", es[k], "blade", 2);
		bl_system *s = build(m, "sensor: assembles");
		if (!s)
			continue;
		c.sys = s;
		bl_err pe = { "" };
		CHECK(bl_signal_parse(s, "vs2", &c.vs, &pe) == 0 && !strcmp(c.vs.unit, "m"), "sensor: vs2 is a signal in m");
		bl_run_opts o;
		bl_run_result res;
		bl_err e = { "" };
		bl_run_opts_default(&o);
		o.t1 = 0.01;
		o.dt_out = 1e-4;
		bl_integrate(s, &o, on_sens, &c, &res, &e);
		char nm[128];
		snprintf(nm, sizeof nm, "sensor-offset e = %g m: vs2 = v2 + e phi2 exactly at all %ld samples", es[k], c.n);
		tlib_check(c.n == 101 && c.bad == 0 && (k == 0 || c.phimax > 0), nm, "%ld of %ld differ", c.bad, c.n);
		bl_system_free(s);
		bl_model_free(m);
	}
}

int main(void)
{
	test_off_is_base();
	test_refused();
	test_sensor();
	test_detuning();
	test_quadratic();
	test_cs_energy();
	test_cs_stick();
	test_cs_converge();
	test_cs_modes_reduce();
	return tlib_done();
}
