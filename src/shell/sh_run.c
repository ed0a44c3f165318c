/* sh_run.c: scripts, -c, and commands read from a pipe. */
#include "sh_run.h"
#include "sh_buf.h"
#include "sh_sigint.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

/* Reads the whole of f into b; returns 0, or -1 with errno set. */
static int slurp(FILE *f, sh_buf *b)
{
	char chunk[65536];
	size_t n;
	while ((n = fread(chunk, 1, sizeof chunk, f)) > 0)
		if (sh_buf_append(b, chunk, n) != 0) {
			errno = ENOMEM;
			return -1;
		}
	if (ferror(f)) {
		errno = errno ? errno : EIO;
		return -1;
	}
	return sh_buf_append(b, "", 0) == 0 ? 0 : (errno = ENOMEM, -1);
}

static int finish(lfi_interp *in, lfi_status st)
{
	int rc = sh_report(in, st);
	if ((fflush(stdout) != 0 || ferror(stdout)) && rc == 0) {
		sh_warn("cannot write to standard output: %s", strerror(errno));
		rc = SH_EXIT_ERROR;
	}
	return rc ? SH_EXIT_ERROR : SH_EXIT_OK;
}

/* Evaluates text with Ctrl-C caught, as at the prompt: a long command (a
 * run) stops and keeps what it has, the script ends with a message and
 * the status SH_EXIT_INTERRUPT (128 + SIGINT, as shells report it). */
static int eval_guarded(lfi_interp *in, const char *text, size_t len, const char *name, int line)
{
	int guard = sh_sigint_eval_begin(in) == 0;
	lfi_status st = lfi_eval(in, text, len, name, line);
	int hit = guard && sh_sigint_pending();
	if (guard)
		sh_sigint_eval_end(in);
	int rc = finish(in, st);
	if (hit) {
		sh_warn("interrupted (Ctrl-C)");
		return SH_EXIT_INTERRUPT;
	}
	return rc;
}

int sh_run_file(lfi_interp *in, const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f) {
		sh_warn("cannot read '%s': %s", path, strerror(errno));
		return SH_EXIT_ERROR;
	}
	sh_buf text = { 0 };
	int rc = slurp(f, &text);
	int err = errno;
	if (fclose(f) != 0 && rc == 0) {
		rc = -1;
		err = errno;
	}
	if (rc != 0) {
		sh_buf_free(&text);
		sh_warn("cannot read '%s': %s", path, strerror(err));
		return SH_EXIT_ERROR;
	}
	rc = eval_guarded(in, text.data, text.len, path, 1);
	sh_buf_free(&text);
	return rc;
}

int sh_run_string(lfi_interp *in, const char *text, const char *name)
{
	return eval_guarded(in, text, strlen(text), name, 1);
}

int sh_run_stream(lfi_interp *in, FILE *f, const char *name)
{
	sh_buf cmd = { 0 };
	char *line = NULL;
	size_t cap = 0;
	ssize_t n;
	int lineno = 0, first = 1, rc = SH_EXIT_OK;
	while (rc == SH_EXIT_OK && (n = getline(&line, &cap, f)) >= 0) {
		lineno++;
		if (cmd.len == 0)
			first = lineno;
		if (sh_buf_append(&cmd, line, (size_t)n) != 0) {
			sh_warn("out of memory");
			rc = SH_EXIT_ERROR;
			break;
		}
		if (!lfi_complete(cmd.data, cmd.len))
			continue;
		rc = eval_guarded(in, cmd.data, cmd.len, name, first);
		sh_buf_clear(&cmd);
		if (lfi_returned(in))
			break;   /* a top-level return ends the input, as in a script */
	}
	if (rc == SH_EXIT_OK && ferror(f)) {
		sh_warn("cannot read %s: %s", name, strerror(errno));
		rc = SH_EXIT_ERROR;
	}
	/* an incomplete command at the end: let the interpreter say why */
	if (rc == SH_EXIT_OK && cmd.len > 0)
		rc = finish(in, lfi_eval(in, cmd.data, cmd.len, name, first));
	free(line);
	sh_buf_free(&cmd);
	return rc;
}
