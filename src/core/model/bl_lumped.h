/* bl_lumped.h: internals of the model builder for lumped oscillators
 * (bl_lumped.c), ground contacts (bl_ground.c) and base excitation
 * (bl_base.c), shared with bl_assemble.c and bl_check.c. */
#ifndef BL_LUMPED_H
#define BL_LUMPED_H

#include "bl_model.h"

/* ---- lumped oscillator (bl_lumped.c) ---- */
/* m + dm on v, k on v, c on v (the spring and damper to the base). */
int bl_oscillator_add(const bl_blade_def *b, int64_t v, bl_triplet *M, bl_triplet *K, bl_triplet *B);
/* Its parameters; j is 1-based for the message. */
int bl_oscillator_check(const bl_blade_def *b, int j, bl_err *e);

/* ---- ground contacts (bl_ground.c) ---- */
/* Blades with a ground contact, and those of them with kt > 0. */
int bl_ground_count(const bl_model *m, int *nbristles);
/* Fills the ground contacts from s->contacts[c0] on, their laws from
 * s->laws[l0] on, bristle dofs from z0 on. */
int bl_ground_contacts(const bl_model *m, bl_system *s, int c0, int l0, int64_t z0, bl_err *e);
/* Mass kt on each elastic ground contact's bristle dof, from z0 on. */
int bl_ground_bristles(const bl_model *m, bl_triplet *M, int64_t z0);
int bl_ground_check(const bl_blade_def *b, int j, bl_err *e);

/* ---- base excitation (bl_base.c) ---- */
/* Appends the base forces of every oscillator to s->forces and copies the
 * base into s->base. */
int bl_base_forces(const bl_model *m, bl_system *s, bl_err *e);
int bl_base_check(const bl_model *m, bl_err *e);

#endif
