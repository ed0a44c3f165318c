/* bl_record.h: measured records read from plain-text files.
 *
 * A record file holds one sample per line: numbers separated by blanks, or
 * by commas (CSV) if the first data line has a comma (then a decimal comma
 * elsewhere is an error, not a column). Lines starting with '#' before the first data line are
 * comments, except the last of them, which is the header: its words (split
 * at blanks and commas) name the columns, each optionally with a unit as
 * name/unit ("# t/s v2/m"). Blank lines and '#' lines after the data starts
 * are skipped. Instead of a '#' header, the first line that is not a comment
 * may name the columns without '#' ("t,v2", as pandas and MATLAB write CSV;
 * every field a word, not a number; quotes around a name are dropped); a
 * UTF-8 byte-order mark at the start is skipped. Time is the first column or the one named by the caller and
 * must increase strictly. Every error reads "FILE:LINE: what is wrong",
 * followed by what was expected.
 */
#ifndef BL_RECORD_H
#define BL_RECORD_H

#include "bl_system.h"

#include <stdio.h>

typedef struct bl_record {
	char *path;
	int ncol;
	char **name;        /* ncol column names, unit stripped */
	char **unit;        /* ncol units ("" if none) */
	int tcol;           /* the time column */
	long n;             /* samples */
	double **col;       /* ncol arrays of n values */
	long *line;         /* source line of each sample */
	long header_line;
} bl_record;

typedef struct bl_record_opts {
	const char *time_col;   /* NULL: the first column */
	long min_samples;       /* default 8 */
	double max_bytes;       /* memory limit of the data (default 1 GiB) */
} bl_record_opts;

void bl_record_opts_default(bl_record_opts *o);
/* Reads path. NULL with e set ("FILE:LINE: ..."). */
bl_record *bl_record_read(const char *path, const bl_record_opts *o, bl_err *e);
/* The same from an open stream (a file or fmemopen); path names it in
 * messages. The caller closes fp. */
bl_record *bl_record_read_stream(FILE *fp, const char *path, const bl_record_opts *o, bl_err *e);
void bl_record_free(bl_record *r);
/* Column index of name (matched without unit), or -1 with e naming the
 * columns there are. */
int bl_record_column(const bl_record *r, const char *name, bl_err *e);
/* Sampling rate 1 / (median interval), Hz. */
double bl_record_rate(const bl_record *r);
/* Error unless every interval lies within rel_tol of the median interval;
 * why names the method that needs it ("spectrum"). */
int bl_record_check_uniform(const bl_record *r, double rel_tol, const char *why, bl_err *e);
/* Error unless the sampling rate exceeds margin * fmax (Nyquist: margin >=
 * 2; 2.5 leaves room for the anti-aliasing filter); what names fmax. */
int bl_record_check_rate(const bl_record *r, double fmax, double margin, const char *what, bl_err *e);

/* Adds Gaussian noise of standard deviation sigma to column c (synthetic
 * records for identification tests): splitmix64 from seed, Box-Muller. The
 * same seed gives the same noise on every machine. */
void bl_record_add_noise(bl_record *r, int c, double sigma, unsigned long long seed);

#endif
