/* bl_dense.c: the right-hand side of a small system (n <= BLI_DENSE_MAX)
 * as one dense product. With the loads p = f(t) + f_fric(u), which act on
 * a few dofs L only (the forces' and the contacts' dofs),
 *   u' = M^{-1} (p - K q - (B + G) u) = D [q; u; p_L],
 *   D = [-M^{-1} K, -M^{-1} (B + G), M^{-1} E_L]   (n x (2n + |L|)),
 * E_L the columns of the identity at L. D is formed once by KLU solves with
 * the factored M, so one evaluation is 2n^2 + n|L| multiply-adds in
 * contiguous columns, without the three sparse products and the sparse
 * triangular solves (tests/bench/bench_task1.c, rhs_ns, README). Above
 * BLI_DENSE_MAX the 2n^2 of D outgrow the sparse path's O(nnz), and the
 * right-hand side stays sparse (bl_rhs.c).
 *
 * D's columns are padded to nr rows, a multiple of BLI_DENSE_BLOCK, and
 * the product runs over blocks of rows in vector registers (GCC vector
 * extensions, pairs: SSE2 on x86-64). Each row's sum
 * runs over the columns in order, so the result does not depend on nr.
 */
#include "solve/bl_ode.h"
#include <stdlib.h>
#include <string.h>

#define BLI_DENSE_BLOCK 8       /* rows per block: four vectors of 2 */

typedef double bli_v2 __attribute__((vector_size(16)));

/* marks dof d as a load dof (once) */
static void add_load(bl_ode *ode, int *seen, int64_t d)
{
	if (d < 0 || seen[d])
		return;
	seen[d] = 1;
	ode->ld[ode->nld++] = d;
}

/* the load dofs L: every force's dof and every contact's dofs */
static int load_dofs(bl_ode *ode)
{
	const bl_system *s = ode->s;
	int *seen = calloc((size_t)ode->n, sizeof *seen);
	ode->ld = malloc((size_t)(s->nforces + 4 * ode->nc + 1) * sizeof *ode->ld);
	if (!seen || !ode->ld) {
		free(seen);
		return -1;
	}
	for (int k = 0; k < s->nforces; k++)
		add_load(ode, seen, s->forces[k].dof);
	for (int k = 0; k < ode->nc; k++)
		for (int l = 0; l < ode->c[k].nd; l++)
			add_load(ode, seen, ode->c[k].dof[l]);
	free(seen);
	return 0;
}

/* column j of -A (A may be NULL) added into the dense column x */
static void sub_column(const bl_csc *A, int64_t j, double *x)
{
	if (!A)
		return;
	for (int64_t p = A->p[j]; p < A->p[j + 1]; p++)
		x[A->i[p]] -= A->x[p];
}

/* zeroed, 32-byte aligned doubles (vector loads) */
static double *alloc_aligned(int64_t len)
{
	size_t bytes = ((size_t)len * sizeof(double) + 63) / 64 * 64;
	double *x = aligned_alloc(64, bytes);
	if (x)
		memset(x, 0, bytes);
	return x;
}

/* D, solved column by column (KLU needs them n long), then padded */
int bli_dense_setup(bl_ode *ode, bl_err *e)
{
	const bl_system *s = ode->s;
	int64_t n = ode->n;
	if (load_dofs(ode))
		return bl_fail(e, "out of memory (load dofs)");
	if (n > BLI_DENSE_MAX)
		return 0;
	int64_t nx = 2 * n + ode->nld, nr = (n + BLI_DENSE_BLOCK - 1) / BLI_DENSE_BLOCK * BLI_DENSE_BLOCK;
	double *X = calloc((size_t)(n * nx), sizeof(double));
	ode->D = alloc_aligned(nr * nx);
	ode->xd = malloc((size_t)nx * sizeof(double));
	ode->ad = alloc_aligned(nr);
	ode->nr = nr;
	if (!X || !ode->D || !ode->xd || !ode->ad) {
		free(X);
		return bl_fail(e, "out of memory (dense right-hand side)");
	}
	for (int64_t j = 0; j < n; j++) {
		sub_column(s->K, j, X + j * n);
		sub_column(s->B, j, X + (n + j) * n);
		sub_column(s->G, j, X + (n + j) * n);
	}
	for (int k = 0; k < ode->nld; k++)
		X[(2 * n + k) * n + ode->ld[k]] = 1.0;
	if (klu_l_solve(ode->Msym, ode->Mnum, n, nx, X, &ode->kc) != 1) {
		free(X);
		return bl_fail(e, "KLU: solve with the mass matrix failed (status %ld)", (long)ode->kc.status);
	}
	for (int64_t j = 0; j < nx; j++)
		memcpy(ode->D + j * nr, X + j * n, (size_t)n * sizeof(double));
	free(X);
	return 0;
}

void bli_dense_free(bl_ode *ode)
{
	free(ode->D);
	free(ode->xd);
	free(ode->ad);
	free(ode->ld);
	ode->D = ode->xd = ode->ad = NULL;
	ode->ld = NULL;
	ode->nld = 0;
}

/* a[nr] = D x, D nr x nx column-major, nr a multiple of BLI_DENSE_BLOCK */
static void matvec(const double *D, int64_t nr, int64_t nx, const double *x, double *a)
{
	for (int64_t i = 0; i < nr; i += BLI_DENSE_BLOCK) {
		bli_v2 s0 = { 0, 0 }, s1 = { 0, 0 }, s2 = { 0, 0 }, s3 = { 0, 0 };
		const double *p = D + i;
		for (int64_t j = 0; j < nx; j++, p += nr) {
			bli_v2 xj = { x[j], x[j] };
			const bli_v2 *c = (const bli_v2 *)p;
			s0 += c[0] * xj;
			s1 += c[1] * xj;
			s2 += c[2] * xj;
			s3 += c[3] * xj;
		}
		bli_v2 *o = (bli_v2 *)(a + i);
		o[0] = s0; o[1] = s1; o[2] = s2; o[3] = s3;
	}
}

/* a = D [q; u; r_L] (n), r the loads at every dof */
void bli_dense_accel(bl_ode *ode, const double *y, const double *r, double *a)
{
	int64_t n = ode->n;
	double *x = ode->xd;
	memcpy(x, y, (size_t)(2 * n) * sizeof(double));
	for (int k = 0; k < ode->nld; k++)
		x[2 * n + k] = r[ode->ld[k]];
	matvec(ode->D, ode->nr, 2 * n + ode->nld, x, ode->ad);
	memcpy(a, ode->ad, (size_t)n * sizeof(double));
}
