/* test_bl_lsq.c: the identification core against independent values:
 *   - signals (bl_signal): a shroud dof, the sensor v + e phi and the
 *     force sum read from a state by their definitions (the dof layout of
 *     bl_system.h, the forces' own values), and the refusals;
 *   - parameters by name (bl_param): set/get round trip, refusals;
 *   - the deep model copy: changing the copy leaves the original as it was;
 *   - the window and the scales of bl_lsq against hand-computed ones;
 *   - the residual of bl_lsq against one computed here from a direct
 *     integration (bl_integrate with our own output callback);
 *   - its Jacobian from CVODES sensitivities against central differences
 *     of the residual function;
 *   - the stop test's floor at rtol (bl_lsq_ftol): a fit that stops no
 *     later and still finds the f_d of a tight fit;
 *   - the reduce=K check (bl_reduce_check) against the interior dof count. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "tlib.h"
#include "bl_lsq.h"
#include "bl_param.h"
#include "bl_friction.h"

#define NT 121          /* record samples, 0 ... 0.012 s */
#define DT 1e-4
static double T[NT];

/* Two blades of 5 elements, one friction element, excited at blade 1. */
static bl_model *rig(void)
{
	bl_err e;
	bl_model *m = bl_model_reference(2, 0, 5, &e);
	m->fric[0].Fp = 10;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15;
	m->exc.freq = 131.65;
	m->exc.phase_given = 1;
	m->exc.phase = M_PI;
	return m;
}

static void test_signals(void)
{
	bl_err e = { "" };
	bl_model *m = rig();
	m->blades[1].sensor_offset = 0.013;
	bl_system *s = bl_assemble(m, &e);
	if (!tlib_check(s != NULL, "signals: assemble", "%s", e.msg))
		return;
	double *q = malloc((size_t)s->n * sizeof *q), *qd = malloc((size_t)s->n * sizeof *qd);
	for (int64_t i = 0; i < s->n; i++)
		q[i] = sin(1.0 + i), qd[i] = cos(2.0 + 3 * i);
	bl_run_info info;
	memset(&info, 0, sizeof info);
	/* blade 2's shroud is its last node: dofs first + 3 (nnodes - 1) + {0, 1, 2} */
	int64_t sv = s->blades[1].first + 3 * (s->blades[1].nnodes - 1), sphi = sv + 2;
	bl_signal g;
	CHECK(bl_signal_parse(s, "v2", &g, &e) == 0 && bl_signal_value(&g, s, 0, q, qd, &info) == q[sv] &&
	      strcmp(g.unit, "m") == 0, "signal v2 is q of blade 2's shroud v");
	CHECK(bl_signal_parse(s, "phidot2", &g, &e) == 0 && bl_signal_value(&g, s, 0, q, qd, &info) == qd[sphi],
	      "signal phidot2 is q' of blade 2's shroud phi");
	double want = q[sv] + 0.013 * q[sphi];
	CHECK(bl_signal_parse(s, "vs2", &g, &e) == 0 && fabs(bl_signal_value(&g, s, 0, q, qd, &info) - want) <= 1e-15,
	      "signal vs2 is v + e phi (e = 0.013 m)");
	CHECK(bl_signal_is_state(&g), "the sensor is a state signal");
	double t = 0.00123, f = 0;
	for (int k = 0; k < s->nforces; k++)
		if (s->forces[k].blade == 0)
			f += bl_force_eval(&s->forces[k], t);
	CHECK(bl_signal_parse(s, "force1", &g, &e) == 0 && bl_signal_value(&g, s, t, q, qd, &info) == f && f != 0,
	      "signal force1 is the sum of blade 1's forces");
	CHECK(!bl_signal_is_state(&g), "a force is not a state signal");
	int rc = bl_signal_parse(s, "v3", &g, &e);
	tlib_check(rc < 0 && strstr(e.msg, "no blade 3 (the model has blades 1 ... 2)"), "signal v3 refused", "%s", e.msg);
	rc = bl_signal_parse(s, "v1_0", &g, &e);
	tlib_check(rc < 0 && strstr(e.msg, "the root is clamped"), "signal v1_0 refused", "%s", e.msg);
	rc = bl_signal_parse(s, "bogus", &g, &e);
	tlib_check(rc < 0 && strstr(e.msg, "unknown signal 'bogus'"), "unknown signal refused", "%s", e.msg);
	free(q), free(qd);
	bl_system_free(s);
	bl_model_free(m);
}

