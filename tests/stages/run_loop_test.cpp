#include "stage/run_loop.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <string>

#include "core/hash.hpp"
#include "core/input_error.hpp"
#include "dem/system.hpp"
#include "io/content_hash.hpp"
#include "io/data_hash.hpp"
#include "io/state_file.hpp"
#include "io/test_support.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {
namespace {

// The files these runs write and read back are io's.
using namespace triax::io;

namespace fs = std::filesystem;
using dem::Vec3;

// A stand-in for pack/consolidate/shear: a few spheres pressed by servo
// walls for a fixed number of steps, recording a row every 25 steps and a
// state halfway, and able to ask for a stop (as a signal would) at a step.
class ServoRun : public protocols::ResumableProtocol {
 public:
  static constexpr std::uint64_t kTotalSteps = 600;
  static constexpr std::uint64_t kRecordEvery = 25;

  explicit ServoRun(std::optional<std::uint64_t> stop_at = std::nullopt)
      : system_(initial_system()), stop_at_(stop_at) {
    history_.columns = {"step", "time", "wall_z_plus", "stress_z_plus"};
    history_.units = {"1", "s", "m", "Pa"};
  }
  // Resumed: everything the run needs comes from the checkpoint.
  explicit ServoRun(const protocols::ProtocolCheckpoint& c)
      : system_(c.system),
        steps_(static_cast<std::uint64_t>(c.scalars.at("steps"))),
        history_(c.tables.at("history")) {
    if (const auto half = c.states.find("half"); half != c.states.end()) halfway_ = half->second;
  }

  bool advance(std::uint64_t steps) override {
    for (std::uint64_t k = 0; k < steps && !done(); ++k) {
      system_.step();
      ++steps_;
      if (steps_ % kRecordEvery == 0)
        history_.rows.push_back({static_cast<double>(steps_), system_.time(), system_.walls().position[5],
                                 system_.walls().stress(5)});
      if (steps_ == kTotalSteps / 2) halfway_ = system_.state();
      if (stop_at_ && steps_ == *stop_at_) request_stop();
    }
    return done();
  }
  bool done() const override { return steps_ >= kTotalSteps; }
  double fraction_done() const override { return static_cast<double>(steps_) / kTotalSteps; }
  std::string progress_text() const override { return "step " + std::to_string(steps_); }
  std::uint64_t steps_taken() const override { return steps_; }
  std::uint64_t particle_count() const override { return system_.particles().size(); }
  protocols::ProtocolCheckpoint checkpoint() const override {
    ++checkpoints_taken_;
    protocols::ProtocolCheckpoint c{"servo-run", system_.state(), {{"steps", static_cast<double>(steps_)}},
                                    {{"history", history_}}, {}};
    if (halfway_) c.states["half"] = *halfway_;
    return c;
  }

  // The run's result, as a stage would write it.
  void write_result(const std::string& path) const {
    ArtifactWriter writer(path, {"triax-test", "v0", "", {}});
    io::write_state(writer, "/", system_.state(), "servo-run", 1e4);
    if (halfway_) io::write_state(writer, "/states/half", *halfway_, "servo-run", 1e4);
    writer.write_table("/history", history_.columns, history_.rows, history_.units);
    writer.commit();
  }
  int checkpoints_taken() const { return checkpoints_taken_; }

 private:
  static dem::System initial_system() {
    constexpr double r0 = 0.108e-3;
    std::mt19937_64 rng(11);
    const auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
    dem::ParticleSet ps;
    for (int z = 0; z < 2; ++z)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) {
          ps.add(Vec3(x, y, z) * 1.98 * r0 + Vec3::Constant(r0), r0 * (1.0 + 0.04 * u()), dem::Fraction::coarse);
          ps.velocity.back() = 0.02 * Vec3(u(), u(), u());
        }
    dem::Walls walls = dem::make_box_walls(Vec3::Zero(), Vec3::Constant(3.98 * r0));
    for (int w = 0; w < dem::kWallCount; ++w) walls.control[w] = {true, 2.0e4, 0.5, 0.01};
    return dem::System(ps, walls, dem::Material{}, dem::Numerics{});
  }

  dem::System system_;
  std::uint64_t steps_ = 0;
  core::Table history_;
  std::optional<dem::SystemState> halfway_;
  std::optional<std::uint64_t> stop_at_;
  mutable int checkpoints_taken_ = 0;
};

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

using io::testing::error_of;

