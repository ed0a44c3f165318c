/* test_bl_sparse.c: triplet -> CSC compression (sorting, duplicates),
 * get, gaxpy, copy and dense conversion against a dense reference built
 * from the same random entries. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "tlib.h"
#include "bl_system.h"

static unsigned long long rng = 12345;
static double urand(void)
{
	rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
	return (double)(rng >> 11) / 9007199254740992.0;
}

int main(void)
{
	const int m = 37, n = 29, nz = 600;
	double *D = calloc((size_t)m * n, sizeof *D);
	bl_triplet *t = bl_triplet_new(m, n, 4); /* small: forces growth */
	CHECK(t != NULL && D != NULL, "triplet_new");
	int ok = 1;
	for (int k = 0; k < nz; k++) {
		int64_t i = (int64_t)(urand() * m), j = (int64_t)(urand() * n);
		double x = urand() - 0.5;
		ok &= bl_triplet_add(t, i, j, x) == 0;
		D[j * m + i] += x;
	}
	CHECK(ok && t->nz == nz, "triplet_add grows to hold all entries");
	CHECK(bl_triplet_add(t, m, 0, 1.0) == -1 && bl_triplet_add(t, 0, -1, 1.0) == -1,
	      "triplet_add rejects out-of-range indices");

	bl_csc *a = bl_csc_from_triplet(t);
	CHECK(a != NULL && a->m == m && a->n == n, "csc_from_triplet");
	int sorted = 1, nodup = 1;
	for (int64_t j = 0; j < n; j++)
		for (int64_t p = a->p[j] + 1; p < a->p[j + 1]; p++) {
			sorted &= a->i[p] > a->i[p - 1] || a->i[p] == a->i[p - 1];
			nodup &= a->i[p] != a->i[p - 1];
		}
	CHECK(sorted, "rows sorted within columns");
	CHECK(nodup, "duplicates summed (no repeated row in a column)");
	double err = 0;
	for (int64_t j = 0; j < n; j++)
		for (int64_t i = 0; i < m; i++)
			err = fmax(err, fabs(bl_csc_get(a, i, j) - D[j * m + i]));
	CHECK(err < 1e-13, "csc_get equals the dense sum of the entries");
	CHECK(bl_csc_get(a, -1, 0) == 0.0 && bl_csc_get(a, 0, n) == 0.0, "csc_get outside is 0");

	double *Ad = bl_csc_to_dense(a);
	err = 0;
	for (int k = 0; k < m * n; k++)
		err = fmax(err, fabs(Ad[k] - D[k]));
	CHECK(Ad && err < 1e-13, "csc_to_dense");

	double x[29], y[37], yref[37];
	for (int j = 0; j < n; j++)
		x[j] = urand();
	for (int i = 0; i < m; i++)
		y[i] = yref[i] = urand();
	bl_csc_gaxpy(a, -2.5, x, y);
	for (int i = 0; i < m; i++)
		for (int j = 0; j < n; j++)
			yref[i] += -2.5 * D[j * m + i] * x[j];
	err = 0;
	for (int i = 0; i < m; i++)
		err = fmax(err, fabs(y[i] - yref[i]));
	CHECK(err < 1e-12, "gaxpy y += alpha A x");

	bl_csc *c = bl_csc_copy(a);
	int same = c && c->p[n] == a->p[n] &&
		   memcmp(c->i, a->i, (size_t)a->p[n] * sizeof *a->i) == 0 &&
		   memcmp(c->x, a->x, (size_t)a->p[n] * sizeof *a->x) == 0;
	CHECK(same, "csc_copy");

	bl_triplet *e = bl_triplet_new(3, 3, 0);
	bl_csc *ec = bl_csc_from_triplet(e);
	CHECK(ec && ec->p[3] == 0 && bl_csc_get(ec, 1, 1) == 0.0, "empty matrix compresses");

	bl_csc_free(ec);
	bl_triplet_free(e);
	bl_csc_free(c);
	free(Ad);
	bl_csc_free(a);
	bl_triplet_free(t);
	free(D);
	return tlib_done();
}
