/* tsys5.h: a 5-dof test system with every term: SPD mass, stiffness, damping,
 * a skew gyroscopic matrix, one contact on dofs (0, 1, 4) with law (31) and
 * a harmonic force on dof 0. Header-only. */
#ifndef TSYS5_H
#define TSYS5_H
#include "tsys.h"

static inline bl_system *tsys5_new(const bl_law *law, double N, double F0)
{
	enum { n = 5 };
	double M[n * n] = {0}, K[n * n] = {0}, B[n * n] = {0}, G[n * n] = {0};
	double m[n] = { 0.23, 5e-5, 0.2, 4e-5, 0.0108 };
	double k[n] = { 3e5, 40.0, 2.5e5, 35.0, 4000.0 };
	for (int i = 0; i < n; i++) {
		M[i + i * n] = m[i];
		K[i + i * n] = k[i];
		B[i + i * n] = 1e-4 * k[i] + 2.0 * m[i];
	}
	/* couplings: v0-phi1 mass and stiffness, springs k_e between 0,4 and 2,4 */
	M[0 + 1 * n] = M[1 + 0 * n] = 1e-4;
	K[0 + 1 * n] = K[1 + 0 * n] = 50.0;
	K[0 + 0 * n] += 2000; K[2 + 2 * n] += 2000;
	K[0 + 4 * n] = K[4 + 0 * n] = -2000; K[2 + 4 * n] = K[4 + 2 * n] = -2000;
	K[4 + 4 * n] = 4000;
	B[0 + 1 * n] = B[1 + 0 * n] = 1e-3;
	G[1 + 3 * n] = 0.02; G[3 + 1 * n] = -0.02;   /* skew */
	G[0 + 1 * n] = 0.01; G[1 + 0 * n] = -0.01;
	bl_contact c[2];
	memset(c, 0, sizeof c);
	c[0].dof_v = 0; c[0].dof_phi = 1; c[0].dof_e = 4; c[0].arm = 0.02; c[0].normal = N; c[0].law = law; c[0].side = 'A';
	c[1].dof_v = 2; c[1].dof_phi = 3; c[1].dof_e = 4; c[1].arm = -0.02; c[1].normal = 1.3 * N; c[1].law = law; c[1].side = 'B';
	c[1].blade = 1;
	bl_force f[2] = { tsys_harmonic(0, F0, 131.0, 0.0), tsys_harmonic(2, F0, 131.0, M_PI) };
	return tsys_new(n, M, B, G, K, 2, c, 2, f);
}
#endif
