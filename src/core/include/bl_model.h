/* bl_model.h: the model a user builds (materials, sections, blades, shrouds,
 * friction elements, damping, speed, excitation) and its assembly into a
 * bl_system (bl_system.h). No interpreter here.
 *
 * Units are SI throughout: m, kg, s, N, rad. Speeds in rpm only at the
 * interface (bl_model.rpm).
 */
#ifndef BL_MODEL_H
#define BL_MODEL_H

#include "bl_system.h"

typedef struct bl_material {
	double E;       /* Young's modulus, Pa */
	double nu;      /* Poisson ratio; G = E / (2 (1 + nu)) unless G > 0 given */
	double G;       /* shear modulus, Pa (0: from E and nu) */
	double rho;     /* density, kg/m^3 */
} bl_material;

/* Cross-section: A, J_z = int eta^2 dA (bending in xy), J_eta = int zeta^2 dA,
 * J_p = J_z + J_eta, J_k torsion constant. */
typedef struct bl_section {
	double A, Jz, Jeta, Jp, Jk;
} bl_section;

/* Rectangle b (along z) x h (along y, the bending direction): A = b h,
 * J_z = b h^3 / 12, J_eta = h b^3 / 12, J_k by Saint-Venant's series. */
int bl_section_rect(double b, double h, bl_section *s, bl_err *e);

/* Rigid shroud at the blade tip (the last node is its centre of gravity). */
typedef struct bl_shroud {
	double m;       /* m_s, kg */
	double Ixi;     /* about the blade axis x, kg m^2 */
	double Ieta;    /* about y */
	double Izeta;   /* about z */
} bl_shroud;

typedef struct bl_blade_def {
	bl_material mat;
	int nel;                /* number of beam elements, >= 1 */
	double *len;            /* nel element lengths, m (sum = L) */
	bl_section *sec;        /* nel sections (a tapered blade varies them) */
	double r0;              /* root radius, m */
	bl_shroud shroud;       /* m = 0: no shroud */
	int lumped;             /* 0: consistent mass (default), 1: lumped: half of
				 * each element's rho A l, rho J_z l, rho J_p l on v,
				 * psi, phi of each of its nodes, no coupling */
	/* Extensions (bl_extension.h); 0 is off, the base model. */
	double dm;              /* detuning-mass: mass added to the shroud, kg
				 * (m_s + dm >= 0): in M, and in the centrifugal
				 * force of S0; alpha, beta stay the blade's own */
	double cq;              /* quadratic-damping: drag F = -c_q |v'| v' on the
				 * shroud v, kg/m (>= 0): a ground contact with
				 * the law bl_law_quadratic and N = c_q */
	double sensor_offset;   /* sensor-offset: the sensor sees v + e phi at the
				 * shroud, e in m (signal vsB); no dynamics */
	/* Lumped oscillator (bl_lumped.c): oscillator = 1 makes the blade one
	 * dof v (its "shroud" v, no psi, no phi, no elements: nel = 0, len =
	 * sec = NULL, mat, r0, shroud, lumped unused): mass osc_m (plus dm),
	 * a spring osc_k and a damper osc_c to its base (the root). Its own
	 * c is its damping: the model's damping (ratio=, alpha=, beta=) is for
	 * beam blades and adds nothing here. No speed effects (no centrifugal
	 * stiffening, no gyroscopic terms). */
	int oscillator;
	double osc_m, osc_k, osc_c;   /* kg, N/m, N s/m */
	/* Ground contact (bl_ground.c): ground = 1 adds a friction contact
	 * between the shroud (or the oscillator) and the ground, fixed, under
	 * the normal load ground_N: slip c = v' + ground_arm phi' (the arm
	 * of a beam blade's shroud; 0 for an oscillator), F_t = N mu(c) with
	 * ground_law, or elastic with ground_kt > 0 (bristle dof, as the
	 * contact-stiffness extension). Signals slipGB ftGB nGB, B the blade. */
	int ground;
	double ground_N;              /* N >= 0 */
	double ground_arm;            /* m */
	double ground_kt;             /* N/m, 0: rigid */
	bl_law ground_law;
} bl_blade_def;

