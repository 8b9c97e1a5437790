// ConfigNode, the one reader of every JSON file: each refusal names the source, the key path
// and what was expected, and unknown keys are errors.

#include "flight/json_config.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "config_error_expectation.hpp"

namespace {

using flight::ConfigError;
using flight::ConfigNode;
using flight_test::expect_config_error;
using nlohmann::json;

ConfigNode node_of(const char* text) {
  return ConfigNode::from_json(json::parse(text), "test.json");
}

TEST(ConfigNode, UnknownKeyIsRefusedByFinishWithEveryUnknownKeyNamed) {
  ConfigNode node = node_of(R"({"mass_kg": 400, "mas_kg": 1, "colour": "red"})");
  EXPECT_EQ(node.number("mass_kg", 0.0, 1000.0, "kg"), 400.0);
  expect_config_error([&] { node.finish(); },
                      {"test.json: ", "(top level)", "unknown key(s)", "mas_kg", "colour"});
}

TEST(ConfigNode, FinishAcceptsAnObjectWhoseKeysWereAllTaken) {
  ConfigNode node = node_of(R"({"a": 1, "b": {"c": true}})");
  node.number("a", 0.0, 2.0);
  ConfigNode b = node.object("b");
  EXPECT_TRUE(b.boolean("c"));
  EXPECT_NO_THROW(b.finish());
  EXPECT_NO_THROW(node.finish());
}

TEST(ConfigNode, UnknownKeyInANestedObjectNamesItsPath) {
  ConfigNode node = node_of(R"({"rotors": [{"spin": 1}, {"spin": 1, "spn": -1}]})");
  auto rotors = node.objects("rotors", 1, 8);
  rotors[0].integer("spin", -1, 1);
  rotors[0].finish();
  rotors[1].integer("spin", -1, 1);
  expect_config_error([&] { rotors[1].finish(); }, {"test.json: rotors[1]: unknown key(s): spn"});
}

TEST(ConfigNode, WrongTypeNamesKeyExpectationAndFoundType) {
  ConfigNode node =
      node_of(R"({"mass_kg": "heavy", "name": 3, "flag": 1, "blades": 2.5, "v": [1, "x", 3]})");
  expect_config_error(
      [&] { node.number("mass_kg", 0.0, 1000.0, "kg"); },
      {"test.json: mass_kg: ", "expected a number in [0, 1000] kg", "found string"});
  expect_config_error([&] { node.string("name"); },
                      {"test.json: name: expected a string, found number"});
  expect_config_error([&] { node.boolean("flag"); },
                      {"flag: expected true or false, found number"});
  expect_config_error([&] { node.integer("blades", 1, 16); },
                      {"blades: expected an integer in [1, 16], found 2.5"});
  expect_config_error([&] { node.vector3("v", -1.0, 5.0); },
                      {"v[1]: expected a number", "found string"});
  expect_config_error([&] { node.object("mass_kg"); },
                      {"mass_kg: expected an object, found string"});
}

TEST(ConfigNode, OutOfRangeNamesTheRangeUnitAndValue) {
  ConfigNode node = node_of(R"({"mass_kg": -400, "rate": 12, "speed": [1, 2, 300]})");
  expect_config_error([&] { node.number("mass_kg", 0.01, 1e5, "kg"); },
                      {"test.json: mass_kg: expected a number in [0.01, 100000] kg, found -400"});
  expect_config_error([&] { node.integer("rate", 0, 10); },
                      {"rate: expected an integer in [0, 10], found 12"});
  expect_config_error([&] { node.vector3("speed", 0.0, 100.0, "m/s"); },
                      {"speed[2]: expected a number in [0, 100] m/s, found 300"});
}

TEST(ConfigNode, OneSidedRangesAreWorded) {
  ConfigNode node = node_of(R"({"low": -1, "high": 5})");
  expect_config_error(
      [&] { node.number("low", 0.0, std::numeric_limits<double>::infinity(), "m"); },
      {"low: expected a number >= 0 m, found -1"});
  expect_config_error([&] { node.number("high", -std::numeric_limits<double>::max(), 1.0); },
                      {"high: expected a number <= 1, found 5"});
}

TEST(ConfigNode, MissingRequiredKeyIsNamedWithItsPath) {
  ConfigNode node = node_of(R"({"plan": {"kind": "turn"}})");
  ConfigNode plan = node.object("plan");
  expect_config_error([&] { plan.number("bank_deg", 0.0, 90.0, "deg"); },
                      {"test.json: plan.bank_deg: missing (required key)"});
  expect_config_error([&] { node.object("gains"); }, {"test.json: gains: missing (required key)"});
}

TEST(ConfigNode, OptionalKeysFallBackOnlyWhenAbsent) {
  ConfigNode node = node_of(R"({"dt": 0.002, "bad": -1})");
  EXPECT_EQ(node.number_or("dt", 0.001, 0.0, 1.0, "s"), 0.002);
  EXPECT_EQ(node.number_or("end", 30.0, 0.0, 100.0, "s"), 30.0);
  // A present but bad optional key is an error, not a silent fallback.
  expect_config_error([&] { node.number_or("bad", 1.0, 0.0, 10.0); },
                      {"bad: expected a number in [0, 10]"});
}

TEST(ConfigNode, ChoiceListsTheAllowedValues) {
  ConfigNode node = node_of(R"({"kind": "sphere"})");
  expect_config_error(
      [&] {
        node.choice("kind", {"ellipsoid", "box", "cylinder"});
      },
      {"kind: expected one of \"ellipsoid\", \"box\", \"cylinder\", found \"sphere\""});
}

TEST(ConfigNode, ArrayCountsAreChecked) {
  ConfigNode node = node_of(R"({"v": [1, 2], "items": [{}, {}, {}], "notarray": 4})");
  expect_config_error([&] { node.vector3("v", 0.0, 10.0); },
                      {"v: expected an array of 3 numbers, found an array of 2"});
  expect_config_error([&] { node.objects("items", 1, 2); },
                      {"items: expected an array of 1 to 2 objects, found an array of 3"});
  expect_config_error([&] { node.numbers("notarray", 1, 4, 0.0, 1.0); },
                      {"notarray: expected an array of 1 to 4 numbers, found number"});
}

TEST(ConfigNode, FileErrorsNameTheFile) {
  const std::filesystem::path missing =
      std::filesystem::temp_directory_path() / "no_such_flight_config.json";
  expect_config_error([&] { ConfigNode::load_file(missing.string()); },
                      {missing.string(), "cannot open"});

  const std::filesystem::path broken =
      std::filesystem::temp_directory_path() / "broken_flight_config.json";
  std::ofstream(broken) << "{\"mass_kg\": 400,";
  expect_config_error([&] { ConfigNode::load_file(broken.string()); },
                      {broken.string(), "not valid JSON"});
  std::filesystem::remove(broken);

  expect_config_error([] { ConfigNode::from_json(json::parse("[1, 2]"), "list.json"); },
                      {"list.json: the top level must be a JSON object, found array"});
}

}  // namespace
