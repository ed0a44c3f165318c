/* bench_task1.c: task 1 of MODEL.md section 7 (the couple, harmonic 15 N at
 * 131.65 Hz, sigma = pi at 263.3 rpm, 1 s) with BDF and BS23 against a
 * tight-tolerance reference, with and without kink events; peak amplitudes
 * and slips for d = 2, d = 50 and without friction; and 1 s of a 60-blade
 * ring with 5 and 20 elements per blade. Prints "name: value" lines, every
 * value measured in this run. BENCH_RING_T1 shortens the ring runs.
 *
 * Lines without "cb" are the FULL finite-element model (the targets are
 * about it). Lines task1_cbK_* and ring60_eN_cbK_* are the Craig-Bampton
 * reduced model (bl_reduce.h, K fixed-interface modes per blade); their
 * errors are measured against the FULL model's tight reference, so they
 * include the truncation error of the reduction. Wall times of the task-1
 * and cb lines are the minimum of BENCH_REPEAT runs (default 3), those of
 * the full ring of BENCH_RING_REPEAT (default 1).
 *
 * Also: task1_default_* (a plain run: the shell's defaults), the tight
 * reference's own error (task1_ref_err_est: against the same at a 10x
 * tighter rtol), the cost of one evaluation on states of a run (rhs_ns,
 * jac_ns: one Newton setup, newton_solve_ns; _reduced for reduce=6), and
 * where the steps go (bench_where): steps, wall time and error-test
 * failures by the contacts' state at the step, and the state components
 * that limit the error test most often. */
#include "bl_model.h"
#include "bl_integrate.h"
#include "bl_friction.h"
#include "bl_reduce.h"
#include "solve/bl_step.h"   /* bench-only: the stepper, stepped here (bench_where) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define NS 10001          /* v2 sampled at 10 kHz over 1 s */

typedef struct {
	int64_t dof;
	int n;
	double *v;
	double peak_late;     /* max |v2| over [0.8, 1] s */
	double slip_late;     /* max |c| over [0.8, 1] s, all contacts */
	double slip_max;
} rec;

static int on_out(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	rec *r = ctx;
	(void)qd;
	if (r->v && r->n < NS) r->v[r->n] = q[r->dof];
	r->n++;
	double sl = 0;
	for (int k = 0; k < in->ncontacts; k++) sl = fmax(sl, fabs(in->slip[k]));
	r->slip_max = fmax(r->slip_max, sl);
	if (t >= 0.8 - 1e-12) {
		r->peak_late = fmax(r->peak_late, fabs(q[r->dof]));
		r->slip_late = fmax(r->slip_late, sl);
	}
	return 0;
}

/* d < 0: without friction (f_s = f_d = 0, element kept) */
static bl_system *build(int nblades, int ring, int nel, double d)
{
	bl_err e;
	bl_model *m = bl_model_reference(nblades, ring, nel, &e);
	if (!m) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	m->rpm = 263.3;
	m->exc.kind = BL_EXC_HARMONIC;
	m->exc.F0 = 15.0;
	m->exc.freq = 131.65;
	m->exc.phase_given = 0;
	for (int k = 0; k < m->nfric; k++)
		if (bl_law_paper(&m->fric[k].law, d < 0 ? 0.0 : 0.6, d < 0 ? 0.0 : 0.3, d < 0 ? 2.0 : d, 1e-3, &e))
			{ fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	bl_system *s = bl_assemble(m, &e);
	bl_model_free(m);
	if (!s) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	return s;
}

static bl_run_result run(const bl_system *s, bl_method meth, double rtol, double atol, int events,
			 int max_order, double t1, rec *r)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.method = meth; o.rtol = rtol; o.atol = atol; o.events = events;
	o.t1 = t1; o.dt_out = 1e-4;
	o.max_order = max_order;
	bl_run_result res;
	bl_err e;
	if (r) { r->n = 0; r->peak_late = r->slip_late = r->slip_max = 0; }
	if (bl_integrate(s, &o, r ? on_out : NULL, r, &res, &e)) {
		fprintf(stderr, "bench: run failed: %s\n", e.msg);
		exit(1);
	}
	return res;
}

static double rel_err(const rec *a, const rec *ref)
{
	double pk = 0, err = 0;
	int n = a->n < ref->n ? a->n : ref->n;
	if (n > NS) n = NS;
	for (int i = 0; i < n; i++) {
		pk = fmax(pk, fabs(ref->v[i]));
		err = fmax(err, fabs(a->v[i] - ref->v[i]));
	}
	return err / pk;
}

