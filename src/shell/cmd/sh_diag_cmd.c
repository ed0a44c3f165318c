/* sh_diag_cmd.c: the commands diagnose and extend (help texts below).
 * diagnose fits the base model and, on copies of it, each candidate of the
 * extension catalogue with the base parameters (sh_diag_fit.c), scores
 * them on the fit window (BIC, F-test against the base) and on held-out
 * data, and applies the rule of bl_diag.h. The fitted values of the last
 * diagnose are kept for extend, which adds one to the session's model. */
#include "sh_diag.h"
#include "bl_diag.h"
#include "sh_app.h"
#include "sh_commands.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>


sh_diag_state *sh_diag_state_new(void)
{
	return calloc(1, sizeof(sh_diag_state));
}

void sh_diag_state_free(sh_diag_state *s)
{
	free(s);
}

/* ---- diagnose ---- */

const lfi_keyspec sh_keys_diagnose[] = {
	{ "record", LFI_KEY_STRING, 0, NULL, "record name (default the latest)" },
	{ "fit", LFI_KEY_STRING, 0, NULL, "fit window FROM:TO, s" },
	{ "fit_from", LFI_KEY_DOUBLE, 0, NULL, "start of the fit window, s" },
	{ "fit_to", LFI_KEY_DOUBLE, 0, NULL, "end of the fit window, s" },
	{ "holdout", LFI_KEY_STRING, 0, NULL, "held-out window FROM:TO, s" },
	{ "holdout_record", LFI_KEY_STRING, 0, NULL, "a second record held out (default none)" },
	{ "holdout_setup", LFI_KEY_STRING, 0, NULL, "commands setting the second record's test conditions" },
	{ "params", LFI_KEY_STRING, 0, NULL, "base parameters (default fd with law (31), else zeta)" },
	{ "candidates", LFI_KEY_STRING, 0, NULL, "extensions to try (default the whole catalogue)" },
	{ "reduce", LFI_KEY_INT, 0, NULL, "Craig-Bampton modes per blade for the runs" },
	{ "rtol", LFI_KEY_DOUBLE, 0, NULL, "relative tolerance (default 1e-6)" },
	{ "atol", LFI_KEY_DOUBLE, 0, NULL, "absolute tolerance (default 1e-10)" },
	{ "method", LFI_KEY_ENUM, 0, "bdf|bs23", "integrator (default bdf)" },
	{ "step", LFI_KEY_DOUBLE, 0, NULL, "relative finite-difference step (default 0.01)" },
	{ "max_runs", LFI_KEY_INT, 0, NULL, "most residual evaluations per fit (default 30)" },
	{ "quiet", LFI_KEY_BOOL, 0, NULL, "no progress on standard error" },
	{ "jobs", LFI_KEY_INT, 0, NULL, "candidate fits at once (default $BLADESH_JOBS or the processors)" },
	{ NULL, 0, 0, NULL, NULL }
};


static lfi_status dg_run(sh_dg_ctx *d)
{
	double t0 = sh_dg_now(), noise[BL_LSQ_MAXSIG];
	char words[1024];
	if (sh_dg_fit_all(d, noise, words, sizeof words))
		return LFI_ERROR;
	const sh_dg *p = &d->proto;
	double s2 = 0;
	for (int j = 0; j < p->l.nsig; j++)
		s2 += (noise[j] / p->l.scale[j]) * (noise[j] / p->l.scale[j]);
	double sigma = sqrt(s2 / p->l.nsig);
	bl_diag_rule rule;
	bl_diag_rule_default(&rule);
	bl_diag_score sc[SH_DG_MAXC];
	for (int i = 1; i < d->st->nc; i++)
		sc[i - 1] = d->st->c[i].sc;
	bl_diag_decision dc;
	bl_diag_decide(&rule, p->l.nw * p->l.nsig, sigma, &d->st->c[0].sc, sc, d->st->nc - 1, &dc);
	for (int i = 1; i < d->st->nc; i++)
		d->st->c[i].sc = sc[i - 1];
	lfi_set_result(d->in, sh_dg_print(d, sigma, noise, words, &dc, sh_dg_now() - t0));
	return LFI_OK;
}

