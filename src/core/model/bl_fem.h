/* bl_fem.h: internals of the model builder shared by src/core/model/bl_section.c,
 * bl_beam.c, bl_blade.c, bl_damping.c, bl_assemble.c, bl_modal.c and the
 * unit tests. Not a contract for the integrators or the shell. */
#ifndef BL_FEM_H
#define BL_FEM_H

#include "bl_model.h"

/* An empty m x n CSC matrix with room for nzmax entries (p all zero). */
bl_csc *bl_csc_new(int64_t m, int64_t n, int64_t nzmax);

/* ---- materials and sections (bl_section.c) ---- */
/* Shear modulus: mat->G if > 0, else E / (2 (1 + nu)). */
double bl_material_G(const bl_material *mat);
/* Saint-Venant torsion constant of a b x h rectangle:
 * J_k = a c^3 / 3 [1 - (192 / pi^5) (c / a) sum_{n odd} tanh(n pi a / (2 c)) / n^5],
 * a = max(b, h), c = min(b, h). */
double bl_rect_torsion(double b, double h);

/* ---- beam element (bl_beam.c) ----
 * Local element of length l, x in [0, l]. Bending row N(x) (cubic Hermite,
 * dofs v0, psi0, v1, psi1), torsion row Psi(x) = [1 - x/l, x/l] (phi0, phi1).
 * 4x4 and 2x2 and 2x4 blocks are row-major. */
void bl_hermite_NN(double l, double out[16]);   /* int N^T N */
void bl_hermite_dd(double l, double out[16]);   /* int N'^T N' */
void bl_hermite_22(double l, double out[16]);   /* int N''^T N'' */
void bl_linear_PP(double l, double out[4]);     /* int Psi^T Psi */
void bl_linear_dd(double l, double out[4]);     /* int Psi'^T Psi' */
void bl_beam_H(double l, double out[8]);        /* H = int Psi^T N', 2x4 */

/* Reorders with T (paper (23-24)) from [v0 psi0 v1 psi1 | phi0 phi1] to the
 * node order [v0 psi0 phi0 v1 psi1 phi1]: out = T^T X T, 6x6 row-major.
 * bend (4x4), tors (2x2), tb (2x4: torsion rows, bending columns) and bt
 * (4x2) may be NULL (zero blocks). */
void bl_beam_reorder(const double *bend, const double *tors, const double *tb,
		     const double *bt, double out[36]);

/* Element matrices in node order [v0 psi0 phi0 v1 psi1 phi1], 6x6 row-major:
 *  mass     rho A int N^T N + rho J_z int N'^T N' ; rho J_p int Psi^T Psi
 *           (lumped: rho A l/2 on each v, rho J_z l/2 on each psi,
 *           rho J_p l/2 on each phi)
 *  stiff    E J_z int N''^T N'' ; G J_k int Psi'^T Psi'
 *  geo      int N'^T N' on bending (times S0 gives omega0^2 K_w, times
 *           rho J_z omega0^2 gives omega0^2 K_d)
 *  gyro     rho J_p H on (torsion row, bending column), -rho J_p H^T on
 *           (bending row, torsion column); times omega0 gives omega0 G. */
void bl_beam_mass(double l, double rhoA, double rhoJz, double rhoJp, int lumped, double out[36]);
void bl_beam_stiff(double l, double EJz, double GJk, double out[36]);
void bl_beam_geo(double l, double out[36]);
void bl_beam_gyro(double l, double rhoJp, double out[36]);

/* ---- one blade (bl_blade.c) ---- */
/* Where a blade's matrices go. Any triplet may be NULL. */
typedef struct bl_blade_out {
	bl_triplet *M;      /* mass */
	bl_triplet *Ks;     /* static stiffness K_s only */
	bl_triplet *K;      /* K_s + omega0^2 (K_w - K_d) - omega0^2 (I_xi - I_eta) on shroud psi */
	bl_triplet *G;      /* omega0 G */
	bl_triplet *B;      /* alpha M + beta K_s */
	double alpha, beta;
} bl_blade_out;

/* Number of dofs of a blade: 3 nel (root removed). */
int64_t bl_blade_ndof(const bl_blade_def *b);
/* Centrifugal force at distance xm from the root (see bl_blade.c). */
double bl_blade_S0(const bl_blade_def *b, double omega0, double xm);
/* Adds the blade at speed omega0 with dofs off ... off + 3 nel - 1. */
int bl_blade_add(const bl_blade_def *b, double omega0, int64_t off, bl_blade_out *out, bl_err *e);
/* The blade alone, non-rotating, as CSC matrices M, K (= K_s). */
int bl_blade_alone(const bl_blade_def *b, double omega0, bl_csc **M, bl_csc **K, bl_csc **G, bl_err *e);

/* ---- damping (bl_damping.c) ---- */
/* alpha, beta giving ratio zeta to the two lowest bending modes of the
 * non-rotating blade b with its shroud. f1, f2 (Hz) may be NULL. */
int bl_blade_rayleigh(const bl_blade_def *b, double zeta, double *alpha, double *beta,
		      double *f1, double *f2, bl_err *e);

/* ---- dense eigenproblems (bl_eig.c) ---- */
/* K V = M V diag(w), symmetric, M positive definite; n x n column-major.
 * K, M are overwritten; w (n) ascending; V (n x n) M-orthonormal (may be NULL). */
int bl_eig_sym(int n, double *K, double *M, double *w, double *V, bl_err *e);
/* The largest dense eigenproblem, dofs (8000: n x n matrices of 512 MB; the
 * gyroscopic solvers take half). A dense solve can be neither interrupted
 * nor shortened, so a fuzz harness lowers it. */
extern int64_t bl_dense_max;
/* -1 with e set ("WHAT: N dofs: the dense eigensolver is limited to ...")
 * if n exceeds bl_dense_max; call before allocating the matrices. */
int bl_dense_check(int64_t n, const char *what, bl_err *e);
/* Share of the kinetic energy x^T M x carried by the bending dofs (dof %3 in
 * {0,1} of each blade, and the friction elements' v_e). */
double bl_bend_share(const bl_system *s, const double *Mx, const double *x);
/* The share of the kinetic energy in the friction elements' v_e. */
double bl_element_share(const bl_system *s, const double *Mx, const double *x);

/* ---- gyroscopic modes (bl_gyro.c, bl_modal.c) ---- */
/* The lowest nm modes of M q'' + G q' + K q = 0 by the Hermitian form
 * (bl_gyro.c): omega (nm) ascending, X (n x nm complex, interleaved re, im).
 * 1 if M or K is not positive definite, 0 ok, -1 error. */
int bl_gyro_hermitian(const bl_system *s, int nm, double *omega, double *X, bl_err *e);
/* bl_modal with the method named: 0 symmetric, 1 gyroscopic (Hermitian
 * form, QZ if K is not positive definite), 2 gyroscopic by QZ only. */
bl_modes *bl_modal_method(const bl_system *s, int nmodes, int method, bl_err *e);

#endif
