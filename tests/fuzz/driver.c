/* driver.c: a main for the fuzz harnesses without libFuzzer.
 *
 * Built with a plain compiler: runs LLVMFuzzerTestOneInput once for every
 * file named on the command line, and for every file in every directory
 * named (in name order); with no arguments, once on standard input. Used to
 * replay the corpus and the regression inputs (make fuzz-replay).
 *
 * Built by afl-clang-fast (which defines __AFL_FUZZ_TESTCASE_LEN): AFL++'s
 * persistent mode with shared-memory test cases; afl-fuzz ... -- prog
 * fuzzes from the shared buffer, afl-fuzz ... -- prog @@ reads the file.
 */
#define _GNU_SOURCE
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv) __attribute__((weak));

/* Reads all of f into *buf (malloc'ed); -1 on error. */
static int drv_slurp(FILE *f, uint8_t **buf, size_t *len)
{
	size_t cap = 0, n = 0, got;
	uint8_t *b = NULL;
	do {
		if (n == cap) {
			uint8_t *nb = realloc(b, cap = cap ? 2 * cap : 65536);
			if (!nb) {
				free(b);
				return -1;
			}
			b = nb;
		}
		got = fread(b + n, 1, cap - n, f);
		n += got;
	} while (got > 0);
	if (ferror(f)) {
		free(b);
		return -1;
	}
	*buf = b, *len = n;
	return 0;
}

/* Runs the harness on one file (or stdin for NULL); -1 if unreadable. */
static int drv_run_file(const char *path)
{
	FILE *f = path ? fopen(path, "rb") : stdin;
	uint8_t *buf;
	size_t len;
	if (!f || drv_slurp(f, &buf, &len) != 0) {
		perror(path ? path : "<stdin>");
		if (f && path)
			fclose(f);
		return -1;
	}
	if (path && fclose(f) != 0) {
		perror(path);
		free(buf);
		return -1;
	}
	LLVMFuzzerTestOneInput(buf, len);
	free(buf);
	return 0;
}

/* Runs the harness on every regular file of dir; returns the count, or -1. */
static long drv_run_dir(const char *dir)
{
	struct dirent **ents;
	int n = scandir(dir, &ents, NULL, alphasort), bad = 0;
	if (n < 0) {
		perror(dir);
		return -1;
	}
	long count = 0;
	for (int i = 0; i < n; i++) {
		char path[4096];
		struct stat st;
		snprintf(path, sizeof path, "%s/%s", dir, ents[i]->d_name);
		if (ents[i]->d_name[0] != '.' && stat(path, &st) == 0 && S_ISREG(st.st_mode)) {
			bad |= drv_run_file(path) != 0;
			count++;
		}
		free(ents[i]);
	}
	free(ents);
	return bad ? -1 : count;
}

/* Makes the arguments absolute: a harness may change directory (fuzz_lang
 * works in a scratch directory). An argument that does not resolve is left
 * as it is, to fail when read. */
static void drv_absolute(int argc, char **argv)
{
	for (int i = 1; i < argc; i++) {
		char *abs = realpath(argv[i], NULL);
		if (abs)
			argv[i] = abs;  /* kept until exit */
	}
}

#ifdef __AFL_FUZZ_TESTCASE_LEN
__AFL_FUZZ_INIT();

int main(int argc, char **argv)
{
	drv_absolute(argc, argv);
	if (LLVMFuzzerInitialize)
		LLVMFuzzerInitialize(&argc, &argv);
	if (argc > 1)
		return drv_run_file(argv[1]) != 0;
	__AFL_INIT();
	unsigned char *buf = __AFL_FUZZ_TESTCASE_BUF;
	while (__AFL_LOOP(10000))
		LLVMFuzzerTestOneInput(buf, (size_t)__AFL_FUZZ_TESTCASE_LEN);
	return 0;
}
#else
int main(int argc, char **argv)
{
	drv_absolute(argc, argv);
	if (LLVMFuzzerInitialize)
		LLVMFuzzerInitialize(&argc, &argv);
	if (argc < 2)
		return drv_run_file(NULL) != 0;
	long total = 0;
	int bad = 0;
	for (int i = 1; i < argc; i++) {
		struct stat st;
		long n = stat(argv[i], &st) == 0 && S_ISDIR(st.st_mode) ? drv_run_dir(argv[i])
									  : (drv_run_file(argv[i]) == 0 ? 1 : -1);
		if (n < 0)
			bad = 1;
		else
			total += n;
	}
	fprintf(stderr, "%s: %ld inputs replayed%s\n", argv[0], total, bad ? ", some unreadable" : "");
	return bad;
}
#endif