static void test_params(void)
{
	bl_err e = { "" };
	bl_model *m = rig();
	double v = 0;
	CHECK(bl_param_set(m, "fd", 0.25, &e) == 0 && bl_param_get(m, "fd", &v, &e) == 0 && v == 0.25 &&
	      m->fric[0].law.p[1] == 0.25, "param fd: set then get");
	CHECK(bl_param_set(m, "ke", 1234, &e) == 0 && m->fric[0].ke == 1234 && bl_param_get(m, "ke", &v, &e) == 0 &&
	      v == 1234, "param ke: set then get");
	CHECK(bl_param_law_index("cr") == 3 && bl_param_law_index("Fp") == -1, "law indices");
	int rc = bl_param_get(m, "foo", &v, &e);
	tlib_check(rc < 0 && strcmp(e.msg, "unknown parameter 'foo': expected one of fs fd d cr Fp zeta me ke") == 0,
		   "unknown parameter refused", "%s", e.msg);
	rc = bl_param_set(m, "fd", 0.9, &e);   /* f_d > f_s */
	tlib_check(rc < 0 && strncmp(e.msg, "parameter fd = 0.9: ", 20) == 0 && m->fric[0].law.p[1] == 0.25,
		   "fd above fs refused, law kept", "%s", e.msg);
	m->damping.kind = BL_DAMP_NONE;
	rc = bl_param_get(m, "zeta", &v, &e);
	tlib_check(rc < 0 && strstr(e.msg, "not given by a ratio"), "zeta without a ratio refused", "%s", e.msg);
	bl_model_free(m);
}

static void test_copy(void)
{
	bl_err e = { "" };
	bl_model *m = rig();
	double tt[2] = { 0, 1 }, ff[2] = { 3, 4 };
	m->exc.ntab = 2;
	m->exc.tab_t = malloc(sizeof tt), m->exc.tab_f = malloc(sizeof ff);
	memcpy(m->exc.tab_t, tt, sizeof tt), memcpy(m->exc.tab_f, ff, sizeof ff);
	double len0 = m->blades[1].len[2], A0 = m->blades[0].sec[0].A, ke0 = m->fric[0].ke;
	bl_model *c = bl_model_copy(m, &e);
	if (!tlib_check(c != NULL, "copy: made", "%s", e.msg))
		return;
	CHECK(c->blades != m->blades && c->blades[1].len != m->blades[1].len && c->fric != m->fric &&
	      c->exc.tab_f != m->exc.tab_f, "copy: its arrays are its own");
	c->blades[1].len[2] *= 2, c->blades[0].sec[0].A *= 3, c->fric[0].ke = 1, c->exc.tab_f[1] = -1;
	bl_param_set(c, "fs", 0.9, &e);
	CHECK(m->blades[1].len[2] == len0 && m->blades[0].sec[0].A == A0 && m->fric[0].ke == ke0 &&
	      m->exc.tab_f[1] == 4 && m->fric[0].law.p[0] == bl_paper_defaults[0], "copy: the original is unchanged");
	CHECK(c->blades[1].len[2] == 2 * len0 && c->exc.tab_f[0] == 3, "copy: the copy has its values");
	bl_model_free(c);
	bl_model_free(m);
}

/* The record: v2 of the rig at T, by a direct integration at parameters p. */
typedef struct direct { int64_t dof; double v[NT]; } direct;

static int take(void *ctx, double t, const double *q, const double *qd, const bl_run_info *info)
{
	direct *d = ctx;
	(void)t, (void)qd;
	d->v[info->index] = q[d->dof];
	return 0;
}

static int direct_v2(bl_model *m, double fd, const bl_run_opts *base, direct *d)
{
	bl_err e;
	double p[4];
	memcpy(p, m->fric[0].law.p, sizeof p);
	bl_law_paper(&m->fric[0].law, p[0], fd, p[2], p[3], &e);
	bl_system *s = bl_assemble(m, &e);
	bl_law_paper(&m->fric[0].law, p[0], p[1], p[2], p[3], &e);
	bl_run_opts o = *base;
	o.t0 = 0, o.t1 = T[NT - 1], o.tout = T, o.ntout = NT;
	d->dof = s->blades[1].shroud_v;
	bl_run_result r;
	int rc = bl_integrate(s, &o, take, d, &r, &e);
	bl_system_free(s);
	return rc;
}

static void setup(bl_lsq *l, bl_model *m, const char *const *names, int np, bl_fit_param *par, bl_signal *sig,
		  const double *rec)
{
	bl_err e;
	bl_system *s = bl_assemble(m, &e);
	bl_signal_parse(s, "v2", sig, &e);
	bl_system_free(s);
	memset(l, 0, sizeof *l);
	l->m = m, l->np = l->nnamed = np, l->pname = names, l->par = par;
	l->nsig = 1, l->sig = sig, l->t = T, l->ntot = NT, l->rec[0] = rec, l->reduce = -1;
	bl_run_opts_default(&l->o);
	l->o.rtol = 1e-9, l->o.atol = 1e-14;
	bl_lsq_window(T, NT, 0.002, 0.01, &l->i0, &l->nw);
}

