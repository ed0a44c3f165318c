/* sh_meas_commands.c: the table of measured-data commands and their help
 * texts (the source of `help CMD`, completion and bladesh(7)). */
#include "sh_meas.h"
#include "sh_commands.h"

#include <stdlib.h>

const lfi_cmddef sh_meas_commands[] = {
	{ "record", sh_cmd_record, NULL, NULL,
	  "record NAME file=PATH ?time=COLUMN? ?map={COLUMN SIGNAL ...}? ?noise=SIGMA? ?seed=N? ?min_samples=N?",
	  "Loads a measured record and keeps it under NAME for compare, calibrate and sensitivity. The "
	  "file holds one sample per line, numbers separated by blanks or commas; the last '#' line "
	  "before the data is the header naming the columns, each as NAME or NAME/UNIT (as table "
	  "writes them, '# t/s v2/m'); other '#' lines are comments. A first line of names without '#', as "
	  "pandas and MATLAB write CSV ('t,v2'), is a header too. Time is the first column, or "
	  "the one time= names, and must increase. map= pairs record columns with the model signals "
	  "they measure (see signals); without it every other column is compared with the signal of "
	  "its own name. noise= adds Gaussian noise of that standard deviation (in the column's "
	  "unit) to the mapped columns, with seed= (default 1): synthetic records for testing an "
	  "identification. A bad file is an error naming the file, the line and what is wrong: a "
	  "ragged line, text, NaN or Inf in a number column, time not increasing, fewer than "
	  "min_samples samples (default 8), an unknown column, or more memory than 1 GiB. "
	  "Returns NAME.\n\n"
	  "  record rig file=rig.csv map={v_shroud2 v2}",
	  sh_keys_record },
	{ "records", sh_cmd_records, NULL, NULL, "records",
	  "Lists the loaded records: name, file, samples, first and last time, sampling rate, "
	  "added noise and the map COLUMN:SIGNAL.",
	  NULL },
	{ "compare", sh_cmd_compare, NULL, NULL,
	  "compare ?record=NAME? ?run=NAME? ?name=PREFIX? ?from=S? ?to=S? ?windows=LIST? ?decay_from=S? ?fmax=HZ? ?peaks=N? ?level=L? ?ftol=HZ? ?spectrum=BOOL? ?out=PATH? ?spectrum_out=PATH? ?freq_out=PATH? ?rtol=R? ?atol=A? ?method=bdf|bs23?",
	  "Shows where and how the simulation misses a record (default the latest). The current "
	  "model runs from rest at the record's own sample times (or run= names a run recorded at "
	  "those times) and each mapped signal is compared in [from, to] (default the whole record). "
	  "It prints name: value lines per signal SIG: rms_error, peak_error (and its time), "
	  "rms_record, rel_rms_error in percent, the same for each window of windows={FROM TO ...}; "
	  "for the record and the simulation, over the free decay from decay_from (default the "
	  "switch-off of the excitation), the decay law of the amplitude envelope (viscous: "
	  "exponential, coulomb: linear, ambiguous, other, or none), decay_rate (1/s) and zeta of the "
	  "exponential fit, decay_slope of the linear one, their relative fit errors, the mean "
	  "frequency, and beating (yes or no, depth and period); then the largest spectral peaks "
	  "(Hann window, one-sided amplitude spectrum) of record and simulation, the record's peaks "
	  "the simulation lacks (peaks_missing_in_sim) and those it has in excess "
	  "(peaks_extra_in_sim), matched within ftol Hz (default 2 / window length) and a quarter "
	  "of the amplitude, peaks above level (default 0.05) of the largest.\n\n"
	  "The envelope is the peak of each half cycle between zero crossings. The decay law is the "
	  "better of the two fits if its relative RMS misfit is at most 5 %, 'ambiguous' if the other "
	  "is within a factor 1.5 of it, 'other' if neither fits, 'none' with fewer than four half "
	  "cycles or less than 10 % decay.\n\n"
	  "The record's sampling rate must exceed 2.5 times fmax (default the largest of the "
	  "harmonic excitation and the lowest modes of the model), and the spectra need uniform "
	  "sampling (spectrum=no skips them). out= writes record, simulation and residual as "
	  "columns, spectrum_out= the three spectra, freq_out= the instantaneous frequency (from "
	  "zero-crossing intervals) against amplitude. The runs PREFIX.rec, PREFIX.sim and "
	  "PREFIX.res (default PREFIX: the record's name) are kept for plot and table. Returns the "
	  "RMS error of the first signal.\n\n"
	  "  compare record=rig windows={0 0.5 0.5 1.5}\n"
	  "  plot run={rig.rec rig.sim} signals=v2 from=0.45 to=0.6",
	  sh_keys_compare },
	{ "calibrate", sh_cmd_calibrate, NULL, NULL,
	  "calibrate params=LIST ?record=NAME? ?bounds={NAME {LO HI} ...}? ?from=S? ?to=S? ?jacobian=auto|cvodes|central|forward? ?step=REL? ?max_runs=N? ?set=BOOL? ?rtol=R? ?atol=A? ?method=bdf|bs23? ?quiet=BOOL?",
	  "Fits the model parameters named in params= to a record (default the latest) by least "
	  "squares over [from, to] (default the whole record), with Levenberg-Marquardt (MINPACK's "
	  "lmder, C port). The parameters are fs fd d cr (the friction law (31) of every friction "
	  "element), Fp (static pull), zeta (damping ratio), me and ke (mass and stiffness of the "
	  "friction elements); they start from the model's values. Positivity is kept by fitting "
	  "ln p; bounds={fd {0.05 1}} keep a parameter inside (LO, HI) by a smooth logistic "
	  "transform. Each evaluation runs the model from rest at the record's times; the residual "
	  "of each mapped signal is divided by its RMS in the window, so signals of different units "
	  "weigh alike. The Jacobian comes from CVODES forward sensitivities (one run with the "
	  "variational equations gives the residual and every column; jacobian=cvodes, the default "
	  "when all parameters belong to the friction law (31) and the signals are states such as "
	  "v2), or from finite differences of whole simulations (jacobian=central, the default "
	  "otherwise, or forward), step= relative to the parameter (default 0.01).\n\n"
	  "It prints, as name: value lines, each parameter's start, fitted value, standard error "
	  "(from s^2 (J^T J)^-1 of the last Jacobian, s^2 the residual variance) and relative "
	  "standard error; the RMS error of each signal before and after; the relative RMS of all; "
	  "the Jacobian used, the number of solver runs (and of those with sensitivities), MINPACK's "
	  "info and its meaning, the wall time; then the "
	  "correlation matrix as a table. The fitted values stay in the model unless set=no; on "
	  "failure the model keeps its parameters. Progress goes to standard error unless "
	  "quiet=yes. Returns a list NAME VALUE ...\n\n"
	  "  calibrate params={fd fs} bounds={fs {0.3 1.2}} to=0.4",
	  sh_keys_calibrate },
	{ "sensitivity", sh_cmd_sensitivity, NULL, NULL,
	  "sensitivity ?params=LIST? ?record=NAME? ?signals=LIST? ?duration=S? ?dt=S? ?by=auto|cvodes|fd? ?step=H? ?name=NAME? ?out=-|PATH? ?rtol=R? ?atol=A? ?method=bdf|bs23?",
	  "Computes how each signal responds to each parameter (default the four friction "
	  "parameters fs fd d cr; the names of calibrate) over time, as p dy/dp, the change of the "
	  "signal per relative change of the parameter, in the signal's unit. With record= it uses "
	  "the record's times and mapped signals, otherwise signals= (default v of each shroud) "
	  "every dt (default 1e-4 s) over duration (default 1 s), from rest. The derivative comes "
	  "from CVODES forward sensitivities, one run for all parameters (by=cvodes, the default for "
	  "the parameters of law (31) and state signals such as v2), or from central differences of "
	  "two simulations per parameter at p e^h and p e^-h (by=fd), h = step (default 0.01). "
	  "Prints sens_rms and "
	  "sens_peak of each signal and parameter as name: value lines, keeps the curves as the "
	  "run NAME (default sens) with signals dSIG_dPARAM for plot and table, writes them with "
	  "out=, and returns NAME. The model keeps its parameters.\n\n"
	  "  sensitivity duration=0.3 signals=v2\n"
	  "  plot run=sens signals={dv2_dfd dv2_dcr}",
	  sh_keys_sensitivity },
	{ NULL }
};
