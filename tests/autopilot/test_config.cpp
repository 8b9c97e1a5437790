// deploy/autopilot.json and its loader: the shipped file documents every parameter with the
// library's defaults, and every kind of mistake is refused with the file and key named.

#include <autopilot/config.hpp>
#include <flight/json_config.hpp>

#include <gtest/gtest.h>

#include <string>

namespace {

using autopilot::AutopilotConfig;
using nlohmann::json;

const std::string shipped = std::string(FLIGHT_SOURCE_DIR) + "/deploy/autopilot.json";

AutopilotConfig parse(const json& document) {
  return autopilot::parse_autopilot_config(flight::ConfigNode::from_json(document, "test.json"));
}

// The ConfigError message for a document, or "" if it loads.
std::string error_of(const json& document) {
  try {
    parse(document);
  } catch (const flight::ConfigError& e) {
    return e.what();
  }
  return "";
}

json one_parameter(const std::string& name, const json& entry) {
  return {{"parameters", {{name, entry}}}};
}

TEST(AutopilotConfigFile, ShippedFileLoadsToTheLibraryDefaults) {
  const AutopilotConfig file = autopilot::load_autopilot_config(shipped);
  const AutopilotConfig defaults = autopilot::default_autopilot_config();
  EXPECT_EQ(file.roll_rate.bandwidth_rad_s, defaults.roll_rate.bandwidth_rad_s);
  EXPECT_EQ(file.yaw_rate.damping, defaults.yaw_rate.damping);
  EXPECT_EQ(file.bandwidth_separation, defaults.bandwidth_separation);
  EXPECT_TRUE(file.overrides.empty());
  // And it is exactly the documented document the library writes (no drift between them).
  EXPECT_EQ(flight::ConfigNode::load_file(shipped).json(),
            json::parse(autopilot::default_autopilot_config_document().dump()));
}

TEST(AutopilotConfigFile, DefaultsHoldEveryParameterInsideItsRange) {
  // Writing the defaults as values must load: each default lies within its own min/max.
  EXPECT_EQ(error_of(json::parse(autopilot::default_autopilot_config_document().dump())), "");
}

TEST(AutopilotConfigFile, AValueReplacesTheDefaultAndAnOmittedParameterKeepsIt) {
  const AutopilotConfig c = parse(one_parameter("roll_rate_bandwidth_rad_s", {{"value", 12.5}}));
  EXPECT_EQ(c.roll_rate.bandwidth_rad_s, 12.5);
  EXPECT_EQ(c.pitch_rate.bandwidth_rad_s, autopilot::default_autopilot_config().pitch_rate.bandwidth_rad_s);
}

TEST(AutopilotConfigFile, OutOfRangeValueNamesFileKeyAndRange) {
  const std::string e = error_of(one_parameter("roll_rate_damping", {{"value", 7.0}}));
  EXPECT_NE(e.find("test.json"), std::string::npos) << e;
  EXPECT_NE(e.find("parameters.roll_rate_damping.value"), std::string::npos) << e;
  EXPECT_NE(e.find("[0.2, 3]"), std::string::npos) << e;
}

TEST(AutopilotConfigFile, WrongTypeIsRefused) {
  const std::string e = error_of(one_parameter("roll_rate_damping", {{"value", "high"}}));
  EXPECT_NE(e.find("parameters.roll_rate_damping.value"), std::string::npos) << e;
  EXPECT_NE(e.find("string"), std::string::npos) << e;
}

TEST(AutopilotConfigFile, MisspeltParameterIsRefusedNotIgnored) {
  const std::string e = error_of(one_parameter("roll_rate_bandwith_rad_s", {{"value", 10.0}}));
  EXPECT_NE(e.find("unknown key(s): roll_rate_bandwith_rad_s"), std::string::npos) << e;
}

TEST(AutopilotConfigFile, DocumentedRangeThatDisagreesWithTheLibraryIsRefused) {
  const std::string e =
      error_of(one_parameter("yaw_rate_bandwidth_rad_s", {{"value", 4.0}, {"max", 1000.0}}));
  EXPECT_NE(e.find("parameters.yaw_rate_bandwidth_rad_s.max"), std::string::npos) << e;
  EXPECT_NE(e.find("200"), std::string::npos) << e;
}

TEST(AutopilotConfigFile, MissingValueIsRefused) {
  const std::string e = error_of(one_parameter("yaw_rate_damping", {{"default", 0.8}}));
  EXPECT_NE(e.find("parameters.yaw_rate_damping.value: missing"), std::string::npos) << e;
}

TEST(AutopilotConfigFile, OverridesAreReadAndUnknownLoopsOrGainsRefused) {
  const AutopilotConfig c =
      parse({{"parameters", json::object()},
             {"overrides", {{"roll_rate", {{"kp", 50.0}, {"kd", 1.0}}}, {"altitude", {{"kp", 0.4}}}}}});
  ASSERT_EQ(c.overrides.count("roll_rate"), 1u);
  EXPECT_EQ(*c.overrides.at("roll_rate").kp, 50.0);
  EXPECT_FALSE(c.overrides.at("roll_rate").ki.has_value());
  EXPECT_EQ(*c.overrides.at("altitude").kp, 0.4);

  const std::string unknown_loop =
      error_of({{"parameters", json::object()}, {"overrides", {{"roll", {{"kp", 1.0}}}}}});
  EXPECT_NE(unknown_loop.find("overrides: unknown key(s): roll"), std::string::npos) << unknown_loop;
  const std::string integral_on_p_loop =
      error_of({{"parameters", json::object()}, {"overrides", {{"altitude", {{"ki", 1.0}}}}}});
  EXPECT_NE(integral_on_p_loop.find("overrides.altitude: unknown key(s): ki"), std::string::npos)
      << integral_on_p_loop;
}

TEST(AutopilotConfigFile, UnreadableFileNamesThePath) {
  try {
    autopilot::load_autopilot_config("/nonexistent/autopilot.json");
    FAIL() << "expected a ConfigError";
  } catch (const flight::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/autopilot.json"), std::string::npos);
  }
}

}  // namespace
