#pragma once
// Checks that a configuration error's one-line message says what it must: the file, the key
// path and what was expected (and what was found).

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "flight/json_config.hpp"

namespace flight_test {

inline void expect_config_error(const std::function<void()>& read,
                                const std::vector<std::string>& message_parts) {
  try {
    read();
    ADD_FAILURE() << "expected a ConfigError, but the configuration was accepted";
  } catch (const flight::ConfigError& error) {
    const std::string message = error.what();
    for (const std::string& part : message_parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message \"" << message << "\" lacks \"" << part << "\"";
  }
}

}  // namespace flight_test