static rec new_rec(const bl_system *s)
{
	rec r;
	memset(&r, 0, sizeof r);
	r.dof = s->blades[1].shroud_v;
	r.v = calloc(NS, sizeof(double));
	return r;
}


/* ---- one evaluation: rhs_ns, jac_ns, newton_solve_ns ----
 * The states are those of a run (every output of the default run), so
 * the contacts' branches are realistic. Each figure is the minimum over
 * NREP_EVAL passes of the mean CPU time of one call over all the states. */
#define NREP_EVAL 7
#define EVAL_GAMMA 1e-5   /* a typical h l_0 of the BDF runs (s^2 scale: h ~ 1e-5 s) */

typedef struct {
	int64_t n2;
	long ns, cap;
	double *t, *y;          /* ns states of 2n */
} states;

static int on_state(void *ctx, double t, const double *q, const double *qd, const bl_run_info *in)
{
	states *st = ctx;
	(void)qd;
	if (st->ns < st->cap) {
		st->t[st->ns] = t;
		memcpy(st->y + st->ns * st->n2, q, (size_t)st->n2 * sizeof(double));  /* qd == q + n */
		st->ns++;
	}
	(void)in;
	return 0;
}

static double now_wall(void)
{
	struct timespec a;
	clock_gettime(CLOCK_MONOTONIC, &a);
	return (double)a.tv_sec + 1e-9 * (double)a.tv_nsec;
}

/* CPU time of this thread, s: the ns figures below are taken on it, so
 * that other processes on a shared machine do not enter them */
static double now_cpu(void)
{
	struct timespec a;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &a);
	return (double)a.tv_sec + 1e-9 * (double)a.tv_nsec;
}

/* ns per call of what (0 rhs, 1 Newton setup, 2 Newton solve) over the states */
static double eval_ns(bl_ode *ode, const states *st, int what, double *w1, double *w2)
{
	bl_err e;
	double best = INFINITY;
	if (what == 2 && bl_ode_newton_setup(ode, EVAL_GAMMA, st->y, &e)) {
		fprintf(stderr, "bench: %s\n", e.msg);
		exit(1);
	}
	for (int rep = 0; rep < NREP_EVAL; rep++) {
		double a = now_cpu();
		for (long k = 0; k < st->ns; k++) {
			const double *y = st->y + k * st->n2;
			int f = what == 0 ? bl_ode_rhs(ode, st->t[k], y, w1)
				: what == 1 ? bl_ode_newton_setup(ode, EVAL_GAMMA, y, &e)
					    : bl_ode_newton_solve(ode, y, w2);
			if (f) { fprintf(stderr, "bench: evaluation %d failed\n", what); exit(1); }
		}
		double dt = (now_cpu() - a) / (double)st->ns;
		if (dt < best) best = dt;
	}
	return 1e9 * best;
}

/* rhs_ns, jac_ns and newton_solve_ns of s (name: "" or "_reduced") on
 * the states of its default run */
static void bench_eval(const bl_system *s, const char *name)
{
	bl_run_opts o;
	bl_run_opts_default(&o);
	o.t1 = 1.0; o.dt_out = 1e-4;
	states st = { 2 * s->n, 0, NS, NULL, NULL };
	st.t = malloc(NS * sizeof(double));
	st.y = malloc((size_t)(NS * st.n2) * sizeof(double));
	double *w1 = malloc((size_t)st.n2 * sizeof(double)), *w2 = malloc((size_t)st.n2 * sizeof(double));
	bl_err e;
	bl_run_result res;
	if (!st.t || !st.y || !w1 || !w2) { fprintf(stderr, "bench: out of memory\n"); exit(1); }
	if (bl_integrate(s, &o, on_state, &st, &res, &e)) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	bl_ode *ode = bl_ode_new(s, &e);
	if (!ode) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	printf("rhs%s_states: %lld\n", name, (long long)st.n2);
	printf("rhs%s_ns: %.0f\n", name, eval_ns(ode, &st, 0, w1, w2));
	printf("jac%s_ns: %.0f\n", name, eval_ns(ode, &st, 1, w1, w2));
	printf("newton_solve%s_ns: %.0f\n", name, eval_ns(ode, &st, 2, w1, w2));
	bl_ode_free(ode);
	free(st.t); free(st.y); free(w1); free(w2);
}

