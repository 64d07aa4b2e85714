/* beads: the 9-bead swimmer of the paper (section "9-bead model"): prescribed relative trajectories,
 * no elasticity. A centre bead, four beads at R/2 and four "frame" beads at R on the x and y axes.
 * State 1 flat; state 2 the five inner beads raised by dz; state 3 the centre raised by a further
 * dz; back to 1. Each phase lasts T_sw/3 and interpolates linearly. The swimmer is force-free:
 * its rigid translation follows from sd_stokes_rigid_translation at every step (midpoint rule). */
#ifndef SD_BEADS_H
#define SD_BEADS_H

#include "stokes.h"

/* Relative positions (27 doubles) at phase time s in [0, 3]: phase 0 is 1->2, 1 is 2->3, 2 is 3->1. */
void sd_bead9_shape(double dz, double s, double *x);

/* One cycle with `steps` integration steps per phase. z (3 steps + 1 values, may be NULL) gets the
 * z of the centre of mass after every step; dphase (3, may be NULL) the displacement of each phase.
 * Returns the net displacement per cycle in *net. 0 on success. */
int sd_bead9_cycle(const sd_stokes *s, double dz, int steps, double *z, double *dphase, double *net, char *err, size_t errlen);

#endif
