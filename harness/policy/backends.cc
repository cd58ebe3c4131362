#include "harness/policy/backends.h"

#include <mutex>

#include "harness/policy/onnx_policy.h"
#include "harness/policy/tg_policy.h"

namespace solobench::policy {

void RegisterBackends() {
  static std::once_flag once;
  std::call_once(once, [] {
    episode::RegisterPolicyBackend("pd_hold", MakePdHold);
    episode::RegisterPolicyBackend("replay", MakeReplay);
    RegisterOnnxBackend();
    RegisterTgBackend();
  });
}

}  // namespace solobench::policy
