/* bl_reduce.c: Craig-Bampton reduction of each blade (the mathematics is in
 * bl_reduce.h). Per blade: dense blocks of M, K, B, G from the full CSC,
 * fixed-interface modes by bl_eig_sym, constraint modes by LU (dgesv), the
 * congruences T^T X T; then the reduced system assembled from the blade
 * blocks and the untouched entries between shroud and element dofs. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "model/bl_fem.h"
#include "bl_reduce.h"

extern void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv,
		   double *b, const int *ldb, int *info);

#define NBND 3  /* boundary dofs of a blade: shroud v, psi, phi */

typedef struct blr_blade {
	int64_t first;  /* first full dof */
	int nd;         /* full dofs of the blade (3 nnodes) */
	int ni, k;      /* interior dofs, modes kept */
	int ib[NBND];   /* local indices of the boundary dofs v, psi, phi */
	int *iint;      /* local indices of the interior dofs (ni) */
	int64_t rfirst; /* reduced index of the first modal coordinate */
	double *R;      /* ni x (k + NBND), column-major: q_int = R z */
	double *P;      /* k x ni, column-major: Phi^T M_ii (eta from q_int) */
	double *freq;   /* ni fixed-interface frequencies, Hz */
} blr_blade;

struct bl_reduction {
	bl_system *sys;
	int64_t nfull;
	int64_t *map;   /* full dof -> reduced dof, -1 for interior dofs */
	int nblades;
	blr_blade *b;
};

void bl_reduction_free(bl_reduction *r)
{
	if (!r)
		return;
	for (int k = 0; r->b && k < r->nblades; k++) {
		free(r->b[k].iint);
		free(r->b[k].R);
		free(r->b[k].P);
		free(r->b[k].freq);
	}
	free(r->b);
	free(r->map);
	bl_system_free(r->sys);
	free(r);
}

/* ---- checks ---- */

/* owner[d]: blade holding full dof d, or -1. */
static int owners(const bl_system *s, int *owner, bl_err *e)
{
	for (int64_t d = 0; d < s->n; d++)
		owner[d] = -1;
	for (int b = 0; b < s->nblades; b++) {
		const bl_blade_dofs *bd = &s->blades[b];
		if (bd->shroud_psi < 0)
			return bl_fail(e, "reduce: blade %d is a lumped oscillator (one dof, v): it has no interior dofs "
				       "to reduce; run without reduce=", b + 1);
		int64_t f = bd->first, l = f + 3 * (int64_t)bd->nnodes;
		if (bd->nnodes < 1 || f < 0 || l > s->n)
			return bl_fail(e, "reduce: blade %d: dofs %lld .. %lld outside the system",
				       b + 1, (long long)f, (long long)l - 1);
		if (b > 0 && f < s->blades[b - 1].first)
			return bl_fail(e, "reduce: blade %d comes before blade %d", b + 1, b);
		if (bd->shroud_v != l - 3 || bd->shroud_psi != l - 2 || bd->shroud_phi != l - 1)
			return bl_fail(e, "reduce: blade %d: the shroud is not its last node", b + 1);
		for (int64_t d = f; d < l; d++) {
			if (owner[d] >= 0)
				return bl_fail(e, "reduce: blades %d and %d overlap", owner[d] + 1, b + 1);
			owner[d] = b;
		}
	}
	return 0;
}

/* Interior dof: in a blade, not in its shroud node. */
static int interior(const bl_system *s, const int *owner, int64_t d)
{
	return d >= 0 && owner[d] >= 0 && d < s->blades[owner[d]].shroud_v;
}

/* No matrix entry between an interior dof and a dof outside its blade. */
static int check_coupling(const bl_system *s, const bl_csc *A, const char *name, const int *owner,
			  bl_err *e)
{
	if (!A)
		return 0;
	for (int64_t j = 0; j < A->n; j++)
		for (int64_t p = A->p[j]; p < A->p[j + 1]; p++) {
			int64_t i = A->i[p];
			if (owner[i] == owner[j] || A->x[p] == 0.0)
				continue;
			if (interior(s, owner, i) || interior(s, owner, j))
				return bl_fail(e, "reduce: %s couples interior dof %lld to dof %lld "
					       "outside its blade", name,
					       (long long)(interior(s, owner, i) ? i : j),
					       (long long)(interior(s, owner, i) ? j : i));
		}
	return 0;
}

