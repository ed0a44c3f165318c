/* sh_bl_cmd_model.c: the commands that shape the current model: reference,
 * row and ring, friction-element, friction, damping, speed. */
#include "sh_bl.h"
#include "bl_friction.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEG (M_PI / 180.0)

/* Puts the reference library objects (bladesh-model(7), REFERENCE PARAMETER SET) in the session. */
static int reference_library(sh_session *s)
{
	const bl_blade_def *b = &s->model->blades[0];
	sh_named_material *m = sh_put_material(s, "steel");
	sh_named_section *sc = sh_put_section(s, "ref");
	sh_named_shroud *sr = sh_put_shroud(s, "ref");
	sh_named_blade *bl = sh_put_blade(s, "ref");
	if (!m || !sc || !sr || !bl)
		return -1;
	m->v = b->mat;
	sc->v = b->sec[0];
	sr->v = b->shroud;
	sh_blade_clear(&bl->v);
	return sh_blade_copy(&bl->v, b);
}

const lfi_keyspec sh_keys_reference[] = {
	{ "blades", LFI_KEY_INT, 0, NULL, "number of blades (default 2, the paper's couple)" },
	{ "ring", LFI_KEY_BOOL, 0, NULL, "close the row into a ring (default no)" },
	{ "elements", LFI_KEY_INT, 0, NULL, "beam elements per blade (default 5)" },
	{ NULL, 0, 0, NULL, NULL }
};

