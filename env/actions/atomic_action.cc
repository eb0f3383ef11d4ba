#include "kicker/env/actions/atomic_action.h"

namespace kicker {

const char* action_status_name(ActionStatus s) {
  switch (s) {
    case ActionStatus::Running: return "running";
    case ActionStatus::Done: return "done";
    case ActionStatus::Failed: return "failed";
  }
  return "?";
}

}  // namespace kicker
