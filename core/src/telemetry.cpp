#include "core/telemetry.hpp"

#include <cstdio>

#include "core/errors.hpp"

namespace cp {

const char* telemetryHeader() {
  return "t,robot_x,robot_y,robot_yaw,object_x,object_y,object_r,target_x,target_y,alpha,gamma,"
         "mu_alpha,sigma_alpha,mu_gamma,psi_push,cmd_vx,cmd_vy,cmd_wz,state,"
         "t_detect_ms,t_estimate_ms,t_skill_ms,t_send_ms,monitor,monitor_scale,mover_clearance_m,"
         "object_yaw,learned_axis,learned_consistency,learned_rail";
}

TelemetryWriter::TelemetryWriter(const std::filesystem::path& file) : file_(file), out_(file) {
  if (!out_) throw InputError(file.string() + ": cannot write telemetry");
  out_ << telemetryHeader() << '\n';
}

void TelemetryWriter::write(const TelemetryRow& r) {
  char buf[64];
  auto cell = [&](double v) {
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.9g", v);
      out_ << buf;
    }
    out_ << ',';
  };
  for (double v : {r.t, r.robot_x, r.robot_y, r.robot_yaw, r.object_x, r.object_y, r.object_r, r.target_x,
                   r.target_y, r.alpha, r.gamma, r.mu_alpha, r.sigma_alpha, r.mu_gamma, r.psi_push, r.cmd_vx,
                   r.cmd_vy, r.cmd_wz})
    cell(v);
  out_ << r.state;
  for (double v : {r.t_detect_ms, r.t_estimate_ms, r.t_skill_ms, r.t_send_ms}) {
    out_ << ',';
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.4g", v);
      out_ << buf;
    }
  }
  out_ << ',' << r.monitor;
  for (double v : {r.monitor_scale, r.mover_clearance}) {
    out_ << ',';
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.4g", v);
      out_ << buf;
    }
  }
  for (double v : {r.object_yaw, r.learned_axis, r.learned_consistency, r.learned_rail}) {
    out_ << ',';
    if (std::isfinite(v)) {
      std::snprintf(buf, sizeof buf, "%.6g", v);
      out_ << buf;
    }
  }
  out_ << '\n';
  out_.flush();
  if (!out_) throw RuntimeFault(file_.string() + ": write failed (disk full?)");
}

}  // namespace cp