/* ---- where the steps go ----
 * The run is stepped here through the stepper itself (bl_step.h, as
 * bl_integrate does for one smooth piece: task 1 has no force edges), so
 * after every step the contacts' state and the stepper's weighted local
 * error estimate can be read without a hook in the normal run. A step is
 * a crossing if some contact's slip passes a kink of its law between the
 * step's ends, else micro-slip if some contact is in the band |c| < c_r
 * (the largest kink) at either end, else slip. The error-test limit of a
 * step is the component with the largest |local error x weight|. */
enum { ST_SLIP, ST_MICRO, ST_CROSS, ST_NCLASS };
static const char *const st_name[ST_NCLASS] = { "slip", "microslip", "crossing" };

static int step_class(const bl_ode *ode, const double *u0, const double *u1, int *both)
{
	int micro = 0;
	*both = ode->nc > 0;
	for (int k = 0; k < ode->nc; k++) {
		const bli_contact *c = &ode->c[k];
		double a = bli_slip(c, u0), b = bli_slip(c, u1), band = 0;
		for (int j = 0; j < c->law->nkinks; j++) {
			double kv = c->law->kinks[j];
			if ((a - kv) * (b - kv) < 0)
				return ST_CROSS;
			band = fmax(band, fabs(kv));
		}
		int in = fabs(a) < band || fabs(b) < band;
		micro |= in;
		*both &= in;
	}
	return micro ? ST_MICRO : ST_SLIP;
}

/* "u_18_phi_blade2_node1" for state component k; a modal coordinate of
 * the reduction red (NULL: none) by blade, mode and its frequency */
static void comp_name(const bl_system *s, const bl_reduction *red, int64_t k, char *buf, size_t len)
{
	int64_t n = s->n, d = k % n;
	const char *qu = k < n ? "q" : "u";
	for (int b = 0; red && b < s->nblades; b++) {
		int64_t f = bl_reduction_modal_first(red, b);
		int nf, m = (int)(d - f);
		const double *fr = bl_reduction_fi_freq(red, b, &nf);
		if (m >= 0 && m < bl_reduction_nmodes(red, b) && fr && m < nf) {
			snprintf(buf, len, "%s_%lld_blade%d_mode%d_%.0fHz", qu, (long long)d, b + 1, m + 1, fr[m]);
			return;
		}
	}
	static const char *const comp[] = { "v", "psi", "phi" };
	for (int b = 0; b < s->nblades; b++) {
		const bl_blade_dofs *bd = &s->blades[b];
		if (d < bd->first || d >= bd->first + 3 * (int64_t)bd->nnodes)
			continue;
		int node = (int)((d - bd->first) / 3) + 1;
		snprintf(buf, len, "%s_%lld_%s_blade%d_node%d%s", qu, (long long)d, comp[(d - bd->first) % 3],
			 b + 1, node, node == bd->nnodes ? "_shroud" : "");
		return;
	}
	for (int e = 0; e < s->nelements; e++)
		if (s->element_dof[e] == d) {
			snprintf(buf, len, "%s_%lld_ve_element%d", qu, (long long)d, e + 1);
			return;
		}
	snprintf(buf, len, "%s_%lld_modal_coordinate", qu, (long long)d);
}

typedef struct {
	long steps[ST_NCLASS], fails[ST_NCLASS], both_micro;
	double wall[ST_NCLASS];
	long *limit;            /* 2n: steps limited by each component */
} where;