class RunLoopTest : public ::testing::Test {
 protected:
  void SetUp() override {
    clear_stop_request();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / "run_loop_test" / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    options_.checkpoint_path = file("out.checkpoint.h5");
    options_.chunk_steps = 100;
    options_.checkpoint_interval_seconds = 3600;  // never due within a test
    options_.provenance = {"triax-test", "v0", "a: 1\n", {}};
  }
  void TearDown() override { clear_stop_request(); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  // The bytes of an uninterrupted run's result.
  std::string uninterrupted_result() {
    ServoRun run;
    ProgressLine progress("test");
    EXPECT_EQ(run_resumable(run, options_, progress), RunOutcome::finished);
    run.write_result(file("uninterrupted.h5"));
    return bytes_of(file("uninterrupted.h5"));
  }

  fs::path dir_;
  RunLoopOptions options_;
};

TEST_F(RunLoopTest, FinishingLeavesTheCheckpointForTheStageToRemoveAfterCommit) {
  std::ofstream(options_.checkpoint_path) << "a stale checkpoint";
  ServoRun run;
  ProgressLine progress("test");
  EXPECT_EQ(run_resumable(run, options_, progress), RunOutcome::finished);
  EXPECT_TRUE(run.done());
  EXPECT_EQ(run.steps_taken(), ServoRun::kTotalSteps);
  EXPECT_EQ(run.checkpoints_taken(), 0);
  // The loop never deletes: the stage does, once its result is committed.
  EXPECT_TRUE(fs::exists(options_.checkpoint_path));
  remove_checkpoint(options_.checkpoint_path);
  EXPECT_FALSE(fs::exists(options_.checkpoint_path));
  remove_checkpoint(options_.checkpoint_path);  // absent is fine
}

TEST_F(RunLoopTest, StoppedRunResumesToTheSameBytes) {
  const std::string expected = uninterrupted_result();
  ASSERT_GT(expected.size(), 1000u);

  ServoRun first(310);  // the stop arrives mid-chunk; the loop sees it at step 400
  ProgressLine progress("test");
  EXPECT_EQ(run_resumable(first, options_, progress), RunOutcome::stopped);
  EXPECT_EQ(first.steps_taken(), 400u);
  ASSERT_TRUE(fs::exists(options_.checkpoint_path));
  EXPECT_EQ(first.checkpoints_taken(), 1);

  clear_stop_request();
  const protocols::ProtocolCheckpoint saved = read_checkpoint(options_.checkpoint_path);
  EXPECT_EQ(saved.protocol, "servo-run");
  EXPECT_EQ(saved.scalars.at("steps"), 400.0);
  EXPECT_EQ(saved.states.count("half"), 1u);
  ServoRun resumed(saved);
  ProgressLine progress2("test");
  EXPECT_EQ(run_resumable(resumed, options_, progress2), RunOutcome::finished);
  resumed.write_result(file("resumed.h5"));
  EXPECT_TRUE(bytes_of(file("resumed.h5")) == expected) << "resumed run differs from the uninterrupted one";
}

TEST_F(RunLoopTest, ZeroIntervalCheckpointsEveryChunkWithoutChangingResults) {
  const std::string expected = uninterrupted_result();
  options_.checkpoint_interval_seconds = 0;
  ServoRun run;
  ProgressLine progress("test");
  EXPECT_EQ(run_resumable(run, options_, progress), RunOutcome::finished);
  // 600 steps in chunks of 100: a checkpoint after each chunk but the last.
  EXPECT_EQ(run.checkpoints_taken(), 5);
  run.write_result(file("checkpointed.h5"));
  EXPECT_TRUE(bytes_of(file("checkpointed.h5")) == expected);
}

TEST_F(RunLoopTest, NegativeIntervalWritesOnlyOnAStop) {
  options_.checkpoint_interval_seconds = -1;
  ServoRun run(150);
  ProgressLine progress("test");
  EXPECT_EQ(run_resumable(run, options_, progress), RunOutcome::stopped);
  EXPECT_EQ(run.checkpoints_taken(), 1);
  EXPECT_EQ(read_checkpoint(options_.checkpoint_path).scalars.at("steps"), 200.0);
}

TEST_F(RunLoopTest, ZeroChunkIsRefused) {
  options_.chunk_steps = 0;
  ServoRun run;
  ProgressLine progress("test");
  EXPECT_THROW(run_resumable(run, options_, progress), std::invalid_argument);
}

// ---- the stage helpers around the loop (stage_run.hpp) ---------------------

TEST_F(RunLoopTest, FileHashIsXxh3OfTheBytes) {
  const std::string text(3 << 20, 'x');  // several read blocks
  std::ofstream(file("in.h5"), std::ios::binary) << text;
  EXPECT_EQ(core::file_hash(file("in.h5")), core::hex(core::hash_bytes(text.data(), text.size())));
  std::ofstream(file("empty"), std::ios::binary).flush();
  EXPECT_EQ(core::file_hash(file("empty")), core::hex(core::hash_bytes("", 0)));
  EXPECT_NE(error_of([&] { core::file_hash(file("absent.h5")); }).find(file("absent.h5")), std::string::npos);
  EXPECT_NE(error_of([&] { core::file_hash(dir_.string()); }).find("is a directory"), std::string::npos);
}

TEST_F(RunLoopTest, ProvenanceCarriesParametersAndInputHashes) {
  std::ofstream(file("a.h5")) << "state a";
  std::ofstream(file("b.h5")) << "state b";
  Config config;
  config.get_double("shear.strain_rate_per_s", 1.0, Range{0, 1e9, false, true});
  const Provenance p = make_provenance("triax-shear", config, {file("a.h5"), file("b.h5")});
  EXPECT_EQ(p.program, "triax-shear");
  EXPECT_FALSE(p.program_version.empty());
  EXPECT_EQ(p.parameters_yaml, config.resolved_yaml());
  EXPECT_EQ(p.input_hashes, (std::vector<std::string>{data_hash(file("a.h5")), data_hash(file("b.h5"))}));
  // The same run again gives the same provenance (nothing from the clock).
  const Provenance q = make_provenance("triax-shear", config, {file("a.h5"), file("b.h5")});
  EXPECT_EQ(q.program_version, p.program_version);
  EXPECT_EQ(q.input_hashes, p.input_hashes);
}

TEST_F(RunLoopTest, ResumeRefusesACheckpointOfAnotherRun) {
  write_checkpoint(options_.checkpoint_path, options_.provenance, ServoRun().checkpoint());
  EXPECT_NO_THROW(check_resume(options_.checkpoint_path, options_.provenance));
  Provenance rebuilt = options_.provenance;
  rebuilt.program_version = "v1";
  EXPECT_NO_THROW(check_resume(options_.checkpoint_path, rebuilt));

  Provenance other = options_.provenance;
  other.parameters_yaml = "a: 2\n";
  const std::string message = error_of([&] { check_resume(options_.checkpoint_path, other); });
  EXPECT_NE(message.find(options_.checkpoint_path + " was made with other parameters"), std::string::npos) << message;
  EXPECT_NE(message.find("delete it or rerun without --resume"), std::string::npos) << message;
  other = options_.provenance;
  other.input_hashes = {"0123"};
  EXPECT_NE(error_of([&] { check_resume(options_.checkpoint_path, other); }).find("input files differ"),
            std::string::npos);
  other = options_.provenance;
  other.program = "triax-pack";
  EXPECT_NE(error_of([&] { check_resume(options_.checkpoint_path, other); }).find("other parameters"),
            std::string::npos);
  EXPECT_NE(error_of([&] { check_resume(file("absent.h5"), options_.provenance); }).find("no such file"),
            std::string::npos);
}

TEST_F(RunLoopTest, RunRecordSitsBesideTheArtifact) {
  EXPECT_EQ(checkpoint_path_for("/x/shear.h5"), "/x/shear.checkpoint.h5");
  EXPECT_EQ(run_record_path_for("/x/shear.h5"), "/x/shear.run.yaml");
  EXPECT_EQ(run_record_path_for("/x/shear"), "/x/shear.run.yaml");
  RunFacts facts;
  facts.threads = 4;
  facts.wall_seconds = 2.0;
  facts.steps = 1000;
  facts.particles = 50;
  facts.resumed = true;
  facts.timestep = 1.234567890123e-8;
  facts.density_scale = 1e3;
  write_run_record(file("shear.h5"), facts);
  const YAML::Node record = YAML::LoadFile(file("shear.run.yaml"));
  EXPECT_FALSE(record["host"].as<std::string>().empty());
  EXPECT_EQ(record["threads"].as<int>(), 4);
  EXPECT_EQ(record["wall_seconds"].as<double>(), 2.0);
  EXPECT_EQ(record["steps"].as<std::uint64_t>(), 1000u);
  EXPECT_EQ(record["steps_per_second"].as<double>(), 500.0);
  EXPECT_EQ(record["particle_steps_per_second"].as<double>(), 25000.0);
  EXPECT_TRUE(record["resumed"].as<bool>());
  EXPECT_EQ(record["timestep"].as<double>(), facts.timestep);
  EXPECT_EQ(record["density_scale"].as<double>(), 1e3);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1) << "temporary file left";
}

}  // namespace
}  // namespace triax::stage
