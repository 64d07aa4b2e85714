/* growth: how fast the flat state's critical mode grows past alpha_c,f under the swimmer's dynamics.
 *
 * At a simple zero eigenvalue of the Hessian H with mode v, the eigenvalue of the constrained
 * overdamped dynamics dx/dt = -P grad E (P the free beads' block of the swimmer's mobility map,
 * swim.h) through zero moves with alpha as mu' = -lambda_v' |v|^2 / (v . P^-1 v) (the generalised
 * problem H u = sigma P^-1 u), lambda_v = v.H v / v.v the mode's stiffness (flatinst.h). The slope
 * s = mu' sets the linear slow-passage estimate of the dynamic bifurcation delay:
 * delta^2 / r = (2/s) ln(X / beta) + (1/s) ln(s r / 2 pi), a line in ln r of slope 1/s.
 *
 * Units: as swim.h (rates 1 / (eta R / k_out)).
 */
#ifndef SD_GROWTH_H
#define SD_GROWTH_H

#include "flatinst.h"
#include "swim.h"

/* The slope d mu / d alpha at alpha_c,f = acf of the growth rate of the critical mode v (3 nv) of the
 * flat state xc there: lambda_v' by central differences of the flat states at acf +- 1e-5 (the flat
 * branch of fi, from xc), P the mobility map of sw at xc (sw's state is set to xc, the frame at 0;
 * the model's alpha is left at acf). NAN on failure. */
double sd_flat_growth_slope(sd_flatinst *fi, sd_swimmer *sw, double acf, const double *xc, const double *v);

#endif
