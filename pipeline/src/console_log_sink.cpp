#include "console_log_sink.hpp"

#include <spdlog/sinks/base_sink.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <mutex>

namespace cp::pipeline {
namespace {

class ForwardingSink : public spdlog::sinks::base_sink<std::mutex> {
 public:
  // Under base_sink's mutex, like sink_it_.
  void setTarget(std::function<void(const ui::LogLine&)> to) {
    std::lock_guard lock(mutex_);
    to_ = std::move(to);
  }

 protected:
  void sink_it_(const spdlog::details::log_msg& msg) override {
    if (!to_) return;
    ui::LogLine line;
    line.level = msg.level == spdlog::level::warn ? "warning" : std::string(spdlog::level::to_string_view(msg.level).data(),
                                                                           spdlog::level::to_string_view(msg.level).size());
    line.text.assign(msg.payload.data(), msg.payload.size());
    to_(line);
  }
  void flush_() override {}

 private:
  std::function<void(const ui::LogLine&)> to_;
};

std::shared_ptr<ForwardingSink> installedSink() {
  // Added to the default logger once and never removed: the logger's sink
  // list is not guarded against threads logging meanwhile, so it is changed
  // only at the first console, before its push starts.
  static const std::shared_ptr<ForwardingSink> sink = [] {
    auto s = std::make_shared<ForwardingSink>();
    s->set_level(spdlog::level::warn);
    spdlog::default_logger()->sinks().push_back(s);
    return s;
  }();
  return sink;
}

}  // namespace

void forwardWarnings(std::function<void(const ui::LogLine&)> to) { installedSink()->setTarget(std::move(to)); }

}  // namespace cp::pipeline
