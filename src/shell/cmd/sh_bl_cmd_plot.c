/* sh_bl_cmd_plot.c: plots of recorded signals with gnuplot.
 *
 * The gnuplot script is self-contained (the data are an inline data block),
 * so the same text can be written to a file when gnuplot is missing. A PNG is
 * written to a temporary name and renamed when gnuplot has finished.
 *
 * A run with a "stable" column (an frc curve: 1 stable, 0 unstable, -1 not
 * computed) and an unstable point draws each signal as two series: solid where the point is not
 * unstable, dashed where it or a neighbour is (so the two meet). */
#include "sh_bl.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* The sizes a PNG picture may have (size=WxH), pixels. */
#define PLOT_MIN_PX 50
#define PLOT_MAX_PX 10000
/* Runs one plot overlays. */
#define SH_PLOT_MAX_RUNS 64

const lfi_keyspec sh_keys_plot[] = {
	{ "run", LFI_KEY_STRING, 0, NULL, "run name, or a list of runs to overlay (default the latest)" },
	{ "signals", LFI_KEY_STRING, 0, NULL, "list of recorded signals (default the first)" },
	{ "x", LFI_KEY_STRING, 0, NULL, "a recorded signal as the abscissa instead of time: x-y plots, such as ftB1 against slipB1" },
	{ "from", LFI_KEY_DOUBLE, 0, NULL, "start of the window, s" },
	{ "to", LFI_KEY_DOUBLE, 0, NULL, "end of the window, s" },
	{ "png", LFI_KEY_STRING, 0, NULL, "write a PNG picture to this file instead of a window" },
	{ "title", LFI_KEY_STRING, 0, NULL, "title of the plot" },
	{ "script", LFI_KEY_STRING, 0, NULL, "also write the gnuplot script to this file" },
	{ "size", LFI_KEY_STRING, 0, NULL, "PNG size in pixels, WxH (default 1000x600)" },
	{ NULL, 0, 0, NULL, NULL }
};

typedef struct plot_spec {
	int nruns;
	sh_run **runs;
	int nsig;
	char **sig;         /* signal names */
	int *col;           /* nruns x nsig column of each */
	const char *x;      /* x=: the abscissa's signal, or NULL (time) */
	int xcol[SH_PLOT_MAX_RUNS]; /* its column in each run */
	double from, to;
	const char *png, *title, *size;
} plot_spec;

static int have_gnuplot(void)
{
	const char *path = getenv("PATH");
	if (!path)
		return 0;
	char *p = strdup(path), *save = NULL, buf[4096];
	int ok = 0;
	for (char *d = p ? strtok_r(p, ":", &save) : NULL; d && !ok; d = strtok_r(NULL, ":", &save)) {
		snprintf(buf, sizeof buf, "%s/gnuplot", d);
		ok = access(buf, X_OK) == 0;
	}
	free(p);
	return ok;
}

/* A gnuplot string literal: backslashes and quotes escaped. */
static void gp_string(FILE *fp, const char *s)
{
	fputc('"', fp);
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			fputc('\\', fp);
		fputc(*s == '\n' ? ' ' : *s, fp);
	}
	fputc('"', fp);
}

/* The column of run's "stable" flags if one of its points is unstable (0),
 * or -1. */
static int stable_col(const sh_run *run)
{
	for (int i = 0; i < run->nsig; i++)
		if (strcmp(run->sig[i].name, "stable") == 0)
			for (long j = 0; j < run->nrows; j++)
				if (run->data[j * (run->nsig + 1) + 1 + i] == 0)
					return i;
	return -1;
}

/* Row i of run is an unstable point (stable flag 0). */
static int unstable_row(const sh_run *run, int sc, long i)
{
	return sc >= 0 && i >= 0 && i < run->nrows && run->data[i * (run->nsig + 1) + 1 + sc] == 0;
}

/* Run r's block: x, then per signal its value (with a stable column: its
 * solid value, NaN at unstable points, and its dashed value, NaN away from
 * them). */
