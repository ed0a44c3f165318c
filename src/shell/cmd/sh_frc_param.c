/* sh_frc_param.c: frc param=NAME, the continuation in a model parameter at
 * the current excitation frequency: amplitude (F0, N), pull (the static
 * pull F_p of every friction element, N: the normal loads (32) follow F_C =
 * F_p + m_e r_e omega0^2), me (the mass m_e of every friction element, kg)
 * or speed (rpm: K, G, the normal loads and the inter-blade phase sigma =
 * 2 pi f dtheta / omega0 follow it). Each move to a value p sets it in a
 * copy of the model, assembles it (and reduces it with reduce=K) and swaps
 * the system into the problem (bl_hb_set_system); the session's model is
 * left as it was. */
#include "sh_frc_param.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct param_def {
	const char *name, *unit;
	int positive;           /* values must be > 0 (else >= 0) */
} param_def;

static const param_def param_defs[] = {
	[SH_FRC_AMPLITUDE] = { "amplitude", "N", 0 },
	[SH_FRC_PULL] = { "pull", "N", 0 },
	[SH_FRC_ME] = { "me", "kg", 1 },
	[SH_FRC_SPEED] = { "speed", "rpm", 1 },
};

static void param_apply(bl_model *m, int kind, double p)
{
	if (kind == SH_FRC_AMPLITUDE)
		m->exc.F0 = p;
	else if (kind == SH_FRC_SPEED)
		m->rpm = p;
	for (int k = 0; k < m->nfric; k++)
		if (kind == SH_FRC_PULL)
			m->fric[k].Fp = p;
		else if (kind == SH_FRC_ME)
			m->fric[k].me = p;
}

/* the magnet's phase rule of hsys (sh_hb_common.c's, set in every case) */
static void param_phase(const sh_frc_param *pp, bl_hb *hb, const bl_system *h)
{
	const bl_model *m = pp->model;
	for (int k = 0; k < h->nforces; k++)
		if (m->exc.phase_given || !(h->omega0 > 0) || h->base.on)
			bl_hb_phase_rule(hb, k, h->forces[k].phase, 0.0);
		else
			bl_hb_phase_rule(hb, k, 0.0, h->forces[k].blade * 2 * M_PI * m->pitch / h->omega0);
}

/* bl_hb_param_fn: the problem moved to p */
static int param_set(void *ctx, bl_hb *hb, double p, bl_err *e)
{
	sh_frc_param *pp = ctx;
	sh_hb_setup *u = pp->u;
	param_apply(pp->model, pp->kind, p);
	bl_system *sys = bl_assemble(pp->model, e);
	bl_reduction *red = NULL;
	if (!sys || (pp->reduce > 0 && !(red = bl_reduce(sys, pp->reduce, e)))) {
		bl_system_free(sys);
		return -1;
	}
	const bl_system *h = red ? bl_reduction_system(red) : sys;
	param_phase(pp, hb, h);
	if (bl_hb_set_system(hb, h, e)) {
		bl_reduction_free(red);
		bl_system_free(sys);
		return -1;
	}
	/* the signals were mapped onto the first reduction (kept dofs by their
	   reduced index, interior ones recovered through it): the new one has
	   the same kept dofs, so only the recovery moves to it (mapping again
	   would take a reduced index for a full one) */
	for (int i = 0; red && i < u->nsig; i++)
		if (u->sig[i].kind == BL_SIG_QX || u->sig[i].kind == BL_SIG_QDX)
			u->sig[i].red = red;
	bl_reduction_free(u->red);
	bl_system_free(u->sys);
	u->sys = sys;
	u->red = red;
	u->hsys = h;
	return 0;
}

/* from= and to= of the parameter: finite, >= 0 or > 0, and the speed's
 * phase rule (sigma has no limit at rest unless the phase is given) */
static lfi_status param_range(lfi_interp *in, lfi_keys *k, const sh_frc_param *pp, double from, double to)
{
	const param_def *d = &param_defs[pp->kind];
	int pos = d->positive || (pp->kind == SH_FRC_SPEED && !pp->model->exc.phase_given);
	int bad = !isfinite(from) || !isfinite(to) || from == to || (pos ? !(from > 0 && to > 0) : !(from >= 0 && to >= 0));
	if (bad && pp->kind == SH_FRC_SPEED && !pp->model->exc.phase_given && (from == 0 || to == 0) && from != to)
		lfi_keys_error(in, k, "to", "param=speed from = %g to %g rpm: the speeds must be > 0 (the inter-blade "
			       "phase 2 pi f dtheta / omega0 has no limit at rest, where the model sets it to 0; give "
			       "the phase with excite ... phase_deg= to continue down to 0 rpm)", from, to);
	else if (bad)
		lfi_keys_error(in, k, "to", "param=%s from = %g to %g %s: both must be %s, finite, and differ", d->name,
			       from, to, d->unit, pos ? "> 0" : ">= 0");
	return bad ? LFI_ERROR : LFI_OK;
}

lfi_status sh_frc_param_setup(lfi_interp *in, lfi_keys *k, sh_session *s, sh_hb_setup *u, bl_hb_frc_opts *o,
			      sh_frc_param *pp)
{
	memset(pp, 0, sizeof *pp);
	pp->name = "f";
	pp->unit = "Hz";
	if (lfi_keys_enum(in, k, "param", SH_FRC_FREQUENCY, &pp->kind))
		return LFI_ERROR;
	if (pp->kind == SH_FRC_FREQUENCY)
		return LFI_OK;
	bl_err e = { "" };
	long long K = 0;
	if ((lfi_keys_has(k, "reduce") && lfi_keys_int(in, k, "reduce", 0, &K)))
		return LFI_ERROR;
	if (!(pp->model = bl_model_copy(s->model, &e))) {
		lfi_error(in, "frc: %s", e.msg);
		return LFI_ERROR;
	}
	pp->u = u;
	pp->reduce = (int)K;
	pp->name = param_defs[pp->kind].name;
	pp->unit = param_defs[pp->kind].unit;
	if (param_range(in, k, pp, o->from, o->to))
		return LFI_ERROR;
	o->param = param_set;
	o->param_ctx = pp;
	o->pname = pp->name;
	o->punit = pp->unit;
	o->param_min = param_defs[pp->kind].positive || (pp->kind == SH_FRC_SPEED && !pp->model->exc.phase_given)
			       ? 0.5 * fmin(o->from, o->to) : 0.0;
	return LFI_OK;
}

void sh_frc_param_free(sh_frc_param *pp)
{
	bl_model_free(pp->model);
	pp->model = NULL;
}
