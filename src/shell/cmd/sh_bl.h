/* sh_bl.h: the domain commands, binding the physics core (bl_*) to the
 * language. One session per interpreter holds the named library (materials,
 * sections, shrouds, blade definitions), the current model and the recorded
 * runs. Values are copied when an object is used, so redefining a material
 * changes only the blades defined after it. */
#ifndef SH_BL_H
#define SH_BL_H

#include <stdio.h>
#include "lfi.h"
#include "bl_model.h"
#include "bl_integrate.h"
#include "bl_reduce.h"
#include "bl_signal.h"
#include "sh_app.h"

#define SH_NAME_MAX 64
/* Limits of the model and modal commands' sizes (larger is refused). */
#define SH_MAX_BLADES 10000
#define SH_MAX_ELEMENTS 10000   /* per blade */
#define SH_MAX_MODES 100000

typedef struct sh_named_material { char name[SH_NAME_MAX]; bl_material v; } sh_named_material;
typedef struct sh_named_section { char name[SH_NAME_MAX]; bl_section v; } sh_named_section;
typedef struct sh_named_shroud { char name[SH_NAME_MAX]; bl_shroud v; } sh_named_shroud;
typedef struct sh_named_blade { char name[SH_NAME_MAX]; bl_blade_def v; } sh_named_blade;

/* One recorded signal: the core's (bl_signal.h: name, unit, how to compute
 * it from a state). */
typedef bl_signal sh_signal;

/* A finished (or stopped) run: nrows samples of t and nsig signals, stored
 * row by row: data[r * (nsig + 1) + 0] = t, then the signals.
 * Its final state, for run init=RUN: q_end holds 2 n_end values, q then q',
 * of the system it integrated (the reduced one with reduce=K) at the time
 * t_state; n_end = 0 when it has none (a failed run). hbm may store its
 * solution's state at t = 0 of its period (t_state = 0) the same way, with
 * sh_run_set_state; run init= then continues it from t = 0. */
typedef struct sh_run {
	char name[SH_NAME_MAX];
	int nsig;
	sh_signal *sig;
	long nrows, cap;
	double *data;
	bl_run_result res;
	bl_method method;
	char status_msg[512];
	double *q_end;          /* 2 n_end values: q, then q' (NULL: none) */
	int64_t n_end;          /* dofs of the stored state (0: none) */
	double t_state;         /* time of the stored state, s */
	char xname[16], xunit[16]; /* the first column ("": t in s; frc: f in Hz) */
	char desc[200];          /* what was run, for a plot's title ("": none) */
} sh_run;

/* r->desc from the model it ran (sh_bl_session.c): "NAME: hbm of 2 blades
 * at 263.3 rpm, harmonic 15 N at 131.65 Hz, law paper d=2". */
void sh_run_describe(sh_run *r, const bl_model *m, const char *what);

/* The first column's name and unit: t and s unless set. */
static inline const char *sh_run_xname(const sh_run *r) { return r->xname[0] ? r->xname : "t"; }
static inline const char *sh_run_xunit(const sh_run *r) { return r->xunit[0] ? r->xunit : "s"; }

struct sh_session {
	int nmat, nsec, nshr, nbld, nrun;
	sh_named_material *mat;
	sh_named_section *sec;
	sh_named_shroud *shr;
	sh_named_blade *bld;
	sh_run **run;
	bl_model *model;        /* the current model (never NULL) */
	int have_model;         /* 0 until reference, row or ring defines one */
	unsigned run_counter;
	char last_warning[600];  /* sh_warn_model's last text: each is given once */
};

/* The domain commands (sh_commands.h); their client is the sh_app. */
extern const lfi_cmddef sh_bl_commands[];

/* ---- session (sh_bl_session.c) ---- */
sh_session *sh_session_new(void);
void sh_session_free(sh_session *s);
/* Named lookups; NULL if absent. */
sh_named_material *sh_find_material(sh_session *s, const char *name);
sh_named_section *sh_find_section(sh_session *s, const char *name);
sh_named_shroud *sh_find_shroud(sh_session *s, const char *name);
sh_named_blade *sh_find_blade(sh_session *s, const char *name);
sh_run *sh_find_run(sh_session *s, const char *name);
/* Adds or replaces; returns the slot, NULL if out of memory. */
sh_named_material *sh_put_material(sh_session *s, const char *name);
sh_named_section *sh_put_section(sh_session *s, const char *name);
sh_named_shroud *sh_put_shroud(sh_session *s, const char *name);
sh_named_blade *sh_put_blade(sh_session *s, const char *name);
int sh_put_run(sh_session *s, sh_run *r);   /* takes ownership, replaces same name */
void sh_run_free(sh_run *r);
/* Stores the state (q, qd: n values each, at time t) in r as its final
 * state for run init=, replacing any; 0, or -1 out of memory (r then has
 * none). qd NULL: the velocities are zero. */
