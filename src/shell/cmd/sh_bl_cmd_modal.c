/* sh_bl_cmd_modal.c: modal analysis and the Campbell table. */
#include "sh_bl.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A model of blade 1 of the current model alone: same blade, speed and
 * damping; no neighbours, no friction elements, no excitation. */
static bl_model *single_blade(lfi_interp *in, const bl_model *m)
{
	bl_model *b = calloc(1, sizeof *b);
	if (!b || !(b->blades = calloc(1, sizeof *b->blades)) || sh_blade_copy(&b->blades[0], &m->blades[0])) {
		bl_model_free(b);
		lfi_error(in, "out of memory");
		return NULL;
	}
	b->nblades = 1;
	b->damping = m->damping;
	b->rpm = m->rpm;
	b->pitch = m->pitch;
	b->exc.kind = BL_EXC_NONE;
	b->exc.t_off = INFINITY;
	b->exc.tab_blade = -1;
	return b;
}

/* The choices of scope=, by index. */
enum { SCOPE_BLADE, SCOPE_ASSEMBLY };

/* scope=blade|assembly: the model to analyse (a new one for blade). */
static bl_model *scope_model(lfi_interp *in, sh_session *s, lfi_keys *k, int *owned)
{
	int scope;
	if (!sh_need_model(in, s) || lfi_keys_enum(in, k, "scope", SCOPE_ASSEMBLY, &scope))
		return NULL;
	*owned = scope == SCOPE_BLADE;
	return scope == SCOPE_BLADE ? single_blade(in, s->model) : s->model;
}