/* steps one smooth piece [0, t1] of s with o, tallying into w */
static void step_all(const bl_system *s, const bl_run_opts *o, where *w)
{
	bl_err e;
	bli_run r;
	memset(&r, 0, sizeof r);
	const bli_stepper *sp = o->method == BL_METHOD_BS23 ? &bli_arkode_stepper : &bli_cvode_stepper;
	for (int k = 0; k < s->nforces; k++)
		if (bl_force_next_edge(&s->forces[k], o->t0) < o->t1) {
			fprintf(stderr, "bench: a force edge inside the run\n");
			exit(1);
		}
	int64_t n2 = 2 * s->n;
	double *y0 = calloc((size_t)n2, sizeof(double)), *u0 = malloc((size_t)s->n * sizeof(double));
	r.ode = bl_ode_new(s, &e);
	r.o = o; r.n = s->n;
	r.atol_v = o->atol_v > 0 ? o->atol_v : 1000.0 * o->atol;
	if (!y0 || !u0 || !r.ode || SUNContext_Create(NULL, &r.ctx) != 0) { fprintf(stderr, "bench: setup\n"); exit(1); }
	r.ode->use_ref = 1;
	r.ode->t_ref = 0.5 * (o->t0 + o->t1);
	if (sp->create(&r, o->t0, y0, &e) || sp->set_stop(&r, o->t1, &e)) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	memset(u0, 0, (size_t)s->n * sizeof(double));
	long fails0 = 0;
	for (;;) {
		double t, a = now_wall();
		int f = sp->step(&r, &t, &e);
		double dt = now_wall() - a;
		if (f == BLI_STEP_FAIL) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
		const double *y = N_VGetArrayPointer(r.y);
		int both, c = step_class(r.ode, u0, y + s->n, &both);
		bl_stats now;
		memset(&now, 0, sizeof now);
		sp->stats(&r, &now);
		w->steps[c]++;
		w->wall[c] += dt;
		w->fails[c] += now.err_test_fails - fails0;
		fails0 = now.err_test_fails;
		w->both_micro += c == ST_MICRO && both;
		int64_t k = sp->worst(&r);
		if (k >= 0 && k < n2) w->limit[k]++;
		memcpy(u0, y + s->n, (size_t)s->n * sizeof(double));
		if (f == BLI_STEP_TSTOP || t >= o->t1) break;
	}
	sp->destroy(&r);
	SUNContext_Free(&r.ctx);
	bl_ode_free(r.ode);
	free(y0); free(u0);
}

/* prints prefix_steps_slip: ... for the run of s with o */
static void bench_where(const bl_system *s, const bl_reduction *red, const bl_run_opts *o, const char *prefix)
{
	where w;
	memset(&w, 0, sizeof w);
	w.limit = calloc((size_t)(2 * s->n), sizeof(long));
	if (!w.limit) { fprintf(stderr, "bench: out of memory\n"); exit(1); }
	step_all(s, o, &w);
	long tot = 0;
	for (int c = 0; c < ST_NCLASS; c++) tot += w.steps[c];
	printf("%s_steps_total: %ld\n", prefix, tot);
	for (int c = 0; c < ST_NCLASS; c++) {
		printf("%s_steps_%s: %ld\n", prefix, st_name[c], w.steps[c]);
		printf("%s_steps_%s_wall_s: %.3f\n", prefix, st_name[c], w.wall[c]);
		printf("%s_steps_%s_err_test_fails: %ld\n", prefix, st_name[c], w.fails[c]);
	}
	printf("%s_steps_microslip_both: %ld\n", prefix, w.both_micro);
	for (int top = 1; top <= 3; top++) {
		int64_t b = -1;
		for (int64_t k = 0; k < 2 * s->n; k++)
			if (w.limit[k] > 0 && (b < 0 || w.limit[k] > w.limit[b])) b = k;
		if (b < 0) break;
		char name[120];
		comp_name(s, red, b, name, sizeof name);
		printf("%s_errtest_limit_%s: %s %.3f\n", prefix, top == 1 ? "top" : top == 2 ? "second" : "third",
		       name, (double)w.limit[b] / (double)(tot > 0 ? tot : 1));
		w.limit[b] = 0;
	}
	free(w.limit);
}

static int repeats(void)
{
	const char *r = getenv("BENCH_REPEAT");
	int n = r ? atoi(r) : 3;
	return n > 0 ? n : 1;
}

/* run() nrep times; the result of the fastest, whose record is kept */
static bl_run_result run_min(const bl_system *s, bl_method meth, double rtol, double atol, int events,
			     int max_order, double t1, rec *r, int nrep)
{
	bl_run_result best = run(s, meth, rtol, atol, events, max_order, t1, r);
	for (int k = 1; k < nrep; k++) {
		bl_run_result x = run(s, meth, rtol, atol, events, max_order, t1, r);
		if (x.wall_s < best.wall_s)
			best = x;
	}
	return best;
}

/* The full ring runs are long: BENCH_RING_REPEAT (default 1) of them. */
static int ring_repeats(void)
{
	const char *r = getenv("BENCH_RING_REPEAT");
	int n = r ? atoi(r) : 1;
	return n > 0 ? n : 1;
}

