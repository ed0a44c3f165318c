/* bl_nvec.c: compiled kernels for the serial N_Vector operations that the
 * steppers spend their time in, installed over the library's own.
 *
 * Why: the SUNDIALS 6.4 packages of Debian 12 (libsundials-cvodes,
 * -arkode) are built without optimisation (their loops keep the index and
 * the pointers on the stack), and on the couple the vector operations of
 * CVODES and ERKStep took about 60 % of each step's instructions, more
 * than the right-hand side and the Newton solves together (callgrind,
 * README performance). The kernels below compute the same expressions in
 * the same order as nvector_serial.c (z = a x + b y, with its cases
 * z = a (x + y) for a = b and a (x - y) for a = -b; sums from the first
 * entry on), so a run gives the same numbers to the last bit but for the
 * sign of a zero; they replace only operations present in the table.
 * Clones copy the table (N_VCloneEmpty), so every vector a stepper
 * derives from one passed through bli_nvec_fast gets them too.
 *
 * The fused and vector-array operations stay unset: SUNDIALS' generic
 * fallbacks for them call the elementary kernels below (a one-pass linear
 * combination, tried, cost more: its inner loop over the vectors).
 */
#include "solve/bl_ode.h"
#include <nvector/nvector_serial.h>
#include <math.h>

#define LEN(v) NV_LENGTH_S(v)
#define DAT(v) NV_DATA_S(v)

/* pairs of doubles, any 8-byte alignment (GCC vector extension), read and
 * written over double arrays: may_alias says so to the optimiser */
typedef double bli_v2u __attribute__((vector_size(16), aligned(8), may_alias));
#define V2(p) (*(bli_v2u *)(p))
#define CV2(p) (*(const bli_v2u *)(p))

/* z = a x + b y, as a (x + y) for a = b and a (x - y) for a = -b; by pairs */
static void lin_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z)
{
	sunindextype n = LEN(z), m = n & ~(sunindextype)1, i;
	const sunrealtype *xd = DAT(x), *yd = DAT(y);
	sunrealtype *zd = DAT(z);
	bli_v2u va = { a, a }, vb = { b, b };
	if (a == b) {
		for (i = 0; i < m; i += 2) V2(zd + i) = va * (CV2(xd + i) + CV2(yd + i));
		for (; i < n; i++) zd[i] = a * (xd[i] + yd[i]);
	} else if (a == -b) {
		for (i = 0; i < m; i += 2) V2(zd + i) = va * (CV2(xd + i) - CV2(yd + i));
		for (; i < n; i++) zd[i] = a * (xd[i] - yd[i]);
	} else {
		for (i = 0; i < m; i += 2) V2(zd + i) = va * CV2(xd + i) + vb * CV2(yd + i);
		for (; i < n; i++) zd[i] = a * xd[i] + b * yd[i];
	}
}

static void vconst(sunrealtype c, N_Vector z)
{
	sunrealtype *zd = DAT(z);
	for (sunindextype i = 0; i < LEN(z); i++) zd[i] = c;
}

static void prod(N_Vector x, N_Vector y, N_Vector z)
{
	const sunrealtype *xd = DAT(x), *yd = DAT(y);
	sunrealtype *zd = DAT(z);
	for (sunindextype i = 0; i < LEN(z); i++) zd[i] = xd[i] * yd[i];
}

static void vdiv(N_Vector x, N_Vector y, N_Vector z)
{
	const sunrealtype *xd = DAT(x), *yd = DAT(y);
	sunrealtype *zd = DAT(z);
	for (sunindextype i = 0; i < LEN(z); i++) zd[i] = xd[i] / yd[i];
}

static void scale(sunrealtype c, N_Vector x, N_Vector z)
{
	sunindextype n = LEN(z), m = n & ~(sunindextype)1, i;
	const sunrealtype *xd = DAT(x);
	sunrealtype *zd = DAT(z);
	bli_v2u vc = { c, c };
	for (i = 0; i < m; i += 2) V2(zd + i) = vc * CV2(xd + i);
	for (; i < n; i++) zd[i] = c * xd[i];
}

static void vabs(N_Vector x, N_Vector z)
{
	const sunrealtype *xd = DAT(x);
	sunrealtype *zd = DAT(z);
	for (sunindextype i = 0; i < LEN(z); i++) zd[i] = fabs(xd[i]);
}

static void inv(N_Vector x, N_Vector z)
{
	const sunrealtype *xd = DAT(x);
	sunrealtype *zd = DAT(z);
	for (sunindextype i = 0; i < LEN(z); i++) zd[i] = 1.0 / xd[i];
}

static void add_const(N_Vector x, sunrealtype b, N_Vector z)
{
	const sunrealtype *xd = DAT(x);
	sunrealtype *zd = DAT(z);
	for (sunindextype i = 0; i < LEN(z); i++) zd[i] = xd[i] + b;
}

static sunrealtype dot(N_Vector x, N_Vector y)
{
	const sunrealtype *xd = DAT(x), *yd = DAT(y);
	sunrealtype s = 0.0;
	for (sunindextype i = 0; i < LEN(x); i++) s += xd[i] * yd[i];
	return s;
}

static sunrealtype max_norm(N_Vector x)
{
	const sunrealtype *xd = DAT(x);
	sunrealtype m = 0.0;
	for (sunindextype i = 0; i < LEN(x); i++)
		if (fabs(xd[i]) > m) m = fabs(xd[i]);
	return m;
}

static sunrealtype wsqr_sum(N_Vector x, N_Vector w)
{
	const sunrealtype *xd = DAT(x), *wd = DAT(w);
	sunrealtype s = 0.0;
	for (sunindextype i = 0; i < LEN(x); i++) {
		sunrealtype p = xd[i] * wd[i];
		s += p * p;
	}
	return s;
}

static sunrealtype wrms_norm(N_Vector x, N_Vector w)
{
	return sqrt(wsqr_sum(x, w) / (sunrealtype)LEN(x));
}

/* installs k over op if the table has op */
#define SET(op, k) do { if (v->ops->op) v->ops->op = (k); } while (0)

void bli_nvec_fast(N_Vector v)
{
	if (!v || !v->ops || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
		return;
	SET(nvlinearsum, lin_sum);
	SET(nvconst, vconst);
	SET(nvprod, prod);
	SET(nvdiv, vdiv);
	SET(nvscale, scale);
	SET(nvabs, vabs);
	SET(nvinv, inv);
	SET(nvaddconst, add_const);
	SET(nvdotprod, dot);
	SET(nvdotprodlocal, dot);
	SET(nvmaxnorm, max_norm);
	SET(nvmaxnormlocal, max_norm);
	SET(nvwrmsnorm, wrms_norm);
	SET(nvwsqrsumlocal, wsqr_sum);
}
