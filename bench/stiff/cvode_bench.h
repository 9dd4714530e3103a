/*
 * cvode_bench.h -- what the stiff baselines (robertson.c, vdpol.c) share: CVODE set up the
 * way csmp drives it, timed, with its counters.
 *
 *   - CV_BDF, Newton iteration, dense SUNMatrix + dense SUNLinearSolver, no user Jacobian
 *     (CVODE's difference-quotient Jacobian; its RHS calls are nfeLS);
 *   - tolerances through CVodeWFtolerances with csmp's per-state error weight
 *         w_i = 1 / (s * (RELERR_i * |y_i| + ABSERR_i)),
 *     s = 1 unless --bound-scale S gives csmp's kCvodeBoundScale (bench/stiff/run does);
 *   - output times FINTIM/NOUT*k, CVodeSetMaxStep(FINTIM/NOUT) (csmp's DELMAX default = PRDEL),
 *     CV_ONE_STEP with CVodeSetStopTime(next output time) set before every call, as csmp does;
 *     no CVodeSetMinStep / CVodeSetInitStep unless asked for (csmp passes DELMIN / DELT only
 *     when the deck gives them).
 * csmp additionally evaluates the model once after every accepted step (its KEEP=1 pass);
 * these programs only count steps and RHS calls.
 *
 * A program defines BENCH_NAME (for messages) before including this file.
 */
#ifndef CSMP_BENCH_CVODE_BENCH_H
#define CSMP_BENCH_CVODE_BENCH_H

#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_types.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

/* ---- SUNDIALS 6 / 7 shim ------------------------------------------------------------- */
#if !defined(SUNDIALS_VERSION_MAJOR) || SUNDIALS_VERSION_MAJOR < 6
#error "needs SUNDIALS 6 or later (SUNContext)"
#endif
#if SUNDIALS_VERSION_MAJOR >= 7
#define BENCH_CONTEXT_CREATE(ctxp) SUNContext_Create(SUN_COMM_NULL, (ctxp))
#else
#define BENCH_CONTEXT_CREATE(ctxp) SUNContext_Create(NULL, (ctxp))
#endif
/* 6.4 exports both realtype and sunrealtype; 7 only sunrealtype. */
typedef sunrealtype real_t;

#define BENCH_MAX_EQ 3

