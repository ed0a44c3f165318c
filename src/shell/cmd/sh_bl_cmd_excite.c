/* sh_bl_cmd_excite.c: the excitation command (force tables: bl_table.h;
 * base motion of lumped oscillators, harmonic or fitted to a record's
 * column: bl_harmfit.h). */
#include "sh_bl.h"
#include "bl_table.h"
#include "bl_harmfit.h"
#include "sh_meas.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const lfi_keyspec sh_keys_excite[] = {
	{ "amplitude", LFI_KEY_DOUBLE, 0, NULL, "F0, N (base: U, m)" },
	{ "frequency", LFI_KEY_DOUBLE, 0, NULL, "harmonic: frequency, Hz" },
	{ "phase_deg", LFI_KEY_DOUBLE, 0, NULL, "harmonic: lag of each blade on the one before, degrees (default from pitch and speed)" },
	{ "period", LFI_KEY_DOUBLE, 0, NULL, "pulses: period T_b, s" },
	{ "width", LFI_KEY_DOUBLE, 0, NULL, "pulses: width tau, s" },
	{ "delay", LFI_KEY_DOUBLE, 0, NULL, "pulses: delay of each blade on the one before, s (default pitch / omega0)" },
	{ "off", LFI_KEY_DOUBLE, 0, NULL, "switch-off time t_off, s (default never)" },
	{ "file", LFI_KEY_STRING, 0, NULL, "table: file of t F rows" },
	{ "blade", LFI_KEY_INT, 0, NULL, "table: the one blade it acts on (default all)" },
	{ "record", LFI_KEY_STRING, 0, NULL, "base: the record whose column is the base displacement (default the latest)" },
	{ "column", LFI_KEY_STRING, 0, NULL, "base: the record's column of the base displacement u, m" },
	{ "harmonics", LFI_KEY_INT, 0, NULL, "base from a record: harmonics H of the fit (default 3)" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Keys allowed for each kind: harmonic, pulses, table. */
static lfi_status excite_fit(lfi_interp *in, lfi_keys *k, const char *kind, const char *const *own)
{
	for (const lfi_keyspec *sp = sh_keys_excite; sp->name; sp++) {
		if (!lfi_keys_has(k, sp->name))
			continue;
		int ok = 0;
		for (const char *const *o = own; *o; o++)
			ok |= strcmp(*o, sp->name) == 0;
		if (!ok) {
			lfi_keys_error(in, k, sp->name, "does not belong to 'excite %s'", kind);
			return LFI_ERROR;
		}
	}
	return LFI_OK;
}

static lfi_status need(lfi_interp *in, lfi_keys *k, const char *key, const char *kind)
{
	if (lfi_keys_has(k, key))
		return LFI_OK;
	lfi_error(in, "excite %s: missing key '%s'", kind, key);
	return LFI_ERROR;
}

static lfi_status excite_harmonic(lfi_interp *in, lfi_keys *k, bl_excitation_def *x)
{
	static const char *const own[] = { "amplitude", "frequency", "phase_deg", "off", NULL };
	double ph = 0;
	if (excite_fit(in, k, "harmonic", own) || need(in, k, "amplitude", "harmonic") ||
	    need(in, k, "frequency", "harmonic") || lfi_keys_double(in, k, "amplitude", 0, &x->F0) ||
	    lfi_keys_double(in, k, "frequency", 0, &x->freq) || lfi_keys_double(in, k, "phase_deg", 0, &ph))
		return LFI_ERROR;
	x->kind = BL_EXC_HARMONIC;
	x->phase_given = lfi_keys_has(k, "phase_deg");
	x->phase = ph * M_PI / 180.0;
	return LFI_OK;
}

static lfi_status excite_pulses(lfi_interp *in, lfi_keys *k, bl_excitation_def *x)
{
	static const char *const own[] = { "amplitude", "period", "width", "delay", "off", NULL };
	if (excite_fit(in, k, "pulses", own) || need(in, k, "amplitude", "pulses") ||
	    need(in, k, "period", "pulses") || need(in, k, "width", "pulses") ||
	    lfi_keys_double(in, k, "amplitude", 0, &x->F0) || lfi_keys_double(in, k, "period", 0, &x->period) ||
	    lfi_keys_double(in, k, "width", 0, &x->tau) || lfi_keys_double(in, k, "delay", 0, &x->delay))
		return LFI_ERROR;
	x->kind = BL_EXC_PULSES;
	x->delay_given = lfi_keys_has(k, "delay");
	return LFI_OK;
}

static lfi_status excite_table(lfi_interp *in, lfi_keys *k, const bl_model *m, bl_excitation_def *x)
{
	static const char *const own[] = { "file", "blade", "off", NULL };
	const char *path;
	long long blade;
	if (excite_fit(in, k, "table", own) || need(in, k, "file", "table") ||
	    lfi_keys_string(in, k, "file", NULL, &path) || lfi_keys_int(in, k, "blade", 0, &blade))
		return LFI_ERROR;
	if (lfi_keys_has(k, "blade") && (blade < 1 || blade > m->nblades)) {
		lfi_keys_error(in, k, "blade", "got %lld; the model has blades 1 ... %d", blade, m->nblades);
		return LFI_ERROR;
	}
	bl_err e = { "" };
	if (bl_table_read(path, &x->tab_t, &x->tab_f, &x->ntab, &e)) {
		lfi_error(in, "%s", e.msg);
		return LFI_ERROR;
	}
	x->kind = BL_EXC_TABLE;
	x->F0 = 1.0;
	x->tab_blade = lfi_keys_has(k, "blade") ? (int)blade - 1 : -1;
	return LFI_OK;
}

#define SH_BASE_HARMONICS 3   /* default harmonics of a record's base fit */

/* The fit and what it removed, on stderr: the user sees the motion used. */
static void base_report(const char *rec, const char *col, const bl_harmfit *f)
{
	fprintf(stderr, "excite base: record %s column %s: drive %.6g Hz (FFT peak %.6g Hz), mean %.6g m\n", rec, col,
		f->w / (2 * M_PI), f->f_peak, f->a0);
	for (int h = 0; h < f->nh; h++)
		fprintf(stderr, "excite base: harmonic %d (%.6g Hz): amplitude %.6g m, u = %.6g cos + %.6g sin\n", h + 1,
			(h + 1) * f->w / (2 * M_PI), hypot(f->a[h], f->b[h]), f->a[h], f->b[h]);
	fprintf(stderr, "excite base: rms residual %.4g m = %.3g %% of the rms of u about its mean (%.4g m): the noise "
		"the fit removed\n", f->rms_resid, f->rms_u > 0 ? 100 * f->rms_resid / f->rms_u : 0.0, f->rms_u);
}

static lfi_status base_record(lfi_interp *in, lfi_keys *k, void *client, bl_base *b)
{
	const char *col;
	long long H;
	if (need(in, k, "column", "base record=R") || lfi_keys_string(in, k, "column", NULL, &col) ||
	    lfi_keys_int(in, k, "harmonics", SH_BASE_HARMONICS, &H))
		return LFI_ERROR;
	if (H < 1 || H > BL_BASE_MAX_H) {
		lfi_keys_error(in, k, "harmonics", "got %lld; must be 1 ... %d", H, BL_BASE_MAX_H);
		return LFI_ERROR;
	}
	sh_meas_rec *r = sh_meas_pick(in, sh_app_meas(client), k);
	if (!r)
		return LFI_ERROR;
	bl_err e = { "" };
	int c = bl_record_column(r->rec, col, &e);
	bl_harmfit f;
	char what[SH_NAME_MAX + 80];
	snprintf(what, sizeof what, "record %s column %s", r->name, col);
	if (c < 0 || bl_harmfit_fit(r->rec->col[r->rec->tcol], r->rec->col[c], r->rec->n, (int)H, what, &f, &e)) {
		lfi_error(in, "excite base: %s", e.msg);
		return LFI_ERROR;
	}
	base_report(r->name, col, &f);
	bl_harmfit_base(&f, b);
	return LFI_OK;
}

/* excite base: u = U sin(2 pi f t), or the fit of a record's column. */
static lfi_status excite_base(lfi_interp *in, lfi_keys *k, void *client, bl_base *b)
{
	const bl_model *m = sh_app_bl(client)->model;
	for (int j = 0; j < m->nblades; j++)
		if (!m->blades[j].oscillator) {
			lfi_error(in, "excite base: blade %d is a beam blade: the base motion moves the base of lumped "
				  "oscillators only (a beam's moving root is not modelled); define the blades with "
				  "'lumped NAME mass=KG stiffness=N/M damping=NS/M' and 'row blades=NAME'", j + 1);
			return LFI_ERROR;
		}
	static const char *const harm[] = { "amplitude", "frequency", NULL };
	static const char *const rec[] = { "record", "column", "harmonics", NULL };
	int fromrec = lfi_keys_has(k, "record") || lfi_keys_has(k, "column");
	if (excite_fit(in, k, fromrec ? "base record=R column=C" : "base amplitude=U frequency=F", fromrec ? rec : harm))
		return LFI_ERROR;
	if (fromrec)
		return base_record(in, k, client, b);
	double U, f;
	if (need(in, k, "amplitude", "base") || need(in, k, "frequency", "base") ||
	    lfi_keys_double(in, k, "amplitude", 0, &U) || lfi_keys_double(in, k, "frequency", 0, &f))
		return LFI_ERROR;
	if (!(f > 0) || !isfinite(f) || !isfinite(U)) {
		lfi_error(in, "excite base: amplitude %g m, frequency %g Hz: want a finite U and f > 0", U, f);
		return LFI_ERROR;
	}
	bl_base_harmonic(b, U, f);
	return LFI_OK;
}

lfi_status sh_cmd_excite(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (!sh_need_model(in, s))
		return LFI_ERROR;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_excite, 1, 1);
	if (!k)
		return LFI_ERROR;
	static const char *const kinds[] = { "none", "harmonic", "pulses", "table", "base" };
	const char *kind = lfi_keys_pos(k, 0);
	bl_excitation_def x = { 0 };
	x.t_off = INFINITY;
	x.tab_blade = -1;
	lfi_status st = LFI_ERROR;
	int which = -1;
	for (int i = 0; i < 5; i++)
		if (strcmp(kind, kinds[i]) == 0)
			which = i;
	if (which < 0) {
		lfi_error_at_arg(in, 1, "unknown excitation '%s': expected none, harmonic, pulses, table or base", kind);
		goto out;
	}
	bl_base b = { 0 };
	if (which != 4 && lfi_keys_double(in, k, "off", INFINITY, &x.t_off))
		goto out;
	if (which == 0 && excite_fit(in, k, "none", (const char *const[]){ NULL }))
		goto out;
	if ((which == 1 && excite_harmonic(in, k, &x)) || (which == 2 && excite_pulses(in, k, &x)) ||
	    (which == 3 && excite_table(in, k, s->model, &x)) || (which == 4 && excite_base(in, k, client, &b)))
		goto out;
	bl_excitation_def old = s->model->exc;
	bl_base oldb = s->model->base;
	s->model->exc = x;
	s->model->base = b;   /* one excitation at a time: base replaces a force, a force the base */
	bl_err e = { "" };
	if (bl_model_check_params(s->model, &e)) {
		s->model->exc = old;
		s->model->base = oldb;
		free(x.tab_t);
		free(x.tab_f);
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	free(old.tab_t);
	free(old.tab_f);
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}
