/* sh_hb.h: the steady-state commands hbm (the periodic steady state by
 * harmonic balance) and frc (its continuation in frequency), binding
 * bl_hb.h to the language. Their client is the sh_app. */
#ifndef SH_HB_H
#define SH_HB_H

#include "lfi.h"
#include "bl_hb.h"
#include "sh_bl.h"

/* Defaults of harmonics= and samples=, chosen on the couple at task-1
 * conditions (tests/sh/hb.sh: peak |v2| within 0.5 % of long runs). */
#define SH_HB_HARMONICS 9
#define SH_HB_SAMPLES 1024
/* samples of one period kept in the run of hbm, and used for amplitudes */
#define SH_HB_ROWS 512
/* stability= words, in the order of bl_hb_stab_method; "yes" (the old
 * boolean) means auto */
#define SH_HB_STAB_CHOICES "auto|hill|monodromy|no|yes"

extern const lfi_cmddef sh_hb_commands[];
extern const lfi_keyspec sh_keys_hbm[];
extern const lfi_keyspec sh_keys_frc[];

lfi_status sh_cmd_hbm(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_frc(lfi_interp *in, int argc, char **argv, void *client);

/* What hbm and frc share: the model assembled (and reduced), the signals,
 * the harmonic-balance problem with the phase rule of the magnet. */
typedef struct sh_hb_setup {
	bl_system *sys;         /* assembled, owned */
	bl_reduction *red;      /* reduce=K, or NULL */
	const bl_system *hsys;  /* the system solved: sys or the reduced one */
	bl_hb *hb;
	int nsig;
	sh_signal *sig;         /* record= (or the defaults), owned */
	bl_hb_opts newton;      /* tol=, max_iter=, the interrupt flag */
	int quiet;
	int stability;          /* stability=: a bl_hb_stab_method (BL_HB_STAB_NO: none) */
	int eo;                 /* engine order of a ring (sigma then fixed), or -1 */
} sh_hb_setup;

/* Assembles, parses harmonics= samples= tol= max_iter= record= reduce=
 * quiet= stability= sector= and builds the problem: on one sector of a
 * tuned ring at an integer engine order unless sector=no (saying so on
 * standard error unless quiet=yes). LFI_ERROR with the message set. */
lfi_status sh_hb_prepare(lfi_interp *in, sh_session *s, lfi_keys *k, sh_hb_setup *u);
void sh_hb_setup_free(sh_hb_setup *u);
/* Signal values over one period of Q into r (rows t, signals); amp[] (if
 * not NULL) gets max |x(t)| of each signal. 0, or -1 out of memory. */
int sh_hb_period(const sh_hb_setup *u, const double *Q, sh_run *r, double *amp);
/* hbm's convergence check (sh_hb_common.c): the largest relative change of
 * the record= peaks from *Hc = H - SH_HB_CONV_DH harmonics to H, at the
 * solution x (Q expanded); NAN if none. hbm warns above SH_HB_CONV_WARN. */
#define SH_HB_CONV_DH 2
#define SH_HB_CONV_WARN 0.005
double sh_hb_conv(sh_session *s, sh_hb_setup *u, const double *x, const double *Q, int *Hc);

#endif
