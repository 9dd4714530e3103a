/*
 * robertson.c -- Robertson's chemical kinetics solved directly with SUNDIALS CVODE, as the
 * baseline for csmp's METHOD STIFF (tests/decks/stiff/robertson_1e11.csmp).
 *
 * Problem (H. H. Robertson 1966; IVP test set "ROBER", Mazzia & Magherini):
 *     y1' = -0.04 y1 + 1e4 y2 y3
 *     y2' =  0.04 y1 - 1e4 y2 y3 - 3e7 y2^2
 *     y3' =  3e7 y2^2
 *     y(0) = (1, 0, 0), t from 0.
 *
 * Solver: CVODE set up as csmp drives it (cvode_bench.h).
 *
 * Presets (first argument; later options change them):
 *   tight   = tests/decks/stiff/robertson_1e11.csmp (the default):
 *           RELERR 1e-8 for all; ABSERR y1 = 1e-18, y2 = 1e-24, y3 = 1e-14;
 *           FINTIM = 1e11, PRDEL = 1e10 (NOUT = 10)
 *   brief   the settings first asked for: RELERR 1e-8; ABSERR 1e-12, 1e-18, 1e-12;
 *           FINTIM = 1e11, NOUT = 100
 *   classic SUNDIALS' cvRoberts_dns: RELERR 1e-4; ABSERR 1e-8, 1e-14, 1e-6; FINTIM = 4e10,
 *           NOUT = 100 (robertson_decades.csmp's last run, FINTIM = PRDEL = 4e10, is
 *           "classic --nout 1")
 * or give them: --rtol R[,R2,R3] --atol A[,A2,A3] --tend T (a single value applies to all).
 *
 * Reference at t = 1e11 (IVP test set, RADAU5 with tight tolerances):
 *     y1 = 0.2083340149701255e-07
 *     y2 = 0.8333360770334713e-13
 *     y3 = 0.9999999791665050
 * At any other end time the errors are not printed unless --ref-self is given, which then
 * compares with a CVODE run of its own at RELERR 1e-13, ABSERR 1e-17, 1e-24, 1e-17 (at
 * t=1e11 that run agrees with the RADAU values to 7.7e-11 relative; say so when quoting it).
 *
 * Output: the final state, the counters (steps, nfe, nfeLS, Jacobians, error-test failures,
 * nonlinear iterations and convergence failures, smallest/largest step), the median wall time
 * of REPS repetitions (only the integration loop is timed, CLOCK_MONOTONIC; setup and teardown
 * are timed separately), the errors, and one machine-readable "RESULT" line for bench/stiff/run.
 *
 * Usage: robertson [tight|brief|classic] [--reps N] [--rtol ..] [--atol ..] [--tend T] [--nout K]
 *                  [--hmax H (0: no limit; default FINTIM/NOUT)] [--h0 H] [--hmin H]
 *                  [--ref-self]
 *
 * Build (SUNDIALS 6.x or 7.x):
 *   cc -std=c99 -O2 -o robertson robertson.c -lsundials_cvode -lsundials_nvecserial \
 *      -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm
 *   SUNDIALS 7 also needs -lsundials_core: SUNContext_Create moved there, and GNU ld does not
 *   resolve a program's own references through a library's DT_NEEDED entries.
 */
#define BENCH_NAME "robertson"
#include "cvode_bench.h"

#define NEQ 3

static int rhs(real_t t, N_Vector yv, N_Vector ydot, void* user_data) {
    const real_t* y = N_VGetArrayPointer(yv);
    real_t* f = N_VGetArrayPointer(ydot);
    (void)t;
    (void)user_data;
    const real_t r1 = 0.04 * y[0], r2 = 1.0e4 * y[1] * y[2], r3 = 3.0e7 * y[1] * y[1];
    f[0] = -r1 + r2;
    f[1] = r1 - r2 - r3;
    f[2] = r3;
    return 0;
}

/* y(0) = (1, 0, 0); steps from FINTIM/NOUT, no DELMIN, CVODE's first step. */
static Setup preset_setup(double rtol, double a1, double a2, double a3, double tend, int nout) {
    const Setup s = {
        NEQ, rhs, NULL, {1.0, 0.0, 0.0}, {rtol, rtol, rtol}, {a1, a2, a3}, tend, nout, -1, 0, 0, 1};
    return s;
}

