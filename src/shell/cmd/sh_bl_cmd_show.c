/* sh_bl_cmd_show.c: show, reset and signals: what is defined. */
#include "sh_bl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void show_library(lfi_interp *in, const sh_session *s)
{
	printf("materials:");
	for (int i = 0; i < s->nmat; i++)
		printf(" %s", s->mat[i].name);
	printf("\nsections:");
	for (int i = 0; i < s->nsec; i++)
		printf(" %s", s->sec[i].name);
	printf("\nshrouds:");
	for (int i = 0; i < s->nshr; i++)
		printf(" %s", s->shr[i].name);
	printf("\nblade_definitions:");
	for (int i = 0; i < s->nbld; i++)
		printf(" %s", s->bld[i].name);
	printf("\nruns:");
	for (int i = 0; i < s->nrun; i++)
		printf(" %s", s->run[i]->name);
	printf("\n");
	(void)in;
}

static const char *law_text(const bl_law *l, char *buf, size_t n)
{
	if (!l->name || strcmp(l->name, "none") == 0)
		snprintf(buf, n, "none");
	else if (strcmp(l->name, "paper") == 0)
		snprintf(buf, n, "paper fs=%g fd=%g d=%g cr=%g", l->p[0], l->p[1], l->p[2], l->p[3]);
	else
		snprintf(buf, n, "%s f=%g %s=%g", l->name, l->p[0], strcmp(l->name, "tanh") ? "eps" : "ceps", l->p[1]);
	return buf;
}

/* Lumped oscillators, ground contacts and the base motion. */
static void show_lumped(const bl_model *m)
{
	char buf[160];
	for (int j = 0; j < m->nblades; j++) {
		const bl_blade_def *b = &m->blades[j];
		if (b->oscillator)
			printf("blade_%d: lumped mass=%g stiffness=%g damping=%g\n", j + 1, b->osc_m, b->osc_k, b->osc_c);
		if (b->ground)
			printf("ground_%d: normal=%g arm=%g kt=%g law=%s\n", j + 1, b->ground_N, b->ground_arm,
			       b->ground_kt, law_text(&b->ground_law, buf, sizeof buf));
	}
	const bl_base *u = &m->base;
	if (!u->on)
		return;
	printf("base: frequency=%g mean=%g", u->w / (2 * M_PI), u->a0);
	for (int h = 0; h < u->nh; h++)
		printf(" a%d=%g b%d=%g", h + 1, u->a[h], h + 1, u->b[h]);
	printf("\n");
}

static void show_model(const bl_model *m)
{
	const bl_blade_def *b = &m->blades[0];
	double L = 0;
	for (int i = 0; i < b->nel; i++)
		L += b->len[i];
	printf("assembly: %s\nblades: %d\nelements_per_blade: %d\nblade_length_m: %g\nroot_radius_m: %g\n",
	       m->ring ? "ring" : "row", m->nblades, b->nel, L, b->r0);
	printf("shroud_mass_kg: %g\nmass_matrix: %s\npitch_deg: %g\nspeed_rpm: %g\n", b->shroud.m,
	       b->lumped ? "lumped" : "consistent", m->pitch * 180 / M_PI, m->rpm);
	if (m->damping.kind == BL_DAMP_RATIO)
		printf("damping: ratio=%g", m->damping.zeta);
	else if (m->damping.kind == BL_DAMP_ALPHABETA)
		printf("damping: alpha=%g beta=%g", m->damping.alpha, m->damping.beta);
	else
		printf("damping: none");
	printf("\nfriction_elements: %d\n", m->nfric);
	char buf[160];
	for (int k = 0; k < m->nfric; k++) {
		const bl_friction_def *f = &m->fric[k];
		printf("friction_element_%d: mass=%g stiffness=%g radius=%g beta_deg=%g delta_deg=%g arm_a=%g arm_b=%g pull=%g law=%s\n",
		       k + 1, f->me, f->ke, f->re, f->beta * 180 / M_PI, f->delta * 180 / M_PI, f->rA, f->rB, f->Fp,
		       law_text(&f->law, buf, sizeof buf));
	}
	const bl_excitation_def *x = &m->exc;
	static const char *const ek[] = { "none", "harmonic", "pulses", "table" };
	printf("excitation: %s", ek[x->kind]);
	if (x->kind == BL_EXC_HARMONIC)
		printf(" amplitude=%g frequency=%g", x->F0, x->freq);
	if (x->kind == BL_EXC_HARMONIC && x->phase_given)
		printf(" phase_deg=%g", x->phase * 180 / M_PI);
	if (x->kind == BL_EXC_PULSES)
		printf(" amplitude=%g period=%g width=%g", x->F0, x->period, x->tau);
	if (x->kind == BL_EXC_PULSES && x->delay_given)
		printf(" delay=%g", x->delay);
	if (x->kind == BL_EXC_TABLE)
		printf(" samples=%d", x->ntab);
	if (isfinite(x->t_off))
		printf(" off=%g", x->t_off);
	printf("\n");
	show_lumped(m);
}

/* What the assembly makes of the model: each contact's normal force (32),
 * and the inter-blade phase sigma of a harmonic excitation (the magnet's
 * 2 pi f dtheta / omega0, given, or 0 at rest) or the delay of pulses. */
