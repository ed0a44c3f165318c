/* sh_hb_common.c: what hbm and frc share: the keys of the problem, the
 * model assembled and reduced, the signals, the problem on the whole system
 * or on one sector of a tuned ring (bl_hb_sector_new), the phase rule of
 * the magnet (blade j lags by j sigma, sigma = 2 pi f dtheta / omega0,
 * recomputed at every frequency unless phase_deg= was given, or the system
 * is a ring whose sigma gives an integer engine order: an FRC then runs at
 * that engine order, sigma fixed), and one period of the solution sampled
 * into a run. */
#include "sh_hb.h"

#include <math.h>
#include <stdio.h>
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
	if (x->phase_given || !(h->omega0 > 0) || h->base.on)   /* a base moves every blade alike */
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

/* the whole system or one sector (sector= given: yes or no; absent: a
 * sector when the system is a tuned ring at an integer engine order) */
static lfi_status hb_build(lfi_interp *in, lfi_keys *k, sh_hb_setup *u, int H, int N)
{
	bl_err e = { "" }, ering = { "" };
	int want = -1;
	if (lfi_keys_has(k, "sector") && lfi_keys_bool(in, k, "sector", 0, &want))
		return LFI_ERROR;
	u->eo = bl_hb_engine_order(u->hsys, &ering);
	int eo = want != 0 ? bl_hb_sector_check(u->hsys, &e) : -1;
	if (want == 1 && eo < 0) {
		lfi_keys_error(in, k, "sector", "yes needs a tuned ring under an integer engine order: %s", e.msg);
		return LFI_ERROR;
	}
	if (!(u->hb = eo >= 0 ? bl_hb_sector_new(u->hsys, H, N, &e) : bl_hb_new(u->hsys, H, N, &e))) {
		lfi_error(in, "%s", e.msg);
		return LFI_ERROR;
	}
	if (eo >= 0 && !u->quiet)
		fprintf(stderr, "sector: 1 of %d blades, engine order %d\n", u->hsys->nblades, eo);
	return LFI_OK;
}

lfi_status sh_hb_prepare(lfi_interp *in, sh_session *s, lfi_keys *k, sh_hb_setup *u)
{
	long long H, N;
	memset(u, 0, sizeof *u);
	u->eo = -1;
	if (hb_numbers(in, k, u, &H, &N))
		return LFI_ERROR;
	if (!(u->sys = sh_assemble(in, s)) || hb_signals(in, k, u) || hb_build(in, k, u, (int)H, (int)N))
		return LFI_ERROR;
	sh_warn_model(s, u->sys);
	bl_err e = { "" };
	if (u->eo < 0)   /* a ring at an integer engine order keeps its sigma */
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

/* hbm's check of its convergence in the harmonics: the same balance with
 * H - SH_HB_CONV_DH harmonics, from x cut to those (the unknowns are
 * component-major, so the first (2H' + 1) nc are harmonics 0..H'), and the
 * largest relative change of the record= signals' peaks |x(t)|. Where the
 * series has converged the change is small (the couple at task-1
 * conditions: 0.06 % from 7 to 9 harmonics, 0.4 % from the time
 * integration); a contact that slips in short bursts near sticking makes
 * it large (the couple at a 10 N pull: 3.5 %, and 10 % from the time
 * integration). NAN if H is too small for a check or the smaller balance
 * does not converge. */
double sh_hb_conv(sh_session *s, sh_hb_setup *u, const double *x, const double *Q, int *Hc)
{
	int H = bl_hb_harmonics(u->hb), N = bl_hb_samples(u->hb);
	*Hc = H - SH_HB_CONV_DH;
	if (*Hc < 1 || u->nsig == 0)
		return NAN;
	bl_err e = { "" };
	bl_hb *full = u->hb, *hb = bl_hb_sectors(full) > 0 ? bl_hb_sector_new(u->hsys, *Hc, N, &e)
								       : bl_hb_new(u->hsys, *Hc, N, &e);
	int64_t m = hb ? bl_hb_size(hb) : 0;
	double *x2 = malloc(((size_t)m + 1) * sizeof *x2), *Q2 = malloc((size_t)(u->hsys->n * (2 * *Hc + 1) + 1) * sizeof *Q2);
	double *a = malloc(2 * (size_t)u->nsig * sizeof *a), change = NAN;
	bl_hb_stats st;
	if (!hb || !x2 || !Q2 || !a)
		goto out;
	u->hb = hb;
	if (u->eo < 0)
		hb_phase_rule(s, u);
	memcpy(x2, x, (size_t)m * sizeof *x2);
	if (bl_hb_set_freq(hb, bl_hb_freq(full), &e) || bl_hb_solve(hb, x2, &u->newton, &st, &e))
		goto out;
	bl_hb_expand(hb, x2, Q2);
	if (sh_hb_period(u, Q2, NULL, a + u->nsig))
		goto out;
	u->hb = full;
	if (sh_hb_period(u, Q, NULL, a))
		goto out;
	change = 0;
	for (int i = 0; i < u->nsig; i++)
		if (a[i] > 0)
			change = fmax(change, fabs(a[i] - a[u->nsig + i]) / a[i]);
out:
	u->hb = full;
	bl_hb_free(hb);
	free(x2);
	free(Q2);
	free(a);
	return change;
}
