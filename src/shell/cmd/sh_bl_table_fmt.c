/* sh_bl_table_fmt.c: a run's samples as a table in another format than
 * bladesh's own text ('#' header, blanks), for other programs:
 *
 *   csv  comma-separated, a first line of names without '#' ("t/s,v2/m"),
 *        as pandas' read_csv and MATLAB's readtable expect (record reads it
 *        back);
 *   tsv  the same with tabs;
 *   npy  NumPy's binary array format 1.0: a header (magic "\x93NUMPY",
 *        version 1.0, a little-endian uint16 length, then a Python dict
 *        literal padded with blanks to a multiple of 64 bytes in all,
 *        ending in a newline) and rows x columns little-endian float64 in
 *        row-major (C) order; the names, which it cannot hold, go to
 *        standard error.
 *
 * The format comes from format=, else from the out= file's extension; the
 * text format (sh_run_write) is the same writer with a '#' header and
 * blanks. */
#include "sh_bl.h"

#include <stdint.h>
#include <stdlib.h>
#include <strings.h>
#include <string.h>

/* NumPy's header: magic, version, length, dict and padding a multiple of this */
#define SH_NPY_ALIGN 64

static const char *const fmt_ext[] = { NULL, ".csv", ".tsv", ".npy" };

lfi_status sh_table_format(lfi_interp *in, lfi_keys *k, const char *out, sh_table_fmt *fmt)
{
	int f = SH_FMT_TEXT;
	size_t lo = strlen(out);
	for (int i = 1; i < SH_FMT_N; i++) {
		size_t le = strlen(fmt_ext[i]);
		if (lo > le && strcasecmp(out + lo - le, fmt_ext[i]) == 0)
			f = i;
	}
	if (lfi_keys_enum(in, k, "format", f, &f))
		return LFI_ERROR;
	if (f == SH_FMT_NPY && strcmp(out, "-") == 0) {
		lfi_keys_error(in, k, "format", "format=npy is binary: give a file with out=FILE.npy");
		return LFI_ERROR;
	}
	*fmt = (sh_table_fmt)f;
	return LFI_OK;
}

/* Column c of the table: cols[c], or c itself when cols is NULL. */
static int col_of(const int *cols, int c)
{
	return cols ? cols[c] : c;
}

static int in_window(const sh_run *r, long i, double from, double to)
{
	double t = r->data[i * (r->nsig + 1)];
	return t >= from && t <= to;
}

static int write_npy(FILE *fp, const sh_run *r, const int *cols, int ncols, double from, double to)
{
	long rows = 0;
	for (long i = 0; i < r->nrows; i++)
		rows += in_window(r, i, from, to);
	char dict[200];
	int n = snprintf(dict, sizeof dict, "{'descr': '<f8', 'fortran_order': False, 'shape': (%ld, %d), }", rows,
			 ncols + 1);
	int pad = SH_NPY_ALIGN - (10 + n + 1) % SH_NPY_ALIGN;
	uint16_t hl = (uint16_t)(n + (pad % SH_NPY_ALIGN) + 1);
	unsigned char head[10] = { 0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, (unsigned char)(hl & 0xff),
				   (unsigned char)(hl >> 8) };
	fwrite(head, 1, sizeof head, fp);
	fprintf(fp, "%s%*s\n", dict, pad % SH_NPY_ALIGN, "");
	int w = r->nsig + 1;
	double *row = malloc(((size_t)ncols + 1) * sizeof *row);
	if (!row)
		return -1;
	for (long i = 0; i < r->nrows; i++) {
		if (!in_window(r, i, from, to))
			continue;
		row[0] = r->data[i * w];
		for (int c = 0; c < ncols; c++)
			row[1 + c] = r->data[i * w + 1 + col_of(cols, c)];
		if (fwrite(row, sizeof *row, (size_t)ncols + 1, fp) != (size_t)ncols + 1)
			break;
	}
	free(row);
	fprintf(stderr, "table: npy columns: %s/%s", sh_run_xname(r), sh_run_xunit(r));
	for (int c = 0; c < ncols; c++) {
		const sh_signal *s = &r->sig[col_of(cols, c)];
		fprintf(stderr, strchr(s->unit, '/') ? " %s/(%s)" : " %s/%s", s->name, s->unit);
	}
	fprintf(stderr, "\n");
	return ferror(fp) ? -1 : 0;
}

int sh_run_write_as(sh_afile *f, const sh_run *r, const int *cols, int ncols, double from, double to,
		    sh_table_fmt fmt)
{
	FILE *fp = sh_afile_stream(f);
	if (!cols)
		ncols = r->nsig;
	if (fmt == SH_FMT_NPY)
		return write_npy(fp, r, cols, ncols, from, to);
	/* text: bladesh's own, a '#' header and blanks; csv, tsv: a plain first line */
	char sep = fmt == SH_FMT_CSV ? ',' : fmt == SH_FMT_TSV ? '\t' : ' ';
	fprintf(fp, "%s%s/%s", fmt == SH_FMT_TEXT ? "# " : "", sh_run_xname(r), sh_run_xunit(r));
	for (int c = 0; c < ncols; c++) {
		const sh_signal *s = &r->sig[col_of(cols, c)];
		fprintf(fp, strchr(s->unit, '/') ? "%c%s/(%s)" : "%c%s/%s", sep, s->name, s->unit);
	}
	fputc('\n', fp);
	int w = r->nsig + 1;
	for (long i = 0; i < r->nrows; i++) {
		if (!in_window(r, i, from, to))
			continue;
		fprintf(fp, "%.10g", r->data[i * w]);
		for (int c = 0; c < ncols; c++)
			fprintf(fp, "%c%.10g", sep, r->data[i * w + 1 + col_of(cols, c)]);
		if (fputc('\n', fp) == EOF)
			return -1;
	}
	return ferror(fp) ? -1 : 0;
}
