/* sh_bl_warn.c: warnings before an analysis whose result would mislead
 * without a word (issue 15): a friction element with a friction law but no
 * normal force (at rest with no pull, F_C = F_p + m_e r_e omega0^2 = 0, so
 * N_A = N_B = 0 and the law does nothing), and the inter-blade phase at
 * rest, where the magnet's sigma = 2 pi f dtheta / omega0 has no value and
 * the blades are excited in phase. Each warning goes to standard error
 * once for a given model state: the session keeps the text last given, so
 * a loop of runs warns once. */
#include "sh_bl.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Friction elements with a law that acts and N_A = N_B = 0, as "1, 2" (at
 * most SH_WARN_LIST of them, then "and K more"; "all N" when every one). */
#define SH_WARN_LIST 8
static int silent_elements(const bl_system *sys, char *buf, size_t n)
{
	int count = 0;
	size_t used = 0;
	buf[0] = '\0';
	for (int k = 0; k < sys->nelements; k++) {
		double N = 0;
		const bl_law *law = NULL;
		for (int c = 0; c < sys->ncontacts; c++)
			if (sys->contacts[c].element == k) {
				N += sys->contacts[c].normal;
				law = sys->contacts[c].law;
			}
		if (!law || !law->name || strcmp(law->name, "none") == 0 || N > 0)
			continue;
		if (count < SH_WARN_LIST && used + 16 < n)
			used += (size_t)snprintf(buf + used, n - used, "%s%d", count ? ", " : "", k + 1);
		count++;
	}
	if (count > 1 && count == sys->nelements)
		snprintf(buf, n, "(all %d)", count);
	else if (count > SH_WARN_LIST && used + 32 < n)
		snprintf(buf + used, n - used, " and %d more", count - SH_WARN_LIST);
	return count;
}

void sh_warn_model(sh_session *s, const bl_system *sys)
{
	char msg[sizeof s->last_warning], els[200];
	size_t used = 0;
	msg[0] = '\0';
	int n = silent_elements(sys, els, sizeof els);
	if (n > 0)
		used += (size_t)snprintf(msg, sizeof msg,
					 "warning: friction element%s %s carr%s no normal force (speed %g rpm, pull %g N): "
					 "the friction law does nothing there; give a pull (friction-element pull=N) or a "
					 "speed\n", n > 1 ? "s" : "", els, n > 1 ? "y" : "ies", s->model->rpm,
					 s->model->nfric ? s->model->fric[0].Fp : 0.0);
	const bl_excitation_def *x = &s->model->exc;
	if (x->kind == BL_EXC_HARMONIC && !x->phase_given && !(sys->omega0 > 0) && sys->nblades > 1 &&
	    used < sizeof msg)
		snprintf(msg + used, sizeof msg - used,
			 "note: at rest the magnet's inter-blade phase 2 pi f dtheta / omega0 has no value: the "
			 "blades are excited in phase (0 deg); excite harmonic ... phase_deg=DEG sets it\n");
	if (msg[0] && strcmp(msg, s->last_warning) != 0)
		fputs(msg, stderr);
	snprintf(s->last_warning, sizeof s->last_warning, "%s", msg);
}

/* Records too coarse to show what they record: dt giving fewer than
 * SH_WARN_PER_PERIOD samples a period of the fastest harmonic excitation
 * (or of a pulse width), which then aliases, or fewer than SH_WARN_SAMPLES
 * samples in all. */
#define SH_WARN_PER_PERIOD 10
#define SH_WARN_SAMPLES 5
void sh_warn_sampling(const bl_system *sys, double dt, double duration)
{
	double fmax = 0, tau = INFINITY;
	for (int k = 0; k < sys->nforces; k++) {
		const bl_force *f = &sys->forces[k];
		if (f->kind == BL_FORCE_HARMONIC && f->freq > fmax)
			fmax = f->freq;
		if (f->kind == BL_FORCE_PULSES && f->tau > 0 && f->tau < tau)
			tau = f->tau;
	}
	if (fmax > 0 && dt * fmax > 1.0 / SH_WARN_PER_PERIOD)
		fprintf(stderr, "warning: dt = %g s gives %.3g samples a period of the %g Hz excitation (fewer than %d): "
			"the record %s; dt <= %.3g s\n", dt, 1 / (dt * fmax), fmax, SH_WARN_PER_PERIOD,
			dt * fmax > 0.5 ? "aliases it" : "misses its peaks", 1.0 / (SH_WARN_PER_PERIOD * fmax));
	else if (isfinite(tau) && dt > tau / 2)
		fprintf(stderr, "warning: dt = %g s is longer than half the pulse width %g s: the record misses "
			"pulses; dt <= %.3g s\n", dt, tau, tau / SH_WARN_PER_PERIOD);
	double n = floor(duration / dt) + 1;   /* t0 + k dt, and the end */
	if ((n - 1) * dt < duration * (1 - 1e-12))
		n++;
	if (n < SH_WARN_SAMPLES)
		fprintf(stderr, "warning: dt = %g s over %g s gives %.0f sample%s\n", dt, duration, n, n == 1 ? "" : "s");
}
