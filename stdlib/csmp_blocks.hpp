// CSMP's own function blocks (csmp-language.md §6). Each function's comment states its math;
// the registry (registry.cpp) lists them with their argument counts.
#pragma once

#include "stdlib/inline_blocks.hpp" // LIMIT, INSW, FCNSW, QNTZR, DEADSP, COMPAR, STEP, RAMP, IMPULS, ZHOLD
#include "stdlib/registry.hpp"

namespace csmp::stdlib::blocks {

// --- switching and limiting (§6.3): no memory --------------------------------------------
void outsw(const double* a, int n, double* out); // Y1,Y2=OUTSW(X1,X2)
double and_(const double* a, int n);
double nand(const double* a, int n);
double ior(const double* a, int n);
double nor(const double* a, int n);
double eor(const double* a, int n);
double not_(const double* a, int n);
double equiv(const double* a, int n);
double pick(const double* a, int n); // C > 0 ? A : B

// --- signal sources (§6.4): functions of TIME (the last argument) --------------------------
double sine(const double* a, int n); // SINE(P1,P2,P3)
double step_switch(const double* a, const double* cells, double after);
double impuls_switch(const double* a, const double* cells, double after);
double delay_max_step(const double* a);
// Fixed-step timing checks (sample_timing.cpp, registry.hpp FixedStepCheck).
std::string impuls_fixed_step(const double* a, double delt, double fintim);
std::string pulse_fixed_step(const double* a, double delt, double fintim);
std::string delay_fixed_step(const double* a, double delt, double fintim);
double pulse_switch(const double* a, const double* cells, double after);

// --- function generators (§6.2) -------------------------------------------------------------
double afgen(const double* x, const double* y, int n, double at, int& side);
double nlfgen(const double* x, const double* y, int n, double at, int& side);

// --- memory functions (§6.1, §6.4) ---------------------------------------------------------------
extern const MemoryBlock zhold_block;
extern const MemoryBlock deriv_block;
extern const MemoryBlock delay_block;
extern const MemoryBlock hstrss_block;
extern const MemoryBlock rst_block;
extern const MemoryBlock pulse_block;
extern const MemoryBlock rndgen_block;
extern const MemoryBlock gauss_block;

// --- dynamic blocks (§6.1): integrator states ----------------------------------------------
extern const DynamicBlock intgrl;
extern const DynamicBlock realpl;
extern const DynamicBlock ledlag;
extern const DynamicBlock cmpxpl;
extern const DynamicBlock modint;

} // namespace csmp::stdlib::blocks