static lfi_status sh_cmd_diagnose(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_dg_ctx d;
	memset(&d, 0, sizeof d);
	d.in = in;
	d.st = sh_app_diag(client);
	d.st->nc = 0;
	if (!(d.k = lfi_keys_parse(in, argc, argv, 1, sh_keys_diagnose, 0, 0)))
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	sh_meas *m = sh_app_meas(client);
	d.meas = m;
	d.s = sh_app_bl(client);
	if (!sh_need_model(in, d.s) || !(d.r = sh_meas_pick(in, m, d.k)) ||
	    sh_dg_setup(&d))
		goto out;
	st = dg_run(&d);
out:
	if (st != LFI_OK)
		d.st->nc = 0;
	if (d.bname)
		lfi_list_free(d.bname, d.nb);
	free(d.proto.sig), free(d.proto.l.sim), free(d.proto.l.dsim), free(d.proto.hsim);
	lfi_keys_free(d.k);
	return st;
}

/* ---- extend ---- */

/* The fitted values of x in the last diagnose, or NULL. */
static const sh_dg_cand *last_fit(const sh_diag_state *st, const bl_extension *x)
{
	for (int i = 1; i < st->nc; i++)
		if (st->c[i].x == x && st->c[i].sc.ok)
			return &st->c[i];
	return NULL;
}

static lfi_status ext_apply(lfi_interp *in, sh_session *s, const bl_extension *x, const sh_dg_cand *c, lfi_keys *k,
			    int base)
{
	double p[BL_EXT_MAXP];
	if (c)
		memcpy(p, c->xp, sizeof p);
	else
		bl_extension_defaults(x, p);
	for (int i = 0; i < x->np; i++)
		if (lfi_keys_double(in, k, x->param[i].name, p[i], &p[i]))
			return LFI_ERROR;
	bl_err e = { "" };
	bl_model *keep = bl_model_copy(s->model, &e);
	if (!keep) {
		lfi_error(in, "%s", e.msg);
		return LFI_ERROR;
	}
	lfi_status st = LFI_OK;
	if (bl_extension_apply(x, s->model, p, &e)) {
		lfi_error(in, "extend %s: %s", x->name, e.msg);
		st = LFI_ERROR;
	}
	for (int j = 0; st == LFI_OK && base && c && j < c->np; j++) {
		if (bl_extension_param(x, c->pname[j]) >= 0)
			continue;
		if (sh_meas_param_set(in, s->model, c->pname[j], c->val[j]))
			st = LFI_ERROR;
	}
	if (st != LFI_OK) {
		bl_model tmp = *s->model;   /* back as it was, same pointer */
		*s->model = *keep;
		*keep = tmp;
		bl_model_free(keep);
		return st;
	}
	bl_model_free(keep);
	char buf[64 * BL_EXT_MAXP] = "", num[32];
	printf("extended: %s\n", x->name);
	for (int i = 0; i < x->np; i++) {
		printf("%s: %s\n", x->param[i].name, lfi_format_double(in, p[i], num));
		size_t l = strlen(buf);
		snprintf(buf + l, sizeof buf - l, "%s%s %s", i ? " " : "", x->param[i].name, num);
	}
	for (int j = 0; base && c && j < c->np; j++)
		if (bl_extension_param(x, c->pname[j]) < 0)
			printf("%s: %s\n", c->pname[j], lfi_format_double(in, c->val[j], num));
	printf("source: %s\n", c ? "diagnose" : "given values and defaults");
	lfi_set_result(in, buf);
	return LFI_OK;
}