static void gp_data(FILE *fp, const plot_spec *p, int r)
{
	const sh_run *run = p->runs[r];
	int w = run->nsig + 1, sc = stable_col(run);
	fprintf(fp, "$run%d << EOD\n", r);
	for (long i = 0; i < run->nrows; i++) {
		const double *row = run->data + i * w;
		if (row[0] < p->from || row[0] > p->to)
			continue;
		int un = unstable_row(run, sc, i), near = un || unstable_row(run, sc, i - 1) || unstable_row(run, sc, i + 1);
		fprintf(fp, "%.10g", p->x ? row[1 + p->xcol[r]] : row[0]);
		for (int c = 0; c < p->nsig; c++) {
			double y = row[1 + p->col[r * p->nsig + c]];
			if (sc < 0)
				fprintf(fp, " %.10g", y);
			else
				fprintf(fp, " %.10g %.10g", un ? NAN : y, near ? y : NAN);
		}
		fputc('\n', fp);
	}
	fprintf(fp, "EOD\n");
}

/* The label of an axis: the signals in unit u, then the unit, "v1, v2 (m)". */
static void axis_label(FILE *fp, const plot_spec *p, const char *u)
{
	char buf[512] = "";
	size_t n = 0;
	for (int c = 0; c < p->nsig && n < sizeof buf - 80; c++)
		if (strcmp(p->runs[0]->sig[p->col[c]].unit, u) == 0)
			n += (size_t)snprintf(buf + n, sizeof buf - n, "%s%s", n ? ", " : "", p->sig[c]);
	snprintf(buf + n, sizeof buf - n, " (%s)", u);
	gp_string(fp, buf);
}

/* The distinct units of the plotted signals, in order of first use (at
 * most SH_PLOT_MAX_UNITS); their count. */
#define SH_PLOT_MAX_UNITS 8
static int plot_units(const plot_spec *p, const char **u)
{
	int nu = 0;
	for (int c = 0; c < p->nsig; c++) {
		const char *s = p->runs[0]->sig[p->col[c]].unit;
		int k = 0;
		while (k < nu && strcmp(u[k], s) != 0)
			k++;
		if (k == nu && nu < SH_PLOT_MAX_UNITS)
			u[nu++] = s;
	}
	return nu;
}

/* A constant signal gives gnuplot an empty range, which it widens with a
 * warning: set the range of the axis of unit u around the value itself. */
static void gp_range(FILE *fp, const plot_spec *p, const char *u, const char *axis)
{
	double lo = INFINITY, hi = -INFINITY;
	for (int r = 0; r < p->nruns; r++) {
		const sh_run *run = p->runs[r];
		for (long i = 0; i < run->nrows; i++) {
			const double *row = run->data + i * (run->nsig + 1);
			if (row[0] < p->from || row[0] > p->to)
				continue;
			for (int c = 0; c < p->nsig; c++)
				if (strcmp(run->sig[p->col[r * p->nsig + c]].unit, u) == 0 && isfinite(row[1 + p->col[r * p->nsig + c]])) {
					lo = fmin(lo, row[1 + p->col[r * p->nsig + c]]);
					hi = fmax(hi, row[1 + p->col[r * p->nsig + c]]);
				}
		}
	}
	if (isfinite(lo) && lo == hi) {
		double d = lo != 0 ? 0.1 * fabs(lo) : 1;
		fprintf(fp, "set %srange [%.10g:%.10g]\n", axis, lo - d, lo + d);
	} else {
		fprintf(fp, "set %srange [*:*]\n", axis);
	}
}

/* The plot command of the signals in unit u (all when u is NULL; on y2
 * those in unit u2): colour by signal, dash by run, the unstable points of
 * an frc curve dashed. */
static void gp_plot(FILE *fp, const plot_spec *p, const char *u, const char *u2)
{
	const sh_run *r0 = p->runs[0];
	int first = 1;
	fprintf(fp, "plot ");
	for (int r = 0; r < p->nruns; r++)
		for (int c = 0; c < p->nsig; c++) {
			const char *uc = r0->sig[p->col[c]].unit;
			if (u && strcmp(uc, u) != 0 && !(u2 && strcmp(uc, u2) == 0))
				continue;
			const char *ax = u2 && strcmp(uc, u2) == 0 ? "axes x1y2" : "axes x1y1";
			char t[200];
			snprintf(t, sizeof t, "%s%s%s (%s)", p->nruns > 1 ? p->runs[r]->name : "", p->nruns > 1 ? " " : "",
				 p->sig[c], uc);
			int sc = stable_col(p->runs[r]), yc = sc < 0 ? c + 2 : 2 * c + 2;
			fprintf(fp, "%s$run%d using 1:%d with lines lc %d dt %d %s title ", first ? "" : ", ", r, yc, c + 1,
				2 * r + 1, ax);
			gp_string(fp, t);
			if (sc >= 0)
				fprintf(fp, ", $run%d using 1:%d with lines lc %d dt 2 %s title \"(unstable)\"", r, yc + 1, c + 1,
					ax);
			first = 0;
		}
	fprintf(fp, "\n");
}

