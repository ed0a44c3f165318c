/* sh_hb_common.c: what hbm and frc share: the keys of the problem, the
 * model assembled and reduced, the signals, the phase rule of the magnet
 * (MODEL.md 6: blade j lags by j sigma, sigma = 2 pi f dtheta / omega0,
 * recomputed at every frequency unless phase_deg= was given), and one
 * period of the solution sampled into a run. */
#include "sh_hb.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* record= and reduce= as for run; a steady state records no energies
 * (one period of a periodic solution has no balance to keep). */
static lfi_status hb_signals(lfi_interp *in, lfi_keys *k, sh_hb_setup *u)
{
	if (sh_signal_keys(in, k, u->sys, &u->sig, &u->nsig))
		return LFI_ERROR;
	for (int i = 0; i < u->nsig; i++)
		if (u->sig[i].kind == BL_SIG_ENERGY) {
			lfi_keys_error(in, k, "record", "signal '%s': energies are not recorded by a steady state "
				       "(one period of a periodic solution)", u->sig[i].name);
			return LFI_ERROR;
		}
	bl_reduction *red;
	if (sh_reduce_keys(in, k, u->sys, u->sig, u->nsig, &red))
		return LFI_ERROR;
	u->red = red;
	u->hsys = red ? bl_reduction_system(red) : u->sys;
	return LFI_OK;
}

/* the phase of each force follows the frequency as the geometry makes it */
static void hb_phase_rule(const sh_session *s, sh_hb_setup *u)
{
	const bl_excitation_def *x = &s->model->exc;
	const bl_system *h = u->hsys;
	if (x->phase_given || !(h->omega0 > 0))
		return;
	for (int k = 0; k < h->nforces; k++)
		bl_hb_phase_rule(u->hb, k, 0.0, h->forces[k].blade * 2 * M_PI * s->model->pitch / h->omega0);
}

static lfi_status hb_numbers(lfi_interp *in, lfi_keys *k, sh_hb_setup *u, long long *H, long long *N)
{
	long long it;
	bl_hb_opts_default(&u->newton);
	if (lfi_keys_int(in, k, "harmonics", SH_HB_HARMONICS, H) ||
	    lfi_keys_int(in, k, "samples", SH_HB_SAMPLES, N) ||
	    lfi_keys_double(in, k, "tol", u->newton.tol, &u->newton.tol) ||
	    lfi_keys_int(in, k, "max_iter", u->newton.max_iter, &it) || lfi_keys_bool(in, k, "quiet", 0, &u->quiet) ||
	    lfi_keys_enum(in, k, "stability", BL_HB_STAB_AUTO, &u->stability))
		return LFI_ERROR;
	if (u->stability > BL_HB_STAB_NO)   /* yes */
		u->stability = BL_HB_STAB_AUTO;
	if (*H < 1 || *H > BL_HB_MAX_H) {
		lfi_keys_error(in, k, "harmonics", "got %lld; must be 1 ... %d", *H, BL_HB_MAX_H);
		return LFI_ERROR;
	}
	if (*N < 2 * *H + 1 || *N > BL_HB_MAX_SAMPLES) {
		lfi_keys_error(in, k, "samples", "got %lld; must be at least 2H+1 = %lld (fewer alias the %lld harmonics) "
			       "and at most %d", *N, 2 * *H + 1, *H, BL_HB_MAX_SAMPLES);
		return LFI_ERROR;
	}
	if (!(u->newton.tol > 0 && u->newton.tol < 1)) {
		lfi_keys_error(in, k, "tol", "got %g; must lie in (0, 1)", u->newton.tol);
		return LFI_ERROR;
	}
	if (it < 1 || it > 10000) {
		lfi_keys_error(in, k, "max_iter", "got %lld; must be 1 ... 10000", it);
		return LFI_ERROR;
	}
	u->newton.max_iter = (int)it;
	u->newton.interrupt = (volatile int *)lfi_interrupt_flag(in);
	return LFI_OK;
}

lfi_status sh_hb_prepare(lfi_interp *in, sh_session *s, lfi_keys *k, sh_hb_setup *u)
{
	long long H, N;
	memset(u, 0, sizeof *u);
	if (hb_numbers(in, k, u, &H, &N))
		return LFI_ERROR;
	if (!(u->sys = sh_assemble(in, s)) || hb_signals(in, k, u))
		return LFI_ERROR;
	bl_err e = { "" };
	if (!(u->hb = bl_hb_new(u->hsys, (int)H, (int)N, &e))) {
		lfi_error(in, "%s", e.msg);
		return LFI_ERROR;
	}
	hb_phase_rule(s, u);
	bl_hb_set_interrupt(u->hb, u->newton.interrupt);
	if (bl_hb_set_freq(u->hb, bl_hb_freq(u->hb), &e)) {
		lfi_error(in, "%s", e.msg);
		return LFI_ERROR;
	}
	return LFI_OK;
}

void sh_hb_setup_free(sh_hb_setup *u)
{
	bl_hb_free(u->hb);
	for (int i = 0; i < u->nsig; i++)
		u->sig[i].red = NULL;
	free(u->sig);
	bl_reduction_free(u->red);
	bl_system_free(u->sys);
	memset(u, 0, sizeof *u);
}

/* slip and friction force of every contact at the velocities qd */
static void hb_contacts_at(const bl_system *s, const double *qd, double *slip, double *ft)
{
	for (int c = 0; c < s->ncontacts; c++) {
		const bl_contact *ct = &s->contacts[c];
		double v = qd[ct->dof_v];
		if (ct->dof_phi >= 0)
			v += ct->arm * qd[ct->dof_phi];
		if (ct->dof_e >= 0)
			v -= qd[ct->dof_e];
		slip[c] = v;
		ft[c] = ct->normal * ct->law->mu(ct->law, v, NULL);
	}
}

int sh_hb_period(const sh_hb_setup *u, const double *Q, sh_run *r, double *amp)
{
	const bl_system *s = u->hsys;
	int64_t n = s->n;
	int w = u->nsig + 1, rows = SH_HB_ROWS + 1;
	double *q = malloc((size_t)(2 * n + 2 * s->ncontacts + 2) * sizeof *q), *row = NULL;
	if (r && q && !(row = malloc((size_t)rows * w * sizeof *row))) {
		free(q);
		return -1;
	}
	if (!q)
		return -1;
	double *qd = q + n, *slip = qd + n, *ft = slip + s->ncontacts, T = 1.0 / bl_hb_freq(u->hb);
	bl_run_info info = { .n = n, .ncontacts = s->ncontacts, .slip = slip, .ftan = ft };
	for (int i = 0; amp && i < u->nsig; i++)
		amp[i] = 0;
	for (int j = 0; j < rows; j++) {
		double t = T * j / SH_HB_ROWS;
		bl_hb_state(u->hb, Q, t, q, qd);
		hb_contacts_at(s, qd, slip, ft);
		for (int i = 0; i < u->nsig; i++) {
			double v = sh_signal_value(&u->sig[i], s, t, q, qd, &info);
			if (amp)
				amp[i] = fmax(amp[i], fabs(v));
			if (row)
				row[j * w + 1 + i] = v;
		}
		if (row)
			row[j * w] = t;
	}
	free(q);
	if (r) {
		free(r->data);
		r->data = row;
		r->nrows = r->cap = rows;
	}
	return 0;
}