static void test_resid_jac(void)
{
	bl_err e = { "" };
	bl_model *m = rig();
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.rtol = 1e-9, o.atol = 1e-14;
	direct *rec = calloc(1, sizeof *rec), *at = calloc(1, sizeof *at);
	if (direct_v2(m, 0.3, &o, rec) || direct_v2(m, 0.33, &o, at)) {
		tlib_check(0, "lsq: direct runs", "failed");
		return;
	}
	const char *names[2] = { "fd", "fs" };
	bl_fit_param par[2] = { { 0.33, -INFINITY, INFINITY }, { 0.6, -INFINITY, INFINITY } };
	bl_signal sig;
	bl_lsq l;
	setup(&l, m, names, 2, par, &sig, rec->v);
	CHECK(l.i0 == 20 && l.nw == 81, "lsq: window [0.002, 0.01] s is samples 20 ... 100");
	int bad = -1;
	double sq = 0;
	for (long i = 20; i <= 100; i++)
		sq += rec->v[i] * rec->v[i];
	CHECK(bl_lsq_scale(&l, &bad) == 0 && fabs(l.scale[0] - sqrt(sq / 81)) <= 1e-15 * l.scale[0],
	      "lsq: scale is the record's RMS in the window");
	CHECK(bl_lsq_can_sens(m, 2, names, 1, &sig, 1), "lsq: sensitivities apply to fd fs and v2");
	const char *ke[1] = { "ke" };
	CHECK(!bl_lsq_can_sens(m, 1, ke, 1, &sig, 1), "lsq: but not to ke");
	bl_lsq_init_sens(&l, 2);
	if (!tlib_check(bl_lsq_alloc(&l, &e) == 0, "lsq: alloc", "%s", e.msg))
		return;
	double p[2] = { 0.33, 0.6 }, r[2 * 81], want[81], J[2 * 81], worst = 0, big = 0;
	int rc = bl_lsq_resid(&l, p, r, &e);
	for (int i = 0; i < 81; i++) {
		want[i] = (at->v[20 + i] - rec->v[20 + i]) / l.scale[0];
		worst = fmax(worst, fabs(r[i] - want[i])), big = fmax(big, fabs(want[i]));
	}
	tlib_check(rc == 0 && big > 1e-3 && worst < 1e-6 * big, "lsq: residual equals (sim - rec) / rms by hand",
		   "rc %d (%s), differs by %g of %g", rc, e.msg, worst, big);
	rc = bl_lsq_resid_jac(&l, p, r, J, &e);
	tlib_check(rc == 0 && l.runs == 2 && l.sens_runs == 1, "lsq: one run with sensitivities", "rc %d (%s)", rc, e.msg);
	for (int k = 0; k < 2; k++) {
		double h = 1e-4 * p[k], pp[2] = { p[0], p[1] }, pm[2] = { p[0], p[1] }, rp[81], rm[81];
		pp[k] += h, pm[k] -= h;
		bl_lsq_resid(&l, pp, rp, &e);
		bl_lsq_resid(&l, pm, rm, &e);
		double err = 0, mag = 0;
		for (int i = 0; i < 81; i++) {
			double fd = (rp[i] - rm[i]) / (2 * h);
			err = fmax(err, fabs(fd - J[k * 81 + i])), mag = fmax(mag, fabs(fd));
		}
		char nm[80];
		snprintf(nm, sizeof nm, "lsq: Jacobian column %s by sensitivities = central differences", names[k]);
		tlib_check(mag > 0 && err < 1e-3 * mag, nm, "differs by %g of %g", err, mag);
	}
	/* the mixed Jacobian: fd by sensitivities, fs by central differences */
	double Jm[2 * 81], rr[81];
	bl_lsq_init_sens(&l, 1);
	l.step = 1e-4;
	rc = bl_lsq_jac_mixed(&l, p, rr, Jm, &e);
	double err = 0, mag = 0;
	for (int i = 0; i < 2 * 81; i++)
		err = fmax(err, fabs(Jm[i] - J[i])), mag = fmax(mag, fabs(J[i]));
	tlib_check(rc == 0 && err < 1e-3 * mag, "lsq: mixed Jacobian (sensitivities, differences) = sensitivities",
		   "rc %d (%s), differs by %g of %g", rc, e.msg, err, mag);
	bl_lsq_free(&l);
	free(rec), free(at);
	bl_model_free(m);
}