/* One or two units: one panel, the second unit on the right axis; more:
 * one panel per unit, stacked (multiplot). Ticks in engineering notation
 * with SI prefixes (25u for 2.5e-5). */
static void gp_script(FILE *fp, const plot_spec *p, const char *terminal, const char *output)
{
	const sh_run *r0 = p->runs[0];
	const char *u[SH_PLOT_MAX_UNITS];
	int nu = plot_units(p, u);
	for (int r = 0; r < p->nruns; r++)
		gp_data(fp, p, r);
	fprintf(fp, "set terminal %s\nset termoption noenhanced\nset encoding utf8\n", terminal);
	if (output) {
		fprintf(fp, "set output ");
		gp_string(fp, output);
		fputc('\n', fp);
	}
	fprintf(fp, "set xlabel \"%s (%s)\"\nset grid\nset key outside bottom center horizontal\n",
		p->x ? p->x : sh_run_xname(r0), p->x ? r0->sig[p->xcol[0]].unit : sh_run_xunit(r0));
	fprintf(fp, "set format y \"%%.1s%%c\"\nset format y2 \"%%.1s%%c\"\n");
	if (nu <= 2) {
		fprintf(fp, "set title ");
		gp_string(fp, p->title);
		fprintf(fp, "\nset ylabel ");
		axis_label(fp, p, u[0]);
		fputc('\n', fp);
		gp_range(fp, p, u[0], "y");
		if (nu == 2) {
			fprintf(fp, "set y2label ");
			axis_label(fp, p, u[1]);
			fprintf(fp, "\nset y2tics\nset ytics nomirror\n");
			gp_range(fp, p, u[1], "y2");
		}
		gp_plot(fp, p, nu == 2 ? u[0] : NULL, nu == 2 ? u[1] : NULL);
	} else {
		fprintf(fp, "set multiplot layout %d,1 title ", nu);
		gp_string(fp, p->title);
		fprintf(fp, "\nset key inside top right\nset xlabel \"\"\n");
		for (int k = 0; k < nu; k++) {
			if (k == nu - 1)   /* the abscissa's label on the last panel only */
				fprintf(fp, "set xlabel \"%s (%s)\"\n", p->x ? p->x : sh_run_xname(r0),
					p->x ? r0->sig[p->xcol[0]].unit : sh_run_xunit(r0));
			fprintf(fp, "set ylabel ");
			axis_label(fp, p, u[k]);
			fputc('\n', fp);
			gp_range(fp, p, u[k], "y");
			gp_plot(fp, p, u[k], NULL);
		}
		fprintf(fp, "unset multiplot\n");
	}
	if (output)
		fprintf(fp, "unset output\n");
}

static lfi_status plot_runs(lfi_interp *in, sh_session *s, lfi_keys *k, plot_spec *p)
{
	const char *list;
	char **names = NULL;
	if (lfi_keys_string(in, k, "run", NULL, &list))
		return LFI_ERROR;
	if (!list) {
		if (s->nrun == 0) {
			lfi_error(in, "no runs yet: use 'run' first");
			return LFI_ERROR;
		}
		p->runs = malloc(sizeof *p->runs);
		if (!p->runs)
			goto oom;
		p->runs[0] = s->run[s->nrun - 1];
		p->nruns = 1;
		return LFI_OK;
	}
	int n = lfi_list_split(in, list, &names);
	if (n < 0)
		return LFI_ERROR;
	if (n == 0 || !(p->runs = calloc((size_t)n, sizeof *p->runs))) {
		lfi_list_free(names, n);
		if (n == 0) {
			lfi_keys_error(in, k, "run", "expected at least one run name");
			return LFI_ERROR;
		}
		goto oom;
	}
	for (int i = 0; i < n; i++)
		if (!(p->runs[i] = sh_find_run(s, names[i]))) {
			lfi_keys_error(in, k, "run", "no run named '%s' (see 'runs')", names[i]);
			lfi_list_free(names, n);
			return LFI_ERROR;
		}
	p->nruns = n;
	lfi_list_free(names, n);
	if (n > SH_PLOT_MAX_RUNS) {
		lfi_keys_error(in, k, "run", "%d runs: at most %d in one plot", n, SH_PLOT_MAX_RUNS);
		return LFI_ERROR;
	}
	for (int i = 1; i < n; i++)
		if (strcmp(sh_run_xname(p->runs[i]), sh_run_xname(p->runs[0])) != 0) {
			lfi_keys_error(in, k, "run", "runs %s and %s have different first columns (%s, %s): they "
				       "cannot share an x axis", p->runs[0]->name, p->runs[i]->name,
				       sh_run_xname(p->runs[0]), sh_run_xname(p->runs[i]));
			return LFI_ERROR;
		}
	return LFI_OK;
oom:
	lfi_error(in, "out of memory");
	return LFI_ERROR;
}

