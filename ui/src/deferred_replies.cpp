#include "deferred_replies.hpp"

#include <microhttpd.h>

#include <algorithm>

namespace cp::ui {

struct DeferredReplies::Ticket {
  MHD_Connection* connection = nullptr;
  std::optional<HttpReply> reply;
};

std::shared_ptr<DeferredReplies::Ticket> DeferredReplies::suspend(MHD_Connection* connection) {
  std::lock_guard lock(mutex_);
  if (closed_) return nullptr;
  auto t = std::make_shared<Ticket>();
  t->connection = connection;
  MHD_suspend_connection(connection);
  open_.push_back(t);
  return t;
}

void DeferredReplies::complete(const std::shared_ptr<Ticket>& ticket, HttpReply reply) {
  {
    std::lock_guard lock(mutex_);
    const auto it = std::find(open_.begin(), open_.end(), ticket);
    if (it == open_.end()) return;  // completed already
    open_.erase(it);
    ticket->reply = std::move(reply);
  }
  // Outside the lock: the server may hold its own locks while it calls into
  // this object (the handler's suspend()). Only the one who took the ticket
  // out of open_ resumes, and a suspended connection is never freed.
  MHD_resume_connection(ticket->connection);
}

std::optional<HttpReply> DeferredReplies::reply(const std::shared_ptr<Ticket>& ticket) const {
  std::lock_guard lock(mutex_);
  return ticket->reply;
}

void DeferredReplies::shutdown(const HttpReply& reply) {
  std::vector<std::shared_ptr<Ticket>> open;
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
    open.swap(open_);
    for (auto& t : open) t->reply = reply;
  }
  for (auto& t : open) MHD_resume_connection(t->connection);
}

}  // namespace cp::ui
