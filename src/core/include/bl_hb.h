/* bl_hb.h: the periodic steady state of a bl_system by harmonic balance
 * (HB), with the friction forces by alternating frequency-time (AFT),
 * Newton's method, Hill's stability and pseudo-arclength continuation.
 *
 *   M q'' + C q' + K q = f(t) + f_fric(q'),   C = B + G,
 *   q(t) = Q_0 + sum_{h=1..H} [Q_c,h cos(h W t) + Q_s,h sin(h W t)],
 *
 * W = 2 pi f, f the frequency of the harmonic forces (F0 sin(W t - phase)).
 * Galerkin projection on 1, cos(hWt), sin(hWt) gives per harmonic h >= 1
 *
 *   [ K - (hW)^2 M    hW C       ] [Q_c,h]   [F_c,h]
 *   [ -hW C           K - (hW)^2 M] [Q_s,h] = [F_s,h] + friction,
 *
 * and K Q_0 = friction_0; in complex form D_h Z_h = F_h with Z = Q_c - i Q_s,
 * D_h = K - (hW)^2 M + i hW C. A force F0 sin(Wt - phi) has F_c,1 = -F0 sin
 * phi, F_s,1 = F0 cos phi.
 *
 * Condensation. Friction acts only on the contact dofs (the union of the
 * slip rows w_X: c_X = w_X^T q'). Per harmonic, Y_h = [D_h^{-1}]_cc (nc x nc)
 * and Z_lin = D_h^{-1} F_h, so Z_c = Z_lin,c + Y_h F_fric,c exactly; the
 * unknowns are the (2H+1) nc real coefficients x of the contact dofs and
 *
 *   R(x) = Dc x - F_eq + sum_X (w_X (x) Fhat_X(x)) = 0,   Dc = Y^{-1},
 *
 * F_eq = Dc Z_lin,c, Fhat_X the Fourier coefficients of F_tX(t) = N_X
 * mu(c_X(t)) (the generalized force -w_X F_tX moves to the left side).
 * The whole state follows from x: Z = Z_lin + D^{-1} E_c F_fric,c.
 *
 * AFT: the slip velocity coefficients of contact X are linear in x; an
 * inverse real FFT gives c_X(t_j) at N samples of a period; F_t = N_X mu(c)
 * averaged over each sample interval, c linear between samples (so the
 * force is continuous in x even where the law's micro-slip branch is far
 * narrower than a sample), a forward FFT its coefficients. The Jacobian is
 * exact for these sums, from the FFTs of the cells' derivatives by the
 * product-to-sum formulas (bl_hb_aft.c).
 *
 * Unknown layout (x and the full Q): component-major, component 0 the mean,
 * 2h-1 cos(hWt), 2h sin(hWt); x[comp * nc + i] is contact dof i
 * (bl_hb_contact_dof), Q[comp * n + dof] every dof.
 */
#ifndef BL_HB_H
#define BL_HB_H

#include <complex.h>
#include "bl_system.h"

/* Largest memory bl_hb_new and bl_hb_floquet may use (bytes). */
#define BL_HB_MAX_BYTES (2.0e9)
/* Harmonics and samples accepted. */
#define BL_HB_MAX_H 256
#define BL_HB_MAX_SAMPLES (1 << 20)

typedef struct bl_hb bl_hb;

/* A problem of H harmonics and N samples (N >= 2H+1, refused below: it
 * aliases) on s (kept by pointer: s must outlive hb). Refuses excitations
 * other than harmonic forces of one frequency (pulses, tables, switch-off),
 * contacts with contact stiffness (kt > 0), and a size whose dense matrices
 * would exceed BL_HB_MAX_BYTES (the message gives the estimate). The
 * frequency is that of the forces until bl_hb_set_freq. */
bl_hb *bl_hb_new(const bl_system *s, int H, int N, bl_err *e);
void bl_hb_free(bl_hb *hb);

