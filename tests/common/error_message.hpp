#pragma once
// The message of the exception a call throws, for asserting error messages exactly:
//   EXPECT_EQ(capkit::testing::message_of([&] { (void)f(bad); }), "f: argument 'x' ...");
// Returns "(no exception)" when nothing of type E is thrown. expect_message checks that a call
// throws an E whose message contains a text.

#include <gtest/gtest.h>

#include <exception>
#include <string>

#include "capkit/capacity/checks.hpp"

namespace capkit::testing {

template <class E = InvalidArgument, class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

template <class E = std::exception, class F>
void expect_message(F&& f, const std::string& text) {
  try {
    f();
    ADD_FAILURE() << "no exception, expected one containing: " << text;
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

}  // namespace capkit::testing