static bl_reduction *reduce(const bl_system *s, int K, double *wall)
{
	bl_err e;
	struct timespec a, b;
	clock_gettime(CLOCK_MONOTONIC, &a);
	bl_reduction *r = bl_reduce(s, K, &e);
	clock_gettime(CLOCK_MONOTONIC, &b);
	if (!r) { fprintf(stderr, "bench: %s\n", e.msg); exit(1); }
	*wall = (double)(b.tv_sec - a.tv_sec) + 1e-9 * (double)(b.tv_nsec - a.tv_nsec);
	return r;
}

/* Task 1 on the reduced couple: truncation error against K (tight
 * tolerance, so integration error is negligible), then BDF and BS23 at the
 * bench tolerances; K = 6 (the headline) timed as the minimum of nrep. */
static void bench_cb_task1(const bl_system *s, const rec *ref, double rtol, double atol)
{
	int ks[6] = { 2, 3, 4, 6, 8, 12 };
	for (int q = 0; q < 6; q++) {
		int K = ks[q], nrep = repeats();
		double tred;
		bl_reduction *r = reduce(s, K, &tred);
		const bl_system *rs = bl_reduction_system(r);
		rec a = new_rec(rs);
		bl_run_result rt = run(rs, BL_METHOD_BDF, 1e-8, 1e-13, 0, 5, 1.0, &a);
		printf("task1_cb%d_states: %lld\n", K, (long long)(2 * rs->n));
		printf("task1_cb%d_reduce_s: %.4f\n", K, tred);
		printf("task1_cb%d_tight_rel_err_vs_full: %.3g\n", K, rel_err(&a, ref));
		printf("task1_cb%d_tight_steps: %ld\n", K, rt.stats.steps);
		printf("task1_cb%d_peak_v2_d2_m: %.6g\n", K, a.peak_late);
		printf("task1_cb%d_max_slip_d2_late_m_s: %.4g\n", K, a.slip_late);
		bl_run_result rb = run_min(rs, BL_METHOD_BDF, rtol, atol, 0, 0, 1.0, &a, nrep);
		printf("task1_cb%d_bdf_wall_s: %.3f\n", K, rb.wall_s);
		printf("task1_cb%d_bdf_rel_err_vs_full: %.3g\n", K, rel_err(&a, ref));
		printf("task1_cb%d_bdf_steps: %ld\n", K, rb.stats.steps);
		bl_run_result rs3 = run_min(rs, BL_METHOD_BS23, rtol, atol, 0, 0, 1.0, &a, nrep);
		printf("task1_cb%d_bs23_wall_s: %.3f\n", K, rs3.wall_s);
		printf("task1_cb%d_bs23_rel_err_vs_full: %.3g\n", K, rel_err(&a, ref));
		printf("task1_cb%d_bs23_steps: %ld\n", K, rs3.stats.steps);
		printf("task1_cb%d_bs23_rhs_evals: %ld\n", K, rs3.stats.rhs_evals);
		printf("task1_cb%d_bs23_err_test_fails: %ld\n", K, rs3.stats.err_test_fails);
		if (K == 6) {
			printf("task1_cb6_bs23_energy_balance_rel: %.3g\n",
			       fabs(rs3.energy.balance) / fabs(rs3.energy.work));
			bl_run_result x = run_min(rs, BL_METHOD_BDF, rtol, atol, 1, 0, 1.0, &a, nrep);
			printf("task1_cb6_bdf_events_wall_s: %.3f\n", x.wall_s);
			printf("task1_cb6_bdf_events_rel_err_vs_full: %.3g\n", rel_err(&a, ref));
			printf("task1_cb6_bdf_events_steps: %ld\n", x.stats.steps);
			x = run_min(rs, BL_METHOD_BS23, rtol, atol, 1, 0, 1.0, &a, nrep);
			printf("task1_cb6_bs23_events_wall_s: %.3f\n", x.wall_s);
			printf("task1_cb6_bs23_events_rel_err_vs_full: %.3g\n", rel_err(&a, ref));
			printf("task1_cb6_bs23_events_steps: %ld\n", x.stats.steps);
		}
		free(a.v);
		bl_reduction_free(r);
	}
}

/* The ring reduced to K modes per blade, BS23 (and BDF if bdf) at the
 * bench tolerances; v2 compared with the full model's BDF run at the same
 * tolerances (no tight reference for the ring: labelled diff_vs_full_bdf). */