int sh_run_set_state(sh_run *r, const double *q, const double *qd, int64_t n, double t);
/* Deep copy of a blade definition into dst (dst's arrays are allocated). */
int sh_blade_copy(bl_blade_def *dst, const bl_blade_def *src);
void sh_blade_clear(bl_blade_def *b);
/* Checks a name: letters, digits, '_', '-', '.', at most SH_NAME_MAX-1. */
int sh_name_ok(lfi_interp *in, const char *name, int argi);
/* Error unless a model exists (reference, row or ring). */
int sh_need_model(lfi_interp *in, sh_session *s);
/* Assembles the current model; sets the error on failure. */
bl_system *sh_assemble(lfi_interp *in, sh_session *s);
/* The signal table of sys (signals): "NAME UNIT WHAT" lines (sh_bl_cmd_show.c). */
void sh_signal_table(const bl_system *sys, FILE *fp);
/* Warnings before run, hbm and frc (sh_bl_warn.c): friction elements
 * without normal force, the inter-blade phase at rest; once per state. */
void sh_warn_model(sh_session *s, const bl_system *sys);
/* dt too coarse for the excitation, or too few samples (sh_bl_warn.c). */
void sh_warn_sampling(const bl_system *sys, double dt, double duration);

/* ---- signals (bl_signal.h; sh_bl_signal.c reports a bad name) ---- */
/* Parses a signal name against the system; error with the list of kinds. */
int sh_signal_parse(lfi_interp *in, const bl_system *sys, const char *name, sh_signal *sig, int argi);
/* record=LIST (or the default signals) parsed against sys into *sig
 * (malloc'd) and *nsig (counts the parsed ones, also on error). */
lfi_status sh_signal_keys(lfi_interp *in, lfi_keys *k, const bl_system *sys, sh_signal **sig, int *nsig);
/* reduce=K: the core's check (bl_reduce_check), the reduction of sys, and
 * the signals sig[nsig] mapped onto it; *red stays NULL without the key. */
lfi_status sh_reduce_keys(lfi_interp *in, lfi_keys *k, const bl_system *sys, sh_signal *sig, int nsig,
			  bl_reduction **red);
#define sh_signal_reduce bl_signal_reduce
#define sh_signal_value bl_signal_value
#define sh_signal_defaults bl_signal_defaults

/* ---- files (sh_bl_file.c): atomic writes ---- */
typedef struct sh_afile sh_afile;
/* Opens a temporary file beside path ("-" means stdout). */
sh_afile *sh_afile_open(const char *path, char *err, size_t errlen);
FILE *sh_afile_stream(sh_afile *f);
/* Flushes, syncs and renames into place; 0 or -1 with err. Frees f. */
int sh_afile_commit(sh_afile *f, char *err, size_t errlen);
/* Removes the temporary file. Frees f. */
void sh_afile_abort(sh_afile *f);
/* Writes a run's table (t and the signals cols[0..ncols-1], or all of them
 * when cols is NULL; rows with t in [from, to]). 0, or -1 on a write error. */
int sh_run_write(sh_afile *f, const sh_run *r, const int *cols, int ncols, double from, double to);
/* Table formats (sh_bl_table_fmt.c): bladesh's text, CSV, TSV, NumPy's .npy;
 * the order of the format= key's choices. */
typedef enum { SH_FMT_TEXT, SH_FMT_CSV, SH_FMT_TSV, SH_FMT_NPY, SH_FMT_N } sh_table_fmt;
#define SH_FMT_CHOICES "text|csv|tsv|npy"
/* The format of format= (default from out='s extension: .csv, .tsv, .npy,
 * else text); npy to standard output is refused. */
lfi_status sh_table_format(lfi_interp *in, lfi_keys *k, const char *out, sh_table_fmt *fmt);
/* sh_run_write in format fmt. */
int sh_run_write_as(sh_afile *f, const sh_run *r, const int *cols, int ncols, double from, double to,
		    sh_table_fmt fmt);
/* Ends an atomic write: aborts it if bad (error "cannot write PATH"), else
 * commits it (renames into place); the error names the file. Frees f. */
