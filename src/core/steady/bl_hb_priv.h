/* bl_hb_priv.h: the inside of a bl_hb problem (bl_hb.h), shared by the
 * files of src/core/steady. */
#ifndef BL_HB_PRIV_H
#define BL_HB_PRIV_H

#include <complex.h>
#include <fftw3.h>
#include "bl_hb.h"

/* One contact's slip row over the contact dofs: c = sum_k w[k] u[ci[k]];
 * on a sector (bl_hb_sector.c) entry k may sit rot[k] sectors ahead: its
 * coefficients are the sector's own rotated by rot[k] h sigma. */
typedef struct hb_contact {
	int nw;                 /* entries, <= 3 */
	int ci[3];              /* index into the contact dofs */
	int rot[3];             /* sector shift of each entry (0: the sector itself) */
	double w[3];
	double normal;
	const bl_law *law;
} hb_contact;

/* A coupling of the sector to the sector `shift` ahead (bl_hb_sector.c):
 * entry (i, j) of matrix mat ('M', 'C' or 'K') between sector 0's row i and
 * sector shift's column j. */
typedef struct hb_cpl {
	int i, j, shift;
	char mat;
	double v;
} hb_cpl;

struct bl_hb {
	const bl_system *sys;
	int H, N, ncomp;        /* ncomp = 2H + 1 */
	int64_t n;              /* dofs of the problem (a sector: its own) */
	int64_t nq;             /* dofs of Q per component: the system's n */
	int nsec;               /* sectors of a tuned ring solved on one (0: none) */
	int eo;                 /* its engine order */
	double sigma;           /* 2 pi eo / nsec */
	int ncpl;
	hb_cpl *cpl;            /* the sector's couplings to the others */
	int nc;                 /* contact dofs */
	int64_t *cdof;          /* nc */
	int ncont;
	hb_contact *ct;
	double *Md, *Cd, *Kd;   /* dense n x n, column-major */
	double *ph0, *rate;     /* phase rule per force */
	/* AFT */
	double *tbuf;           /* N samples */
	fftw_complex *fbuf;     /* N/2 + 1 */
	fftw_plan r2c, c2r;
	double *sig, *sv;       /* slip coefficients (ncomp), sample velocities (N) */
	double *rv;             /* ncomp scratch: one entry's rotated coefficients */
	double *P;              /* ncomp^2: dFhat / d(velocity coefficients) */
	double *P2;             /* ncomp^2 scratch */
	double *ca, *cb;        /* N: the cells' d mbar / d c_j, d mbar / d c_{j+1} */
	/* the current frequency */
	double f, W;
	double complex *Dcz;    /* (H+1) nc^2: Dc_h */
	double complex *X;      /* (H+1) n nc: D_h^{-1} E_c */
	double complex *Zl;     /* (H+1) n: D_h^{-1} F_h */
	double *Feq;            /* ncomp nc */
	double fnorm;
	double lam;             /* friction scale of the homotopy start (1: the problem) */
	volatile int *interrupt;/* bl_hb_set_interrupt: polled by the monodromy's runs */
};

/* x[comp * nc + i]: comp 0 the mean, 2h-1 cos, 2h sin. */
static inline int hb_cos(int h) { return 2 * h - 1; }
static inline int hb_sin(int h) { return 2 * h; }

/* bl_hb_aft.c */
int hb_aft_init(bl_hb *hb);
void hb_aft_free(bl_hb *hb);
/* Slip coefficients of contact c from x into hb->sig, its sample velocities
 * into hb->sv. -1 if one is not finite. */
int hb_aft_slip(bl_hb *hb, const hb_contact *c, const double *x);
/* Fhat (ncomp) of F_t = N mu(c(t)) at hb->sv, mu averaged over each sample
 * interval (bl_hb_cell.c); with P not NULL also dFhat / d(velocity
 * coefficients) into P (ncomp^2, col-major): in Hill's method the Galerkin
 * matrix of the friction's damping. */
void hb_aft_force(bl_hb *hb, const hb_contact *c, double *Fhat, double *P);
/* J = P nabla in place of P: columns of the velocity of unit coefficients. */
void hb_aft_times_nabla(const bl_hb *hb, double *P);
/* bl_hb_cell.c: the mean mbar of mu over c linear from c0 to c1, and its
 * derivatives a = d mbar / d c0, b = d mbar / d c1. */
void hb_cell(const bl_law *law, double c0, double c1, double *mbar, double *a, double *b);
/* bl_hb_frc.c: one continuation pass from o->from to o->to (bl_hb_frc's
 * contract); bl_hb_frc_both.c runs it from both ends when needed. */
int hb_frc_pass(bl_hb *hb, const bl_hb_frc_opts *o, bl_hb_point_fn fn, void *ctx, bl_hb_frc_res *res, bl_err *e);
/* moves hb to the continuation parameter p: bl_hb_set_freq, or o->param */
int hb_frc_goto(bl_hb *hb, const bl_hb_frc_opts *o, double p, bl_err *e);
/* bl_hb_resid.c: r = Dcz (x) x - Feq for any condensed matrices Dcz ((H+1)
 * nc^2) and right side Feq (ncomp nc), e.g. their derivatives in f. */
void hb_lin_apply(const bl_hb *hb, const double complex *Dcz, const double *Feq, const double *x, double *r);

/* bl_hb.c: a problem on the whole system (eo < 0) or on one sector of a
 * tuned ring at engine order eo (checked by the caller). */
bl_hb *hb_new_problem(const bl_system *s, int H, int N, int eo, bl_err *e);
/* bl_hb_sector.c */
/* v (ncomp entries, stride apart) rotated by sgn shift h sigma per harmonic
 * h: sgn = +1 the coefficients of the sector `shift` ahead (Z e^{-i h shift
 * sigma}), sgn = -1 the transpose (a force there brought back). */
void hb_rot(const bl_hb *hb, int shift, double sgn, double *v, int64_t stride);
/* out = R_sa^T P R_sb (ncomp^2, col-major) */
void hb_rot_block(const bl_hb *hb, const double *P, int sa, int sb, double *out);
int hb_contact_rotated(const hb_contact *c);
/* the sector's diagonal blocks into Md, Cd, Kd and its couplings; -1 out of memory */
int hb_sector_blocks(bl_hb *hb);
/* adds the couplings to D_h (n x n complex) and, for Hill, to L0 */
void hb_sector_cond_add(const bl_hb *hb, int h, double complex *D);
void hb_sector_hill_add(const bl_hb *hb, double *L0);
/* 1 if M or C couple the sectors (Hill's method on the sector then refused) */
int hb_sector_mass_coupled(const bl_hb *hb);
/* the sector's Q (stride nq) copied into every other sector, rotated */
void hb_sector_fill(const bl_hb *hb, double *Q);
/* a contact of sector 0 (element 0's, blade 0's drag) */
int hb_sector_contact(const bl_contact *c);
/* bl_hb_set_system on a sector: s must be a tuned ring of the same size at
 * the same engine order; the blocks, couplings and contacts rebuilt, the
 * condensation redone. 0, or -1 with e (hb unchanged if refused) */
int hb_sector_set_system(bl_hb *hb, const bl_system *s, bl_err *e);

#endif