/* ---- cyclic symmetry: a tuned ring on one sector (bl_hb_sector*.c) ----
 * A ring of N identical blades under F_j = F0 sin(W t - j sigma) with
 * N sigma = 2 pi EO (EO, the engine order, an integer) has the travelling
 * wave q_{j+1}(t) = q_j(t - sigma / W) as its steady state: harmonic h of
 * sector j + 1 is Z_{j+1,h} = e^{-i h sigma} Z_{j,h}. Sector 0 (blade 0
 * and friction element 0) carries every unknown. Its dynamic stiffness per
 * harmonic is
 *   D_h = sum_k [K_0k - (hW)^2 M_0k + i hW C_0k] e^{-i k h sigma}
 * (the rows of sector 0, the columns of sector k, of the assembled ring);
 * contact B of element 0 reads blade 1's dofs as blade 0's rotated, R_h =
 * e^{-i h sigma}, and its force on them comes back rotated by R_h^H (the
 * Galerkin projection). sigma is fixed: bl_hb_set_freq changes W only, so
 * a continuation in f runs at a fixed engine order. Hill's method on the
 * sector gives the multipliers of the perturbations with the same
 * travelling-wave pattern only (harmonic h of blade j shifted by j h
 * sigma), 2 n_sector of them, not those of every pattern of the ring. */
/* Tolerances: EO an integer within BL_HB_EO_TOL; blades identical when
 * their matrices, contacts and forces agree within BL_HB_TUNED_TOL of the
 * largest entry. */
#define BL_HB_EO_TOL 1e-9
#define BL_HB_TUNED_TOL 1e-10
/* The engine order of s's excitation (0 ... N-1, i.e. N sigma / 2 pi reduced
 * mod N) if s is a ring (N >= 2 blades, N friction elements) whose blades
 * each have one harmonic force, all of one frequency, blade j lagging by j
 * sigma with N sigma / 2 pi an integer; else -1 with e saying why. */
int bl_hb_engine_order(const bl_system *s, bl_err *e);
/* That, and the ring tuned: its N sectors (blade j with element j) have the
 * same dofs, matrices, contacts and force, shifted. The engine order or -1. */
int bl_hb_sector_check(const bl_system *s, bl_err *e);
/* The problem on sector 0 of a ring that passes bl_hb_sector_check (else
 * NULL with e saying why); the same API as bl_hb_new's problem: the
 * unknowns are sector 0's contact dofs, bl_hb_expand gives the Q of the
 * whole ring (every blade), bl_hb_floquet 2 n_sector multipliers (see above;
 * refused if M or C couple the sectors). */
bl_hb *bl_hb_sector_new(const bl_system *s, int H, int N, bl_err *e);
/* N for a sector problem, 0 for a whole one; its engine order (-1: none). */
int bl_hb_sectors(const bl_hb *hb);
int bl_hb_sector_order(const bl_hb *hb);

int bl_hb_harmonics(const bl_hb *hb);
int bl_hb_samples(const bl_hb *hb);
/* Unknowns of the condensed problem, (2H+1) nc, and the contact dofs. */
int64_t bl_hb_size(const bl_hb *hb);
int bl_hb_ncdof(const bl_hb *hb);
int64_t bl_hb_contact_dof(const bl_hb *hb, int i);
/* Estimated bytes of the problem itself and of Hill's eigenproblem. */
double bl_hb_bytes(const bl_system *s, int H, int N);
double bl_hb_floquet_bytes(const bl_system *s, int H);

/* The phase of force k follows the frequency: phase_k(f) = ph0_k + rate_k
 * f (the magnet geometry: blade j lags by j 2 pi f dtheta / omega0, so
 * ph0 = 0, rate = j 2 pi dtheta / omega0). Default: the forces' own
 * phases, constant. Takes effect at the next bl_hb_set_freq. */
void bl_hb_phase_rule(bl_hb *hb, int k, double ph0, double rate);
/* Sets the excitation frequency f (Hz, > 0) and condenses the linear part
 * there (dense complex LU of D_h per harmonic). -1 if some D_h is singular
 * (a free body at h = 0, a resonance of an undamped system). */
int bl_hb_set_freq(bl_hb *hb, double f, bl_err *e);
double bl_hb_freq(const bl_hb *hb);
/* ||F_eq||_2, the scale of the residual (1 if there is no force). */
double bl_hb_force_norm(const bl_hb *hb);

/* The linear solution (friction left out): x = Z_lin,c. */
void bl_hb_linear(const bl_hb *hb, double *x);
/* r = R(x) (size bl_hb_size) and, if J is not NULL, the Jacobian dR/dx,
 * column-major, size^2. 0, or -1 if a sample is not finite. */
int bl_hb_residual(bl_hb *hb, const double *x, double *r, double *J);
/* Q (n (2H+1), n the system's dofs: on a sector, every sector's) from the
 * condensed solution x. */
void bl_hb_expand(bl_hb *hb, const double *x, double *Q);
/* q(t), q'(t) (n each, either may be NULL) from Q. */
void bl_hb_state(const bl_hb *hb, const double *Q, double t, double *q, double *qd);