static void die(const char* what, long code) {
    fprintf(stderr, "%s: %s failed (return code %ld)\n", BENCH_NAME, what, code);
    exit(1);
}
#define CHECK(call)                                                                                \
    do {                                                                                           \
        long rc_ = (long)(call);                                                                   \
        if (rc_ < 0) die(#call, rc_);                                                              \
    } while (0)
#define CHECKPTR(p, what)                                                                          \
    do {                                                                                           \
        if ((p) == NULL) die(what, 0);                                                             \
    } while (0)

/* One solve: the problem (its RHS gets the Setup as user data; `model` is the program's
 * own parameters), its start, tolerances and steps. */
typedef struct {
    int neq;
    CVRhsFn rhs;
    const void* model;
    double y0[BENCH_MAX_EQ];
    double rtol[BENCH_MAX_EQ], atol[BENCH_MAX_EQ];
    double tend;
    int nout;
    double hmax; /* < 0: FINTIM/NOUT; 0: none */
    double h0;   /* 0: CVODE's estimate */
    double hmin; /* 0: none */
    /* s of csmp's bound s*(RELERR_i*|y_i| + ABSERR_i) (kCvodeBoundScale of
     * interpreter/run/cvode_run.cpp; --bound-scale); 0 (left out of an initialiser) means 1 */
    double bound_scale;
} Setup;

typedef struct {
    long nst, nfe, nfels, njac, netf, nni, ncfn, nsetups;
    double hsmall, hlarge;
    double y[BENCH_MAX_EQ];
    double t;
    double solve_s, setup_s;
} Result;

/* csmp's error weight: 1 / (s * (RELERR_i * |y_i| + ABSERR_i)). */
static int error_weight(N_Vector yv, N_Vector wv, void* user_data) {
    const Setup* s = (const Setup*)user_data;
    const real_t* y = N_VGetArrayPointer(yv);
    real_t* w = N_VGetArrayPointer(wv);
    const double scale = s->bound_scale > 0 ? s->bound_scale : 1.0;
    for (int i = 0; i < s->neq; ++i) {
        const double d = scale * (s->rtol[i] * fabs((double)y[i]) + s->atol[i]);
        if (!(d > 0)) return -1;
        w[i] = (real_t)(1.0 / d);
    }
    return 0;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static Result solve(const Setup* s) {
    Result r;
    memset(&r, 0, sizeof r);
    const double t_setup0 = now();
    SUNContext ctx = NULL;
    CHECK(BENCH_CONTEXT_CREATE(&ctx));
    N_Vector y = N_VNew_Serial(s->neq, ctx);
    CHECKPTR(y, "N_VNew_Serial");
    real_t* yd = N_VGetArrayPointer(y);
    for (int i = 0; i < s->neq; ++i)
        yd[i] = s->y0[i];
    void* mem = CVodeCreate(CV_BDF, ctx);
    CHECKPTR(mem, "CVodeCreate");
    CHECK(CVodeInit(mem, s->rhs, 0.0, y));
    CHECK(CVodeSetUserData(mem, (void*)s));
    CHECK(CVodeWFtolerances(mem, error_weight));
    SUNMatrix A = SUNDenseMatrix(s->neq, s->neq, ctx);
    CHECKPTR(A, "SUNDenseMatrix");
    SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
    CHECKPTR(LS, "SUNLinSol_Dense");
    CHECK(CVodeSetLinearSolver(mem, LS, A));
    /* no CVodeSetJacFn: difference-quotient Jacobian */
    const double prdel = s->tend / s->nout;
    const double hmax = s->hmax < 0 ? prdel : s->hmax;
    if (hmax > 0) CHECK(CVodeSetMaxStep(mem, hmax));
    if (s->h0 > 0) CHECK(CVodeSetInitStep(mem, s->h0));
    if (s->hmin > 0) CHECK(CVodeSetMinStep(mem, s->hmin));
    const double t_solve0 = now();
    r.setup_s = t_solve0 - t_setup0;

    real_t t = 0.0;
    r.hsmall = INFINITY;
    r.hlarge = 0.0;
    for (int k = 1; k <= s->nout; ++k) {
        const real_t tout = (k == s->nout) ? (real_t)s->tend : (real_t)(prdel * k);
        for (;;) {
            CHECK(CVodeSetStopTime(mem, tout)); /* before every call, as csmp does */
            const int flag = CVode(mem, tout, y, &t, CV_ONE_STEP);
            if (flag < 0) die("CVode", flag);
            real_t h;
            CHECK(CVodeGetLastStep(mem, &h));
            if (h < r.hsmall) r.hsmall = h;
            if (h > r.hlarge) r.hlarge = h;
            if (flag == CV_TSTOP_RETURN || t >= tout) break;
        }
    }
    const double t_solve1 = now();
    r.solve_s = t_solve1 - t_solve0;

    r.t = t;
    for (int i = 0; i < s->neq; ++i)
        r.y[i] = yd[i];
    CHECK(CVodeGetNumSteps(mem, &r.nst));
    CHECK(CVodeGetNumRhsEvals(mem, &r.nfe));
    CHECK(CVodeGetNumLinRhsEvals(mem, &r.nfels));
    CHECK(CVodeGetNumJacEvals(mem, &r.njac));
    CHECK(CVodeGetNumErrTestFails(mem, &r.netf));
    CHECK(CVodeGetNumNonlinSolvIters(mem, &r.nni));
    CHECK(CVodeGetNumNonlinSolvConvFails(mem, &r.ncfn));
    CHECK(CVodeGetNumLinSolvSetups(mem, &r.nsetups));

    CVodeFree(&mem);
    CHECK(SUNLinSolFree(LS));
    SUNMatDestroy(A);
    N_VDestroy(y);
    CHECK(SUNContext_Free(&ctx));
    r.setup_s += now() - t_solve1;
    return r;
}

static int cmp_double(const void* a, const void* b) {
    const double x = *(const double*)a, y = *(const double*)b;
    return (x > y) - (x < y);
}

static double median(double* v, int n) {
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* "a" (for every state) or "a,b,..." (one per state) into v[0..neq-1]. */
static void parse_list(const char* s, double* v, int neq, const char* opt) {
    char* end;
    int n = 0;
    for (const char* p = s; n < neq; ++n) {
        v[n] = strtod(p, &end);
        if (end == p) break;
        if (*end != ',') {
            ++n;
            break;
        }
        p = end + 1;
    }
    if (n == 1) {
        for (int i = 1; i < neq; ++i)
            v[i] = v[0];
    } else if (n != neq) {
        fprintf(stderr, "%s: %s wants one value or %d separated by commas\n", BENCH_NAME, opt, neq);
        exit(2);
    }
}

static double number(const char* s, const char* opt) {
    char* end;
    const double v = strtod(s, &end);
    if (end == s || *end) {
        fprintf(stderr, "%s: %s: not a number: %s\n", BENCH_NAME, opt, s);
        exit(2);
    }
    return v;
}

/* The options every baseline takes; 1 when argv[*i] was one of them (*i moves past it). */
static int common_option(int argc, char** argv, int* i, Setup* s, int* reps, int* ref_self,
                         const char** preset) {
    const char* a = argv[*i];
    const int more = *i + 1 < argc;
    if (!strcmp(a, "--reps") && more) {
        *reps = (int)number(argv[++*i], a);
    } else if (!strcmp(a, "--rtol") && more) {
        parse_list(argv[++*i], s->rtol, s->neq, a);
        *preset = "custom";
    } else if (!strcmp(a, "--atol") && more) {
        parse_list(argv[++*i], s->atol, s->neq, a);
        *preset = "custom";
    } else if (!strcmp(a, "--tend") && more) {
        s->tend = number(argv[++*i], a);
        *preset = "custom";
    } else if (!strcmp(a, "--nout") && more) {
        s->nout = (int)number(argv[++*i], a);
        *preset = "custom";
    } else if (!strcmp(a, "--hmax") && more) {
        s->hmax = number(argv[++*i], a);
    } else if (!strcmp(a, "--h0") && more) {
        s->h0 = number(argv[++*i], a);
    } else if (!strcmp(a, "--hmin") && more) {
        s->hmin = number(argv[++*i], a);
    } else if (!strcmp(a, "--bound-scale") && more) {
        s->bound_scale = number(argv[++*i], a);
    } else if (!strcmp(a, "--ref-self")) {
        *ref_self = 1;
    } else if (strspn(a, "0123456789") == strlen(a) && *a) {
        *reps = atoi(a); /* bare number: repetitions */
    } else {
        return 0;
    }
    return 1;
}

/* REPS solves: the first one's result, and the median and fastest solve time and the median
 * setup time in ms. */
typedef struct {
    Result first;
    double wall, wall_min, setup;
} Timing;

static Timing time_solves(const Setup* s, int reps) {
    Timing tm;
    memset(&tm, 0, sizeof tm);
    double* solve_ms = (double*)malloc(sizeof(double) * (size_t)reps);
    double* setup_ms = (double*)malloc(sizeof(double) * (size_t)reps);
    CHECKPTR(solve_ms, "malloc");
    CHECKPTR(setup_ms, "malloc");
    for (int k = 0; k < reps; ++k) {
        const Result r = solve(s);
        solve_ms[k] = 1e3 * r.solve_s;
        setup_ms[k] = 1e3 * r.setup_s;
        if (k == 0)
            tm.first = r;
        else if (r.nst != tm.first.nst || r.nfe != tm.first.nfe || r.nfels != tm.first.nfels)
            fprintf(stderr, "%s: warning: repetition %d took a different path\n", BENCH_NAME, k);
    }
    tm.wall = median(solve_ms, reps);
    tm.setup = median(setup_ms, reps);
    tm.wall_min = solve_ms[0]; /* median() sorted it */
    free(solve_ms);
    free(setup_ms);
    return tm;
}

static void print_counters(const Timing* tm, int reps) {
    const Result* r = &tm->first;
    printf("  steps %ld   nfe %ld   nfeLS %ld   RHS total %ld   Jacobians %ld   "
           "error-test failures %ld\n",
           r->nst, r->nfe, r->nfels, r->nfe + r->nfels, r->njac, r->netf);
    printf("  nonlinear iterations %ld   convergence failures %ld   lin. setups %ld   "
           "step %.3g .. %.3g\n",
           r->nni, r->ncfn, r->nsetups, r->hsmall, r->hlarge);
    printf("  wall: solve %.3f ms (median of %d, fastest %.3f), setup+teardown %.3f ms\n", tm->wall,
           reps, tm->wall_min, tm->setup);
}

/* The "RESULT key=value" line bench/stiff/run reads; `extra` ends it (may be ""). */
static void print_result(const char* preset, const Timing* tm, const char* maxrelerr,
                         const char* extra) {
    const Result* r = &tm->first;
    printf("RESULT problem=%s preset=%s steps=%ld nfe=%ld nfeLS=%ld rhs=%ld njac=%ld "
           "netf=%ld nni=%ld wall_ms=%.4f wall_min_ms=%.4f maxrelerr=%s%s\n",
           BENCH_NAME, preset, r->nst, r->nfe, r->nfels, r->nfe + r->nfels, r->njac, r->netf,
           r->nni, tm->wall, tm->wall_min, maxrelerr, extra);
}

#endif
