/* test_bl_record.c: reading measured records. A generator writes each case
 * into a temporary directory (no data files in the repository); every bad
 * record must fail with "FILE:LINE: what is wrong". */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "tlib.h"
#include "bl_record.h"

static char dir[256];

/* Writes text into dir/name; returns the path (static buffer). */
static const char *put(const char *name, const char *text)
{
	static char path[512];
	snprintf(path, sizeof path, "%s/%s", dir, name);
	FILE *f = fopen(path, "w");
	if (!f || fputs(text, f) < 0 || fclose(f) != 0)
		tlib_check(0, name, "cannot write %s", path);
	return path;
}

/* A record of n samples at fs Hz: header, then "t x y" with separator sep. */
static const char *gen(const char *name, long n, double fs, const char *sep)
{
	size_t cap = (size_t)n * 64 + 256, len = 0;
	char *s = malloc(cap);
	len += (size_t)snprintf(s + len, cap - len, "# made by test_bl_record\n# t/s%sv2/m%sslipB1/m/s\n", sep, sep);
	for (long i = 0; i < n; i++) {
		double t = i / fs;
		len += (size_t)snprintf(s + len, cap - len, "%.9g%s%.9g%s%.9g\n", t, sep, sin(2 * M_PI * 100 * t), sep,
					cos(2 * M_PI * 100 * t));
	}
	const char *p = put(name, s);
	free(s);
	return p;
}

/* Expects a failure whose message contains "FILE:" + want. */
static void bad(const char *name, const char *text, const char *want, const bl_record_opts *o)
{
	const char *p = put(name, text);
	bl_err e = { "" };
	bl_record *r = bl_record_read(p, o, &e);
	char full[600];
	snprintf(full, sizeof full, "%s:%s", p, want);
	tlib_check(!r && strstr(e.msg, full) != NULL, name, "message \"%s\", want it to contain \"%s\"", e.msg, full);
	bl_record_free(r);
}

static void test_good(void)
{
	bl_err e = { "" };
	bl_record *r = bl_record_read(gen("good.dat", 1000, 10000, " "), NULL, &e);
	if (!tlib_check(r != NULL, "good-read", "%s", e.msg))
		return;
	CHECK(r->ncol == 3 && r->n == 1000, "good-size");
	CHECK_STR(r->name[1], "v2", "good-name");
	CHECK_STR(r->unit[2], "m/s", "good-unit-with-slash");
	CHECK(r->header_line == 2, "good-header-line");
	tlib_close(bl_record_rate(r), 10000, 1e-9, 0, "good-rate");
	CHECK(bl_record_column(r, "slipB1", &e) == 2, "good-column");
	CHECK(bl_record_column(r, "v2/m", &e) == 1, "good-column-with-unit");
	CHECK(bl_record_column(r, "v3", &e) == -1 && strstr(e.msg, "no column 'v3': the header names t v2 slipB1"),
	      "unknown-column");
	CHECK(bl_record_check_uniform(r, 1e-6, "spectrum", &e) == 0, "good-uniform");
	CHECK(bl_record_check_rate(r, 131.65, 2.5, "mode 1", &e) == 0, "good-rate-ok");
	CHECK(bl_record_check_rate(r, 5000, 2.5, "mode 9", &e) == -1 &&
	      strstr(e.msg, "sampling rate 10000 Hz is too low for mode 9 at 5000 Hz: it must exceed 2.5 x 5000 = 12500 Hz"),
	      "rate-too-low");
	bl_record_free(r);
	r = bl_record_read(gen("good.csv", 100, 1000, ","), NULL, &e);
	CHECK(r && r->ncol == 3 && r->n == 100 && fabs(r->col[2][0] - 1) < 1e-9 && fabs(r->col[0][99] - 0.099) < 1e-12, "good-csv");
	bl_record_free(r);
	r = bl_record_read(gen("good2.csv", 100, 1000, ", "), NULL, &e);
	CHECK(r && r->ncol == 3 && r->n == 100, "good-csv-blank");
	bl_record_free(r);
	bl_record_opts o;
	bl_record_opts_default(&o);
	o.time_col = "slipB1";
	r = bl_record_read(put("tcol.dat", "# x time\n5 0\n4 1\n3 2\n2 3\n1 4\n0 5\n9 6\n8 7\n\n# end\n"), &o, &e);
	CHECK(!r, "time-column-missing");
	o.time_col = "time";
	r = bl_record_read(put("tcol.dat", "# x time\n5 0\n4 1\n3 2\n2 3\n1 4\n0 5\n9 6\n8 7\n\n# end\r\n"), &o, &e);
	CHECK(r && r->tcol == 1 && r->n == 8, "time-column-named");
	bl_record_free(r);
}

