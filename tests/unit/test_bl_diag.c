/* test_bl_diag.c: the statistics of diagnose against textbook values: the
 * incomplete beta, F-distribution quantiles from tables, BIC, and each
 * branch of the decision rule (none, cause, ambiguous, partial, nothing
 * significant). */
#include <math.h>
#include "tlib.h"
#include "bl_diag.h"

static void test_stats(void)
{
	tlib_close(bl_diag_betai(1, 1, 0.3), 0.3, 1e-12, 0, "betai-uniform");
	tlib_close(bl_diag_betai(2, 3, 0.4), 0.5248, 1e-10, 0, "betai-2-3");
	/* table quantiles: F(0.95; 2, 10) = 4.1028, F(0.99; 1, 1000) = 6.6603,
	 * F(0.99; 3, 20) = 4.9382 */
	tlib_close(bl_diag_f_sf(4.1028, 2, 10), 0.05, 1e-3, 0, "f-95-2-10");
	tlib_close(bl_diag_f_sf(6.6603, 1, 1000), 0.01, 1e-3, 0, "f-99-1-1000");
	tlib_close(bl_diag_f_sf(4.9382, 3, 20), 0.01, 1e-3, 0, "f-99-3-20");
	tlib_close(bl_diag_bic(100, 100, 2), 2 * log(100.0), 1e-12, 0, "bic");
	double F;
	CHECK(bl_diag_ftest(100, 1, 1, 2, 2, &F) == 1 && F == 0, "ftest-worse-is-p1");
	double p = bl_diag_ftest(1000, 2, 1, 1, 2, &F);
	tlib_close(F, 998, 1e-12, 0, "ftest-F");
	CHECK(p < 1e-100, "ftest-p-small");
}

static void test_rule(void)
{
	bl_diag_rule r;
	bl_diag_rule_default(&r);
	bl_diag_decision d;
	long n = 1000;
	/* base at the noise: none */
	bl_diag_score b = { 1, 2, 1000 * 1.1 * 1.1, 1.1, 0, 0, 0, 0 };
	bl_diag_score c[3] = { { 1, 3, 1000, 1.0, 0, 0, 0, 0 } };
	bl_diag_decide(&r, n, 1.0, &b, c, 1, &d);
	CHECK(d.verdict == BL_DIAG_NONE, "rule-none");
	/* base 5 sigma off, one candidate to the noise: cause, high */
	b = (bl_diag_score){ 1, 2, 1000 * 25, 5, 0, 0, 0, 0 };
	c[0] = (bl_diag_score){ 1, 3, 1000 * 1.0, 1.05, 0, 0, 0, 0 };
	c[1] = (bl_diag_score){ 1, 3, 1000 * 4.0, 2.0, 0, 0, 0, 0 };
	bl_diag_decide(&r, n, 1.0, &b, c, 2, &d);
	CHECK(d.verdict == BL_DIAG_CAUSE && d.best == 0 && d.high && d.alternative < 0, "rule-cause");
	CHECK(c[0].significant && c[1].significant && c[0].p < 1e-10, "rule-significant");
	/* a rival at the noise within 10 of BIC: low confidence */
	c[1] = (bl_diag_score){ 1, 3, 1000 * 1.002, 1.06, 0, 0, 0, 0 };
	bl_diag_decide(&r, n, 1.0, &b, c, 2, &d);
	CHECK(d.verdict == BL_DIAG_CAUSE && d.best == 0 && !d.high && d.alternative == 1, "rule-ambiguous");
	/* the best leaves 3 sigma: unexplained, partial */
	c[0] = (bl_diag_score){ 1, 3, 1000 * 9.0, 3.0, 0, 0, 0, 0 };
	bl_diag_decide(&r, n, 1.0, &b, c, 1, &d);
	CHECK(d.verdict == BL_DIAG_UNEXPLAINED && d.best == 0 && !d.high, "rule-partial");
	/* the fit improves but the held-out data do not: not significant */
	c[0] = (bl_diag_score){ 1, 3, 1000 * 1.0, 4.9, 0, 0, 0, 0 };
	bl_diag_decide(&r, n, 1.0, &b, c, 1, &d);
	CHECK(d.verdict == BL_DIAG_UNEXPLAINED && d.best < 0 && !c[0].significant, "rule-no-holdout-gain");
	/* failed candidates are ignored */
	c[0] = (bl_diag_score){ 0, 3, 1000 * 1.0, 1.0, 0, 0, 0, 0 };
	bl_diag_decide(&r, n, 1.0, &b, c, 1, &d);
	CHECK(d.verdict == BL_DIAG_UNEXPLAINED && d.best < 0, "rule-failed-ignored");
}

int main(void)
{
	test_stats();
	test_rule();
	return tlib_done();
}