static lfi_status sh_cmd_extend(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_diag_state *st = sh_app_diag(client);
	if (argc < 2) {
		lfi_error(in, "wrong # args: should be \"extend NAME ?key=value ...? ?base=BOOL?\"");
		return LFI_ERROR;
	}
	const bl_extension *x = bl_extension_find(argv[1]);
	if (!x || x->core) {
		lfi_error_at_arg(in, 1, "extend: '%s' is not an extension that adds physics (see 'extensions')", argv[1]);
		return LFI_ERROR;
	}
	sh_session *s = sh_app_bl(client);
	if (!sh_need_model(in, s))
		return LFI_ERROR;
	lfi_keyspec ks[BL_EXT_MAXP + 2];
	memset(ks, 0, sizeof ks);
	for (int i = 0; i < x->np; i++)
		ks[i] = (lfi_keyspec){ x->param[i].name, LFI_KEY_DOUBLE, 0, NULL, x->param[i].what };
	ks[x->np] = (lfi_keyspec){ "base", LFI_KEY_BOOL, 0, NULL, "also set the base parameters fitted with it" };
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 2, ks, 0, 0);
	if (!k)
		return LFI_ERROR;
	int base;
	lfi_status rc = lfi_keys_bool(in, k, "base", 1, &base);
	if (rc == LFI_OK)
		rc = ext_apply(in, s, x, last_fit(st, x), k, base);
	lfi_keys_free(k);
	return rc;
}

/* ---- registration ---- */

