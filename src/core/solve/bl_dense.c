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
 * D is kept by blocks of BLI_DENSE_BLOCK rows (n padded to nr), and in each
 * block only the columns with a nonzero there: M is block diagonal by
 * blade, so on the couple two thirds of D are zero. The product runs over
 * a block's columns in vector registers (GCC vector extensions, pairs:
 * SSE2 on x86-64); each row sums its columns in order, as a plain dense
 * product would (the left-out terms are exact zeros).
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

/* zeroed, 64-byte aligned doubles (vector loads) */
static double *alloc_aligned(int64_t len)
{
	size_t bytes = ((size_t)(len > 0 ? len : 1) * sizeof(double) + 63) / 64 * 64;
	double *x = aligned_alloc(64, bytes);
	if (x)
		memset(x, 0, bytes);
	return x;
}

/* X = D (n x nx, column-major): the columns of K, B + G, E_L solved with M */
static double *dense_d(bl_ode *ode, int64_t nx, bl_err *e)
{
	const bl_system *s = ode->s;
	int64_t n = ode->n;
	double *X = calloc((size_t)(n * nx), sizeof(double));
	if (!X) {
		bl_fail(e, "out of memory (dense right-hand side)");
		return NULL;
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
		bl_fail(e, "KLU: solve with the mass matrix failed (status %ld)", (long)ode->kc.status);
		return NULL;
	}
	return X;
}

/* 1 if column j of X has a nonzero in the rows of block b */
static int block_nonzero(const double *X, int64_t n, int64_t b, int64_t j)
{
	for (int64_t i = b * BLI_DENSE_BLOCK; i < (b + 1) * BLI_DENSE_BLOCK && i < n; i++)
		if (X[j * n + i] != 0.0)
			return 1;
	return 0;
}

/* packs X by blocks of rows, the all-zero column pieces left out */
static int pack(bl_ode *ode, const double *X, int64_t nx, bl_err *e)
{
	int64_t n = ode->n, nb = ode->nr / BLI_DENSE_BLOCK, cnt = 0;
	for (int64_t b = 0; b < nb; b++)
		for (int64_t j = 0; j < nx; j++)
			cnt += block_nonzero(X, n, b, j);
	ode->Dbp = malloc((size_t)(nb + 1) * sizeof(int64_t));
	ode->Dbj = malloc((size_t)(cnt + 1) * sizeof(int64_t));
	ode->D = alloc_aligned(cnt * BLI_DENSE_BLOCK);
	if (!ode->Dbp || !ode->Dbj || !ode->D)
		return bl_fail(e, "out of memory (dense right-hand side)");
	int64_t k = 0;
	for (int64_t b = 0; b < nb; b++) {
		ode->Dbp[b] = k;
		for (int64_t j = 0; j < nx; j++) {
			if (!block_nonzero(X, n, b, j))
				continue;
			for (int64_t i = b * BLI_DENSE_BLOCK; i < (b + 1) * BLI_DENSE_BLOCK && i < n; i++)
				ode->D[k * BLI_DENSE_BLOCK + i - b * BLI_DENSE_BLOCK] = X[j * n + i];
			ode->Dbj[k++] = j;
		}
	}
	ode->Dbp[nb] = k;
	return 0;
}

int bli_dense_setup(bl_ode *ode, bl_err *e)
{
	int64_t n = ode->n;
	if (load_dofs(ode))
		return bl_fail(e, "out of memory (load dofs)");
	if (n > BLI_DENSE_MAX)
		return 0;
	int64_t nx = 2 * n + ode->nld;
	ode->nr = (n + BLI_DENSE_BLOCK - 1) / BLI_DENSE_BLOCK * BLI_DENSE_BLOCK;
	ode->xd = malloc((size_t)nx * sizeof(double));
	ode->ad = alloc_aligned(ode->nr);
	if (!ode->xd || !ode->ad)
		return bl_fail(e, "out of memory (dense right-hand side)");
	double *X = dense_d(ode, nx, e);
	if (!X)
		return -1;
	int rc = pack(ode, X, nx, e);
	free(X);
	return rc;
}

void bli_dense_free(bl_ode *ode)
{
	free(ode->D);
	free(ode->Dbp);
	free(ode->Dbj);
	free(ode->xd);
	free(ode->ad);
	free(ode->ld);
	ode->D = ode->xd = ode->ad = NULL;
	ode->ld = ode->Dbp = ode->Dbj = NULL;
	ode->nld = 0;
}

/* a[nr] = D x over the packed blocks: each row sums its columns in order */
static void matvec(const bl_ode *ode, const double *x, double *a)
{
	for (int64_t b = 0; b < ode->nr / BLI_DENSE_BLOCK; b++) {
		bli_v2 s0 = { 0, 0 }, s1 = { 0, 0 }, s2 = { 0, 0 }, s3 = { 0, 0 };
		for (int64_t k = ode->Dbp[b]; k < ode->Dbp[b + 1]; k++) {
			double v = x[ode->Dbj[k]];
			bli_v2 xj = { v, v };
			const bli_v2 *c = (const bli_v2 *)(ode->D + k * BLI_DENSE_BLOCK);
			s0 += c[0] * xj;
			s1 += c[1] * xj;
			s2 += c[2] * xj;
			s3 += c[3] * xj;
		}
		bli_v2 *o = (bli_v2 *)(a + b * BLI_DENSE_BLOCK);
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
	matvec(ode, x, ode->ad);
	memcpy(a, ode->ad, (size_t)n * sizeof(double));
}
