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
#include <stdlib.h>
#include <string.h>

typedef void (*add_fn)(void *actx, const char *value);

/* the signal names of the current model: the first words of the signals
 * command's table (sh_signal_table, the one list of them) */
static void model_signals(sh_session *s, add_fn add, void *actx)
{
	bl_err e = { "" };
	bl_system *sys = s->have_model ? bl_assemble(s->model, &e) : NULL;
	char *text = NULL;
	size_t len = 0;
	FILE *fp = sys ? open_memstream(&text, &len) : NULL;
	if (fp) {
		sh_signal_table(sys, fp);
		fclose(fp);
	}
	for (char *line = text, *nl; line && *line; line = nl ? nl + 1 : NULL) {
		nl = strchr(line, '\n');
		size_t n = strcspn(line, " \n");
		if (*line != '#' && n > 0 && n < SH_NAME_MAX) {
			char w[SH_NAME_MAX];
			memcpy(w, line, n);
			w[n] = '\0';
			add(actx, w);
		}
	}
	free(text);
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