static void test_bad(void)
{
	const char *h = "# t x\n";
	char buf[2048];
	bad("ragged.dat", "# t x\n0 1\n1 2\n2 3 4\n", "4: ragged line: 3 columns, expected 2", NULL);
	bad("text.dat", "# t v2\n0 1\n1 abc\n", "3: column 2 (v2): 'abc' is not a number", NULL);
	bad("nan.dat", "# t v2\n0 1\n1 nan\n", "3: column 2 (v2) is NaN", NULL);
	bad("inf.dat", "# t v2\n0 1\n1 -inf\n", "3: column 2 (v2) is Inf", NULL);
	bad("huge.dat", "# t v2\n0 1\n1 1e999\n", "3: column 2 (v2) is out of range", NULL);
	bad("empty.csv", "# t,v2,v1\n0,1,2\n1,,2\n", "3: column 2 (v2) is empty", NULL);
	bad("backwards.dat", "# t x\n0 1\n1 1\n0.5 1\n", "4: time t = 0.5 is not after 1 (line 3)", NULL);
	bad("repeat.dat", "# t x\n0 1\n1 1\n1 1\n", "4: time t = 1 is not after 1", NULL);
	bad("noheader.dat", "0 1\n1 2\n", "1: data before any header line", NULL);
	bad("twonames.csv", "t,v2\nx,y\n0,1\n", "2: column 1 (t): 'x' is not a number", NULL);
	bad("nodata.dat", "# t x\n\n", "2: no data lines", NULL);
	snprintf(buf, sizeof buf, "%s0 1\n1 1\n2 1\n", h);
	bad("few.dat", buf, "4: 3 samples: too few, at least 8 needed", NULL);
	bad("trailing.csv", "# t,v2\n0,1\n1, \n", "3: column 2 (v2) is empty", NULL);
	bad("decimal-comma.dat", "# t v2\n0 1\n1 0,5\n", "3: column 2 (v2): '0,5' is not a number", NULL);
	bad("dup.dat", "# t x x\n0 1 2\n", "1: column name 'x' appears twice", NULL);
	bl_record_opts o;
	bl_record_opts_default(&o);
	o.max_bytes = 1000;
	bl_err e;
	bl_record *r = bl_record_read(gen("big.dat", 5000, 1000, " "), &o, &e);
	tlib_check(!r && strstr(e.msg, "the record would take about 0.1") && strstr(e.msg, "more than the limit of 0.001 MB"),
		   "too-big", "%s", e.msg);
	bl_record_free(r);
	r = bl_record_read(put("nonuni.dat", "# t x\n0 0\n1 0\n2 0\n3 0\n4.5 0\n5.5 0\n6.5 0\n7.5 0\n"), NULL, &e);
	CHECK(r != NULL, "nonuniform-read");
	CHECK(r && bl_record_check_uniform(r, 0.01, "spectrum", &e) == -1 &&
	      strstr(e.msg, "nonuni.dat:6: sampling interval 1.5 s differs from the median 1 s by 50 %: spectrum needs uniform sampling"),
	      "nonuniform-error");
	bl_record_free(r);
	r = bl_record_read("/nonexistent/x.dat", NULL, &e);
	CHECK(!r && strstr(e.msg, "/nonexistent/x.dat: cannot read"), "missing-file");
}

/* A CSV header without '#' (pandas, MATLAB), with a byte-order mark and
 * quoted names, and a '#' comment after it: the names, the samples. */
static void test_plain_header(void)
{
	const char *files[2] = { "t,v2/m\n0,1\n0.5,2\n1,3\n1.5,4\n2,5\n2.5,6\n3,7\n3.5,8\n",
				 "\xEF\xBB\xBF\"t\",\"v2/m\"\n# a comment\n0,1\n0.5,2\n1,3\n1.5,4\n2,5\n2.5,6\n3,7\n3.5,8\n" };
	for (int k = 0; k < 2; k++) {
		bl_err e = { "" };
		bl_record *r = bl_record_read(put(k ? "bom.csv" : "plain.csv", files[k]), NULL, &e);
		tlib_check(r && r->ncol == 2 && strcmp(r->name[0], "t") == 0 && strcmp(r->name[1], "v2") == 0 &&
			   strcmp(r->unit[1], "m") == 0 && r->n == 8 && r->col[1][7] == 8 && r->col[0][7] == 3.5 &&
			   r->header_line == 1, k ? "plain-header-bom-quoted" : "plain-header", "%s", r ? "" : e.msg);
		bl_record_free(r);
	}
}

static void test_noise(void)
{
	bl_err e;
	bl_record *r = bl_record_read(gen("noise.dat", 20000, 10000, " "), NULL, &e);
	bl_record *q = bl_record_read(gen("noise.dat", 20000, 10000, " "), NULL, &e);
	if (!r || !q)
		return;
	bl_record_add_noise(r, 1, 0.01, 7);
	bl_record_add_noise(q, 1, 0.01, 7);
	double m = 0, v = 0, same = 1;
	for (long i = 0; i < r->n; i++) {
		double d = r->col[1][i] - sin(2 * M_PI * 100 * r->col[0][i]);
		m += d / r->n, v += d * d / r->n;
		same = same && r->col[1][i] == q->col[1][i];
	}
	tlib_close(sqrt(v), 0.01, 0.03, 0, "noise-sigma");
	CHECK(fabs(m) < 4 * 0.01 / sqrt(20000.0), "noise-mean");
	CHECK(same, "noise-repeatable");
	bl_record_free(r);
	bl_record_free(q);
}

int main(void)
{
	snprintf(dir, sizeof dir, "%s/test_bl_record.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
	if (!mkdtemp(dir)) {
		printf("FAIL tmpdir: cannot create %s\n", dir);
		return 1;
	}
	test_good();
	test_bad();
	test_plain_header();
	test_noise();
	char cmd[400];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		fprintf(stderr, "could not remove %s\n", dir);
	return tlib_done();
}
