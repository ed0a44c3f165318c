/* sh_bl_file.c: atomic output files. Everything is written to a temporary
 * file beside the target and renamed over it only when complete, so an
 * interrupted or failed write never leaves a truncated file under the final
 * name. "-" means standard output (written directly). */
#include "sh_bl.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

struct sh_afile {
	FILE *fp;
	char *path, *tmp;   /* NULL for stdout */
};

sh_afile *sh_afile_open(const char *path, char *err, size_t errlen)
{
	sh_afile *f = calloc(1, sizeof *f);
	if (!f) {
		snprintf(err, errlen, "out of memory");
		return NULL;
	}
	if (strcmp(path, "-") == 0) {
		f->fp = stdout;
		return f;
	}
	/* a directory would only fail at the rename, after the work */
	struct stat sb;
	if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode)) {
		snprintf(err, errlen, "cannot write '%s': %s", path, strerror(EISDIR));
		free(f);
		return NULL;
	}
	size_t n = strlen(path) + 32;
	f->path = strdup(path);
	f->tmp = malloc(n);
	if (!f->path || !f->tmp) {
		snprintf(err, errlen, "out of memory");
		goto fail;
	}
	snprintf(f->tmp, n, "%s.tmp.XXXXXX", path);
	int fd = mkstemp(f->tmp);
	if (fd < 0) {
		snprintf(err, errlen, "cannot write '%s': %s", path, strerror(errno));
		goto fail;
	}
	/* mkstemp makes the file 0600; a finished output gets 0666 less the umask */
	mode_t um = umask(0);
	umask(um);
	if (fchmod(fd, 0666 & ~um) != 0 || !(f->fp = fdopen(fd, "w"))) {
		snprintf(err, errlen, "cannot write '%s': %s", path, strerror(errno));
		close(fd);
		unlink(f->tmp);
		goto fail;
	}
	return f;
fail:
	free(f->path);
	free(f->tmp);
	free(f);
	return NULL;
}

FILE *sh_afile_stream(sh_afile *f)
{
	return f->fp;
}

static void afile_free(sh_afile *f)
{
	free(f->path);
	free(f->tmp);
	free(f);
}

int sh_afile_commit(sh_afile *f, char *err, size_t errlen)
{
	int rc = 0;
	if (!f->tmp) {
		if (fflush(f->fp) != 0 || ferror(f->fp)) {
			snprintf(err, errlen, "cannot write to standard output: %s", strerror(errno));
			rc = -1;
		}
		afile_free(f);
		return rc;
	}
	int bad = fflush(f->fp) != 0 || ferror(f->fp) || fsync(fileno(f->fp)) != 0;
	int e = errno;
	if (fclose(f->fp) != 0 && !bad)
		bad = 1, e = errno;
	if (!bad && rename(f->tmp, f->path) != 0)
		bad = 1, e = errno;
	if (bad) {
		snprintf(err, errlen, "cannot write '%s': %s", f->path, strerror(e));
		unlink(f->tmp);
		rc = -1;
	}
	afile_free(f);
	return rc;
}

void sh_afile_abort(sh_afile *f)
{
	if (!f)
		return;
	if (f->tmp) {
		fclose(f->fp);
		unlink(f->tmp);
	}
	afile_free(f);
}

lfi_status sh_afile_done(lfi_interp *in, sh_afile *f, int bad, const char *path)
{
	char err[600];
	if (bad) {
		sh_afile_abort(f);
		lfi_error(in, "cannot write '%s'", path);
		return LFI_ERROR;
	}
	if (sh_afile_commit(f, err, sizeof err)) {
		lfi_error(in, "%s", err);
		return LFI_ERROR;
	}
	return LFI_OK;
}

int sh_run_write(sh_afile *f, const sh_run *r, const int *cols, int ncols, double from, double to)
{
	return sh_run_write_as(f, r, cols, ncols, from, to, SH_FMT_TEXT);
}
