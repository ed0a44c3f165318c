/* bl_record.c: reading measured records (bl_record.h). One pass over the
 * file: the header fixes the columns, every data line must have as many
 * finite numbers, time must increase. The memory the data will take is
 * estimated from the share of the file read so far and checked against a
 * limit before it is spent. */
#include "bl_record.h"
#include "bl_fstamp.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void bl_record_opts_default(bl_record_opts *o)
{
	o->time_col = NULL;
	o->min_samples = 8;
	o->max_bytes = 1024.0 * 1024 * 1024;
}

void bl_record_free(bl_record *r)
{
	if (!r)
		return;
	for (int c = 0; c < r->ncol; c++) {
		if (r->name)
			free(r->name[c]);
		if (r->unit)
			free(r->unit[c]);
		if (r->col)
			free(r->col[c]);
	}
	free(r->name);
	free(r->unit);
	free(r->col);
	free(r->line);
	free(r->path);
	free(r);
}

/* most columns of a record */
#define BL_RECORD_MAXF 4096

static int is_blank(char c)
{
	return c == ' ' || c == '\t' || c == '\r';
}

/* Splits s in place into fields[]: at commas if csv (a field may be empty,
 * blanks around it are dropped), else at blanks. Returns the count; stores
 * at most max (a count > max means too many). */
static int split_fields(char *s, int csv, char **fields, int max)
{
	int n = 0, more = 0;    /* more: a comma was seen, a field follows */
	char *p = s;
	for (;;) {
		while (is_blank(*p))
			p++;
		if (!*p && !more)
			break;
		char *start = p;
		while (*p && (csv ? *p != ',' : !is_blank(*p)))
			p++;
		char *end = p;
		while (end > start && is_blank(end[-1]))
			end--;
		more = csv && *p == ',';
		if (*p)
			p++;
		*end = '\0';
		if (n < max)
			fields[n] = start;
		n++;
		if (n > max || (csv && !more))
			break;
	}
	return n;
}

/* Stores the header's column names and units. */
static int set_header(bl_record *r, char **w, int n, bl_err *e)
{
	r->ncol = n;
	r->name = calloc((size_t)n, sizeof *r->name);
	r->unit = calloc((size_t)n, sizeof *r->unit);
	r->col = calloc((size_t)n, sizeof *r->col);
	if (!r->name || !r->unit || !r->col)
		return bl_fail(e, "%s: out of memory", r->path);
	for (int c = 0; c < n; c++) {
		size_t wl = strlen(w[c]);
		if (wl >= 2 && w[c][0] == '"' && w[c][wl - 1] == '"') {   /* a quoted CSV name */
			w[c][wl - 1] = '\0';
			w[c]++;
		}
		char *slash = strchr(w[c], '/');
		size_t len = slash ? (size_t)(slash - w[c]) : strlen(w[c]);
		r->name[c] = strndup(w[c], len);
		r->unit[c] = strdup(slash ? slash + 1 : "");
		if (!r->name[c] || !r->unit[c])
			return bl_fail(e, "%s: out of memory", r->path);
		if (len == 0)
			return bl_fail(e, "%s:%ld: column %d of the header has no name (expected NAME or NAME/UNIT)",
				       r->path, r->header_line, c + 1);
		for (int k = 0; k < c; k++)
			if (strcmp(r->name[k], r->name[c]) == 0)
				return bl_fail(e, "%s:%ld: column name '%s' appears twice in the header (columns %d and %d)",
					       r->path, r->header_line, r->name[c], k + 1, c + 1);
	}
	return 0;
}

/* Parses one number field; the error names the column. */
static int parse_value(const bl_record *r, long line, int c, const char *f, double *x, bl_err *e)
{
	if (!*f)
		return bl_fail(e, "%s:%ld: column %d (%s) is empty: expected a number", r->path, line, c + 1, r->name[c]);
	char *end;
	errno = 0;
	*x = strtod(f, &end);
	if (end == f || *end)
		return bl_fail(e, "%s:%ld: column %d (%s): '%s' is not a number%s", r->path, line, c + 1, r->name[c], f,
			       strpbrk(f, ";\t|") ? " (columns are separated by blanks or commas)" : "");
	if (isnan(*x))
		return bl_fail(e, "%s:%ld: column %d (%s) is NaN: expected a finite number", r->path, line, c + 1, r->name[c]);
	if (!isfinite(*x))
		return bl_fail(e, "%s:%ld: column %d (%s) is %s: expected a finite number", r->path, line, c + 1,
			       r->name[c], errno == ERANGE ? "out of range (overflow to Inf)" : "Inf");
	return 0;
}

