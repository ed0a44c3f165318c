/* bl_hb_frc_both.c: the frequency response curve from both ends.
 *
 * A pass from `from` (hb_frc_pass, bl_hb_frc.c) may stop at a point where
 * the curve is not smooth: law (31) has a kink where its micro-slip branch
 * |c| < c_r meets the sliding one, and where a contact's largest slip
 * velocity crosses c_r the curve can have a corner (the couple at task-1
 * conditions: a cusp at 133.20 Hz, where the branch coming back from the
 * fold past the resonance meets the one from 145 Hz). The corrector does
 * not converge at such a corner even with the smallest step. Then a second
 * pass runs from `to` backwards, and stops when it comes within FRC_MEET
 * (scaled by the first pass's units: ||dx|| / x_s + |dp| / |to - from|, p the
 * continuation parameter: f, or that of bl_hb_frc_opts.param) of
 * the first pass's last point. Its points are given to fn in reverse, so
 * the curve still runs from `from` to `to`. If the passes do not meet
 * (the couple: the first stops at a second corner, 133.35 Hz, of a short
 * zig-zag between two folds), the curve has a gap: both pieces are kept,
 * res->gap is set with its ends, and e holds why the first pass stopped.
 * If the second pass gives no point, the first pass's error stands. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "steady/bl_hb_priv.h"

#define FRC_MEET 0.05

typedef struct both_ctx {
	bl_hb_point_fn fn;
	void *ctx;
	int64_t m;
	double *last;           /* m + 1: the first pass's last point (x, p) */
	double xs, fs;          /* its scales */
	int have_last, met;
	double *pts;            /* the second pass: (x, p, f, iters, resid) per point */
	long n, cap;
} both_ctx;

static int first_point(void *p, bl_hb *hb, const bl_hb_point *pt)
{
	both_ctx *b = p;
	memcpy(b->last, pt->x, (size_t)b->m * sizeof *b->last);
	b->last[b->m] = pt->p;
	if (!b->have_last) {
		double s = 0;
		for (int64_t k = 0; k < b->m; k++)
			s += pt->x[k] * pt->x[k];
		b->xs = s > 0 ? sqrt(s) : 1;
	}
	b->have_last = 1;
	return b->fn ? b->fn(b->ctx, hb, pt) : 0;
}

/* keeps the point; nonzero (stop) once it meets the first pass */
static int second_point(void *p, bl_hb *hb, const bl_hb_point *pt)
{
	both_ctx *b = p;
	int64_t w = b->m + 4;
	(void)hb;
	if (b->n == b->cap) {
		long cap = b->cap ? 2 * b->cap : 64;
		double *d = realloc(b->pts, (size_t)(cap * w) * sizeof *d);
		if (!d)
			return 1;
		b->pts = d;
		b->cap = cap;
	}
	double *row = b->pts + b->n++ * w, dx = 0;
	memcpy(row, pt->x, (size_t)b->m * sizeof *row);
	row[b->m] = pt->p;
	row[b->m + 1] = pt->f;
	row[b->m + 2] = pt->iters;
	row[b->m + 3] = pt->resid;
	for (int64_t k = 0; k < b->m; k++)
		dx += (pt->x[k] - b->last[k]) * (pt->x[k] - b->last[k]);
	double d = sqrt(dx) / b->xs + fabs(pt->p - b->last[b->m]) / b->fs;
	b->met = d <= FRC_MEET;
	return b->met;
}

/* the second pass's points, last first, to fn (hb moved to each one's parameter) */
static int second_emit(bl_hb *hb, const bl_hb_frc_opts *o, both_ctx *b, bl_hb_frc_res *res, bl_err *e)
{
	int64_t w = b->m + 4;
	for (long j = b->n - 1; j >= 0; j--) {
		const double *row = b->pts + j * w;
		bl_hb_point pt = { row[b->m + 1], row, (int)row[b->m + 2], row[b->m + 3], row[b->m] };
		if (hb_frc_goto(hb, o, pt.p, e))
			return -1;
		res->points++;
		if (b->fn && b->fn(b->ctx, hb, &pt))
			return 0;
	}
	return 0;
}

int bl_hb_frc(bl_hb *hb, const bl_hb_frc_opts *o, bl_hb_point_fn fn, void *ctx, bl_hb_frc_res *res, bl_err *e)
{
	both_ctx b = { fn, ctx, bl_hb_size(hb), NULL, 1, fabs(o->to - o->from), 0, 0, NULL, 0, 0 };
	if (!(b.last = malloc((size_t)(b.m + 1) * sizeof *b.last)))
		return bl_fail(e, "continuation: out of memory");
	int rc = hb_frc_pass(hb, o, first_point, &b, res, e);
	res->passes = 1;
	if (rc == 0 || res->interrupted || !b.have_last) {
		free(b.last);
		return rc;
	}
	bl_err e2 = { "" };
	bl_hb_frc_opts o2 = *o;
	bl_hb_frc_res r2;
	o2.from = o->to;
	o2.to = o->from;
	o2.max_points = o->max_points - res->points;
	hb_frc_pass(hb, &o2, second_point, &b, &r2, &e2);
	res->iters += r2.iters;
	res->turning += r2.turning;
	res->interrupted = r2.interrupted;
	if (b.n > 0 && !res->interrupted) {
		res->passes = 2;
		res->gap = !b.met;
		res->gap_from = b.last[b.m];
		res->gap_to = b.pts[(b.n - 1) * (b.m + 4) + b.m];
		bl_err e1 = *e;
		rc = second_emit(hb, o, &b, res, e);
		if (rc == 0 && res->gap)
			*e = e1;   /* why the first pass stopped */
	}
	free(b.pts);
	free(b.last);
	return rc;
}
