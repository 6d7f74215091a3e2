// The protocols refuse settings by field (protocols/settings_error.hpp);
// the stages name the keys (tests/stages/settings_keys_test.cpp).
#include <gtest/gtest.h>

#include "protocols/consolidate_protocol.hpp"
#include "protocols/settings_error.hpp"
#include "protocols/shear_protocol.hpp"

namespace triax {
namespace {

// The field a validate() call refuses, or "" when it accepts.
template <class Settings>
std::string refused_field(const Settings& settings) {
  try {
    protocols::validate(settings);
  } catch (const protocols::SettingsError& e) {
    EXPECT_EQ(std::string(e.what()), e.field() + ": " + e.message());
    return e.field();
  }
  return "";
}

TEST(SettingsErrorTest, ShearSettingsAreRefusedByTheirField) {
  const protocols::ShearSettings good;
  EXPECT_EQ(refused_field(good), "");
  auto s = good;
  s.servo_gain = 1.5;
  EXPECT_EQ(refused_field(s), "servo_gain");
  s = good;
  s.state_strains = {0.05, 0.01};
  EXPECT_EQ(refused_field(s), "state_strains");
  s = good;
  s.record_interval_strain = 2 * s.final_axial_strain;
  EXPECT_EQ(refused_field(s), "record_interval_strain");
  s = good;
  s.confining_pressure = -1;
  EXPECT_EQ(refused_field(s), "confining_pressure");
}

TEST(SettingsErrorTest, ConsolidationSettingsAreRefusedByTheirField) {
  protocols::ConsolidationSettings good;
  good.pressures = {10e3, 20e3};
  EXPECT_EQ(refused_field(good), "");
  auto s = good;
  s.pressures = {20e3, 10e3};
  EXPECT_EQ(refused_field(s), "pressures");
  s = good;
  s.pressures = {};
  EXPECT_EQ(refused_field(s), "pressures");
  s = good;
  s.stress_tolerance = 1.0;
  EXPECT_EQ(refused_field(s), "stress_tolerance");
  s = good;
  s.friction = -0.1;
  EXPECT_EQ(refused_field(s), "friction");
}

}  // namespace
}  // namespace triax
