#include "control/push_controller.hpp"

namespace cp::control {

const char* toString(PushState s) {
  switch (s) {
    case PushState::Approach: return "approach";
    case PushState::Push: return "push";
    case PushState::Relocate: return "relocate";
    case PushState::Done: return "done";
    case PushState::Failed: return "failed";
  }
  return "failed";
}

void fillTelemetry(const SkillOutput& out, TelemetryRow& row) {
  row.target_x = out.target.x();
  row.target_y = out.target.y();
  row.alpha = out.alpha;
  row.gamma = out.gamma;
  row.mu_alpha = out.mu_alpha;
  row.sigma_alpha = out.sigma_alpha;
  row.mu_gamma = out.mu_gamma;
  row.psi_push = out.psi_push;
  row.cmd_vx = out.cmd.vx;
  row.cmd_vy = out.cmd.vy;
  row.cmd_wz = out.cmd.wz;
  row.state = toString(out.state);
  row.learned_axis = out.learned_axis;
  row.learned_consistency = out.learned_consistency;
  row.learned_rail = out.learned_rail;
}

}  // namespace cp::control
