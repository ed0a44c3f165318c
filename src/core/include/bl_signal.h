/* bl_signal.h: the signals a run records, by name, and their values from
 * the state (t, q, q') and the run's output information.
 *
 *   vB psiB phiB          shroud of blade B (1-based): v (m), psi, phi (rad)
 *   vsB                   what the sensor of blade B reads: v + e phi (m), e the
 *                         sensor offset of the blade (extension sensor-offset; 0: v)
 *   vB_N psiB_N phiB_N    node N of blade B (N = 1 ... elements; the last is the shroud)
 *   vdotB psidotB phidotB velocities (also with _N)
 *   veK vedotK            friction element K: v_e (m), its velocity (m/s)
 *   slipAK slipBK         slip velocity at contact A (blade K) or B (blade K+1), m/s
 *   ftAK ftBK             friction force there, N
 *   nAK nBK               normal force there, N
 *   forceB                excitation force on blade B, N: the sum of the
 *                         system's forces on that blade at t
 *   slipGB ftGB nGB       ground contact of blade B: slip v' (+ r phi'), friction, normal force
 *   baseB basedotB        base displacement u (m) and velocity (m/s) of lumped oscillator B
 *   ekin epot work visc fric balance   energies, J
 *
 * A state signal (dof values and velocities, v_e, the sensor) is linear in
 * (q, q'), so its sensitivity to a parameter is the signal of the state's
 * sensitivity. */
#ifndef BL_SIGNAL_H
#define BL_SIGNAL_H

#include "bl_integrate.h"
#include "bl_reduce.h"

#define BL_SIGNAL_NAME_MAX 64   /* a signal name, with its '\0' */

typedef enum {
	BL_SIG_Q,       /* q[index] */
	BL_SIG_QD,      /* q'[index] */
	BL_SIG_SLIP,    /* slip velocity of contact index */
	BL_SIG_FT,      /* friction force of contact index */
	BL_SIG_N,       /* normal force of contact index */
	BL_SIG_FORCE,   /* excitation force on blade index */
	BL_SIG_ENERGY,  /* energy term index (ekin ... balance) */
	BL_SIG_SENSOR,  /* v + e phi at the shroud of blade index */
	BL_SIG_QX,      /* interior dof of a reduced run, index in the full system */
	BL_SIG_QDX,     /* its velocity */
	BL_SIG_BASE,    /* base displacement u of lumped oscillator index, m */
	BL_SIG_BASED    /* its velocity u', m/s */
} bl_signal_kind;

/* One signal: its name as written, its unit, and how to compute it. */
typedef struct bl_signal {
	char name[BL_SIGNAL_NAME_MAX];
	const char *unit;
	bl_signal_kind kind;
	int64_t index;              /* dof, contact, blade or energy index */
	const bl_reduction *red;    /* during a reduced run: recovers interior dofs */
} bl_signal;

/* Parses name against sys into sig; -1 with e set (the list of kinds). */
int bl_signal_parse(const bl_system *sys, const char *name, bl_signal *sig, bl_err *e);
/* For a run of a reduced system: a dof signal parsed against the full
 * system reads the reduced state (a kept dof) or is recovered through the
 * reduction basis (an interior dof). */
void bl_signal_reduce(bl_signal *sig, const bl_reduction *r);
/* The signal's value at an output of a run of sys. */
double bl_signal_value(const bl_signal *sig, const bl_system *sys, double t, const double *q,
		       const double *qd, const bl_run_info *info);
/* 1 if the signal is a linear function of the state (see above). */
int bl_signal_is_state(const bl_signal *sig);
/* The default signals of a run: v of each shroud (at most
 * BL_SIGNAL_DEFAULT_MAX blades), the slip of each contact (at most as
 * many). *out is malloc'd; -1 if out of memory. */
#define BL_SIGNAL_DEFAULT_MAX 8
int bl_signal_defaults(const bl_system *sys, bl_signal **out, int *n);

#endif
