/* bl_signal.c: signal names (bl_signal.h) parsed against a system, and
 * their values from a state: a dof or its velocity, the sensor's
 * v + e phi, a contact's slip, friction or normal force, the sum of the
 * excitation forces on a blade, an energy term, the base motion of a
 * lumped oscillator. */
#include "bl_signal.h"

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define NENERGY 6
static const char *const energy_names[NENERGY] = { "ekin", "epot", "work", "visc", "fric", "balance" };

/* Splits "slipA12_3" into prefix "slipA", number 12, node 3 (0 if absent). */
static int split_name(const char *s, char *pre, size_t np, long *num, long *node)
{
	size_t i = 0;
	while (s[i] && !isdigit((unsigned char)s[i]))
		i++;
	if (i == 0 || i >= np || !s[i])
		return -1;
	memcpy(pre, s, i);
	pre[i] = '\0';
	char *end;
	*num = strtol(s + i, &end, 10);
	*node = 0;   /* 0: no node given, the shroud */
	if (*end == '_') {
		const char *p = end + 1;
		*node = strtol(p, &end, 10);
		if (end == p)
			return -1;
		if (*node == 0)
			*node = -1;   /* the clamped root: not a dof */
	}
	return *end ? -1 : 0;
}

static int find_contact(const bl_system *sys, long elem, char side)
{
	for (int c = 0; c < sys->ncontacts; c++)
		if (sys->contacts[c].element == elem - 1 && sys->contacts[c].side == side)
			return c;
	return -1;
}

/* v psi phi and their velocities, of node node of blade b: 1 if it is
 * one, 0 if the prefix is another, -1 with e set. */
static int dof_signal(const bl_system *sys, const char *pre, long b, long node, bl_signal *sig, bl_err *e)
{
	static const char *const q[] = { "v", "psi", "phi" }, *const qd[] = { "vdot", "psidot", "phidot" };
	static const char *const uq[] = { "m", "rad", "rad" }, *const uqd[] = { "m/s", "rad/s", "rad/s" };
	for (int c = 0; c < 3; c++) {
		int isq = strcmp(pre, q[c]) == 0, isqd = strcmp(pre, qd[c]) == 0;
		if (!isq && !isqd)
			continue;
		if (b < 1 || b > sys->nblades)
			return bl_fail(e, "signal '%s': no blade %ld (the model has blades 1 ... %d)", sig->name, b,
				       sys->nblades);
		const bl_blade_dofs *bd = &sys->blades[b - 1];
		if (bd->shroud_psi < 0 && c > 0)
			return bl_fail(e, "signal '%s': blade %ld is a lumped oscillator: it has v and vdot only (no %s)",
				       sig->name, b, q[c]);
		if (node == 0)
			node = bd->nnodes;
		if (node < 1 || node > bd->nnodes)
			return bl_fail(e, "signal '%s': no node %ld (blade %ld has free nodes 1 ... %d; the root is clamped)",
				       sig->name, node < 0 ? 0 : node, b, bd->nnodes);
		sig->kind = isq ? BL_SIG_Q : BL_SIG_QD;
		sig->index = bd->first + 3 * (node - 1) + c;
		sig->unit = isq ? uq[c] : uqd[c];
		return 1;
	}
	return 0;
}

