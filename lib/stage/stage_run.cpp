#include "stage/stage_run.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <yaml-cpp/emitter.h>
#include <yaml-cpp/emittermanip.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "core/hash.hpp"
#include "core/input_error.hpp"
#include "io/data_hash.hpp"
#include "io/text_file.hpp"

#ifndef TRIAX_VERSION
#error "TRIAX_VERSION (git describe) must be defined by the build: lib/stage/CMakeLists.txt"
#endif

namespace triax::stage {
namespace {

namespace fs = std::filesystem;

std::string host_name() {
  char name[256] = "";
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

}  // namespace

std::optional<double> available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit)
    if (key == "MemAvailable:") return kib * 1024.0;
  return std::nullopt;
}

io::Provenance make_provenance(const std::string& program, const io::Config& config,
                           const std::vector<std::string>& input_paths) {
  io::Provenance provenance{program, TRIAX_VERSION, config.resolved_yaml(), {}};
  for (const std::string& path : input_paths) provenance.input_hashes.push_back(io::data_hash(path));
  return provenance;
}

void write_run_record(const std::string& out_path, const RunFacts& facts) {
  const double seconds = facts.wall_seconds;
  const double steps_per_second = seconds > 0 ? static_cast<double>(facts.steps) / seconds : 0.0;
  YAML::Emitter yaml;
  yaml.SetDoublePrecision(17);
  yaml << YAML::BeginMap;
  yaml << YAML::Key << "host" << YAML::Value << YAML::DoubleQuoted << host_name();
  yaml << YAML::Key << "threads" << YAML::Value << facts.threads;
  yaml << YAML::Key << "wall_seconds" << YAML::Value << seconds;
  yaml << YAML::Key << "steps" << YAML::Value << facts.steps;
  yaml << YAML::Key << "particles" << YAML::Value << facts.particles;
  yaml << YAML::Key << "steps_per_second" << YAML::Value << steps_per_second;
  yaml << YAML::Key << "particle_steps_per_second" << YAML::Value
       << steps_per_second * static_cast<double>(facts.particles);
  yaml << YAML::Key << "resumed" << YAML::Value << facts.resumed;
  yaml << YAML::Key << "timestep" << YAML::Value << facts.timestep;
  yaml << YAML::Key << "density_scale" << YAML::Value << facts.density_scale;
  yaml << YAML::EndMap;

  io::write_text_atomically(io::run_record_path_for(out_path), std::string(yaml.c_str()) + "\n");
}

void check_resume(const std::string& checkpoint_path, const io::Provenance& now) {
  const io::Provenance then = io::read_provenance(checkpoint_path);
  std::string why;
  if (then.program != now.program)
    why = "it is " + then.program + "'s, not " + now.program + "'s";
  else if (then.parameters_yaml != now.parameters_yaml)
    why = "its parameters differ";
  else if (then.input_hashes != now.input_hashes)
    why = "its input files differ";
  if (!why.empty())
    throw InputError(checkpoint_path + " was made with other parameters (" + why +
                     "); delete it or rerun without --resume");
}

void check_output_path(const std::string& out, const std::string& what, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  if (out.empty()) throw InputError("--out is required: " + what);
  const fs::path parent = fs::absolute(out).parent_path();
  std::error_code error;
  if (!fs::is_directory(parent, error))
    throw InputError("--out = " + out + ": the directory " + parent.string() + " does not exist");
  if (fs::is_directory(out, error)) throw InputError("--out = " + out + " is a directory");
  for (const std::string& in : inputs)
    if (fs::exists(out, error) && fs::equivalent(out, in, error))
      throw InputError("--out = " + out + " is the input --in " + in +
                       ": the result would overwrite it; write " + what + " to another file");
  // The very call the commit will make, now: create a file beside --out.
  // (appended piece by piece: GCC 12 warns falsely on "." + string)
  std::string probe_name(1, '.');
  probe_name += fs::path(out).filename().string();
  probe_name += ".probe-";
  probe_name += std::to_string(::getpid());
  const std::string probe = (parent / probe_name).string();
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0)
    throw InputError("--out = " + out + ": cannot write in the directory " + parent.string() + " (" +
                     std::strerror(errno) + "); nothing was run");
  ::close(fd);
  fs::remove(probe, error);
}

void refuse_forgotten_checkpoint(const std::string& checkpoint_path, bool resume, bool fresh) {
  if (resume && fresh) throw InputError("--resume and --fresh exclude each other: continue the run, or start over");
  std::error_code error;
  if (resume || !std::filesystem::exists(checkpoint_path, error)) return;
  if (!fresh)
    throw InputError(checkpoint_path + " holds an interrupted run of this output: rerun with --resume to continue "
                     "it, or with --fresh to discard it and start over (nothing was changed)");
  std::filesystem::remove(checkpoint_path, error);
  if (error) throw std::runtime_error(checkpoint_path + ": cannot remove it (--fresh): " + error.message());
}

void remove_checkpoint(const std::string& checkpoint_path) {
  std::error_code error;
  std::filesystem::remove(checkpoint_path, error);  // absent is fine
  if (error)
    throw std::runtime_error(checkpoint_path + ": cannot remove the finished run's checkpoint: " + error.message());
}

}  // namespace triax::stage