/* Grows the arrays to hold at least n + 1 samples. */
static int grow(bl_record *r, long *cap, bl_err *e)
{
	if (r->n < *cap)
		return 0;
	long nc = *cap ? 2 * *cap : 1024;
	for (int c = 0; c < r->ncol; c++) {
		double *a = realloc(r->col[c], (size_t)nc * sizeof *a);
		if (!a)
			return bl_fail(e, "%s: out of memory after %ld samples", r->path, r->n);
		r->col[c] = a;
	}
	long *l = realloc(r->line, (size_t)nc * sizeof *l);
	if (!l)
		return bl_fail(e, "%s: out of memory after %ld samples", r->path, r->n);
	r->line = l;
	*cap = nc;
	return 0;
}

/* Estimated bytes of the whole record, from the share of the file read. */
static double estimate_bytes(const bl_record *r, long offset, double fsize)
{
	double per_sample = (double)r->ncol * sizeof(double) + sizeof(long);
	return offset > 0 ? per_sample * r->n * fsize / offset : 0;
}

static int add_sample(bl_record *r, long line, char **f, int nf, int csv, long *cap, bl_err *e)
{
	if (nf != r->ncol)
		return bl_fail(e, "%s:%ld: ragged line: %d column%s, expected %d (the header on line %ld names %d)%s",
			       r->path, line, nf, nf == 1 ? "" : "s", r->ncol, r->header_line, r->ncol,
			       csv && nf > r->ncol ? "; blanks and commas both separate columns, so a decimal comma (0,5) "
					      "splits a number" : "");
	if (grow(r, cap, e))
		return -1;
	for (int c = 0; c < nf; c++)
		if (parse_value(r, line, c, f[c], &r->col[c][r->n], e))
			return -1;
	r->line[r->n] = line;
	return 0;
}

/* Time must increase strictly. */
static int check_time(const bl_record *r, bl_err *e)
{
	const double *t = r->col[r->tcol];
	long i = r->n;
	if (i > 0 && !(t[i] > t[i - 1]))
		return bl_fail(e, "%s:%ld: time %s = %.10g is not after %.10g (line %ld): time must increase",
			       r->path, r->line[i], r->name[r->tcol], t[i], t[i - 1], r->line[i - 1]);
	return 0;
}

static int find_time(bl_record *r, const bl_record_opts *o, bl_err *e)
{
	r->tcol = 0;
	if (!o->time_col)
		return 0;
	bl_err e2;
	int c = bl_record_column(r, o->time_col, &e2);
	if (c < 0) {
		const char *names = strstr(e2.msg, "the header names");
		return bl_fail(e, "%s:%ld: no time column '%s' (time=): %s", r->path, r->header_line, o->time_col,
			       names ? names : e2.msg);
	}
	r->tcol = c;
	return 0;
}

/* A line of names ("t,v2", as pandas and MATLAB write a CSV header): every
 * field a word that is not a number. */
static int names_line(const char *p)
{
	char *s = strdup(p), *f[BL_RECORD_MAXF + 1];
	if (!s)
		return 0;
	int n = split_fields(s, strchr(s, ',') != NULL, f, BL_RECORD_MAXF), words = n >= 1 && n <= BL_RECORD_MAXF;
	for (int c = 0; words && c < n; c++) {
		char *end;
		(void)strtod(f[c], &end);
		words = *f[c] && end == f[c];   /* not even a number's start */
	}
	free(s);
	return words;
}

/* A comment line before the data (the last one is the header), or, with
 * plain = 1, a line of names without '#' (it is the header). */
static int keep_header(bl_record *r, const char *p, int plain, long line, char **hdr, long *hdr_line, bl_err *e)
{
	if (r->col)
		return 0;
	free(*hdr);
	if (!(*hdr = strdup(plain ? p : p + 1)))
		return bl_fail(e, "%s: out of memory", r->path);
	*hdr_line = line;
	return 0;
}

/* The first data line p: the header kept so far names the columns, and
 * commas in p make the file CSV. */
static int start_data(bl_record *r, const bl_record_opts *o, char *hdr, long hdr_line, const char *p,
		      long line, char **f, int maxf, int *csv, bl_err *e)
{
	if (!hdr)
		return bl_fail(e, "%s:%ld: data before any header line: expected a header naming the columns, "
			       "such as '# t/s v2/m' or 't,v2'", r->path, line);
	r->header_line = hdr_line;
	*csv = strchr(p, ',') != NULL;
	int nh = split_fields(hdr, strchr(hdr, ',') != NULL, f, maxf);
	if (nh < 1 || nh > maxf)
		return bl_fail(e, "%s:%ld: the header names %d column%s: expected 1 ... %d", r->path, hdr_line, nh,
			       nh == 1 ? "" : "s", maxf);
	return set_header(r, f, nh, e) || find_time(r, o, e) ? -1 : 0;
}

