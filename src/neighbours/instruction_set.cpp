#include "instruction_set.hpp"

#include "base/input_error.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <stdexcept>

namespace dsph {

namespace {

constexpr InstructionSet all_sets[] = {InstructionSet::baseline, InstructionSet::avx2,
                                       InstructionSet::avx512};

bool runs_here(InstructionSet set) {
  if (set == InstructionSet::baseline)
    return true;
#if DELTASPH_PAIR_LOOP_CLONED
  __builtin_cpu_init();
  if (set == InstructionSet::avx2)
    return __builtin_cpu_supports("x86-64-v3");
  return __builtin_cpu_supports("x86-64-v4");
#else
  return false;
#endif
}

InstructionSet from_environment() {
  const std::vector<InstructionSet> here = instruction_sets_here();
  const char* named = std::getenv("DELTASPH_ISA");
  if (!named || !*named)
    return here.back();
  for (InstructionSet s : here)
    if (instruction_set_name(s) == std::string(named))
      return s;
  throw InputError("DELTASPH_ISA=" + std::string(named) +
                   ": not an instruction set this build and CPU run; one of " +
                   instruction_sets_here_named());
}

} // namespace

std::atomic<int> chosen_pair_loop_instruction_set{-1};

const char* instruction_set_name(InstructionSet set) {
  switch (set) {
  case InstructionSet::avx2:
    return "avx2";
  case InstructionSet::avx512:
    return "avx512";
  default:
    return "baseline";
  }
}

std::vector<InstructionSet> instruction_sets_here() {
  std::vector<InstructionSet> here;
  for (InstructionSet s : all_sets)
    if (runs_here(s))
      here.push_back(s);
  return here;
}

std::string instruction_sets_here_named() {
  std::string list;
  for (InstructionSet s : instruction_sets_here())
    list += (list.empty() ? "" : ", ") + std::string(instruction_set_name(s));
  return list;
}

InstructionSet choose_pair_loop_instruction_set() {
  const InstructionSet set = from_environment();
  chosen_pair_loop_instruction_set.store(static_cast<int>(set), std::memory_order_relaxed);
  return set;
}

void set_pair_loop_instruction_set(InstructionSet set) {
  const std::vector<InstructionSet> here = instruction_sets_here();
  if (std::find(here.begin(), here.end(), set) == here.end())
    throw std::invalid_argument(std::string("instruction set ") + instruction_set_name(set) +
                                ": not run here; one of " + instruction_sets_here_named());
  chosen_pair_loop_instruction_set.store(static_cast<int>(set), std::memory_order_relaxed);
}

} // namespace dsph