static void bench_cb_ring(const bl_system *sr, int nel, int K, int bdf, const rec *full, double rtol,
			  double atol, double tr)
{
	double tred;
	bl_reduction *r = reduce(sr, K, &tred);
	const bl_system *rs = bl_reduction_system(r);
	rec a = new_rec(rs);
	printf("ring60_e%d_cb%d_states: %lld\n", nel, K, (long long)(2 * rs->n));
	printf("ring60_e%d_cb%d_reduce_s: %.4f\n", nel, K, tred);
	bl_run_result q;
	if (bdf) {
		q = run_min(rs, BL_METHOD_BDF, rtol, atol, 0, 0, tr, &a, repeats());
		printf("ring60_e%d_cb%d_bdf_wall_s: %.3f\n", nel, K, q.wall_s);
		printf("ring60_e%d_cb%d_bdf_steps: %ld\n", nel, K, q.stats.steps);
		printf("ring60_e%d_cb%d_bdf_diff_vs_full_bdf: %.3g\n", nel, K, rel_err(&a, full));
	}
	q = run_min(rs, BL_METHOD_BS23, rtol, atol, 0, 0, tr, &a, repeats());
	printf("ring60_e%d_cb%d_bs23_wall_s: %.3f\n", nel, K, q.wall_s);
	printf("ring60_e%d_cb%d_bs23_steps: %ld\n", nel, K, q.stats.steps);
	printf("ring60_e%d_cb%d_bs23_diff_vs_full_bdf: %.3g\n", nel, K, rel_err(&a, full));
	fflush(stdout);
	free(a.v);
	bl_reduction_free(r);
}

/* The shell's defaults at task 1, what a plain run does (sh_bl_cmd_run.c:
 * BDF, rtol 1e-6, atol 1e-10, order from rtol, events off, dt 1e-4); one
 * evaluation, full and reduced (reduce=6); and where the steps go in the
 * default run, the bench's BDF and the reduced BS23 at (rtol, atol). */
static void bench_default(const bl_system *s, const rec *ref, rec *a, int nrep, double rtol, double atol)
{
	bl_run_opts od;
	bl_run_opts_default(&od);
	od.t1 = 1.0; od.dt_out = 1e-4;
	bl_run_result rd = run_min(s, od.method, od.rtol, od.atol, od.events, od.max_order, 1.0, a, nrep);
	printf("task1_default_wall_s: %.3f\n", rd.wall_s);
	printf("task1_default_rel_err: %.3g\n", rel_err(a, ref));
	printf("task1_default_steps: %ld\n", rd.stats.steps);
	printf("task1_default_rhs_evals: %ld\n", rd.stats.rhs_evals);
	double tcb;
	bl_reduction *r6 = reduce(s, 6, &tcb);
	bench_eval(s, "");
	bench_eval(bl_reduction_system(r6), "_reduced");
	bench_where(s, NULL, &od, "task1");
	bl_run_opts ob = od;
	ob.rtol = rtol; ob.atol = atol;
	bench_where(s, NULL, &ob, "task1_bdf");
	ob.method = BL_METHOD_BS23;
	bench_where(bl_reduction_system(r6), r6, &ob, "task1_cb6_bs23");
	bl_reduction_free(r6);
}

/* task1_best_*: the fastest setting found that reaches rel. err. 1e-4
 * against the tight reference. For each model (full, reduced to K modes a
 * blade) and method, rtol falls from BEST_RTOL0 by factors of 3 until the
 * error is below BEST_ERR; the fastest of those (then timed as the minimum
 * of nrep runs) is the line. atol = rtol * BEST_ATOL_REL (m; velocities
 * 1000 times that, the driver's default). */
