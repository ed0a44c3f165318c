/* sh_bl_signal.c: signal names given to a command, parsed by the core
 * (bl_signal.h); a bad name is reported at the argument that gave it.
 * run, hbm and frc share the keys record= and reduce= from here. */
#include "sh_bl.h"

#include <string.h>

#include <stdlib.h>

int sh_signal_parse(lfi_interp *in, const bl_system *sys, const char *name, sh_signal *sig, int argi)
{
	bl_err e = { "" };
	if (bl_signal_parse(sys, name, sig, &e) == 0)
		return 0;
	lfi_error_at_arg(in, argi, "%s", e.msg);
	return -1;
}

lfi_status sh_signal_keys(lfi_interp *in, lfi_keys *k, const bl_system *sys, sh_signal **sig, int *nsig)
{
	const char *list = NULL;
	if (lfi_keys_string(in, k, "record", NULL, &list))
		return LFI_ERROR;
	if (!list) {
		if (sh_signal_defaults(sys, sig, nsig)) {
			lfi_error(in, "out of memory");
			return LFI_ERROR;
		}
		return LFI_OK;
	}
	char **names;
	int n = lfi_list_split(in, list, &names);
	if (n < 0)
		return LFI_ERROR;
	lfi_status st = LFI_ERROR;
	if (n == 0) {
		lfi_keys_error(in, k, "record", "expected at least one signal name");
		goto out;
	}
	if (!(*sig = calloc((size_t)n, sizeof **sig))) {
		lfi_error(in, "out of memory");
		goto out;
	}
	for (int i = 0; i < n; i++, (*nsig)++) {
		for (int j = 0; j < i; j++)
			if (strcmp(names[j], names[i]) == 0) {
				lfi_keys_error(in, k, "record", "'%s' is listed twice (items %d and %d)", names[i], j + 1,
					       i + 1);
				goto out;
			}
		if (sh_signal_parse(in, sys, names[i], &(*sig)[i], -1))
			goto out;
	}
	st = LFI_OK;
out:
	lfi_list_free(names, n);
	return st;
}

lfi_status sh_reduce_keys(lfi_interp *in, lfi_keys *k, const bl_system *sys, sh_signal *sig, int nsig,
			  bl_reduction **red)
{
	long long K;
	*red = NULL;
	if (!lfi_keys_has(k, "reduce"))
		return LFI_OK;
	if (lfi_keys_int(in, k, "reduce", 0, &K))
		return LFI_ERROR;
	bl_err e = { "" };
	if (bl_reduce_check(sys, K, &e) || !(*red = bl_reduce(sys, (int)K, &e))) {
		lfi_keys_error(in, k, "reduce", "%s", e.msg);
		return LFI_ERROR;
	}
	for (int i = 0; i < nsig; i++)
		sh_signal_reduce(&sig[i], *red);
	return LFI_OK;
}
