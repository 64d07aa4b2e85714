/* swim_cont: the swim task's protocols that follow branches and dynamics beyond the stepped ones:
 * continuation (task_swim_cont.c), dynamic (task_swim_dyn.c), brownian (task_swim_bd.c) and kramers
 * (task_swim_kl.c). */
#ifndef SD_SWIM_CONT_H
#define SD_SWIM_CONT_H

#include "io.h"
#include "kramers.h"
#include "progress.h"
#include "scene.h"
#include "swim.h"
#include "swim_shared.h"

/* What the swim task's driver (task_swim.c) hands a protocol: the scene, the swimmer it made, the
 * progress and the recorder of the first cycle's snap frames. */
typedef struct {
    const sd_params *p;
    const sd_mesh *m;
    sd_model *md;
    sd_swimmer *sw;
    sd_progress *pr;
    sd_swim_snaprec *rec;   /* NULL: no snap frames */
    const sd_stokes *st;    /* the beads */
} sd_swim_env;

/* What the band (kramers.h) of the env's swimmer is made from. */
static inline sd_kl_input sd_swim_kl_input(const sd_swim_env *env)
{
    return (sd_kl_input){env->m, env->md, env->sw, env->st, env->p->swim_alpha_max, env->p->swim_steps, env->p->newton_tol};
}

/* The cycles of the continuation protocol (swim.integrator = "continuation"): writes swim/, cycles/,
 * shapes_cycle1/ and the results. Returns SD_OK; SD_MESH_FOLDED (a snap's mesh folded over: nothing
 * written, the message in err); or another failure's code with a message. */
sd_status sd_swim_continuation(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);

/* The cycles of the dynamic protocol (swim.integrator = "dynamic", task_swim_dyn.c): alpha(t) over the
 * period swim.T_sw, the whole cycle integrated by BDF from the scene's imperfection. Writes swim/,
 * cycles/, shapes_cycle1/, imperfection/ and the results. Returns SD_OK; SD_MESH_FOLDED (the mesh
 * folded over during the integration: nothing written, the message in err); or another failure's
 * code with a message. */
sd_status sd_swim_dynamic(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);

/* One Brownian trajectory at fixed alpha (swim.integrator = "brownian", task_swim_bd.c, src/fluid/brownian.h):
 * writes brownian/, brownian_modes/ and the results. Returns SD_OK, or SD_ERROR with a message. */
sd_status sd_swim_brownian(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);

/* The Kramers-Langer rates across the band (swim.integrator = "kramers", task_swim_kl.c, src/fluid/kramers.h):
 * writes kramers/ and the results; no cycle. Returns SD_OK, or SD_ERROR with a message. */
sd_status sd_swim_kramers(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);

/* The band's two ends continued in a second parameter (swim.integrator = "curve", task_swim_curve.c,
 * src/solvers/twopar.h): writes curve/ and the results; no cycle. Returns SD_OK, or a failure's code
 * with a message. */
sd_status sd_swim_curve(const sd_swim_env *env, sd_h5 *h, char *err, size_t errlen);

#endif
