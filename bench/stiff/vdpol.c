/*
 * vdpol.c -- the stiff Van der Pol oscillator solved directly with SUNDIALS CVODE, as the
 * baseline for csmp's METHOD STIFF (tests/decks/stiff/vdpol_mu1000.csmp).
 *
 * Problem, in the CSMP form (original time t):
 *     x' = v
 *     v' = mu (1 - x^2) v - x,     mu = 1000
 *     x(0) = 2, v(0) = 0, t from 0 to FINTIM = 2000, output interval PRDEL = FINTIM/NOUT.
 *
 * Solver: CVODE set up as csmp drives it (cvode_bench.h), per preset or --rtol, --atol.
 *
 * Presets (first argument; later options change them):
 *   deck   = tests/decks/stiff/vdpol_mu1000.csmp (the default): RELERR 1e-10 for x and v,
 *            ABSERR x = 1e-10, v = 1e-13; PRDEL = 100 (NOUT = 20)
 *   brief  the settings first asked for: RELERR 1e-8, ABSERR 1e-10 for both; NOUT = 100
 *
 * Reference: IVP test set problem VDPOL (Mazzia & Magherini), eps = 1e-6, at s = 2:
 *     y1 = 0.1706167732170483e+01,  y2 = -0.8928097010247975e+00
 * With s = t/mu and eps = 1/mu^2, y1(s) = x(t) and y2(s) = mu v(t), so
 *     x(2000) = 1.706167732170483,  v(2000) = -0.8928097010247975e-3.
 * The test set starts at y(0) = (2, 0), as the deck does. --ref-self also compares with a
 * CVODE run of its own at RELERR 1e-12, ABSERR 1e-12 (x), 1e-15 (v); from v(0) = 0 that run
 * agrees with the published values to 8e-11 (x) and 1.5e-10 (v) relative, which checks the
 * scaling above. The errors against the
 * published values are printed only for mu = 1000, x(0) = 2, v(0) = 0 and FINTIM = 2000.
 *
 * Output: the final state, the counters, the median wall time of REPS repetitions (only the
 * integration loop is timed, CLOCK_MONOTONIC), the errors, and one "RESULT" line for
 * bench/stiff/run.
 *
 * Usage: vdpol [deck|brief] [--reps N] [--rtol R[,R]] [--atol A[,A]] [--tend T] [--nout K]
 *              [--mu MU] [--v0 V] [--hmax H (0: none)] [--h0 H] [--hmin H] [--ref-self]
 *        (a bare number is the repetition count)
 *
 * Build (SUNDIALS 6.x or 7.x):
 *   cc -std=c99 -O2 -o vdpol vdpol.c -lsundials_cvode -lsundials_nvecserial \
 *      -lsundials_sunmatrixdense -lsundials_sunlinsoldense -lm
 *   SUNDIALS 7 also needs -lsundials_core: SUNContext_Create moved there, and GNU ld does not
 *   resolve a program's own references through a library's DT_NEEDED entries.
 */
#define BENCH_NAME "vdpol"
#include "cvode_bench.h"

#define NEQ 2

/* Setup.model points at mu. */
static int rhs(real_t t, N_Vector yv, N_Vector ydot, void* user_data) {
    const double mu = *(const double*)((const Setup*)user_data)->model;
    const real_t* y = N_VGetArrayPointer(yv);
    real_t* f = N_VGetArrayPointer(ydot);
    (void)t;
    f[0] = y[1];
    f[1] = mu * (1.0 - y[0] * y[0]) * y[1] - y[0];
    return 0;
}