/* ---- Newton (bl_hb_newton.c) ---- */
typedef struct bl_hb_opts {
	double tol;             /* ||R|| <= tol ||F_eq|| (default 1e-8) */
	int max_iter;           /* Newton iterations (default 30) */
	volatile int *interrupt;/* polled once per iteration; NULL: none */
} bl_hb_opts;

typedef struct bl_hb_stats {
	int iters;              /* Newton iterations of the last solve */
	double resid;           /* ||R|| / ||F_eq|| at the end */
	double step;            /* ||dx|| / ||x|| of the last step */
	int interrupted;
} bl_hb_stats;

void bl_hb_opts_default(bl_hb_opts *o);
/* Solves R(x) = 0 at the current frequency from the start x (in place):
 * full Newton steps, halved while they raise ||R|| (at most
 * BL_HB_LINESEARCH halvings). -1 on failure (e names the frequency, the
 * residual and the step); interrupted: -1 with st->interrupted = 1. */
#define BL_HB_LINESEARCH 30
int bl_hb_solve(bl_hb *hb, double *x, const bl_hb_opts *o, bl_hb_stats *st, bl_err *e);
/* dense LAPACK solve A x = b in place (A destroyed), n unknowns; -1 if singular */
int bl_hb_dense_solve(int n, double *A, double *b);
/* bl_hb_solve from the linear solution, and if that fails by a homotopy
 * from the linear problem to the frictional one (bl_hb_start.c); x gets
 * the solution, st->iters counts every iteration. */
int bl_hb_solve_start(bl_hb *hb, double *x, const bl_hb_opts *o, bl_hb_stats *st, bl_err *e);

/* The sign of det dR/dx at x (current frequency): +1 or -1, 0 if singular
 * or not finite. Along a curve it changes at a fold, where a Floquet
 * multiplier crosses +1 (LU, LAPACK dgetrf). */
int bl_hb_jac_sign(bl_hb *hb, const double *x);

/* ---- stability (bl_hb_hill.c) ---- */
typedef struct bl_hb_floquet_res {
	double mult_max;        /* largest |Floquet multiplier| */
	int stable;             /* mult_max <= 1 + BL_HB_STABLE_TOL */
	int nmult;              /* 2n */
	double complex *mult;   /* 2n multipliers (caller frees), or NULL */
	double closure;         /* monodromy: max|y(T) - y(0)| / max|y(0)| of the run from
				   the HB state (how periodic it is); Hill: 0 */
	long steps;             /* monodromy: BDF steps of its runs; Hill: 0 */
} bl_hb_floquet_res;
#define BL_HB_STABLE_TOL 1e-6
/* Hill's method at the solution x (current frequency): the quadratic
 * eigenproblem of the perturbation in the same Fourier basis, first-order
 * form of size 2 (2H+1) n, its 2n eigenvalues with the most centred
 * eigenvectors (see
 * bl_hb_hill.c), multipliers exp(lambda / f). want_mult: fill r->mult. */
int bl_hb_floquet(bl_hb *hb, const double *x, int want_mult, bl_hb_floquet_res *r, bl_err *e);

/* ---- stability from the monodromy matrix (bl_hb_mono.c) ---- */
/* BDF tolerance of the monodromy's runs (relative; the absolute ones the
 * same fraction of the HB state's largest displacement and velocity). */
#define BL_HB_MONO_RTOL 1e-8
/* The multipliers as the eigenvalues of Phi(T), integrated over one period
 * T from the HB state at x (current frequency, the phase rule's phases) by
 * CVODES sensitivities to the initial state, s_k(0) = e_k, in batches of
 * BL_SENS_MAX; r->closure says how far y(T) comes back to y(0). Same
 * result as bl_hb_floquet (want_mult: fill r->mult). */
int bl_hb_monodromy(bl_hb *hb, const double *x, int want_mult, bl_hb_floquet_res *r, bl_err *e);
/* A flag (Ctrl-C) the monodromy's runs poll after every step; nonzero
 * stops them and bl_hb_monodromy fails with "interrupted". NULL: none. */
void bl_hb_set_interrupt(bl_hb *hb, volatile int *flag);

/* ---- the choice of method (bl_hb_stab.c) ---- */
typedef enum { BL_HB_STAB_AUTO = 0, BL_HB_STAB_HILL, BL_HB_STAB_MONO, BL_HB_STAB_NO } bl_hb_stab_method;
/* Estimated seconds of one evaluation by m on hb (INFINITY: Hill does not
 * fit in BL_HB_MAX_BYTES); auto: that of its choice; no: 0. */
