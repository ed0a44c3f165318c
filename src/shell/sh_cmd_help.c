/* sh_cmd_help.c: the `help` command. */
#include "sh_commands.h"
#include "sh_help.h"
#include "sh_mdoc.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

/* The choices of format=, by index. */
enum { FORMAT_TEXT, FORMAT_MDOC };

const lfi_keyspec sh_keys_help[] = {
	{ "format", LFI_KEY_ENUM, 0, "text|mdoc", "text or mdoc source" },
	{ NULL, 0, 0, NULL, NULL }
};

/* Index in argv of the first positional word (the one without '='). */
static int positional_index(int argc, char **argv)
{
	for (int i = 1; i < argc; i++)
		if (!strchr(argv[i], '='))
			return i;
	return -1;
}

static lfi_status unknown_command(lfi_interp *in, int argc, char **argv, const char *name)
{
	sh_buf msg = { 0 };
	int rc = sh_suggest(in, name, &msg);
	lfi_error_at_arg(in, positional_index(argc, argv), "no command named '%s'%s",
			 name, rc == 0 && msg.data ? msg.data : "");
	sh_buf_free(&msg);
	return LFI_ERROR;
}

static lfi_status emit(lfi_interp *in, sh_buf *b, int rc)
{
	if (rc == 0 && sh_write_stdout(b) != 0) {
		lfi_error(in, "cannot write to standard output: %s", strerror(errno));
		rc = 1;
	} else if (rc != 0) {
		lfi_error(in, "out of memory");
	}
	sh_buf_free(b);
	if (rc != 0)
		return LFI_ERROR;
	lfi_set_result(in, "");
	return LFI_OK;
}

lfi_status sh_cmd_apropos(lfi_interp *in, int argc, char **argv, void *client)
{
	(void)client;
	if (argc != 2 || !*argv[1]) {
		lfi_error(in, "wrong # args: should be \"apropos WORD\"");
		return LFI_ERROR;
	}
	sh_buf b = { 0 };
	int n = sh_help_apropos(in, argv[1], &b);
	if (n == 0) {
		sh_buf_free(&b);
		fprintf(stderr, "apropos: no command mentions '%s'\n", argv[1]);
		lfi_set_result(in, "");
		return LFI_OK;
	}
	return emit(in, &b, n < 0);
}

lfi_status sh_cmd_help(lfi_interp *in, int argc, char **argv, void *client)
{
	(void)client;
	lfi_keys *k = lfi_keys_parse(in, argc, argv, 1, sh_keys_help, 0, 1);
	if (!k)
		return LFI_ERROR;
	int format = FORMAT_TEXT;
	if (lfi_keys_enum(in, k, "format", FORMAT_TEXT, &format) != LFI_OK) {
		lfi_keys_free(k);
		return LFI_ERROR;
	}
	sh_buf b = { 0 };
	int rc;
	if (lfi_keys_npos(k) == 0) {
		rc = format == FORMAT_MDOC ? sh_mdoc_all(in, &b) : sh_help_list(in, &b);
	} else {
		const char *name = lfi_keys_pos(k, 0);
		const lfi_cmddef *def = lfi_lookup(in, name);
		if (!def && format == FORMAT_TEXT && (sh_topic_find(name) || strcmp(name, "language") == 0)) {
			lfi_keys_free(k);
			return emit(in, &b, sh_help_topic(in, name, &b));
		}
		if (!def) {
			lfi_status st = unknown_command(in, argc, argv, name);
			lfi_keys_free(k);
			return st;
		}
		rc = format == FORMAT_MDOC ? sh_mdoc_command(def, &b) : sh_help_command(def, &b);
	}
	lfi_keys_free(k);
	return emit(in, &b, rc);
}