static int check_system(const bl_system *s, const int *owner, bl_err *e)
{
	const bl_csc *A[4] = { s->M, s->K, s->B, s->G };
	const char *nm[4] = { "M", "K", "B", "G" };
	for (int k = 0; k < 4; k++) {
		if (A[k] && (A[k]->m != s->n || A[k]->n != s->n))
			return bl_fail(e, "reduce: %s is not %lld x %lld", nm[k], (long long)s->n,
				       (long long)s->n);
		if (check_coupling(s, A[k], nm[k], owner, e))
			return -1;
	}
	for (int c = 0; c < s->ncontacts; c++) {
		const bl_contact *x = &s->contacts[c];
		if (interior(s, owner, x->dof_v) || interior(s, owner, x->dof_phi) ||
		    interior(s, owner, x->dof_e) || (x->kt > 0 && interior(s, owner, x->dof_z)))
			return bl_fail(e, "reduce: contact %d acts on an interior blade dof", c + 1);
	}
	for (int f = 0; f < s->nforces; f++)
		if (interior(s, owner, s->forces[f].dof))
			return bl_fail(e, "reduce: force %d acts on an interior blade dof", f + 1);
	return 0;
}

/* ---- one blade ---- */

/* X (nd x nd, column-major) = the blade's diagonal block of A. */
static void dense_block(const bl_csc *A, int64_t first, int nd, double *X)
{
	memset(X, 0, (size_t)nd * (size_t)nd * sizeof *X);
	if (!A)
		return;
	for (int c = 0; c < nd; c++)
		for (int64_t p = A->p[first + c]; p < A->p[first + c + 1]; p++) {
			int64_t i = A->i[p] - first;
			if (i >= 0 && i < nd)
				X[i + (size_t)c * nd] += A->x[p];
		}
}

/* Y (m x m) = T^T X T, T nd x m, X nd x nd, all column-major; W nd x m. */
static void congruence(int nd, int m, const double *T, const double *X, double *Y, double *W)
{
	for (int c = 0; c < m; c++)
		for (int i = 0; i < nd; i++) {
			double a = 0.0;
			for (int l = 0; l < nd; l++)
				a += X[i + (size_t)l * nd] * T[l + (size_t)c * nd];
			W[i + (size_t)c * nd] = a;
		}
	for (int c = 0; c < m; c++)
		for (int r = 0; r < m; r++) {
			double a = 0.0;
			for (int l = 0; l < nd; l++)
				a += T[l + (size_t)r * nd] * W[l + (size_t)c * nd];
			Y[r + (size_t)c * m] = a;
		}
}

/* Y = (Y + sign Y^T) / 2: removes the round-off asymmetry of a congruence
 * (sign +1 for M, K, B; -1 for the skew G). */
static void symmetrize(int m, double *Y, double sign)
{
	for (int c = 0; c < m; c++)
		for (int r = c; r < m; r++) {
			double a = 0.5 * (Y[r + (size_t)c * m] + sign * Y[c + (size_t)r * m]);
			Y[r + (size_t)c * m] = a;
			Y[c + (size_t)r * m] = sign * a;
		}
}

/* sub (ni x nc) = X rows rows[], columns cols[] (X nd x nd). */
static void gather(int nd, const double *X, const int *rows, int nr, const int *cols, int nc,
		   double *sub)
{
	for (int c = 0; c < nc; c++)
		for (int r = 0; r < nr; r++)
			sub[r + (size_t)c * nr] = X[rows[r] + (size_t)cols[c] * nd];
}

/* T (nd x m): interior rows [Phi Psi], boundary rows [0 I], where Phi are
 * the lowest k modes of K_ii phi = w^2 M_ii phi and K_ii Psi = -K_ib. Also
 * fills bl->R (the interior rows) and bl->freq. */
