#include "server/PilotRequests.hpp"

#include <algorithm>

namespace scorpion::server {

const char* to_string(RequestOutcome o) {
  switch (o) {
    case RequestOutcome::kPending:
      return "pending";
    case RequestOutcome::kGranted:
      return "granted";
    case RequestOutcome::kDenied:
      return "denied";
    case RequestOutcome::kExpired:
      return "expired";
    case RequestOutcome::kCancelled:
      return "cancelled";
  }
  return "pending";
}

std::optional<proto::FieldError> PilotRequests::add(std::uint64_t session, const std::string& token,
                                                    const std::string& name, std::int64_t now_ns,
                                                    std::int64_t now_utc_us, PilotRequest& out) {
  const auto mine = std::find_if(pending_.begin(), pending_.end(), [&](const PilotRequest& r) {
    return session != 0 ? r.session == session : (r.session == 0 && r.token == token);
  });
  if (mine != pending_.end()) {
    // Asking again renews the wait; the place in the queue and the id stay.
    mine->name = name;
    mine->expires_ns = now_ns + timeout_ns_;
    mine->expires_utc_us = now_utc_us + timeout_ns_ / 1000;
    out = *mine;
    return std::nullopt;
  }
  if (pending_.size() >= kMaxPending) {
    return proto::FieldError{"too_many_requests",
                             std::to_string(kMaxPending) +
                                 " requests to pilot are already waiting for the pilot's answer; "
                                 "try again when one is answered or has expired",
                             "type"};
  }
  pending_.push_back({next_id_++, session, token, name, now_utc_us, now_ns + timeout_ns_,
                      now_utc_us + timeout_ns_ / 1000});
  out = pending_.back();
  return std::nullopt;
}

std::optional<PilotRequest> PilotRequests::close(std::uint64_t id, RequestOutcome outcome,
                                                 const std::string& message) {
  const auto it = std::find_if(pending_.begin(), pending_.end(),
                               [id](const PilotRequest& r) { return r.id == id; });
  if (it == pending_.end()) return std::nullopt;
  PilotRequest r = *it;
  pending_.erase(it);
  history_.push_back({id, outcome, message});
  if (history_.size() > kHistory) history_.pop_front();
  return r;
}

std::optional<PilotRequest> PilotRequests::cancel_session(std::uint64_t session,
                                                          const std::string& message) {
  if (session == 0) return std::nullopt;
  const auto it = std::find_if(pending_.begin(), pending_.end(),
                               [session](const PilotRequest& r) { return r.session == session; });
  if (it == pending_.end()) return std::nullopt;
  return close(it->id, RequestOutcome::kCancelled, message);
}

std::vector<PilotRequest> PilotRequests::expire(std::int64_t now_ns) {
  std::vector<PilotRequest> gone;
  std::vector<std::uint64_t> ids;
  for (const auto& r : pending_) {
    if (now_ns >= r.expires_ns) ids.push_back(r.id);
  }
  for (const auto id : ids) {
    if (auto r = close(id, RequestOutcome::kExpired,
                       "the pilot did not answer within " +
                           std::to_string(timeout_ns_ / 1'000'000'000) + " s; ask again")) {
      gone.push_back(*r);
    }
  }
  return gone;
}

const PilotRequest* PilotRequests::find(std::uint64_t id) const {
  const auto it = std::find_if(pending_.begin(), pending_.end(),
                               [id](const PilotRequest& r) { return r.id == id; });
  return it == pending_.end() ? nullptr : &*it;
}

std::optional<std::pair<RequestOutcome, std::string>> PilotRequests::outcome(
    std::uint64_t id) const {
  if (find(id) != nullptr) return std::pair{RequestOutcome::kPending, std::string()};
  for (const auto& a : history_) {
    if (a.id == id) return std::pair{a.outcome, a.message};
  }
  return std::nullopt;
}

}  // namespace scorpion::server