/* Friction element k between blade k (contact A) and blade k+1 (contact B). */
typedef struct bl_friction_def {
	double me;      /* mass, kg */
	double ke;      /* spring to each shroud's v, N/m */
	double re;      /* radius of its centre of gravity, m */
	double beta, delta; /* wedge angles, rad */
	double rA, rB;  /* contact arms, m */
	double Fp;      /* static pull, N */
	bl_law law;     /* friction law of both contacts */
	/* contact-stiffness extension (bl_extension.h); kt = 0 is off: the
	 * law acts on the slip velocity itself (rigid contact). With kt > 0
	 * each contact is elastic, F_t = kt z with the bristle deflection z of
	 * bl_contact (bl_system.h), limited by the law's sliding
	 * characteristic: it can stick. */
	double kt;      /* tangential contact stiffness, N/m (>= 0) */
} bl_friction_def;

typedef enum { BL_DAMP_NONE, BL_DAMP_RATIO, BL_DAMP_ALPHABETA } bl_damp_kind;
typedef struct bl_damping_def {
	bl_damp_kind kind;
	double zeta;        /* BL_DAMP_RATIO: ratio of the two lowest bending modes */
	double alpha, beta; /* BL_DAMP_ALPHABETA */
} bl_damping_def;

typedef enum { BL_EXC_NONE, BL_EXC_HARMONIC, BL_EXC_PULSES, BL_EXC_TABLE } bl_exc_kind;
/* Excitation of the whole row or ring, applied to v of each blade's shroud.
 * Blade j (0-based) gets F0 sin(2 pi f t - j sigma) with sigma = phase if
 * phase_given, else 2 pi f pitch / omega0, and 0 (all blades in phase) at
 * omega0 = 0; pulses are delayed by j delay (given) or j pitch / omega0
 * (0 at rest). A table acts on every blade (tab_blade = -1) or on one
 * (0-based), without delay. Arrays tab_t, tab_f are owned by the model
 * (bl_model_free frees them); bl_assemble copies them into the system. */
typedef struct bl_excitation_def {
	bl_exc_kind kind;
	double F0;          /* N */
	double freq;        /* harmonic, Hz */
	int phase_given;    /* 0: blade j lags by j sigma, sigma = 2 pi f dtheta / omega0 */
	double phase;       /* given inter-blade phase, rad (blade j lags by j phase) */
	double period, tau; /* pulses: T_b, width; blade j delayed by j dtheta / omega0 */
	int delay_given;
	double delay;       /* given inter-blade delay, s */
	double t_off;       /* switch-off, s (INFINITY: never) */
	int ntab;           /* table: samples (t, F) applied to blade tab_blade (-1: all) */
	double *tab_t, *tab_f;
	int tab_blade;
	unsigned blade_mask_all; /* reserved */
} bl_excitation_def;

typedef struct bl_model {
	int nblades;            /* >= 1 */
	bl_blade_def *blades;   /* nblades definitions (mistuning: they may differ) */
	int ring;               /* 0: row (nblades-1 elements), 1: closed ring (nblades) */
	int nfric;              /* friction elements present: 0, or as ring/row implies
				 * (row: nblades - 1, ring: nblades; a ring needs
				 * nblades >= 2) */
	bl_friction_def *fric;  /* nfric */
	bl_damping_def damping;
	double rpm;             /* disk speed */
	double pitch;           /* blade pitch dtheta, rad */
	bl_excitation_def exc;
	/* Support (base) excitation (bl_base.c, bl_system.h): the prescribed
	 * displacement u(t) of the base of every blade, which must all be
	 * lumped oscillators; base.on = 0: none. */
	bl_base base;
} bl_model;

/* The reference parameter set of MODEL.md section 7: nblades blades of 5
 * elements, friction elements with law (31) f_d 0.3, f_s 0.6, d 2, c_r 1e-3,
 * damping ratio 0.005, rpm 0, no excitation. Free with bl_model_free. */
bl_model *bl_model_reference(int nblades, int ring, int nel, bl_err *e);
void bl_model_free(bl_model *m);
/* A deep copy of m (bl_model_copy.c): changing it leaves m unchanged. NULL
 * with e set if out of memory. */
bl_model *bl_model_copy(const bl_model *m, bl_err *e);
/* A deep copy of a blade definition into dst (its arrays allocated); -1 if
 * out of memory (dst then cleared). Clearing frees the arrays. */
