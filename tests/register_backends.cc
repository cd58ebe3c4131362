// Registers every policy backend before any test runs, as the solobench binary does in main.
#include <gtest/gtest.h>

#include "harness/policy/backends.h"

namespace {

class RegisterBackends : public ::testing::Environment {
 public:
  void SetUp() override { solobench::policy::RegisterBackends(); }
};

const ::testing::Environment* const kRegistered =
    ::testing::AddGlobalTestEnvironment(new RegisterBackends);

}  // namespace
