/* fuzz_table.c: fuzz harness for the force-table reader. The input is the
 * file's contents, read from memory with bl_table_read_stream. */
#define _GNU_SOURCE
#include "bl_table.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	/* fmemopen wants at least one byte: an empty input is /dev/null */
	FILE *fp = size ? fmemopen((void *)data, size, "r") : fopen("/dev/null", "r");
	if (!fp)
		return 0;
	double *t, *f;
	int n;
	bl_err e;
	if (bl_table_read_stream(fp, "fuzz.dat", &t, &f, &n, &e) == 0) {
		free(t);
		free(f);
	}
	fclose(fp);
	return 0;
}
