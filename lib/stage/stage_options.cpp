#include "stage/stage_options.hpp"

#include <algorithm>

#include "stage/stage_run.hpp"

namespace triax::stage {

std::vector<std::string> other_sections(const std::vector<std::string>& own, bool reads_engine) {
  std::vector<std::string> out;
  for (const auto& s : kStageSections)
    if (std::find(own.begin(), own.end(), s) == own.end()) out.push_back(s);
  if (!reads_engine) out.insert(out.end(), kEngineSections.begin(), kEngineSections.end());
  return out;
}

void write_stage_run_record(const StageOptions& options, int threads, double wall_seconds,
                            std::uint64_t steps_this_run, const protocols::ResumableProtocol& protocol,
                            const dem::System& system) {
  RunFacts facts;
  facts.threads = threads;
  facts.wall_seconds = wall_seconds;
  facts.steps = steps_this_run;
  facts.particles = protocol.particle_count();
  facts.resumed = options.resume;
  facts.timestep = system.timestep();
  facts.density_scale = system.numerics().density_scale;
  write_run_record(options.out, facts);
}

}  // namespace triax::stage