/* ve vedot slip ft n of friction element k; as dof_signal. */
static int element_signal(const bl_system *sys, const char *pre, long k, bl_signal *sig, bl_err *e)
{
	int isve = strcmp(pre, "ve") == 0, isvd = strcmp(pre, "vedot") == 0;
	if (isve || isvd) {
		if (k < 1 || k > sys->nelements)
			return bl_fail(e, "signal '%s': no friction element %ld (the model has %d)", sig->name, k,
				       sys->nelements);
		sig->kind = isve ? BL_SIG_Q : BL_SIG_QD;
		sig->index = sys->element_dof[k - 1];
		sig->unit = isve ? "m" : "m/s";
		return 1;
	}
	static const char *const p[] = { "slip", "ft", "n" };
	static const bl_signal_kind kind[] = { BL_SIG_SLIP, BL_SIG_FT, BL_SIG_N };
	static const char *const unit[] = { "m/s", "N", "N" };
	for (int i = 0; i < 3; i++) {
		size_t n = strlen(p[i]);
		if (strncmp(pre, p[i], n) != 0 || (pre[n] != 'A' && pre[n] != 'B' && pre[n] != 'G') || pre[n + 1])
			continue;
		int c = find_contact(sys, k, pre[n]);
		if (c < 0 && pre[n] == 'G')
			return bl_fail(e, "signal '%s': blade %ld has no ground contact (the model has blades 1 ... %d; "
				       "add one with 'ground blade=%ld ...')", sig->name, k, sys->nblades, k);
		if (c < 0)
			return bl_fail(e, "signal '%s': no friction element %ld (the model has %d)", sig->name, k,
				       sys->nelements);
		sig->kind = kind[i];
		sig->index = c;
		sig->unit = unit[i];
		return 1;
	}
	return 0;
}

/* forceB, vsB, baseB, basedotB: 1 if it is one, 0 if not, -1 with e set. */
static int blade_signal(const bl_system *sys, const char *pre, long num, bl_signal *sig, bl_err *e)
{
	int isbase = strcmp(pre, "base") == 0, isbased = strcmp(pre, "basedot") == 0;
	if (isbase || isbased) {
		if (num < 1 || num > sys->nblades)
			return bl_fail(e, "signal '%s': no blade %ld (the model has blades 1 ... %d)", sig->name, num,
				       sys->nblades);
		if (!sys->base.on || sys->blades[num - 1].shroud_psi >= 0)
			return bl_fail(e, "signal '%s': blade %ld has no base excitation (excite base ... on lumped "
				       "oscillators)", sig->name, num);
		sig->kind = isbase ? BL_SIG_BASE : BL_SIG_BASED;
		sig->index = num - 1;
		sig->unit = isbase ? "m" : "m/s";
		return 1;
	}
	int isforce = strcmp(pre, "force") == 0, issensor = strcmp(pre, "vs") == 0;
	if (!isforce && !issensor)
		return 0;
	if (num < 1 || num > sys->nblades)
		return bl_fail(e, "signal '%s': no blade %ld (the model has blades 1 ... %d)", sig->name, num,
			       sys->nblades);
	sig->kind = isforce ? BL_SIG_FORCE : BL_SIG_SENSOR;
	sig->index = num - 1;
	sig->unit = isforce ? "N" : "m";
	return 1;
}

int bl_signal_parse(const bl_system *sys, const char *name, bl_signal *sig, bl_err *e)
{
	memset(sig, 0, sizeof *sig);
	snprintf(sig->name, sizeof sig->name, "%s", name);
	for (int i = 0; i < NENERGY; i++)
		if (strcmp(name, energy_names[i]) == 0) {
			sig->kind = BL_SIG_ENERGY;
			sig->index = i;
			sig->unit = "J";
			return 0;
		}
	char pre[16];
	long num, node;
	int r = 0;
	if (split_name(name, pre, sizeof pre, &num, &node) == 0) {
		if (node == 0)
			r = blade_signal(sys, pre, num, sig, e);
		if (r == 0)
			r = dof_signal(sys, pre, num, node, sig, e);
		if (r == 0 && node == 0)
			r = element_signal(sys, pre, num, sig, e);
	}
	if (r < 0)
		return -1;
	if (r == 0)
		return bl_fail(e, "unknown signal '%s': expected vB psiB phiB (shroud of blade B), vsB (its sensor), "
			       "vB_N (node N), vdotB ..., veK, slipAK slipBK ftAK ftBK nAK nBK (friction element K), "
			       "slipGB ftGB nGB (ground contact of blade B), forceB, baseB basedotB, or ekin epot work visc fric balance", name);
	return 0;
}

