// A stage names the key it read a protocol's refused field from
// (stage/settings_keys.hpp).
#include "stage/settings_keys.hpp"

#include <gtest/gtest.h>

#include "protocols/shear_protocol.hpp"

namespace triax {
namespace {

TEST(SettingsKeysTest, TheStageNamesTheKeyAndPassesOtherValuesThrough) {
  const stage::KeyOfField keys = {{"servo_gain", "shear.servo_gain"}};
  auto s = protocols::ShearSettings{};
  s.servo_gain = 2;
  try {
    stage::with_keys(keys, "run.yaml", [&] { protocols::validate(s); });
    FAIL() << "accepted a servo gain of 2";
  } catch (const protocols::SettingsError&) {
    FAIL() << "the field left the stage unnamed";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "run.yaml (or --set): shear.servo_gain: must be in (0, 1]");
  }
  // A field without a key keeps its own name; a value comes back as it was.
  s = protocols::ShearSettings{};
  s.servo_max_wall_travel = 0;
  EXPECT_THROW(
      try { stage::with_keys(keys, "run.yaml", [&] { protocols::validate(s); }); } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("servo_max_wall_travel: must be"), std::string::npos) << e.what();
        throw;
      },
      InputError);
  EXPECT_EQ(stage::with_keys(keys, "run.yaml", [] { return 42; }), 42);
}

}  // namespace
}  // namespace triax