static int blade_basis(blr_blade *bl, const double *Mb, const double *Kb, double *T, bl_err *e)
{
	int ni = bl->ni, nd = bl->nd, k = bl->k, m = k + NBND, info = 0;
	if (ni == 0) { /* a one-element blade: only the shroud, T = I */
		memset(T, 0, (size_t)nd * (size_t)m * sizeof *T);
		for (int c = 0; c < NBND; c++)
			T[c + (size_t)c * nd] = 1.0;
		return 0;
	}
	if (bl_dense_check(ni, "reduce: blade interior", e))
		return -1;
	size_t nn = (size_t)ni * (size_t)ni;
	double *buf = malloc((3 * nn + (size_t)ni * (NBND + 1)) * sizeof *buf);
	int *ipiv = malloc((size_t)ni * sizeof *ipiv);
	if (!buf || !ipiv) {
		free(buf); free(ipiv);
		return bl_fail(e, "reduce: out of memory");
	}
	double *Kii = buf, *Mii = buf + nn, *V = buf + 2 * nn, *Psi = buf + 3 * nn;
	double *w = Psi + (size_t)ni * NBND;
	gather(nd, Kb, bl->iint, ni, bl->iint, ni, Kii);
	gather(nd, Mb, bl->iint, ni, bl->iint, ni, Mii);
	int rc = bl_eig_sym(ni, Kii, Mii, w, V, e);
	if (rc == 0) {
		gather(nd, Kb, bl->iint, ni, bl->ib, NBND, Psi);
		for (size_t q = 0; q < (size_t)ni * NBND; q++)
			Psi[q] = -Psi[q];
		gather(nd, Kb, bl->iint, ni, bl->iint, ni, Kii);
		int nrhs = NBND;
		dgesv_(&ni, &nrhs, Kii, &ni, ipiv, Psi, &ni, &info);
		if (info != 0)
			rc = bl_fail(e, "reduce: the blade clamped at root and shroud is singular "
				     "(LAPACK dgesv info %d)", info);
	}
	if (rc == 0) {
		for (int q = 0; q < ni; q++)
			bl->freq[q] = (w[q] >= 0 ? sqrt(w[q]) : -sqrt(-w[q])) / (2 * M_PI);
		for (int c = 0; c < k; c++)
			memcpy(bl->R + (size_t)c * ni, V + (size_t)c * ni, (size_t)ni * sizeof *V);
		memcpy(bl->R + (size_t)k * ni, Psi, (size_t)ni * NBND * sizeof *Psi);
		gather(nd, Mb, bl->iint, ni, bl->iint, ni, Mii);
		for (int c = 0; c < ni; c++)     /* P = Phi^T M_ii */
			for (int r = 0; r < k; r++) {
				double a = 0.0;
				for (int l = 0; l < ni; l++)
					a += V[l + (size_t)r * ni] * Mii[l + (size_t)c * ni];
				bl->P[r + (size_t)c * k] = a;
			}
		memset(T, 0, (size_t)nd * (size_t)m * sizeof *T);
		for (int c = 0; c < m; c++)
			for (int r = 0; r < ni; r++)
				T[bl->iint[r] + (size_t)c * nd] = bl->R[r + (size_t)c * ni];
		for (int c = 0; c < NBND; c++)
			T[bl->ib[c] + (size_t)(k + c) * nd] = 1.0;
	}
	free(buf);
	free(ipiv);
	return rc;
}

/* Adds the dense m x m block Y at reduced offset off to t (exact zeros left out). */
static int add_block(bl_triplet *t, int64_t off, int m, const double *Y)
{
	for (int c = 0; c < m; c++)
		for (int r = 0; r < m; r++) {
			double y = Y[r + (size_t)c * m];
			if (y != 0.0 && bl_triplet_add(t, off + r, off + c, y))
				return -1;
		}
	return 0;
}