static void test_reduce_check(void)
{
	bl_err e = { "" };
	bl_model *m = rig();
	bl_system *s = bl_assemble(m, &e);
	int ni = 3 * s->blades[0].nnodes - 3;
	CHECK(bl_reduce_check(s, ni, &e) == 0 && bl_reduce_all(s) == ni, "reduce: K = interior dofs accepted");
	int rc = bl_reduce_check(s, ni + 1, &e);
	char want[200];
	snprintf(want, sizeof want, "got %d; blade 1 has %d interior dofs (%d free nodes, the shroud's 3 dofs stay), "
		 "so K must be 0 ... %d", ni + 1, ni, s->blades[0].nnodes, ni);
	tlib_check(rc < 0 && strcmp(e.msg, want) == 0, "reduce: K above the interior dofs refused", "%s", e.msg);
	rc = bl_reduce_check(s, -1, &e);
	tlib_check(rc < 0 && strstr(e.msg, "must be 0 (static condensation) ... 100000"), "reduce: K < 0 refused", "%s",
		   e.msg);
	bl_system_free(s);
	bl_model_free(m);
}

/* The stop test's floor (bl_lsq_ftol): ftol, not below rtol. The record
 * is a tight direct run with c_r = 0.002 (the model has 0.001, so the fit
 * keeps a misfit, as real ones do). f_d is fitted from 0.33 three times: at
 * rtol 1e-9 and ftol 1e-10 (the reference), and with runs at rtol 1e-4 as
 * diagnose makes them, without and with the floor. With it the fit stops no
 * later (the paths agree up to the stop) and finds the reference's f_d to
 * 1e-3 (the loose runs' own bias is 6e-4 of it). */
static void test_noise_floor(void)
{
	bl_err e = { "" };
	bl_model *m = rig();
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.rtol = 1e-9, o.atol = 1e-14;
	bl_law law0 = m->fric[0].law;
	direct *rec = calloc(1, sizeof *rec);
	double q[4];
	memcpy(q, m->fric[0].law.p, sizeof q);
	q[3] = 0.002;   /* the record's law: the model's leaves a misfit */
	bl_law_paper(&m->fric[0].law, q[0], q[1], q[2], q[3], &e);
	int rc = direct_v2(m, 0.3, &o, rec);
	m->fric[0].law = law0;
	if (!tlib_check(rc == 0, "floor: direct run", "failed"))
		return;
	const char *names[1] = { "fd" };
	bl_signal sig;
	bl_lsq l;
	double fd[3], ss[3];
	long evals[3];
	for (int k = 0; k < 3; k++) {   /* tight reference, loose, loose with the floor */
		bl_fit_param par[1] = { { 0.33, 0, 0.6 } };
		setup(&l, m, names, 1, par, &sig, rec->v);
		if (k > 0)
			l.o.rtol = 1e-4, l.o.atol = 1e-10, l.o.sens_loose = 1;
		int bad;
		bl_lsq_scale(&l, &bad);
		bl_lsq_init_sens(&l, 1);
		if (!tlib_check(bl_lsq_alloc(&l, &e) == 0, "floor: alloc", "%s", e.msg))
			return;
		bl_fit_opts fo;
		bl_fit_opts_default(&fo);
		fo.jac = bl_lsq_jac_mixed;
		fo.ftol = k == 2 ? bl_lsq_ftol(&l, 1e-6) : k ? 1e-6 : 1e-10;
		fo.xtol = k ? 1e-5 : 1e-10;
		bl_fit_result res;
		rc = bl_fit_lm(1, par, (int)l.nw, bl_lsq_resid_cached, &l, &fo, &res, &e);
		tlib_check(rc == 0, "floor: fit", "%s", e.msg);
		fd[k] = par[0].value, evals[k] = res.evals, ss[k] = res.rms;
		bl_fit_result_free(&res);
		bl_lsq_free(&l);
	}
	CHECK(bl_lsq_ftol(&l, 1e-6) == 1e-4 && bl_lsq_ftol(&l, 1e-3) == 1e-3, "floor: ftol, not below rtol");
	printf("# floor: fd %.8g (rms %.6g) in %ld evaluations, without it %.8g (%.6g) in %ld; tight %.8g (%.6g)\n",
	       fd[2], ss[2], evals[2], fd[1], ss[1], evals[1], fd[0], ss[0]);
	tlib_check(evals[2] <= evals[1], "floor: no more evaluations than without", "%ld > %ld", evals[2], evals[1]);
	tlib_check(fabs(fd[2] - fd[0]) < 1e-3 * fd[0], "floor: the fit finds the tight fit's f_d",
		   "%.8g against %.8g", fd[2], fd[0]);
	free(rec);
	bl_model_free(m);
}

int main(void)
{
	for (int i = 0; i < NT; i++)
		T[i] = i * DT;
	test_signals();
	test_params();
	test_copy();
	test_resid_jac();
	test_noise_floor();
	test_reduce_check();
	return tlib_done();
}
