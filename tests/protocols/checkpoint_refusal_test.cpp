// A protocol refuses a checkpoint it cannot continue from as bad input
// (InputError, exit 2), saying why; the stage adds the file's name
// (stage::resume_from, tests/stages/checkpoint_file_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "core/input_error.hpp"
#include "protocols/consolidate_protocol.hpp"
#include "protocols/pack_protocol.hpp"
#include "protocols/shear_protocol.hpp"

namespace triax {
namespace {

// The message of the InputError that make() throws ("" if none; any other
// exception fails the test).
template <class Make>
std::string refusal(Make make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

protocols::ProtocolCheckpoint checkpoint_of(const std::string& protocol) {
  protocols::ProtocolCheckpoint c;
  c.protocol = protocol;
  return c;
}

TEST(CheckpointRefusal, EachProtocolRefusesAnotherProtocolsCheckpointAsBadInput) {
  const protocols::ProtocolCheckpoint shear = checkpoint_of("shear");
  const protocols::ProtocolCheckpoint pack = checkpoint_of("pack");
  EXPECT_EQ(refusal([&] { protocols::PackProtocol p(shear, protocols::PackSettings{}); }),
            "pack checkpoint: made by protocol 'shear', not 'pack'");
  EXPECT_EQ(refusal([&] { protocols::ShearProtocol p(pack, protocols::ShearSettings{}); }),
            "checkpoint is of protocol 'pack', not 'shear'");
  EXPECT_NE(refusal([&] { protocols::ConsolidationProtocol p(pack, protocols::ConsolidationSettings{}); }), "");
}

TEST(CheckpointRefusal, APackCheckpointOfOtherSettingsIsRefusedAsBadInput) {
  protocols::ProtocolCheckpoint c = checkpoint_of("pack");
  const protocols::PackSettings settings;
  c.scalars = {{"target_stress", settings.pressure * 2},
               {"check_interval", static_cast<double>(settings.check_interval)},
               {"precompression_factor", settings.precompression_factor},
               {"settle_window", static_cast<double>(settings.settle_window)},
               {"settle_void_ratio_change", settings.settle_void_ratio_change}};
  EXPECT_NE(refusal([&] { protocols::PackProtocol p(c, settings); }).find("made with another pressure"),
            std::string::npos);
}

}  // namespace
}  // namespace triax