int main(int argc, char** argv) {
    static const double ref1e11[NEQ] = {0.2083340149701255e-07, 0.8333360770334713e-13,
                                        0.9999999791665050};
    const struct {
        const char* name;
        Setup s;
    } presets[] = {
        {"tight", preset_setup(1e-8, 1e-18, 1e-24, 1e-14, 1e11, 10)},
        {"brief", preset_setup(1e-8, 1e-12, 1e-18, 1e-12, 1e11, 100)},
        {"classic", preset_setup(1e-4, 1e-8, 1e-14, 1e-6, 4e10, 100)},
    };
    Setup o = presets[0].s;
    const char* preset = presets[0].name;
    int reps = 20, ref_self = 0, argi = 1;
    if (argc > 1) {
        for (size_t k = 0; k < sizeof presets / sizeof presets[0]; ++k) {
            if (!strcmp(argv[1], presets[k].name)) {
                o = presets[k].s;
                preset = presets[k].name;
                argi = 2;
            }
        }
    }
    for (int i = argi; i < argc; ++i) {
        if (!common_option(argc, argv, &i, &o, &reps, &ref_self, &preset)) {
            fprintf(stderr, "usage: robertson [tight|brief|classic] [--reps N] [--rtol R[,R,R]] "
                            "[--atol A[,A,A]] [--tend T] [--nout K] [--hmax H] [--h0 H] [--hmin H] "
                            "[--ref-self]\n");
            return 2;
        }
    }
    if (reps < 1 || o.nout < 1 || !(o.tend > 0)) {
        fprintf(stderr, "robertson: --reps and --nout must be >= 1, --tend > 0\n");
        return 2;
    }

    const Timing tm = time_solves(&o, reps);
    const Result r = tm.first;
    printf("Robertson, CVODE %s (CV_BDF, dense, DQ Jacobian), preset %s\n", SUNDIALS_VERSION,
           preset);
    printf("  RELERR %.3g %.3g %.3g   ABSERR %.3g %.3g %.3g   FINTIM %.6g   outputs %d   "
           "max step %.6g\n",
           o.rtol[0], o.rtol[1], o.rtol[2], o.atol[0], o.atol[1], o.atol[2], o.tend, o.nout,
           o.hmax < 0 ? o.tend / o.nout : o.hmax);
    printf("  t = %.6g   y1 = %.16e   y2 = %.16e   y3 = %.16e\n", (double)r.t, r.y[0], r.y[1],
           r.y[2]);
    print_counters(&tm, reps);

    const double* ref = NULL;
    const char* ref_name = NULL;
    double selfref[NEQ];
    if (fabs(r.t - 1e11) <= 1e-6 * 1e11) {
        ref = ref1e11;
        ref_name = "IVP test set (RADAU) at t=1e11";
    } else if (ref_self) {
        Setup s = o;
        /* These settings agree with the RADAU reference at t=1e11 to 7.7e-11 relative. */
        for (int i = 0; i < NEQ; ++i) {
            s.rtol[i] = 1e-13;
            s.atol[i] = 1e-17;
        }
        s.atol[1] = 1e-24; /* y2 stays below 4e-5 */
        s.bound_scale = 1; /* the reference is the tolerances as written */
        const Result rs = solve(&s);
        for (int i = 0; i < NEQ; ++i)
            selfref[i] = rs.y[i];
        ref = selfref;
        ref_name = "CVODE itself at RELERR 1e-13";
    }
    double maxrel = 0;
    if (ref) {
        printf("  error vs %s:\n", ref_name);
        for (int i = 0; i < NEQ; ++i) {
            const double e = r.y[i] - ref[i], rel = fabs(e / ref[i]);
            if (rel > maxrel) maxrel = rel;
            printf("    y%d: abs %+.3e  rel %.3e\n", i + 1, e, rel);
        }
        printf("    max relative error %.3e (%.2f correct digits)\n", maxrel, -log10(maxrel));
    }
    char err[32] = "nan";
    if (ref) snprintf(err, sizeof err, "%.3e", maxrel);
    print_result(preset, &tm, err, "");
    return 0;
}