void bl_signal_reduce(bl_signal *sig, const bl_reduction *r)
{
	if (sig->kind != BL_SIG_Q && sig->kind != BL_SIG_QD)
		return;
	int64_t k = bl_reduction_map(r, sig->index);
	if (k >= 0) {
		sig->index = k;
		return;
	}
	sig->kind = sig->kind == BL_SIG_Q ? BL_SIG_QX : BL_SIG_QDX;
	sig->red = r;
}

/* The sum of the excitation forces on blade b at t. */
static double force_sum(const bl_system *sys, int64_t b, double t)
{
	double f = 0;
	for (int k = 0; k < sys->nforces; k++)
		if (sys->forces[k].blade == b)
			f += bl_force_eval(&sys->forces[k], t);
	return f;
}

double bl_signal_value(const bl_signal *sig, const bl_system *sys, double t, const double *q,
		       const double *qd, const bl_run_info *info)
{
	const bl_energy *e = &info->energy;
	switch (sig->kind) {
	case BL_SIG_Q:
		return q[sig->index];
	case BL_SIG_QD:
		return qd[sig->index];
	case BL_SIG_QX:
		return bl_reduce_dof(sig->red, q, sig->index);
	case BL_SIG_QDX:
		return bl_reduce_dof(sig->red, qd, sig->index);
	case BL_SIG_SLIP:
		return info->slip[sig->index];
	case BL_SIG_FT:
		return info->ftan[sig->index];
	case BL_SIG_N:
		return sys->contacts[sig->index].normal;
	case BL_SIG_SENSOR: {
		const bl_blade_dofs *b = &sys->blades[sig->index];
		return b->shroud_phi < 0 ? q[b->shroud_v] : q[b->shroud_v] + b->sensor_offset * q[b->shroud_phi];
	}
	case BL_SIG_FORCE:
		return force_sum(sys, sig->index, t);
	case BL_SIG_BASE:
		return bl_base_u(&sys->base, t, NULL);
	case BL_SIG_BASED: {
		double ud;
		bl_base_u(&sys->base, t, &ud);
		return ud;
	}
	case BL_SIG_ENERGY:
	default: {
		const double v[NENERGY] = { e->kin, e->pot, e->work, e->visc, e->fric, e->balance };
		return v[sig->index];
	}
	}
}

int bl_signal_is_state(const bl_signal *sig)
{
	switch (sig->kind) {
	case BL_SIG_Q:
	case BL_SIG_QD:
	case BL_SIG_QX:
	case BL_SIG_QDX:
	case BL_SIG_SENSOR:
		return 1;
	default:
		return 0;
	}
}

int bl_signal_defaults(const bl_system *sys, bl_signal **out, int *n)
{
	int nb = sys->nblades < BL_SIGNAL_DEFAULT_MAX ? sys->nblades : BL_SIGNAL_DEFAULT_MAX;
	int nc = sys->ncontacts < BL_SIGNAL_DEFAULT_MAX ? sys->ncontacts : BL_SIGNAL_DEFAULT_MAX;
	bl_signal *s = calloc((size_t)(nb + nc) + 1, sizeof *s);
	if (!s)
		return -1;
	int k = 0;
	for (int b = 0; b < nb; b++) {
		snprintf(s[k].name, sizeof s[k].name, "v%d", b + 1);
		s[k].kind = BL_SIG_Q;
		s[k].index = sys->blades[b].shroud_v;
		s[k++].unit = "m";
	}
	for (int c = 0; c < nc; c++) {
		if (sys->contacts[c].element < 0)
			continue;   /* a drag contact of quadratic-damping: no slip signal */
		snprintf(s[k].name, sizeof s[k].name, "slip%c%d", sys->contacts[c].side, sys->contacts[c].element + 1);
		s[k].kind = BL_SIG_SLIP;
		s[k].index = c;
		s[k++].unit = "m/s";
	}
	*out = s;
	*n = k;
	return 0;
}
