/* A thin wrapper around DAQP (bench-only, the `daqp` feature): one workspace set up once and
 * re-used for every QP of the same size (DAQP's update + solve), and the one-shot
 * daqp_quadprog that its Python `daqp.solve` calls. Written for safe-mra; DAQP itself is
 * fetched by tools/fetch_daqp.sh. */
#include <stdlib.h>
#include <string.h>
#include "api.h"

typedef struct {
    DAQPProblem qp;
    DAQPWorkspace work;
    DAQPResult res;
    int n;
} MraDaqp;

/* A workspace for min 1/2 x'Hx + f'x s.t. bl <= A x <= bu (m rows, no simple bounds), with the
 * data of a first problem. Returns NULL on failure. */
MraDaqp* mra_daqp_new(int n, int m, double* H, double* f, double* A, double* bu, double* bl) {
    MraDaqp* s = calloc(1, sizeof(MraDaqp));
    if (s == NULL) return NULL;
    s->n = n;
    s->qp.n = n;
    s->qp.m = m;
    s->qp.ms = 0;
    s->qp.H = H;
    s->qp.f = f;
    s->qp.A = A;
    s->qp.bupper = bu;
    s->qp.blower = bl;
    s->qp.sense = NULL;
    s->qp.break_points = NULL;
    s->qp.nh = 0;
    s->qp.problem_type = 0;
    s->work.settings = NULL;
    if (setup_daqp(&s->qp, &s->work, NULL) < 0) {
        free(s);
        return NULL;
    }
    s->res.x = calloc(n, sizeof(double));
    s->res.lam = calloc(n + m, sizeof(double));
    return s;
}

/* Solves a new problem of the same size: new f, A, bounds (H unchanged). */
int mra_daqp_solve(MraDaqp* s, double* f, double* A, double* bu, double* bl, double* x) {
    s->qp.f = f;
    s->qp.A = A;
    s->qp.bupper = bu;
    s->qp.blower = bl;
    int flag = daqp_update_ldp(DAQP_UPDATE_M + DAQP_UPDATE_v + DAQP_UPDATE_d, &s->work, &s->qp);
    if (flag < 0) return flag;
    daqp_solve(&s->res, &s->work);
    memcpy(x, s->res.x, s->n * sizeof(double));
    return s->res.exitflag;
}

void mra_daqp_free(MraDaqp* s) {
    if (s == NULL) return;
    free_daqp_ldp(&s->work);
    free_daqp_workspace(&s->work);
    free(s->res.x);
    free(s->res.lam);
    free(s);
}

/* One-shot: setup, solve, free (what daqp.solve does). */
int mra_daqp_quadprog(int n, int m, double* H, double* f, double* A, double* bu, double* bl, double* x) {
    DAQPProblem qp = {0};
    qp.n = n;
    qp.m = m;
    qp.ms = 0;
    qp.H = H;
    qp.f = f;
    qp.A = A;
    qp.bupper = bu;
    qp.blower = bl;
    DAQPResult res = {0};
    res.x = x;
    double* lam = calloc(n + m, sizeof(double));
    res.lam = lam;
    daqp_quadprog(&res, &qp, NULL);
    free(lam);
    return res.exitflag;
}