int bl_blade_def_copy(bl_blade_def *dst, const bl_blade_def *src);
void bl_blade_def_clear(bl_blade_def *b);
/* The friction law (31) of the reference model: f_s, f_d, d, c_r (the
 * defaults of a law=paper without values). */
#define BL_PAPER_NP 4
extern const double bl_paper_defaults[BL_PAPER_NP];
/* Checks every parameter; names the first bad one and the allowed range.
 * Messages number blades and friction elements from 1 ("blade 2, element 3:
 * length 0 m: must be > 0"). bl_assemble calls it first. */
int bl_model_check(const bl_model *m, bl_err *e);

/* Assembles the equations of motion at the model's speed. The system owns
 * all it points to and outlives the model. Dof ordering: bl_system.h.
 * Damping BL_DAMP_RATIO: alpha, beta of each blade from its own two lowest
 * bending modes at rest with shroud (bl_system.alpha, beta). */
/* bl_model_check without the cost of damping ratio= (a dense eigensolution
 * of each blade, refused when too large): the commands that change one part
 * of a model check it with this, the assembly with bl_model_check. Both
 * refuse a model whose assembly would take too much memory. */
int bl_model_check_params(const bl_model *m, bl_err *e);
bl_system *bl_assemble(const bl_model *m, bl_err *e);

/* ---- modal analysis (friction off: contacts ignored, springs k_e kept) ---- */
/* A mode is labelled by where its kinetic energy is: ELEMENT if more than
 * half is in the friction elements' v_e (the element moving on its springs
 * k_e), else BENDING if more than half of it is in v, psi, else TORSION. */
typedef enum { BL_MODE_BENDING, BL_MODE_TORSION, BL_MODE_ELEMENT } bl_mode_type;
/* "bending", "torsion", "element" */
const char *bl_mode_type_name(bl_mode_type t);
typedef struct bl_modes {
	int n;              /* modes computed */
	int64_t ndof;
	double *freq_hz;    /* n, ascending */
	double *damping;    /* n, modal damping ratio (0 if undamped analysis) */
	double *shapes;     /* ndof x n, column-major, mass-normalized (real part if gyroscopic) */
	bl_mode_type *type; /* by the kinetic energy: bl_mode_type */
	double *bend_share; /* that share */
} bl_modes;

/* Lowest nmodes of the system without friction. gyroscopic != 0 includes
 * G (quadratic eigenproblem in first-order form). B is never in the
 * eigenproblem: damping[] is the Rayleigh quotient x^H B x / (2 omega x^H M x).
 * The symmetric solver reports a zero-stiffness mode (free element with
 * k_e = 0) at 0 Hz and a divergent one at a negative frequency; the
 * gyroscopic solver reports the oscillating modes (Im lambda > 0) and the
 * free ones at 0 Hz but not divergent ones, so it may return fewer than
 * nmodes (bl_modes.n). */
bl_modes *bl_modal(const bl_system *s, int nmodes, int gyroscopic, bl_err *e);
void bl_modes_free(bl_modes *m);

/* Campbell table: for each of nrpm speeds, the lowest nmodes frequencies
 * (Hz) into out[k * nmodes + i], with G (gyroscopic solver); NAN where a
 * mode is missing. */
int bl_campbell(const bl_model *m, const double *rpm, int nrpm, int nmodes, double *out, bl_err *e);

/* ---- lumped oscillators, ground contacts, base excitation ---- */
/* Makes b a lumped oscillator of mass m, stiffness k and damping c to its
 * base (bl_blade_def.oscillator), clearing b first (b's arrays freed). */
void bl_blade_oscillator(bl_blade_def *b, double m, double k, double c);
/* Its parameters (messages name no blade). */
int bl_blade_oscillator_check(const bl_blade_def *b, bl_err *e);
/* u(t) = U sin(2 pi f t): one harmonic, so the equivalent force on an
 * oscillator is U sqrt(k^2 + (c 2 pi f)^2) sin(2 pi f t - phase), phase =
 * -atan2(c 2 pi f, k): a harmonic force (harmonic balance takes it). */
void bl_base_harmonic(bl_base *b, double U, double f);

#endif