static void show_assembled(const bl_model *m)
{
	bl_err e = { "" };
	bl_system *sys = bl_assemble(m, &e);
	if (!sys) {
		printf("assembled: no (%s)\n", e.msg);
		return;
	}
	for (int c = 0; c < sys->ncontacts; c++)
		if (sys->contacts[c].element >= 0)
			printf("normal_force_%c%d_N: %g\n", sys->contacts[c].side, sys->contacts[c].element + 1,
			       sys->contacts[c].normal);
	for (int k = 0; k < sys->nforces && sys->nblades > 1; k++) {
		const bl_force *f = &sys->forces[k];
		if (f->blade != 1)
			continue;
		if (f->kind == BL_FORCE_HARMONIC)
			printf("interblade_phase_deg: %g%s\n", f->phase * 180 / M_PI,
			       m->exc.phase_given ? " (given)" : sys->omega0 > 0 ? " (2 pi f dtheta / omega0)"
							       : " (at rest: no magnet phase, blades in phase)");
		else if (f->kind == BL_FORCE_PULSES)
			printf("interblade_delay_s: %g\n", f->delay);
	}
	bl_system_free(sys);
}

lfi_status sh_cmd_show(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (argc != 1) {
		lfi_error(in, "wrong # args: should be \"show\"");
		return LFI_ERROR;
	}
	show_library(in, s);
	if (s->have_model) {
		show_model(s->model);
		show_assembled(s->model);
	} else
		printf("assembly: none\n");
	lfi_set_result(in, "");
	return LFI_OK;
}

lfi_status sh_cmd_reset(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (argc != 1) {
		lfi_error(in, "wrong # args: should be \"reset\"");
		return LFI_ERROR;
	}
	sh_session *fresh = sh_session_new();
	if (!fresh) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	sh_session tmp = *s;
	*s = *fresh;
	*fresh = tmp;
	sh_session_free(fresh);
	lfi_set_result(in, "");
	return LFI_OK;
}

/* The signal names of sys, one per line with unit and meaning, under a
 * "#" header: the signals command, and tab completion (sh_app_complete.c). */
void sh_signal_table(const bl_system *sys, FILE *fp)
{
	fprintf(fp, "# signal unit what\n");
	for (int b = 0; b < sys->nblades; b++) {
		if (sys->blades[b].shroud_psi < 0) {   /* a lumped oscillator: v only */
			fprintf(fp, "v%d m displacement of blade %d (lumped oscillator, absolute)\n", b + 1, b + 1);
			fprintf(fp, "force%d N excitation force on blade %d (with the base's k u + c u')\n", b + 1, b + 1);
			if (sys->base.on)
				fprintf(fp, "base%d m base displacement u of blade %d\nbasedot%d m/s its velocity u'\n",
				       b + 1, b + 1, b + 1);
			continue;
		}
		fprintf(fp, "v%d m shroud displacement of blade %d\n", b + 1, b + 1);
		fprintf(fp, "psi%d rad shroud slope of blade %d\n", b + 1, b + 1);
		fprintf(fp, "phi%d rad shroud twist of blade %d\n", b + 1, b + 1);
		fprintf(fp, "vs%d m displacement the sensor sees on blade %d (v + e phi, sensor-offset)\n", b + 1, b + 1);
		fprintf(fp, "force%d N excitation force on blade %d\n", b + 1, b + 1);
	}
	for (int c = 0; c < sys->ncontacts; c++) {
		const bl_contact *ct = &sys->contacts[c];
		int k = ct->element + 1;
		if (ct->element < 0)
			continue;   /* drag of quadratic-damping, not a friction contact */
		if (ct->side == 'G') {
			fprintf(fp, "slipG%d m/s slip velocity at the ground contact of blade %d\n", k, k);
			fprintf(fp, "ftG%d N friction force at the ground contact of blade %d\n", k, k);
			fprintf(fp, "nG%d N normal force at the ground contact of blade %d\n", k, k);
			continue;
		}
		fprintf(fp, "slip%c%d m/s slip velocity at contact %c of friction element %d\n", ct->side, k, ct->side, k);
		fprintf(fp, "ft%c%d N friction force at contact %c of friction element %d\n", ct->side, k, ct->side, k);
		fprintf(fp, "n%c%d N normal force at contact %c of friction element %d\n", ct->side, k, ct->side, k);
	}
	for (int k = 0; k < sys->nelements; k++)
		fprintf(fp, "ve%d m displacement of friction element %d\n", k + 1, k + 1);
	static const char *const en[] = { "ekin kinetic", "epot potential", "work excitation-work",
					   "visc viscous-dissipation", "fric friction-dissipation", "balance balance-error" };
	for (int i = 0; i < 6; i++) {
		char nm[32];
		const char *sp = strchr(en[i], ' ');
		snprintf(nm, sizeof nm, "%.*s", (int)(sp - en[i]), en[i]);
		fprintf(fp, "%s J %s energy\n", nm, sp + 1);
	}
	fprintf(fp, "# also vB_N psiB_N phiB_N (node N of blade B), vdotB psidotB phidotB, vedotK\n");
}

lfi_status sh_cmd_signals(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (argc != 1) {
		lfi_error(in, "wrong # args: should be \"signals\"");
		return LFI_ERROR;
	}
	bl_system *sys = sh_assemble(in, s);
	if (!sys)
		return LFI_ERROR;
	sh_signal_table(sys, stdout);
	bl_system_free(sys);
	lfi_set_result(in, "");
	return LFI_OK;
}
