#include "held_requests.hpp"

#include <algorithm>
#include <stdexcept>

namespace gnc::services {
namespace {

nlohmann::json request_json(const gnc::RendezvousRequest& r) {
  return {{"request_id", r.request_id().to_string()},
          {"case_json", r.case_json().to_string()},
          {"split_alpha", r.split_alpha()},
          {"optimal", r.optimal()},
          {"cap_mps", r.cap_mps()},
          {"cap_rev_mps", r.cap_rev_mps()},
          {"kappa", r.kappa().to_string()},
          {"floor_given", r.floor_given()},
          {"min_alt_km", r.min_alt_km()},
          {"split_form", r.split_form().to_string()},
          {"alpha_sweep", r.alpha_sweep()},
          {"retarget", r.retarget().to_string()}};
}

template <class T>
T field(const nlohmann::json& j, const char* name, const std::string& where) {
  if (!j.contains(name)) throw std::invalid_argument(where + ": no " + name);
  try {
    return j.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(where + ": " + name + " has the wrong type");
  }
}

// The IDL bounds of the request's strings (idl/gnc_rendezvous.idl).
constexpr std::size_t kIdBound = 48, kCaseBound = 16384, kKappaBound = 16, kFormBound = 4, kRetargetBound = 8;

std::string text_field(const nlohmann::json& j, const char* name, std::size_t bound, const std::string& where) {
  std::string text = field<std::string>(j, name, where);
  if (text.size() > bound) throw std::invalid_argument(where + ": " + name + " is longer than " + std::to_string(bound));
  return text;
}

gnc::RendezvousRequest request_of(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::invalid_argument(where + ": not an object");
  gnc::RendezvousRequest r;
  r.request_id(text_field(j, "request_id", kIdBound, where));
  r.case_json(text_field(j, "case_json", kCaseBound, where));
  r.split_alpha(field<double>(j, "split_alpha", where));
  r.optimal(field<bool>(j, "optimal", where));
  r.cap_mps(field<double>(j, "cap_mps", where));
  r.cap_rev_mps(field<double>(j, "cap_rev_mps", where));
  r.kappa(text_field(j, "kappa", kKappaBound, where));
  r.floor_given(field<bool>(j, "floor_given", where));
  r.min_alt_km(field<double>(j, "min_alt_km", where));
  r.split_form(text_field(j, "split_form", kFormBound, where));
  r.alpha_sweep(field<std::int32_t>(j, "alpha_sweep", where));
  r.retarget(text_field(j, "retarget", kRetargetBound, where));
  if (r.request_id().size() == 0) throw std::invalid_argument(where + ": request_id is empty");
  return r;
}

}  // namespace

bool HeldRequests::started(const std::string& id) {
  const auto it = std::find_if(held_.begin(), held_.end(), [&](const Held& h) { return h.request.request_id() == id; });
  if (it == held_.end()) return false;
  ++it->starts;
  return true;
}

bool HeldRequests::answered(const std::string& id) {
  const auto it = std::find_if(held_.begin(), held_.end(), [&](const Held& h) { return h.request.request_id() == id; });
  if (it == held_.end()) return false;
  held_.erase(it);
  return true;
}

nlohmann::json HeldRequests::to_json() const {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& h : held_) out.push_back({{"request", request_json(h.request)}, {"starts", h.starts}});
  return out;
}

HeldRequests HeldRequests::from_json(const nlohmann::json& j) {
  if (!j.is_array()) throw std::invalid_argument("in_hand: not a list");
  HeldRequests out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string where = "in_hand[" + std::to_string(i) + "]";
    if (!j[i].is_object()) throw std::invalid_argument(where + ": not an object");
    Held h{request_of(j[i].contains("request") ? j[i]["request"] : nlohmann::json(), where + ".request"),
           field<int>(j[i], "starts", where)};
    if (h.starts < 0) throw std::invalid_argument(where + ": starts is negative");
    for (const auto& other : out.held_) {
      if (other.request.request_id() == h.request.request_id()) throw std::invalid_argument(where + ": a duplicate request_id");
    }
    out.held_.push_back(std::move(h));
  }
  return out;
}

}  // namespace gnc::services