/* Now and then while reading: the memory the whole file would take. */
static int check_size(const bl_record *r, const bl_record_opts *o, FILE *fp, double fsize, long line, bl_err *e)
{
	if ((r->n & 1023) != 0 && r->n != 64)
		return 0;
	double est = estimate_bytes(r, ftell(fp), fsize);
	if (est > o->max_bytes)
		return bl_fail(e, "%s:%ld: the record would take about %.3g MB of memory (%d columns, about %.3g samples): "
			       "more than the limit of %.3g MB", r->path, line, est / 1e6, r->ncol,
			       est / (r->ncol * 8.0 + 8.0), o->max_bytes / 1e6);
	return 0;
}

/* Reads the lines of fp into r; *line is the last line read, *nread the
 * bytes. */
static int read_lines(bl_record *r, FILE *fp, const bl_record_opts *o, double fsize, long *lastline,
		      long long *nread, bl_err *e)
{
	char *buf = NULL, *hdr = NULL;
	size_t bufsz = 0;
	long line = 0, cap = 0, hdr_line = 0;
	int rc = -1, maxf = BL_RECORD_MAXF, csv = 0, plain = 0;   /* plain: a names line was the header */
	char **f = malloc((size_t)(maxf + 1) * sizeof *f);
	if (!f)
		return bl_fail(e, "%s: out of memory", r->path);
	ssize_t len;
	while ((len = getline(&buf, &bufsz, fp)) >= 0) {
		line++;
		*lastline = line;
		*nread += len;
		if (len > 0 && buf[len - 1] == '\n')
			buf[--len] = '\0';
		if (memchr(buf, '\0', (size_t)len)) {
			bl_fail(e, "%s:%ld: a NUL byte: expected text", r->path, line);
			goto out;
		}
		char *p = buf;
		while (isspace((unsigned char)*p))
			p++;
		if (!*p)
			continue;
		if (line == 1 && strncmp(p, "\xEF\xBB\xBF", 3) == 0)   /* a UTF-8 byte-order mark */
			p += 3;
		if (*p == '#') {   /* after a names line, a comment */
			if (!plain && keep_header(r, p, 0, line, &hdr, &hdr_line, e))
				goto out;
			continue;
		}
		if (!r->col && !plain && (plain = names_line(p))) {
			if (keep_header(r, p, 1, line, &hdr, &hdr_line, e))
				goto out;
			continue;
		}
		if (!r->col && start_data(r, o, hdr, hdr_line, p, line, f, maxf, &csv, e))
			goto out;
		int nf = split_fields(p, csv, f, maxf);
		if (add_sample(r, line, f, nf, csv, &cap, e) || check_time(r, e))
			goto out;
		r->n++;
		if (check_size(r, o, fp, fsize, line, e))
			goto out;
	}
	if (ferror(fp)) {
		bl_fail(e, "%s:%ld: read error: %s", r->path, line + 1, strerror(errno));
		goto out;
	}
	rc = 0;
out:
	free(f);
	free(buf);
	free(hdr);
	return rc;
}

/* After the last line: enough samples? */
static int check_count(const bl_record *r, const bl_record_opts *o, long line, bl_err *e)
{
	if (line == 0)
		return bl_fail(e, "%s:1: the file is empty: expected a '#' header and at least %ld samples", r->path,
			       o->min_samples);
	if (!r->col)
		return bl_fail(e, "%s:%ld: no data lines: expected a '#' header and at least %ld samples", r->path,
			       line, o->min_samples);
	if (r->n < o->min_samples)
		return bl_fail(e, "%s:%ld: %ld samples: too few, at least %ld needed", r->path, line, r->n,
			       o->min_samples);
	return 0;
}

/* A new record named path, or NULL with e set. */
static bl_record *record_new(const char *path, bl_err *e)
{
	bl_record *r = calloc(1, sizeof *r);
	if (!r || !(r->path = strdup(path))) {
		free(r);
		bl_fail(e, "%s: out of memory", path);
		return NULL;
	}
	return r;
}