const lfi_cmddef sh_diag_commands[] = {
	{ "diagnose", sh_cmd_diagnose, NULL, NULL,
	  "diagnose ?record=NAME? ?fit=FROM:TO | fit_from=S fit_to=S? ?holdout=FROM:TO? ?holdout_record=NAME? "
	  "?holdout_setup=SCRIPT? ?params=LIST? "
	  "?candidates=LIST? ?reduce=K? ?rtol=R? ?atol=A? ?method=bdf|bs23? ?step=REL? ?max_runs=N? ?quiet=BOOL? ?jobs=N?",
	  "Finds which physical effect of the extension catalogue (see extensions), if any, explains what "
	  "the current model misses in a record (default the latest). The model itself is not changed; "
	  "extend adds the effect found.\n\n"
	  "1. It calibrates the base model: the parameters of params= (names as for calibrate; default "
	  "fd with the friction law (31), as the identification rig calibrates it, else zeta; f_d is "
	  "kept below f_s, or f_s above f_d, when only one of them is fitted, and with both a fit that "
	  "crosses f_s < f_d fails), fitted in ln p by least squares over the fit "
	  "window (fit=FROM:TO, or fit_from= and fit_to=; default the first half of the record). "
	  "2. For each candidate (candidates=, default the whole catalogue), on a copy of the model, it "
	  "applies the extension from its defaults (its settings such as blade= keep their defaults) and "
	  "fits its fitted parameters together with the base ones, within the catalogue's ranges "
	  "(positive ones by a transform that is ln p near 0). friction-parameters fits the law (31) "
	  "parameters not among params= (it is skipped if there are none). A parameter that does not "
	  "change the compared signals (sensor-offset when the record maps v rather than vsB) makes the "
	  "candidate not-observable. The Jacobian of the base parameters comes from CVODES forward "
	  "sensitivities where they apply (law (31) parameters, state signals, no quadratic drag, no "
	  "elastic contacts, where differences are faster; computed on the steps of the state, without "
	  "an error test of their own), the "
	  "rest from forward differences of whole runs (step= relative; for a parameter that may be 0 "
	  "relative to its default). reduce=K runs the Craig-Bampton reduction with K modes per blade "
	  "(faster; its own model error counts as misfit), rtol=, atol=, method= as for calibrate. "
	  "A fit stops when a step gains less than 1e-6 of the RSS, or less than rtol (the runs' own error "
	  "moves the RSS that much), when it moves the fitted values by less than 1e-5 (relative, in "
	  "their transformed variables), or after max_runs residuals. "
	  "3. Each fit is scored by its RMS error (relative to the record's RMS in the fit window) on the "
	  "fit window and on held-out data, which no fit sees: a window of the record (holdout=FROM:TO; "
	  "default the rest of the record after the fit window, else before it), or a second record "
	  "(holdout_record=NAME, measuring the same signals; the fit window is then the whole first "
	  "record by default and holdout= a window of the second). The second record may come from "
	  "another test: holdout_setup=SCRIPT holds the commands that set its conditions (excite, "
	  "speed, friction-element pull=, ...; not the mesh), run on a copy of each fitted model "
	  "before its held-out run. The held-out residual is scaled as the fit one. Each fit is also scored by the Bayesian information criterion "
	  "BIC = n ln(RSS/n) + k ln n of its fit residual (n residuals, k fitted parameters). The noise "
	  "level sigma is the deviation of the base fit's residual over the whole record, from its "
	  "median second difference (the residual's high-frequency part).\n\n"
	  "The rule. A candidate is significant if the F-test of its RSS reduction against the base "
	  "rejects at 99 % (p < 0.01) AND its held-out RMS is at most 0.8 of the base's. "
	  "cause: none if the base model's held-out RMS is within 1.2 sigma (it fits within the noise). "
	  "Otherwise cause: NAME, the significant candidate of lowest BIC, if its held-out RMS is within "
	  "1.2 sigma, with confidence high, or low when another significant candidate also reaches the "
	  "noise with a BIC less than 10 above it (printed as alternative:). Otherwise cause: "
	  "unexplained: no significant candidate, or the best one (printed as partial: with its values) "
	  "leaves a held-out residual above the noise, confidence low.\n\n"
	  "Output: a table ranked by BIC (rank, candidate, number of fitted parameters, the fitted "
	  "parameters as NAME=VALUE+-SE, RMS on the fit and held-out windows in %, BIC, its difference "
	  "from the base, F, p, significant, status), then name: value lines: the windows, the "
	  "criterion, the rule, the noise of each signal and in %, the base model's RMS, the base "
	  "model's miss in words (decay law, decay rate, frequency, amplitude at the end, beating, spectral peaks missing, "
	  "from the comparison core of compare), the named (best:) or partial (partial:) candidate's "
	  "values with standard errors and held-out gain, confidence, wall time, and last cause: NAME. "
	  "The candidates are fitted jobs=N at a time, each in a worker process of its own (default "
	  "the environment variable BLADESH_JOBS, else the number of processors; jobs=1 fits them one "
	  "after the other in the shell itself); the results do not depend on it. "
	  "Progress goes to standard error unless quiet=yes; Ctrl-C stops it (an error, the model "
	  "unchanged). Returns the cause.\n\n"
	  "  diagnose fit=0:0.2 holdout=0.2:0.4\n"
	  "  diagnose record=rig15 holdout_record=rig20 holdout_setup={excite harmonic amplitude=20 "
	  "frequency=131.65 phase_deg=180 off=0.1}\n"
	  "  diagnose params={fs fd d} candidates={contact-stiffness detuning-mass} reduce=6",
	  sh_keys_diagnose },
	{ "extend", sh_cmd_extend, NULL, NULL,
	  "extend NAME ?key=value ...? ?base=BOOL?",
	  "Adds the extension NAME of the catalogue to the current model for good (as 'extension NAME' "
	  "does), with the values the last diagnose fitted for it; keys given (its parameters, as for "
	  "extension) override them, and without a diagnose fit of NAME the keys not given take their "
	  "defaults. base=yes (default) also sets the base parameters fitted together with it, so the "
	  "model is the one diagnose scored. Prints extended: NAME and the values set as name: value "
	  "lines, and source: diagnose or given values and defaults; returns the extension's values as "
	  "a list of key value pairs. 'extension NAME off' takes it out again.\n\n"
	  "  diagnose fit=0:0.2\n"
	  "  extend contact-stiffness",
	  sh_keys_extend },
	{ NULL }
};