lfi_status sh_afile_done(lfi_interp *in, sh_afile *f, int bad, const char *path);

/* ---- run steady=TOL (sh_bl_run_steady.c) ---- */
typedef struct sh_steady {
	double T, tol;          /* period (s), relative tolerance on its peak */
	double t0, t_next;      /* start of the run, end of the current period */
	long row0;              /* first row of the current period */
	double prev;            /* peak |x| of the last period (< 0: none yet) */
	double change;          /* relative change of the peak at the last period end */
	int periods;            /* periods completed */
	int below;              /* periods in a row with a change below tol */
} sh_steady;
/* The period of the excitation: 1/f of the harmonic forces or the pulse
 * period T_b; 0 if there is none, -1 if the forces have different ones. */
double sh_steady_period(const bl_system *sys);
void sh_steady_init(sh_steady *s, double T, double tol, double t0);
/* Called after each row added to r (its first signal is the one watched):
 * 1 when the run is steady. */
int sh_steady_check(sh_steady *s, const sh_run *r);

/* Reads method=bdf|bs23, rtol= and atol= into o (absent keys keep o's
 * values) and checks their ranges. */
lfi_status sh_solver_keys(lfi_interp *in, lfi_keys *k, bl_run_opts *o);

/* Command handlers, one per command, in sh_bl_cmd_*.c; client is the sh_app. */
lfi_status sh_cmd_reference(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_material(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_section(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_shroud(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_blade(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_row(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_friction_element(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_friction(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_damping(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_speed(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_excite(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_lumped(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_ground(lfi_interp *in, int argc, char **argv, void *client);
/* law= and its parameters (the keys of sh_keys_friction) into out, keys
 * not given from cur (sh_bl_cmd_model.c). */
lfi_status sh_friction_law_keys(lfi_interp *in, lfi_keys *k, const bl_law *cur, bl_law *out);
/* The keyspec rows of the law's parameters that sh_friction_law_keys reads,
 * for the keyspecs of friction and ground (one source for both). */
#define SH_LAW_KEYSPECS \
	{ "fs", LFI_KEY_DOUBLE, 0, NULL, "paper: static coefficient f_s" }, \
	{ "fd", LFI_KEY_DOUBLE, 0, NULL, "paper: dynamic coefficient f_d" }, \
	{ "d", LFI_KEY_DOUBLE, 0, NULL, "paper: coefficient of decrease d, s/m" }, \
	{ "cr", LFI_KEY_DOUBLE, 0, NULL, "paper: critical slip velocity c_r, m/s" }, \
	{ "f", LFI_KEY_DOUBLE, 0, NULL, "tanh, coulomb: coefficient f (default f_d)" }, \
	{ "ceps", LFI_KEY_DOUBLE, 0, NULL, "tanh: velocity scale c_eps, m/s (default c_r)" }, \
	{ "eps", LFI_KEY_DOUBLE, 0, NULL, "coulomb: regularization velocity, m/s (default c_r)" },
lfi_status sh_cmd_show(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_reset(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_modes(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_campbell(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_run(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_table(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_stat(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_stats(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_runs(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_signals(lfi_interp *in, int argc, char **argv, void *client);
lfi_status sh_cmd_plot(lfi_interp *in, int argc, char **argv, void *client);

/* The commands' key specs: what each handler parses, and what help and
 * completion show (the table's keys). ring uses row's, stats stat's. */
extern const lfi_keyspec sh_keys_reference[];
extern const lfi_keyspec sh_keys_material[];
extern const lfi_keyspec sh_keys_section[];
extern const lfi_keyspec sh_keys_shroud[];
extern const lfi_keyspec sh_keys_blade[];
extern const lfi_keyspec sh_keys_row[];
extern const lfi_keyspec sh_keys_friction_element[];
extern const lfi_keyspec sh_keys_friction[];
extern const lfi_keyspec sh_keys_damping[];
extern const lfi_keyspec sh_keys_speed[];
extern const lfi_keyspec sh_keys_lumped[];
extern const lfi_keyspec sh_keys_ground[];
extern const lfi_keyspec sh_keys_excite[];
extern const lfi_keyspec sh_keys_modes[];
extern const lfi_keyspec sh_keys_campbell[];
extern const lfi_keyspec sh_keys_run[];
extern const lfi_keyspec sh_keys_table[];
extern const lfi_keyspec sh_keys_stat[];
extern const lfi_keyspec sh_keys_plot[];

#endif
