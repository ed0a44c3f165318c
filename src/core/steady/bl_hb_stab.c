/* bl_hb_stab.c: the choice between the two stability methods of a
 * harmonic-balance solution, Hill's (bl_hb_hill.c) and the monodromy's
 * (bl_hb_mono.c), by their estimated cost on this problem.
 *
 * Hill: a dense eigenproblem (dgeev with eigenvectors) of order
 * N = 2 (2H+1) n, time c_H N^3 and memory bl_hb_floquet_bytes.
 * Monodromy: one period with 2n sensitivities, time about S (2n + 1)
 * (a + b n) for S BDF steps a period, a + b n the cost of one column over
 * one step (sparse solves: linear in n), S growing with n (more stiff
 * modes).
 * The constants were measured on this machine (2 cores, OpenBLAS) on the
 * couple at task-1 conditions, 131.65 Hz, H = 9: Hill 0.89 s for N = 1178
 * (n = 31), 0.06 s for N = 418 (n = 11, reduce=2); the monodromy 7692
 * steps, 4.8 s (n = 31), 4077 steps, 0.49 s (n = 11); on 4 blades (n = 63,
 * the machine loaded: 5 jobs on 2 cores) Hill 19.1 s (48.7 s at load 8),
 * the monodromy 51 s (66 s; 16582 steps). By this model Hill is the faster
 * wherever it fits in memory (its N^3 has a smaller constant than the
 * monodromy's n^3, the steps growing with n):
 * auto takes the monodromy where Hill does not fit (n > 290 at H = 9).
 * The constants set only which method is chosen, never a result: both
 * are sound. */
#include <math.h>
#include "steady/bl_hb_priv.h"

#define HILL_C 5.4e-10          /* s per N^3 of dgeev with eigenvectors */
#define MONO_S0 2000.0          /* BDF steps a period: S0 + S1 n (measured 4077, */
#define MONO_S1 230.0           /* 7692, 16582 steps at n = 11, 31, 63) */
#define MONO_A 2.1e-6           /* s per column and step, fixed part */
#define MONO_B 2.5e-7           /* s per column, step and dof */

double bl_hb_stability_cost(const bl_hb *hb, bl_hb_stab_method m)
{
	double n = (double)hb->n, N = 2.0 * hb->ncomp * n;
	if (m == BL_HB_STAB_HILL)
		return bl_hb_floquet_bytes(hb->sys, hb->H) > BL_HB_MAX_BYTES ? INFINITY : HILL_C * N * N * N;
	if (m == BL_HB_STAB_MONO)
		return (MONO_S0 + MONO_S1 * n) * (2 * n + 1) * (MONO_A + MONO_B * n);
	if (m == BL_HB_STAB_AUTO)
		return bl_hb_stability_cost(hb, bl_hb_stability_choice(hb));
	return 0;
}

bl_hb_stab_method bl_hb_stability_choice(const bl_hb *hb)
{
	double h = bl_hb_stability_cost(hb, BL_HB_STAB_HILL), m = bl_hb_stability_cost(hb, BL_HB_STAB_MONO);
	return h <= m ? BL_HB_STAB_HILL : BL_HB_STAB_MONO;
}

const char *bl_hb_stab_name(bl_hb_stab_method m)
{
	static const char *const nm[] = { "auto", "hill", "monodromy", "no" };
	return m >= BL_HB_STAB_AUTO && m <= BL_HB_STAB_NO ? nm[m] : "?";
}

int bl_hb_stability(bl_hb *hb, bl_hb_stab_method m, const double *x, int want_mult, bl_hb_floquet_res *r,
		    bl_err *e)
{
	if (m == BL_HB_STAB_AUTO)
		m = bl_hb_stability_choice(hb);
	if (m == BL_HB_STAB_HILL)
		return bl_hb_floquet(hb, x, want_mult, r, e);
	if (m == BL_HB_STAB_MONO)
		return bl_hb_monodromy(hb, x, want_mult, r, e);
	return bl_fail(e, "stability method %d: expected auto, hill or monodromy", (int)m);
}
