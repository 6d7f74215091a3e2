#include "pipeline/store.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/artifact_paths.hpp"
#include "io/text_file.hpp"

namespace triax::pipeline {
namespace {

namespace fs = std::filesystem;

// The stages' checkpoint of --out out.h5, as the runner runs them.
const std::string kCheckpoint = io::checkpoint_path_for("out.h5");
// Beside it, the logs of the stopped attempts it comes from; it follows the
// checkpoint into the resumed run's directory, and so into runs/KEY.
constexpr const char* kEarlierLogs = "log.earlier-attempts.txt";

std::optional<std::string> read_file(const fs::path& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void make_directories(const fs::path& path) {
  std::error_code error;
  fs::create_directories(path, error);
  if (error) throw std::runtime_error(path.string() + ": cannot create the directory: " + error.message());
}

void remove_tree(const fs::path& path) {
  std::error_code error;
  fs::remove_all(path, error);
  if (error) throw std::runtime_error(path.string() + ": cannot remove: " + error.message());
}

void move_path(const fs::path& from, const fs::path& to) {
  std::error_code error;
  fs::rename(from, to, error);
  if (error) throw std::runtime_error("cannot move " + from.string() + " to " + to.string() + ": " + error.message());
}

// Moves a directory to `to`, replacing what is there: the old one is first
// moved aside, so `to` is at every moment either the old or the new one.
void replace_directory(const fs::path& from, const fs::path& to) {
  make_directories(to.parent_path());
  std::error_code error;
  if (fs::exists(fs::symlink_status(to, error))) {
    const fs::path aside = to.string() + ".old-" + std::to_string(::getpid());
    move_path(to, aside);
    move_path(from, to);
    remove_tree(aside);
  } else {
    move_path(from, to);
  }
}

}  // namespace

Store::Store(const std::string& root) : root_(fs::absolute(root).lexically_normal().string()) {
  while (root_.size() > 1 && root_.back() == '/') root_.pop_back();
}

std::string Store::entry_dir(const std::string& key) const { return root_ + "/runs/" + key; }
std::string Store::output_path(const std::string& key) const { return entry_dir(key) + "/out.h5"; }
std::string Store::config_path(const std::string& key) const { return entry_dir(key) + "/config.yaml"; }
std::string Store::log_path(const std::string& key) const { return entry_dir(key) + "/log.txt"; }

bool Store::has_output(const std::string& key) const {
  std::error_code error;
  return fs::is_regular_file(output_path(key), error);
}

std::optional<std::string> Store::recorded_output_hash(const std::string& key) const {
  std::optional<std::string> text = read_file(entry_dir(key) + "/output.hash");
  if (text) {
    while (!text->empty() && (text->back() == '\n' || text->back() == ' ')) text->pop_back();
  }
  return text;
}

std::optional<std::string> Store::recorded_config(const std::string& key) const {
  return read_file(config_path(key));
}

std::optional<std::string> Store::failure_log(const std::string& key) const {
  const std::string log = root_ + "/failed/" + key + "/log.txt";
  std::error_code error;
  if (!fs::exists(log, error)) return std::nullopt;
  return log;
}

std::string Store::make_run_dir(const std::string& key) const {
  const fs::path dir = root_ + "/tmp/" + key + "." + std::to_string(::getpid());
  remove_tree(dir);
  make_directories(dir);
  return dir.string();
}

void Store::commit_run(const std::string& run_dir, const std::string& key, const std::string& output_hash) const {
  io::write_text_atomically(run_dir + "/output.hash", output_hash + "\n");
  replace_directory(run_dir, entry_dir(key));
  remove_tree(root_ + "/failed/" + key);
  remove_tree(root_ + "/resume/" + key);
}

std::string Store::keep_failure(const std::string& run_dir, const std::string& key) const {
  const fs::path to = root_ + "/failed/" + key;
  replace_directory(run_dir, to);
  return (to / "log.txt").string();
}

void Store::discard_run(const std::string& run_dir) const { remove_tree(run_dir); }

void Store::remove_abandoned_runs() const {
  std::error_code error;
  if (!fs::is_directory(root_ + "/tmp", error)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(root_ + "/tmp")) {
    // tmp/KEY.PID: a run dir (make_run_dir); other entries hold no checkpoint.
    const std::string name = entry.path().filename().string();
    const std::size_t dot = name.rfind('.');
    if (dot != std::string::npos && entry.is_directory(error)) keep_checkpoint(entry.path().string(), name.substr(0, dot));
    remove_tree(entry.path());
  }
}

bool Store::keep_checkpoint(const std::string& run_dir, const std::string& key) const {
  const fs::path from = fs::path(run_dir) / kCheckpoint;
  std::error_code error;
  if (!fs::is_regular_file(from, error)) return false;
  const fs::path dir = root_ + "/resume/" + key;
  make_directories(dir);
  move_path(from, dir / kCheckpoint);  // a rename: the old one is replaced whole
  // The stopped attempt's log, appended to those of the attempts before it.
  std::ifstream log(fs::path(run_dir) / "log.txt", std::ios::binary);
  if (log) {
    std::ofstream earlier(dir / kEarlierLogs, std::ios::binary | std::ios::app);
    earlier << log.rdbuf();
  }
  return true;
}

bool Store::take_checkpoint(const std::string& key, const std::string& run_dir) const {
  if (!has_checkpoint(key)) return false;
  const fs::path dir = root_ + "/resume/" + key;
  move_path(dir / kCheckpoint, fs::path(run_dir) / kCheckpoint);
  std::error_code error;
  if (fs::is_regular_file(dir / kEarlierLogs, error)) move_path(dir / kEarlierLogs, fs::path(run_dir) / kEarlierLogs);
  remove_tree(root_ + "/resume/" + key);
  return true;
}

bool Store::has_checkpoint(const std::string& key) const {
  std::error_code error;
  return fs::is_regular_file(fs::path(root_ + "/resume/" + key) / kCheckpoint, error);
}

std::string Store::named_path(const std::string& plan_name, const std::string& run_id) const {
  return root_ + "/by-name/" + plan_name + "/" + run_id;
}

void Store::link_name(const std::string& plan_name, const std::string& run_id, const std::string& key) const {
  const fs::path link = named_path(plan_name, run_id);
  const fs::path target = "../../runs/" + key;
  std::error_code error;
  if (fs::is_symlink(link, error) && fs::read_symlink(link, error) == target) return;
  make_directories(link.parent_path());
  const fs::path temp = link.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove(temp, error);
  fs::create_symlink(target, temp, error);
  if (error) throw std::runtime_error(link.string() + ": cannot create the link: " + error.message());
  move_path(temp, link);
}

std::string default_store_root() {
  const char* env = std::getenv("TRIAX_STORE");
  return Store(env != nullptr && *env != '\0' ? env : ".triax").root();
}

}  // namespace triax::pipeline
