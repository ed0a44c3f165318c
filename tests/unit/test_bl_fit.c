/* test_bl_fit.c: Levenberg-Marquardt in transformed variables. A straight
 * line y = a + b t fitted through noisy points must give the ordinary
 * least-squares estimates and their textbook standard errors (the
 * transforms cancel in the linearization); bounds hold; a nonlinear decay
 * e^(-k t) is found from a far start. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "tlib.h"
#include "bl_fit.h"

#define M 200
static double T[M], Y[M];

static int line_resid(void *ctx, const double *p, double *r, bl_err *e)
{
	(void)ctx, (void)e;
	for (int i = 0; i < M; i++)
		r[i] = p[0] + p[1] * T[i] - Y[i];
	return 0;
}

static int decay_resid(void *ctx, const double *p, double *r, bl_err *e)
{
	(void)ctx, (void)e;
	for (int i = 0; i < M; i++)
		r[i] = 2 * exp(-p[0] * T[i]) - Y[i];
	return 0;
}

static int decay_jac(void *ctx, const double *p, double *r, double *J, bl_err *e)
{
	decay_resid(ctx, p, r, e);
	for (int i = 0; i < M; i++)
		J[i] = -2 * T[i] * exp(-p[0] * T[i]);
	return 0;
}

static int fail_resid(void *ctx, const double *p, double *r, bl_err *e)
{
	(void)ctx, (void)p, (void)r;
	return bl_fail(e, "solver failed");
}

static void test_line(void)
{
	unsigned long long s = 42;
	for (int i = 0; i < M; i++) {
		s = s * 6364136223846793005ULL + 1442695040888963407ULL;
		T[i] = i / 100.0;
		Y[i] = 1.5 + 0.7 * T[i] + 0.05 * ((double)(s >> 11) / 9007199254740992.0 - 0.5);
	}
	/* ordinary least squares */
	double tm = 0, ym = 0, stt = 0, sty = 0, ss = 0;
	for (int i = 0; i < M; i++)
		tm += T[i] / M, ym += Y[i] / M;
	for (int i = 0; i < M; i++)
		stt += (T[i] - tm) * (T[i] - tm), sty += (T[i] - tm) * (Y[i] - ym);
	double b = sty / stt, a = ym - b * tm;
	for (int i = 0; i < M; i++)
		ss += pow(a + b * T[i] - Y[i], 2);
	double s2 = ss / (M - 2), se_b = sqrt(s2 / stt), se_a = sqrt(s2 * (1.0 / M + tm * tm / stt));
	double corr = -tm / sqrt(1.0 / M * stt + tm * tm) ;
	bl_fit_param par[2] = { { 1, -INFINITY, INFINITY }, { 0.2, 0, 5 } };
	bl_fit_result res;
	bl_err e;
	int rc = bl_fit_lm(2, par, M, line_resid, NULL, NULL, &res, &e);
	if (!tlib_check(rc == 0, "line-fit", "%s", e.msg))
		return;
	tlib_close(par[0].value, a, 1e-6, 0, "line-a");
	tlib_close(par[1].value, b, 1e-6, 0, "line-b");
	tlib_close(res.se[0], se_a, 1e-3, 0, "line-se-a");
	tlib_close(res.se[1], se_b, 1e-3, 0, "line-se-b");
	tlib_close(res.corr[1], corr, 1e-3, 0, "line-corr");
	tlib_close(res.corr[0], 1, 1e-9, 0, "line-corr-diag");
	CHECK(res.rms < res.rms0 && res.evals > 3 && res.info >= 1 && res.info <= 4, "line-progress");
	bl_fit_result_free(&res);
	/* an upper bound below the optimum holds */
	bl_fit_param q[2] = { { 1, -INFINITY, INFINITY }, { 0.2, 0, 0.5 } };
	rc = bl_fit_lm(2, q, M, line_resid, NULL, NULL, &res, &e);
	CHECK(q[1].value <= 0.5 && q[1].value > 0.49, "line-bound-holds");
	bl_fit_result_free(&res);
}

static void test_decay(void)
{
	for (int i = 0; i < M; i++)
		Y[i] = 2 * exp(-3.0 * T[i]);
	bl_fit_param par[1] = { { 0.3, -INFINITY, INFINITY } };
	bl_fit_result res;
	bl_err e;
	int rc = bl_fit_lm(1, par, M, decay_resid, NULL, NULL, &res, &e);
	CHECK(rc == 0, "decay-fit");
	tlib_close(par[0].value, 3, 1e-6, 0, "decay-k");
	CHECK(res.rms < 1e-8, "decay-rms");
	bl_fit_result_free(&res);
	bl_fit_opts o;
	bl_fit_opts_default(&o);
	o.jac = decay_jac;
	par[0].value = 0.3;
	rc = bl_fit_lm(1, par, M, decay_resid, NULL, &o, &res, &e);
	CHECK(rc == 0, "decay-fit-analytic-jacobian");
	tlib_close(par[0].value, 3, 1e-6, 0, "decay-k-analytic-jacobian");
	CHECK(res.evals < 30, "decay-analytic-jacobian-evals");
	bl_fit_result_free(&res);
	rc = bl_fit_lm(1, par, M, fail_resid, NULL, NULL, &res, &e);
	CHECK(rc == -1 && strcmp(e.msg, "solver failed") == 0, "failure-passed-on");
	par[0].value = -1;
	rc = bl_fit_lm(1, par, M, decay_resid, NULL, NULL, &res, &e);
	CHECK(rc == -1 && strstr(e.msg, "is not positive"), "start-not-positive");
}

int main(void)
{
	test_line();
	test_decay();
	return tlib_done();
}