/* x=: the column of the abscissa's signal in every run */
static lfi_status plot_x(lfi_interp *in, lfi_keys *k, plot_spec *p)
{
	if (lfi_keys_string(in, k, "x", NULL, &p->x) || !p->x)
		return p->x ? LFI_ERROR : LFI_OK;
	for (int r = 0; r < p->nruns; r++) {
		p->xcol[r] = -1;
		for (int i = 0; i < p->runs[r]->nsig; i++)
			if (strcmp(p->runs[r]->sig[i].name, p->x) == 0)
				p->xcol[r] = i;
		if (p->xcol[r] < 0) {
			lfi_keys_error(in, k, "x", "run %s did not record '%s'", p->runs[r]->name, p->x);
			return LFI_ERROR;
		}
	}
	return LFI_OK;
}

static lfi_status plot_signals(lfi_interp *in, lfi_keys *k, plot_spec *p)
{
	const char *list;
	if (lfi_keys_string(in, k, "signals", NULL, &list))
		return LFI_ERROR;
	if (!list)
		list = p->runs[0]->sig[0].name;
	if ((p->nsig = lfi_list_split(in, list, &p->sig)) < 0) {
		p->nsig = 0;
		return LFI_ERROR;
	}
	if (p->nsig == 0) {
		lfi_keys_error(in, k, "signals", "expected at least one signal name");
		return LFI_ERROR;
	}
	if (!(p->col = calloc((size_t)p->nruns * (size_t)p->nsig, sizeof *p->col))) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	for (int r = 0; r < p->nruns; r++)
		for (int c = 0; c < p->nsig; c++) {
			const sh_run *run = p->runs[r];
			int j = -1;
			for (int i = 0; i < run->nsig; i++)
				if (strcmp(run->sig[i].name, p->sig[c]) == 0)
					j = i;
			if (j < 0) {
				lfi_keys_error(in, k, "signals", "run %s did not record '%s'", run->name, p->sig[c]);
				return LFI_ERROR;
			}
			p->col[r * p->nsig + c] = j;
		}
	return plot_x(in, k, p);
}

/* Writes the script (atomically) to path. */
static lfi_status write_script(lfi_interp *in, const plot_spec *p, const char *path, const char *term, const char *out)
{
	char err[600];
	sh_afile *f = sh_afile_open(path, err, sizeof err);
	if (!f) {
		lfi_error(in, "%s", err);
		return LFI_ERROR;
	}
	gp_script(sh_afile_stream(f), p, term, out);
	return sh_afile_done(in, f, ferror(sh_afile_stream(f)), path);
}

