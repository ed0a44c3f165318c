/* sh_hb_commands.c: the table of the steady-state commands and their help
 * texts (the single source of help, completion and the man page). */
#include "sh_hb.h"
#include "sh_commands.h"

#include <stdlib.h>

const lfi_cmddef sh_hb_commands[] = {
	{ "hbm", sh_cmd_hbm, NULL, NULL,
	  "hbm ?name=NAME? ?harmonics=H? ?samples=N? ?tol=TOL? ?max_iter=N? ?record=LIST? ?out=FILE|-? ?reduce=K? ?stability=auto|hill|monodromy|no? ?quiet=BOOL?",
	  "Computes the periodic steady state of the current model under its harmonic excitation by "
	  "harmonic balance: the Fourier coefficients of harmonics 0 ... H (default 9) of every dof, "
	  "the friction forces by alternating frequency-time with samples= points per period (default "
	  "4096, at least 2H+1), solved by Newton's method (tol= on the residual relative to the force, "
	  "default 1e-8; max_iter=, default 30) from the linear solution without friction. The solution "
	  "is kept as a run NAME holding one period sampled at 512 points, so table, stat, plot and "
	  "compare take it, and run init=NAME continues it in time; record= and reduce= work as for run. The Newton iterations, the residual and "
	  "the largest Floquet multiplier go to standard error unless quiet=yes. stability=auto (the "
	  "default) takes Hill's method or the monodromy matrix of one period (CVODES sensitivities "
	  "to the initial state from the harmonic balance state), whichever is estimated faster: Hill "
	  "wherever its eigenproblem fits in memory; hill or monodromy forces one; the monodromy's "
	  "line also says how far the state comes back after one period; no leaves the stability "
	  "out (it is the costly part on a full model: 0.9 s by Hill, 5 s by the monodromy on the "
	  "couple). Pulses, tables, "
	  "switch-off and contact stiffness are refused. Returns NAME.\n\n"
	  "  hbm name=s quiet=yes; puts [stat peak signal=v2 run=s]",
	  sh_keys_hbm },
	{ "frc", sh_cmd_frc, NULL, NULL,
	  "frc from=HZ to=HZ ?name=NAME? ?harmonics=H? ?samples=N? ?tol=TOL? ?max_iter=N? ?step=DS? ?step_max=DS? ?record=LIST? ?out=FILE|-? ?reduce=K? ?stability=auto|hill|monodromy|no? ?quiet=BOOL?",
	  "Computes the frequency response curve of the current model from from= to to= Hz by "
	  "pseudo-arclength continuation of the harmonic balance of hbm (same harmonics=, samples=, "
	  "tol=, record=, reduce=): the first point by Newton from the linear solution, then a tangent "
	  "predictor and a corrector on the arclength hyperplane, the step (step=, default 0.05, at most "
	  "step_max=, default 0.5, in units scaled by the first amplitude and the frequency range) grown "
	  "or cut from the corrector iterations (max_iter=, default 12), so turning points are passed. "
	  "The excitation phase between blades follows the frequency as the magnet geometry makes it "
	  "(unless excite phase_deg= fixed it). Each point gives the largest |x(t)| over the period of "
	  "every record= signal and, unless stability=no, the largest Floquet multiplier (stable when it "
	  "is at most 1; stability= as for hbm). It is computed at every point when one point costs at "
	  "most about 0.02 s (small models, or reduced with few harmonics; a point of the curve costs "
	  "a few ms), else at the first point and wherever det R_x changes sign (the folds) and "
	  "carried between them (floquet_max \"-\"; standard error says how many "
	  "points were computed); stability_all=yes or no forces either. out= writes the table \"# f/Hz <signal>_amp/<unit> ... stable "
	  "floquet_max\"; the curve is kept as a run NAME (the time column holds f; its columns <signal>_amp, stable, floquet_max and point, the point number) for table, stat and plot. "
	  "A failure or Ctrl-C keeps the points so far.\n\n"
	  "  frc from=120 to=145 record={v2} quiet=yes out=-",
	  sh_keys_frc },
	{ NULL }
};
