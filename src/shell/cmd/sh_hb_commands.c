/* sh_hb_commands.c: the table of the steady-state commands and their help
 * texts (the single source of help, completion and the man page). */
#include "sh_hb.h"
#include "sh_commands.h"

#include <stdlib.h>

const lfi_cmddef sh_hb_commands[] = {
	{ "hbm", sh_cmd_hbm, NULL, NULL,
	  "hbm ?name=NAME? ?harmonics=H? ?samples=N? ?tol=TOL? ?max_iter=N? ?record=LIST? ?out=FILE|-? ?reduce=K? ?stability=auto|hill|monodromy|no? ?sector=BOOL? ?check=BOOL? ?quiet=BOOL?",
	  "Computes the periodic steady state of the current model under its harmonic excitation by "
	  "harmonic balance: the Fourier coefficients of harmonics 0 ... H (default 9) of every dof, "
	  "the friction forces by alternating frequency-time with samples= points per period (default "
	  "1024, at least 2H+1), solved by Newton's method (tol= on the residual relative to the force, "
	  "default 1e-8; max_iter=, default 30) from the linear solution without friction; if that fails, "
	  "by a homotopy in the friction forces, and last from zero slip (its first step is the stuck "
	  "solution of a heavy normal load, the contacts acting as their micro-slip dampers). check= "
	  "(default yes) solves again with H-2 harmonics and gives how much the record= peaks change "
	  "(\"peaks 0.06 % from 7 harmonics\"): a change above 0.5 % is warned, even with quiet=yes, "
	  "since the series has then not converged (near sticking a contact slips in short bursts; the "
	  "couple at a 10 N pull: 3.6 %, and 10 % below the time integration); raise harmonics= or "
	  "check with run steady=. The solution "
	  "is kept as a run NAME holding one period sampled at 512 points, so table, stat, plot and "
	  "compare take it, and run init=NAME continues it in time; record= and reduce= work as for run. The Newton iterations, the residual and "
	  "the largest Floquet multiplier go to standard error unless quiet=yes. stability=auto (the "
	  "default) takes Hill's method or the monodromy matrix of one period (CVODES sensitivities "
	  "to the initial state from the harmonic balance state), whichever is estimated faster: Hill "
	  "wherever its eigenproblem fits in memory; hill or monodromy forces one; the monodromy's "
	  "line also says how far the state comes back after one period; no leaves the stability "
	  "out (it is the costly part on a full model: 0.9 s by Hill, 5 s by the monodromy on the "
	  "couple). Pulses, tables, switch-off and contact stiffness are refused. "
	  "On a tuned ring (identical blades, reference ring=yes) whose excitation has an integer engine "
	  "order EO = N sigma / 2 pi, the steady state is a travelling wave and is solved on one sector "
	  "(blade 1 and friction element 1; its neighbours' harmonic h shifted in phase by h sigma), "
	  "N times fewer unknowns, with the same results; standard error says \"sector: 1 of N blades, "
	  "engine order EO\". record= takes the signals of every blade. sector=no solves the whole ring, "
	  "sector=yes refuses what is not a tuned ring at an integer engine order. On a sector, the "
	  "stability is that of the perturbations with the same travelling-wave pattern only, "
	  "not of every pattern of the ring. Returns NAME.\n\n"
	  "  hbm name=s quiet=yes; puts [stat peak signal=v2 run=s]",
	  sh_keys_hbm },
	{ "frc", sh_cmd_frc, NULL, NULL,
	  "frc from=P1 to=P2 ?param=frequency|amplitude|pull|me|speed? ?name=NAME? ?harmonics=H? ?samples=N? ?tol=TOL? ?max_iter=N? ?step=DS? ?step_max=DS? ?record=LIST? ?out=FILE|-? ?reduce=K? ?stability=auto|hill|monodromy|no? ?stability_all=BOOL? ?sector=BOOL? ?quiet=BOOL?",
	  "Computes the frequency response curve of the current model from from= to to= Hz by "
	  "pseudo-arclength continuation of the harmonic balance of hbm (same harmonics=, samples=, "
	  "tol=, record=, reduce=): the first point by Newton from the linear solution, then a tangent "
	  "predictor and a corrector on the arclength hyperplane, the step (step=, default 0.05, at most "
	  "step_max=, default 0.5, in units scaled by the first amplitude and the frequency range) grown "
	  "or cut from the corrector iterations (max_iter=, default 12), so turning points are passed. "
	  "The excitation phase between blades follows the frequency as the magnet geometry makes it "
	  "(unless excite phase_deg= fixed it), except on a ring whose excitation has an integer engine "
	  "order EO = N sigma / 2 pi at the frequency excite set: there sigma stays fixed and the curve "
	  "is the response at that engine order, as turbomachinery FRCs are; a tuned ring is then solved "
	  "on one sector as by hbm (sector=, the same meaning). Each point gives the largest |x(t)| over the period of "
	  "every record= signal and, unless stability=no, the largest Floquet multiplier (stable when it "
	  "is at most 1; stability= as for hbm). It is computed at every point when one point costs at "
	  "most about 0.02 s (small models, or reduced with few harmonics; a point of the curve costs "
	  "a few ms), else at the first point and wherever det R_x changes sign (the folds) and "
	  "carried between them (floquet_max \"-\"; standard error says how many "
	  "points were computed); stability_all=yes or no forces either. out= writes the table \"# f/Hz <signal>_amp/<unit> ... stable "
	  "floquet_max\"; the curve is kept as a run NAME (the time column holds f; its columns <signal>_amp, stable, floquet_max and point, the point number) for table, stat and plot. "
	  "param= continues instead in a model parameter at the current excitation frequency (stated on "
	  "stderr), from= to= in its units: amplitude (F0, N, >= 0), pull (the static pull F_p of every "
	  "friction element, N, >= 0: the normal loads follow F_p + m_e r_e omega0^2), me (the mass m_e of "
	  "every friction element, kg, > 0) or speed (rpm, > 0 unless excite phase_deg= fixed the phase: "
	  "the phase 2 pi f dtheta / omega0 follows it, and has no limit at rest); each value is a copy of "
	  "the model assembled there, the session's model is left unchanged. The table's first column is "
	  "then the parameter (\"# pull/N v2_amp/m ...\") and so is the run's time column. "
	  "A failure or Ctrl-C keeps the points so far.\n\n"
	  "  frc from=120 to=145 record={v2} quiet=yes out=-\n"
	  "  frc param=pull from=0 to=100 record={v2} out=-",
	  sh_keys_frc },
	{ NULL }
};