#define BEST_ERR 1e-4
#define BEST_RTOL0 1e-3
#define BEST_TRIES 6
#define BEST_ATOL_REL 1e-5
static void bench_best(const bl_system *s, const rec *ref, int nrep)
{
	int ks[4] = { 0, 6, 8, 12 };
	bl_method ms[2] = { BL_METHOD_BS23, BL_METHOD_BDF };
	double best_w = INFINITY, best_e = 0, best_rt = 0;
	int best_k = -1, best_m = 0;
	for (int q = 0; q < 4; q++) {
		double tred;
		bl_reduction *r = ks[q] ? reduce(s, ks[q], &tred) : NULL;
		const bl_system *rs = r ? bl_reduction_system(r) : s;
		rec a = new_rec(rs);
		for (int m = 0; m < 2; m++) {
			double rt = BEST_RTOL0;
			for (int t = 0; t < BEST_TRIES; t++, rt /= 3) {
				bl_run_result x = run(rs, ms[m], rt, rt * BEST_ATOL_REL, 0, 0, 1.0, &a);
				double e = rel_err(&a, ref);
				if (e > BEST_ERR)
					continue;
				x = run_min(rs, ms[m], rt, rt * BEST_ATOL_REL, 0, 0, 1.0, &a, nrep);
				if (x.wall_s < best_w) {
					best_w = x.wall_s, best_e = rel_err(&a, ref), best_rt = rt;
					best_k = ks[q], best_m = m;
				}
				break;
			}
		}
		free(a.v);
		bl_reduction_free(r);
	}
	if (best_k < 0) {
		printf("task1_best_settings: none reached %.0e\n", BEST_ERR);
		return;
	}
	printf("task1_best_wall_s: %.3f\n", best_w);
	printf("task1_best_rel_err: %.3g\n", best_e);
	printf("task1_best_settings: reduce=%d method=%s rtol=%.3g atol=%.3g\n", best_k,
	       ms[best_m] == BL_METHOD_BS23 ? "bs23" : "bdf", best_rt, best_rt * BEST_ATOL_REL);
}

