// triax-fake-stage: a stand-in for a stage program in the runner's tests.
// Takes what the runner gives every stage (--config FILE [--in A.h5 ...]
// --out OUT.h5 --threads N [--quiet] [--resume]) and writes, in milliseconds, an
// artifact that is a deterministic function of its configuration and its
// inputs' bytes:
//   /@value         fake.value + the sum of the inputs' /@value
//   /@label         "fake" (a string: not a quantity)
//   /series         [value, 2 value, 3 value], with attribute scale = value
// and, beside it, OUT.run.yaml (not deterministic: its pid). Keys:
//   fake.value (1), fake.comment (changes the key, not the output),
//   fake.sleep_seconds (0), fake.fail (false: true exits 2 after a few log
//   lines), fake.omit_series (false: true writes no /series), and, as a
//   stepping stage does, fake.steps (0) of fake.step_seconds (0.01) each,
//   OUT.checkpoint.h5 ("step K", text) rewritten after every step: SIGINT
//   or SIGTERM stops it after the step (exit 3), --resume continues from
//   the checkpoint ("resumed at step K" on stderr), and the finished run
//   removes it. The steps do not change the artifact.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/input_error.hpp"
#include "core/run_program.hpp"
#include "io/artifact_file.hpp"
#include "io/config.hpp"
#include "io/data_hash.hpp"
#include "io/text_file.hpp"
#include "stage/program.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace {

struct Options {
  std::optional<std::string> config;
  std::vector<std::string> inputs;
  std::string out;
  int threads = 0;
  bool quiet = false;
  bool resume = false;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int k = 1; k < argc; ++k) {
    const std::string word = argv[k];
    const auto value = [&] {
      if (k + 1 >= argc) throw triax::InputError(word + " needs a value");
      return std::string(argv[++k]);
    };
    if (word == "--config") {
      o.config = value();
    } else if (word == "--in") {
      while (k + 1 < argc && std::string(argv[k + 1]).rfind("--", 0) != 0) o.inputs.emplace_back(argv[++k]);
    } else if (word == "--out") {
      o.out = value();
    } else if (word == "--threads") {
      o.threads = std::stoi(value());
    } else if (word == "--quiet") {
      o.quiet = true;
    } else if (word == "--resume") {
      o.resume = true;
    } else {
      throw triax::InputError("unknown option " + word);
    }
  }
  if (o.out.empty()) throw triax::InputError("--out is required");
  return o;
}

int run(const Options& o) {
  namespace io = triax::io;
  namespace stage = triax::stage;
  io::Config config = stage::load_config(o.config, {});
  const io::Range any{-INFINITY, INFINITY, false, false};
  const double value = config.get_double("fake.value", 1.0, any);
  config.get_string("fake.comment", "");
  const double sleep_seconds = config.get_double("fake.sleep_seconds", 0.0, io::Range{0.0, 60.0});
  const bool fail = config.get_bool("fake.fail", false);
  const bool omit_series = config.get_bool("fake.omit_series", false);
  const long steps = static_cast<long>(config.get_double("fake.steps", 0.0, io::Range{0.0, 1e6}));
  const double step_seconds = config.get_double("fake.step_seconds", 0.01, io::Range{0.0, 10.0});
  config.require_all_used();
  if (!o.quiet) std::cerr << "triax-fake-stage: value " << value << ", " << o.inputs.size() << " input(s)\n";
  if (sleep_seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(sleep_seconds));
  const std::string checkpoint = io::checkpoint_path_for(o.out);
  long step = 0;
  if (o.resume) {
    std::ifstream in(checkpoint);
    std::string word;
    if (!(in >> word >> step) || word != "step") throw triax::InputError(checkpoint + ": no checkpoint to resume");
    std::cerr << "triax-fake-stage: resumed at step " << step << std::endl;
  }
  stage::install_stop_handlers();
  while (step < steps) {
    std::this_thread::sleep_for(std::chrono::duration<double>(step_seconds));
    io::write_text_atomically(checkpoint, "step " + std::to_string(++step) + "\n");
    if (stage::stop_requested()) {
      std::cerr << "triax-fake-stage: stopped at step " << step << std::endl;
      return 3;
    }
  }
  if (fail) {
    for (int line = 1; line <= 12; ++line) std::cerr << "triax-fake-stage: progress line " << line << "\n";
    throw triax::InputError("fake.fail is true: failing on purpose");
  }
  double total = value;
  for (const std::string& input : o.inputs) total += io::read_double_attribute(input, "/", "value");
  // Provenance as a stage's: only what determines the output (not
  // fake.comment, not the thread count).
  const std::string parameters =
      "fake: {value: " + std::to_string(value) + ", omit_series: " + (omit_series ? "true" : "false") + "}\n";
  io::Provenance provenance{"triax-fake-stage", "test", parameters, {}};
  for (const std::string& input : o.inputs) provenance.input_hashes.push_back(io::data_hash(input));
  io::ArtifactWriter writer(o.out, provenance);
  writer.set_attribute("/", "value", total);
  writer.set_attribute("/", "label", "fake");
  if (!omit_series) {
    writer.write_doubles("/series", {3}, {total, 2 * total, 3 * total}, "1");
    writer.set_attribute("/series", "scale", total);
  }
  writer.commit();
  stage::remove_checkpoint(checkpoint);
  io::write_text_atomically(io::run_record_path_for(o.out),
                            "pid: " + std::to_string(::getpid()) + "\nthreads: " + std::to_string(o.threads) + "\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return triax::core::run_program("triax-fake-stage", [&] { return run(parse(argc, argv)); });
}