double bl_hb_stability_cost(const bl_hb *hb, bl_hb_stab_method m);
/* auto's choice: Hill or the monodromy, whichever is estimated faster. */
bl_hb_stab_method bl_hb_stability_choice(const bl_hb *hb);
const char *bl_hb_stab_name(bl_hb_stab_method m);
/* bl_hb_floquet or bl_hb_monodromy by m (auto: bl_hb_stability_choice). */
int bl_hb_stability(bl_hb *hb, bl_hb_stab_method m, const double *x, int want_mult, bl_hb_floquet_res *r,
		    bl_err *e);

/* ---- continuation in frequency or a parameter (bl_hb_frc.c, on bl_cont.h) ---- */
typedef struct bl_hb_point {
	double f;               /* Hz */
	const double *x;        /* condensed solution */
	int iters;              /* corrector iterations */
	double resid;
	double p;               /* the continuation parameter (f when continuing in frequency) */
} bl_hb_point;
/* Called at each point; nonzero stops the continuation (kept so far). */
typedef int (*bl_hb_point_fn)(void *ctx, bl_hb *hb, const bl_hb_point *p);
typedef int (*bl_hb_param_fn)(void *ctx, bl_hb *hb, double p, bl_err *e);

typedef struct bl_hb_frc_opts {
	double from, to;        /* Hz (or the units of param); either direction */
	double ds;              /* first arclength step (scaled units; 0: default) */
	double ds_min, ds_max;  /* 0: defaults */
	int iter_want;          /* corrector iterations aimed at (default 4) */
	int max_points;         /* default 10000 */
	bl_hb_opts newton;
	/* The parameter continued: NULL, the frequency f (from, to in Hz); else
	 * param(param_ctx, hb, p, e) moves the problem to p at the current
	 * frequency (a model parameter: the system rebuilt at p and swapped in by
	 * bl_hb_set_system), 0 or -1 with e set; from, to are in its units.
	 * R_p by central differences at fixed x that stay >= param_min (default
	 * -INFINITY); the predictor may ask for p beyond the range end, clamped
	 * to param_min. pname, punit name it in messages ("pull", "N"). */
	bl_hb_param_fn param;
	void *param_ctx;
	double param_min;
	const char *pname, *punit;
} bl_hb_frc_opts;

typedef struct bl_hb_frc_res {
	int points;
	long iters;             /* corrector iterations in all */
	int turning;            /* turning points passed (df/ds changed sign) */
	int passes;             /* 2: the curve was continued from both ends (bl_hb_frc_both.c) */
	int gap;                /* the two passes did not meet: no curve between */
	double gap_from, gap_to;/* the first pass's last p and the second's (Hz in frequency) */
	int interrupted;
} bl_hb_frc_res;

void bl_hb_frc_opts_default(bl_hb_frc_opts *o);
/* Pseudo-arclength continuation (bl_cont.h) of R(x, p) = 0, p the frequency
 * f or o->param, from o->from to o->to (the first point solved by Newton from
 * the linear solution). Scaled unknowns (x / x_ref, p / p_ref); predictor
 * along the tangent (null vector of [R_x R_p], R_p: bl_hb_frc.c), corrector Newton on R = 0
 * with t . (y - y_pred) = 0, step grown or cut from the iterations. -1 on
 * failure (e: the parameter, residual, step); the points so far were given to
 * fn. Two passes if the first stops at a corner of the curve: from `to`
 * backwards, to meet it (bl_hb_frc_both.c; res->passes, res->gap). */
int bl_hb_frc(bl_hb *hb, const bl_hb_frc_opts *o, bl_hb_point_fn fn, void *ctx, bl_hb_frc_res *res,
	      bl_err *e);

/* Swaps s in for the problem's system (kept by pointer: s must outlive hb;
 * the old one may then be freed) and condenses at the current frequency.
 * s must have the structure of the old one: the same dofs, contacts on the
 * same dofs, harmonic forces on the same dofs (bl_hb_set_system.c checks
 * and names the difference); M, B, G, K, the normal forces, the laws, the
 * arms and the amplitudes may differ. The phase rule is kept (set it again
 * before, e.g. for a new speed). -1 with hb unchanged if refused, or (e
 * set) if the condensation fails. */
int bl_hb_set_system(bl_hb *hb, const bl_system *s, bl_err *e);

#endif