/* Adds the entries of A that are not inside one blade, renumbered by map. */
static int add_outside(bl_triplet *t, const bl_csc *A, const int *owner, const int64_t *map)
{
	if (!A)
		return 0;
	for (int64_t j = 0; j < A->n; j++)
		for (int64_t p = A->p[j]; p < A->p[j + 1]; p++) {
			int64_t i = A->i[p];
			if ((owner[i] >= 0 && owner[i] == owner[j]) || A->x[p] == 0.0)
				continue;
			if (bl_triplet_add(t, map[i], map[j], A->x[p]))
				return -1;
		}
	return 0;
}

/* Projects blade b into the four reduced triplets. */
static int blade_reduce(const bl_system *s, blr_blade *bl, bl_triplet *tr[4], bl_err *e)
{
	const bl_csc *A[4] = { s->M, s->K, s->B, s->G };
	int nd = bl->nd, m = bl->k + NBND;
	size_t n2 = (size_t)nd * (size_t)nd;
	double *buf = malloc((4 * n2 + 2 * (size_t)nd * m + (size_t)m * m) * sizeof *buf);
	if (!buf)
		return bl_fail(e, "reduce: out of memory");
	double *X = buf, *T = buf + 4 * n2, *W = T + (size_t)nd * m, *Y = W + (size_t)nd * m;
	for (int q = 0; q < 4; q++)
		dense_block(A[q], bl->first, nd, X + q * n2);
	int rc = blade_basis(bl, X, X + n2, T, e);
	for (int q = 0; rc == 0 && q < 4; q++) {
		congruence(nd, m, T, X + q * n2, Y, W);
		symmetrize(m, Y, q == 3 ? -1.0 : 1.0);
		if (add_block(tr[q], bl->rfirst, m, Y))
			rc = bl_fail(e, "reduce: out of memory");
	}
	free(buf);
	return rc;
}

/* ---- the reduced system ---- */

/* Dof numbering: walks the full dofs in order; at a blade's first dof emits
 * its k modal coordinates and its shroud v, psi, phi; other dofs as they come. */
static int64_t numbering(const bl_system *s, const int *owner, bl_reduction *r)
{
	int64_t nr = 0;
	for (int64_t d = 0; d < s->n; d++)
		r->map[d] = -1;
	for (int64_t d = 0; d < s->n; d++) {
		if (owner[d] < 0) {
			r->map[d] = nr++;
			continue;
		}
		blr_blade *bl = &r->b[owner[d]];
		if (d != bl->first)
			continue;
		bl->rfirst = nr;
		nr += bl->k;
		for (int c = 0; c < NBND; c++)
			r->map[bl->first + bl->ib[c]] = nr++;
	}
	return nr;
}

static int blade_setup(const bl_system *s, int b, int nmodes, blr_blade *bl)
{
	bl->first = s->blades[b].first;
	bl->nd = 3 * s->blades[b].nnodes;
	bl->ni = bl->nd - NBND;
	bl->k = nmodes;   /* <= bl->ni: bl_reduce_check */
	for (int c = 0; c < NBND; c++)
		bl->ib[c] = bl->ni + c;
	bl->iint = malloc((size_t)(bl->ni > 0 ? bl->ni : 1) * sizeof *bl->iint);
	bl->R = malloc((size_t)(bl->ni > 0 ? bl->ni : 1) * (size_t)(bl->k + NBND) * sizeof *bl->R);
	bl->freq = malloc((size_t)(bl->ni > 0 ? bl->ni : 1) * sizeof *bl->freq);
	bl->P = malloc((size_t)(bl->ni > 0 ? bl->ni : 1) * (size_t)(bl->k > 0 ? bl->k : 1) * sizeof *bl->P);
	if (!bl->iint || !bl->R || !bl->freq || !bl->P)
		return -1;
	for (int q = 0; q < bl->ni; q++)
		bl->iint[q] = q;
	return 0;
}

