#include "pipeline/lock_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <map>

#include "io/text_file.hpp"
#include "pipeline/runs_file.hpp"
#include "io/yaml_text.hpp"

namespace triax::pipeline {

std::string lock_path_for(const Plan& plan) {
  return (std::filesystem::path(plan.directory.empty() ? "." : plan.directory) / (plan.name + ".lock")).string();
}

LockFile read_lock_file(const std::string& path) {
  LockFile lock;
  for (const RunsFileEntry& run :
       read_runs_file(path, "the lock file", {"key", "program", "program_hash", "config_hash", "inputs", "output"})) {
    const std::string where = "runs." + run.id;
    LockEntry entry;
    std::map<std::string, std::string*> text = {{"key", &entry.key},
                                                {"program", &entry.program},
                                                {"program_hash", &entry.program_hash},
                                                {"config_hash", &entry.config_hash},
                                                {"output", &entry.output}};
    for (const MapEntry& field : run.fields) {
      if (field.key != "inputs") {
        *text.at(field.key) = scalar_text(field.value, field.key_at, where + "." + field.key, "a string");
        text.erase(field.key);
        continue;
      }
      if (field.value.node.IsNull()) continue;
      if (!field.value.node.IsSequence())
        fail(field.value_at(), where + ".inputs must be a list of {id, output}, not " + io::yaml_text(field.value.node));
      for (const YAML::Node& item : field.value.node) {
        const SourceNode input{item, path};
        const std::vector<MapEntry> parts = map_entries(input, field.key_at, where + ".inputs[]");
        require_known_keys(parts, {"id", "output"});
        InputHash hash;
        for (const MapEntry& part : parts)
          (part.key == "id" ? hash.id : hash.output) =
              scalar_text(part.value, part.key_at, where + ".inputs[]." + part.key, "a string");
        if (hash.id.empty() || hash.output.empty())
          fail(input.where(field.key_at), where + ".inputs[] needs both id and output");
        entry.inputs.push_back(hash);
      }
    }
    if (!text.empty()) fail(run.at, where + "." + text.begin()->first + " is missing");
    lock.runs[run.id] = std::move(entry);
  }
  return lock;
}

std::string lock_file_text(const LockFile& lock) {
  // Hashes double-quoted: an all-digit one must stay a string to every reader.
  return runs_file_text("written by `triax run`: what every finished run was made of; commit it", lock.runs,
                        [](YAML::Emitter& yaml, const LockEntry& entry) {
                          yaml << YAML::Key << "key" << YAML::Value << YAML::DoubleQuoted << entry.key;
                          yaml << YAML::Key << "program" << YAML::Value << entry.program;
                          yaml << YAML::Key << "program_hash" << YAML::Value << YAML::DoubleQuoted
                               << entry.program_hash;
                          yaml << YAML::Key << "config_hash" << YAML::Value << YAML::DoubleQuoted
                               << entry.config_hash;
                          yaml << YAML::Key << "inputs" << YAML::Value;
                          if (entry.inputs.empty()) yaml << YAML::Flow;  // `inputs: []`
                          yaml << YAML::BeginSeq;
                          for (const InputHash& input : entry.inputs)
                            yaml << YAML::BeginMap << YAML::Key << "id" << YAML::Value << input.id << YAML::Key
                                 << "output" << YAML::Value << YAML::DoubleQuoted << input.output << YAML::EndMap;
                          yaml << YAML::EndSeq;
                          yaml << YAML::Key << "output" << YAML::Value << YAML::DoubleQuoted << entry.output;
                        });
}

void write_lock_file(const std::string& path, const LockFile& lock) {
  io::write_text_atomically(path, lock_file_text(lock));
}

std::string lock_file_flock_path(const std::string& path) { return path + ".flock"; }

void record_lock_entry(const std::string& path, const std::string& run_id, const LockEntry& entry) {
  const std::string side = lock_file_flock_path(path);
  const int fd = ::open(side.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(side + ": cannot open: " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }  // releases the flock
  } closer{fd};
  while (::flock(fd, LOCK_EX) != 0) {
    if (errno != EINTR) throw std::runtime_error(side + ": cannot lock: " + std::strerror(errno));
  }
  LockFile lock = read_lock_file(path);
  const auto known = lock.runs.find(run_id);
  if (known != lock.runs.end() && known->second == entry) return;
  lock.runs[run_id] = entry;
  write_lock_file(path, lock);
}

}  // namespace triax::pipeline
