/* sh_bl_cmd_ground.c: the commands lumped (a blade that is a lumped
 * oscillator, bl_lumped.c) and ground (a friction contact between a blade
 * and the ground, bl_ground.c). */
#include "sh_bl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const lfi_keyspec sh_keys_lumped[] = {
	{ "mass", LFI_KEY_DOUBLE, 1, NULL, "m, kg (> 0)" },
	{ "stiffness", LFI_KEY_DOUBLE, 1, NULL, "k of the spring to the base, N/m (>= 0)" },
	{ "damping", LFI_KEY_DOUBLE, 0, NULL, "c of the damper to the base, N s/m (>= 0, default 0)" },
	{ NULL, 0, 0, NULL, NULL }
};

lfi_status sh_cmd_lumped(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_lumped, 1, 1);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	const char *name = lfi_keys_pos(k, 0);
	double m, kk, c;
	if (!sh_name_ok(in, name, 1) || lfi_keys_double(in, k, "mass", 0, &m) ||
	    lfi_keys_double(in, k, "stiffness", 0, &kk) || lfi_keys_double(in, k, "damping", 0, &c))
		goto out;
	bl_blade_def b = { 0 };
	bl_blade_oscillator(&b, m, kk, c);
	bl_err e = { "" };
	if (bl_blade_oscillator_check(&b, &e)) {
		lfi_error(in, "lumped %s: %s", name, e.msg);
		goto out;
	}
	sh_named_blade *slot = sh_put_blade(s, name);
	if (!slot) {
		lfi_error(in, "out of memory");
		goto out;
	}
	sh_blade_clear(&slot->v);
	slot->v = b;
	lfi_set_result(in, name);
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

const lfi_keyspec sh_keys_ground[] = {
	{ "blade", LFI_KEY_STRING, 0, NULL, "which blade, 1 ... N, or all (default)" },
	{ "normal", LFI_KEY_DOUBLE, 0, NULL, "normal load N, N (needed for a new contact)" },
	{ "arm", LFI_KEY_DOUBLE, 0, NULL, "arm r of the contact from the shroud centre, m (beam blades; default 0)" },
	{ "kt", LFI_KEY_DOUBLE, 0, NULL, "tangential contact stiffness k_t, N/m (default 0: rigid)" },
	{ "law", LFI_KEY_ENUM, 0, "paper|tanh|coulomb|none", "friction law (default paper, law (31))" },
	SH_LAW_KEYSPECS
	{ NULL, 0, 0, NULL, NULL }
};

/* blade=B (1-based) or all: the range [*lo, *hi) of blades. */
static lfi_status blade_range(lfi_interp *in, lfi_keys *k, const bl_model *m, int *lo, int *hi)
{
	const char *w;
	if (lfi_keys_string(in, k, "blade", "all", &w))
		return LFI_ERROR;
	*lo = 0;
	*hi = m->nblades;
	if (strcmp(w, "all") == 0)
		return LFI_OK;
	char *end;
	long long b = strtoll(w, &end, 10);
	if (*end || end == w || b < 1 || b > m->nblades) {
		lfi_keys_error(in, k, "blade", "got '%s'; expected all or a number 1 ... %d (the blades of the model)",
			       w, m->nblades);
		return LFI_ERROR;
	}
	*lo = (int)b - 1;
	*hi = (int)b;
	return LFI_OK;
}

/* The keys given, applied to blade b's ground contact (made if new). */
static lfi_status ground_apply(lfi_interp *in, lfi_keys *k, bl_blade_def *b, int j)
{
	if (!b->ground && !lfi_keys_has(k, "normal")) {
		lfi_error(in, "ground: blade %d has no ground contact yet: give its normal load normal=N", j + 1);
		return LFI_ERROR;
	}
	bl_law cur = b->ground ? b->ground_law : (bl_law){ 0 };
	if (lfi_keys_double(in, k, "normal", b->ground_N, &b->ground_N) ||
	    lfi_keys_double(in, k, "arm", b->ground_arm, &b->ground_arm) ||
	    lfi_keys_double(in, k, "kt", b->ground_kt, &b->ground_kt))
		return LFI_ERROR;
	if (!b->ground || lfi_keys_has(k, "law") || lfi_keys_has(k, "fs") || lfi_keys_has(k, "fd") ||
	    lfi_keys_has(k, "d") || lfi_keys_has(k, "cr") || lfi_keys_has(k, "f") || lfi_keys_has(k, "ceps") ||
	    lfi_keys_has(k, "eps"))
		if (sh_friction_law_keys(in, k, &cur, &b->ground_law))
			return LFI_ERROR;
	b->ground = 1;
	return LFI_OK;
}

lfi_status sh_cmd_ground(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (!sh_need_model(in, s))
		return LFI_ERROR;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_ground, 0, 1);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	bl_model *m = s->model, *old = NULL;
	bl_err e = { "" };
	int lo, hi, none = lfi_keys_npos(k) == 1;
	if (none && strcmp(lfi_keys_pos(k, 0), "none") != 0) {
		lfi_error_at_arg(in, 1, "expected 'none' or key=value words, got '%s'", lfi_keys_pos(k, 0));
		goto out;
	}
	if (blade_range(in, k, m, &lo, &hi))
		goto out;
	if (!(old = bl_model_copy(m, &e))) {
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	for (int j = lo; j < hi; j++) {
		if (none)
			m->blades[j].ground = 0;
		else if (ground_apply(in, k, &m->blades[j], j))
			goto undo;
	}
	if (bl_model_check_params(m, &e)) {
		lfi_error(in, "%s", e.msg);
		goto undo;
	}
	st = LFI_OK;
	goto out;
undo:
	for (int j = lo; j < hi; j++) {   /* the blades as they were (no arrays change here) */
		bl_blade_def *b = &m->blades[j], *o = &old->blades[j];
		b->ground = o->ground;
		b->ground_N = o->ground_N;
		b->ground_arm = o->ground_arm;
		b->ground_kt = o->ground_kt;
		b->ground_law = o->ground_law;
	}
out:
	bl_model_free(old);
	lfi_keys_free(k);
	return st;
}