/* Length of s->tabs: the furthest table entry any force points at. */
static size_t tabs_len(const bl_system *s)
{
	size_t len = 0;
	for (int f = 0; f < s->nforces; f++) {
		const bl_force *x = &s->forces[f];
		if (!s->tabs || x->ntab <= 0)
			continue;
		const double *p[2] = { x->tab_t, x->tab_f };
		for (int q = 0; q < 2; q++)
			if (p[q] >= s->tabs && (size_t)(p[q] - s->tabs) + (size_t)x->ntab > len)
				len = (size_t)(p[q] - s->tabs) + (size_t)x->ntab;
	}
	return len;
}

/* Copies the bookkeeping of s into rs with dofs renumbered by map. */
static int copy_meta(const bl_system *s, const bl_reduction *r, bl_system *rs)
{
	int nb = s->nblades, ne = s->nelements, nc = s->ncontacts, nf = s->nforces;
	size_t nt = tabs_len(s);
	rs->nblades = nb; rs->nelements = ne; rs->ncontacts = nc; rs->nforces = nf;
	rs->omega0 = s->omega0;
	rs->blades = calloc((size_t)(nb > 0 ? nb : 1), sizeof *rs->blades);
	rs->alpha = calloc((size_t)(nb > 0 ? nb : 1), sizeof *rs->alpha);
	rs->beta = calloc((size_t)(nb > 0 ? nb : 1), sizeof *rs->beta);
	rs->element_dof = calloc((size_t)(ne > 0 ? ne : 1), sizeof *rs->element_dof);
	rs->contacts = calloc((size_t)(nc > 0 ? nc : 1), sizeof *rs->contacts);
	rs->forces = calloc((size_t)(nf > 0 ? nf : 1), sizeof *rs->forces);
	rs->laws = s->laws ? calloc((size_t)(ne > 0 ? ne : 1), sizeof *rs->laws) : NULL;
	rs->tabs = nt ? malloc(nt * sizeof *rs->tabs) : NULL;
	if (!rs->blades || !rs->alpha || !rs->beta || !rs->element_dof || !rs->contacts ||
	    !rs->forces || (s->laws && !rs->laws) || (nt && !rs->tabs))
		return -1;
	for (int b = 0; b < nb; b++) {
		bl_blade_dofs *d = &rs->blades[b];
		d->shroud_v = r->map[s->blades[b].shroud_v];
		d->shroud_psi = r->map[s->blades[b].shroud_psi];
		d->shroud_phi = r->map[s->blades[b].shroud_phi];
		d->first = d->shroud_v;
		d->nnodes = 1;
		d->sensor_offset = s->blades[b].sensor_offset;
		rs->alpha[b] = s->alpha ? s->alpha[b] : 0.0;
		rs->beta[b] = s->beta ? s->beta[b] : 0.0;
	}
	for (int k = 0; k < ne; k++)
		rs->element_dof[k] = s->element_dof[k] >= 0 ? r->map[s->element_dof[k]] : -1;
	if (rs->laws)
		memcpy(rs->laws, s->laws, (size_t)ne * sizeof *rs->laws);
	for (int c = 0; c < nc; c++) {
		bl_contact *x = &rs->contacts[c];
		*x = s->contacts[c];
		x->dof_v = x->dof_v >= 0 ? r->map[x->dof_v] : -1;
		x->dof_phi = x->dof_phi >= 0 ? r->map[x->dof_phi] : -1;
		x->dof_e = x->dof_e >= 0 ? r->map[x->dof_e] : -1;
		if (x->kt > 0)
			x->dof_z = r->map[x->dof_z];
		if (s->laws && x->law >= s->laws && x->law < s->laws + ne)
			x->law = rs->laws + (x->law - s->laws); /* else shared, owned elsewhere */
	}
	if (nt)
		memcpy(rs->tabs, s->tabs, nt * sizeof *rs->tabs);
	for (int f = 0; f < nf; f++) {
		bl_force *x = &rs->forces[f];
		*x = s->forces[f];
		x->dof = r->map[x->dof];
		if (nt && x->ntab > 0 && x->tab_t >= s->tabs && x->tab_t < s->tabs + nt)
			x->tab_t = rs->tabs + (x->tab_t - s->tabs);
		if (nt && x->ntab > 0 && x->tab_f >= s->tabs && x->tab_f < s->tabs + nt)
			x->tab_f = rs->tabs + (x->tab_f - s->tabs);
	}
	return 0;
}

