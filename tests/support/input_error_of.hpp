// errorOf(f): the rotorsim::InputError that f throws; the test fails if it throws none.
#pragma once
#include <catch2/catch.hpp>

#include <stdexcept>

#include "rotorsim/core/errors.hpp"

namespace rotorsim::test {

template <class F>
InputError errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError was thrown");
  throw std::logic_error("unreachable");
}

}  // namespace rotorsim::test
