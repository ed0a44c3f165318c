/* readerr_hook.c: reads a force table or a record while changing the file
 * underneath, deterministically, through bl_fstamp_test_hook (called after
 * the last line, before the final check). For tests/sh/readerr.sh.
 *   readerr-hook table|record FILE append|truncate|replace|touch|none
 * Prints the reader's error and exits 1, or prints "ok" and exits 0. */
#define _GNU_SOURCE
#include "bl_fstamp.h"
#include "bl_record.h"
#include "bl_table.h"

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

static const char *hook_mode;

/* Copies path to path.new with one line more and renames it over path. */
static int hook_replace(const char *path)
{
	char tmp[4096], buf[4096];
	snprintf(tmp, sizeof tmp, "%s.new", path);
	FILE *in = fopen(path, "r"), *out = fopen(tmp, "w");
	int rc = in && out ? 0 : -1;
	size_t n;
	while (rc == 0 && (n = fread(buf, 1, sizeof buf, in)) > 0)
		rc = fwrite(buf, 1, n, out) == n ? 0 : -1;
	if (in)
		fclose(in);
	if (out && fclose(out) != 0)
		rc = -1;
	return rc == 0 ? rename(tmp, path) : -1;
}

/* The change, made while the reader still has the file open. */
static void hook_change(const char *path)
{
	struct stat st;
	int rc = stat(path, &st);
	if (rc == 0 && strcmp(hook_mode, "append") == 0) {
		FILE *fp = fopen(path, "a");
		rc = !fp || fputs("9 9\n", fp) < 0 ? -1 : 0;
		if (fp && fclose(fp) != 0)
			rc = -1;
	} else if (rc == 0 && strcmp(hook_mode, "truncate") == 0) {
		rc = truncate(path, st.st_size / 2);
	} else if (rc == 0 && strcmp(hook_mode, "replace") == 0) {
		rc = hook_replace(path);
	} else if (rc == 0 && strcmp(hook_mode, "touch") == 0) {
		struct timespec ts[2] = { { 0, UTIME_OMIT }, { st.st_mtim.tv_sec + 10, 0 } };
		rc = utimensat(AT_FDCWD, path, ts, 0);
	}
	if (rc != 0) {
		perror(path);
		exit(2);
	}
}

int main(int argc, char **argv)
{
	if (argc != 4) {
		fputs("usage: readerr-hook table|record FILE append|truncate|replace|touch|none\n", stderr);
		return 2;
	}
	hook_mode = argv[3];
	bl_fstamp_test_hook = hook_change;
	bl_err e = { "" };
	int rc;
	if (strcmp(argv[1], "table") == 0) {
		double *t, *f;
		int n;
		rc = bl_table_read(argv[2], &t, &f, &n, &e);
		if (rc == 0) {
			free(t);
			free(f);
		}
	} else {
		bl_record *r = bl_record_read(argv[2], NULL, &e);
		rc = r ? 0 : -1;
		bl_record_free(r);
	}
	puts(rc == 0 ? "ok" : e.msg);
	return rc == 0 ? 0 : 1;
}
