// The instruction sets the pair loops and the neighbour search are compiled for, and
// which of them runs: the widest this CPU has, or the one DELTASPH_ISA names. Each does
// the same operations in the same order on the same four lanes (lanes.hpp) with fused
// multiply-add off, so the choice changes the speed and not one bit of a result.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#if defined(DELTASPH_PAIR_LOOP_CLONES) && defined(__x86_64__) && defined(__GNUC__)
#define DELTASPH_PAIR_LOOP_CLONED 1
#else
#define DELTASPH_PAIR_LOOP_CLONED 0
#endif

namespace dsph {

enum class InstructionSet { baseline, avx2, avx512 };

// "baseline" (the build's own flags, x86-64-v2 by default), "avx2" (x86-64-v3),
// "avx512" (x86-64-v4).
const char* instruction_set_name(InstructionSet set);
// The sets compiled into this build that this CPU runs, narrowest first.
std::vector<InstructionSet> instruction_sets_here();
// Their names, "baseline, avx2, avx512".
std::string instruction_sets_here_named();
// The set the loops run: at the first call, DELTASPH_ISA's if the environment names one
// (InputError for a name that is unknown or that this CPU or build lacks, with the list),
// the widest of instruction_sets_here() otherwise. Called once per particle and list,
// so inline: one relaxed load once chosen.
InstructionSet choose_pair_loop_instruction_set();
extern std::atomic<int> chosen_pair_loop_instruction_set; // -1 until chosen
inline InstructionSet pair_loop_instruction_set() {
  const int set = chosen_pair_loop_instruction_set.load(std::memory_order_relaxed);
  return set < 0 ? choose_pair_loop_instruction_set() : static_cast<InstructionSet>(set);
}
// Chooses the set (tests); std::invalid_argument for one not in instruction_sets_here().
void set_pair_loop_instruction_set(InstructionSet set);

// f() compiled once for each set and run in the chosen one. f must be inlined into each
// copy: mark it, and what it calls of the loop, always_inline. AVX-512's 32 registers
// hold a particle's sums and the loop's constants without spilling.
template <class F> decltype(auto) run_in_baseline(F& f) {
  return f();
}
#if DELTASPH_PAIR_LOOP_CLONED
template <class F> __attribute__((target("arch=x86-64-v3"))) decltype(auto) run_in_avx2(F& f) {
  return f();
}
template <class F> __attribute__((target("arch=x86-64-v4"))) decltype(auto) run_in_avx512(F& f) {
  return f();
}
#endif
template <class F> decltype(auto) in_chosen_instruction_set(F&& f) {
#if DELTASPH_PAIR_LOOP_CLONED
  switch (pair_loop_instruction_set()) {
  case InstructionSet::avx512:
    return run_in_avx512(f);
  case InstructionSet::avx2:
    return run_in_avx2(f);
  default:
    break;
  }
#endif
  return run_in_baseline(f);
}

} // namespace dsph
