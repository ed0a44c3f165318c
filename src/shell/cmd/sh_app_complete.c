/* sh_app_complete.c: the values tab completion offers for bladesh's keys
 * (sh_complete_set_values): the current model's signal names for record=
 * of run, hbm and frc; the recorded signals of the latest run for signals=,
 * signal= and x= (table, stat, plot); run names for run= and init=; loaded
 * record names for record= of the measured-data commands. */
#include "sh_app.h"
#include "sh_bl.h"
#include "sh_meas.h"
#include "sh_complete.h"

#include <stdio.h>
#include <string.h>

typedef void (*add_fn)(void *actx, const char *value);

/* the signal names of the current model (as `signals` lists them) */
static void model_signals(sh_session *s, add_fn add, void *actx)
{
	bl_err e = { "" };
	bl_system *sys = s->have_model ? bl_assemble(s->model, &e) : NULL;
	char w[SH_NAME_MAX + 8];
	static const char *const per_blade[] = { "v", "psi", "phi", "vs", "force", "vdot" };
	static const char *const energies[] = { "ekin", "epot", "work", "visc", "fric", "balance" };
	for (int b = 0; sys && b < sys->nblades; b++)
		for (size_t i = 0; i < sizeof per_blade / sizeof *per_blade; i++) {
			snprintf(w, sizeof w, "%s%d", per_blade[i], b + 1);
			add(actx, w);
		}
	for (int c = 0; sys && c < sys->ncontacts; c++) {
		const bl_contact *ct = &sys->contacts[c];
		static const char *const pre[] = { "slip", "ft", "n" };
		for (int i = 0; i < 3 && ct->element >= 0; i++) {
			snprintf(w, sizeof w, "%s%c%d", pre[i], ct->side, ct->element + 1);
			add(actx, w);
		}
	}
	for (int k = 0; sys && k < sys->nelements; k++) {
		snprintf(w, sizeof w, "ve%d", k + 1);
		add(actx, w);
	}
	for (size_t i = 0; sys && i < sizeof energies / sizeof *energies; i++)
		add(actx, energies[i]);
	bl_system_free(sys);
}

static int is(const char *a, const char *b)
{
	return strcmp(a, b) == 0;
}

static void app_values(lfi_interp *in, const char *cmd, const char *key, add_fn add, void *actx, void *ctx)
{
	(void)in;
	sh_app *app = ctx;
	sh_session *s = app->bl;
	int runs_cmd = is(cmd, "run") || is(cmd, "hbm") || is(cmd, "frc");
	if (is(key, "record") && runs_cmd) {
		model_signals(s, add, actx);
	} else if (is(key, "record")) {
		for (int i = 0; i < app->meas->nrec; i++)
			add(actx, app->meas->rec[i]->name);
	} else if (is(key, "run") || is(key, "init")) {
		for (int i = 0; i < s->nrun; i++)
			add(actx, s->run[i]->name);
	} else if ((is(key, "signals") || is(key, "signal") || is(key, "x")) && s->nrun > 0) {
		const sh_run *r = s->run[s->nrun - 1];
		for (int i = 0; i < r->nsig; i++)
			add(actx, r->sig[i].name);
	}
}

void sh_app_complete_init(sh_app *app)
{
	sh_complete_set_values(app_values, app);
}
