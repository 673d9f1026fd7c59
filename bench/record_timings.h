// The CPU time record() costs the render thread, on its own (not the GPU work it records): the first call
// of a new Context, the steady state, and the calls that follow a look change, with and without prepare().
#pragma once

#include "bench/bench_scene.h"

#include <string>
#include <vector>

namespace charcoal::bench {

struct RecordTiming {
    std::string what;
    double ms = 0;
};

std::vector<RecordTiming> measureRecordTimings(offline::HeadlessDevice& device, const BenchScene& scene);

} // namespace charcoal::bench
