/* sh_app.h: the application state of the command bindings.
 *
 * Every command the shell registers gets the same sh_app as its client
 * data: the domain session (library, model, runs), the loaded records and
 * what diagnose found last. A command reaches the state of another module
 * through it, never by looking a command up by name, so a user's proc that
 * shadows a command (proc run {args} {}) breaks no other command. The app
 * is reference-counted by its commands and freed with the last of them
 * (when the interpreter is freed). */
#ifndef SH_APP_H
#define SH_APP_H

#include "lfi.h"

typedef struct sh_session sh_session;
typedef struct sh_meas sh_meas;
typedef struct sh_diag_state sh_diag_state;

typedef struct sh_app {
	sh_session *bl;         /* library, current model, recorded runs (sh_bl.h) */
	sh_meas *meas;          /* loaded records (sh_meas.h) */
	sh_diag_state *diag;    /* the last diagnose, for extend (sh_diag.h) */
	int refs;               /* registered commands holding the app, + 1 while registering */
} sh_app;

/* A new app with empty state; NULL if out of memory. refs is 1. */
sh_app *sh_app_new(void);
/* Drops one reference; the last frees the state (an lfi_free_fn). */
void sh_app_release(void *app);
/* Registers every entry of table (terminated by an entry with name NULL)
 * with app as its client; each holds a reference. 0, or -1 if the
 * interpreter refused one (out of memory). */
int sh_app_register(lfi_interp *in, sh_app *app, const lfi_cmddef *table);
/* Tab completion's values for bladesh's keys (sh_app_complete.c). */
void sh_app_complete_init(sh_app *app);

/* The parts of the app, from a handler's client pointer. */
static inline sh_session *sh_app_bl(void *client) { return ((sh_app *)client)->bl; }
static inline sh_meas *sh_app_meas(void *client) { return ((sh_app *)client)->meas; }
static inline sh_diag_state *sh_app_diag(void *client) { return ((sh_app *)client)->diag; }

#endif