const lfi_keyspec sh_keys_modes[] = {
	{ "count", LFI_KEY_INT, 0, NULL, "number of modes (default 6)" },
	{ "scope", LFI_KEY_ENUM, 0, "blade|assembly", "blade 1 alone, or the whole assembly (default)" },
	{ "gyroscopic", LFI_KEY_BOOL, 0, NULL, "include the gyroscopic coupling (default yes)" },
	{ "rpm", LFI_KEY_DOUBLE, 0, NULL, "speed for this analysis (default the model's)" },
	{ "out", LFI_KEY_STRING, 0, NULL, "- for standard output (default), none, or a file" },
	{ "shapes", LFI_KEY_STRING, 0, NULL, "write the mode shapes of blade 1 node by node to this file (- for stdout)" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Value of mode j's shape at local xi in [0, 1] of element e of blade 1:
 * v by the cubic Hermite functions of the element (from v and psi at both
 * ends), phi linearly. Node -1 is the clamped root. */
static double shape_at(const bl_system *sys, const bl_modes *md, int j, int e, double l, double xi, int torsion)
{
	const bl_blade_dofs *bd = &sys->blades[0];
	const double *x = md->shapes + (size_t)j * (size_t)md->ndof + bd->first;
	double a[3] = { 0, 0, 0 }, b[3];
	if (e > 0)
		memcpy(a, x + 3 * (e - 1), sizeof a);
	memcpy(b, x + 3 * e, sizeof b);
	if (torsion)
		return (1 - xi) * a[2] + xi * b[2];
	double h1 = 1 - 3 * xi * xi + 2 * xi * xi * xi, h2 = l * (xi - 2 * xi * xi + xi * xi * xi);
	double h3 = 3 * xi * xi - 2 * xi * xi * xi, h4 = l * (xi * xi * xi - xi * xi);
	return h1 * a[0] + h2 * a[1] + h3 * b[0] + h4 * b[1];
}

/* Mode shapes of blade 1 along the blade, 8 points per element: for each
 * mode v (bending modes) or phi (torsion modes), scaled so that the value of
 * largest magnitude is +1. */
static void shapes_print(FILE *fp, const bl_system *sys, const bl_model *m, const bl_modes *md)
{
	enum { SUB = 8 };
	const bl_blade_def *bl = &m->blades[0];
	int np = bl->nel * SUB + 1, nm = md->n;
	double *val = malloc((size_t)np * (size_t)nm * sizeof *val), *xs = malloc((size_t)np * sizeof *xs);
	if (!val || !xs) {
		free(val);
		free(xs);
		return;
	}
	double x0 = 0;
	for (int e = 0, p = 0; e < bl->nel; x0 += bl->len[e], e++)
		for (int k = e ? 1 : 0; k <= SUB; k++, p++) {
			xs[p] = x0 + bl->len[e] * k / SUB;
			for (int j = 0; j < nm; j++)
				val[p * nm + j] = shape_at(sys, md, j, e, bl->len[e], (double)k / SUB,
							   md->type[j] == BL_MODE_TORSION);
		}
	fprintf(fp, "# x/m");
	for (int j = 0; j < nm; j++)
		fprintf(fp, " %s%d/1", md->type[j] == BL_MODE_TORSION ? "phi" : "v", j + 1);
	fprintf(fp, "\n");
	for (int j = 0; j < nm; j++) {
		double big = 0;
		for (int p = 0; p < np; p++)
			if (fabs(val[p * nm + j]) > fabs(big))
				big = val[p * nm + j];
		for (int p = 0; p < np && big != 0; p++)
			val[p * nm + j] = val[p * nm + j] / big + 0.0; /* + 0.0: no "-0" */
	}
	for (int p = 0; p < np; p++) {
		fprintf(fp, "%.6g", xs[p]);
		for (int j = 0; j < nm; j++)
			fprintf(fp, " %.6g", val[p * nm + j]);
		fprintf(fp, "\n");
	}
	free(val);
	free(xs);
}

static lfi_status shapes_output(lfi_interp *in, lfi_keys *k, const bl_system *sys, const bl_model *m,
				const bl_modes *md)
{
	const char *path;
	char err[600];
	if (lfi_keys_string(in, k, "shapes", NULL, &path))
		return LFI_ERROR;
	if (!path)
		return LFI_OK;
	if (m->blades[0].oscillator) {
		lfi_keys_error(in, k, "shapes", "blade 1 is a lumped oscillator: it has no shape along a length (its "
			       "mode is the v of the table)");
		return LFI_ERROR;
	}
	sh_afile *f = sh_afile_open(path, err, sizeof err);
	if (!f) {
		lfi_keys_error(in, k, "shapes", "%s", err);
		return LFI_ERROR;
	}
	shapes_print(sh_afile_stream(f), sys, m, md);
	return sh_afile_done(in, f, ferror(sh_afile_stream(f)), path);
}

static void modes_print(lfi_interp *in, FILE *fp, const bl_modes *md, double rpm)
{
	char f[32], z[32], b[32];
	fprintf(fp, "# mode freq/Hz damping_ratio type bending_share rpm/min^-1\n");
	for (int i = 0; i < md->n; i++)
		fprintf(fp, "%d %s %s %s %s %g\n", i + 1, lfi_format_double(in, md->freq_hz[i], f),
		       lfi_format_double(in, md->damping[i], z),
		       bl_mode_type_name(md->type[i]),
		       lfi_format_double(in, md->bend_share[i], b), rpm);
}

/* Writes the table to out: "-", none or a file (atomically). */
static lfi_status modes_output(lfi_interp *in, lfi_keys *k, const bl_modes *md, double rpm)
{
	const char *out;
	char err[600];
	if (lfi_keys_string(in, k, "out", "-", &out))
		return LFI_ERROR;
	if (strcmp(out, "none") == 0)
		return LFI_OK;
	sh_afile *f = sh_afile_open(out, err, sizeof err);
	if (!f) {
		lfi_keys_error(in, k, "out", "%s", err);
		return LFI_ERROR;
	}
	modes_print(in, sh_afile_stream(f), md, rpm);
	return sh_afile_done(in, f, ferror(sh_afile_stream(f)), out);
}

/* Result: a list of {frequency type} pairs. */
static lfi_status modes_result(lfi_interp *in, const bl_modes *md)
{
	char **w = calloc((size_t)md->n + 1, sizeof *w), buf[64], num[32];
	if (!w)
		goto oom;
	for (int i = 0; i < md->n; i++) {
		snprintf(buf, sizeof buf, "%s %s", lfi_format_double(in, md->freq_hz[i], num),
			 bl_mode_type_name(md->type[i]));
		if (!(w[i] = strdup(buf))) {
			lfi_list_free(w, i);
			goto oom;
		}
	}
	char *l = lfi_list_join(md->n, w);
	lfi_list_free(w, md->n);
	if (!l)
		goto oom;
	lfi_set_result(in, l);
	free(l);
	return LFI_OK;
oom:
	lfi_error(in, "out of memory");
	return LFI_ERROR;
}

lfi_status sh_cmd_modes(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_modes, 0, 0);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	int owned = 0, gyro;
	long long count;
	double rpm, save = 0;
	bl_system *sys = NULL;
	bl_modes *md = NULL;
	bl_model *m = scope_model(in, s, k, &owned);
	if (!m || lfi_keys_int(in, k, "count", 6, &count) || lfi_keys_bool(in, k, "gyroscopic", 1, &gyro) ||
	    lfi_keys_double(in, k, "rpm", m->rpm, &rpm))
		goto out;
	if (count < 1 || count > SH_MAX_MODES) {
		lfi_keys_error(in, k, "count", "got %lld; must be 1 ... %d", count, SH_MAX_MODES);
		goto out;
	}
	if (!(rpm >= 0 && rpm <= 1e6)) {
		lfi_keys_error(in, k, "rpm", "got %g; must be 0 ... 1e6", rpm);
		goto out;
	}
	save = m->rpm;
	m->rpm = rpm;
	bl_err e = { "" };
	sys = bl_assemble(m, &e);
	m->rpm = save;
	if (!sys || !(md = bl_modal(sys, (int)count, gyro && rpm > 0, &e))) {
		lfi_error(in, "%s", e.msg);
		goto out;
	}
	int nneg = 0;
	for (int i = 0; i < md->n; i++)
		nneg += md->freq_hz[i] < 0;
	if (nneg)
		fprintf(stderr, "modes: %d mode%s diverge%s at %g rpm (negative frequency: -growth rate / 2pi)\n", nneg,
			nneg == 1 ? "" : "s", nneg == 1 ? "s" : "", rpm);
	if (modes_output(in, k, md, rpm) == LFI_OK && shapes_output(in, k, sys, m, md) == LFI_OK)
		st = modes_result(in, md);
out:
	bl_modes_free(md);
	bl_system_free(sys);
	if (owned)
		bl_model_free(m);
	lfi_keys_free(k);
	return st;
}

const lfi_keyspec sh_keys_campbell[] = {
	{ "rpm", LFI_KEY_LIST, 1, NULL, "list of speeds, rpm (e.g. [range 0 400 50])" },
	{ "count", LFI_KEY_INT, 0, NULL, "modes per speed (default 4)" },
	{ "scope", LFI_KEY_ENUM, 0, "blade|assembly", "blade 1 alone, or the whole assembly (default)" },
	{ NULL, 0, 0, NULL, NULL }
};

lfi_status sh_cmd_campbell(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_campbell, 0, 0);
	if (!k)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	int owned = 0, nr = 0;
	long long count;
	double *rpm = NULL, *f = NULL;
	bl_model *m = scope_model(in, s, k, &owned);
	if (!m || lfi_keys_list(in, k, "rpm", &rpm, &nr) || lfi_keys_int(in, k, "count", 4, &count))
		goto out;
	if (count < 1 || count > 1000 || nr < 1) {
		lfi_error(in, "campbell: need at least one speed and count = 1 ... 1000");
		goto out;
	}
	if (!(f = malloc((size_t)nr * (size_t)count * sizeof *f))) {
		lfi_error(in, "out of memory");
		goto out;
	}
	bl_err e = { "" };
	for (int r = 0; r < nr; r++) {  /* one speed at a time: Ctrl-C stops it */
		if (lfi_interrupted(in)) {
			lfi_error(in, "campbell: interrupted at %g rpm", rpm[r]);
			goto out;
		}
		if (bl_campbell(m, rpm + r, 1, (int)count, f + (size_t)r * (size_t)count, &e)) {
			lfi_error(in, "%s", e.msg);
			goto out;
		}
	}
	char buf[32];
	printf("# rpm/min^-1");
	for (int i = 0; i < count; i++)
		printf(" f%d/Hz", i + 1);
	printf("\n");
	for (int r = 0; r < nr; r++) {
		printf("%g", rpm[r]);
		for (int i = 0; i < count; i++)
			printf(" %s", lfi_format_double(in, f[r * count + i], buf));
		printf("\n");
	}
	lfi_set_result(in, "");
	st = LFI_OK;
out:
	free(rpm);
	free(f);
	if (owned)
		bl_model_free(m);
	lfi_keys_free(k);
	return st;
}