/* The four reduced matrices: blade blocks plus the outside entries. */
static int build_matrices(const bl_system *s, const int *owner, bl_reduction *r, bl_err *e)
{
	const bl_csc *A[4] = { s->M, s->K, s->B, s->G };
	bl_csc **out[4] = { &r->sys->M, &r->sys->K, &r->sys->B, &r->sys->G };
	int64_t nr = r->sys->n;
	bl_triplet *tr[4] = { NULL };
	int rc = 0;
	for (int q = 0; q < 4; q++)
		if (!(tr[q] = bl_triplet_new(nr, nr, 64)) || add_outside(tr[q], A[q], owner, r->map))
			rc = bl_fail(e, "reduce: out of memory");
	for (int b = 0; rc == 0 && b < r->nblades; b++)
		rc = blade_reduce(s, &r->b[b], tr, e);
	for (int q = 0; rc == 0 && q < 4; q++)
		if (!(*out[q] = bl_csc_from_triplet(tr[q])))
			rc = bl_fail(e, "reduce: out of memory");
	for (int q = 0; q < 4; q++)
		bl_triplet_free(tr[q]);
	return rc;
}

int bl_reduce_check(const bl_system *s, long long K, bl_err *e)
{
	if (K < 0 || K > BL_REDUCE_MAXK)
		return bl_fail(e, "got %lld; must be 0 (static condensation) ... %d", K, BL_REDUCE_MAXK);
	for (int b = 0; b < s->nblades; b++) {
		if (s->blades[b].shroud_psi < 0)
			return bl_fail(e, "blade %d is a lumped oscillator (one dof, v): it has no interior dofs to "
				       "reduce; run without reduce=", b + 1);
		long long ni = 3LL * s->blades[b].nnodes - NBND;
		if (K > ni)
			return bl_fail(e, "got %lld; blade %d has %lld interior dofs (%d free nodes, the shroud's 3 dofs "
				       "stay), so K must be 0 ... %lld", K, b + 1, ni, s->blades[b].nnodes, ni);
	}
	return 0;
}

int bl_reduce_all(const bl_system *s)
{
	long long k = BL_REDUCE_MAXK;
	for (int b = 0; b < s->nblades; b++)
		if (3LL * s->blades[b].nnodes - NBND < k)
			k = 3LL * s->blades[b].nnodes - NBND;
	return (int)k;
}

bl_reduction *bl_reduce(const bl_system *s, int nmodes, bl_err *e)
{
	if (!s || !s->M || !s->K || s->n < 1) {
		bl_fail(e, "reduce: no system");
		return NULL;
	}
	if (nmodes < 0) {
		bl_fail(e, "reduce: %d modes per blade: must be >= 0", nmodes);
		return NULL;
	}
	if (bl_reduce_check(s, nmodes, e))
		return NULL;
	bl_reduction *r = calloc(1, sizeof *r);
	int *owner = malloc((size_t)s->n * sizeof *owner);
	if (!r || !owner || !(r->map = malloc((size_t)s->n * sizeof *r->map)) ||
	    !(r->b = calloc((size_t)(s->nblades > 0 ? s->nblades : 1), sizeof *r->b)) ||
	    !(r->sys = calloc(1, sizeof *r->sys))) {
		bl_fail(e, "reduce: out of memory");
		goto fail;
	}
	r->nfull = s->n;
	r->nblades = s->nblades;
	if (owners(s, owner, e) || check_system(s, owner, e))
		goto fail;
	for (int b = 0; b < s->nblades; b++)
		if (blade_setup(s, b, nmodes, &r->b[b])) {
			bl_fail(e, "reduce: out of memory");
			goto fail;
		}
	r->sys->n = numbering(s, owner, r);
	if (copy_meta(s, r, r->sys)) {
		bl_fail(e, "reduce: out of memory");
		goto fail;
	}
	if (build_matrices(s, owner, r, e))
		goto fail;
	free(owner);
	return r;
fail:
	free(owner);
	bl_reduction_free(r);
	return NULL;
}