bl_record *bl_record_read_stream(FILE *fp, const char *path, const bl_record_opts *o, bl_err *e)
{
	bl_record_opts d;
	if (!o) {
		bl_record_opts_default(&d);
		o = &d;
	}
	bl_fstamp st;
	if (bl_fstamp_take(fp, &st)) {
		bl_fail(e, "%s: cannot read: %s", path, strerror(errno));
		return NULL;
	}
	bl_record *r = record_new(path, e);
	if (!r)
		return NULL;
	double fsize = st.regular ? (double)st.st.st_size : 0;
	long line = 0;
	long long nread = 0;
	if (read_lines(r, fp, o, fsize, &line, &nread, e) || bl_fstamp_check(fp, path, &st, nread, line, e) ||
	    check_count(r, o, line, e)) {
		bl_record_free(r);
		return NULL;
	}
	return r;
}

bl_record *bl_record_read(const char *path, const bl_record_opts *o, bl_err *e)
{
	bl_fstamp st;
	FILE *fp = bl_fstamp_open(path, &st);
	if (!fp) {
		bl_fail(e, "%s: cannot read: %s", path, strerror(errno));
		return NULL;
	}
	bl_record *r = bl_record_read_stream(fp, path, o, e);
	if (fclose(fp) != 0 && r) {
		bl_fail(e, "%s: cannot read: %s", path, strerror(errno));
		bl_record_free(r);
		return NULL;
	}
	return r;
}

int bl_record_column(const bl_record *r, const char *name, bl_err *e)
{
	size_t len = strcspn(name, "/");
	for (int c = 0; c < r->ncol; c++)
		if (strlen(r->name[c]) == len && strncmp(r->name[c], name, len) == 0)
			return c;
	char list[400] = "";
	size_t n = 0;
	for (int c = 0; c < r->ncol && n + 80 < sizeof list; c++)
		n += (size_t)snprintf(list + n, sizeof list - n, "%s%s", c ? " " : "", r->name[c]);
	return bl_fail(e, "%s:%ld: no column '%s': the header names %s", r->path, r->header_line, name, list);
}

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

/* Median of the sampling intervals. */
static double median_dt(const bl_record *r)
{
	if (r->n < 2)
		return NAN;
	double *d = malloc((size_t)(r->n - 1) * sizeof *d);
	const double *t = r->col[r->tcol];
	if (!d)
		return (t[r->n - 1] - t[0]) / (r->n - 1);
	for (long i = 1; i < r->n; i++)
		d[i - 1] = t[i] - t[i - 1];
	qsort(d, (size_t)(r->n - 1), sizeof *d, cmp_double);
	double m = d[(r->n - 1) / 2];
	free(d);
	return m;
}

double bl_record_rate(const bl_record *r)
{
	return 1.0 / median_dt(r);
}

int bl_record_check_uniform(const bl_record *r, double rel_tol, const char *why, bl_err *e)
{
	double dt = median_dt(r);
	const double *t = r->col[r->tcol];
	for (long i = 1; i < r->n; i++) {
		double dev = fabs((t[i] - t[i - 1]) - dt) / dt;
		if (dev > rel_tol)
			return bl_fail(e, "%s:%ld: sampling interval %.6g s differs from the median %.6g s by %.3g %%: "
				       "%s needs uniform sampling (tolerance %.3g %%)", r->path, r->line[i],
				       t[i] - t[i - 1], dt, 100 * dev, why, 100 * rel_tol);
	}
	return 0;
}

int bl_record_check_rate(const bl_record *r, double fmax, double margin, const char *what, bl_err *e)
{
	double fs = bl_record_rate(r);
	if (!(fs > margin * fmax))
		return bl_fail(e, "%s:%ld: sampling rate %.6g Hz is too low for %s at %.6g Hz: it must exceed "
			       "%.3g x %.6g = %.6g Hz (Nyquist with margin)", r->path, r->line[0], fs, what, fmax,
			       margin, fmax, margin * fmax);
	return 0;
}

/* splitmix64: a 64-bit state, full period, good enough for test noise. */
static unsigned long long splitmix(unsigned long long *s)
{
	unsigned long long z = (*s += 0x9e3779b97f4a7c15ULL);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	return z ^ (z >> 31);
}

/* Uniform in (0, 1): 53 bits, never 0. */
static double uniform(unsigned long long *s)
{
	return ((double)(splitmix(s) >> 11) + 0.5) / 9007199254740992.0;
}

void bl_record_add_noise(bl_record *r, int c, double sigma, unsigned long long seed)
{
	unsigned long long s = seed;
	for (long i = 0; i < r->n; i += 2) {
		/* Box-Muller: two independent normals from two uniforms */
		double u1 = uniform(&s), u2 = uniform(&s), rad = sigma * sqrt(-2 * log(u1));
		r->col[c][i] += rad * cos(2 * M_PI * u2);
		if (i + 1 < r->n)
			r->col[c][i + 1] += rad * sin(2 * M_PI * u2);
	}
}