/* Runs gnuplot on the script; for a PNG, into path.tmp then renamed. */
static lfi_status run_gnuplot(lfi_interp *in, const plot_spec *p, const char *term)
{
	char *tmp = NULL;
	if (p->png) {
		size_t n = strlen(p->png) + 16;
		if (!(tmp = malloc(n))) {
			lfi_error(in, "out of memory");
			return LFI_ERROR;
		}
		snprintf(tmp, n, "%s.tmp%ld", p->png, (long)getpid());
	}
	fflush(stdout);
	/* gnuplot's own output never reaches stdout, which carries data only */
	FILE *gp = popen(p->png ? "gnuplot >&2" : "gnuplot -persist >&2", "w");
	if (!gp) {
		lfi_error(in, "cannot start gnuplot: %s", strerror(errno));
		free(tmp);
		return LFI_ERROR;
	}
	/* no window: the text plot goes to stderr, stdout stays data only */
	gp_script(gp, p, term, tmp ? tmp : strncmp(term, "dumb", 4) == 0 ? "/dev/stderr" : NULL);
	int status = pclose(gp);
	lfi_status st = LFI_OK;
	if (status != 0) {
		lfi_error(in, "gnuplot failed (status %d)", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
		st = LFI_ERROR;
	} else if (tmp && rename(tmp, p->png) != 0) {
		lfi_error(in, "cannot write '%s': %s", p->png, strerror(errno));
		st = LFI_ERROR;
	}
	if (tmp && st != LFI_OK)
		unlink(tmp);
	free(tmp);
	return st;
}

/* A PNG that cannot be written is refused before gnuplot runs (at the key,
 * like out= elsewhere): gnuplot itself, when it cannot open its output,
 * prints a message naming its temporary file and draws to its stdout. */
static lfi_status png_writable(lfi_interp *in, lfi_keys *k, const char *png)
{
	struct stat sb;
	if (stat(png, &sb) == 0 && S_ISDIR(sb.st_mode)) {
		lfi_keys_error(in, k, "png", "cannot write '%s': %s", png, strerror(EISDIR));
		return LFI_ERROR;
	}
	size_t n = strlen(png) + 16;
	char *tmp = malloc(n);
	if (!tmp) {
		lfi_error(in, "out of memory");
		return LFI_ERROR;
	}
	snprintf(tmp, n, "%s.tmp.XXXXXX", png);
	int fd = mkstemp(tmp);
	if (fd < 0) {
		lfi_keys_error(in, k, "png", "cannot write '%s': %s", png, strerror(errno));
		free(tmp);
		return LFI_ERROR;
	}
	close(fd);
	unlink(tmp);
	free(tmp);
	return LFI_OK;
}

static void plot_free(plot_spec *p)
{
	free(p->runs);
	if (p->sig)
		lfi_list_free(p->sig, p->nsig);
	free(p->col);
}

lfi_status sh_cmd_plot(lfi_interp *in, int argc, char **argv, void *client)
{
	sh_session *s = sh_app_bl(client);
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_plot, 0, 0);
	if (!k)
		return LFI_ERROR;
	plot_spec p = { 0 };
	const char *script = NULL;
	char term[128], deftitle[240];
	lfi_status st = LFI_ERROR;
	if (plot_runs(in, s, k, &p) || plot_signals(in, k, &p) ||
	    lfi_keys_double(in, k, "from", -INFINITY, &p.from) || lfi_keys_double(in, k, "to", INFINITY, &p.to) ||
	    lfi_keys_string(in, k, "png", NULL, &p.png) || lfi_keys_string(in, k, "script", NULL, &script) ||
	    lfi_keys_string(in, k, "size", "1000x600", &p.size))
		goto out;
	if (p.nruns == 1 && p.runs[0]->desc[0])
		snprintf(deftitle, sizeof deftitle, "%s", p.runs[0]->desc);
	else
		snprintf(deftitle, sizeof deftitle, "run %s", p.runs[0]->name);
	if (lfi_keys_string(in, k, "title", deftitle, &p.title))
		goto out;
	int w, h;
	if (sscanf(p.size, "%dx%d", &w, &h) != 2 || w < PLOT_MIN_PX || h < PLOT_MIN_PX || w > PLOT_MAX_PX || h > PLOT_MAX_PX) {
		lfi_keys_error(in, k, "size", "got '%s'; expected WxH in pixels, each %d ... %d, e.g. 1000x600", p.size,
			       PLOT_MIN_PX, PLOT_MAX_PX);
		goto out;
	}
	if (p.png && png_writable(in, k, p.png))
		goto out;
	if (p.png)
		snprintf(term, sizeof term, "pngcairo size %d,%d", w, h);
	else
		snprintf(term, sizeof term, "%s", getenv("DISPLAY") ? "x11" : "dumb size 100,30");
	if (script && write_script(in, &p, script, term, p.png))
		goto out;
	if (!have_gnuplot()) {
		const char *path = script ? script : "bladesh-plot.gp";
		if (!script && write_script(in, &p, path, term, p.png))
			goto out;
		fprintf(stderr, "plot: gnuplot is not installed; the script it would have used is in %s\n", path);
		st = LFI_OK;
		goto out;
	}
	st = run_gnuplot(in, &p, term);
out:
	if (st == LFI_OK)
		lfi_set_result(in, "");
	plot_free(&p);
	lfi_keys_free(k);
	return st;
}
