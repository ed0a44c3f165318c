/* fuzz_record.c: fuzz harness for the record reader. The input is the
 * file's contents, read from memory with bl_record_read_stream; a record
 * that reads is then put through the functions that take one. */
#define _GNU_SOURCE
#include "bl_record.h"

#include <stdint.h>
#include <stdio.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* What the measurement commands do with a record once read. */
static void fuzz_use(bl_record *r)
{
	bl_err e;
	(void)bl_record_column(r, "t", &e);
	(void)bl_record_column(r, "v2/m", &e);
	(void)bl_record_rate(r);
	(void)bl_record_check_uniform(r, 0.01, "spectrum", &e);
	(void)bl_record_check_rate(r, 100.0, 2.5, "fmax", &e);
	bl_record_add_noise(r, r->ncol - 1, 0.1, 42);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	/* fmemopen wants at least one byte: an empty input is /dev/null */
	FILE *fp = size ? fmemopen((void *)data, size, "r") : fopen("/dev/null", "r");
	if (!fp)
		return 0;
	bl_record_opts o;
	bl_record_opts_default(&o);
	o.min_samples = 2;
	bl_err e;
	bl_record *r = bl_record_read_stream(fp, "fuzz.dat", &o, &e);
	if (r)
		fuzz_use(r);
	bl_record_free(r);
	fclose(fp);
	return 0;
}
