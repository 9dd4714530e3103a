// The registry table of every built-in (see registry.hpp). One row per function; adding a
// block means adding its function and one row here.
#include "stdlib/registry.hpp"

#include "stdlib/csmp_blocks.hpp"
#include "stdlib/fortran_intrinsics.hpp"

#include <array>
#include <cctype>
#include <deque>
#include <string>

namespace csmp::stdlib {

namespace {

namespace f = fortran;
namespace b = blocks;

constexpr int kAny = -1;

Builtin pure(std::string_view name, int lo, int hi, PureFn fn, std::string_view math,
             unsigned implicit = kNone) {
    return Builtin{name, lo, hi, implicit, fn, nullptr, math};
}
Builtin memory(std::string_view name, int args, const MemoryBlock& block, std::string_view math,
               unsigned implicit = kNone) {
    Builtin b{name, args, args, implicit, nullptr, nullptr, math};
    b.memory = &block;
    return b;
}
Builtin table(std::string_view name, TableFn fn, std::string_view math) {
    Builtin b{name, 2, 2, kNone, nullptr, nullptr, math};
    b.table = fn;
    return b;
}
Builtin multi(std::string_view name, int args, int outputs, MultiFn fn, std::string_view math) {
    Builtin b{name, args, args, kNone, nullptr, nullptr, math};
    b.multi = fn;
    b.outputs = outputs;
    return b;
}
Builtin implicit_loop(std::string_view name, std::string_view math) {
    Builtin b{name, 3, 3, kNone, nullptr, nullptr, math};
    b.implicit_loop = true;
    return b;
}
// A Fortran function whose result is INTEGER (it takes part in integer arithmetic, D8).
Builtin ipure(std::string_view name, int lo, int hi, PureFn fn, std::string_view math) {
    Builtin b = pure(name, lo, hi, fn, math);
    b.integer_result = true;
    return b;
}
Builtin switching(Builtin b, NextSwitchFn fn) {
    b.next_switch = fn;
    return b;
}
Builtin step_bounding(Builtin b, MaxStepFn fn) {
    b.max_step = fn;
    return b;
}
Builtin fixed_step_checked(Builtin b, FixedStepCheck fn) {
    b.fixed_step = fn;
    return b;
}
Builtin dynamic(std::string_view name, int args, const DynamicBlock& block, std::string_view math) {
    return Builtin{name, args, args, kNone, nullptr, &block, math};
}
// Its value is piecewise constant, changing only at sampling or switching instants.
Builtin held(Builtin b) {
    b.piecewise_constant = true;
    return b;
}

// clang-format off
const std::array kTable = {
    // CSMP dynamic blocks (§6.1)
    dynamic("INTGRL", 2, b::intgrl, "Y=INTGRL(IC,X): dY/dt=X, Y(0)=IC"),
    dynamic("REALPL", 3, b::realpl, "Y=REALPL(IC,P,X): P*dY/dt+Y=X, Y(0)=IC"),
    dynamic("LEDLAG", 3, b::ledlag, "Y=LEDLAG(P1,P2,X): P2*dY/dt+Y=P1*dX/dt+X, i.e. (1+P1*s)/(1+P2*s); Y(0)=X(0)"),
    dynamic("CMPXPL", 5, b::cmpxpl, "Y=CMPXPL(IC1,IC2,P1,P2,X): Y''+2*P1*P2*Y'+P2**2*Y=X, Y(0)=IC1, Y'(0)=IC2"),
    dynamic("MODINT", 4, b::modint, "Y=MODINT(IC,X1,X2,X3): X1>0: dY/dt=X3; else X2>0: Y=IC; else Y held; Y(0)=IC"),
    // CSMP memory functions (§6.1, §6.4)
    held(memory("ZHOLD", 2, b::zhold_block, "Y=ZHOLD(X1,X2): X2 sampled while X1>0, held otherwise; Y(0)=0")),
    memory("DERIV", 2, b::deriv_block, "Y=DERIV(IC,X): dX/dt over the last accepted step, Y(0)=IC", kTime),
    fixed_step_checked(step_bounding(memory("DELAY", 3, b::delay_block, "Y=DELAY(N,P,X): X(TIME-P) from N+1 samples; 0 before TIME=P", kTime), b::delay_max_step), b::delay_fixed_step),
    memory("HSTRSS", 4, b::hstrss_block, "Y=HSTRSS(IC,P1,P2,X): backlash: X rising pushes Y up to X-P2, X falling down to X-P1, else Y held; Y(0)=IC"),
    held(memory("RST", 3, b::rst_block, "Y=RST(X1,X2,X3): flip-flop: X1>0: Y=0; else X2>0: Y=1; else X3>0: Y toggles; else Y held; Y(0)=0")),
    fixed_step_checked(held(switching(memory("PULSE", 2, b::pulse_block, "Y=PULSE(P,X): 1 from a trigger X>0 through T+P (T the last time X>0), else 0", kTime | kDelt), b::pulse_switch)), b::pulse_fixed_step),
    memory("RNDGEN", 1, b::rndgen_block, "Y=RNDGEN(P): uniform noise on (0,1), seed P (RANDU)", kTime),
    memory("GAUSS", 3, b::gauss_block, "Y=GAUSS(P1,P2,P3): normal noise, seed P1, mean P2, s.d. P3", kTime),
    implicit_loop("IMPL", "Y=IMPL(IC,ERRB,FOFY): the statements from here to FOFY iterated until "
                          "|FOFY-Y| <= ERRB*max(|Y|,1)"),
    // csmp's extension: the same loop solved by the secant method (docs/language.md 3.6)
    implicit_loop("IMPLSC", "Y=IMPLSC(IC,ERRB,FOFY): IMPL, each next Y by the secant method on "
                            "FOFY-Y=0 (converges also where |dFOFY/dY| >= 1)"),
    // CSMP function generators (§6.2)
    table("AFGEN", b::afgen, "Y=AFGEN(TABLE,X): linear interpolation in a FUNCTION table"),
    table("NLFGEN", b::nlfgen, "Y=NLFGEN(TABLE,X): quadratic interpolation in a FUNCTION table"),
    // CSMP switching and limiting (§6.3)
    pure("LIMIT", 3, 3, b::limit, "Y=LIMIT(P1,P2,X): X clipped to [P1,P2]"),
    pure("INSW", 3, 3, b::insw, "Y=INSW(X1,X2,X3): X2 if X1<0 else X3"),
    pure("FCNSW", 4, 4, b::fcnsw, "Y=FCNSW(X1,X2,X3,X4): X2 if X1<0, X3 if X1=0, X4 if X1>0"),
    held(pure("QNTZR", 2, 2, b::qntzr, "Y=QNTZR(P,X): k*P for (k-1/2)*P < X <= (k+1/2)*P; X itself when P=0")),
    pure("DEADSP", 3, 3, b::deadsp, "Y=DEADSP(P1,P2,X): 0 inside [P1,P2], X-P1 below, X-P2 above"),
    held(pure("COMPAR", 2, 2, b::compar, "Y=COMPAR(X1,X2): 0 if X1<X2 else 1")),
    multi("OUTSW", 2, 2, b::outsw, "Y1,Y2=OUTSW(X1,X2): X1<0: Y1=X2, Y2=0; else Y1=0, Y2=X2"),
    held(pure("AND", 2, 2, b::and_, "1 if X1>0 and X2>0, else 0")),
    held(pure("NAND", 2, 2, b::nand, "0 if X1>0 and X2>0, else 1")),
    held(pure("IOR", 2, 2, b::ior, "1 if X1>0 or X2>0, else 0")),
    held(pure("NOR", 2, 2, b::nor, "1 if X1<=0 and X2<=0, else 0")),
    held(pure("EOR", 2, 2, b::eor, "1 if exactly one of X1, X2 is >0, else 0")),
    held(pure("NOT", 1, 1, b::not_, "1 if X<=0, else 0")),
    held(pure("EQUIV", 2, 2, b::equiv, "1 if X1, X2 are both >0 or both <=0, else 0")),
    // CSMP signal sources (§6.4)
    held(switching(pure("STEP", 1, 1, b::step, "Y=STEP(P): 0 for TIME<P, 1 for TIME>=P", kTime), b::step_switch)),
    switching(pure("RAMP", 1, 1, b::ramp, "Y=RAMP(P): 0 for TIME<P, TIME-P for TIME>=P", kTime), b::step_switch),
    switching(pure("SINE", 3, 3, b::sine, "Y=SINE(P1,P2,P3): sin(P2*(TIME-P1)+P3) for TIME>=P1, else 0", kTime), b::step_switch),
    fixed_step_checked(held(switching(pure("IMPULS", 2, 2, b::impuls, "Y=IMPULS(P1,P2): 1 at TIME=P1+k*P2 in accepted passes, else 0",
         kTime | kDelt | kKeep), b::impuls_switch)), b::impuls_fixed_step),

    // Fortran intrinsics (§6.5)
    pure("ABS", 1, 1, f::abs_, "|X|"),
    ipure("IABS", 1, 1, f::iabs, "|INT(X)|"),
    pure("AINT", 1, 1, f::aint, "X truncated toward zero"),
    ipure("INT", 1, 1, f::int_, "X truncated toward zero, as an INTEGER"),
    ipure("IFIX", 1, 1, f::int_, "X truncated toward zero, as an INTEGER"),
    ipure("NINT", 1, 1, f::nint, "nearest INTEGER to X (halves away from zero)"),
    pure("ANINT", 1, 1, f::anint, "nearest whole number to X (halves away from zero), REAL"),
    pure("FLOAT", 1, 1, f::float_, "REAL of X"),
    pure("REAL", 1, 1, f::float_, "REAL of X"),
    pure("AMOD", 2, 2, f::amod, "A-AINT(A/B)*B"),
    ipure("MOD", 2, 2, f::mod, "INT(A)-(INT(A)/INT(B))*INT(B): the INTEGER remainder, sign of A"),
    pure("AMAX1", 2, kAny, f::amax1, "largest argument"),
    pure("AMIN1", 2, kAny, f::amin1, "smallest argument"),
    ipure("MAX1", 2, kAny, f::max1, "INTEGER of the largest argument"),
    ipure("MIN1", 2, kAny, f::min1, "INTEGER of the smallest argument"),
    ipure("MAX0", 2, kAny, f::max0, "largest INTEGER argument"),
    ipure("MIN0", 2, kAny, f::min0, "smallest INTEGER argument"),
    pure("AMAX0", 2, kAny, f::amax0, "REAL of the largest INTEGER argument"),
    pure("AMIN0", 2, kAny, f::amin0, "REAL of the smallest INTEGER argument"),
    pure("MAX", 2, kAny, f::amax1, "largest argument"),
    pure("MIN", 2, kAny, f::amin1, "smallest argument"),
    pure("SIGN", 2, 2, f::sign, "|A| with the sign of B"),
    ipure("ISIGN", 2, 2, f::isign, "|INT(A)| with the sign of INT(B)"),
    pure("DIM", 2, 2, f::dim, "max(A-B,0)"),
    ipure("IDIM", 2, 2, f::idim, "max(INT(A)-INT(B),0)"),
    pure("SQRT", 1, 1, f::sqrt_, "square root"),
    pure("EXP", 1, 1, f::exp_, "e**X"),
    pure("ALOG", 1, 1, f::alog, "natural logarithm"),
    pure("LOG", 1, 1, f::alog, "natural logarithm"),
    pure("ALOG10", 1, 1, f::alog10, "common logarithm"),
    pure("LOG10", 1, 1, f::alog10, "common logarithm"),
    pure("SIN", 1, 1, f::sin_, "sine (radians)"),
    pure("COS", 1, 1, f::cos_, "cosine (radians)"),
    pure("TAN", 1, 1, f::tan_, "tangent (radians)"),
    pure("ATAN", 1, 1, f::atan_, "arc tangent (radians)"),
    pure("ATAN2", 2, 2, f::atan2_, "arc tangent of A/B, quadrant from the signs"),
    pure("ARSIN", 1, 1, f::asin_, "arc sine"),
    pure("ASIN", 1, 1, f::asin_, "arc sine"),
    pure("ARCOS", 1, 1, f::acos_, "arc cosine"),
    pure("ACOS", 1, 1, f::acos_, "arc cosine"),
    pure("SINH", 1, 1, f::sinh_, "hyperbolic sine"),
    pure("COSH", 1, 1, f::cosh_, "hyperbolic cosine"),
    pure("TANH", 1, 1, f::tanh_, "hyperbolic tangent"),
};
// clang-format on

// The registry proper: the table above, then every native function registered at run time
// (`--load`). A deque, so a Builtin's address never changes once handed out.
std::deque<Builtin>& registry() {
    static std::deque<Builtin> entries(kTable.begin(), kTable.end());
    return entries;
}

std::deque<std::string>& native_names() {
    static std::deque<std::string> names; // the text behind native entries' string_views
    return names;
}

} // namespace

const Builtin* find(std::string_view name) {
    const auto& r = registry();
    // The newest entry of a name wins: a native function replaces a built-in it is named after.
    for (auto it = r.rbegin(); it != r.rend(); ++it) {
        if (it->name == name) return &*it;
    }
    return nullptr;
}

const std::deque<Builtin>& all() {
    return registry();
}

void register_native(std::string_view name, int args, PureFn fn, std::string_view math) {
    std::string upper(name);
    for (auto& c : upper)
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    native_names().push_back(std::move(upper));
    const std::string_view stored = native_names().back();
    native_names().push_back(std::string(math));
    Builtin b = pure(stored, args, args, fn, native_names().back());
    b.native = true;
    registry().push_back(b);
}

} // namespace csmp::stdlib