lfi_status sh_cmd_reference(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_reference, 0, 0);
	if (!k)
		return LFI_ERROR;
	long long nb, nel;
	int ring;
	lfi_status st = LFI_ERROR;
	if (lfi_keys_int(in, k, "blades", 2, &nb) || lfi_keys_int(in, k, "elements", 5, &nel) ||
	    lfi_keys_bool(in, k, "ring", 0, &ring))
		goto out;
	if (nb < 1 || nb > SH_MAX_BLADES) {
		lfi_keys_error(in, k, "blades", "got %lld; must be 1 ... %d", nb, SH_MAX_BLADES);
		goto out;
	}
	if (nel < 1 || nel > SH_MAX_ELEMENTS) {
		lfi_keys_error(in, k, "elements", "got %lld; must be 1 ... %d", nel, SH_MAX_ELEMENTS);
		goto out;
	}
	bl_err e = { "" };
	bl_model *m = bl_model_reference((int)nb, ring, (int)nel, &e);
	if (!m || bl_model_check_params(m, &e)) { /* too large: refused here, not at run */
		bl_model_free(m);
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	bl_model_free(s->model);
	s->model = m;
	s->have_model = 1;
	if (reference_library(s)) {
		lfi_error(in, "out of memory");
		goto out;
	}
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

const lfi_keyspec sh_keys_row[] = {
	{ "blades", LFI_KEY_STRING, 1, NULL, "blade name, or a list of names used in turn" },
	{ "count", LFI_KEY_INT, 0, NULL, "number of blades (default: the length of blades=, at least 2)" },
	{ "pitch_deg", LFI_KEY_DOUBLE, 0, NULL, "blade pitch, degrees (default 6)" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Friction elements for nf gaps: kept from the model if it has some, else
 * the reference element. */
static int row_friction(bl_model *m, const bl_model *old, int nf, bl_err *e)
{
	m->nfric = nf;
	m->fric = nf ? calloc((size_t)nf, sizeof *m->fric) : NULL;
	if (nf && !m->fric)
		return bl_fail(e, "out of memory");
	bl_model *ref = NULL;
	const bl_friction_def *src = old->nfric ? &old->fric[0] : NULL;
	if (!src) {
		if (!(ref = bl_model_reference(2, 0, 1, e)))
			return -1;
		src = &ref->fric[0];
	}
	for (int k = 0; k < nf; k++)
		m->fric[k] = src[0];
	bl_model_free(ref);
	return 0;
}

/* A new model with the blades named in names (cycled) and everything else
 * (damping, speed, excitation) kept from old. */
static bl_model *row_model(lfi_interp *in, sh_session *s, char **names, int nn, int count,
			   int ring, double pitch)
{
	bl_model *old = s->model, *m = calloc(1, sizeof *m);
	bl_err e = { "" };
	if (!m || !(m->blades = calloc((size_t)count, sizeof *m->blades)))
		goto oom;
	m->nblades = count;
	m->ring = ring;
	m->damping = old->damping;
	m->rpm = old->rpm;
	m->pitch = pitch;
	m->exc = old->exc;
	m->base = old->base;
	old->exc.tab_t = old->exc.tab_f = NULL; /* the table moves to the new model */
	old->exc.ntab = 0;
	if (old->exc.kind == BL_EXC_TABLE)
		old->exc.kind = BL_EXC_NONE;
	for (int j = 0; j < count; j++) {
		sh_named_blade *b = sh_find_blade(s, names[j % nn]);
		if (!b) {
			lfi_error(in, "unknown blade '%s' (define it with 'blade')", names[j % nn]);
			bl_model_free(m);
			return NULL;
		}
		if (sh_blade_copy(&m->blades[j], &b->v))
			goto oom;
	}
	int nf = ring ? count : count - 1;
	if (row_friction(m, old, old->nfric || !s->have_model ? nf : 0, &e)) {
		lfi_error(in, "%s", e.msg);
		bl_model_free(m);
		return NULL;
	}
	return m;
oom:
	lfi_error(in, "out of memory");
	bl_model_free(m);
	return NULL;
}

lfi_status sh_cmd_row(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	int ring = strcmp(argv[0], "ring") == 0;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_row, 0, 0);
	if (!k)
		return LFI_ERROR;
	const char *bl;
	char **names = NULL;
	int nn = 0;
	long long count;
	double pitch;
	lfi_status st = LFI_ERROR;
	if (lfi_keys_string(in, k, "blades", NULL, &bl) || lfi_keys_double(in, k, "pitch_deg", 6.0, &pitch))
		goto out;
	if ((nn = lfi_list_split(in, bl, &names)) < 0)
		goto out;
	if (nn == 0) {
		lfi_keys_error(in, k, "blades", "expected at least one blade name");
		goto out;
	}
	if (lfi_keys_int(in, k, "count", nn > 1 ? nn : 2, &count))
		goto out;
	if (count < (ring ? 3 : 1) || count > SH_MAX_BLADES) {
		lfi_keys_error(in, k, "count", "got %lld; must be %d ... %d", count, ring ? 3 : 1, SH_MAX_BLADES);
		goto out;
	}
	if (!(pitch > 0 && pitch < 360)) {
		lfi_keys_error(in, k, "pitch_deg", "got %g; must lie in (0, 360)", pitch);
		goto out;
	}
	bl_model *m = row_model(in, s, names, nn, (int)count, ring, pitch * DEG);
	if (!m)
		goto out;
	bl_err e = { "" };
	if (bl_model_check_params(m, &e)) { /* too large: refused here, not at run */
		if (m->exc.kind == BL_EXC_TABLE) { /* the table goes back to the old model */
			s->model->exc = m->exc;
			m->exc.tab_t = m->exc.tab_f = NULL;
			m->exc.ntab = 0;
		}
		bl_model_free(m);
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	bl_model_free(s->model);
	s->model = m;
	s->have_model = 1;
	st = LFI_OK;
out:
	if (names)
		lfi_list_free(names, nn);
	lfi_keys_free(k);
	return st;
}

/* element=K (1-based) or all: the range [*lo, *hi) of friction elements. */
static lfi_status element_range(lfi_interp *in, lfi_keys *k, const bl_model *m, int *lo, int *hi)
{
	const char *w;
	if (lfi_keys_string(in, k, "element", "all", &w))
		return LFI_ERROR;
	*lo = 0;
	*hi = m->nfric;
	if (strcmp(w, "all") == 0)
		return LFI_OK;
	long long e;
	char *end;
	e = strtoll(w, &end, 10);
	if (*end || end == w || e < 1 || e > m->nfric) {
		lfi_keys_error(in, k, "element", "got '%s'; expected all or a number 1 ... %d (the friction elements of the model)",
			       w, m->nfric);
		return LFI_ERROR;
	}
	*lo = (int)e - 1;
	*hi = (int)e;
	return LFI_OK;
}

const lfi_keyspec sh_keys_friction_element[] = {
	{ "element", LFI_KEY_STRING, 0, NULL, "which element, 1 ... N, or all (default)" },
	{ "mass", LFI_KEY_DOUBLE, 0, NULL, "m_e, kg" },
	{ "stiffness", LFI_KEY_DOUBLE, 0, NULL, "k_e of each spring to a shroud, N/m" },
	{ "radius", LFI_KEY_DOUBLE, 0, NULL, "r_e, radius of the element's centre, m" },
	{ "beta_deg", LFI_KEY_DOUBLE, 0, NULL, "wedge angle beta, degrees" },
	{ "delta_deg", LFI_KEY_DOUBLE, 0, NULL, "wedge angle delta, degrees" },
	{ "arm_a", LFI_KEY_DOUBLE, 0, NULL, "r_A, arm of contact A, m" },
	{ "arm_b", LFI_KEY_DOUBLE, 0, NULL, "r_B, arm of contact B, m" },
	{ "pull", LFI_KEY_DOUBLE, 0, NULL, "F_p, static pull on the element, N" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Applies the keys given to one friction element definition. */
static lfi_status fe_apply(lfi_interp *in, lfi_keys *k, bl_friction_def *f)
{
	double bdeg = f->beta / DEG, ddeg = f->delta / DEG;
	if (lfi_keys_double(in, k, "mass", f->me, &f->me) ||
	    lfi_keys_double(in, k, "stiffness", f->ke, &f->ke) ||
	    lfi_keys_double(in, k, "radius", f->re, &f->re) ||
	    lfi_keys_double(in, k, "beta_deg", bdeg, &bdeg) ||
	    lfi_keys_double(in, k, "delta_deg", ddeg, &ddeg) ||
	    lfi_keys_double(in, k, "arm_a", f->rA, &f->rA) ||
	    lfi_keys_double(in, k, "arm_b", f->rB, &f->rB) ||
	    lfi_keys_double(in, k, "pull", f->Fp, &f->Fp))
		return LFI_ERROR;
	f->beta = bdeg * DEG;
	f->delta = ddeg * DEG;
	return LFI_OK;
}

lfi_status sh_cmd_friction_element(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (!sh_need_model(in, s))
		return LFI_ERROR;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_friction_element, 0, 1);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	bl_model *m = s->model;
	if (lfi_keys_npos(k) == 1) {
		const char *w = lfi_keys_pos(k, 0);
		if (strcmp(w, "none") != 0) {
			lfi_error_at_arg(in, 1, "expected 'none' or key=value words, got '%s'", w);
			goto out;
		}
		free(m->fric);
		m->fric = NULL;
		m->nfric = 0;
		st = LFI_OK;
		goto out;
	}
	if (m->nfric == 0) {
		bl_model tmp = *m;
		tmp.nfric = 0;
		bl_err e = { "" };
		if (row_friction(m, &tmp, m->ring ? m->nblades : m->nblades - 1, &e)) {
			lfi_error(in, "%s", e.msg);
			goto out;
		}
	}
	int lo, hi;
	if (element_range(in, k, m, &lo, &hi))
		goto out;
	for (int i = lo; i < hi; i++)
		if (fe_apply(in, k, &m->fric[i]))
			goto out;
	bl_err e = { "" };
	if (bl_model_check_params(m, &e)) {
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

/* The choices of law= (sh_keys_friction), by index. */
enum { LAW_PAPER, LAW_TANH, LAW_COULOMB, LAW_NONE, LAW_COUNT };

const lfi_keyspec sh_keys_friction[] = {
	{ "law", LFI_KEY_ENUM, 0, "paper|tanh|coulomb|none", "friction law (default paper, law (31))" },
	{ "element", LFI_KEY_STRING, 0, NULL, "which element, 1 ... N, or all (default)" },
	SH_LAW_KEYSPECS
	{ NULL, 0, 0, NULL, NULL }
};

/* The paper-law parameters {f_s, f_d, d, c_r} now in force (reference if
 * the element's law is another). */
static void paper_params(const bl_law *l, double p[4])
{
	if (l->name && strcmp(l->name, "paper") == 0) {
		memcpy(p, l->p, 4 * sizeof *p);
		return;
	}
	memcpy(p, bl_paper_defaults, BL_PAPER_NP * sizeof *p);
}

/* Keys that belong to another law than the one chosen are an error. */
static lfi_status friction_keys_fit(lfi_interp *in, lfi_keys *k, int law)
{
	static const char *const own[LAW_COUNT][4] = {
		{ "fs", "fd", "d", "cr" }, { "f", "ceps", "fd", "cr" }, { "f", "eps", "fd", "cr" }, { 0 }
	};
	static const char *const all[] = { "fs", "fd", "d", "cr", "f", "ceps", "eps" };
	static const char *const lname[LAW_COUNT] = { "paper", "tanh", "coulomb", "none" };
	for (size_t i = 0; i < sizeof all / sizeof *all; i++) {
		if (!lfi_keys_has(k, all[i]))
			continue;
		int ok = 0;
		for (int j = 0; j < 4; j++)
			ok |= own[law][j] && strcmp(own[law][j], all[i]) == 0;
		if (!ok) {
			lfi_keys_error(in, k, all[i], "does not belong to law=%s", lname[law]);
			return LFI_ERROR;
		}
	}
	return LFI_OK;
}

static lfi_status friction_law(lfi_interp *in, lfi_keys *k, int law, const bl_law *cur, bl_law *out)
{
	double p[4];
	bl_err e = { "" };
	int rc = 0;
	paper_params(cur, p);
	if (lfi_keys_double(in, k, "fs", p[0], &p[0]) || lfi_keys_double(in, k, "fd", p[1], &p[1]) ||
	    lfi_keys_double(in, k, "d", p[2], &p[2]) || lfi_keys_double(in, k, "cr", p[3], &p[3]))
		return LFI_ERROR;
	double f, w;
	switch (law) {
	case LAW_PAPER:
		rc = bl_law_paper(out, p[0], p[1], p[2], p[3], &e);
		break;
	case LAW_TANH:
	case LAW_COULOMB:
		if (lfi_keys_double(in, k, "f", p[1], &f) ||
		    lfi_keys_double(in, k, law == LAW_TANH ? "ceps" : "eps", p[3], &w))
			return LFI_ERROR;
		rc = law == LAW_TANH ? bl_law_tanh(out, f, w, &e) : bl_law_coulomb(out, f, w, &e);
		break;
	default:
		bl_law_none(out);
	}
	if (rc) {
		lfi_error(in, "%s", e.msg);
		return LFI_ERROR;
	}
	return LFI_OK;
}

lfi_status sh_cmd_friction(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	if (!sh_need_model(in, s))
		return LFI_ERROR;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_friction, 0, 0);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	bl_model *m = s->model;
	int law, lo, hi;
	if (m->nfric == 0) {
		lfi_error(in, "the model has no friction elements (add them with 'friction-element')");
		goto out;
	}
	if (lfi_keys_enum(in, k, "law", LAW_PAPER, &law) || friction_keys_fit(in, k, law) ||
	    element_range(in, k, m, &lo, &hi))
		goto out;
	for (int i = lo; i < hi; i++)
		if (friction_law(in, k, law, &m->fric[i].law, &m->fric[i].law))
			goto out;
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

const lfi_keyspec sh_keys_damping[] = {
	{ "ratio", LFI_KEY_DOUBLE, 0, NULL, "damping ratio of the two lowest bending modes" },
	{ "alpha", LFI_KEY_DOUBLE, 0, NULL, "mass-proportional coefficient, 1/s" },
	{ "beta", LFI_KEY_DOUBLE, 0, NULL, "stiffness-proportional coefficient, s" },
	{ NULL, 0, 0, NULL, NULL }
};

lfi_status sh_cmd_damping(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_damping, 0, 1);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	bl_damping_def d = { BL_DAMP_NONE, 0, 0, 0 };
	int has_r = lfi_keys_has(k, "ratio"), has_ab = lfi_keys_has(k, "alpha") || lfi_keys_has(k, "beta");
	if (lfi_keys_npos(k) == 1) {
		if (strcmp(lfi_keys_pos(k, 0), "none") != 0 || has_r || has_ab) {
			lfi_error_at_arg(in, 1, "expected 'damping none', 'damping ratio=Z' or 'damping alpha=A beta=B'");
			goto out;
		}
	} else if (has_r == has_ab) {
		lfi_error(in, "damping: give ratio= or alpha= and beta= (or 'damping none')");
		goto out;
	} else if (has_r) {
		d.kind = BL_DAMP_RATIO;
		if (lfi_keys_double(in, k, "ratio", 0, &d.zeta))
			goto out;
		if (!(d.zeta >= 0 && d.zeta < 1)) {
			lfi_keys_error(in, k, "ratio", "got %g; must lie in [0, 1)", d.zeta);
			goto out;
		}
	} else {
		d.kind = BL_DAMP_ALPHABETA;
		if (lfi_keys_double(in, k, "alpha", 0, &d.alpha) || lfi_keys_double(in, k, "beta", 0, &d.beta))
			goto out;
		if (!(d.alpha >= 0) || !isfinite(d.alpha)) {
			lfi_keys_error(in, k, "alpha", "got %g; must be >= 0 (1/s)", d.alpha);
			goto out;
		}
		if (!(d.beta >= 0) || !isfinite(d.beta)) {
			lfi_keys_error(in, k, "beta", "got %g; must be >= 0 (s)", d.beta);
			goto out;
		}
	}
	bl_damping_def was = s->model->damping;
	s->model->damping = d;
	bl_err e = { "" };
	if (bl_model_check(s->model, &e)) {
		s->model->damping = was;
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	st = LFI_OK;
out:
	lfi_keys_free(k);
	return st;
}

const lfi_keyspec sh_keys_speed[] = {
	{ "rpm", LFI_KEY_DOUBLE, 1, NULL, "disk speed, revolutions per minute" },
	{ NULL, 0, 0, NULL, NULL }
};

lfi_status sh_cmd_speed(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_speed, 0, 0);
	if (!k)
		return LFI_ERROR;
	double rpm;
	lfi_status st = lfi_keys_double(in, k, "rpm", 0, &rpm);
	if (st == LFI_OK && (!isfinite(rpm) || rpm < 0 || rpm > 1e6)) {
		lfi_keys_error(in, k, "rpm", "got %g; must be 0 ... 1e6", rpm);
		st = LFI_ERROR;
	}
	if (st == LFI_OK)
		s->model->rpm = rpm;
	lfi_keys_free(k);
	return st;
}

lfi_status sh_friction_law_keys(lfi_interp *in, lfi_keys *k, const bl_law *cur, bl_law *out)
{
	int law;
	if (lfi_keys_enum(in, k, "law", LAW_PAPER, &law) || friction_keys_fit(in, k, law))
		return LFI_ERROR;
	return friction_law(in, k, law, cur, out);
}
