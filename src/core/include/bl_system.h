/* bl_system.h: the assembled equations of motion, the contract between the
 * model builder (bl_model, bl_assemble) and the integrators (bl_integrate).
 *
 *   M q'' + (B + G) q' + K q = f(t) + f_fric(q')
 *
 * M mass, B viscous damping (alpha M + beta K_s per blade), G gyroscopic
 * (already multiplied by omega0, skew), K total stiffness (K_s + omega0^2 (K_w
 * - K_d) + couplings k_e). All n x n, compressed sparse column, symmetric
 * ones stored in full (both triangles). f(t) acts on listed dofs; f_fric
 * comes from the contacts.
 */
#ifndef BL_SYSTEM_H
#define BL_SYSTEM_H

#include <stdint.h>
#include <stddef.h>

/* ---- errors ---- */
typedef struct bl_err {
	char msg[512];
} bl_err;
/* Formats into e (if e is not NULL) and returns -1, so `return bl_fail(e, ...)`. */
int bl_fail(bl_err *e, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* ---- sparse matrices (CSparse conventions, 64-bit indices as KLU's klu_l) ---- */
typedef struct bl_triplet {
	int64_t m, n;        /* rows, columns */
	int64_t nz, nzmax;   /* entries used, allocated */
	int64_t *i, *j;      /* row, column of each entry */
	double *x;           /* value; duplicates are summed on compression */
} bl_triplet;

typedef struct bl_csc {
	int64_t m, n;        /* rows, columns */
	int64_t nzmax;
	int64_t *p;          /* column pointers, n+1 */
	int64_t *i;          /* row indices, sorted within a column */
	double *x;
} bl_csc;

bl_triplet *bl_triplet_new(int64_t m, int64_t n, int64_t nzmax);
int bl_triplet_add(bl_triplet *t, int64_t i, int64_t j, double x); /* grows; -1 if out of memory */
void bl_triplet_free(bl_triplet *t);
bl_csc *bl_csc_from_triplet(const bl_triplet *t); /* sums duplicates, sorts rows */
bl_csc *bl_csc_copy(const bl_csc *a);
void bl_csc_free(bl_csc *a);
/* y += alpha * A x */
void bl_csc_gaxpy(const bl_csc *a, double alpha, const double *x, double *y);
/* Value at (i, j), 0 if not stored. */
double bl_csc_get(const bl_csc *a, int64_t i, int64_t j);
/* Dense column-major copy (for small eigenproblems and tests only). */
double *bl_csc_to_dense(const bl_csc *a);

/* ---- friction laws: one interface, more laws without touching integrators ---- */
/* mu(c): friction force per unit normal force as a function of slip
 * velocity c, so F_t = N mu(c). Odd in c. */
typedef struct bl_law bl_law;
struct bl_law {
	const char *name;                  /* "paper", "tanh", "coulomb" */
	double p[8];                       /* parameters, meaning per law */
	/* returns mu(c); *dmu = d mu / d c (right derivative at a kink) */
	double (*mu)(const bl_law *law, double c, double *dmu);
	/* slip velocities where mu is not smooth (e.g. -c_r, +c_r), at most 4 */
	int nkinks;
	double kinks[4];
	/* s(c) >= 0: the sliding characteristic of the law without its
	 * regularization at small slip (law (31): f_d + (f_s - f_d)
	 * e^{-d|c|}; tanh and Coulomb: f), even in c; *ds = ds/dc (right
	 * derivative at c = 0). The friction limit of a contact with
	 * stiffness (bl_contact.kt). NULL: the law has none (drag). */
	double (*slide)(const bl_law *law, double c, double *ds);
};

/* ---- contacts ---- */
/* One contact point X of a friction element on a shroud:
 *   c = v_s' + arm * phi_s' - v_e'
 * arm = +r_A for contact A (blade k), -r_B for contact B (blade k+1).
 * Generalized forces of F_t = N mu(c): -F_t on v_s, -arm F_t on phi_s,
 * +F_t on v_e (MODEL.md section 5).
 *
 * With contact stiffness kt > 0 (the contact-stiffness extension) F_t is
 * instead carried by an elastic bristle of deflection z (a LuGre-type
 * contact without bristle damping, i.e. Dahl's model with the law's
 * sliding characteristic g(c) = N s(c) as its friction limit):
 *   F_t = kt z,   z' = c - kt |c| z / g(c).
 * While |kt z| < g the contact is stuck elastically (z' = c: a spring kt);
 * in steady sliding z -> g(c) sign(c) / kt and F_t -> N s(c) sign(c), law
 * (31) beyond c_r. The power into the contact, F_t c = d/dt(1/2 kt z^2) +
 * kt^2 |c| z^2 / g, stores and dissipates, never feeds the structure. z is
 * the velocity of dof dof_z, an extension dof of mass kt and no stiffness:
 * its equation kt z' = kt c - kt^2 |c| z / g is a row of M u' = r (the
 * dof's displacement, the integral of z, does nothing). */
typedef struct bl_contact {
	int64_t dof_v;      /* shroud v */
	int64_t dof_phi;    /* shroud phi */
	int64_t dof_e;      /* friction element v_e */
	double arm;
	double normal;      /* N_X >= 0 */
	const bl_law *law;  /* shared, owned by the model */
	double kt;          /* contact stiffness, N/m; 0: the law acts on c directly */
	int64_t dof_z;      /* kt > 0: the bristle dof (z = its velocity) */
	int blade;          /* 0-based blade index */
	int element;        /* 0-based friction element index */
	char side;          /* 'A' or 'B'; 'D' drag, 'G' ground (element = blade) */
} bl_contact;

/* ---- excitation: a force along y on one dof ---- */
typedef enum {
	BL_FORCE_HARMONIC,  /* F0 sin(2 pi f t - phase) */
	BL_FORCE_PULSES,    /* F0 for t in [k T + delay, k T + delay + tau), k >= 0 */
	BL_FORCE_TABLE      /* linear interpolation in (t, F) samples, 0 outside */
} bl_force_kind;

typedef struct bl_force {
	bl_force_kind kind;
	int64_t dof;
	int blade;
	double F0, freq, phase;     /* harmonic */
	double period, tau, delay;  /* pulses */
	double t_off;               /* force is 0 for t >= t_off (INFINITY: never) */
	int ntab;                   /* table */
	const double *tab_t, *tab_f;/* owned by the model */
} bl_force;

/* Force value at t. */
double bl_force_eval(const bl_force *f, double t);
/* The next time > t at which the force is discontinuous (pulse edge,
 * switch-off), or INFINITY. The integrator stops and restarts there. */
double bl_force_next_edge(const bl_force *f, double t);

/* ---- per-blade bookkeeping ---- */
typedef struct bl_blade_dofs {
	int64_t first;      /* first global dof of the blade */
	int nnodes;         /* free nodes (root removed); node k has dofs first+3k+{0,1,2} */
	int64_t shroud_v, shroud_psi, shroud_phi;
	double sensor_offset; /* e of the sensor-offset extension: the sensor
			       * reads v + e phi of the shroud (m; 0: v) */
} bl_blade_dofs;
/* A lumped oscillator (bl_model.h) has one dof: first = shroud_v, nnodes
 * = 1, shroud_psi = shroud_phi = -1. The blade's dofs are first ...
 * first + bl_blade_nd(b) - 1. */
static inline int64_t bl_blade_nd(const bl_blade_dofs *b)
{
	return b->shroud_psi < 0 ? 1 : 3 * (int64_t)b->nnodes;
}

/* ---- support (base) excitation ----
 * The base of each lumped oscillator moves by the prescribed
 *   u(t) = a0 + sum_{h=1..nh} a_h cos(h w t) + b_h sin(h w t),
 * and its spring k and damper c pull the oscillator with k u + c u': the
 * system carries this as harmonic forces on the oscillator's v (one per
 * harmonic, F_h sin(h w t - phase_h), and k a0 as a constant force of
 * frequency 0), v stays the absolute displacement z. The work of these
 * forces is the energy balance's work. */
#define BL_BASE_MAX_H 16
typedef struct bl_base {
	int on;             /* 0: no base excitation */
	double w;           /* fundamental, rad/s (> 0) */
	double a0;          /* mean, m */
	int nh;             /* harmonics, 1 ... BL_BASE_MAX_H */
	double a[BL_BASE_MAX_H], b[BL_BASE_MAX_H]; /* cos, sin amplitudes of harmonic h = 1 + index, m */
} bl_base;
/* u(t), m; *ud = u'(t), m/s (ud may be NULL). */
double bl_base_u(const bl_base *b, double t, double *ud);

/* ---- the assembled system ----
 * Dof ordering (narrow band, the paper's q = [q_1, v_e, q_2] generalized):
 *   blade 1 (3 nel dofs: node 1 v psi phi, node 2 ..., node nel = shroud),
 *   v_e of element 1, blade 2, v_e of element 2, ..., blade N,
 *   and for a ring v_e of element N (between blade N and blade 1) last.
 * Element k (0-based) follows blade k; blades[].first and element_dof[]
 * give the positions.
 * Extension dofs come after all of these, outside every blade's range (a
 * blade reduction keeps them as they are): the bristle dofs z_A, z_B of
 * each friction element with contact stiffness (bl_friction_def.kt > 0),
 * in element order; contacts[].dof_z of that element's contacts points at
 * them.
 * Contacts: 2 per friction element (A, B) in element order, then one drag
 * contact per blade with quadratic damping (side 'D', element -1,
 * dof_phi = dof_e = -1: against the ground), then one ground friction
 * contact per blade with a ground contact (side 'G', element = the blade
 * index, dof_e = -1, dof_phi = the shroud phi if it has an arm, else -1);
 * the bristle dofs of elastic ground contacts follow the elements'. */
typedef struct bl_system {
	int64_t n;                 /* number of dofs */
	bl_csc *M, *B, *G, *K;     /* n x n each; G may have no entries at rest */
	int nblades;
	bl_blade_dofs *blades;
	int nelements;             /* friction elements */
	int64_t *element_dof;      /* v_e dof of each friction element */
	int ncontacts;
	bl_contact *contacts;
	int nforces;
	bl_force *forces;
	double omega0;             /* rad/s */
	/* Owned by the system, so it outlives the model it was built from:
	 * contacts[].law points into laws (one per friction element), and
	 * forces[].tab_t, tab_f into tabs. */
	bl_law *laws;
	double *tabs;
	/* Damping coefficients of each blade, B_B = alpha M_B + beta K_s,B
	 * (nblades each). */
	double *alpha, *beta;
	/* The base motion of the lumped oscillators (base.on = 0: none);
	 * their forces are in forces[] (bl_base in this file). */
	bl_base base;
} bl_system;

void bl_system_free(bl_system *s);

#endif
