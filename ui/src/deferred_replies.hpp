#pragma once
// Replies that come from another thread: the request handler suspends the
// connection (the server's thread goes on with every other connection),
// a worker completes the ticket with the reply, which resumes it, and the
// handler, called again, sends what the ticket holds. shutdown() completes
// every open ticket, so no connection stays suspended when the server stops.
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

struct MHD_Connection;

namespace cp::ui {

struct HttpReply {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
};

class DeferredReplies {
 public:
  struct Ticket;

  /// Suspends `connection`; call from its request handler only. nullptr
  /// (nothing suspended) after shutdown().
  std::shared_ptr<Ticket> suspend(MHD_Connection* connection);
  /// Stores the reply and resumes the connection; a ticket completed
  /// before (by shutdown()) is left as it is. Any thread.
  void complete(const std::shared_ptr<Ticket>& ticket, HttpReply reply);
  /// The reply, once complete().
  std::optional<HttpReply> reply(const std::shared_ptr<Ticket>& ticket) const;
  /// Completes every open ticket with `reply`; suspend() then returns nullptr.
  void shutdown(const HttpReply& reply);

 private:
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<Ticket>> open_;
  bool closed_ = false;
};

}  // namespace cp::ui
