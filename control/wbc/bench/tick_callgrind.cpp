// One warm tick under callgrind: warm-up ticks uninstrumented, then exactly one
// tick between CALLGRIND_START/STOP_INSTRUMENTATION. Run:
//   valgrind --tool=callgrind --instr-atstart=no build/<dir>/bench/wbc_tick_callgrind full|reduced
// and read "Collected" (Ir) from callgrind's summary.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstring>
#include <memory>

#include "control/wbc/bench/tick_setup.hpp"

int main(int argc, char** argv) {
  using namespace wbc::whole_body;
  using namespace wbc::whole_body::bench;
  const bool reduced = argc > 1 && std::strcmp(argv[1], "reduced") == 0;
  auto ctrl = std::make_unique<Controller>(TickConfig(reduced ? Formulation::kReduced : Formulation::kFull, true));
  const auto q = TickState();
  for (int i = 0; i < 20; ++i) Tick(*ctrl, q, i);
  CALLGRIND_START_INSTRUMENTATION;
  const auto& o = Tick(*ctrl, q, 20);
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("%s tick: status %s, %d QP iterations, n = %d\n", reduced ? "reduced" : "full", ToString(o.status),
              o.iterations, ctrl->NumVariables());
  return o.status == SolveStatus::kOk ? 0 : 1;
}