int main(int argc, char** argv) {
    /* IVP test set VDPOL, eps = 1e-6, s = 2, mapped to x(2000), v(2000) for mu = 1000. */
    static const double ref_y[NEQ] = {0.1706167732170483e+01, -0.8928097010247975e+00};
    static double mu = 1000.0;
    /* x(0) = 2, v(0) = 0, FINTIM 2000; steps from FINTIM/NOUT, no DELMIN, CVODE's first step. */
    const struct {
        const char* name;
        Setup s;
    } presets[] = {
        {"deck",
         {NEQ, rhs, &mu, {2.0, 0.0}, {1e-10, 1e-10}, {1e-10, 1e-13}, 2000.0, 20, -1, 0, 0, 1}},
        {"brief",
         {NEQ, rhs, &mu, {2.0, 0.0}, {1e-8, 1e-8}, {1e-10, 1e-10}, 2000.0, 100, -1, 0, 0, 1}},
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
        const char* a = argv[i];
        if (common_option(argc, argv, &i, &o, &reps, &ref_self, &preset)) continue;
        if (!strcmp(a, "--mu") && i + 1 < argc) {
            mu = number(argv[++i], a);
            preset = "custom";
        } else if (!strcmp(a, "--v0") && i + 1 < argc) {
            o.y0[1] = number(argv[++i], a);
            preset = "custom";
        } else {
            fprintf(stderr,
                    "usage: vdpol [deck|brief] [--reps N] [--rtol R[,R]] [--atol A[,A]] [--tend T] "
                    "[--nout K] [--mu MU] [--v0 V] [--hmax H] [--h0 H] "
                    "[--hmin H] [--ref-self]\n");
            return 2;
        }
    }
    if (reps < 1 || o.nout < 1 || !(o.tend > 0) || !(mu > 0)) {
        fprintf(stderr, "vdpol: --reps and --nout must be >= 1, --tend and --mu > 0\n");
        return 2;
    }

    const Timing tm = time_solves(&o, reps);
    const Result r = tm.first;
    printf("Van der Pol mu=%g, CVODE %s (CV_BDF, dense, DQ Jacobian), x(0)=%g v(0)=%.10g, "
           "preset %s\n",
           mu, SUNDIALS_VERSION, o.y0[0], o.y0[1], preset);
    printf("  RELERR %.3g %.3g   ABSERR %.3g %.3g   FINTIM %.6g   outputs %d   max step %.6g\n",
           o.rtol[0], o.rtol[1], o.atol[0], o.atol[1], o.tend, o.nout,
           o.hmax < 0 ? o.tend / o.nout : o.hmax);
    printf("  t = %.6g   x = %.16e   v = %.16e\n", (double)r.t, r.y[0], r.y[1]);
    print_counters(&tm, reps);

    double maxrel = NAN;
    if (mu == 1000.0 && o.y0[0] == 2.0 && o.y0[1] == 0.0 && fabs(r.t - 2000.0) <= 1e-9 * 2000.0) {
        const double ref[NEQ] = {ref_y[0], ref_y[1] / mu};
        maxrel = 0;
        printf("  error vs IVP test set VDPOL (eps=1e-6, s=2, scaled to x(2000), v(2000)):\n");
        for (int i = 0; i < NEQ; ++i) {
            const double e = r.y[i] - ref[i], rel = fabs(e / ref[i]);
            if (rel > maxrel) maxrel = rel;
            printf("    %s: abs %+.3e  rel %.3e\n", i ? "v" : "x", e, rel);
        }
        printf("    max relative error %.3e (%.2f correct digits)\n", maxrel, -log10(maxrel));
    }
    double selfrel = NAN;
    if (ref_self) {
        Setup s = o;
        for (int i = 0; i < NEQ; ++i) {
            s.rtol[i] = 1e-12;
            s.atol[i] = i ? 1e-15 : 1e-12;
        }
        s.bound_scale = 1; /* the reference is the tolerances as written */
        const Result rs = solve(&s);
        selfrel = 0;
        printf("  error vs CVODE itself at RELERR 1e-12, ABSERR 1e-12, 1e-15, same start:\n");
        for (int i = 0; i < NEQ; ++i) {
            const double e = r.y[i] - rs.y[i], rel = fabs(e / rs.y[i]);
            if (rel > selfrel) selfrel = rel;
            printf("    %s: abs %+.3e  rel %.3e   (reference %.16e)\n", i ? "v" : "x", e, rel,
                   rs.y[i]);
        }
        printf("    max relative error %.3e (%.2f correct digits)\n", selfrel, -log10(selfrel));
    }
    char err[32], extra[48];
    snprintf(err, sizeof err, "%.3e", maxrel);
    snprintf(extra, sizeof extra, " selfrelerr=%.3e", selfrel);
    print_result(preset, &tm, err, extra);
    return 0;
}