/* ---- accessors and recovery ---- */

const bl_system *bl_reduction_system(const bl_reduction *r) { return r->sys; }
int64_t bl_reduction_nfull(const bl_reduction *r) { return r->nfull; }

int bl_reduction_nmodes(const bl_reduction *r, int b)
{
	return b >= 0 && b < r->nblades ? r->b[b].k : 0;
}

int64_t bl_reduction_modal_first(const bl_reduction *r, int b)
{
	return b >= 0 && b < r->nblades ? r->b[b].rfirst : -1;
}

const double *bl_reduction_fi_freq(const bl_reduction *r, int b, int *n)
{
	if (b < 0 || b >= r->nblades)
		return NULL;
	*n = r->b[b].ni;
	return r->b[b].freq;
}

int64_t bl_reduction_map(const bl_reduction *r, int64_t d)
{
	return d >= 0 && d < r->nfull ? r->map[d] : -1;
}

/* Blade holding interior full dof d (binary search: blades ascend). */
static const blr_blade *blade_of(const bl_reduction *r, int64_t d)
{
	int lo = 0, hi = r->nblades - 1;
	while (lo <= hi) {
		int mid = (lo + hi) / 2;
		const blr_blade *bl = &r->b[mid];
		if (d < bl->first)
			hi = mid - 1;
		else if (d >= bl->first + bl->nd)
			lo = mid + 1;
		else
			return bl;
	}
	return NULL;
}

/* q_d = row d of R times z, z = qr[rfirst .. rfirst + k + 2]. */
static double interior_value(const blr_blade *bl, int row, const double *qr)
{
	double a = 0.0;
	const double *z = qr + bl->rfirst;
	for (int c = 0; c < bl->k + NBND; c++)
		a += bl->R[row + (size_t)c * bl->ni] * z[c];
	return a;
}

double bl_reduce_dof(const bl_reduction *r, const double *qr, int64_t d)
{
	if (d < 0 || d >= r->nfull)
		return NAN;
	if (r->map[d] >= 0)
		return qr[r->map[d]];
	const blr_blade *bl = blade_of(r, d);
	return bl ? interior_value(bl, (int)(d - bl->first), qr) : NAN;
}

void bl_reduce_expand(const bl_reduction *r, const double *qr, double *qf)
{
	for (int64_t d = 0; d < r->nfull; d++)
		if (r->map[d] >= 0)
			qf[d] = qr[r->map[d]];
	for (int b = 0; b < r->nblades; b++) {
		const blr_blade *bl = &r->b[b];
		for (int q = 0; q < bl->ni; q++)
			qf[bl->first + bl->iint[q]] = interior_value(bl, q, qr);
	}
}

/* z = [eta; q_bnd]: q_bnd copied, eta = Phi^T M_ii (q_int - Psi q_bnd), the
 * M_ii-orthogonal projection (Phi^T M_ii Phi = I), exact when q_int - Psi
 * q_bnd lies in the span of the kept modes. */
void bl_reduce_restrict(const bl_reduction *r, const double *qf, double *qr)
{
	for (int64_t d = 0; d < r->nfull; d++)
		if (r->map[d] >= 0)
			qr[r->map[d]] = qf[d];
	for (int b = 0; b < r->nblades; b++) {
		const blr_blade *bl = &r->b[b];
		const double *qb = qr + bl->rfirst + bl->k;
		for (int q = 0; q < bl->k; q++)
			qr[bl->rfirst + q] = 0.0;
		for (int i = 0; i < bl->ni; i++) {
			double x = qf[bl->first + bl->iint[i]];  /* q_int - Psi q_bnd, row i */
			for (int c = 0; c < NBND; c++)
				x -= bl->R[i + (size_t)(bl->k + c) * bl->ni] * qb[c];
			for (int q = 0; q < bl->k; q++)
				qr[bl->rfirst + q] += bl->P[q + (size_t)i * bl->k] * x;
		}
	}
}
