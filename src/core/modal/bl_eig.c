/* bl_eig.c: the dense symmetric-definite eigenproblem K v = lambda M v by
 * LAPACK dsygv (itype 1: A x = lambda B x, B = M Cholesky-factored), and the
 * bending/torsion classification of a mode by its kinetic energy; the
 * limit on the size of every dense eigenproblem (bl_dense_max). */
#include <stdlib.h>
#include "model/bl_fem.h"

extern void dsygv_(const int *itype, const char *jobz, const char *uplo, const int *n,
		   double *a, const int *lda, double *b, const int *ldb, double *w,
		   double *work, const int *lwork, int *info, size_t ljobz, size_t luplo);

int64_t bl_dense_max = 8000;

int bl_dense_check(int64_t n, const char *what, bl_err *e)
{
	if (n > bl_dense_max)
		return bl_fail(e, "%s: %lld dofs: the dense eigensolver is limited to %lld dofs "
			       "(use fewer elements)", what, (long long)n, (long long)bl_dense_max);
	return 0;
}

int bl_eig_sym(int n, double *K, double *M, double *w, double *V, bl_err *e)
{
	int itype = 1, info = 0, lwork = -1;
	double q;
	const char *jobz = V ? "V" : "N";
	if (n < 1)
		return bl_fail(e, "eigenproblem: no degrees of freedom");
	dsygv_(&itype, jobz, "L", &n, K, &n, M, &n, w, &q, &lwork, &info, 1, 1);
	lwork = info == 0 && q > 3 * n ? (int)q : 3 * n;
	double *work = malloc((size_t)lwork * sizeof *work);
	if (!work)
		return bl_fail(e, "eigenproblem: out of memory (%d dofs)", n);
	dsygv_(&itype, jobz, "L", &n, K, &n, M, &n, w, work, &lwork, &info, 1, 1);
	free(work);
	if (info > n)
		return bl_fail(e, "eigenproblem: the mass matrix is not positive definite "
			       "(leading minor %d); check masses, densities and sections", info - n);
	if (info != 0)
		return bl_fail(e, "eigenproblem: LAPACK dsygv failed (info %d)", info);
	if (V)
		for (size_t k = 0; k < (size_t)n * (size_t)n; k++)
			V[k] = K[k]; /* dsygv leaves the M-orthonormal vectors in K */
	return 0;
}

/* Dof d is a bending dof if it is v or psi of a blade node, or the v_e of
 * a friction element (a translation along y). */
static int is_bending(const bl_system *s, int64_t d)
{
	for (int b = 0; b < s->nblades; b++) {
		int64_t f = s->blades[b].first, l = f + bl_blade_nd(&s->blades[b]);
		if (d >= f && d < l)   /* a lumped oscillator's one dof is its v */
			return s->blades[b].shroud_psi < 0 || (d - f) % 3 != 2;
	}
	return 1;
}

/* The same share of the friction elements' dofs v_e. */
double bl_element_share(const bl_system *s, const double *Mx, const double *x)
{
	double tot = 0.0, el = 0.0;
	for (int64_t d = 0; d < s->n; d++)
		tot += x[d] * Mx[d];
	for (int k = 0; k < s->nelements; k++) {
		int64_t d = s->element_dof[k];
		if (d >= 0 && d < s->n)
			el += x[d] * Mx[d];
	}
	return tot > 0 ? el / tot : 0.0;
}

const char *bl_mode_type_name(bl_mode_type t)
{
	return t == BL_MODE_ELEMENT ? "element" : t == BL_MODE_TORSION ? "torsion" : "bending";
}

/* share = sum_{d bending} x_d (M x)_d / x^T M x; M has no bending-torsion
 * coupling, so the sum splits the kinetic energy exactly. */
double bl_bend_share(const bl_system *s, const double *Mx, const double *x)
{
	double tot = 0.0, bend = 0.0;
	for (int64_t d = 0; d < s->n; d++) {
		double t = x[d] * Mx[d];
		tot += t;
		if (is_bending(s, d))
			bend += t;
	}
	return tot > 0 ? bend / tot : 0.0;
}