int main(void)
{
	double rtol = 3e-3, atol = 1e-8;   /* the accuracy class of the bench: v2 error < 1e-3 */
	int nrep = repeats();
	setvbuf(stdout, NULL, _IOLBF, 0);
	bl_system *s = build(2, 0, 5, 2.0);
	rec ref = new_rec(s), a = new_rec(s);

	bl_run_result rr = run(s, BL_METHOD_BDF, 1e-8, 1e-13, 0, 5, 1.0, &ref);
	printf("task1_reference_wall_s: %.3f\n", rr.wall_s);
	printf("task1_reference_steps: %ld\n", rr.stats.steps);
	/* the reference's own error: the same at a 10x tighter tolerance */
	rec ref2 = new_rec(s);
	run(s, BL_METHOD_BDF, 1e-9, 1e-14, 0, 5, 1.0, &ref2);
	printf("task1_ref_check_rtol: %.3g\n", 1e-9);
	printf("task1_ref_err_est: %.3g\n", rel_err(&ref, &ref2));
	free(ref2.v);

	/* BDF: default order limit 3 without and with events, and order 5, at the
	   same tolerances; the default (order 3, events off) is task1_bdf */
	bl_run_result rb0 = run_min(s, BL_METHOD_BDF, rtol, atol, 0, 0, 1.0, &a, nrep);
	double eb0 = rel_err(&a, &ref);
	bl_run_result rb1 = run_min(s, BL_METHOD_BDF, rtol, atol, 1, 0, 1.0, &a, nrep);
	double eb1 = rel_err(&a, &ref);
	bl_run_result rb5 = run_min(s, BL_METHOD_BDF, rtol, atol, 0, 5, 1.0, &a, nrep);
	double eb5 = rel_err(&a, &ref);
	bl_run_result rb6 = run_min(s, BL_METHOD_BDF, rtol, atol, 1, 5, 1.0, &a, nrep);
	double eb6 = rel_err(&a, &ref);
	printf("task1_bdf_rtol: %.3g\n", rtol);
	printf("task1_bdf_atol: %.3g\n", atol);
	printf("task1_bdf_noevents_wall_s: %.3f\n", rb0.wall_s);
	printf("task1_bdf_noevents_rel_err: %.3g\n", eb0);
	printf("task1_bdf_noevents_steps: %ld\n", rb0.stats.steps);
	printf("task1_bdf_events_wall_s: %.3f\n", rb1.wall_s);
	printf("task1_bdf_events_rel_err: %.3g\n", eb1);
	printf("task1_bdf_events_steps: %ld\n", rb1.stats.steps);
	printf("task1_bdf_events_count: %ld\n", rb1.stats.events);
	printf("task1_bdf_order5_noevents_wall_s: %.3f\n", rb5.wall_s);
	printf("task1_bdf_order5_noevents_rel_err: %.3g\n", eb5);
	printf("task1_bdf_order5_noevents_steps: %ld\n", rb5.stats.steps);
	printf("task1_bdf_order5_events_wall_s: %.3f\n", rb6.wall_s);
	printf("task1_bdf_order5_events_rel_err: %.3g\n", eb6);
	printf("task1_bdf_order5_events_steps: %ld\n", rb6.stats.steps);
	bl_run_result rb = rb0;
	double eb = eb0;
	printf("task1_bdf_wall_s: %.3f\n", rb.wall_s);
	printf("task1_bdf_rel_err: %.3g\n", eb);
	printf("task1_steps: %ld\n", rb.stats.steps);
	printf("task1_rhs_evals: %ld\n", rb.stats.rhs_evals);
	printf("task1_jac_evals: %ld\n", rb.stats.jac_evals);
	printf("task1_lin_setups: %ld\n", rb.stats.lin_setups);
	printf("task1_err_test_fails: %ld\n", rb.stats.err_test_fails);
	printf("task1_newton_iters: %ld\n", rb.stats.nonlin_iters);
	printf("task1_newton_conv_fails: %ld\n", rb.stats.nonlin_conv_fails);
	printf("task1_bdf_energy_balance_rel: %.3g\n", fabs(rb.energy.balance) / fabs(rb.energy.work));

	bench_default(s, &ref, &a, nrep, rtol, atol);
	bench_best(s, &ref, nrep);

	/* BS23 at an accuracy no better than BDF's: loosen until its error is >= BDF's */
	double rt = rtol, at = atol, es = 0;
	bl_run_result rs;
	for (int k = 0; k < 4; k++) {
		rs = run_min(s, BL_METHOD_BS23, rt, at, 0, 0, 1.0, &a, nrep);
		es = rel_err(&a, &ref);
		if (es >= eb) break;
		rt *= 3; at *= 3;
	}
	printf("task1_bs23_rtol: %.3g\n", rt);
	printf("task1_bs23_wall_s: %.3f\n", rs.wall_s);
	printf("task1_bs23_rel_err: %.3g\n", es);
	printf("task1_bs23_steps: %ld\n", rs.stats.steps);
	printf("task1_bs23_rhs_evals: %ld\n", rs.stats.rhs_evals);
	printf("task1_speedup_bdf_over_bs23: %.2f\n", rs.wall_s / rb.wall_s);

	/* physics: peaks over [0.8, 1] s and slips (tight tolerance) */
	rec p = new_rec(s);
	printf("task1_peak_v2_d2_m: %.6g\n", ref.peak_late);
	printf("task1_max_slip_d2_late_m_s: %.4g\n", ref.slip_late);
	printf("task1_max_slip_d2_m_s: %.4g\n", ref.slip_max);
	bench_cb_task1(s, &ref, rtol, atol);
	bl_system *s50 = build(2, 0, 5, 50.0);
	run(s50, BL_METHOD_BDF, 1e-6, 1e-11, 0, 0, 1.0, &p);
	printf("task1_peak_v2_d50_m: %.6g\n", p.peak_late);
	printf("task1_max_slip_d50_late_m_s: %.4g\n", p.slip_late);
	printf("task1_max_slip_d50_m_s: %.4g\n", p.slip_max);
	bl_system *s0 = build(2, 0, 5, -1.0);
	run(s0, BL_METHOD_BDF, 1e-6, 1e-11, 0, 0, 1.0, &p);
	printf("task1_peak_v2_nofric_m: %.6g\n", p.peak_late);
	bl_system_free(s50);
	bl_system_free(s0);
	bl_system_free(s);

	/* 60-blade ring, 60 friction elements, task-1 magnet */
	double tr = getenv("BENCH_RING_T1") ? atof(getenv("BENCH_RING_T1")) : 1.0;
	int nels[2] = { 5, 20 };
	for (int k = 0; k < 2; k++) {
		bl_system *sr = build(60, 1, nels[k], 2.0);
		rec rf = new_rec(sr);
		bl_run_result q = run_min(sr, BL_METHOD_BDF, rtol, atol, 0, 0, tr, &rf, ring_repeats());
		printf("ring60_e%d_states: %lld\n", nels[k], (long long)(2 * sr->n));
		printf("ring60_e%d_sim_s: %g\n", nels[k], tr);
		printf("ring60_e%d_wall_s: %.3f\n", nels[k], q.wall_s);
		printf("ring60_e%d_steps: %ld\n", nels[k], q.stats.steps);
		fflush(stdout);
		bench_cb_ring(sr, nels[k], 6, 1, &rf, rtol, atol, tr);
		bench_cb_ring(sr, nels[k], 4, 0, &rf, rtol, atol, tr);
		free(rf.v);
		bl_system_free(sr);
	}
	free(ref.v); free(a.v); free(p.v);
	return 0;
}
