/* sh_frc_param.h: frc param=NAME (sh_frc_param.c): the continuation in the
 * excitation amplitude, the pull, the element mass or the speed, at the
 * current excitation frequency, by a bl_hb_param_fn on a copy of the model. */
#ifndef SH_FRC_PARAM_H
#define SH_FRC_PARAM_H

#include "sh_hb.h"

/* in the order of the key's choices */
enum { SH_FRC_FREQUENCY, SH_FRC_AMPLITUDE, SH_FRC_PULL, SH_FRC_ME, SH_FRC_SPEED };
#define SH_FRC_PARAM_CHOICES "frequency|amplitude|pull|me|speed"

typedef struct sh_frc_param {
	int kind;               /* SH_FRC_* */
	const char *name, *unit;/* of the table's first column: "f", "Hz"; "pull", "N" ... */
	bl_model *model;        /* the copy moved (NULL in frequency) */
	sh_hb_setup *u;         /* its system, reduction and signals follow p */
	int reduce;             /* reduce=K, or 0 */
} sh_frc_param;

/* Parses param= (default frequency) and checks o->from, o->to for it; with
 * a model parameter sets o->param and the rest (bl_hb_frc_opts). The
 * current frequency is that of the problem. LFI_ERROR with the message set. */
lfi_status sh_frc_param_setup(lfi_interp *in, lfi_keys *k, sh_session *s, sh_hb_setup *u, bl_hb_frc_opts *o,
			      sh_frc_param *pp);
void sh_frc_param_free(sh_frc_param *pp);

#endif
