/* sh_bl_commands.c: the table of domain commands and their help texts. The
 * synopsis and help here are the single source of `help CMD`, completion and
 * the COMMANDS section of bladesh(7). */
#include "sh_bl.h"
#include "sh_commands.h"

#include <stdlib.h>

const lfi_cmddef sh_bl_commands[] = {
	{ "reference", sh_cmd_reference, NULL, NULL, "reference ?blades=N? ?ring=BOOL? ?elements=N?",
	  "Makes the current model the reference parameter set of bladesh (the model and this set: bladesh-model(7)): steel blades of 0.2 m, "
	  "5 equal elements of a 0.04 m x 0.01 m section at root radius 0.25 m, the reference shroud "
	  "(131.65 Hz), a friction element between each pair of neighbours with law (31) f_s = 0.6, "
	  "f_d = 0.3, d = 2 s/m, c_r = 1e-3 m/s, damping ratio 0.005, pitch 6 degrees, at rest and "
	  "without excitation. It also defines the library objects steel (material), ref (section, "
	  "shroud and blade).\n\n"
	  "blades= is the number of blades (default 2, the paper's couple); ring=yes closes them into "
	  "a ring with one friction element more; elements= sets the elements per blade.\n\n"
	  "  reference blades=60 ring=yes elements=20",
	  sh_keys_reference },
	{ "material", sh_cmd_material, NULL, NULL, "material NAME E=PA rho=KG/M3 ?nu=NU? ?G=PA?",
	  "Defines a material: Young's modulus E, density rho, Poisson ratio nu (default 0.3) and the "
	  "shear modulus G (default E / (2 (1 + nu))). Returns NAME.",
	  sh_keys_material },
	{ "section", sh_cmd_section, NULL, NULL, "section NAME b=M h=M | section NAME A=M2 Jz=M4 Jeta=M4 Jk=M4",
	  "Defines a cross-section, either a rectangle of width b (along z) and height h (along y, "
	  "the bending direction), whose A, J_z = b h^3/12, J_eta = h b^3/12 and Saint-Venant torsion "
	  "constant J_k are computed, or by its values directly. J_p = J_z + J_eta. Returns NAME.",
	  sh_keys_section },
	{ "shroud", sh_cmd_shroud, NULL, NULL, "shroud NAME mass=KG Ixi=KGM2 Ieta=KGM2 Izeta=KGM2",
	  "Defines a rigid shroud: mass m_s and moments of inertia about the blade axis x (I_xi), "
	  "about y (I_eta) and about z (I_zeta). The last node of a blade is the shroud's centre of "
	  "gravity. Returns NAME.",
	  sh_keys_shroud },
	{ "blade", sh_cmd_blade, NULL, NULL,
	  "blade NAME material=NAME (section=NAME | sections=LIST) (length=M | lengths=LIST) ?elements=N? ?root_radius=M? ?shroud=NAME? ?mass_matrix=consistent|lumped?",
	  "Defines a blade: a straight beam clamped at root_radius (default 0), meshed with elements "
	  "beam elements (default 5) of equal length length/elements, or of the lengths listed. "
	  "sections= lists one section per element, for a tapered blade. shroud= names the tip shroud "
	  "(default none). mass_matrix=lumped concentrates the mass in the nodes instead of the "
	  "consistent mass matrix. The values of the material, sections and shroud are copied. "
	  "Returns NAME.\n\n"
	  "  blade tapered material=steel sections={s1 s2 s3} length=0.2 shroud=ref",
	  sh_keys_blade },
	{ "row", sh_cmd_row, NULL, NULL, "row blades=NAMES ?count=N? ?pitch_deg=DEG?",
	  "Makes the current model a row of count blades (default: as many as named; count=1 is one blade alone, such as a lumped oscillator on its own, and has no friction element), "
	  "taken in turn from the list of blade names, with a friction element between each pair of "
	  "neighbours (kept from the model before, or the reference element). pitch_deg is the "
	  "angle between neighbouring blades (default 6). Speed, damping and excitation are kept.",
	  sh_keys_row },
	{ "ring", sh_cmd_row, NULL, NULL, "ring blades=NAMES ?count=N? ?pitch_deg=DEG?",
	  "As row, but closed: blade count is the neighbour of blade 1, and there are count friction "
	  "elements. A whole disk of 60 blades at a pitch of 6 degrees is 'ring blades=ref count=60'.",
	  sh_keys_row },
	{ "friction-element", sh_cmd_friction_element, NULL, NULL,
	  "friction-element ?element=K|all? ?mass=KG? ?stiffness=N/M? ?radius=M? ?beta_deg=DEG? ?delta_deg=DEG? ?arm_a=M? ?arm_b=M? ?pull=N? | friction-element none",
	  "Sets the parameters of the friction elements (all, or element K; element K lies between "
	  "blades K and K+1): mass m_e, stiffness k_e of the spring to each shroud, radius r_e of its "
	  "centre, wedge angles beta and delta, contact arms r_A and r_B, static pull F_p. Keys not "
	  "given keep their values. The normal forces are N_A = F_C cos(beta+delta)/sin(beta) and "
	  "N_B = F_C cos(delta)/sin(beta) with F_C = F_p + m_e r_e omega0^2. 'friction-element none' "
	  "removes every friction element.",
	  sh_keys_friction_element },
	{ "friction", sh_cmd_friction, NULL, NULL,
	  "friction ?law=paper|tanh|coulomb|none? ?element=K|all? ?fs=F? ?fd=F? ?d=S/M? ?cr=M/S? ?f=F? ?ceps=M/S? ?eps=M/S?",
	  "Sets the friction law at both contacts of the friction elements (all, or element K). "
	  "law=paper is the paper's law (31): mu = [f_d + (f_s - f_d) exp(-d |c|)] sign(c) beyond the "
	  "critical slip velocity c_r, and a straight line through 0 within it (micro-slip); keys not "
	  "given keep their values. law=tanh is mu = f tanh(c / c_eps) (default f = f_d, c_eps = c_r). "
	  "law=coulomb is Coulomb's law regularized by a straight line within eps. law=none is no "
	  "friction (the paper's 'without element': mass and springs stay).",
	  sh_keys_friction },
	{ "damping", sh_cmd_damping, NULL, NULL, "damping ratio=Z | damping alpha=A beta=B | damping none",
	  "Sets the proportional damping B = alpha M + beta K_s of every blade, either from one damping "
	  "ratio Z of the two lowest bending modes of the blade at rest, or from alpha (1/s) and beta "
	  "(s) directly.",
	  sh_keys_damping },
	{ "speed", sh_cmd_speed, NULL, NULL, "speed rpm=N",
	  "Sets the disk speed. It brings centrifugal stiffening, spin softening, the gyroscopic "
	  "coupling and the centrifugal pull of the friction elements.",
	  sh_keys_speed },
	{ "lumped", sh_cmd_lumped, NULL, NULL, "lumped NAME mass=KG stiffness=N/M ?damping=NS/M?",
	  "Defines a blade that is a lumped oscillator: one dof v, mass m, a spring k and a damper c "
	  "to its base (the root). row and ring take it like a beam blade: the friction elements' "
	  "springs k_e and contacts act on its v, and as it has no twist the contacts' arm terms "
	  "drop. Its damping is its own c: the model's damping (ratio=, alpha=, beta=) is for beam "
	  "blades and adds nothing to it; speed brings it no centrifugal or gyroscopic terms. Its "
	  "signals are vB and vdotB (no psi, phi or nodes); modes calls its mode bending (a "
	  "translation along y); reduce= refuses it (nothing to reduce). Returns NAME.\n\n"
	  "  lumped frame mass=3.0799 stiffness=1191 damping=0.669; row blades=frame count=1",
	  sh_keys_lumped },
	{ "ground", sh_cmd_ground, NULL, NULL,
	  "ground ?blade=B|all? normal=N ?arm=M? ?kt=N/M? ?law=paper|tanh|coulomb|none? ?fs=F? ?fd=F? ?d=S/M? ?cr=M/S? ?f=F? ?ceps=M/S? ?eps=M/S? | ground none ?blade=B|all?",
	  "Adds (or changes) a friction contact between a blade's shroud, or a lumped oscillator, and "
	  "the ground, fixed, under the normal load N (newtons): the slip velocity is the absolute "
	  "velocity v' of the shroud (plus r phi' with arm= r on a beam blade), and the friction force "
	  "N mu(c) opposes it, with any law of the friction command (same keys, same defaults: "
	  "law=paper is law (31)). kt= > 0 makes the contact elastic (F_t = k_t z with a bristle that "
	  "sticks below the law's friction limit, as the contact-stiffness extension). Keys not given "
	  "keep their values; a new contact needs normal=. Signals slipGB ftGB nGB (B the blade); its "
	  "dissipation is in fric of the energy balance; hbm takes it if kt = 0. 'ground none' "
	  "removes the contacts (of blade B). row and ring make new blades without ground contacts.\n\n"
	  "  ground blade=1 normal=2 law=coulomb f=0.3 eps=1e-4",
	  sh_keys_ground },
	{ "excite", sh_cmd_excite, NULL, NULL,
	  "excite harmonic amplitude=N frequency=HZ ?phase_deg=DEG? ?off=S? | excite pulses amplitude=N period=S width=S ?delay=S? ?off=S? | excite table file=PATH ?blade=B? ?off=S? | excite base amplitude=M frequency=HZ | excite base ?record=R? column=C ?harmonics=H? | excite none",
	  "Sets the force along y on the shroud of every blade. harmonic: F0 sin(2 pi f t - j sigma) on "
	  "blade j+1, with sigma = 2 pi f pitch / omega0 from a magnet fixed in space, or phase_deg= "
	  "given. pulses: rectangular pulses of height F0 and width tau every period, on for t in "
	  "[k T, k T + tau), delayed by pitch / omega0 on each next blade (or by delay=). table: "
	  "rows 't F' read from a file (linear interpolation, 0 outside), on every blade or on blade "
	  "B. off= switches the force off at that time (free decay). The integrator stops and "
	  "restarts at every pulse edge, at every row of a table and at the switch-off.\n\n"
	  "base: the base (root) of every blade, which must all be lumped oscillators (lumped), moves "
	  "by a prescribed displacement u(t); the oscillator's spring and damper pull it with k u + c u', "
	  "and v stays its absolute displacement (the signal baseB is u, basedotB u'); the energy balance counts the work of k u + c u' on v' as work, and forceB is that force. With amplitude=U "
	  "(m) and frequency=F, u = U sin(2 pi F t): exactly a harmonic force of amplitude "
	  "U sqrt(k^2 + (c 2 pi F)^2), so hbm takes it (frc does not: the force's amplitude would have "
	  "to follow the frequency). With column=C of a record (record=R, default the latest), u is "
	  "the least-squares fit a0 + sum_h a_h cos(h w t) + b_h sin(h w t) of that column, h = 1 ... "
	  "harmonics= (default 3), w refined around the largest FFT peak by minimizing the fit's "
	  "residual; u' is the fit's exact derivative. A measured displacement is noisy: "
	  "differencing it would amplify the noise by about w (and more at high frequency), while the "
	  "fit keeps only the drive and its harmonics. The drive frequency, each harmonic and the rms "
	  "residual relative to the rms of u (the noise removed) are reported on stderr. The record "
	  "must hold at least 2 drive periods and 4 samples per coefficient. A base excitation "
	  "replaces a force excitation and the other way round.\n\n"
	  "  lumped frame mass=3.0799 stiffness=1191 damping=0.669; row blades=frame count=1\n"
	  "  excite base amplitude=0.01 frequency=1",
	  sh_keys_excite },
	{ "show", sh_cmd_show, NULL, NULL, "show",
	  "Prints what is defined, as name: value lines: the library (materials, sections, shrouds, "
	  "blades, runs) and the current model, then what its assembly makes of it: the normal force "
	  "of each contact (normal_force_A1_N, from the pull and the speed; 0 means that contact's "
	  "friction does nothing) and the inter-blade phase of a harmonic excitation (the magnet's 2 pi "
	  "f dtheta / omega0, the given phase_deg=, or 0 at rest) or the delay of pulses.",
	  NULL },
	{ "reset", sh_cmd_reset, NULL, NULL, "reset",
	  "Forgets every definition, the current model and every run.",
	  NULL },
	{ "signals", sh_cmd_signals, NULL, NULL, "signals",
	  "Lists the signals of the current model that run can record, with their units: vB psiB "
	  "phiB (the shroud of blade B), vsB (what its sensor reads, v + e phi with the sensor-offset "
	  "extension), vB_N (node N of blade B), vdotB and the other velocities, "
	  "veK (friction element K), slipAK slipBK ftAK ftBK nAK nBK (slip velocity, friction force "
	  "and normal force at contacts A and B of element K), forceB (excitation of blade B), and "
	  "the energies ekin epot work visc fric balance.",
	  NULL },
	{ "modes", sh_cmd_modes, NULL, NULL, "modes ?count=N? ?scope=blade|assembly? ?gyroscopic=BOOL? ?rpm=N? ?out=-|none|PATH? ?shapes=PATH?",
	  "Modal analysis with friction off (the springs k_e stay): writes a table of the lowest count "
	  "modes (default 6) with frequency, modal damping ratio, type (where the kinetic energy is: "
	  "element when more than half is in the friction elements' v_e, the element moving on its "
	  "springs; else bending when more than half is in v and psi, else torsion) and the bending "
	  "share, to standard output (default), "
	  "to a file, or nowhere with out=none, and returns a list of {frequency type} pairs, "
	  "frequencies in Hz. scope=blade analyses blade 1 alone. At speed the gyroscopic coupling is "
	  "included unless gyroscopic=no. rpm= analyses at another speed than the model's. A mode that "
	  "diverges at speed (spin softening beyond the stiffness) comes first with a negative "
	  "frequency, -(its growth rate)/2pi, and a warning on standard error. shapes= "
	  "writes the mode shapes of blade 1 along the blade (x from the root, 8 points per element "
	  "from the element's shape functions): v of each bending mode, phi of each torsion mode, "
	  "scaled so that the largest value is 1.\n\n"
	  "  set f1 [lindex [lindex [modes scope=blade out=none] 0] 0]",
	  sh_keys_modes },
	{ "campbell", sh_cmd_campbell, NULL, NULL, "campbell rpm=LIST ?count=N? ?scope=blade|assembly?",
	  "Prints the Campbell table: the lowest count frequencies (default 4) at each speed of the "
	  "list.\n\n"
	  "  campbell rpm=[range 0 400 50] scope=blade",
	  sh_keys_campbell },
	{ "run", sh_cmd_run, NULL, NULL,
	  "run ?name=NAME? ?duration=S? ?method=bdf|bs23? ?rtol=R? ?atol=A? ?dt=S? ?events=BOOL? ?record=LIST? ?out=none|-|PATH? ?max_steps=N? ?quiet=BOOL? ?reduce=K? ?init=RUN? ?steady=TOL? ?period=S?",
	  "Integrates the current model from rest over duration seconds (default 1) and records the "
	  "signals of record= (see signals; default v of each shroud and each slip velocity) every dt "
	  "seconds (default 1e-4) from the solver's interpolant. method=bdf (default) is CVODES' "
	  "variable-order BDF with Newton and a sparse KLU solve; method=bs23 is the explicit "
	  "Bogacki-Shampine 3(2) pair of the paper's ode23. rtol and atol are the tolerances. "
	  "events=yes restarts the solver where a slip velocity crosses a kink of the friction law. "
	  "The run is kept under NAME (default run1, run2, ...) for table, stat, stats and plot, and is "
	  "written as columns to standard output with out=- or to a file with out=PATH (atomically). "
	  "Solver statistics go to standard error (unless quiet=yes) and are kept for 'runs'. A solver "
	  "failure is an error that names the time, the reason and the worst state component "
	  "(as its signal, e.g. psidot1_4); so is a diverging run, with a displacement or rotation "
	  "beyond 1e3 m or rad, and max_steps= (default 1e8) reached. The samples up to it are kept. "
	  "Ctrl-C stops the run and keeps what was computed.\n\n"
	  "reduce=K integrates a Craig-Bampton reduction of the model instead: each blade keeps its "
	  "shroud node physical and its K lowest fixed-interface modes (K = 0 is static "
	  "condensation); friction elements are untouched. With K = 6 the lowest frequencies "
	  "of the reference couple agree to 1e-4 and a run is several times faster; interior "
	  "signals such as v2_3 are recovered through the reduction basis.\n\n"
	  "init=RUN starts from RUN's final state (q and q' at its last time) instead of rest, and "
	  "goes on from RUN's time, so the t column continues and harmonic forces and pulse trains "
	  "stay in phase: run a duration=0.2 then run b init=a duration=0.2 ends where one run of "
	  "0.4 s does. RUN must be of the same model and the same reduce= (a reduced run keeps the "
	  "state of its reduced system); another size is refused. Every run keeps its final state, "
	  "except a failed one. An hbm solution that keeps its state (its t = 0 of the period) can "
	  "be continued the same way, from t = 0.\n\n"
	  "steady=TOL integrates period by period, with the period T = 1/f of the harmonic "
	  "excitation, the pulse period, or period=S, and stops at the end of the first period at "
	  "which the peak |x| of the first signal of record= over a period has changed by less than "
	  "TOL (relative) from the period before, ten periods in a row; duration= is then the limit "
	  "(default 10 s), and reaching it is an error that gives the last change (the samples are "
	  "kept). The periods taken and the last change go to standard error. The distance left to "
	  "the steady state is about TOL times the decay time in periods (some 30 periods on the "
	  "couple): steady=1e-5 gives the couple's peak within about 0.1 %. The peak of the last "
	  "period: stat peak signal=v2 last=T.\n\n"
	  "  run name=fast duration=1 method=bs23 reduce=6 record={v2 slipB1}\n"
	  "  run name=a duration=0.5; run name=b init=a steady=1e-5 record={v2}",
	  sh_keys_run },
	{ "table", sh_cmd_table, NULL, NULL, "table ?run=NAME? ?signals=LIST? ?from=S? ?to=S? ?out=-|PATH?",
	  "Writes recorded signals of a run (default the latest) as columns under a '#' header naming "
	  "each column and its unit, to standard output (default) or atomically to a file.",
	  sh_keys_table },
	{ "stat", sh_cmd_stat, NULL, NULL, "stat peak|max|min|mean|rms|ptp|tpeak ?run=NAME? signal=NAME ?from=S? ?to=S?",
	  "Returns one statistic of a recorded signal over the window [from, to]: peak is the largest "
	  "absolute value, ptp the peak-to-peak range, tpeak the time of the peak. last=S takes the last S seconds of the run, such as its last period.\n\n"
	  "  puts \"peak_v2_m: [stat peak signal=v2 from=0.8]\"",
	  sh_keys_stat },
	{ "stats", sh_cmd_stats, NULL, NULL, "stats ?run=NAME? signal=NAME ?from=S? ?to=S?",
	  "Prints every statistic of stat as name: value lines, such as peak_v2_m: 0.0012.",
	  sh_keys_stat },
	{ "plot", sh_cmd_plot, NULL, NULL,
	  "plot ?run=NAMES? ?signals=LIST? ?x=SIGNAL? ?from=S? ?to=S? ?png=PATH? ?size=WxH? ?title=TEXT? ?script=PATH?",
	  "Plots recorded signals against time (or, with x=, against another recorded signal) with gnuplot: in a window when there is a display, as "
	  "text on standard error at a terminal without one, or into a PNG picture with png= "
	  "(written under a temporary name and renamed when complete). Several runs overlay. "
	  "Signals in a second unit use the right axis; three units or more get one panel each, "
	  "stacked. One colour per signal, one dash per run; ticks in engineering notation with SI "
	  "prefixes (25u is 25e-6 of the axis's unit); a constant signal gets a range around its "
	  "value; the title says what was run unless title= gives one. script= also keeps the "
	  "gnuplot script, which holds its data. Without gnuplot, plot says so and writes that "
	  "script (to bladesh-plot.gp unless script= names a file). x=slipB1 signals=ftB1 draws "
	  "the friction characteristic of contact B (force against slip velocity); the force "
	  "against a displacement, x=v2 signals=ftB1, is the hysteresis loop whose area is the "
	  "energy dissipated per cycle. An frc curve is drawn against its parameter (f/Hz, "
	  "pull/N, ...), unstable points dashed.\n\n"
	  "  plot run={d2 d50} signals=v2 from=0.9 png=v2.png\n"
	  "  plot x=slipB1 signals=ftB1 from=0.9",
	  sh_keys_plot },
	{ "runs", sh_cmd_runs, NULL, NULL, "runs",
	  "Lists the recorded runs: name, method, status, end time, samples, steps, wall time and "
	  "signals.",
	  NULL },
	{ NULL }
};
