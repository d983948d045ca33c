// The decoder's symbol loop, built twice: for the x86-64 baseline and for processors with
// LZCNT, BMI1 and BMI2, chosen once at start-up. Both copies come from the one template
// (ArithCoder::DecodeSymbols); only the instructions the compiler may use differ.
#include "codec/arith.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#define FBA_SYMBOL_LOOP_DISPATCH 1
#endif

namespace fba::codec {
namespace {

[[gnu::always_inline]] inline int Run(ArithCoder& coder, BitReader& in, std::span<AcModel> models, int* symbols) {
  return coder.DecodeSymbols(in, models, [symbols](size_t i, int s) { symbols[i] = s; });
}

using SymbolLoop = int (*)(ArithCoder&, BitReader&, std::span<AcModel>, int*);

#ifdef FBA_SYMBOL_LOOP_DISPATCH
// Counting leading and trailing zeros and shifting by a register are one instruction each
// with these (instead of BSR plus a correction, or a shift through CL): the chain from one
// symbol's interval to the next one's goes through several of them.
[[gnu::target("lzcnt,bmi,bmi2")]] int RunWithBitManipulation(ArithCoder& coder, BitReader& in,
                                                              std::span<AcModel> models, int* symbols) {
  return Run(coder, in, models, symbols);
}

bool HasBitManipulation() {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (__get_cpuid_max(0, nullptr) < 7) return false;
  __cpuid_count(7, 0, eax, ebx, ecx, edx);
  const bool bmi1 = (ebx >> 3) & 1u, bmi2 = (ebx >> 8) & 1u;
  if (!__get_cpuid(0x80000001u, &eax, &ebx, &ecx, &edx)) return false;
  const bool lzcnt = (ecx >> 5) & 1u;  // ABM
  return bmi1 && bmi2 && lzcnt;
}
#endif

SymbolLoop ChooseSymbolLoop() {
#ifdef FBA_SYMBOL_LOOP_DISPATCH
  if (HasBitManipulation()) return RunWithBitManipulation;
#endif
  return DecodeSymbolsToBaseline;
}

const SymbolLoop kSymbolLoop = ChooseSymbolLoop();

}  // namespace

int DecodeSymbolsToBaseline(ArithCoder& coder, BitReader& in, std::span<AcModel> models, int* symbols) {
  return Run(coder, in, models, symbols);
}

int DecodeSymbolsTo(ArithCoder& coder, BitReader& in, std::span<AcModel> models, int* symbols) {
  return kSymbolLoop(coder, in, models, symbols);
}

bool DecodeSymbolsToUsesBitManipulation() { return kSymbolLoop != DecodeSymbolsToBaseline; }

}  // namespace fba::codec
