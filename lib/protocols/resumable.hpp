#pragma once
// A protocol (pack, consolidate, shear) as a resumable computation: it
// advances in chunks of steps and can hand out everything it needs to
// continue, so that a run resumed from a checkpoint produces the same bytes
// as one never interrupted. Files are lib/io's business, not the protocol's.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "core/table.hpp"
#include "dem/system.hpp"

namespace triax::protocols {

using core::Table;

struct ProtocolCheckpoint {
  std::string protocol;                         // "pack", "consolidate", "shear"
  dem::SystemState system;                      // the engine now
  std::map<std::string, double> scalars;        // counters and targets (integers below 2^53 are exact)
  std::map<std::string, Table> tables;          // rows recorded so far
  std::map<std::string, dem::SystemState> states;  // states recorded so far

  // The named scalar. InputError ("pack checkpoint: scalar steps is
  // missing") without it: the file is not a checkpoint of this protocol.
  double scalar(const std::string& name) const {
    const auto it = scalars.find(name);
    if (it == scalars.end()) throw InputError(protocol + " checkpoint: scalar " + name + " is missing");
    return it->second;
  }
};

class ResumableProtocol {
 public:
  virtual ~ResumableProtocol() = default;
  // Step at most `steps` steps; true once the protocol is complete.
  virtual bool advance(std::uint64_t steps) = 0;
  virtual bool done() const = 0;
  // For progress: the share of the work done (0..1, may be a rough
  // estimate; NaN where none is honest, e.g. a search for equilibrium whose
  // unbalanced ratio falls in bursts), what has been reached ("axial strain
  // 5.20 %"), steps and particle count for steps/s.
  virtual double fraction_done() const = 0;
  virtual std::string progress_text() const = 0;
  virtual std::uint64_t steps_taken() const = 0;
  virtual std::uint64_t particle_count() const = 0;
  virtual ProtocolCheckpoint checkpoint() const = 0;
};

}  // namespace triax::protocols
